// The shared linear algebra (sgv/ga/linalg.hpp): the inverse's two paths, its singularity rule, products.
#include "sgv/ga/linalg.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace sgv::ga {
namespace {

// The cell basis of (a, b, c, alpha, beta, gamma) with a along x and b in the xy plane (upper triangular),
// written out here from the textbook formula.
Mat3 cell_columns(double a, double b, double c, double al, double be, double ga) {
  const double k = std::acos(-1.0) / 180, ca = std::cos(al * k), cb = std::cos(be * k), cg = std::cos(ga * k),
               sg = std::sin(ga * k);
  const double cy = (ca - cb * cg) / sg, cz = std::sqrt(1 - cb * cb - cy * cy);
  return {{{a, b * cg, c * cb}, {0, b * sg, c * cy}, {0, 0, c * cz}}};
}

// An upper-triangular matrix (every cell basis) takes the short path; its transpose (lower triangular) the
// cofactor formula: the two must agree, and B B^-1 = 1.
TEST(Inverse, TriangularPathAgreesWithTheGeneralFormula) {
  const Mat3 cells[] = {cell_columns(5, 6, 7, 80, 95, 103), cell_columns(3.2, 3.2, 5.1, 90, 90, 120),
                        cell_columns(5, 5.8, 6.6, 90, 104, 90), cell_columns(1, 1, 1, 90, 90, 90),
                        cell_columns(12.1, 0.4, 7.7, 61, 72, 118)};
  for (const Mat3& b : cells) {
    ASSERT_EQ(b[1][0], 0.0);
    const Mat3 fast = inverse(b);
    const Mat3 general = transpose(inverse(transpose(b)));
    const Mat3 one = mul(b, fast);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        EXPECT_NEAR(fast[i][j], general[i][j], 1e-13 * (1 + std::abs(general[i][j])))
            << b[0][0] << " " << i << j;
        EXPECT_NEAR(one[i][j], i == j ? 1.0 : 0.0, 1e-13) << b[0][0] << " " << i << j;
      }
  }
}

// One rule for every stage, independent of the unit of length: a cell of 1e-5 (or 1e5) is as invertible as
// one of 1, and a singular or nearly singular matrix is rejected at any scale, on both paths.
TEST(Inverse, SingularityRuleIsScaleFree) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (double scale : {1e-5, 1.0, 1e5}) {
    Mat3 m;
    for (auto& row : m)
      for (double& x : row) x = scale * u(rng);
    const Mat3 one = mul(m, inverse(m));
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(one[i][j], i == j ? 1.0 : 0.0, 1e-10) << scale;
    Mat3 flat = m;  // third row = first + second, then off by 1e-14 of the scale
    for (int j = 0; j < 3; ++j) flat[2][j] = flat[0][j] + flat[1][j];
    flat[2][0] += 1e-14 * scale;
    EXPECT_THROW(inverse(flat), std::invalid_argument) << scale;
    const Mat3 tri{{{scale, 0.5 * scale, 0.1 * scale}, {0, 1e-14 * scale, 0.2 * scale}, {0, 0, scale}}};
    EXPECT_THROW(inverse(tri), std::invalid_argument) << scale;
    EXPECT_NO_THROW(inverse(cell_columns(scale, scale, scale, 90, 90, 120))) << scale;
  }
  EXPECT_THROW(inverse({{{1, 2, 3}, {0, 0, 4}, {0, 0, 5}}}), std::invalid_argument);
  EXPECT_THROW(inverse(Mat3{}), std::invalid_argument);
}

TEST(Linalg, ProductsAndAffineMaps) {
  const Mat3 r{{{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}};  // quarter turn about z
  const Vec3 x{1, 2, 3};
  EXPECT_EQ(mul(r, x), (Vec3{-2, 1, 3}));
  EXPECT_EQ(mul(r, transpose(r)), identity3());
  EXPECT_EQ(det(r), 1.0);
  EXPECT_EQ(cross(Vec3{1, 0, 0}, Vec3{0, 1, 0}), (Vec3{0, 0, 1}));
  EXPECT_EQ(normalized(Vec3{0, 0, 0}), (Vec3{0, 0, 0}));
  EXPECT_TRUE(std::isnan(unit(Vec3{0, 0, 0})[0]));
  const Mat4 a = affine(r, {1, 0, 0}), b = affine(identity3(), {0, 0, 2});
  const Mat4 ab = matmul(a, b);  // b first: z + 2, then the turn and x + 1
  EXPECT_EQ(linear_part(ab), r);
  EXPECT_EQ(translation_part(ab), (Vec3{1, 0, 2}));
  EXPECT_EQ(max_abs_diff(ab, affine(r, {1, 0, 2})), 0.0);
}

}  // namespace
}  // namespace sgv::ga
