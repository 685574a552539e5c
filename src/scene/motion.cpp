#include "motion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace sgv::scene::detail {

using geom::M3;
using geom::V3;

namespace {

constexpr double kPi = std::numbers::pi;

// Angle in [0, pi] and unit axis of a proper rotation R (for angle pi the sign of the axis is arbitrary).
void rotation_axis_angle(const M3& R, double& angle, V3& axis) {
  double c = (R[0][0] + R[1][1] + R[2][2] - 1) / 2;
  V3 a{R[2][1] - R[1][2], R[0][2] - R[2][0], R[1][0] - R[0][1]};  // 2 sin(angle) u
  angle = std::atan2(geom::norm(a) / 2, c);  // accurate near 0 and pi, unlike acos
  if (angle < 1e-6) {
    angle = 0;
    axis = {0, 0, 1};
  } else if (kPi - angle > 1e-6) {
    axis = geom::normalized(a);
  } else {
    // R + I = 2 u u^T: take its largest column.
    angle = kPi;
    int best = 0;
    double bn = -1;
    for (int j = 0; j < 3; ++j) {
      V3 col{R[0][j] + (j == 0), R[1][j] + (j == 1), R[2][j] + (j == 2)};
      if (geom::norm(col) > bn) { bn = geom::norm(col); best = j; }
    }
    axis = geom::normalized(V3{R[0][best] + (best == 0), R[1][best] + (best == 1), R[2][best] + (best == 2)});
  }
}

}  // namespace

Motion motion_of(const geom::Affine& G) {
  Motion m;
  const M3& L = G.L;
  const V3& t = G.t;
  if (geom::det(L) > 0) {
    m.kind = MotionKind::Screw;
    rotation_axis_angle(L, m.angle, m.axis);
    if (m.angle == 0) {
      double len = geom::norm(t);
      m.shift = len;
      m.axis = len > 1e-12 ? (1.0 / len) * t : V3{0, 0, 1};
      m.point = {0, 0, 0};
      return m;
    }
    if (m.angle == kPi && geom::dot(m.axis, t) < 0) m.axis = -m.axis;  // 2-fold: positive shift
    m.shift = geom::dot(m.axis, t);
    V3 tp = t - m.shift * m.axis;
    // Point of the axis nearest the origin: p = (t_perp + cot(angle/2) u x t_perp) / 2.
    m.point = 0.5 * (tp + (1.0 / std::tan(m.angle / 2)) * geom::cross(m.axis, tp));
    return m;
  }
  M3 R = geom::scaled(L, -1);  // L = -R
  double angle;
  V3 axis;
  rotation_axis_angle(R, angle, axis);
  if (angle == kPi) {
    // Reflection L = I - 2 n n^T in the plane n.x = (n.t)/2, then the glide t - (n.t) n.
    m.kind = MotionKind::Reflection;
    m.axis = axis;
    double d = geom::dot(axis, t);
    m.point = (d / 2) * axis;
    m.glide = t - d * axis;
    return m;
  }
  if (angle == 0) {
    m.kind = MotionKind::Inversion;
    m.point = 0.5 * t;
    return m;
  }
  // Rotoinversion x -> -R x + t: inversion point p with (I + R) p = t.
  m.kind = MotionKind::Rotoinversion;
  m.axis = axis;
  m.angle = angle;
  M3 IR = R;
  for (int i = 0; i < 3; ++i) IR[i][i] += 1;
  m.point = geom::mul(geom::inverse(IR), t);
  return m;
}

bool clip_line(const M3& Minv, const V3& origin, const std::array<int, 3>& n, const V3& point, const V3& dir, V3& p0,
               V3& p1) {
  V3 f = geom::mul(Minv, point - origin), d = geom::mul(Minv, dir);
  double lo = -1e300, hi = 1e300;
  for (int i = 0; i < 3; ++i) {
    if (std::fabs(d[i]) < 1e-12) {
      if (f[i] < -1e-6 || f[i] > n[i] + 1e-6) return false;
      continue;
    }
    double a = (0 - f[i]) / d[i], b = (n[i] - f[i]) / d[i];
    if (a > b) std::swap(a, b);
    lo = std::max(lo, a);
    hi = std::min(hi, b);
  }
  if (hi - lo < 1e-9) return false;
  p0 = point + lo * dir;
  p1 = point + hi * dir;
  return true;
}

std::vector<V3> clip_plane(const M3& M, const V3& origin, const std::array<int, 3>& n, const V3& point,
                           const V3& normal) {
  // Intersect the plane with the 12 edges of the box, then order the points around their centroid.
  std::vector<V3> pts;
  auto corner = [&](int i, int j, int k) { return geom::mul(M, V3{double(i * n[0]), double(j * n[1]), double(k * n[2])}) + origin; };
  auto side = [&](const V3& p) { return geom::dot(normal, p - point); };
  const int edges[12][6] = {{0, 0, 0, 1, 0, 0}, {0, 1, 0, 1, 1, 0}, {0, 0, 1, 1, 0, 1}, {0, 1, 1, 1, 1, 1},
                            {0, 0, 0, 0, 1, 0}, {1, 0, 0, 1, 1, 0}, {0, 0, 1, 0, 1, 1}, {1, 0, 1, 1, 1, 1},
                            {0, 0, 0, 0, 0, 1}, {1, 0, 0, 1, 0, 1}, {0, 1, 0, 0, 1, 1}, {1, 1, 0, 1, 1, 1}};
  double scale = geom::norm(corner(1, 1, 1) - corner(0, 0, 0));
  double tol = 1e-7 * scale;
  for (const auto& e : edges) {
    V3 a = corner(e[0], e[1], e[2]), b = corner(e[3], e[4], e[5]);
    double sa = side(a), sb = side(b);
    if (std::fabs(sa) <= tol) pts.push_back(a);
    if (std::fabs(sb) <= tol) pts.push_back(b);
    if ((sa < -tol && sb > tol) || (sa > tol && sb < -tol)) pts.push_back(a + (sa / (sa - sb)) * (b - a));
  }
  std::vector<V3> uniq;
  for (const auto& p : pts) {
    bool dup = false;
    for (const auto& q : uniq) dup = dup || geom::norm(p - q) < 1e-6 * scale;
    if (!dup) uniq.push_back(p);
  }
  if (uniq.size() < 3) return {};
  V3 c{0, 0, 0};
  for (const auto& p : uniq) c = c + p;
  c = (1.0 / uniq.size()) * c;
  V3 u = geom::normalized(uniq[0] - c), v = geom::cross(geom::normalized(normal), u);
  std::sort(uniq.begin(), uniq.end(), [&](const V3& p, const V3& q) {
    return std::atan2(geom::dot(p - c, v), geom::dot(p - c, u)) < std::atan2(geom::dot(q - c, v), geom::dot(q - c, u));
  });
  return uniq;
}

}  // namespace sgv::scene::detail
