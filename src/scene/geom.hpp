// The scene builder's geometry: the shared linear algebra (sgv/ga/linalg.hpp), affine maps as (L, t),
// quaternions and TRS. Internal to src/scene.
#pragma once
#include <array>
#include <cmath>

#include "sgv/ga/linalg.hpp"
#include "sgv/scene/scene.hpp"

namespace sgv::scene::geom {

using V3 = ga::Vec3;
using M3 = ga::Mat3;  // m[row][col]

using ga::operator+;
using ga::operator-;
using ga::operator*;
using ga::column;
using ga::cross;
using ga::det;
using ga::dot;
using ga::identity3;
using ga::inverse;
using ga::mul;
using ga::norm;
using ga::normalized;
using ga::scaled;
using ga::transpose;

// An affine isometry x -> L x + t.
struct Affine {
  M3 L = identity3();
  V3 t{0, 0, 0};
};
inline Affine operator*(const Affine& a, const Affine& b) {
  return {mul(a.L, b.L), mul(a.L, b.t) + a.t};
}
inline V3 apply(const Affine& a, const V3& x) {
  return mul(a.L, x) + a.t;
}

// Unit quaternion (x, y, z, w) of a proper rotation matrix (Shepperd's method).
inline Quat quat_from_matrix(const M3& m) {
  double tr = m[0][0] + m[1][1] + m[2][2];
  double x, y, z, w;
  if (tr > 0) {
    double s = std::sqrt(tr + 1.0) * 2;
    w = 0.25 * s;
    x = (m[2][1] - m[1][2]) / s;
    y = (m[0][2] - m[2][0]) / s;
    z = (m[1][0] - m[0][1]) / s;
  } else if (m[0][0] > m[1][1] && m[0][0] > m[2][2]) {
    double s = std::sqrt(1.0 + m[0][0] - m[1][1] - m[2][2]) * 2;
    w = (m[2][1] - m[1][2]) / s;
    x = 0.25 * s;
    y = (m[0][1] + m[1][0]) / s;
    z = (m[0][2] + m[2][0]) / s;
  } else if (m[1][1] > m[2][2]) {
    double s = std::sqrt(1.0 + m[1][1] - m[0][0] - m[2][2]) * 2;
    w = (m[0][2] - m[2][0]) / s;
    x = (m[0][1] + m[1][0]) / s;
    y = 0.25 * s;
    z = (m[1][2] + m[2][1]) / s;
  } else {
    double s = std::sqrt(1.0 + m[2][2] - m[0][0] - m[1][1]) * 2;
    w = (m[1][0] - m[0][1]) / s;
    x = (m[0][2] + m[2][0]) / s;
    y = (m[1][2] + m[2][1]) / s;
    z = 0.25 * s;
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
