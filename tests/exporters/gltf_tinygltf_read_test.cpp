// The files read back by an independent glTF reader, tinygltf 2.7.0 (the exporter writes its JSON itself):
// the synthetic scene in every profile tinygltf can load (it has no Draco decoder), the real Fd-3m scene, and
// a .gltf with its .bin beside it.
#include <gtest/gtest.h>
#include <tiny_gltf.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>

#include "gltf/gltf_exporter.hpp"
#include "sgv/scene/build.hpp"
#include "sgv/structure/structure.hpp"
#include "synthetic_scene.hpp"

namespace {

tinygltf::Model load_glb(const std::vector<std::uint8_t>& glb) {
  tinygltf::TinyGLTF reader;
  tinygltf::Model m;
  std::string err, warn;
  bool ok = reader.LoadBinaryFromMemory(&m, &err, &warn, glb.data(), static_cast<unsigned>(glb.size()));
  EXPECT_TRUE(ok) << err;
  EXPECT_TRUE(err.empty()) << err;
  return m;
}

// Every accessor's data lies inside its view and the view inside the buffer (tinygltf checks neither fully).
void expect_views_inside(const tinygltf::Model& m) {
  ASSERT_EQ(m.buffers.size(), 1u);
  for (const auto& v : m.bufferViews) EXPECT_LE(v.byteOffset + v.byteLength, m.buffers[0].data.size());
  for (const auto& a : m.accessors) {
    if (a.bufferView < 0) continue;
    const auto& v = m.bufferViews[a.bufferView];
    std::size_t size = a.count * tinygltf::GetComponentSizeInBytes(a.componentType) *
                       tinygltf::GetNumComponentsInType(a.type);
    EXPECT_LE(a.byteOffset + size, v.byteLength);
  }
}

using Point = std::array<double, 3>;
// A position on a 0.01 A grid: rock salt's atoms in the scene are multiples of a / 2 = 2.81 A apart, far
// from the grid's rounding boundaries, so float and double positions of one atom share a key.
std::array<long, 3> grid_key(const Point& p) {
  return {std::lround(p[0] * 100), std::lround(p[1] * 100), std::lround(p[2] * 100)};
}

}  // namespace

