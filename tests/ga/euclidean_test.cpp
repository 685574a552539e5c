// Compact Euclidean versors (euclidean.hpp) against the full Cl(4,1) multivectors and against the affine
// matrices built independently (signed permutations, hexagonal rotations by hand) in ga_test_util.hpp.
#include "sgv/ga/euclidean.hpp"

#include <gtest/gtest.h>

#include <random>

#include "ga_test_util.hpp"

namespace sgv::ga {
namespace {

using namespace testing;

// A random Euclidean versor: k random planes (offset), optionally a translator, in the full algebra.
Versor random_versor(std::mt19937& rng, int planes) {
  Versor v;
  for (int k = 0; k < planes; ++k) v = compose(v, versor_of_plane(random_unit(rng), random_vec(rng, 2)[0]));
  return compose(v, versor_of_translation(random_vec(rng, 3)));
}

TEST(EuclideanVersor, RoundTripThroughTheFullAlgebra) {
  std::mt19937 rng(11);
  for (int k = 0; k < 200; ++k) {
    const Versor v = random_versor(rng, k % 5);
    const EuclideanVersor e = euclidean_versor(v);
    EXPECT_EQ(e.parity, v.parity);
    expect_mv_near(to_versor(e).mv, v.mv, 1e-12);
    EXPECT_NEAR(norm2(e), norm2(v.mv), 1e-12);
  }
}

TEST(EuclideanVersor, ProductEqualsTheCl41GeometricProduct) {
  std::mt19937 rng(12);
  for (int k = 0; k < 400; ++k) {
    const Versor a = random_versor(rng, k % 4), b = random_versor(rng, (k / 4) % 4);
    const EuclideanVersor p = euclidean_versor(a) * euclidean_versor(b);
    EXPECT_EQ(p.parity, (a.parity + b.parity) & 1);
    expect_mv_near(to_versor(p).mv, compose(a, b).mv, 1e-11);
  }
}

TEST(EuclideanVersor, MatrixEqualsTheSandwich) {
  std::mt19937 rng(13);
  for (int k = 0; k < 400; ++k) {
    const Versor v = random_versor(rng, k % 5);
    const Mat4 m = to_matrix(euclidean_versor(v));
    for (int j = 0; j < 3; ++j) {  // the matrix moves points as the sandwich (-1)^k V^-1 X V does
      const Vec3 x = random_vec(rng, 3);
      expect_vec_near(mat_apply(m, x), apply_to_point(v, x), 1e-10);
    }
    // not normalised: the matrix does not depend on the scale of V
    EuclideanVersor scaled = euclidean_versor(v);
    for (double& c : scaled.c) c *= -3.5;
    expect_mat_near(to_matrix(scaled), m, 1e-10);
  }
}

TEST(EuclideanVersor, CubicAndHexagonalPointOperations) {
  std::mt19937 rng(14);
  for (const std::vector<Mat3>& ops : {cubic_point_operations(), hexagonal_point_operations()}) {
    for (const Mat3& w : ops) {
      const Mat4 m = affine(w, random_vec(rng, 2));
      const EuclideanVersor e = euclidean_versor(from_matrix(m));
      EXPECT_EQ(e.parity, det3(w) < 0 ? 1 : 0);
      expect_mat_near(to_matrix(e), m, 1e-12);
    }
  }
}

TEST(EuclideanVersor, TranslatorAndNormalisation) {
  const Vec3 t{0.25, -1.5, 2};
  expect_mv_near(to_versor(euclidean_translator(t)).mv, translator(t));
  expect_mat_near(to_matrix(euclidean_translator(t)), affine({{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}, t));
  EuclideanVersor e = euclidean_versor(versor_of_plane({0, 0.6, 0.8}, 1.25));
  for (double& c : e.c) c *= 4;
  EXPECT_NEAR(norm2(normalized(e)), 1, 1e-15);
  EXPECT_THROW(normalized(EuclideanVersor{{0, 0, 0, 0, 1, 0, 0, 0}, 0}), std::invalid_argument);
}

TEST(EuclideanVersor, RejectsNonEuclideanMultivectors) {
  EXPECT_THROW(euclidean_versor(Versor{e0(), 1}), std::invalid_argument);           // e0: not Euclidean
  EXPECT_THROW(euclidean_versor(Versor{e1() + e1() * e2(), 1}), std::invalid_argument);  // mixed parity
  EXPECT_THROW(euclidean_versor(Versor{point({1, 2, 3}), 1}), std::invalid_argument);   // a point has e0
}

}  // namespace
}  // namespace sgv::ga
