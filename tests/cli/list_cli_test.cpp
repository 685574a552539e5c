// `sgv list [--json]` (in process, tests/cli/cli_support.hpp): all 530 settings, the documented field names,
// values from spglib's spg_get_spacegroup_type.
#include <gtest/gtest.h>
#include <spglib.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_support.hpp"

namespace {

std::string run_stdout(const std::string& args, int* status) {
  sgv::cli_test::SgvRun r = sgv::cli_test::run_sgv(args);
  *status = r.status;
  return r.out;
}

TEST(ListCli, Json) {
  int status = -1;
  nlohmann::json j = nlohmann::json::parse(run_stdout("list --json", &status));
  EXPECT_EQ(status, 0);
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(j.size(), 530u);
  for (int h = 1; h <= 530; ++h) {
    const nlohmann::json& e = j[h - 1];
    SpglibSpacegroupType t = spg_get_spacegroup_type(h);
    EXPECT_EQ(e.at("number"), t.number);
    EXPECT_EQ(e.at("hall_number"), h);
    EXPECT_EQ(e.at("hall"), t.hall_symbol);
    EXPECT_TRUE(e.at("hm").is_string());
    EXPECT_FALSE(e.at("geometric_symbol").get<std::string>().empty());
    EXPECT_EQ(e.size(), 5u);
  }
  EXPECT_EQ(j[525]["hm"], "F d -3 m");
  EXPECT_EQ(j[525]["geometric_symbol"], "F43 {aT(0,1/4,1/4),b,c} @(0,1/4,0) :2");
}

TEST(ListCli, Text) {
  int status = -1;
  std::istringstream in(run_stdout("list", &status));
  EXPECT_EQ(status, 0);
  std::string line;
  int n = 0;
  std::getline(in, line);
  EXPECT_NE(line.find("geometric_symbol"), std::string::npos);
  std::size_t geo_col = line.find("geometric_symbol");
  while (std::getline(in, line)) {
    ++n;
    EXPECT_GE(line.size(), geo_col) << line;  // aligned columns
  }
  EXPECT_EQ(n, 530);
}

}  // namespace