// A supercell's atoms as compact float offsets (SceneOptions::compact_atoms), written as
// EXT_mesh_gpu_instancing and decoded by tinygltf, stand where rock salt's atoms are (COD 1000041, Fm-3m,
// a = 5.62 A): Na at 4a (0,0,0) and Cl at 4b (1/2,1/2,1/2), so in the closed block [0,n1]x[0,n2]x[0,n3]
// (boundary repeats) every point (i,j,k)/2 is Na when i+j+k is even and Cl when odd; fractional points go to
// the scene by the metadata's basis and origin (docs/scene.md). The compact scene also draws what the scene
// with Transforms draws.
TEST(GltfTinygltfRead, CompactSupercellAtomsAreRockSaltsPositions) {
  using namespace sgv;
  const Structure c = load_structure(std::string(SGV_TEST_DATA) + "/cifs/NaCl_halite_COD1000041.cif");
  const SpaceGroup g = c.group.operations.empty() ? make_space_group(c.hall_number, c.cell) : c.group;
  scene::SceneOptions o;
  o.cells = {4, 3, 2};
  o.layers = {scene::Layer::Atoms};
  o.atom_instance_names = false;
  o.compact_atoms = true;
  const scene::StructureInput in = scene::structure_input(c, o.cells, nullptr);
  const scene::Scene s = scene::build_group_scene(g, o, &in);
  std::size_t compact_nodes = 0;
  for (const auto& n : s.nodes) {
    EXPECT_TRUE(n.instances.empty()) << n.name;
    compact_nodes += !n.instance_offsets.empty();
  }
  EXPECT_EQ(compact_nodes, 2u);  // atoms Na, atoms Cl

  exporters::GltfOptions go;
  go.instancing = true;
  tinygltf::Model m = load_glb(exporters::to_glb(s, go));
  expect_views_inside(m);
  const auto& sgv = m.scenes.at(0).extras.Get("sgv");
  auto to_scene = [&](const Point& f) {
    Point p{};
    for (int i = 0; i < 3; ++i) {
      p[i] = sgv.Get("origin").Get(i).GetNumberAsDouble();
      for (int j = 0; j < 3; ++j) p[i] += f[j] * sgv.Get("basis").Get(j).Get(i).GetNumberAsDouble();
    }
    return p;
  };
  std::map<std::array<long, 3>, std::pair<std::string, Point>> expected;  // element and exact position
  for (int i = 0; i <= 2 * o.cells[0]; ++i)
    for (int j = 0; j <= 2 * o.cells[1]; ++j)
      for (int k = 0; k <= 2 * o.cells[2]; ++k) {
        const Point e = to_scene({i / 2.0, j / 2.0, k / 2.0});
        expected[grid_key(e)] = {(i + j + k) % 2 ? "Cl" : "Na", e};
      }
  ASSERT_EQ(expected.size(), std::size_t(9 * 7 * 5));

  std::map<std::array<long, 3>, std::string> decoded;
  std::size_t count = 0;
  for (const auto& n : m.nodes) {
    if (n.name.rfind("atoms ", 0) != 0) continue;
    EXPECT_TRUE(n.translation.empty() && n.rotation.empty() && n.scale.empty() && n.matrix.empty()) << n.name;
    const auto& attributes = n.extensions.at("EXT_mesh_gpu_instancing").Get("attributes");
    const auto& t = m.accessors.at(attributes.Get("TRANSLATION").GetNumberAsInt());
    const auto& sc = m.accessors.at(attributes.Get("SCALE").GetNumberAsInt());
    ASSERT_EQ(t.componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);
    ASSERT_EQ(t.type, TINYGLTF_TYPE_VEC3);
    ASSERT_EQ(sc.count, t.count);
    EXPECT_FALSE(attributes.Has("ROTATION"));
    auto floats = [&](const tinygltf::Accessor& a) {
      const auto& v = m.bufferViews.at(a.bufferView);
      return reinterpret_cast<const float*>(m.buffers[0].data.data() + v.byteOffset + a.byteOffset);
    };
    const float* p = floats(t);
    const float* r = floats(sc);
    for (std::size_t k = 0; k < t.count; ++k, ++count) {
      const Point q{p[3 * k], p[3 * k + 1], p[3 * k + 2]};
      decoded[grid_key(q)] = n.name.substr(6);
      if (auto it = expected.find(grid_key(q)); it != expected.end()) {
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(q[i], it->second.second[i], 1e-5);
      }
      EXPECT_GT(r[0], 0.0f);
      for (int i = 0; i < 3; ++i) EXPECT_EQ(r[3 * k + i], r[0]);  // one radius per element, on every axis
    }
  }
  EXPECT_EQ(count, expected.size());  // no atom twice
  std::map<std::array<long, 3>, std::string> expected_elements;
  for (const auto& [key, e] : expected) expected_elements[key] = e.first;
  EXPECT_EQ(decoded, expected_elements);

  // Without instancing the offsets become child nodes (translation and scale each), at the same places.
  tinygltf::Model expanded = load_glb(exporters::to_glb(s));
  std::map<std::array<long, 3>, std::string> children;
  for (const auto& n : expanded.nodes) {
    if (n.name.rfind("atoms ", 0) != 0) continue;
    EXPECT_TRUE(n.extensions.empty()) << n.name;
    for (int c : n.children) {
      std::vector<double> t = expanded.nodes.at(c).translation;  // left out at the scene origin
      if (t.empty()) t = {0, 0, 0};
      ASSERT_EQ(t.size(), 3u);
      EXPECT_EQ(expanded.nodes.at(c).scale.size(), 3u);
      children[grid_key({t[0], t[1], t[2]})] = n.name.substr(6);
    }
  }
  EXPECT_EQ(children, expected_elements);

  // The same block with Transforms (the default profile's scene) draws the same atoms.
  o.compact_atoms = false;
  const scene::Scene full = scene::build_group_scene(g, o, &in);
  std::map<std::array<long, 3>, std::string> drawn;
  for (const auto& n : full.nodes)
    for (const auto& tr : n.instances) drawn[grid_key(tr.translation)] = n.name.substr(6);
  EXPECT_EQ(drawn, expected_elements);
}

