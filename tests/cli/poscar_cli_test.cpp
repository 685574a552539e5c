// `sgv info --poscar F`, `sgv export --poscar F`, POSCAR names given to --cif and to `sgv batch` (the
// reader itself is checked in tests/structure/poscar_test.cpp), and the one-line refusals.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "cli_support.hpp"

namespace sgv {
namespace {

using sgv::cli_test::json_of;
using sgv::cli_test::run_sgv;
using sgv::cli_test::Scratch;
using sgv::cli_test::SgvRun;
using sgv::cli_test::spit;

const std::string kPoscar = std::string(SGV_TEST_DATA) + "/poscar/";
const std::string kLayers = std::string(SGV_TEST_DATA) + "/layers/";

TEST(CliPoscar, InfoGivesTheSpaceGroupSpglibFinds) {
  const auto j = json_of("info --poscar " + kPoscar + "pymatgen/POSCAR --json");
  EXPECT_EQ(j["number"], 1);  // the file's own symmetry: none
  EXPECT_EQ(j["spglib"]["number"], 62);
  EXPECT_EQ(j["spglib"]["hm"], "P n m a");
  // a POSCAR name given to --cif is read as a POSCAR
  const auto hcp = json_of("info --cif " + kPoscar + "pymatgen/POSCAR_hcp --json");
  EXPECT_EQ(hcp["spglib"]["number"], 194);
  SgvRun text = run_sgv("info --cif " + kPoscar + "pymatgen/POSCAR_MnO");
  EXPECT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("spglib finds in the atoms: space group 225 F m -3 m"), std::string::npos)
      << text.out;
  // a CIF gets no `spglib` (its own symmetry is the file's)
  EXPECT_FALSE(json_of("info --cif " + kLayers + "standata/MoS2-2dm-3150.cif --json").contains("spglib"));
}

// The monolayer POSCARs give the layer groups their CIFs give.
TEST(CliPoscar, MonolayerPoscarsAsTheirLayerGroups) {
  for (const char* stem : {"graphene-2dm-3993", "MoS2-2dm-3150", "hBN-2dm-4991"}) {
    const auto p = json_of("info --poscar " + kPoscar + "standata/" + stem + ".poscar --layer --json");
    const auto c = json_of("info --cif " + kLayers + "standata/" + stem + ".cif --layer --json");
    EXPECT_EQ(p["layer"]["number"], c["layer"]["number"]) << stem;
    EXPECT_EQ(p["layer"]["hm"], c["layer"]["hm"]) << stem;
    EXPECT_EQ(p["spglib"]["number"], p["layer"]["space_group_number"]) << stem;
  }
  EXPECT_EQ(json_of("info --cif " + kPoscar +
                    "standata/graphene-2dm-3993.poscar --layer --json")["layer"]["number"],
            80);
  EXPECT_EQ(
      json_of("info --poscar " + kPoscar + "standata/MoS2-2dm-3150.poscar --layer --json")["layer"]["number"],
      78);
}

TEST(CliPoscar, ExportDrawsTheLayer) {
  Scratch dir("sgv-poscar");
  const auto out = dir.dir / "mos2.gltf";
  SgvRun r =
      run_sgv("export --poscar " + kPoscar + "standata/MoS2-2dm-3150.poscar --layer -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto gltf = nlohmann::json::parse(cli_test::slurp(out));
  const auto& sgv = gltf["scenes"][0]["extras"]["sgv"];
  EXPECT_EQ(sgv["kind"], "layer group");
  EXPECT_EQ(sgv["number"], 78);
  EXPECT_EQ(sgv["periodic"], nlohmann::json({true, true, false}));
}

// `sgv batch` takes a POSCAR named on the command line as an input (not as a list of paths).
TEST(CliPoscar, BatchTakesANamedPoscar) {
  Scratch dir("sgv-poscar-batch");
  SgvRun r =
      run_sgv("batch " + kPoscar + "pymatgen/POSCAR_bcc --format json -o " + (dir.dir / "out").string());
  ASSERT_EQ(r.status, 0) << r.err;
  bool found = false;
  for (const auto& e : std::filesystem::directory_iterator(dir.dir / "out"))
    if (e.path().extension() == ".json" && e.path().filename().string().rfind("POSCAR_bcc", 0) == 0) {
      const auto j = nlohmann::json::parse(cli_test::slurp(e.path()));
      EXPECT_EQ(j["atoms"].size(), 2u);
      found = true;
    }
  EXPECT_TRUE(found);
}

TEST(CliPoscar, BadInputIsOneLineAndWritesNothing) {
  Scratch dir("sgv-poscar-bad");
  const std::string head = "x\n1.0\n4 0 0\n0 4 0\n0 0 4\n";
  struct Case {
    const char* name;
    std::string text, why;
  };
  for (const Case& c : {Case{"POSCAR_nocounts", head + "Si\nDirect\n0 0 0\n", "counts"},
                        Case{"short.vasp", head + "Si\n3\nDirect\n0 0 0\n0.5 0 0\n", "3 atoms counted"},
                        Case{"CONTCAR", head + "Si\n1\nDirect\n0 x 0\n", "not a number"},
                        Case{"vasp4.poscar", head + "1\nDirect\n0 0 0\n", "no element names"}}) {
    const auto in = dir.dir / c.name;
    spit(in, c.text);
    for (const std::string& args : {"info --poscar " + in.string(), "info --cif " + in.string() + " --json",
                                    "export --poscar " + in.string() + " -o " + (dir.dir / "x.glb").string(),
                                    "export --cif " + in.string() + " -o " + (dir.dir / "x.html").string()}) {
      SgvRun r = run_sgv(args);
      EXPECT_NE(r.status, 0) << args;
      EXPECT_TRUE(r.out.empty()) << args;
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
      EXPECT_NE(r.err.find(c.why), std::string::npos) << args << ": " << r.err;
      EXPECT_NE(r.err.find(in.string()), std::string::npos) << args << ": " << r.err;
    }
    EXPECT_FALSE(std::filesystem::exists(dir.dir / "x.glb"));
    EXPECT_FALSE(std::filesystem::exists(dir.dir / "x.html"));
  }
  for (const std::string& args :
       {"info --poscar " + kPoscar + "pymatgen/POSCAR --cif " + kLayers + "standata/MoS2-2dm-3150.cif",
        "info --poscar " + kPoscar + "pymatgen/POSCAR --block x",
        "info --poscar " + kPoscar + "nonexistent"}) {
    SgvRun r = run_sgv(args);
    EXPECT_NE(r.status, 0) << args;
    EXPECT_TRUE(r.out.empty()) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
  }
}

}  // namespace
}  // namespace sgv
