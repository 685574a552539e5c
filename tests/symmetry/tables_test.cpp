// The committed settings table (src/symmetry/settings_table.inc, written by tools/derive_tables.cpp)
// re-checked against spglib so that it cannot rot; the standard settings; the seed's diamond generators.
#include <gtest/gtest.h>
#include <spglib.h>

#include <cmath>

#include "sgv/symmetry/space_group.hpp"
#include "spglib_support.hpp"

namespace sgv {
namespace {

TEST(SettingsTable, EqualsSpglib) {
  const auto& all = all_settings();
  ASSERT_EQ(all.size(), 530u);
  for (int h = 1; h <= 530; ++h) {
    const Setting& s = all[h - 1];
    SpglibSpacegroupType t = spg_get_spacegroup_type(h);
    std::string hm = t.international;  // "P 2_1/c = P 1 2_1/c 1": the setting's own symbol follows "= "
    if (auto eq = hm.find(" = "); eq != std::string::npos) hm = hm.substr(eq + 3);
    EXPECT_EQ(s.hall_number, h);
    EXPECT_EQ(s.number, t.number) << h;
    EXPECT_EQ(s.hm, hm) << h;
    EXPECT_EQ(s.hm_full, t.international_full) << h;
    EXPECT_EQ(s.hall, t.hall_symbol) << h;
    EXPECT_EQ(s.choice, t.choice) << h;
  }
}

// A bare number means unique axis b, cell choice 1, origin choice 2, hexagonal axes.
TEST(SettingsTable, StandardSettings) {
  for (int n = 1; n <= 230; ++n) {
    int h = standard_hall_number(n);
    SpglibSpacegroupType t = spg_get_spacegroup_type(h);
    EXPECT_EQ(t.number, n);
    std::string c = t.choice;
    bool has_origin2 = test::spglib_hall(n, "2") != 0, has_b1 = test::spglib_hall(n, "b1") != 0,
         has_b = test::spglib_hall(n, "b") != 0, has_h = test::spglib_hall(n, "H") != 0;
    if (has_origin2)
      EXPECT_EQ(c, "2") << n;
    else if (has_b1)
      EXPECT_EQ(c, "b1") << n;
    else if (has_b)
      EXPECT_EQ(c, "b") << n;
    else if (has_h)
      EXPECT_EQ(c, "H") << n;
    else
      EXPECT_EQ(c, "") << n;
  }
}

// Seed appendix A.4: F_d43 = {a T_{c/4}, b, c, T_a, T_{b/2}, T_{c/2}} with a = [1,0,0], b = [1,1,0],
// c = [0,1,-1] (cubic edge units; normals normalised, translations as written). Closure modulo the lattice
// gives ITA No. 227 after an origin shift s, x_seed = x_ITA + s, with s = (1/4,0,0) for origin choice 2 and
// s = (1/8,3/8,3/8) for origin choice 1 (reference/geometric-symbols.md).
TEST(SeedDiamond, GeneratorsGiveFd3m) {
  const double e = 3.57;  // diamond's cubic edge in angstrom; any length works
  const ga::Mat3 basis{{{e, 0, 0}, {0, e, 0}, {0, 0, e}}};
  const double r = 1 / std::sqrt(2.0);
  const ga::Vec3 a{1, 0, 0}, b{r, r, 0}, c{0, r, -r};
  auto cart = [&](double x, double y, double z) { return ga::Vec3{x * e, y * e, z * e}; };
  std::vector<ga::Versor> gens = {
      ga::compose(ga::versor_of_plane(a, 0), ga::versor_of_translation(cart(0, 0.25, -0.25))),  // a T_{c/4}
      ga::versor_of_plane(b, 0),
      ga::versor_of_plane(c, 0),
      ga::versor_of_translation(cart(1, 0, 0)),       // T_a
      ga::versor_of_translation(cart(0.5, 0.5, 0)),   // T_{b/2}
      ga::versor_of_translation(cart(0, 0.5, -0.5)),  // T_{c/2}
  };
  std::vector<Operation> ops = close_versors(gens, basis);
  ASSERT_EQ(ops.size(), 192u);
  for (auto [choice, shift] : {std::pair{"2", IVec3{6, 0, 0}}, std::pair{"1", IVec3{3, 9, 9}}}) {
    std::set<Op> shifted;
    const Op s = Op::translation(shift);  // x_seed = x_ITA + s: W_ITA = T(-s) W_seed T(s)
    for (const Operation& o : ops) shifted.insert((s.inverse() * o.op * s).wrapped());
    EXPECT_EQ(shifted, test::spglib_ops(test::spglib_hall(227, choice))) << "origin choice " << choice;
  }
}

}  // namespace
}  // namespace sgv
