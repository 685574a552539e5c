// `sgv info --cif F --layer`: the layer group of a monolayer cell (the identification itself is checked in
// tests/structure/layer_test.cpp), `sgv export --cif F --layer` (the scene's geometry is checked in
// tests/scene/layer_structure_scene_test.cpp), and the one-line refusal of what is not one slab.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "cli_support.hpp"
#include "sgv/structure/structure.hpp"

namespace sgv {
namespace {

using sgv::cli_test::json_of;
using sgv::cli_test::run_sgv;
using sgv::cli_test::SgvRun;

const std::string kLayers = std::string(SGV_TEST_DATA) + "/layers/";

TEST(CliLayer, MonolayersAsTheirLayerGroups) {
  struct Case {
    const char* file;
    int number;
    const char* hm;
  };
  for (const Case& c : {Case{"standata/graphene-2dm-3993.cif", 80, "p 6/m m m"},
                        Case{"standata/MoS2-2dm-3150.cif", 78, "p -6 m 2"},
                        Case{"standata/hBN-2dm-4991.cif", 78, "p -6 m 2"}}) {
    const auto j = json_of("info --cif " + kLayers + c.file + " --layer --json");
    ASSERT_TRUE(j.contains("layer")) << c.file;
    const auto& l = j["layer"];
    EXPECT_EQ(l["kind"], "layer group");
    EXPECT_EQ(l["number"], c.number) << c.file;
    EXPECT_EQ(l["hm"], c.hm) << c.file;
    EXPECT_TRUE(l["transform"].contains("P"));
    EXPECT_TRUE(l["transform"].contains("origin"));
    EXPECT_TRUE(l.contains("thickness"));
    EXPECT_TRUE(l.contains("vacuum"));
  }
  const auto mos2 = json_of("info --cif " + kLayers + "standata/MoS2-2dm-3150.cif --layer --json");
  EXPECT_NEAR(mos2["layer"]["thickness"].get<double>(), (0.567863 - 0.432137) * 23.12983, 1e-4);
  SgvRun text = run_sgv("info --cif " + kLayers + "pymatgen/MoS2.cif --layer");
  EXPECT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("layer group: 78 p -6 m 2"), std::string::npos) << text.out;
}

TEST(CliLayer, BadInputIsOneLine) {
  for (const std::string& args :
       {"info --cif " + std::string(SGV_TEST_DATA) + "/cifs/graphite-2H_COD1200017.cif --layer",
        std::string("info 191 --layer"),
        "info --cif " + kLayers + "standata/graphene-2dm-3993.json --layer"}) {
    SgvRun r = run_sgv(args);
    EXPECT_NE(r.status, 0) << args;
    EXPECT_TRUE(r.out.empty()) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
  }
  EXPECT_NE(run_sgv("info --cif " + std::string(SGV_TEST_DATA) + "/cifs/graphite-2H_COD1200017.cif --layer")
                .err.find("not a slab"),
            std::string::npos);
}

std::set<Op> bilbao_layer_ops(int n) {
  std::ifstream in(std::string(SGV_TEST_DATA) + "/subperiodic/crystalline/layer/" + std::to_string(n) +
                   ".csv");
  EXPECT_TRUE(in) << n;
  std::set<Op> s;
  for (std::string line; std::getline(in, line);) {
    while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();
    if (!line.empty()) s.insert(parse_triplet(line));
  }
  return s;
}

// The exported file: the layer group's kind, number and Bilbao's operations, the cells along a and b, and
// every atom of the file (its label, read here from the CIF) once in each drawn cell: the default profile
// writes each atom as a node "LABEL [i,j,k]".
TEST(CliLayer, ExportDrawsTheSlabWithItsLayerGroup) {
  const auto dir = std::filesystem::temp_directory_path() / "sgv_layer_export";
  std::filesystem::create_directories(dir);
  struct Case {
    const char* file;
    int number;
  };
  for (const Case& c : {Case{"standata/graphene-2dm-3993.cif", 80}, Case{"standata/MoS2-2dm-3150.cif", 78}}) {
    const auto out = dir / "x.gltf";
    std::filesystem::remove(out);
    SgvRun r = run_sgv("export --cif " + kLayers + c.file + " --layer --cells 3,2 -o " + out.string());
    ASSERT_EQ(r.status, 0) << c.file << ": " << r.err;
    const auto gltf = nlohmann::json::parse(cli_test::slurp(out));
    const auto& sgv = gltf["scenes"][0]["extras"]["sgv"];
    EXPECT_EQ(sgv["kind"], "layer group") << c.file;
    EXPECT_EQ(sgv["number"], c.number) << c.file;
    EXPECT_EQ(sgv["cells"], nlohmann::json({3, 2, 1})) << c.file;
    EXPECT_EQ(sgv["periodic"], nlohmann::json({true, true, false})) << c.file;
    std::set<Op> ops;
    for (const auto& o : sgv["operations"]) ops.insert(parse_triplet(o["xyz"].get<std::string>()));
    EXPECT_EQ(ops, bilbao_layer_ops(c.number)) << c.file;
    EXPECT_EQ(gltf["animations"].size(), ops.size()) << c.file;
    std::multiset<std::string> names;
    for (const auto& n : gltf["nodes"]) names.insert(n.value("name", ""));
    const Structure file = load_structure(kLayers + c.file);
    for (const Atom& a : file.atoms)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 2; ++j) {
          const std::string name = a.label + " [" + std::to_string(i) + "," + std::to_string(j) + ",0]";
          EXPECT_EQ(names.count(name), 1u) << c.file << ": " << name;
        }
    for (const std::string& n : names)
      EXPECT_EQ(n.find(",1]"), std::string::npos) << "repeated along c: " << n;
  }
  for (const char* ext : {".glb", ".html", ".usda", ".svg"}) {
    const auto out = dir / (std::string("y") + ext);
    std::filesystem::remove(out);
    SgvRun r = run_sgv("export --cif " + kLayers + "standata/MoS2-2dm-3150.cif --layer -o " + out.string());
    EXPECT_EQ(r.status, 0) << ext << ": " << r.err;
    EXPECT_GT(std::filesystem::file_size(out), 1000u) << ext;
  }
}

TEST(CliLayer, BadExportIsOneLineWithoutAFile) {
  const auto dir = std::filesystem::temp_directory_path() / "sgv_layer_export_refused";
  std::filesystem::create_directories(dir);
  const std::string graphene = " --cif " + kLayers + "standata/graphene-2dm-3993.cif --layer";
  for (const std::string& args :
       {" --cif " + std::string(SGV_TEST_DATA) + "/cifs/graphite-2H_COD1200017.cif --layer -o X.glb",
        " --cif " + std::string(SGV_TEST_DATA) + "/cifs/graphite-2H_COD1200017.cif --layer -o X.svg",
        std::string(" --layer -o X.glb"), std::string(" --layer-group 80 --layer -o X.glb"),
        graphene + " --cells 2,2,2 -o X.glb", graphene + " --layers +wyckoff -o X.glb",
        graphene + " --along a -o X.svg"}) {
    std::string a = args;
    const auto out = dir / ("x" + a.substr(a.rfind('.')));
    std::filesystem::remove(out);
    a.replace(a.find("X."), 1, (dir / "x").string());
    SgvRun r = run_sgv("export" + a);
    EXPECT_NE(r.status, 0) << a;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << a << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << a;
  }
}

}  // namespace
}  // namespace sgv
