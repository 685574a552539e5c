// A small synthetic scene for the USD exporter tests (no crystallography): three materials (opaque,
// translucent double-sided, emissive), a tetrahedron shown by two nodes, a translucent quad, a line mesh, an
// instanced node (with a mirrored instance), awkward and duplicate node names, and three animations: a
// 180-degree rotation in three keys, a mirror (scale 1 -> -1 through 0) with a STEP translation of the same
// pivot, and a rotation whose keys start late (held from the range start).
#pragma once
#include <cmath>

#include "sgv/scene/scene.hpp"

namespace usd_test {

inline sgv::scene::Scene synthetic_scene() {
  using namespace sgv::scene;
  Scene s;
  s.name = "synthetic test";
  s.materials = {{"opaque red", {0.8f, 0.1f, 0.1f, 1}, 0.2f, 0.4f, {0, 0, 0, 1}, false, false},
                 {"glass", {0.2f, 0.5f, 0.9f, 0.3f}, 0.0f, 0.1f, {0, 0, 0, 1}, true, true},
                 {"glow", {1, 1, 0, 1}, 0.0f, 1.0f, {0.5f, 0.5f, 0, 1}, false, false}};
  Mesh tetra;
  tetra.name = "tetra";
  tetra.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const float k = 1 / std::sqrt(3.0f);
  tetra.normals = {{-k, -k, -k}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  tetra.indices = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
  tetra.material = 0;
  Mesh quad;
  quad.name = "mirror plane";
  quad.positions = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}};
  quad.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  quad.indices = {0, 1, 2, 0, 2, 3};
  quad.material = 1;
  Mesh edges;
  edges.name = "edges";
  edges.mode = PrimitiveMode::Lines;
  edges.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}};
  edges.indices = {0, 1, 1, 2};
  edges.material = 2;
  s.meshes = {tetra, quad, edges};

  auto node = [&](const std::string& name, int mesh, std::vector<int> children = {}) {
    Node n;
    n.name = name;
    n.mesh = mesh;
    n.children = std::move(children);
    s.nodes.push_back(n);
    return static_cast<int>(s.nodes.size()) - 1;
  };
  node("cell", -1, {1, 2});        // 0
  node("cell edges", 2);           // 1
  node("mirror x,y,0", 1);         // 2
  node("motif", -1, {4});          // 3
  node("pivot 2 0,y,0", -1, {5});  // 4
  node("copy", 0);                 // 5
  node("atoms", 0);                // 6
  node("motif", 0);                // 7: same name as 3 (siblings at the root)
  node("1st: -x,y,-z/[2]", 0);     // 8: characters that are not identifiers
  s.nodes[3].extras = {{"sgv", {{"layer", "motif"}}}};
  s.nodes[4].transform.translation = {0.5, 0, 0.25};
  s.nodes[5].transform.translation = {0.3, 0.2, 0.1};
  s.nodes[6].instances = {
      Transform{{0, 0, 0}, {0, 0, 0, 1}, {1, 1, 1}},
      Transform{{1, 0, 0}, {0, 0.7071067811865476, 0, 0.7071067811865476}, {0.5, 0.5, 0.5}},
      Transform{{0, 1, 0}, {0, 0, 0, 1}, {-1, 1, 1}}};
  s.nodes[7].transform.scale = {1, 1, -1};
  s.nodes[8].transform.rotation = {0, 0, 0.3826834323650898, 0.9238795325112867};
  s.roots = {0, 3, 6, 7, 8};

  const double h = std::sqrt(0.5);
  Animation a;
  a.name = "2 0,y,0";
  a.channels.push_back(
      {4, Path::Rotation, Interpolation::Linear, {0, 1, 2}, {0, 0, 0, 1, 0, h, 0, h, 0, 1, 0, 0}});
  a.extras = {{"sgv", {{"xyz", "-x,y,-z"}, {"ita", "2 0,y,0"}, {"moving_nodes", {5}}}}};
  Animation b;
  b.name = "m x,y,0";
  b.channels.push_back({5, Path::Scale, Interpolation::Linear, {0, 1, 2}, {1, 1, 1, 1, 1, 0, 1, 1, -1}});
  b.channels.push_back({4, Path::Translation, Interpolation::Step, {0, 1}, {0.5, 0, 0.25, 0.5, 0.5, 0.25}});
  b.extras = {{"sgv", {{"xyz", "x,y,-z"}, {"ita", "m x,y,0"}, {"moving_nodes", {5}}}}};
  Animation c;
  c.name = "late 4 rotation";
  c.channels.push_back({4, Path::Rotation, Interpolation::Linear, {0.5, 1.5}, {0, 0, 0, 1, 0, h, 0, h}});
  s.animations = {a, b, c};

  s.extras = {{"sgv",
               {{"number", 3},
                {"hm", "P 1 2 1"},
                {"hall_number", 3},
                {"geometric_symbol", "2"},
                {"basis", {{4, 0, 0}, {0, 5, 0}, {0, 0, 6}}},
                {"origin", {0, 0, 0}}}},
              {"misc",
               {{"list", {1, 2.5}},
                {"objects", {{{"a", 1}}, {{"b", "x\"y"}}}},
                {"nothing", nullptr},
                {"empty", nlohmann::json::array()},
                {"flags", {true, false}},
                {"big", 1000000000000LL},
                {"key with spaces", "v"}}}};
  return s;
}

}  // namespace usd_test
