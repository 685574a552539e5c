// Motors and flectors <-> full Cl(4,1) multivectors, their affine matrices and their motions (see
// euclidean.hpp).
#include "sgv/ga/euclidean.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "isometry_parts.hpp"

namespace sgv::ga {
namespace {

constexpr Blade kEplus = 0b01000, kEminus = 0b10000;

// The Cl(4,1) blade of a compact blade without einf, and the pair (e+, e-) that its einf blade splits into:
// X einf = X e+ + X e- (einf the last factor, so no reordering sign).
Blade euclidean_part(int blade) {
  return static_cast<Blade>(blade & 7);
}

// Axis (unit) and angle in [0, pi] of the rotation of the quaternion q (any norm): q and -q are the same
// rotation, so the one with w >= 0 is read. The thresholds of the matrix reading (axis_angle in
// conformal.cpp): angle 0 below 1e-12 (axis (0,0,1)), a half turn when 2 sin(angle) <= 1e-12 (axis of
// canonical sign).
void axis_angle(const std::array<double, 4>& quaternion, Vec3& axis, double& angle) {
  auto [x, y, z, w] = quaternion;
  if (w < 0) x = -x, y = -y, z = -z, w = -w;
  const double v = std::sqrt(x * x + y * y + z * z), n2 = v * v + w * w;
  angle = 2 * std::atan2(v, w);
  if (angle < 1e-12) {
    axis = {0, 0, 1};
    angle = 0;
    return;
  }
  axis = (1 / v) * Vec3{x, y, z};
  if (4 * v * w <= 1e-12 * n2) {  // 2 sin(angle) = 4 v w / |q|^2
    axis = detail::canonical_sign(axis);
    angle = std::numbers::pi;
  }
}

}  // namespace

namespace {
// The rotation R of A (axis, angle) and the affine parts x -> W x + t, W = +-R, of coefficients c of kind P.
template <int P>
struct Parts {
  Vec3 axis, t;
  double angle;
  Mat3 w;
  explicit Parts(const double* c) {
    axis_angle(euclidean_detail::quaternion_of<P>(c), axis, angle);
    euclidean_detail::affine_parts<P>(c, w, t);
  }
};
}  // namespace

Screw motor_log(const Motor& m) {
  const Parts<0> p(m.c.data());
  return detail::screw_of(p.axis, p.angle, p.t);
}

ImproperMotion improper_decompose(const Flector& f) {
  const Parts<1> p(f.c.data());
  return detail::improper_of(p.axis, p.angle, scaled(p.w, -1), p.t);
}

Mat4 motion_matrix(const EuclideanVersor& v, double s) {
  return v.is_motor() ? screw_matrix(motor_log(v.motor()), s)
                      : improper_matrix(improper_decompose(v.flector()), s);
}

EuclideanVersor euclidean_versor(const Versor& v) {
  using euclidean_detail::kBladeOf;
  using euclidean_detail::kInf;
  EuclideanVersor e;
  e.parity = v.parity & 1;
  const double scale = max_abs(v.mv), tol = 1e-9 * (scale > 0 ? scale : 1);
  Multivector rest = v.mv;
  for (int i = 0; i < 8; ++i) {
    const int blade = kBladeOf[e.parity][i];
    const Blade b = euclidean_part(blade);
    if (blade & kInf) {
      const double p = rest.c[b | kEplus], m = rest.c[b | kEminus];
      if (std::fabs(p - m) > tol)  // an e0 component: (e- - e+)/2
        throw std::invalid_argument("euclidean_versor: not a Euclidean versor (e0 component): " +
                                    to_string(v.mv));
      e.c[i] = 0.5 * (p + m);
      rest.c[b | kEplus] = rest.c[b | kEminus] = 0;
    } else {
      e.c[i] = rest.c[b];
      rest.c[b] = 0;
    }
  }
  if (max_abs(rest) > tol)
    throw std::invalid_argument("euclidean_versor: blades outside the Euclidean versors of parity " +
                                std::to_string(e.parity) + ": " + to_string(v.mv));
  return e;
}

Versor to_versor(const EuclideanVersor& e) {
  using euclidean_detail::kBladeOf;
  using euclidean_detail::kInf;
  Versor v;
  v.mv.c[0] = 0;
  v.parity = e.parity;
  for (int i = 0; i < 8; ++i) {
    const int blade = kBladeOf[e.parity][i];
    const Blade b = euclidean_part(blade);
    if (blade & kInf)
      v.mv.c[b | kEplus] = v.mv.c[b | kEminus] = e.c[i];
    else
      v.mv.c[b] = e.c[i];
  }
  return v;
}

void euclidean_detail::throw_not_a_versor() {
  throw std::invalid_argument("normalized: not a Euclidean versor (A ~A = 0)");
}

}  // namespace sgv::ga
