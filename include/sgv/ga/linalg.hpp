// Small double-precision linear algebra shared by every stage: 3-vectors, 3x3 matrices and 4x4 affine maps
// (row-major, m[row][col]), with one inverse and one singularity rule.
#pragma once
#include <array>
#include <cmath>
#include <stdexcept>

namespace sgv::ga {

using Vec3 = std::array<double, 3>;
using Mat3 = std::array<std::array<double, 3>, 3>;  // row-major: m[row][col]
using Mat4 = std::array<std::array<double, 4>, 4>;  // affine, row-major, last row (0,0,0,1)

inline Vec3 operator+(const Vec3& a, const Vec3& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
inline Vec3 operator-(const Vec3& a, const Vec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
inline Vec3 operator-(const Vec3& a) {
  return {-a[0], -a[1], -a[2]};
}
inline Vec3 operator*(double s, const Vec3& a) {
  return {s * a[0], s * a[1], s * a[2]};
}

inline double dot(const Vec3& a, const Vec3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const Vec3& a) {
  return std::sqrt(dot(a, a));
}
// a / |a|: NaN for the zero vector (so that a degenerate input shows further on).
inline Vec3 unit(const Vec3& a) {
  return (1 / norm(a)) * a;
}
// a / |a|, the zero vector kept as it is.
inline Vec3 normalized(const Vec3& a) {
  const double n = norm(a);
  return n > 0 ? (1 / n) * a : a;
}

inline Mat3 identity3() {
  return {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
}
inline Vec3 mul(const Mat3& m, const Vec3& v) {
  return {m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2], m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
          m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2]};
}
inline Mat3 mul(const Mat3& a, const Mat3& b) {
  Mat3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
  return r;
}
inline Mat3 transpose(const Mat3& m) {
  Mat3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = m[j][i];
  return r;
}
inline Mat3 scaled(const Mat3& m, double s) {
  Mat3 r = m;
  for (auto& row : r)
    for (double& x : row) x *= s;
  return r;
}
inline Vec3 column(const Mat3& m, int j) {
  return {m[0][j], m[1][j], m[2][j]};
}
inline double det(const Mat3& m) {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

namespace linalg_detail {
[[noreturn]] inline void throw_singular() {
  throw std::invalid_argument("inverse: singular 3x3 matrix");
}
}  // namespace linalg_detail

// The one singularity rule: |det m| <= 1e-12 |m_0| |m_1| |m_2| (rows; Hadamard's bound, so the rule does not
// depend on the unit of length). Throws std::invalid_argument then; a NaN entry passes and gives NaNs.
// An upper-triangular m (every cell_basis() is one) takes three reciprocals and back substitution.
inline Mat3 inverse(const Mat3& a) {
  const double rows = dot(a[0], a[0]) * dot(a[1], a[1]) * dot(a[2], a[2]);
  if (a[1][0] == 0 && a[2][0] == 0 && a[2][1] == 0) {
    const double d = a[0][0] * a[1][1] * a[2][2];
    if (d * d <= 1e-24 * rows) linalg_detail::throw_singular();
    const double d0 = 1 / a[0][0], d1 = 1 / a[1][1], d2 = 1 / a[2][2];
    const double v12 = -a[1][2] * d1 * d2;
    return {{{d0, -a[0][1] * d0 * d1, -(a[0][1] * v12 + a[0][2] * d2) * d0}, {0, d1, v12}, {0, 0, d2}}};
  }
  const double d = det(a);
  if (d * d <= 1e-24 * rows) linalg_detail::throw_singular();
  const double k = 1 / d;
  Mat3 inv;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {  // the adjugate: cofactor (j, i)
      const int i1 = (j + 1) % 3, i2 = (j + 2) % 3, j1 = (i + 1) % 3, j2 = (i + 2) % 3;
      inv[i][j] = (a[i1][j1] * a[i2][j2] - a[i1][j2] * a[i2][j1]) * k;
    }
  return inv;
}

// Affine maps x -> W x + t as 4x4 matrices.
inline Mat4 affine(const Mat3& w, const Vec3& t) {
  Mat4 m{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m[i][j] = w[i][j];
    m[i][3] = t[i];
  }
  m[3][3] = 1;
  return m;
}
inline Mat3 linear_part(const Mat4& m) {
  return {{{m[0][0], m[0][1], m[0][2]}, {m[1][0], m[1][1], m[1][2]}, {m[2][0], m[2][1], m[2][2]}}};
}
inline Vec3 translation_part(const Mat4& m) {
  return {m[0][3], m[1][3], m[2][3]};
}
inline Mat4 matmul(const Mat4& a, const Mat4& b) {  // a * b: apply b first
  Mat4 r{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) r[i][j] += a[i][k] * b[k][j];
  return r;
}
inline double max_abs_diff(const Mat4& a, const Mat4& b) {
  double d = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) d = std::fmax(d, std::fabs(a[i][j] - b[i][j]));
  return d;
}

}  // namespace sgv::ga
