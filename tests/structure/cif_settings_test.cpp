// Settings that are not one of the 530 as written: shifted origins and other cells, made from listed settings
// by a known transformation, must be identified with that transformation and expand to the same contents.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

extern "C" {
#include <spglib.h>
}

#include "sgv/structure/identify.hpp"
#include "sgv/structure/structure.hpp"
#include "versor_check.hpp"

namespace {

struct Site {
  std::string label, type;
  sgv::ga::Vec3 x;
};

std::string make_cif(const sgv::Cell& c, const std::vector<sgv::Op>& ops, const std::vector<Site>& sites,
                     const std::string& hm = "") {
  std::ostringstream o;
  o.precision(10);
  o << "data_test\n";
  if (!hm.empty()) o << "_symmetry_space_group_name_H-M '" << hm << "'\n";
  o << "_cell_length_a " << c.a << "\n_cell_length_b " << c.b << "\n_cell_length_c " << c.c << "\n";
  o << "_cell_angle_alpha " << c.alpha << "\n_cell_angle_beta " << c.beta << "\n_cell_angle_gamma " << c.gamma
    << "\n";
  o << "loop_\n_space_group_symop_operation_xyz\n";
  for (const auto& op : ops) o << "'" << op.triplet() << "'\n";
  o << "loop_\n_atom_site_label\n_atom_site_type_symbol\n_atom_site_fract_x\n_atom_site_fract_y\n_atom_site_"
       "fract_z\n";
  for (const auto& s : sites)
    o << s.label << " " << s.type << " " << s.x[0] << " " << s.x[1] << " " << s.x[2] << "\n";
  return o.str();
}

int hall_of(int number, const char* choice) {
  for (int h = 1; h <= 530; ++h) {
    auto t = spg_get_spacegroup_type(h);
    if (t.number == number && std::string(t.choice) == choice) return h;
  }
  return 0;
}

// Barite (Pnma, hall 292) with its origin moved: file coordinates x_f = x + t.
TEST(CifSettings, ShiftedOriginIsFound) {
  const int hall = hall_of(62, "");
  ASSERT_EQ(hall, 292);
  const sgv::ga::Vec3 t{1.0 / 8, 1.0 / 3, 5.0 / 24};
  // x_listed = x_file + p, p = -t
  const sgv::SettingTransform shift =
      sgv::setting_transform({{{24, 0, 0}, {0, 24, 0}, {0, 0, 24}}}, {-3, -8, -5}, 24);
  std::vector<sgv::Op> ops = sgv::transform_ops(sgv::setting_ops(hall), shift);
  ASSERT_NE(ops, sgv::setting_ops(hall));
  std::vector<Site> sites = {{"Ba1", "Ba2+", {0.1846, 0.25, 0.1581}},
                             {"S1", "S6+", {0.4370, 0.75, 0.1914}},
                             {"O1", "O2-", {0.5878, 0.75, 0.1062}},
                             {"O2", "O2-", {0.3192, 0.75, 0.0515}},
                             {"O3", "O2-", {0.4186, 0.9702, 0.3190}}};
  for (auto& s : sites)
    for (int i = 0; i < 3; ++i) s.x[i] += t[i];
  sgv::Structure s =
      sgv::read_structure(make_cif({8.884, 5.458, 7.153, 90, 90, 90}, ops, sites, "P n m a"), "shifted.cif");
  EXPECT_EQ(s.number, 62);
  EXPECT_EQ(s.hall_number, hall);
  EXPECT_TRUE(s.transform.is_origin_shift());
  // the found shift relates the listed setting to the file's operations (it is unique up to the normaliser)
  EXPECT_EQ(sgv::transform_ops(sgv::setting_ops(s.hall_number), s.transform), sgv::op_set(ops));
  EXPECT_EQ(s.atoms.size(), 24u);
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
}

// Rock salt in its primitive rhombohedral cell (a' = a/sqrt2, 60 degrees): 48 operations, 2 atoms; spglib's
// standardisation gives the basis change, which is checked by conjugating the listed operations.
TEST(CifSettings, PrimitiveCellOfRockSalt) {
  // x_conventional = P x_primitive: columns a' = (0,1/2,1/2), b' = (1/2,0,1/2), ...
  const sgv::SettingTransform prim =
      sgv::setting_transform({{{0, 1, 1}, {1, 0, 1}, {1, 1, 0}}}, {0, 0, 0}, 2);
  std::vector<sgv::Op> ops = sgv::transform_ops(sgv::setting_ops(523), prim);
  EXPECT_EQ(ops.size(), 48u);
  const double a = 5.62 / std::sqrt(2.0);
  sgv::Structure s = sgv::read_structure(
      make_cif({a, a, a, 60, 60, 60}, ops, {{"Na1", "Na1+", {0, 0, 0}}, {"Cl1", "Cl1-", {0.5, 0.5, 0.5}}}),
      "primitive.cif");
  EXPECT_EQ(s.number, 225);
  EXPECT_FALSE(s.transform.is_identity());
  EXPECT_EQ(sgv::transform_ops(sgv::setting_ops(s.hall_number), s.transform), sgv::op_set(ops));
  EXPECT_EQ(s.atoms.size(), 2u);
}

// A permuted orthorhombic setting that is listed (P b n m = Pnma with axes c a b): found exactly.
TEST(CifSettings, ListedNonStandardAxesAreExact) {
  int h = 0;
  for (int k = 1; k <= 530; ++k)
    if (spg_get_spacegroup_type(k).number == 62 && std::string(spg_get_spacegroup_type(k).choice) == "cab")
      h = k;
  ASSERT_NE(h, 0);
  sgv::Structure s = sgv::read_structure(
      make_cif({5.458, 7.153, 8.884, 90, 90, 90}, sgv::setting_ops(h), {{"Ba1", "Ba", {0.1, 0.2, 0.3}}}),
      "pbnm.cif");
  EXPECT_EQ(s.hall_number, h);
  EXPECT_TRUE(s.transform.is_identity());
  EXPECT_EQ(s.atoms.size(), 8u);
}

}  // namespace

