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

bool clip_line(const M3& Minv, const V3& origin, const std::array<int, 3>& n, const V3& point, const V3& dir,
               V3& p0, V3& p1) {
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
  auto corner = [&](int i, int j, int k) {
    return geom::mul(M, V3{double(i * n[0]), double(j * n[1]), double(k * n[2])}) + origin;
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

}  // namespace sgv::scene::detail
