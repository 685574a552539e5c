// Algebraic identities of Cl(4,1) (seed eqs. A.1-A.3) and of the conformal null vectors (seed A.8).
#include "sgv/ga/multivector.hpp"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "ga_test_util.hpp"

using namespace sgv::ga;
using sgv::ga::testing::expect_mv_near;

namespace {

const Multivector& basis(int k) {  // e1..e5 for k = 0..4
  static const Multivector b[5] = {e1(), e2(), e3(), e_plus(), e_minus()};
  return b[k];
}

// Hand-written metric diag(1,1,1,1,-1).
double metric_dot(const std::array<double, 5>& a, const std::array<double, 5>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] - a[4] * b[4];
}

Multivector vec5(const std::array<double, 5>& a) {
  Multivector m;
  for (int k = 0; k < 5; ++k) m = m + a[k] * basis(k);
  return m;
}

Multivector random_mv(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  Multivector m;
  for (double& x : m.c) x = u(rng);
  return m;
}

}  // namespace

TEST(Multivector, BasisSquares) {  // seed A.2: e1..e4 square to +1, e5 = e- to -1
  const double expected[5] = {1, 1, 1, 1, -1};
  for (int k = 0; k < 5; ++k) {
    const Multivector sq = basis(k) * basis(k);
    EXPECT_EQ(sq.scalar(), expected[k]) << "e" << k + 1;
    EXPECT_EQ(max_abs(sq - Multivector(expected[k])), 0.0);
    EXPECT_TRUE(is_zero(basis(k) ^ basis(k)));
    EXPECT_EQ((basis(k) | basis(k)).scalar(), expected[k]);
  }
}

TEST(Multivector, DistinctBasisVectorsAnticommute) {  // seed A.3
  for (int k = 0; k < 5; ++k)
    for (int l = 0; l < 5; ++l) {
      if (k == l) continue;
      const Multivector kl = basis(k) * basis(l), lk = basis(l) * basis(k);
      expect_mv_near(kl, -lk);
      expect_mv_near(kl, basis(k) ^ basis(l));
      EXPECT_TRUE(is_zero(basis(k) | basis(l)));
      EXPECT_EQ(grade(kl, 2).c, kl.c);
    }
}

TEST(Multivector, VectorProductIsInnerPlusOuter) {  // seed eq. A.1
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int trial = 0; trial < 50; ++trial) {
    std::array<double, 5> a, b;
    for (int k = 0; k < 5; ++k) a[k] = u(rng), b[k] = u(rng);
    const Multivector A = vec5(a), B = vec5(b);
    const Multivector ab = A * B;
    expect_mv_near(ab, (A | B) + (A ^ B));
    EXPECT_NEAR(ab.scalar(), metric_dot(a, b), 1e-12);
    EXPECT_NEAR((A | B).scalar(), metric_dot(a, b), 1e-12);
    expect_mv_near(A ^ B, -(B ^ A));
    expect_mv_near(grade(ab, 2), A ^ B);
    EXPECT_TRUE(is_zero(grade(ab, 1)));
    EXPECT_NEAR(scalar_product(A, B), metric_dot(a, b), 1e-12);
  }
}

TEST(Multivector, ProductIsAssociativeAndReverseIsAnAntiautomorphism) {
  std::mt19937 rng(2);
  for (int trial = 0; trial < 20; ++trial) {
    const Multivector a = random_mv(rng), b = random_mv(rng), c = random_mv(rng);
    expect_mv_near((a * b) * c, a * (b * c), 1e-11);
    expect_mv_near((a ^ b) ^ c, a ^ (b ^ c), 1e-11);
    expect_mv_near(reverse(a * b), reverse(b) * reverse(a), 1e-11);
    expect_mv_near(grade_involution(a * b), grade_involution(a) * grade_involution(b), 1e-11);
    Multivector sum;
    for (int k = 0; k <= 5; ++k) sum = sum + grade(a, k);
    expect_mv_near(sum, a, 0);
    EXPECT_NEAR(scalar_product(a, b), (a * b).scalar(), 1e-12);
  }
}

TEST(Multivector, ReverseAndInvolutionSignsPerGrade) {
  const Multivector e12 = e1() * e2(), e123 = e12 * e3(), e1234 = e123 * e_plus();
  expect_mv_near(reverse(e1()), e1());
  expect_mv_near(reverse(e12), -e12);
  expect_mv_near(reverse(e123), -e123);
  expect_mv_near(reverse(e1234), e1234);
  expect_mv_near(grade_involution(e1()), -e1());
  expect_mv_near(grade_involution(e12), e12);
  expect_mv_near(grade_involution(e123), -e123);
  EXPECT_EQ(grade_of(0b10110), 3);
  // The pseudoscalar of Cl(4,1): I^2 = -1 (signature (4,1), n = 5).
  EXPECT_EQ((e1234 * e_minus() * (e1234 * e_minus())).scalar(), -1.0);
}

TEST(Multivector, LeftContraction) {
  const Multivector e12 = e1() * e2();
  expect_mv_near(e1() | e12, e2());  // e1 . (e1 e2) = e2
  expect_mv_near(e2() | e12, -e1());
  EXPECT_TRUE(is_zero(e12 | e1()));  // higher grade onto lower grade vanishes
  EXPECT_TRUE(is_zero(e3() | e12));
  expect_mv_near(Multivector(2.0) | e12, 2.0 * e12);
}

TEST(Multivector, ConformalNullVectors) {  // seed A.8: e0^2 = einf^2 = 0, e0.einf = -1
  EXPECT_TRUE(is_zero(e0() * e0(), 0));
  EXPECT_TRUE(is_zero(einf() * einf(), 0));
  EXPECT_EQ((e0() | einf()).scalar(), -1.0);
  EXPECT_EQ((einf() | e0()).scalar(), -1.0);
  EXPECT_EQ(norm2(e0()), 0.0);
  // e0 einf = -1 + e0 ^ einf, and the Minkowski plane einf ^ e0 = e+ ^ e-.
  expect_mv_near(e0() * einf(), Multivector(-1.0) + (e0() ^ einf()));
  expect_mv_near(einf() ^ e0(), e_plus() ^ e_minus());
}

TEST(Multivector, VersorInverse) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  Multivector v(1.0);
  for (int k = 0; k < 4; ++k) {
    std::array<double, 5> a{u(rng), u(rng), u(rng), u(rng), 0.3 * u(rng)};  // non-null: a^2 > 0
    v = v * vec5(a);
    expect_mv_near(v * versor_inverse(v), Multivector(1.0), 1e-12);
    expect_mv_near(versor_inverse(v) * v, Multivector(1.0), 1e-12);
    EXPECT_TRUE(is_zero(v * reverse(v) - Multivector(norm2(v)), 1e-12));  // V ~V is a scalar
  }
  EXPECT_THROW(versor_inverse(einf()), std::invalid_argument);
}

TEST(Multivector, ToString) {
  EXPECT_EQ(to_string(Multivector()), "0");
  EXPECT_EQ(to_string(Multivector(0.5) + (e1() ^ e_plus())), "0.5 + 1*e1^e4");
  EXPECT_EQ(to_string(Multivector(0.5) - 2.0 * e3()), "0.5 - 2*e3");
  EXPECT_EQ(to_string(-e_minus()), "-1*e5");
}