namespace {

// The versor group conjugated into the shifted and the primitive settings reproduces the file's operations.
TEST(CifSettings, VersorGroupInTheFileSetting) {
  for (const auto& [hall, t, cell] : std::vector<std::tuple<int, sgv::SettingTransform, sgv::Cell>>{
           {292, sgv::setting_transform({{{24, 0, 0}, {0, 24, 0}, {0, 0, 24}}}, {-3, -8, -5}, 24),
            sgv::Cell{8.884, 5.458, 7.153, 90, 90, 90}},
           {523, sgv::setting_transform({{{0, 1, 1}, {1, 0, 1}, {1, 1, 0}}}, {0, 0, 0}, 2),
            sgv::Cell{5.62 / std::sqrt(2.0), 5.62 / std::sqrt(2.0), 5.62 / std::sqrt(2.0), 60, 60, 60}},
           {526, sgv::setting_transform({{{8, 0, 0}, {0, 8, 0}, {0, 0, 8}}}, {1, 1, 1}, 8),
            sgv::Cell{8.0838, 8.0838, 8.0838, 90, 90, 90}},
           // the primitive cell with its origin moved too: x_listed = P x + p with P in 1/2, p in 1/24
           {523, sgv::setting_transform({{{0, 12, 12}, {12, 0, 12}, {12, 12, 0}}}, {1, 2, 3}, 24),
            sgv::Cell{5.62 / std::sqrt(2.0), 5.62 / std::sqrt(2.0), 5.62 / std::sqrt(2.0), 60, 60, 60}}}) {
    std::vector<sgv::Op> ops = sgv::transform_ops(sgv::setting_ops(hall), t);
    sgv::Structure s = sgv::read_structure(make_cif(cell, ops, {{"O1", "O", {0.26, 0.27, 0.29}}}), "t.cif");
    std::vector<sgv::Op> group_ops;
    for (const auto& o : s.group.operations) group_ops.push_back(o.op);
    EXPECT_EQ(sgv::op_set(group_ops), sgv::op_set(ops)) << hall;
    for (const auto& o : s.group.operations) sgv_test::expect_versor_is_op(o, s.cell, std::to_string(hall));
    EXPECT_EQ(s.atoms.size(), ops.size()) << hall;  // a general position: one atom per operation
  }
}

}  // namespace

