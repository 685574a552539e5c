// The two products of an Operation read the same way: for random pairs (a, b) of operations of every
// space-group setting, of point groups and of plane groups, the versor product a.versor * b.versor is the
// isometry of the exact product a.op * b.op ("b, then a"), in the compact algebra and in the full Cl(4,1) one
// (where "b, then a" is the geometric product b a, compose(b, a)). The matrices of the exact ops are built in
// spglib_support.hpp, independently of the code under test.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "sgv/symmetry/plane_group.hpp"
#include "sgv/symmetry/point_group.hpp"
#include "sgv/symmetry/space_group.hpp"
#include "spglib_support.hpp"

namespace sgv {
namespace {

using test::cartesian;
using test::max_diff;

// Checks `pairs` random pairs of `ops` (elements of `group`, basis B); returns how many of them do not
// commute, judged by their exact ops, for which the reversed versor product must then fail to match.
int check_pairs(const std::vector<Operation>& ops, const std::vector<Operation>& group_ops,
                const ga::Mat3& basis, std::mt19937& rng, int pairs, const std::string& name) {
  SCOPED_TRACE(name);
  std::uniform_int_distribution<std::size_t> pick(0, ops.size() - 1);
  const std::set<Op> group = test::op_set(group_ops);
  int non_commuting = 0;
  for (int k = 0; k < pairs; ++k) {
    const Operation &a = ops[pick(rng)], &b = ops[pick(rng)];
    const Operation ab = a * b;
    const Op exact = a.op * b.op;  // b first, then a
    EXPECT_EQ(ab.op, exact);
    EXPECT_TRUE(group.count(exact.wrapped())) << a.op.triplet() << " * " << b.op.triplet();
    EXPECT_EQ(ab.versor.parity, exact.is_proper() ? 0 : 1);
    const ga::Mat4 want = cartesian(exact, basis);
    EXPECT_LT(max_diff(ga::to_matrix(ab.versor), want), 1e-9) << a.op.triplet() << " * " << b.op.triplet();
    const ga::Versor full = ga::compose(ga::to_versor(b.versor), ga::to_versor(a.versor));
    EXPECT_LT(max_diff(ga::to_matrix(full), want), 1e-9) << a.op.triplet() << " * " << b.op.triplet();
    if (b.op * a.op != exact) {
      ++non_commuting;
      EXPECT_GT(max_diff(ga::to_matrix(b.versor * a.versor), want), 1e-6) << "the reversed product matches";
    }
  }
  return non_commuting;
}

TEST(VersorProduct, ReadsAsTheExactProductInEverySetting) {
  std::mt19937 rng(7);
  int non_commuting = 0;
  for (int h = 1; h <= 530; ++h) {
    const SpaceGroup g = make_space_group(h);
    non_commuting += check_pairs(g.operations, g.operations, g.basis, rng, 24, "Hall " + std::to_string(h));
  }
  EXPECT_GT(non_commuting, 5000);  // the order is put to the test
}

TEST(VersorProduct, ReadsAsTheExactProductInPointAndPlaneGroups) {
  std::mt19937 rng(8);
  int non_commuting = 0;
  for (const std::string& name : point_group_names()) {
    const PointGroup pg = make_point_group(name);
    non_commuting += check_pairs(pg.operations, pg.operations, pg.basis, rng, 24, name);
  }
  for (const std::string& name : plane_point_group_names()) {
    const PlanePointGroup pg = make_plane_point_group(name);
    non_commuting += check_pairs(pg.operations, pg.operations, pg.basis, rng, 24, name);
  }
  for (int n = 1; n <= 17; ++n) {
    const PlaneGroup g = make_plane_group(n);
    non_commuting += check_pairs(g.operations, g.operations, g.basis, rng, 24, g.hm);
  }
  EXPECT_GT(non_commuting, 200);
}

// The generators, with translations not wrapped: each versor is its exact op (as the closure starts from
// them).
TEST(VersorProduct, GeneratorsAndTheirProducts) {
  std::mt19937 rng(9);
  for (int h = 1; h <= 530; h += 7) {
    const SpaceGroup g = make_space_group(h);
    std::vector<Operation> gens;
    for (const Generator& x : g.generators) gens.push_back({x.op, x.versor});
    if (!gens.empty())  // (P1 has none)
      check_pairs(gens, g.operations, g.basis, rng, 8, "generators of Hall " + std::to_string(h));
  }
}

}  // namespace
}  // namespace sgv
