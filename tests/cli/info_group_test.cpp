// `sgv info` run as a user would (in process, tests/cli/cli_support.hpp), its JSON parsed with nlohmann-json.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_support.hpp"

namespace {

using sgv::cli_test::run_sgv;
using sgv::cli_test::SgvRun;

using sgv::cli_test::json_of;

TEST(CliInfo, Fd3mHas192OperationsAndTheFields) {
  auto j = json_of("info 227 --json");
  for (const char* f : {"number", "hall_number", "hm", "hall", "setting", "geometric_symbol",
                        "crystal_system", "lattice", "point_group", "generators", "operations", "elements"})
    EXPECT_TRUE(j.contains(f)) << f;
  EXPECT_EQ(j["number"], 227);
  EXPECT_EQ(j["hall_number"], 526);  // a bare number is origin choice 2
  EXPECT_EQ(j["crystal_system"], "cubic");
  EXPECT_EQ(j["lattice"], "F");
  EXPECT_EQ(j["point_group"]["order"], 48);
  for (const char* f : {"hm", "geometric_symbol", "order"}) EXPECT_TRUE(j["point_group"].contains(f)) << f;
  ASSERT_EQ(j["operations"].size(), 192u);
  for (const auto& o : j["operations"])
    for (const char* f : {"xyz", "seitz", "ita", "type", "order", "sense", "axis", "intrinsic", "location"})
      ASSERT_TRUE(o.contains(f)) << f;
  ASSERT_FALSE(j["generators"].empty());
  for (const auto& g : j["generators"]) {
    EXPECT_TRUE(g.contains("versor"));
    EXPECT_TRUE(g.contains("xyz"));
  }
  EXPECT_FALSE(j["elements"].empty());
  bool d_glide = false;
  for (const auto& e : j["elements"]) d_glide = d_glide || (e["kind"] == "glide" && e["symbol"] == "d");
  EXPECT_TRUE(d_glide);
}

TEST(CliInfo, SpellingsAndHallNumbersAgree) {
  EXPECT_EQ(json_of("info Fd-3m --json")["hall_number"], 526);
  EXPECT_EQ(json_of("info --hall 525 --json")["hall_number"], 525);
  auto p21c = json_of("info 14 --json");
  EXPECT_EQ(p21c["operations"].size(), 4u);
  // -1 centres 27, 2_1 axes 6, c planes 2 in the closed cell (tests/symmetry/elements_enumeration_test.cpp)
  EXPECT_EQ(p21c["elements"].size(), 35u);
  SgvRun text = run_sgv("info 14");
  EXPECT_EQ(text.status, 0);
  EXPECT_NE(text.out.find("No. 14"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("2 (0,1/2,0) 0,y,1/4"), std::string::npos) << text.out;
}

// A Hall symbol that starts with '-' needs no "--" in front (CLI11 alone would read "-F" as an option), in
// any position; an option's value glued to it ("-o/tmp/a b.glb") stays that option's value.
TEST(CliInfo, HallSymbolWithLeadingMinus) {
  EXPECT_EQ(json_of("info '-F 4vw 2vw 3' --json")["hall_number"], 526);
  EXPECT_EQ(json_of("info --json '-P 2ac 2n'")["number"], 62);
  EXPECT_EQ(json_of("info --json -- '-P 2ac 2n'")["number"], 62);  // the old spelling still works
  SgvRun unknown = run_sgv("info '-Q 1'");  // not a Hall symbol: reported as an unknown group, not a crash
  EXPECT_EQ(unknown.status, 1);
  EXPECT_NE(unknown.err.find("'-Q 1'"), std::string::npos) << unknown.err;
  sgv::cli_test::Scratch s("sgv-info-minus");
  const std::string out = (s.dir / "a b.glb").string();
  SgvRun glued = run_sgv("export '-P 1' --layers cell '-o" + out + "'");
  EXPECT_EQ(glued.status, 0) << glued.err;
  EXPECT_TRUE(std::filesystem::exists(out)) << out;
}

TEST(CliInfo, PointAndPlaneGroups) {
  auto pg = json_of("info --point-group m-3m --json");
  EXPECT_EQ(pg["hm"], "m-3m");
  EXPECT_EQ(pg["order"], 48);
  EXPECT_EQ(pg["operations"].size(), 48u);
  EXPECT_TRUE(pg.contains("geometric_symbol"));
  auto p6m = json_of("info --plane-group 17 --json");
  EXPECT_EQ(p6m["operations"].size(), 12u);
  for (const auto& o : p6m["operations"]) {
    std::string xy = o["xyz"].get<std::string>();
    EXPECT_EQ(std::count(xy.begin(), xy.end(), ','), 1) << xy;  // "x,y" form
  }
}

TEST(CliInfo, BadInputGivesOneLineReasonAndFails) {
  for (const char* args : {"info 0", "info 231", "info --hall 531", "info --hall 0", "info Qq-9x",
                           "info --plane-group 18", "info --point-group 7", "info", "info 227 --hall 1"}) {
    SgvRun r = run_sgv(args);
    EXPECT_NE(r.status, 0) << args;
    EXPECT_TRUE(r.out.empty()) << args << ": " << r.out;
    ASSERT_FALSE(r.err.empty()) << args;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << args << ": " << r.err;
  }
  EXPECT_NE(run_sgv("info --hall 531").err.find("531"), std::string::npos);
  EXPECT_NE(run_sgv("info Qq-9x").err.find("Qq-9x"), std::string::npos);
}

}  // namespace