namespace {

// The transformation is exact: an integer matrix and vector over one denominator, reduced.
TEST(CifSettings, SettingTransformIsExact) {
  sgv::SettingTransform t = sgv::setting_transform({{{0, 12, 12}, {12, 0, 12}, {12, 12, 0}}}, {0, 0, 0}, 24);
  EXPECT_EQ(t.den, 2);
  EXPECT_EQ(t.P_num, (sgv::IMat3{{{0, 1, 1}, {1, 0, 1}, {1, 1, 0}}}));
  EXPECT_FALSE(t.is_identity());
  EXPECT_FALSE(t.is_origin_shift());
  EXPECT_EQ(t.P()[0][1], 0.5);
  sgv::SettingTransform s = sgv::setting_transform({{{24, 0, 0}, {0, 24, 0}, {0, 0, 24}}}, {0, 8, 0}, 24);
  EXPECT_EQ(s.den, 3);  // p = (0, 1/3, 0)
  EXPECT_TRUE(s.is_origin_shift());
  EXPECT_TRUE(sgv::setting_transform({{{5, 0, 0}, {0, 5, 0}, {0, 0, 5}}}, {0, 0, 0}, 5).is_identity());
  EXPECT_THROW(sgv::setting_transform({{{1, 0, 0}, {1, 0, 0}, {0, 0, 1}}}, {0, 0, 0}, 1),
               std::invalid_argument);
  // A 3-fold rotation (hexagonal axes) about an origin moved by 1/72 along a: its translation -1/72, 1/72, 0
  // is finer than 1/24 and is refused, not rounded.
  const sgv::Op three = sgv::parse_triplet("-y,x-y,z");
  EXPECT_THROW(
      sgv::transform_op(three, sgv::setting_transform({{{72, 0, 0}, {0, 72, 0}, {0, 0, 72}}}, {1, 0, 0}, 72)),
      std::invalid_argument);
  EXPECT_EQ(
      sgv::transform_op(three, sgv::setting_transform({{{3, 0, 0}, {0, 3, 0}, {0, 0, 3}}}, {1, 0, 0}, 3)),
      sgv::parse_triplet("-y-1/3,x-y+1/3,z"));
  // A basis change that does not relate the lattices: a 4-fold axis in a cell doubled along a only.
  EXPECT_THROW(sgv::transform_op(sgv::parse_triplet("-y,x,z"),
                                 sgv::setting_transform({{{2, 0, 0}, {0, 1, 0}, {0, 0, 1}}}, {0, 0, 0}, 1)),
               std::invalid_argument);
}

// Rock salt in its primitive cell with a moved origin: spglib's (P, p) become exact fractions; the listed
// operations conjugated by them are the file's exactly, and det P = 1/4 (the primitive cell of F).
TEST(CifSettings, PrimitiveCellWithMovedOriginIsExact) {
  const sgv::SettingTransform t =
      sgv::setting_transform({{{0, 12, 12}, {12, 0, 12}, {12, 12, 0}}}, {1, 2, 3}, 24);
  std::vector<sgv::Op> ops = sgv::transform_ops(sgv::setting_ops(523), t);
  const double a = 5.62 / std::sqrt(2.0);
  sgv::Structure s = sgv::read_structure(
      // Na at listed 0,0,0 and Cl at 1/2,1/2,1/2, in file coordinates x = P^-1 (x_listed - p)
      make_cif({a, a, a, 60, 60, 60}, ops,
               {{"Na1", "Na1+", {5.0 / 6, 11.0 / 12, 0}}, {"Cl1", "Cl1-", {1.0 / 3, 5.0 / 12, 0.5}}}),
      "moved.cif");
  EXPECT_EQ(s.number, 225);
  EXPECT_EQ(sgv::transform_ops(sgv::setting_ops(s.hall_number), s.transform), sgv::op_set(ops));
  const auto& P = s.transform.P_num;
  long long det = 1LL * P[0][0] * (P[1][1] * P[2][2] - P[1][2] * P[2][1]) -
                  1LL * P[0][1] * (P[1][0] * P[2][2] - P[1][2] * P[2][0]) +
                  1LL * P[0][2] * (P[1][0] * P[2][1] - P[1][1] * P[2][0]);
  EXPECT_EQ(4 * det, 1LL * s.transform.den * s.transform.den * s.transform.den);
  EXPECT_EQ(s.atoms.size(), 2u);
}

}  // namespace
