// The JSON of `sgv info`: field names and values for operations and elements, on a group whose operations
// come from spglib (so this test does not depend on the versor closure).
#include <gtest/gtest.h>

extern "C" {
#include <spglib.h>
}

#include <cmath>

#include "sgv/symmetry/symmetry_json.hpp"

namespace sgv {
namespace {

SpaceGroup from_spglib(int hall) {
  SpaceGroup g;
  SpglibSpacegroupType t = spg_get_spacegroup_type(hall);
  g.setting = {t.number, hall, t.international, t.international_full, t.hall_symbol, t.choice};
  g.lattice = t.international[0];
  g.point_group_hm = t.pointgroup_international;
  int rot[192][3][3];
  double tr[192][3];
  int n = spg_get_symmetry_from_database(rot, tr, hall);
  for (int k = 0; k < n; ++k) {
    Operation o;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) o.op.rot[i][j] = rot[k][i][j];
      o.op.tran[i] = static_cast<int>(std::lround(tr[k][i] * kDen));
    }
    o.op = o.op.wrapped();
    g.operations.push_back(o);
  }
  return g;
}

TEST(ElementsJson, Fd3mOperationsAndElements) {
  nlohmann::json j = space_group_json(from_spglib(526));
  for (const char* f : {"number", "hall_number", "hm", "hall", "setting", "geometric_symbol",
                        "crystal_system", "lattice", "point_group", "generators", "operations", "elements"})
    EXPECT_TRUE(j.contains(f)) << f;
  EXPECT_EQ(j["number"], 227);
  EXPECT_EQ(j["hall_number"], 526);
  EXPECT_EQ(j["point_group"]["order"], 48);
  ASSERT_EQ(j["operations"].size(), 192u);
  bool found = false;
  for (const auto& o : j["operations"]) {
    for (const char* f : {"xyz", "seitz", "ita", "type", "order", "sense", "axis", "intrinsic", "location"})
      ASSERT_TRUE(o.contains(f)) << f;
    if (o["type"] == "1" || o["type"] == "-1") {
      EXPECT_TRUE(o["axis"].is_null());
    }
    if (o["xyz"] == "-y,x+1/4,z+1/4") {  // ITA 227 origin 2: 4+(0,0,1/4) -1/8,1/8,z
      found = true;
      EXPECT_EQ(o["ita"], "4+(0,0,1/4) -1/8,1/8,z");
      EXPECT_EQ(o["type"], "4");
      EXPECT_EQ(o["sense"], "+");
      EXPECT_EQ(o["axis"], nlohmann::json::array({0, 0, 1}));
      EXPECT_EQ(o["intrinsic"], nlohmann::json::array({0, 0, "1/4"}));
      EXPECT_EQ(o["location"]["kind"], "line");
      EXPECT_EQ(o["location"]["point"], nlohmann::json::array({"-1/8", "1/8", 0}));
      EXPECT_EQ(o["location"]["direction"], nlohmann::json::array({0, 0, 1}));
      EXPECT_EQ(o["seitz"], "{4+001|0 1/4 1/4}");
    }
    if (o["type"] == "-1") {
      EXPECT_EQ(o["location"]["kind"], "point");
    }
  }
  EXPECT_TRUE(found);
  ASSERT_EQ(j["elements"].size(), 514u);
  for (const auto& e : j["elements"]) {
    for (const char* f : {"kind", "symbol", "label", "operations", "location", "clip"})
      ASSERT_TRUE(e.contains(f)) << f;
    EXPECT_FALSE(e["operations"].empty());
    if (e["kind"] == "mirror" || e["kind"] == "glide") {
      EXPECT_EQ(e["clip"]["kind"], "polygon");
      EXPECT_GE(e["clip"]["vertices"].size(), 3u);
      EXPECT_TRUE(e["location"].contains("normal"));
    }
  }
}

TEST(ElementsJson, FractionsAreStringsIntegersNumbers) {
  EXPECT_EQ(fraction_json(Rational(0)), nlohmann::json(0));
  EXPECT_EQ(fraction_json(Rational(-3, 8)), nlohmann::json("-3/8"));
  EXPECT_EQ(location_json(Location{}), (nlohmann::json{{"kind", "none"}}));
}

}  // namespace
}  // namespace sgv
