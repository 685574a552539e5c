// glTF exporter: GLB framing, determinism, atomic writes, the .gltf + .bin pair, and the JSON rules of
// shared/reference/viewers.md (TRS only, min/max, no byteStride on animation data, node order kept).
#include "gltf/gltf_exporter.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "synthetic_scene.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using sgv::exporters::GltfOptions;

namespace {

std::uint32_t u32(const std::vector<std::uint8_t>& b, std::size_t at) {
  return b[at] | (b[at + 1] << 8) | (b[at + 2] << 16) | (std::uint32_t(b[at + 3]) << 24);
}

// Splits a GLB into its JSON and BIN chunks, asserting the framing of glTF 2.0 section 4.4.
void split_glb(const std::vector<std::uint8_t>& glb, json& j, std::vector<std::uint8_t>& bin) {
  ASSERT_GE(glb.size(), 20u);
  EXPECT_EQ(std::string(glb.begin(), glb.begin() + 4), "glTF");
  EXPECT_EQ(u32(glb, 4), 2u);
  EXPECT_EQ(u32(glb, 8), glb.size());
  std::uint32_t jlen = u32(glb, 12);
  EXPECT_EQ(u32(glb, 16), 0x4E4F534Au);
  EXPECT_EQ(jlen % 4, 0u);
  ASSERT_LE(20 + jlen, glb.size());
  j = json::parse(glb.begin() + 20, glb.begin() + 20 + jlen);
  std::size_t at = 20 + jlen;
  if (at == glb.size()) return;
  ASSERT_LE(at + 8, glb.size());
  std::uint32_t blen = u32(glb, at);
  EXPECT_EQ(u32(glb, at + 4), 0x004E4942u);
  EXPECT_EQ(blen % 4, 0u);
  EXPECT_EQ(at + 8 + blen, glb.size());
  bin.assign(glb.begin() + at + 8, glb.end());
}

std::vector<std::uint8_t> read(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), {}};
}

struct TempDir {
  fs::path path;
  TempDir() {
    std::string t = (fs::temp_directory_path() / "sgv-gltf-test-XXXXXX").string();
    path = ::mkdtemp(t.data());
  }
  ~TempDir() {
    std::error_code ec;
    fs::permissions(path, fs::perms::owner_all, ec);
    fs::remove_all(path, ec);
  }
};

}  // namespace

TEST(GltfExporter, GlbFramingAndBuffer) {
  auto s = sgv::test::synthetic_scene();
  json j;
  std::vector<std::uint8_t> bin;
  split_glb(sgv::exporters::to_glb(s, {}), j, bin);
  ASSERT_EQ(j["buffers"].size(), 1u);
  EXPECT_FALSE(j["buffers"][0].contains("uri"));
  EXPECT_EQ(j["buffers"][0]["byteLength"], bin.size());
  for (const auto& v : j["bufferViews"]) {
    EXPECT_EQ(v.value("byteOffset", 0) % 4, 0);
    EXPECT_LE(v.value("byteOffset", 0) + v["byteLength"].get<int>(), static_cast<int>(bin.size()));
  }
  EXPECT_EQ(j["asset"]["version"], "2.0");
  EXPECT_FALSE(j.contains("extensionsUsed"));
  EXPECT_FALSE(j.contains("extensionsRequired"));
}

