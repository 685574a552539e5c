// The 32 point groups and the 10 plane point groups from geometric symbols, and the 17 plane groups, against
// the International Tables (orders) and spglib (the rotations of a representative space group; the operations
// of a space-group setting whose operations all keep z).
#include <gtest/gtest.h>
#include <spglib.h>

#include <map>

#include "sgv/symmetry/plane_group.hpp"
#include "sgv/symmetry/point_group.hpp"
#include "spglib_support.hpp"

namespace sgv {
namespace {

std::set<IMat3> rotations(const std::vector<Operation>& ops) {
  std::set<IMat3> r;
  for (const Operation& o : ops) r.insert(o.op.rot);
  return r;
}

TEST(PointGroup, All32) {
  // ITA Table 3.2.3.2: HM, order, geometric symbol (reference/geometric-symbols.md)
  const std::vector<std::tuple<const char*, int, const char*>> expect = {
      {"1", 1, "1~"},     {"-1", 2, "(22)~"},  {"2", 2, "2~"},     {"m", 2, "1"},       {"2/m", 4, "2~2"},
      {"222", 4, "2~2~"}, {"mm2", 4, "2"},     {"mmm", 8, "22"},   {"4", 4, "4~"},      {"-4", 4, "(42)~"},
      {"4/m", 8, "4~2"},  {"422", 8, "4~2~"},  {"4mm", 8, "4"},    {"-42m", 8, "42~"},  {"4/mmm", 16, "42"},
      {"3", 3, "3~"},     {"-3", 6, "(62)~"},  {"32", 6, "3~2~"},  {"3m", 6, "3"},      {"-3m", 12, "62~"},
      {"6", 6, "6~"},     {"-6", 6, "3~2"},    {"6/m", 12, "6~2"}, {"622", 12, "6~2~"}, {"6mm", 12, "6"},
      {"-6m2", 12, "32"}, {"6/mmm", 24, "62"}, {"23", 12, "3~3~"}, {"m-3", 24, "43~"},  {"432", 24, "4~3~"},
      {"-43m", 24, "33"}, {"m-3m", 48, "43"}};
  ASSERT_EQ(point_group_names().size(), 32u);
  for (auto [hm, order, geo] : expect) {
    PointGroup pg = make_point_group(hm);
    EXPECT_EQ(pg.hm, hm);
    EXPECT_EQ(pg.order, order) << hm;
    EXPECT_EQ(pg.geometric_symbol, geo) << hm;
    EXPECT_EQ(point_group_hm_of_geometric(geo), hm);
    int h = standard_hall_number(pg.representative_number);
    EXPECT_EQ(std::string(spg_get_spacegroup_type(h).pointgroup_international), hm);
    EXPECT_EQ(rotations(pg.operations), test::spglib_rotations(h)) << hm;
    for (const Operation& o : pg.operations) {
      EXPECT_EQ(o.op.tran, (IVec3{0, 0, 0})) << hm;
      EXPECT_LT(test::max_diff(ga::to_matrix(o.versor), test::cartesian(o.op, pg.basis)), 1e-9) << hm;
    }
    EXPECT_EQ(make_point_group(std::string("geo:") + geo).hm, hm);  // the geometric symbol is accepted too
  }
}

// The class number (1..32, ITA order) is spglib's: spg_get_pointgroup returns it for the rotations.
TEST(PointGroup, NumberIsSpglibs) {
  for (const char* name :
       {"1",    "-1",   "2",     "m",    "2/m",  "222",   "mm2", "mmm", "4",   "-4",   "4/m",  "422", "4mm",
        "-42m", "-4m2", "4/mmm", "3",    "-3",   "321",   "312", "3m1", "31m", "-3m1", "-31m", "6",   "-6",
        "6/m",  "622",  "6mm",   "-6m2", "-62m", "6/mmm", "23",  "m-3", "432", "-43m", "m-3m"}) {
    PointGroup pg = make_point_group(name);
    std::vector<IMat3> rot;
    for (const Operation& o : pg.operations) rot.push_back(o.op.rot);
    char symbol[6];
    int trans[3][3];
    int number = spg_get_pointgroup(symbol, trans, reinterpret_cast<int(*)[3][3]>(rot.data()),
                                    static_cast<int>(rot.size()));
    EXPECT_EQ(pg.number, number) << name << " (spglib: " << symbol << ")";
    EXPECT_GE(pg.number, 1);
  }
}

TEST(PointGroup, OrientationsAndSpellings) {
  // the second orientation of a class is that of its own space-group type (P-4m2 = 115, P312 = 149, ...)
  for (auto [name, number] : std::vector<std::pair<const char*, int>>{{"-4m2", 115},
                                                                      {"312", 149},
                                                                      {"321", 150},
                                                                      {"31m", 157},
                                                                      {"3m1", 156},
                                                                      {"-31m", 162},
                                                                      {"-3m1", 164},
                                                                      {"-62m", 189}}) {
    PointGroup pg = make_point_group(name);
    EXPECT_EQ(rotations(pg.operations), test::spglib_rotations(standard_hall_number(number))) << name;
  }
  EXPECT_NE(rotations(make_point_group("-4m2").operations), rotations(make_point_group("-42m").operations));
  EXPECT_EQ(make_point_group("4/m 2/m 2/m").hm, "4/mmm");
  EXPECT_EQ(make_point_group("m3m").order, 48);
  EXPECT_EQ(make_point_group(" 2/m ").order, 4);
  EXPECT_EQ(make_point_group("4~3~").hm, "432");  // unambiguous geometric symbols need no prefix
  EXPECT_EQ(make_point_group("4").hm, "4");       // HM before geometric
  EXPECT_EQ(make_point_group("geo:4").hm, "4mm");
  for (const char* bad : {"", "5", "4/mm", "m-3mm", "(43)~", "x"}) {
    try {
      make_point_group(bad);
      ADD_FAILURE() << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("'" + std::string(bad) + "'"), std::string::npos) << e.what();
    }
  }
}

TEST(PlanePointGroup, Ten) {
  // seed Table 1: geometric 1~ 2~ 1 2 3~ 3 4~ 4 6~ 6 = international 1 2 m mm 3 3m 4 4m 6 6m
  const std::vector<std::tuple<const char*, const char*, int>> expect = {
      {"1", "1~", 1}, {"2", "2~", 2}, {"m", "1", 2},  {"mm", "2", 4}, {"3", "3~", 3},
      {"3m", "3", 6}, {"4", "4~", 4}, {"4m", "4", 8}, {"6", "6~", 6}, {"6m", "6", 12}};
  ASSERT_EQ(plane_point_group_names().size(), 10u);
  for (auto [hm, geo, order] : expect) {
    PlanePointGroup pg = make_plane_point_group(hm);
    EXPECT_EQ(pg.geometric_symbol, geo) << hm;
    EXPECT_EQ(pg.order, order) << hm;
    for (const Operation& o : pg.operations) {
      EXPECT_EQ(o.op.rot[2], (std::array<int, 3>{0, 0, 1})) << hm;
      EXPECT_EQ(o.op.rot[0][2], 0);
      EXPECT_EQ(o.op.rot[1][2], 0);
    }
  }
  EXPECT_EQ(make_plane_point_group("6~").order, 6);  // geometric
  EXPECT_THROW(make_plane_point_group("5"), std::invalid_argument);
}

TEST(PlaneGroup, Seventeen) {
  // ITA Table 1.4: name, order of the general position (centring included), the space-group type whose
  // operations (in a setting keeping z) are the plane group's
  const std::vector<std::tuple<const char*, int, int>> expect = {
      {"p1", 1, 1},    {"p2", 2, 3},     {"pm", 2, 6},     {"pg", 2, 7},   {"cm", 4, 8},     {"p2mm", 4, 25},
      {"p2mg", 4, 28}, {"p2gg", 4, 32},  {"c2mm", 8, 35},  {"p4", 4, 75},  {"p4mm", 8, 99},  {"p4gm", 8, 100},
      {"p3", 3, 143},  {"p3m1", 6, 156}, {"p31m", 6, 157}, {"p6", 6, 168}, {"p6mm", 12, 183}};
  for (int n = 1; n <= 17; ++n) {
    auto [name, order, sg] = expect[n - 1];
    PlaneGroup g = make_plane_group(n);
    EXPECT_EQ(g.hm, name);
    EXPECT_EQ(find_plane_group(name), n);
    EXPECT_EQ(int(g.operations.size()), order) << name;
    EXPECT_EQ(spg_get_spacegroup_type(g.space_group_hall).number, sg) << name;
    std::set<Op> ref = test::spglib_ops(g.space_group_hall);
    for (const Op& o : ref) {  // the setting keeps z: its operations are the plane group's, embedded
      EXPECT_EQ(o.rot[2], (std::array<int, 3>{0, 0, 1})) << name;
      EXPECT_EQ(o.tran[2], 0) << name;
    }
    EXPECT_EQ(test::op_set(g.operations), ref) << name;
    for (const Operation& o : g.operations)
      EXPECT_LT(test::max_diff(ga::to_matrix(o.versor), test::cartesian(o.op, g.basis)), 1e-9) << name;
  }
  std::set<std::string> symbols;
  for (int n = 1; n <= 17; ++n) EXPECT_TRUE(symbols.insert(make_plane_group(n).geometric_symbol).second) << n;
  EXPECT_EQ(make_plane_group(8).geometric_symbol, "p2 {aT(0,1/2,0),bT(1/2,0,0)} @(1/4,1/4,0)");  // p2gg
  EXPECT_EQ(find_plane_group("p6m"), 17);
  EXPECT_EQ(find_plane_group("cmm"), 9);
  EXPECT_THROW(make_plane_group(0), std::invalid_argument);
  EXPECT_THROW(make_plane_group(18), std::invalid_argument);
  EXPECT_THROW(find_plane_group("p5"), std::invalid_argument);
}

}  // namespace
}  // namespace sgv
