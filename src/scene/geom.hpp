// Small double-precision linear algebra for the scene builder (row-major 3x3, affine maps as (L, t)).
// Internal to src/scene.
#pragma once
#include <array>
#include <cmath>

#include "sgv/scene/scene.hpp"

namespace sgv::scene::geom {

using V3 = std::array<double, 3>;
using M3 = std::array<std::array<double, 3>, 3>;  // m[row][col]

inline V3 operator+(const V3& a, const V3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline V3 operator-(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline V3 operator-(const V3& a) { return {-a[0], -a[1], -a[2]}; }
inline V3 operator*(double s, const V3& a) { return {s * a[0], s * a[1], s * a[2]}; }
inline double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const V3& a) { return std::sqrt(dot(a, a)); }
inline V3 normalized(const V3& a) { double n = norm(a); return n > 0 ? (1.0 / n) * a : a; }

inline M3 identity3() { return {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}; }
inline V3 mul(const M3& m, const V3& v) {
  return {m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2], m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
          m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2]};
}
inline M3 mul(const M3& a, const M3& b) {
  M3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) r[i][j] += a[i][k] * b[k][j];
  return r;
}
inline M3 transpose(const M3& m) {
  M3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = m[j][i];
  return r;
}
inline M3 scaled(const M3& m, double s) {
  M3 r = m;
  for (auto& row : r)
    for (auto& x : row) x *= s;
  return r;
}
inline double det(const M3& m) {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}
inline M3 inverse(const M3& m) {
  double d = det(m);
  M3 r{};
  r[0][0] = (m[1][1] * m[2][2] - m[1][2] * m[2][1]) / d;
  r[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) / d;
  r[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) / d;
  r[1][0] = (m[1][2] * m[2][0] - m[1][0] * m[2][2]) / d;
  r[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) / d;
  r[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) / d;
  r[2][0] = (m[1][0] * m[2][1] - m[1][1] * m[2][0]) / d;
  r[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) / d;
  r[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) / d;
  return r;
}
inline V3 column(const M3& m, int j) { return {m[0][j], m[1][j], m[2][j]}; }

// An affine isometry x -> L x + t.
struct Affine {
  M3 L = identity3();
  V3 t{0, 0, 0};
};
inline Affine operator*(const Affine& a, const Affine& b) { return {mul(a.L, b.L), mul(a.L, b.t) + a.t}; }
inline V3 apply(const Affine& a, const V3& x) { return mul(a.L, x) + a.t; }

// Unit quaternion (x, y, z, w) of a proper rotation matrix (Shepperd's method).
inline Quat quat_from_matrix(const M3& m) {
  double tr = m[0][0] + m[1][1] + m[2][2];
  double x, y, z, w;
  if (tr > 0) {
    double s = std::sqrt(tr + 1.0) * 2;
    w = 0.25 * s; x = (m[2][1] - m[1][2]) / s; y = (m[0][2] - m[2][0]) / s; z = (m[1][0] - m[0][1]) / s;
  } else if (m[0][0] > m[1][1] && m[0][0] > m[2][2]) {
    double s = std::sqrt(1.0 + m[0][0] - m[1][1] - m[2][2]) * 2;
    w = (m[2][1] - m[1][2]) / s; x = 0.25 * s; y = (m[0][1] + m[1][0]) / s; z = (m[0][2] + m[2][0]) / s;
  } else if (m[1][1] > m[2][2]) {
    double s = std::sqrt(1.0 + m[1][1] - m[0][0] - m[2][2]) * 2;
    w = (m[0][2] - m[2][0]) / s; x = (m[0][1] + m[1][0]) / s; y = 0.25 * s; z = (m[1][2] + m[2][1]) / s;
  } else {
    double s = std::sqrt(1.0 + m[2][2] - m[0][0] - m[1][1]) * 2;
    w = (m[1][0] - m[0][1]) / s; x = (m[0][2] + m[2][0]) / s; y = (m[1][2] + m[2][1]) / s; z = 0.25 * s;
  }
  double n = std::sqrt(x * x + y * y + z * z + w * w);
  if (w < 0) n = -n;  // canonical sign: w >= 0
  return {x / n, y / n, z / n, w / n};
}
inline M3 matrix_from_quat(const Quat& q) {
  double x = q[0], y = q[1], z = q[2], w = q[3];
  return {{{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
           {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
           {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}}};
}
inline Quat quat_axis_angle(const V3& unit_axis, double angle) {
  double s = std::sin(angle / 2);
  return {unit_axis[0] * s, unit_axis[1] * s, unit_axis[2] * s, std::cos(angle / 2)};
}
// A proper rotation taking +Z to the unit vector d (any twist).
inline M3 frame_z_to(const V3& d) {
  V3 helper = std::fabs(d[0]) < 0.9 ? V3{1, 0, 0} : V3{0, 1, 0};
  V3 x = normalized(cross(helper, d));
  V3 y = cross(d, x);
  return {{{x[0], y[0], d[0]}, {x[1], y[1], d[1]}, {x[2], y[2], d[2]}}};
}
// A proper rotation taking +Y to the unit vector d.
inline M3 frame_y_to(const V3& d) {
  M3 f = frame_z_to(d);  // columns x, y, d -> reorder to (y, d, x): still right-handed
  return {{{f[0][1], f[0][2], f[0][0]}, {f[1][1], f[1][2], f[1][0]}, {f[2][1], f[2][2], f[2][0]}}};
}

// TRS of an isometry (proper: scale 1; improper: rotation -L and scale -1, since T (-L) (-I) = T L).
inline Transform trs_of(const Affine& a) {
  Transform tr;
  tr.translation = a.t;
  if (det(a.L) > 0) {
    tr.rotation = quat_from_matrix(a.L);
  } else {
    tr.rotation = quat_from_matrix(scaled(a.L, -1));
    tr.scale = {-1, -1, -1};
  }
  return tr;
}
// The affine map of a TRS (scale is diagonal).
inline Affine affine_of(const Transform& tr) {
  M3 r = matrix_from_quat(tr.rotation);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] *= tr.scale[j];
  return {r, tr.translation};
}

}  // namespace sgv::scene::geom