TEST(GltfExporter, NodesKeepSceneOrderAndUseTrs) {
  auto s = sgv::test::synthetic_scene();
  json j;
  std::vector<std::uint8_t> bin;
  split_glb(sgv::exporters::to_glb(s, {}), j, bin);
  ASSERT_GE(j["nodes"].size(), s.nodes.size());
  for (std::size_t i = 0; i < s.nodes.size(); ++i) EXPECT_EQ(j["nodes"][i]["name"], s.nodes[i].name);
  for (const auto& n : j["nodes"]) EXPECT_FALSE(n.contains("matrix"));
  // The 4 instances became 4 child nodes "motif orbit #k" sharing the mesh.
  int orbit = -1;
  for (std::size_t i = 0; i < s.nodes.size(); ++i)
    if (s.nodes[i].name == "motif orbit") orbit = static_cast<int>(i);
  ASSERT_GE(orbit, 0);
  const auto& kids = j["nodes"][orbit]["children"];
  ASSERT_EQ(kids.size(), 4u);
  EXPECT_FALSE(j["nodes"][orbit].contains("mesh"));
  for (int k = 0; k < 4; ++k) {
    const auto& c = j["nodes"][kids[k].get<int>()];
    EXPECT_EQ(c["name"], "motif orbit #" + std::to_string(k));
    EXPECT_EQ(c["mesh"], s.nodes[orbit].mesh);
  }
  EXPECT_EQ(j["nodes"][kids[1].get<int>()]["scale"], json({1.0, 1.0, -1.0}));
  // Extras as given, empty lists and objects included (tinygltf 2.7.0 alone would drop them).
  EXPECT_EQ(j["scenes"][0]["extras"], s.extras);
  EXPECT_EQ(j["animations"][1]["extras"], s.animations[1].extras);
  EXPECT_EQ(j["nodes"][orbit]["extras"]["copies"], 4);
  // Instance names, when the scene gives them, name the child nodes (cut to 63 bytes, not inside a
  // character).
  s.nodes[orbit].instance_names = {"a", "b", std::string(62, 'x') + "\u00e9", "d"};
  json k;
  split_glb(sgv::exporters::to_glb(s, {}), k, bin);
  EXPECT_EQ(k["nodes"][k["nodes"][orbit]["children"][1].get<int>()]["name"], "b");
  EXPECT_EQ(k["nodes"][k["nodes"][orbit]["children"][2].get<int>()]["name"], std::string(62, 'x'));
  s.nodes[orbit].instance_names.pop_back();
  EXPECT_THROW(sgv::exporters::to_glb(s, {}), std::invalid_argument);
}

TEST(GltfExporter, AnimationAccessors) {
  auto s = sgv::test::synthetic_scene();
  json j;
  std::vector<std::uint8_t> bin;
  split_glb(sgv::exporters::to_glb(s, {}), j, bin);
  ASSERT_EQ(j["animations"].size(), s.animations.size());
  for (std::size_t a = 0; a < s.animations.size(); ++a) {
    EXPECT_EQ(j["animations"][a]["name"], s.animations[a].name);
    for (const auto& sm : j["animations"][a]["samplers"]) {
      const auto& in = j["accessors"][sm["input"].get<int>()];
      EXPECT_TRUE(in.contains("min") && in.contains("max"));
      for (int acc : {sm["input"].get<int>(), sm["output"].get<int>()})
        EXPECT_FALSE(j["bufferViews"][j["accessors"][acc]["bufferView"].get<int>()].contains("byteStride"));
    }
  }
  // The rotation's last key is a half turn about Y, stored as float.
  const auto& out = j["accessors"][j["animations"][0]["samplers"][0]["output"].get<int>()];
  const auto& view = j["bufferViews"][out["bufferView"].get<int>()];
  float q[4];
  std::memcpy(q, bin.data() + view.value("byteOffset", 0) + out.value("byteOffset", 0) + 2 * 16, 16);
  EXPECT_NEAR(q[1], 1.0f, 1e-7);
  EXPECT_NEAR(q[3], 0.0f, 1e-7);
}

TEST(GltfExporter, Materials) {
  auto s = sgv::test::synthetic_scene();
  json j;
  std::vector<std::uint8_t> bin;
  split_glb(sgv::exporters::to_glb(s, {}), j, bin);
  const auto& m = j["materials"][1];
  EXPECT_EQ(m["alphaMode"], "BLEND");
  EXPECT_EQ(m["doubleSided"], true);
  EXPECT_NEAR(m["pbrMetallicRoughness"]["baseColorFactor"][3].get<double>(), 0.35, 1e-6);
  EXPECT_FALSE(j["materials"][0].contains("alphaMode"));
  EXPECT_EQ(j["meshes"][2]["primitives"][0]["mode"], 1);  // LINES
}

