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

// a * b is "b, then a": the Cl(4,1) geometric product b a (compose(b, a)); then(a, b) is a b.
TEST(EuclideanVersor, ProductEqualsTheCl41GeometricProduct) {
  std::mt19937 rng(12);
  for (int k = 0; k < 400; ++k) {
    const Versor a = random_versor(rng, k % 4), b = random_versor(rng, (k / 4) % 4);
    const EuclideanVersor p = euclidean_versor(a) * euclidean_versor(b);
    EXPECT_EQ(p.parity, (a.parity + b.parity) & 1);
    expect_mv_near(to_versor(p).mv, compose(b, a).mv, 1e-11);
    expect_mv_near(to_versor(then(euclidean_versor(a), euclidean_versor(b))).mv, compose(a, b).mv, 1e-11);
    EuclideanVersor r = euclidean_versor(b);  // the hot loops' form, into one of its factors
    multiply(euclidean_versor(a), r, r);
    expect_mv_near(to_versor(r).mv, compose(b, a).mv, 1e-11);
  }
}

// The typed products, kind by kind, against the full algebra and against the matrices: to_matrix(a * b) is
// to_matrix(a) to_matrix(b), as Op's and Mat4's products read.
TEST(MotorAndFlector, TypedProductsComposeAsMatrices) {
  std::mt19937 rng(15);
  for (int k = 0; k < 100; ++k) {
    const Versor m1 = random_versor(rng, 2 * (k % 2)), m2 = random_versor(rng, 2);
    const Versor f1 = random_versor(rng, 1 + 2 * (k % 2)), f2 = random_versor(rng, 1);
    const Motor a = euclidean_versor(m1).motor(), b = euclidean_versor(m2).motor();
    const Flector f = euclidean_versor(f1).flector(), g = euclidean_versor(f2).flector();
    const Motor mm = a * b, ff = f * g;
    const Flector mf = a * f, fm = f * a;
    expect_mv_near(to_versor(mm).mv, compose(m2, m1).mv, 1e-11);
    expect_mv_near(to_versor(mf).mv, compose(f1, m1).mv, 1e-11);
    expect_mv_near(to_versor(fm).mv, compose(m1, f1).mv, 1e-11);
    expect_mv_near(to_versor(ff).mv, compose(f2, f1).mv, 1e-11);
    expect_mat_near(to_matrix(mm), matmul(to_matrix(a), to_matrix(b)), 1e-10);
    expect_mat_near(to_matrix(mf), matmul(to_matrix(a), to_matrix(f)), 1e-10);
    expect_mat_near(to_matrix(fm), matmul(to_matrix(f), to_matrix(a)), 1e-10);
    expect_mat_near(to_matrix(ff), matmul(to_matrix(f), to_matrix(g)), 1e-10);
    expect_mv_near(to_versor(then(a, f)).mv, to_versor(f * a).mv, 0);
    expect_mv_near(to_versor(then(f, g)).mv, to_versor(g * f).mv, 0);
  }
}

// Translations, reflections and inverses against the full algebra.
TEST(MotorAndFlector, TranslatedReflectedInverse) {
  std::mt19937 rng(16);
  for (int k = 0; k < 100; ++k) {
    const Versor v = random_versor(rng, k % 4);
    const EuclideanVersor e = euclidean_versor(v);
    const Vec3 t = random_vec(rng, 2), n = random_unit(rng);
    const double d = random_vec(rng, 1)[0];
    expect_mv_near(to_versor(translated(e, t)).mv, compose(v, versor_of_translation(t)).mv, 1e-12);
    expect_mv_near(to_versor(reflected(e, n, d)).mv, compose(v, versor_of_plane(n, d)).mv, 1e-12);
    if (e.is_motor()) {
      expect_mv_near(to_versor(translated(e.motor(), t)).mv, to_versor(translated(e, t)).mv, 0);
      expect_mv_near(to_versor(reflected(e.motor(), n, d)).mv, to_versor(reflected(e, n, d)).mv, 0);
    } else {
      expect_mv_near(to_versor(translated(e.flector(), t)).mv, to_versor(translated(e, t)).mv, 0);
      expect_mv_near(to_versor(reflected(e.flector(), n, d)).mv, to_versor(reflected(e, n, d)).mv, 0);
    }
    EuclideanVersor scaled = e;  // the inverse does not assume a unit versor
    for (double& c : scaled.c) c *= 2.5;
    expect_mv_near(to_versor(inverse(scaled)).mv, versor_inverse(2.5 * v.mv), 1e-12);
    expect_mat_near(to_matrix(inverse(e) * e), affine(identity3(), {0, 0, 0}), 1e-12);
  }
  expect_mv_near(to_versor(plane_flector({0, 0.6, 0.8}, 1.25)).mv, versor_of_plane({0, 0.6, 0.8}, 1.25).mv);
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
  EXPECT_THROW(normalized(EuclideanVersor(Motor{{0, 0, 0, 0, 1, 0, 0, 0}})), std::invalid_argument);
  EXPECT_THROW(normalized(Flector{}), std::invalid_argument);
}

TEST(EuclideanVersor, RejectsNonEuclideanMultivectors) {
  EXPECT_THROW(euclidean_versor(Versor{e0(), 1}), std::invalid_argument);                // e0: not Euclidean
  EXPECT_THROW(euclidean_versor(Versor{e1() + e1() * e2(), 1}), std::invalid_argument);  // mixed parity
  EXPECT_THROW(euclidean_versor(Versor{point({1, 2, 3}), 1}), std::invalid_argument);    // a point has e0
}

}  // namespace
}  // namespace sgv::ga
