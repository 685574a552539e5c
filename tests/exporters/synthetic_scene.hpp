// A small scene exercising every feature the glTF exporter writes: a chiral triangle mesh with normals, a
// translucent double-sided plane, lines, a statically mirrored node, instances (proper and mirrored), node
// extras, and three animations carrying the sgv contract (scenes[0].extras.sgv basis/origin;
// animations[i].extras.sgv xyz/ita/seitz/moving_nodes): a 2-fold rotation keyed every 90 degrees, a glide
// (scale 1 -> -1 through 0, plus translation) and an inversion (uniform scale 1 -> -1). Used by
// tests/exporters/*.cpp and the sample writer that feeds the validator, three.js and Blender tests
// (tests/tools/gltf.cmake).
#pragma once
#include <cmath>

#include "sgv/scene/scene.hpp"

namespace sgv::test {

inline scene::Node make_node(const std::string& name, int mesh, nlohmann::json extras) {
  scene::Node n;
  n.name = name;
  n.mesh = mesh;
  if (!extras.is_null()) n.extras = std::move(extras);
  return n;
}

inline scene::Scene synthetic_scene() {
  using namespace sgv::scene;
  Scene s;
  s.name = "synthetic";
  // Cell a = (4,0,0), b = (0,0,-5), c = (0,6,0): right-handed with c up (Y).
  const Vec3d origin{-2, 0, 2.5};
  s.extras["sgv"] = {{"basis", {{4, 0, 0}, {0, 0, -5}, {0, 6, 0}}},
                     {"origin", {origin[0], origin[1], origin[2]}},
                     {"number", 0},
                     {"hm", "synthetic"},
                     {"empty_list", nlohmann::json::array()},
                     {"empty_object", nlohmann::json::object()}};

  s.materials.push_back({"proper", {0.8f, 0.3f, 0.2f, 1}, 0.0f, 0.5f, {0, 0, 0, 1}, false, false});
  s.materials.push_back({"mirror plane", {0.2f, 0.4f, 0.9f, 0.35f}, 0.0f, 0.8f, {0, 0, 0, 1}, true, true});
  s.materials.push_back(
      {"cell edges", {0.1f, 0.1f, 0.1f, 1}, 0.0f, 1.0f, {0.05f, 0.05f, 0.05f, 1}, false, false});

  // A chiral motif: an irregular tetrahedron, flat shaded (each face its own three vertices and normal).
  {
    Mesh m;
    m.name = "motif";
    m.material = 0;
    const Vec3f p[4] = {{0, 0, 0}, {0.6f, 0, 0}, {0, 0.4f, 0}, {0.1f, 0.15f, 0.3f}};
    const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    for (const auto& f : faces) {
      Vec3f a = p[f[0]], b = p[f[1]], c = p[f[2]];
      Vec3f u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
      Vec3f n{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
      float l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      for (auto& x : n) x /= l;
      for (const auto& q : {a, b, c}) {
        m.indices.push_back(static_cast<std::uint32_t>(m.positions.size()));
        m.positions.push_back(q);
        m.normals.push_back(n);
      }
    }
    s.meshes.push_back(m);
  }
  // A translucent double-sided square (a mirror plane), normal +Y.
  {
    Mesh m;
    m.name = "plane";
    m.material = 1;
    m.positions = {{0, 0, 0}, {4, 0, 0}, {4, 0, -5}, {0, 0, -5}};
    m.normals.assign(4, {0, 1, 0});
    m.indices = {0, 1, 2, 0, 2, 3};
    s.meshes.push_back(m);
  }
  // Cell edges as lines.
  {
    Mesh m;
    m.name = "cell edges";
    m.material = 2;
    m.mode = PrimitiveMode::Lines;
    for (int k = 0; k < 8; ++k)
      m.positions.push_back({k & 1 ? 4.0f : 0.0f, k & 4 ? 6.0f : 0.0f, k & 2 ? -5.0f : 0.0f});
    for (int i = 0; i < 8; ++i)
      for (int bit : {1, 2, 4})
        if (!(i & bit)) {
          m.indices.push_back(static_cast<std::uint32_t>(i));
          m.indices.push_back(static_cast<std::uint32_t>(i | bit));
        }
    s.meshes.push_back(m);
  }

  auto add = [&](Node n) {
    s.nodes.push_back(std::move(n));
    return static_cast<int>(s.nodes.size()) - 1;
  };
  auto at_origin = [&](Vec3d d) { return Vec3d{origin[0] + d[0], origin[1] + d[1], origin[2] + d[2]}; };

  // Layer "cell": lines, and a plane.
  Node cell;
  cell.name = "cell";
  cell.transform.translation = origin;
  cell.children = {add(make_node("cell edges", 2, {{"layer", "cell"}})),
                   add(make_node("mirror x,y,0", 1, {}))};
  int cell_id = add(cell);

  // Layer "motif": a proper copy, a statically mirrored copy, and instances (two proper, two mirrored).
  Node mirrored = make_node("motif mirrored", 0, {});
  mirrored.transform.translation = at_origin({1, 1, -1});
  mirrored.transform.scale = {1, -1, 1};
  Node inst = make_node("motif orbit", 0, {{"copies", 4}});
  inst.transform.translation = origin;
  for (int k = 0; k < 4; ++k) {
    Transform t;
    t.translation = {0.5 + k, 3, -1.0 - k};
    double h = 0.25 * M_PI * k;  // rotation about Y by k*45 degrees
    t.rotation = {0, std::sin(h), 0, std::cos(h)};
    if (k % 2) t.scale = {1, 1, -1};
    inst.instances.push_back(t);
  }
  Node motif = make_node("motif", -1, {});
  motif.children = {add(mirrored), add(inst)};
  int motif_id = add(motif);

  // Layer "operations": per animation a pivot at the operation's element, with a motif copy as child.
  Node ops = make_node("operations", -1, {});
  auto pivot = [&](const std::string& name, Vec3d at) {
    Node copy = make_node(name + " copy", 0, {});
    copy.transform.translation = {1.2, 0.7, -0.9};
    Node p = make_node(name, -1, {});
    p.transform.translation = at;
    p.children = {add(copy)};
    int id = add(p);
    ops.children.push_back(id);
    return id;
  };
  auto contract = [](const std::string& xyz, const std::string& ita, const std::string& seitz, int node) {
    return nlohmann::json{{"sgv", {{"xyz", xyz}, {"ita", ita}, {"seitz", seitz}, {"moving_nodes", {node}}}}};
  };

  // 2-fold rotation about the c axis through the origin: -x,-y,z is a half turn about scene Y.
  {
    int n = pivot("2 0,0,z", origin);
    Animation a;
    a.name = "2 0,0,z";
    Channel c{n, Path::Rotation, Interpolation::Linear, {0, 1, 2}, {}};
    for (double ang : {0.0, 0.5 * M_PI, M_PI}) {  // keys every 90 degrees: no segment of 180
      c.values.insert(c.values.end(), {0, std::sin(ang / 2), 0, std::cos(ang / 2)});
    }
    a.channels.push_back(c);
    a.extras = contract("-x,-y,z", "2 0,0,z", "{2 0 0 1|0 0 0}", n);
    s.animations.push_back(a);
  }
  // Glide x+1/2,y,-z: the c axis (scene Y) flips through the plane z=0 while moving a/2 along a.
  {
    int n = pivot("a x,y,0", origin);
    Animation a;
    a.name = "a x,y,0";
    a.channels.push_back({n, Path::Scale, Interpolation::Linear, {0, 2}, {1, 1, 1, 1, -1, 1}});
    a.channels.push_back({n,
                          Path::Translation,
                          Interpolation::Linear,
                          {0, 2},
                          {origin[0], origin[1], origin[2], origin[0] + 2, origin[1], origin[2]}});
    a.extras = contract("x+1/2,y,-z", "a x,y,0", "{m 0 0 1|1/2 0 0}", n);
    s.animations.push_back(a);
  }
  // Inversion through 1/2,1/2,1/2: uniform scale 1 -> -1 about that point.
  {
    Vec3d centre = at_origin({2, 3, -2.5});
    int n = pivot("-1 1/2,1/2,1/2", centre);
    Animation a;
    a.name = "-1 1/2,1/2,1/2";
    a.channels.push_back({n, Path::Scale, Interpolation::Linear, {0, 1, 2}, {1, 1, 1, 0, 0, 0, -1, -1, -1}});
    a.extras = contract("-x+1,-y+1,-z+1", "-1 1/2,1/2,1/2", "{-1|1 1 1}", n);
    s.animations.push_back(a);
  }
  int ops_id = add(ops);
  s.roots = {cell_id, motif_id, ops_id};
  (void)cell_id;
  return s;
}

}  // namespace sgv::test