TEST(GltfExporter, Deterministic) {
  auto s = sgv::test::synthetic_scene();
  for (const auto& o : {GltfOptions{}, sgv::exporters::gltf_profile("web")}) {
    EXPECT_EQ(sgv::exporters::to_glb(s, o), sgv::exporters::to_glb(s, o));
  }
  TempDir d;
  sgv::exporters::write_gltf(s, (d.path / "a.gltf").string());
  sgv::exporters::write_gltf(s, (d.path / "b.gltf").string());
  EXPECT_EQ(read(d.path / "a.bin"), read(d.path / "b.bin"));
  auto a = read(d.path / "a.gltf"), b = read(d.path / "b.gltf");
  std::string as(a.begin(), a.end()), bs(b.begin(), b.end());
  EXPECT_EQ(json::parse(as)["buffers"][0]["uri"], "a.bin");
  EXPECT_EQ(json::parse(bs)["buffers"][0]["uri"], "b.bin");
}

TEST(GltfExporter, GltfWithBinBeside) {
  auto s = sgv::test::synthetic_scene();
  TempDir d;
  sgv::exporters::write_gltf(s, (d.path / "my scene.gltf").string());
  auto text = read(d.path / "my scene.gltf");
  json j = json::parse(text.begin(), text.end());
  EXPECT_EQ(j["buffers"][0]["uri"], "my%20scene.bin");
  auto bin = read(d.path / "my scene.bin");
  EXPECT_EQ(j["buffers"][0]["byteLength"], bin.size());
  // The same bytes as the GLB's BIN chunk, and the same JSON apart from the buffer's uri.
  json g;
  std::vector<std::uint8_t> gbin;
  split_glb(sgv::exporters::to_glb(s, {}), g, gbin);
  EXPECT_EQ(bin, gbin);
  j["buffers"][0].erase("uri");
  EXPECT_EQ(j, g);
  EXPECT_EQ(std::distance(fs::directory_iterator(d.path), fs::directory_iterator()), 2);
}

TEST(GltfExporter, UnwritableDirectoryLeavesNothing) {
  // (Tests may run as root, who ignores permission bits: a missing directory and a directory in the way.)
  auto s = sgv::test::synthetic_scene();
  TempDir d;
  EXPECT_THROW(sgv::exporters::write_gltf(s, (d.path / "missing" / "x.glb").string()), std::runtime_error);
  EXPECT_THROW(sgv::exporters::write_gltf(s, (d.path / "missing" / "x.gltf").string()), std::runtime_error);
  EXPECT_FALSE(fs::exists(d.path / "missing"));
  // A directory where the file should go: the write fails and the directory is untouched.
  fs::create_directory(d.path / "dir.glb");
  EXPECT_THROW(sgv::exporters::write_gltf(s, (d.path / "dir.glb").string()), std::runtime_error);
  EXPECT_TRUE(fs::is_directory(d.path / "dir.glb"));
  EXPECT_EQ(std::distance(fs::directory_iterator(d.path), fs::directory_iterator()), 1);
}

TEST(GltfExporter, ExistingFileUntouchedOnFailure) {
  auto s = sgv::test::synthetic_scene();
  TempDir d;
  fs::path gltf = d.path / "old.gltf", bin = d.path / "old.bin";
  { std::ofstream(gltf) << "old json"; }
  fs::create_directory(bin);  // the .bin cannot be written: neither file may change
  EXPECT_THROW(sgv::exporters::write_gltf(s, gltf.string()), std::runtime_error);
  auto kept = read(gltf);
  EXPECT_EQ(std::string(kept.begin(), kept.end()), "old json");
  EXPECT_EQ(std::distance(fs::directory_iterator(d.path), fs::directory_iterator()), 2);  // no temporaries
  // A bad scene is refused before anything is written.
  s.meshes[0].indices.push_back(99);
  { std::ofstream(d.path / "keep.glb") << "old glb"; }
  EXPECT_THROW(sgv::exporters::write_gltf(s, (d.path / "keep.glb").string()), std::invalid_argument);
  auto k = read(d.path / "keep.glb");
  EXPECT_EQ(std::string(k.begin(), k.end()), "old glb");
}

