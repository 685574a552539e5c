// `sgv info` and `sgv export` take the same group arguments (src/cli/group_args.cpp): each good argument of a
// table names the same group in both (expected values from spglib's database and ITA's numbering, not from
// sgv), each bad one is refused by both with the same one-line reason and the same non-zero exit, and export
// then writes no file. Every Hall symbol of the 530 settings, spelled as spglib spells it, is accepted as the
// positional argument of both commands without "--" (the centrosymmetric ones begin with '-') and names its
// own setting.
#include <gtest/gtest.h>
#include <spglib.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_support.hpp"

namespace {

namespace fs = std::filesystem;
using sgv::cli_test::run_sgv_argv;
using sgv::cli_test::Scratch;
using sgv::cli_test::SgvRun;
using sgv::cli_test::slurp;
using Args = std::vector<std::string>;

Args cat(Args a, const Args& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

std::string shown(const Args& a) {
  std::string s;
  for (const auto& w : a) s += (s.empty() ? "'" : " '") + w + "'";
  return s;
}

// spglib's Hall number of a Hall symbol (its own spelling): the first setting with it (three pairs of
// settings of C c c e share theirs, with the same operations: tests/symmetry/group_spec_test.cpp).
int spglib_hall_number(const std::string& hall_symbol) {
  for (int h = 1; h <= 530; ++h)
    if (hall_symbol == spg_get_spacegroup_type(h).hall_symbol) return h;
  return 0;
}

// scenes[0].extras.sgv of an exported .gltf.
nlohmann::json scene_metadata(const fs::path& gltf) {
  return nlohmann::json::parse(slurp(gltf))["scenes"][0]["extras"]["sgv"];
}

struct Good {
  Args args;
  std::string kind;  // the scene's `kind`
  int number;        // within the kind: 1-230, 1-17, 1-32 (ITA Table 3.2.1.2 order)
  int hall_number;   // space groups: spglib's Hall number; else 0
};

TEST(GroupArguments, GoodOnesNameTheSameGroupInInfoAndExport) {
  const int p422 = spglib_hall_number("P 4 2");
  ASSERT_NE(p422, 0);
  ASSERT_EQ(spg_get_spacegroup_type(p422).number, 89);
  const std::vector<Good> table = {
      {{"227"}, "space group", 227, 526},  // a bare number: the standard setting, origin choice 2
      {{"227:1"}, "space group", 227, 525},
      {{"146:R"}, "space group", 146, 434},
      {{"Fd-3m"}, "space group", 227, 526},
      {{"F d -3 m"}, "space group", 227, 526},
      {{"F 41/d -3 2/m"}, "space group", 227, 526},
      {{"pnma"}, "space group", 62, 292},
      {{"-F 4vw 2vw 3"}, "space group", 227, 526},
      {{"-P 2ac 2n"}, "space group", 62, 292},
      {{"P 4 2"}, "space group", 89, p422},  // the Hall symbol of P 4 2 2, not the HM symbol P 4_2
      {{"F43 {aT(0,1/4,1/4),b,c} @(0,1/4,0) :2"}, "space group", 227, 526},  // docs/geometric-symbols.md
      {{"--hall", "1"}, "space group", 1, 1},
      {{"--hall", "530"}, "space group", 230, 530},
      {{"--point-group", "m-3m"}, "point group", 32, 0},
      {{"--point-group", "-4m2"}, "point group", 14, 0},
      {{"--point-group", "312"}, "point group", 18, 0},
      {{"--point-group", "43"}, "point group", 32, 0},     // the geometric symbol of m-3m
      {{"--point-group", "geo:4"}, "point group", 13, 0},  // 4mm
      {{"--plane-group", "17"}, "plane group", 17, 0},
      {{"--plane-group", "p2mg"}, "plane group", 7, 0},
      {{"--plane-group", "cmm"}, "plane group", 9, 0},
  };
  Scratch s("sgv-group-args");
  for (const Good& g : table) {
    SCOPED_TRACE(shown(g.args));
    ASSERT_EQ(spg_get_spacegroup_type(g.hall_number ? g.hall_number : 1).number,
              g.hall_number ? g.number : 1);
    SgvRun info = run_sgv_argv(cat({"info", "--json"}, g.args));
    ASSERT_EQ(info.status, 0) << info.err;
    EXPECT_EQ(info.err, "");
    const nlohmann::json j = nlohmann::json::parse(info.out);
    const fs::path out = s.dir / "out.gltf";
    SgvRun exp = run_sgv_argv(cat({"export", "--layers", "cell", "-o", out.string()}, g.args));
    ASSERT_EQ(exp.status, 0) << exp.err;
    EXPECT_EQ(exp.out + exp.err, "");
    const nlohmann::json m = scene_metadata(out);
    EXPECT_EQ(m["kind"], g.kind);
    EXPECT_EQ(j["number"], g.number);
    EXPECT_EQ(m["number"], g.number);
    EXPECT_EQ(m["hm"], j["hm"]);
    if (g.kind == "space group") {
      EXPECT_EQ(j["hall_number"], g.hall_number);
      EXPECT_EQ(m["hall_number"], g.hall_number);
    }
    fs::remove_all(s.dir);
    fs::create_directories(s.dir);
  }
}

TEST(GroupArguments, BadOnesAreRefusedAlikeByInfoAndExport) {
  Scratch s("sgv-group-args");
  const std::string cif = (s.dir / "absent.cif").string();
  const std::vector<Args> table = {
      {"0"},
      {"231"},
      {"Q m -3 m"},
      {"227:9"},
      {"P 21/c 1 1 1 1 1"},
      {"-P 2ac 2ab 9x"},
      {"-Q 1"},
      {"-P"},
      {"@@!!"},
      {""},
      {"--hall", "0"},
      {"--hall", "531"},
      {"--hall", "-3"},
      {"--hall", "abc"},
      {"--hall", "1.5"},
      {"--hall", "1", "--hall", "2"},
      {"--point-group", "m-5m"},
      {"--point-group", ""},
      {"--point-group", "5"},
      {"--plane-group", "18"},
      {"--plane-group", "0"},
      {"--plane-group", "p5"},
      {"--plane-group", ""},
      {"--point-group"},
      {},
      {"227", "228"},
      {"227", "--hall", "1"},
      {"--point-group", "m-3m", "--plane-group", "1"},
      {"--hall", "1", "--plane-group", "1"},
      {"227", "--cif", cif},
  };
  const fs::path out_dir = s.dir / "out";
  fs::create_directories(out_dir);
  for (const Args& a : table) {
    SCOPED_TRACE(shown(a));
    SgvRun info = run_sgv_argv(cat({"info"}, a));
    SgvRun exp = run_sgv_argv(cat({"export", "-o", (out_dir / "out.glb").string()}, a));
    EXPECT_NE(info.status, 0);
    EXPECT_EQ(exp.status, info.status);
    EXPECT_EQ(exp.err, info.err);
    EXPECT_EQ(info.out + exp.out, "");
    EXPECT_EQ(info.err.rfind("sgv: ", 0), 0u) << info.err;
    EXPECT_EQ(info.err.find('\n'), info.err.size() - 1) << "not one line: " << info.err;
    EXPECT_TRUE(fs::is_empty(out_dir)) << "export wrote a file";
  }
}

// The 530 Hall symbols as spglib spells them, each as the positional argument of `info` and of `export` (in
// front of the options or behind them), in four shards for ctest -j. Every one has a blank; 220 begin with
// '-'.
class EveryHallSymbol : public ::testing::TestWithParam<int> {};

TEST_P(EveryHallSymbol, IsAcceptedWithoutDashDashAndNamesItsOwnSetting) {
  Scratch s("sgv-hall-positional");
  const fs::path out = s.dir / "out.gltf";
  int leading_minus = 0;
  for (int h = GetParam(); h <= 530; h += 4) {
    const std::string hall = spg_get_spacegroup_type(h).hall_symbol;
    SCOPED_TRACE(std::to_string(h) + " '" + hall + "'");
    const int want = spglib_hall_number(hall);  // h but for the second of a pair that shares its symbol
    leading_minus += hall[0] == '-';
    const bool first = h % 2 == 0;
    SgvRun info = run_sgv_argv(first ? Args{"info", hall, "--json"} : Args{"info", "--json", hall});
    ASSERT_EQ(info.status, 0) << info.err;
    EXPECT_EQ(nlohmann::json::parse(info.out)["hall_number"], want);
    SgvRun exp = run_sgv_argv(first ? Args{"export", hall, "--layers", "cell", "-o", out.string()}
                                    : Args{"export", "--layers", "cell", "-o", out.string(), hall});
    ASSERT_EQ(exp.status, 0) << exp.err;
    EXPECT_EQ(scene_metadata(out)["hall_number"], want);
  }
  EXPECT_GT(leading_minus, 20);  // the centrosymmetric settings are among them
}

INSTANTIATE_TEST_SUITE_P(Shards, EveryHallSymbol, ::testing::Values(1, 2, 3, 4));

}  // namespace
