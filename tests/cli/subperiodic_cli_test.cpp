// `sgv info --layer-group/--rod-group/--frieze-group` and `sgv list --layer/--rod/--frieze`, run as a user
// would (in process, cli_support.hpp); the expected operations are ITE's as Bilbao lists them.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "cli_support.hpp"

namespace {

using sgv::cli_test::run_sgv;
using sgv::cli_test::SgvRun;

using sgv::cli_test::json_of;

std::set<std::string> xyz_of(const nlohmann::json& j) {
  std::set<std::string> s;
  for (const auto& o : j["operations"]) s.insert(o["xyz"].get<std::string>());
  return s;
}

TEST(CliSubperiodic, LayerGroupP4mmmByNumberAndSymbol) {
  const auto j = json_of("info --layer-group 'p 4/m m m' --json");
  for (const char* f : {"number", "hm", "kind", "geometric_symbol", "generators", "operations", "elements"})
    EXPECT_TRUE(j.contains(f)) << f;
  EXPECT_EQ(j["number"], 61);
  EXPECT_EQ(j["hm"], "p 4/m m m");
  EXPECT_EQ(j["kind"], "layer group");
  EXPECT_EQ(j["space_group_number"], 123);
  EXPECT_EQ(j["operations"].size(), 16u);
  for (const auto& o : j["operations"])
    for (const char* f : {"xyz", "seitz", "ita", "type"}) ASSERT_TRUE(o.contains(f)) << f;
  EXPECT_EQ(json_of("info --layer-group 61 --json")["hm"], "p 4/m m m");
  // the elements of one cell lie in the layer or cross it: no inversion centre off z = 0
  for (const auto& e : j["elements"])
    if (e["kind"] == "inversion") {
      EXPECT_EQ(e["location"]["point"][2], 0) << e["label"];
    }
}

TEST(CliSubperiodic, RodGroupP63mcHasItsScrewAndNoTranslationAcrossTheRod) {
  const auto j = json_of("info --rod-group 'p 6_3 m c' --json");
  EXPECT_EQ(j["number"], 70);
  EXPECT_EQ(j["kind"], "rod group");
  // Bilbao's general position of rod group 70 (tests/data/subperiodic/crystalline/rod/70.csv)
  const std::set<std::string> ite = {"x,y,z",        "-y,x-y,z",    "-x+y,-x,z",    "-x,-y,z+1/2",
                                     "y,-x+y,z+1/2", "x-y,x,z+1/2", "-y,-x,z",      "-x+y,y,z",
                                     "x,x-y,z",      "y,x,z+1/2",   "x-y,-y,z+1/2", "-x,-x+y,z+1/2"};
  EXPECT_EQ(xyz_of(j), ite);
  bool screw = false;
  for (const auto& e : j["elements"]) screw = screw || e["symbol"] == "6_3";
  EXPECT_TRUE(screw);
}

TEST(CliSubperiodic, FriezeGroupP1m1) {
  const auto j = json_of("info --frieze-group 'p 1 m 1' --json");
  EXPECT_EQ(j["number"], 3);
  EXPECT_EQ(j["kind"], "frieze group");
  EXPECT_EQ(xyz_of(j), (std::set<std::string>{"x,y,z", "-x,y,z"}));
  SgvRun text = run_sgv("info --frieze-group 7");
  EXPECT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("frieze group 7 p 2 m g"), std::string::npos) << text.out;
}

TEST(CliSubperiodic, ListsEachKind) {
  EXPECT_EQ(json_of("list --layer --json").size(), 80u);
  EXPECT_EQ(json_of("list --rod --json").size(), 75u);
  const auto f = json_of("list --frieze --json");
  ASSERT_EQ(f.size(), 7u);
  EXPECT_EQ(f[6]["hm"], "p 2 m g");
  SgvRun text = run_sgv("list --rod");
  EXPECT_EQ(text.status, 0);
  EXPECT_NE(text.out.find("p 4_1 2 2"), std::string::npos) << text.out;
  EXPECT_NE(run_sgv("list --layer --rod").status, 0);
}

TEST(CliSubperiodic, BadInputIsOneLineAndNonZero) {
  for (const char* args :
       {"info --layer-group 81", "info --rod-group p4/n", "info --frieze-group p3",
        "info --layer-group 61 --rod-group 1", "info 227 --layer-group 1", "info --layer-group 80 --layer"}) {
    SgvRun r = run_sgv(args);
    EXPECT_NE(r.status, 0) << args;
    EXPECT_TRUE(r.out.empty()) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
  }
}

