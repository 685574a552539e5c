// The group specification (include/sgv/symmetry/group_spec.hpp): every kind parsed from what a user types and
// made as one SpaceGroup value. Expected values from spglib's database and ITA's numbering.
#include "sgv/symmetry/group_spec.hpp"

#include <gtest/gtest.h>
#include <spglib.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace sgv;

// The operations of a setting in spglib's database, as sorted (rotation, translation) rows.
std::vector<std::vector<double>> database_operations(int hall_number) {
  int rot[192][3][3];
  double tra[192][3];
  const int n = spg_get_symmetry_from_database(rot, tra, hall_number);
  std::vector<std::vector<double>> ops;
  for (int i = 0; i < n; ++i) {
    std::vector<double> row;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) row.push_back(rot[i][r][c]);
    for (int r = 0; r < 3; ++r) row.push_back(tra[i][r] - std::floor(tra[i][r] + 1e-9));
    ops.push_back(row);
  }
  std::sort(ops.begin(), ops.end());
  return ops;
}

// Every Hall symbol as spglib spells it names its own setting, also where its blanks squashed away are an HM
// symbol of another type ("P 4 2" is P 4 2 2, type 89; "P42" is P 4_2, type 77). Three pairs of settings of
// C c c e (68) share their Hall symbol and their operations in spglib's database (322/324, 326/328, 330/332):
// the symbol names the first of the pair.
TEST(GroupSpec, EveryHallSymbolNamesItsOwnSetting) {
  int shared = 0;
  for (int h = 1; h <= 530; ++h) {
    const SpglibSpacegroupType t = spg_get_spacegroup_type(h);
    int first = h;
    for (int k = 1; k < h; ++k)
      if (std::string(spg_get_spacegroup_type(k).hall_symbol) == t.hall_symbol) first = std::min(first, k);
    if (first != h) {
      ++shared;
      EXPECT_EQ(t.number, 68) << t.hall_symbol;
      EXPECT_EQ(database_operations(first), database_operations(h)) << t.hall_symbol;
    }
    const GroupSpec s = parse_group_spec(t.hall_symbol);
    EXPECT_EQ(s.kind, GroupKind::Space);
    EXPECT_EQ(s.number, first) << t.hall_symbol;
    EXPECT_EQ(parse_group_spec("  " + std::string(t.hall_symbol) + " ").number, first) << t.hall_symbol;
  }
  EXPECT_EQ(shared, 3);
  EXPECT_EQ(spg_get_spacegroup_type(parse_group_spec("P42").number).number, 77);
  EXPECT_EQ(spg_get_spacegroup_type(parse_group_spec("P 4 2").number).number, 89);
}

TEST(GroupSpec, KindsNumbersAndRefusals) {
  EXPECT_EQ(parse_group_spec("227").number, 526);  // the standard setting: origin choice 2
  EXPECT_EQ(space_group_spec(525).symbol, "F d -3 m");
  const GroupSpec pg = parse_group_spec("-4m2", GroupKind::Point);
  EXPECT_EQ(pg.number, 14);  // ITA Table 3.2.1.2: -42m / -4m2 is class 14
  EXPECT_EQ(pg.symbol, "-4m2");
  EXPECT_EQ(parse_group_spec("43", GroupKind::Point).number, 32);  // the geometric symbol of m-3m
  const GroupSpec plane = parse_group_spec("p2mg", GroupKind::Plane);
  EXPECT_EQ(plane.number, 7);
  EXPECT_EQ(plane.symbol, "p2mg");
  for (int h : {0, 531, -1}) EXPECT_THROW(space_group_spec(h), std::invalid_argument);
  EXPECT_THROW(parse_group_spec("231"), std::invalid_argument);
  EXPECT_THROW(parse_group_spec(""), std::invalid_argument);
  EXPECT_THROW(parse_group_spec("m-5m", GroupKind::Point), std::invalid_argument);
  EXPECT_THROW(parse_group_spec("18", GroupKind::Plane), std::invalid_argument);
  EXPECT_EQ(to_string(GroupKind::Point), "point group");
  EXPECT_EQ(to_string(GroupKind::Plane), "plane group");
  EXPECT_EQ(to_string(GroupKind::Space), "space group");
}

// make_group: a space group is its setting; a point group (order from ITA) fixes the centre of its cell and
// has no Hall number; a plane group keeps z.
TEST(GroupSpec, MakeGroupOfEachKind) {
  const SpaceGroup fd3m = make_group(parse_group_spec("-F 4vw 2vw 3"));
  EXPECT_EQ(fd3m.setting.hall_number, 526);
  EXPECT_EQ(fd3m.operations.size(), 192u);
  const SpaceGroup m3m = make_group(parse_group_spec("m-3m", GroupKind::Point));
  EXPECT_EQ(m3m.setting.hall_number, 0);
  EXPECT_EQ(m3m.setting.number, 32);
  ASSERT_EQ(m3m.operations.size(), 48u);
  for (const Operation& o : m3m.operations) {  // W c + w = c for c = (1/2,1/2,1/2), in 1/24
    for (int i = 0; i < 3; ++i) {
      int image = o.op.tran[i];
      for (int j = 0; j < 3; ++j) image += o.op.rot[i][j] * kDen / 2;
      EXPECT_EQ(((image - kDen / 2) % kDen + kDen) % kDen, 0) << o.op.triplet();
    }
  }
  const SpaceGroup p6mm = make_group(parse_group_spec("17", GroupKind::Plane));
  EXPECT_EQ(p6mm.operations.size(), 12u);
  for (const Operation& o : p6mm.operations) {
    EXPECT_EQ(o.op.rot[2][2], 1) << o.op.triplet();
    EXPECT_EQ(o.op.rot[2][0] | o.op.rot[2][1] | o.op.rot[0][2] | o.op.rot[1][2] | o.op.tran[2], 0)
        << o.op.triplet();
  }
}

}  // namespace
