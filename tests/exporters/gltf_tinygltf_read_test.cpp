// The files read back by an independent glTF reader, tinygltf 2.7.0 (the exporter writes its JSON itself):
// the synthetic scene in every profile tinygltf can load (it has no Draco decoder), the real Fd-3m scene, and
// a .gltf with its .bin beside it.
#include <gtest/gtest.h>
#include <tiny_gltf.h>
#include <unistd.h>

#include <filesystem>

#include "gltf/gltf_exporter.hpp"
#include "sgv/scene/build.hpp"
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

}  // namespace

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
