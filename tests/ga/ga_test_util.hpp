// Helpers shared by the GA tests: tolerant comparisons, random vectors, and the cubic and hexagonal point
// operations built independently of the code under test (signed permutations; rotations by hand).
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <set>
#include <vector>

#include "sgv/ga/conformal.hpp"

namespace sgv::ga::testing {

constexpr double kPi = std::numbers::pi;

inline void expect_mv_near(const Multivector& a, const Multivector& b, double tol = 1e-12) {
  EXPECT_LE(max_abs(a - b), tol) << to_string(a) << "  vs  " << to_string(b);
}
inline void expect_vec_near(const Vec3& a, const Vec3& b, double tol = 1e-10) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], tol) << "component " << i;
}
inline void expect_quat_near(const Quat& a, const Quat& b, double tol = 1e-10) {
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(a[i], b[i], tol) << "component " << i;
}
inline void expect_mat_near(const Mat4& a, const Mat4& b, double tol = 1e-10) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(a[i][j], b[i][j], tol) << "entry " << i << "," << j;
}

inline Vec3 random_vec(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return {u(rng), u(rng), u(rng)};
}
inline Vec3 random_unit(std::mt19937& rng) {
  for (;;) {
    const Vec3 v = random_vec(rng, 1);
    const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (n > 0.1 && n <= 1) return {v[0] / n, v[1] / n, v[2] / n};
  }
}

inline Vec3 mat_apply(const Mat4& m, const Vec3& x) {
  Vec3 r;
  for (int i = 0; i < 3; ++i) r[i] = m[i][0] * x[0] + m[i][1] * x[1] + m[i][2] * x[2] + m[i][3];
  return r;
}
inline double det3(const Mat3& m) {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

// q v q* for a unit quaternion (x, y, z, w): v + 2 w (q x v) + 2 q x (q x v).
inline Vec3 rotate(const Quat& q, const Vec3& v) {
  const Vec3 u{q[0], q[1], q[2]};
  auto cr = [](const Vec3& a, const Vec3& b) {
    return Vec3{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  };
  const Vec3 c = cr(u, v), cc = cr(u, c);
  return {v[0] + 2 * (q[3] * c[0] + cc[0]), v[1] + 2 * (q[3] * c[1] + cc[1]),
          v[2] + 2 * (q[3] * c[2] + cc[2])};
}

// The 48 operations of m-3m: all signed permutation matrices.
inline std::vector<Mat3> cubic_point_operations() {
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  std::vector<Mat3> ops;
  for (const auto& p : perms)
    for (int signs = 0; signs < 8; ++signs) {
      Mat3 m{};
      for (int i = 0; i < 3; ++i) m[i][p[i]] = (signs >> i & 1) ? -1.0 : 1.0;
      ops.push_back(m);
    }
  return ops;
}

// The 24 operations of 6/mmm in Cartesian coordinates: rotations by k 60 degrees about z, half turns about
// the in-plane axes at j 30 degrees, and each of these times -1.
inline std::vector<Mat3> hexagonal_point_operations() {
  std::vector<Mat3> proper;
  for (int k = 0; k < 6; ++k) {
    const double c = std::cos(k * kPi / 3), s = std::sin(k * kPi / 3);
    proper.push_back({{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}});
  }
  for (int j = 0; j < 6; ++j) {  // half turn about u = (c, s, 0): 2 u u^T - 1
    const double c = std::cos(j * kPi / 6), s = std::sin(j * kPi / 6);
    proper.push_back({{{2 * c * c - 1, 2 * c * s, 0}, {2 * c * s, 2 * s * s - 1, 0}, {0, 0, -1}}});
  }
  std::vector<Mat3> ops = proper;
  for (Mat3 m : proper) {
    for (auto& row : m)
      for (double& x : row) x = -x;
    ops.push_back(m);
  }
  return ops;
}

inline std::size_t distinct(const std::vector<Mat3>& ops) {
  std::set<std::vector<long>> keys;
  for (const Mat3& m : ops) {
    std::vector<long> k;
    for (const auto& row : m)
      for (double x : row) k.push_back(std::lround(x * 1e6));
    keys.insert(k);
  }
  return keys.size();
}

// matrix -> versor -> matrix, parity = det sign, and the versor acts on points like the matrix.
inline void check_round_trip(const Mat3& w, const Vec3& t, std::mt19937& rng) {
  const Mat4 m = affine(w, t);
  const Versor v = from_matrix(m);
  expect_mat_near(to_matrix(v), m, 1e-12);
  EXPECT_EQ(v.parity, det3(w) < 0 ? 1 : 0);
  EXPECT_NEAR(std::fabs(norm2(v.mv)), 1, 1e-12);
  for (int k = 0; k < 3; ++k) {
    const Vec3 x = random_vec(rng, 3);
    expect_vec_near(apply_to_point(v, x), mat_apply(m, x), 1e-12);
  }
  EXPECT_TRUE(same_isometry(from_matrix(to_matrix(v)), v, 1e-12));
}

}  // namespace sgv::ga::testing
