// Space groups from versors against the International Tables as spglib holds them
// (spg_get_symmetry_from_database, spg_get_spacegroup_type), for all 530 settings.
#include "sgv/symmetry/space_group.hpp"

#include <gtest/gtest.h>
#include <spglib.h>

#include <cmath>
#include <set>

#include "spglib_support.hpp"

namespace sgv {
namespace {

using test::cartesian;
using test::spglib_ops;

TEST(SpaceGroup, All530SettingsEqualSpglib) {
  for (int h = 1; h <= 530; ++h) {
    SpaceGroup g = make_space_group(h);
    SpglibSpacegroupType t = spg_get_spacegroup_type(h);
    ASSERT_EQ(g.setting.hall_number, h);
    EXPECT_EQ(g.setting.number, t.number) << h;
    EXPECT_EQ(g.setting.hall, t.hall_symbol) << h;
    EXPECT_EQ(g.point_group_hm, t.pointgroup_international) << h;
    std::set<Op> mine;
    for (const Operation& o : g.operations) mine.insert(o.op);
    EXPECT_EQ(mine.size(), g.operations.size()) << "duplicate keys in Hall " << h;
    std::set<Op> ref = spglib_ops(h);
    EXPECT_EQ(mine, ref) << "Hall " << h << " " << g.setting.hm << ": " << mine.size() << " vs "
                         << ref.size();
    std::set<IMat3> rots;
    for (const Op& o : ref) rots.insert(o.rot);
    EXPECT_EQ(g.operations.size(), rots.size() * g.centring.size()) << h;
  }
}

// Each operation's versor, read two ways (the compact form's affine parts, and the sandwich X -> V^-1 X V of
// the full Cl(4,1) multivector), is its exact op: the closure composes exact ops alongside the versor
// products.
TEST(SpaceGroup, EveryVersorReproducesItsExactMatrix) {
  double worst = 0, worst_full = 0;
  for (int h = 1; h <= 530; ++h) {
    SpaceGroup g = make_space_group(h);
    for (const Operation& o : g.operations) {
      const ga::Mat4 exact = cartesian(o.op, g.basis);
      worst = std::max(worst, test::max_diff(ga::to_matrix(o.versor), exact));
      worst_full = std::max(worst_full, test::max_diff(ga::to_matrix(ga::to_versor(o.versor)), exact));
      EXPECT_NEAR(ga::norm2(o.versor), 1.0, 1e-12) << h << " " << o.op.triplet();
    }
    for (const Generator& gen : g.generators) {
      const ga::Mat4 exact = cartesian(gen.op, g.basis);
      worst = std::max(worst, test::max_diff(ga::to_matrix(gen.versor), exact));
      worst_full = std::max(worst_full, test::max_diff(ga::to_matrix(ga::to_versor(gen.versor)), exact));
    }
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(worst_full, 1e-9);
}

TEST(SpaceGroup, ClosureAssociativityInverses) {
  for (int h : {1, 2, 81, 292, 349, 400, 433, 434, 458, 485, 525, 526, 530}) {
    SpaceGroup g = make_space_group(h);
    std::set<Op> s;
    for (const Operation& o : g.operations) s.insert(o.op);
    for (const Operation& x : g.operations) {
      EXPECT_TRUE(s.count(x.op.inverse().wrapped())) << h;
      for (const Operation& y : g.operations) EXPECT_TRUE(s.count((x.op * y.op).wrapped())) << h;
    }
    for (std::size_t i = 0; i < g.operations.size(); i += 7)
      for (std::size_t j = 0; j < g.operations.size(); j += 5)
        for (std::size_t k = 0; k < g.operations.size(); k += 11) {
          const Op &a = g.operations[i].op, &b = g.operations[j].op, &c = g.operations[k].op;
          EXPECT_EQ(((a * b) * c).wrapped(), (a * (b * c)).wrapped());
        }
    // the versor product agrees with the op product (modulo a lattice translation)
    for (std::size_t i = 0; i < g.operations.size(); i += 3) {
      const Operation& a = g.operations[i];
      const Operation& b = g.operations[(i * 7 + 1) % g.operations.size()];
      ga::Mat4 m = ga::to_matrix(ga::compose(ga::to_versor(b.versor), ga::to_versor(a.versor)));  // b, then a
      ga::Mat4 e = cartesian(a.op * b.op, g.basis);
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(m[r][c], e[r][c], 1e-9);
    }
  }
}

TEST(SpaceGroup, GeneralPositionCounts) {
  EXPECT_EQ(make_space_group(find_hall_number("Fd-3m")).operations.size(), 192u);
  EXPECT_EQ(make_space_group(find_hall_number("P1")).operations.size(), 1u);
  EXPECT_EQ(make_space_group(find_hall_number("Ia-3d")).operations.size(), 96u);
  EXPECT_EQ(make_space_group(find_hall_number("R-3m")).operations.size(), 36u);  // hexagonal axes
  EXPECT_EQ(make_space_group(find_hall_number("146:R")).operations.size(), 3u);  // rhombohedral axes
}

TEST(SpaceGroup, GeometricSymbolsAreDistinctAndParse) {
  std::set<std::string> seen;
  for (int h = 1; h <= 530; ++h) {
    std::string s = geometric_symbol(h);
    EXPECT_TRUE(seen.insert(s).second) << s;
    EXPECT_EQ(find_hall_number("geo:" + s), h) << s;
  }
  EXPECT_EQ(geometric_symbol(526), "F43 {aT(0,1/4,1/4),b,c} @(0,1/4,0) :2");
  EXPECT_EQ(geometric_symbol(standard_hall_number(221)), "P43");
}

TEST(SpaceGroup, CharacteristicVectorAngles) {
  // angle(a,b) = pi/p, angle(b,c) = pi/q, angle(a,c) = pi/2 (seed Fig. 6) in every setting's own cell
  for (int h = 1; h <= 530; ++h) {
    SpaceGroup g = make_space_group(h);
    const auto& v = g.characteristic_vectors;
    auto dot = [](const ga::Vec3& x, const ga::Vec3& y) { return x[0] * y[0] + x[1] * y[1] + x[2] * y[2]; };
    const std::string& pg = g.point_group_geometric;
    int p = pg[0] == '(' ? pg[1] - '0' : pg[0] - '0';
    EXPECT_NEAR(dot(v[0], v[1]), std::cos(M_PI / p), 1e-9) << h << " " << pg;
    EXPECT_NEAR(dot(v[0], v[2]), 0, 1e-9) << h;
  }
}

}  // namespace
}  // namespace sgv