TEST(GltfTinygltfRead, SyntheticSceneInEveryLoadableProfile) {
  auto s = sgv::test::synthetic_scene();
  for (const char* which : {"default", "quantize", "instancing"}) {
    SCOPED_TRACE(which);
    sgv::exporters::GltfOptions o;
    o.quantize = std::string(which) == "quantize";
    o.instancing = std::string(which) == "instancing";
    tinygltf::Model m = load_glb(sgv::exporters::to_glb(s, o));
    expect_views_inside(m);
    ASSERT_GE(m.nodes.size(), s.nodes.size());
    for (std::size_t i = 0; i < s.nodes.size(); ++i) EXPECT_EQ(m.nodes[i].name, s.nodes[i].name);
    ASSERT_EQ(m.meshes.size(), s.meshes.size());
    ASSERT_EQ(m.animations.size(), s.animations.size());
    for (std::size_t i = 0; i < s.animations.size(); ++i) {
      EXPECT_EQ(m.animations[i].name, s.animations[i].name);
      EXPECT_EQ(m.animations[i].channels.size(), s.animations[i].channels.size());
    }
    EXPECT_EQ(m.materials.size(), s.materials.size());
    // The contract's basis, read through tinygltf's own Value.
    const auto& basis = m.scenes.at(0).extras.Get("sgv").Get("basis");
    ASSERT_TRUE(basis.IsArray());
    EXPECT_EQ(basis.Get(0).Get(0).GetNumberAsDouble(), 4.0);
    // The first mesh's positions, decoded by tinygltf, are the scene's.
    const auto& prim = m.meshes[0].primitives.at(0);
    const auto& acc = m.accessors.at(prim.attributes.at("POSITION"));
    const auto& view = m.bufferViews.at(acc.bufferView);
    ASSERT_EQ(acc.count, s.meshes[0].positions.size());
    const auto* p =
        reinterpret_cast<const float*>(m.buffers[0].data.data() + view.byteOffset + acc.byteOffset);
    for (std::size_t k = 0; k < acc.count; ++k)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(p[3 * k + c], s.meshes[0].positions[k][c]);
    ASSERT_EQ(acc.minValues.size(), 3u);
  }
}

TEST(GltfTinygltfRead, Fd3mWithAllLayers) {
  sgv::SpaceGroup g = sgv::make_space_group(sgv::find_hall_number("227"));
  sgv::scene::Scene s = sgv::scene::build_group_scene(g, {});
  tinygltf::Model m = load_glb(sgv::exporters::to_glb(s));
  expect_views_inside(m);
  EXPECT_EQ(m.animations.size(), 192u);
  EXPECT_EQ(m.scenes.at(0).extras.Get("sgv").Get("number").GetNumberAsInt(), 227);
  for (std::size_t i = 0; i < m.animations.size(); ++i) {
    const auto& e = m.animations[i].extras.Get("sgv");
    EXPECT_TRUE(e.Get("xyz").IsString()) << i;
    EXPECT_TRUE(e.Get("moving_nodes").IsArray()) << i;
  }
}

TEST(GltfTinygltfRead, GltfWithBinBeside) {
  namespace fs = std::filesystem;
  std::string t = (fs::temp_directory_path() / "sgv-tinygltf-XXXXXX").string();
  fs::path dir = ::mkdtemp(t.data());
  auto s = sgv::test::synthetic_scene();
  sgv::exporters::write_gltf(s, (dir / "a b.gltf").string());
  tinygltf::TinyGLTF reader;
  tinygltf::Model m;
  std::string err, warn;
  EXPECT_TRUE(reader.LoadASCIIFromFile(&m, &err, &warn, (dir / "a b.gltf").string())) << err;
  expect_views_inside(m);
  EXPECT_EQ(m.nodes.at(0).name, s.nodes.at(0).name);
  fs::remove_all(dir);
}