TEST(GltfExporter, BadInput) {
  auto s = sgv::test::synthetic_scene();
  TempDir d;
  EXPECT_THROW(sgv::exporters::write_gltf(s, (d.path / "x.obj").string()), std::invalid_argument);
  EXPECT_THROW(sgv::exporters::gltf_profile("mobile"), std::invalid_argument);
  auto twice = s;
  twice.animations[1].channels.push_back(twice.animations[1].channels[0]);
  EXPECT_THROW(sgv::exporters::to_glb(twice, {}), std::invalid_argument);
  auto back = s;
  back.animations[0].channels[0].times = {0, 2, 1};
  EXPECT_THROW(sgv::exporters::to_glb(back, {}), std::invalid_argument);
  EXPECT_TRUE(fs::is_empty(d.path));
}

TEST(GltfExporter, WebProfileExtensions) {
  auto s = sgv::test::synthetic_scene();
  json j;
  std::vector<std::uint8_t> bin;
  split_glb(sgv::exporters::to_glb(s, sgv::exporters::gltf_profile("web")), j, bin);
  // Draco holds every normal here (the lines have none), so nothing is left for KHR_mesh_quantization.
  EXPECT_EQ(j["extensionsRequired"], json({"EXT_mesh_gpu_instancing", "KHR_draco_mesh_compression"}));
  EXPECT_EQ(j["extensionsUsed"], j["extensionsRequired"]);
  const auto& prim = j["meshes"][0]["primitives"][0];
  ASSERT_TRUE(prim["extensions"].contains("KHR_draco_mesh_compression"));
  EXPECT_FALSE(j["accessors"][prim["attributes"]["POSITION"].get<int>()].contains("bufferView"));
  EXPECT_EQ(j["accessors"][prim["indices"].get<int>()]["count"], 12);
  // Lines stay uncompressed.
  EXPECT_FALSE(j["meshes"][2]["primitives"][0].contains("extensions"));
  // Instances: two proper on the node itself, two mirrored on a child with scale -1 along x.
  int orbit = -1;
  for (std::size_t i = 0; i < s.nodes.size(); ++i)
    if (s.nodes[i].name == "motif orbit") orbit = static_cast<int>(i);
  const auto& n = j["nodes"][orbit];
  EXPECT_EQ(j["accessors"][n["extensions"]["EXT_mesh_gpu_instancing"]["attributes"]["TRANSLATION"].get<int>()]
             ["count"],
            2);
  ASSERT_EQ(n["children"].size(), 1u);
  const auto& m = j["nodes"][n["children"][0].get<int>()];
  EXPECT_EQ(m["name"], "motif orbit mirrored");
  EXPECT_EQ(m["scale"], json({-1.0, 1.0, 1.0}));
  int sc = m["extensions"]["EXT_mesh_gpu_instancing"]["attributes"]["SCALE"].get<int>();
  const auto& view = j["bufferViews"][j["accessors"][sc]["bufferView"].get<int>()];
  float sv[6];
  std::memcpy(sv, bin.data() + view.value("byteOffset", 0), sizeof sv);
  for (int k = 0; k < 2; ++k) EXPECT_GT(sv[3 * k] * sv[3 * k + 1] * sv[3 * k + 2], 0.0f);
}

