// `sgv info --magnetic U` and `sgv list --magnetic` (in process, tests/cli/cli_support.hpp) against spglib's
// magnetic database.
#include <gtest/gtest.h>
#include <spglib.h>

#include <nlohmann/json.hpp>
#include <string>

#include "cli_support.hpp"

namespace {

using sgv::cli_test::run_sgv;

TEST(MagneticCli, ListJsonHasAll1651) {
  const sgv::cli_test::SgvRun r = run_sgv("list --magnetic --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.size(), 1651u);
  for (int u = 1; u <= 1651; ++u) {
    const SpglibMagneticSpacegroupType t = spg_get_magnetic_spacegroup_type(u);
    EXPECT_EQ(j[u - 1].at("uni_number"), u);
    EXPECT_EQ(j[u - 1].at("bns_number"), t.bns_number);
    EXPECT_EQ(j[u - 1].at("og_number"), t.og_number);
    EXPECT_EQ(j[u - 1].at("number"), t.number);
    EXPECT_EQ(j[u - 1].at("type"), t.type);
  }
  const sgv::cli_test::SgvRun text = run_sgv("list --magnetic");
  EXPECT_EQ(text.status, 0);
  EXPECT_NE(text.out.find("P_anma"), std::string::npos);
}

TEST(MagneticCli, InfoByUniBnsAndOgNumber) {
  for (const char* spec : {"548", "62.450", "59.9.486", "P_anma"}) {
    const sgv::cli_test::SgvRun r = run_sgv(std::string("info --json --magnetic ") + spec);
    ASSERT_EQ(r.status, 0) << spec << ": " << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j.at("uni_number"), 548) << spec;
    EXPECT_EQ(j.at("bns_symbol"), "P_anma");
    EXPECT_EQ(j.at("type"), 4);
    EXPECT_EQ(j.at("operations").size(), 16u);
  }
  const sgv::cli_test::SgvRun t = run_sgv("info --magnetic 546");
  ASSERT_EQ(t.status, 0);
  EXPECT_EQ(t.out.rfind("Pn'ma'  (BNS 62.448", 0), 0u) << t.out;
  EXPECT_NE(t.out.find("n' (0,1/2,1/2) 1/4,y,z"), std::string::npos) << t.out;
  const sgv::cli_test::SgvRun grey = run_sgv("info --magnetic 2");
  EXPECT_NE(grey.out.find("grey group"), std::string::npos);
}

}  // namespace
