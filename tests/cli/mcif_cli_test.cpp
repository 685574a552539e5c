// `sgv info --mcif FILE` and `sgv export --mcif FILE` (in process, tests/cli/cli_support.hpp): the magnetic
// group fields against the file's declared BNS number and spglib's magnetic database, each moment in
// Cartesian Bohr magnetons against its length from the crystal-axis components and the cell's angles; bad
// arguments refused in one line, no file written.
#include <gtest/gtest.h>
#include <spglib.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_support.hpp"

namespace {

using sgv::cli_test::run_sgv;
using sgv::cli_test::shell_quote;

std::string data(const std::string& f) {
  return shell_quote(std::string(SGV_TEST_DATA) + "/" + f);
}

TEST(McifCli, InfoJsonHasTheMagneticGroupAndCartesianMoments) {
  // CuO: P_a 2_1/c (14.80) in a monoclinic cell, beta 99.72 degrees; the moment along b
  for (const char* option : {"--mcif", "--cif"}) {
    SCOPED_TRACE(option);
    const nlohmann::json j = sgv::cli_test::json_of("info --json " + std::string(option) + " " +
                                                    data("mcifs/pymatgen/magnetic.example.CuO.mcif"));
    EXPECT_EQ(j.at("declared_bns_number"), "14.80");
    EXPECT_EQ(j.at("bns_number"), "14.80");
    const int uni = j.at("uni_number");
    const SpglibMagneticSpacegroupType t = spg_get_magnetic_spacegroup_type(uni);
    EXPECT_EQ(j.at("bns_number"), t.bns_number);
    EXPECT_EQ(j.at("og_number"), t.og_number);
    EXPECT_EQ(j.at("magnetic_type"), t.type);
    EXPECT_EQ(j.at("time_reversal").size(), j.at("file_operations").size());
    const double beta = 99.72 * M_PI / 180;
    int with_moment = 0, copper = 0;
    for (const auto& a : j.at("atoms")) {
      copper += a.at("element") == "Cu";
      if (!a.contains("moment")) continue;
      ++with_moment;
      EXPECT_EQ(a.at("element"), "Cu");
      const double mx = a["moment"][0], my = a["moment"][1], mz = a["moment"][2];
      // |m|^2 over unit vectors along a, b, c: only a and c are oblique
      const double length2 = mx * mx + my * my + mz * mz + 2 * mx * mz * std::cos(beta);
      double cart2 = 0;
      for (int i = 0; i < 3; ++i)
        cart2 += a["moment_cartesian"][i].get<double>() * a["moment_cartesian"][i].get<double>();
      EXPECT_NEAR(cart2, length2, 1e-9);
      EXPECT_NEAR(std::sqrt(cart2), 0.65, 1e-9);  // the file's one moment, 0.65(3) along b
    }
    EXPECT_GT(with_moment, 0);
    EXPECT_EQ(with_moment, copper);  // the file gives Cu1 a moment, O1 none
  }
}

TEST(McifCli, TextNamesTheGroup) {
  const sgv::cli_test::SgvRun r =
      run_sgv("info --mcif " + data("mcifs/pymatgen/magnetic.ncl.example.GdB4.mcif"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("magnetic group: BNS 127.395 "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("moment"), std::string::npos);
}

TEST(McifCli, BadArgumentsAreRefusedInOneLine) {
  sgv::cli_test::Scratch scratch("sgv-mcif");
  const std::string out = (scratch.dir / "x.glb").string();
  struct Case {
    std::string args, says;
  };
  const Case cases[] = {
      {"info --mcif " + data("cifs/NaCl_halite_COD1000041.cif"), "not a magnetic CIF"},
      {"export --mcif " + data("cifs/NaCl_halite_COD1000041.cif") + " -o " + shell_quote(out),
       "not a magnetic CIF"},
      {"info --cif " + data("cifs/NaCl_halite_COD1000041.cif") + " --mcif " +
           data("mcifs/pymatgen/magnetic.example.CuO.mcif"),
       "--cif and --mcif both name a file"},
      {"info --mcif " + data("mcifs/pymatgen/magnetic.incommensurate.example.Cr.mcif"),
       "incommensurate magnetic structure"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args);
    const sgv::cli_test::SgvRun r = run_sgv(c.args);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(r.out.empty());
  }
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