// compact_json (the web profile): every node transform reads back as the float32 of the scene's double, in
// at most 9 significant digits; channels with the same keys share one output accessor, with the same bytes.
TEST(GltfExporter, CompactJsonFloatTransformsAndSharedOutputs) {
  auto s = sgv::test::synthetic_scene();
  s.nodes[1].transform.rotation = {0.1, 0.2, 0.3, std::sqrt(1 - 0.14)};  // digits a float cannot hold
  s.nodes[1].transform.translation = {1.0 / 3, -2.0 / 7, 0.125};
  sgv::scene::Animation copy = s.animations[0];  // the same keys on another node: one accessor for both
  copy.name = "copy of " + copy.name;
  for (auto& c : copy.channels) c.node = 1;
  s.animations.push_back(copy);
  GltfOptions compact;
  compact.compact_json = true;
  json j, d;
  std::vector<std::uint8_t> bin, dbin;
  split_glb(sgv::exporters::to_glb(s, compact), j, bin);
  split_glb(sgv::exporters::to_glb(s, {}), d, dbin);
  for (std::size_t i = 0; i < s.nodes.size(); ++i) {
    const auto& t = s.nodes[i].transform;
    const auto& n = j["nodes"][i];
    auto check = [&](const char* key, const auto& v) {
      if (!n.contains(key)) return;
      ASSERT_EQ(n[key].size(), v.size());
      for (std::size_t k = 0; k < v.size(); ++k) {
        EXPECT_EQ(float(n[key][k].get<double>()), float(v[k])) << key << " of node " << i;
        EXPECT_LE(n[key][k].dump().size(), 16u);
      }
    };
    check("translation", t.translation);
    check("rotation", t.rotation);
    check("scale", t.scale);
  }
  EXPECT_GT(d["nodes"][1]["translation"][0].dump().size(), j["nodes"][1]["translation"][0].dump().size());
  const auto& a = j["animations"][0]["samplers"];
  const auto& b = j["animations"][s.animations.size() - 1]["samplers"];
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k]["output"], b[k]["output"]);
  // Without compact_json every channel has its own output accessor; the shared one holds the same floats.
  const auto& da = d["animations"][0]["samplers"];
  const auto& db = d["animations"][s.animations.size() - 1]["samplers"];
  EXPECT_NE(da[0]["output"], db[0]["output"]);
  auto bytes = [](const json& doc, const std::vector<std::uint8_t>& data, int acc) {
    const auto& x = doc["accessors"][acc];
    const auto& v = doc["bufferViews"][x["bufferView"].get<int>()];
    std::size_t at = v.value("byteOffset", 0) + x.value("byteOffset", 0);
    std::size_t n = x["count"].get<std::size_t>() * (x["type"] == "VEC4" ? 16 : x["type"] == "VEC3" ? 12 : 4);
    return std::vector<std::uint8_t>(data.begin() + at, data.begin() + at + n);
  };
  for (std::size_t k = 0; k < a.size(); ++k)
    EXPECT_EQ(bytes(j, bin, a[k]["output"].get<int>()), bytes(d, dbin, da[k]["output"].get<int>()));
  EXPECT_LT(j["accessors"].size(), d["accessors"].size());
}

TEST(GltfExporter, QuantizedNormals) {
  auto s = sgv::test::synthetic_scene();
  GltfOptions o;
  o.quantize = true;
  json j;
  std::vector<std::uint8_t> bin;
  split_glb(sgv::exporters::to_glb(s, o), j, bin);
  EXPECT_EQ(j["extensionsRequired"], json({"KHR_mesh_quantization"}));
  const auto& a = j["accessors"][j["meshes"][0]["primitives"][0]["attributes"]["NORMAL"].get<int>()];
  EXPECT_EQ(a["componentType"], 5120);  // BYTE
  EXPECT_EQ(a["normalized"], true);
  const auto& v = j["bufferViews"][a["bufferView"].get<int>()];
  EXPECT_EQ(v["byteStride"], 4);
  // First face's normal, dequantised, is the source normal to 1/127.
  const auto& src = s.meshes[0].normals[0];
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(static_cast<std::int8_t>(bin[v.value("byteOffset", 0) + k]) / 127.0, src[k],
                0.5 / 127 + 1e-6);
}
