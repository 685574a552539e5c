#include "motion.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace sgv::scene::detail {

using geom::M3;
using geom::V3;

Motion motion_of(const Operation& operation, const M3& P, const V3& origin) {
  const ga::EuclideanVersor& v = operation.versor;
  if (v.is_motor() != operation.op.is_proper())
    throw std::invalid_argument("motion_of: the versor of " + operation.op.triplet() + " is a " +
                                (v.is_motor() ? "motor" : "flector") + ", the operation is not");
  auto point = [&](const ga::Vec3& x) { return geom::mul(P, x) + origin; };
  auto dir = [&](const ga::Vec3& x) { return geom::mul(P, x); };
  Motion m;
  if (v.is_motor()) {
    const ga::Screw s = ga::motor_log(v.motor());
    m.kind = std::fabs(s.shift) > 1e-6 ? ga::ElementKind::Screw : ga::ElementKind::Rotation;
    m.point = point(s.point);
    m.axis = dir(s.axis);
    m.angle = s.angle;
    m.shift = s.shift;
  } else {
    const ga::ImproperMotion im = ga::improper_decompose(v.flector());
    m.point = point(im.point);
    m.axis = dir(im.axis);
    m.angle = im.angle;
    m.glide = dir(im.glide);
    m.kind = im.kind;
  }
  if (geom::norm(m.axis) < 1e-9) m.axis = {0, 0, 1};  // identity: any axis
  m.axis = geom::normalized(m.axis);
  return m;
}

bool clip_line(const M3& Minv, const V3& origin, const std::array<int, 3>& lo_box,
               const std::array<int, 3>& hi_box, const V3& point, const V3& dir, V3& p0, V3& p1) {
  V3 f = geom::mul(Minv, point - origin), d = geom::mul(Minv, dir);
  double lo = -1e300, hi = 1e300;
  for (int i = 0; i < 3; ++i) {
    if (std::fabs(d[i]) < 1e-12) {
      if (f[i] < lo_box[i] - 1e-6 || f[i] > hi_box[i] + 1e-6) return false;
      continue;
    }
    double a = (lo_box[i] - f[i]) / d[i], b = (hi_box[i] - f[i]) / d[i];
    if (a > b) std::swap(a, b);
    lo = std::max(lo, a);
    hi = std::min(hi, b);
  }
  if (hi - lo < 1e-9) return false;
  p0 = point + lo * dir;
  p1 = point + hi * dir;
  return true;
}

std::vector<V3> clip_plane(const M3& M, const V3& origin, const std::array<int, 3>& lo,
                           const std::array<int, 3>& hi, const V3& point, const V3& normal) {
  // Intersect the plane with the 12 edges of the box, then order the points around their centroid.
  std::vector<V3> pts;
  auto corner = [&](int i, int j, int k) {
    return geom::mul(M, V3{double(i ? hi[0] : lo[0]), double(j ? hi[1] : lo[1]), double(k ? hi[2] : lo[2])}) +
           origin;
  };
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
    return std::atan2(geom::dot(p - c, v), geom::dot(p - c, u)) <
           std::atan2(geom::dot(q - c, v), geom::dot(q - c, u));
  });
  return uniq;
}

bool clip_to_cylinder(const V3& centre, const V3& axis, double r, V3& p0, V3& p1) {
  // |perp(p0 + t (p1 - p0) - centre)|^2 <= r^2 for t in [0, 1]: a quadratic in t
  auto perp = [&](const V3& v) { return v - geom::dot(v, axis) * axis; };
  const V3 q = perp(p0 - centre), d = perp(p1 - p0);
  const double a = geom::dot(d, d), b = 2 * geom::dot(q, d), c = geom::dot(q, q) - r * r;
  double lo = 0, hi = 1;
  if (a < 1e-18) {
    if (c > 1e-9) return false;
  } else {
    const double disc = b * b - 4 * a * c;
    if (disc <= 0) return false;
    lo = std::max(lo, (-b - std::sqrt(disc)) / (2 * a));
    hi = std::min(hi, (-b + std::sqrt(disc)) / (2 * a));
  }
  if (hi - lo < 1e-9) return false;
  const V3 a0 = p0, e = p1 - p0;
  p0 = a0 + lo * e;
  p1 = a0 + hi * e;
  return true;
}

std::vector<V3> clip_to_cylinder(const V3& centre, const V3& axis, double r, const std::vector<V3>& polygon) {
  if (polygon.size() < 3) return polygon;
  const V3 n = geom::normalized(geom::cross(polygon[1] - polygon[0], polygon[2] - polygon[0]));
  const double across = std::fabs(geom::dot(n, axis));
  if (across > 1 - 1e-9) {  // across the axis: the disc where the plane meets the cylinder
    const V3 foot = centre + geom::dot(polygon[0] - centre, axis) * axis;
    V3 u = geom::normalized(polygon[0] - foot);
    if (geom::norm(polygon[0] - foot) < 1e-9) u = geom::normalized(polygon[1] - foot);
    const V3 v = geom::cross(axis, u);
    std::vector<V3> disc;
    for (int k = 0; k < 48; ++k) {
      const double t = 2 * 3.14159265358979323846 * k / 48;
      disc.push_back(foot + (r * std::cos(t)) * u + (r * std::sin(t)) * v);
    }
    return disc;
  }
  if (across > 1e-9) return polygon;  // inclined: no rod group has one
  // along the axis: the strip |s| <= w, s the coordinate across the axis in the plane
  const V3 u = geom::normalized(geom::cross(n, axis));
  const double dist = geom::dot(polygon[0] - centre, n);
  if (r * r - dist * dist <= 0) return {};
  const double w = std::sqrt(r * r - dist * dist);
  std::vector<V3> out = polygon;
  for (double sign : {1.0, -1.0}) {  // Sutherland-Hodgman against sign * s <= w
    std::vector<V3> in = std::move(out);
    out.clear();
    auto f = [&](const V3& p) { return sign * geom::dot(p - centre, u) - w; };
    for (std::size_t i = 0; i < in.size(); ++i) {
      const V3 &a = in[i], &b = in[(i + 1) % in.size()];
      const double fa = f(a), fb = f(b);
      if (fa <= 0) out.push_back(a);
      if ((fa < 0 && fb > 0) || (fa > 0 && fb < 0)) out.push_back(a + (fa / (fa - fb)) * (b - a));
    }
  }
  return out.size() < 3 ? std::vector<V3>{} : out;
}

}  // namespace sgv::scene::detail
