// `sgv export ... -o F.svg`: ITA's diagrams. Expected places come from ITA's operation listings and from the
// crystal structures, not from sgv's output.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "cli_support.hpp"

namespace {

namespace fs = std::filesystem;

fs::path temp_svg(const std::string& name) {
  return fs::temp_directory_path() / ("sgv_svg_" + std::to_string(::getpid()) + "_" + name + ".svg");
}

std::string export_svg(const std::string& what, const std::string& extra = "") {
  fs::path out = temp_svg("ok");
  sgv::cli_test::SgvRun r = sgv::cli_test::run_sgv("export " + what + " " + extra + " -o " + out.string());
  EXPECT_EQ(r.status, 0) << what << ": " << r.err;
  std::ifstream f(out);
  std::string text((std::istreambuf_iterator<char>(f)), {});
  fs::remove(out);
  return text;
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

TEST(SvgExport, GroupAlongC) {
  // P4_2/mnm (136), ITA: 4_2 axes at 0,1/2,z and 1/2,0,z; mirrors x,x,z; 16 general positions
  std::string svg = export_svg("136");
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("data-sgv-along=\"c\""), std::string::npos);
  EXPECT_NE(svg.find("data-sgv-symbol=\"4_2\" data-sgv-ops=\"4+(0,0,1/2) 0,1/2,z"), std::string::npos);
  EXPECT_NE(svg.find("data-sgv-kind=\"mirror\" data-sgv-symbol=\"m\" data-sgv-ops=\"m  x,x,z\""),
            std::string::npos);
  EXPECT_EQ(count(svg, "data-sgv-handed="), 16);
}

TEST(SvgExport, AlongA) {
  // Pnma (62), ITA: (4) 2(1/2,0,0) x,1/4,1/4: seen end-on along a at y = z = 1/4 (drawn coordinates y, z)
  std::string svg = export_svg("62", "--along a");
  EXPECT_NE(svg.find("data-sgv-along=\"a\""), std::string::npos);
  EXPECT_TRUE(
      std::regex_search(svg, std::regex("data-sgv-symbol=\"2_1\" data-sgv-ops=\"2 \\(1/2,0,0\\) x,1/4,1/4\" "
                                        "data-sgv-at=\"1/4,1/4\"")));
}

TEST(SvgExport, StructureAtoms) {
  // rock salt: 4 Na and 4 Cl in the conventional cell, Fm-3m: 192 operations, 192 general positions
  std::string svg = export_svg("--cif " + std::string(SGV_TEST_DATA) + "/cifs/NaCl_halite_COD1000041.cif");
  EXPECT_EQ(count(svg, "data-sgv-atom="), 8);
  EXPECT_EQ(count(svg, "data-sgv-handed="), 192);
}

TEST(SvgExport, OperationsAsTriplets) {
  // P2_1/c (14), ITA's general position: (2) -x,y+1/2,-z+1/2 is 2(0,1/2,0) 0,y,1/4; (3) -x,-y,-z is -1 at
  // 0,0,0; (4) x,-y+1/2,z+1/2 is c x,1/4,z. The image of the general point x,y,z under each carries its
  // triplet.
  std::string svg = export_svg("14");
  EXPECT_NE(svg.find("data-sgv-ops=\"2 (0,1/2,0) 0,y,1/4\" data-sgv-xyz=\"-x,y+1/2,-z+1/2\""),
            std::string::npos);
  EXPECT_NE(svg.find("data-sgv-ops=\"-1  0,0,0\" data-sgv-xyz=\"-x,-y,-z\""), std::string::npos);
  EXPECT_NE(svg.find("data-sgv-ops=\"c  x,1/4,z\" data-sgv-xyz=\"x,-y+1/2,z+1/2\""), std::string::npos);
  EXPECT_NE(svg.find("data-sgv-handed=\"+\" data-sgv-xyz=\"x,y,z\""), std::string::npos);
  EXPECT_NE(svg.find("data-sgv-handed=\"+\" data-sgv-xyz=\"-x,y+1/2,-z+1/2\""), std::string::npos);
  EXPECT_NE(svg.find("data-sgv-handed=\"-\" data-sgv-xyz=\"-x,-y,-z\""), std::string::npos);
  EXPECT_NE(svg.find("data-sgv-handed=\"-\" data-sgv-xyz=\"x,-y+1/2,z+1/2\""), std::string::npos);
  EXPECT_EQ(count(svg, "data-sgv-handed="), 4);
}

TEST(SvgExport, PageCarriesTheDiagramUnlessTurnedOff) {
  // `sgv export 14 -o F.html`: the page carries the same SVG as `-o F.svg`; --no-diagram leaves it out; pages
  // of other kinds of groups have none.
  auto page = [](const std::string& what) {
    fs::path out = temp_svg("page").replace_extension(".html");
    sgv::cli_test::SgvRun r = sgv::cli_test::run_sgv("export " + what + " -o " + out.string());
    EXPECT_EQ(r.status, 0) << what << ": " << r.err;
    std::ifstream f(out);
    std::string text((std::istreambuf_iterator<char>(f)), {});
    fs::remove(out);
    return text;
  };
  const std::string svg = export_svg("14");
  EXPECT_NE(page("14").find("<script type=\"image/svg+xml\" id=\"sgv-diagram\">" + svg), std::string::npos);
  EXPECT_EQ(page("14 --no-diagram").find("id=\"sgv-diagram\""), std::string::npos);
  EXPECT_EQ(page("--point-group 4/m").find("id=\"sgv-diagram\""), std::string::npos);
  const std::string quartz =
      page("--cif " + std::string(SGV_TEST_DATA) + "/cifs/alpha-quartz_P3121_COD1526860.cif");
  EXPECT_NE(quartz.find("id=\"sgv-diagram\""), std::string::npos);
  EXPECT_EQ(count(quartz, "data-sgv-atom="), count(export_svg("--cif " + std::string(SGV_TEST_DATA) +
                                                              "/cifs/alpha-quartz_P3121_COD1526860.cif"),
                                                   "data-sgv-atom="));
}

TEST(SvgExport, BadInputWritesNothing) {
  fs::path out = temp_svg("bad");
  for (const std::string& args : {std::string("export 14 --along q -o "), std::string("export x -o "),
                                  std::string("export --point-group 4/m -o ")}) {
    sgv::cli_test::SgvRun r = sgv::cli_test::run_sgv(args + out.string());
    EXPECT_NE(r.status, 0) << args;
    EXPECT_FALSE(r.err.empty()) << args;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
  sgv::cli_test::SgvRun r =
      sgv::cli_test::run_sgv("export 14 --along a -o " + temp_svg("x").replace_extension(".glb").string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("--along"), std::string::npos);
}

}  // namespace
