// `sgv info --cif F --layer`: the layer group of a monolayer cell (the identification itself is checked in
// tests/structure/layer_test.cpp), and the one-line refusal of what is not one slab.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "cli_support.hpp"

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

}  // namespace
}  // namespace sgv