// Wyckoff positions of a layer and a rod group (the full check against PyXtal is in tests/symmetry):
// graphene's p 6/m m m has the carbon site 2b -6m2 at 1/3,2/3,0 (ITE; 2c in P6/mmm, whose 2b 0,0,1/2 the
// layer lacks).
TEST(CliSubperiodic, WyckoffPositions) {
  const auto j = json_of("info --layer-group 'p 6/m m m' --json");
  ASSERT_TRUE(j.contains("wyckoff"));
  EXPECT_EQ(j["wyckoff"][0]["site_symmetry"], "6/mmm");
  EXPECT_EQ(j["wyckoff"][1]["letter"], "b");
  EXPECT_EQ(j["wyckoff"][1]["multiplicity"], 2);
  EXPECT_EQ(j["wyckoff"][1]["site_symmetry"], "-6m2");
  EXPECT_EQ(j["wyckoff"][1]["coordinates"][0], "1/3,2/3,0");
  EXPECT_EQ(j["wyckoff"].back()["multiplicity"], 24);
  SgvRun text = run_sgv("info --rod-group 'p 4_1 2 2' --wyckoff");
  EXPECT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("4 a  .2.      (x,0,0)"), std::string::npos) << text.out;
}

// The frieze groups' positions (checked point by point against their layer groups' in tests/symmetry): p 2 m
// g has 2a on the 2-fold points 0,0 and 1/2,0, 2b on the mirror at x = 1/4, the general position 4c; the
// coordinates lie in z = 0.
TEST(CliSubperiodic, FriezeWyckoffPositions) {
  const auto j = json_of("info --frieze-group 'p 2 m g' --json");
  ASSERT_TRUE(j.contains("wyckoff"));
  const auto& w = j["wyckoff"];
  ASSERT_EQ(w.size(), 3u);
  EXPECT_EQ(w[0]["multiplicity"], 2);
  EXPECT_EQ(w[0]["coordinates"], (nlohmann::json{"0,0,0", "1/2,0,0"}));
  EXPECT_EQ(w[1]["coordinates"][0], "1/4,y,0");
  EXPECT_EQ(w[2]["letter"], "c");
  EXPECT_EQ(w[2]["multiplicity"], 4);
  SgvRun text = run_sgv("info --frieze-group 3 --wyckoff");
  EXPECT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("(1/2,y,0)"), std::string::npos) << text.out;
}

// `sgv export` of a subperiodic group: the scene's kind, number and cells, and its counts along the
// lattice only; bad cell counts, the wyckoff layer and a rod's .svg are refused in one line without a file.
TEST(CliSubperiodic, ExportWritesEachKind) {
  const auto dir = std::filesystem::temp_directory_path() / "sgv_subperiodic_export";
  std::filesystem::create_directories(dir);
  struct Case {
    const char* args;
    const char* kind;
    int number;
    std::array<int, 3> cells;
  };
  for (const Case& c : {Case{"--layer-group 80 --cells 4,4", "layer group", 80, {4, 4, 1}},
                        Case{"--layer-group 'p -6 m 2'", "layer group", 78, {2, 2, 1}},
                        Case{"--rod-group 'p 4_1' --cells 6", "rod group", 24, {1, 1, 6}},
                        Case{"--frieze-group 7", "frieze group", 7, {4, 1, 1}}}) {
    const auto out = dir / "x.gltf";
    std::filesystem::remove(out);
    SgvRun r = run_sgv(std::string("export ") + c.args + " -o " + out.string());
    ASSERT_EQ(r.status, 0) << c.args << ": " << r.err;
    const auto gltf = nlohmann::json::parse(sgv::cli_test::slurp(out));
    const auto& sgv = gltf["scenes"][0]["extras"]["sgv"];
    EXPECT_EQ(sgv["kind"], c.kind) << c.args;
    EXPECT_EQ(sgv["number"], c.number) << c.args;
    EXPECT_EQ(sgv["cells"], nlohmann::json(c.cells)) << c.args;
  }
  const auto svg = dir / "x.svg";
  for (const char* args : {"--layer-group 80", "--frieze-group 5"}) {
    std::filesystem::remove(svg);
    SgvRun r = run_sgv(std::string("export ") + args + " -o " + svg.string());
    EXPECT_EQ(r.status, 0) << args << ": " << r.err;
    EXPECT_TRUE(std::filesystem::exists(svg)) << args;
  }
}

TEST(CliSubperiodic, BadExportIsOneLineWithoutAFile) {
  const auto dir = std::filesystem::temp_directory_path() / "sgv_subperiodic_refused";
  std::filesystem::create_directories(dir);
  for (const char* args :
       {"--rod-group 24 --cells 4,4,4 -o X.glb", "--rod-group 24 --cells 2,2 -o X.glb",
        "--layer-group 80 --cells 4,4,4 -o X.glb", "--frieze-group 1 --cells 3,1 -o X.usda",
        "--layer-group 80 --cells 0,4 -o X.glb", "--layer-group 80 --layers +wyckoff -o X.glb",
        "--rod-group 24 -o X.svg", "--layer-group 80 --along a -o X.svg"}) {
    std::string a = args;
    const auto out = dir / ("x" + a.substr(a.rfind('.')));
    std::filesystem::remove(out);
    a.replace(a.find("X."), 1, (dir / "x").string());
    SgvRun r = run_sgv("export " + a);
    EXPECT_NE(r.status, 0) << a;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << a << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << a;
  }
}

}  // namespace
