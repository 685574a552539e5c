// The conformal model of Euclidean 3-space (seed, appendix A.4): points, planes, translators, rotors,
// versors, and their conversion to and from 4x4 affine matrices.
#include "sgv/ga/conformal.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "isometry_parts.hpp"

namespace sgv::ga {
using detail::canonical_sign;
namespace {

constexpr Blade kE1 = 0b001, kE2 = 0b010, kE3 = 0b100, kE12 = 0b011, kE13 = 0b101, kE23 = 0b110;
constexpr Blade kEplus = 0b01000, kEminus = 0b10000;

// Rotation matrix about a unit axis (Rodrigues): c I + s [u]x + (1 - c) u u^T.
Mat3 rotation_matrix(const Vec3& u, double angle) {
  const double c = std::cos(angle), s = std::sin(angle), k = 1 - c;
  return {{{c + k * u[0] * u[0], k * u[0] * u[1] - s * u[2], k * u[0] * u[2] + s * u[1]},
           {k * u[1] * u[0] + s * u[2], c + k * u[1] * u[1], k * u[1] * u[2] - s * u[0]},
           {k * u[2] * u[0] - s * u[1], k * u[2] * u[1] + s * u[0], c + k * u[2] * u[2]}}};
}

// Axis (unit) and angle in [0, pi] of a rotation matrix. Angle 0 gives axis (0,0,1).
void axis_angle(const Mat3& r, Vec3& axis, double& angle) {
  const Vec3 skew{r[2][1] - r[1][2], r[0][2] - r[2][0], r[1][0] - r[0][1]};  // 2 sin(angle) axis
  const double c = std::fmax(-1.0, std::fmin(1.0, (r[0][0] + r[1][1] + r[2][2] - 1) / 2));
  const double s2 = norm(skew);
  angle = std::atan2(s2 / 2, c);
  if (angle < 1e-12) {
    axis = {0, 0, 1};
    angle = 0;
    return;
  }
  if (c > -0.5) {  // well away from pi: the skew part is accurate
    axis = (1 / s2) * skew;
    return;
  }
  // Near pi use the symmetric part (R + R^T)/2 - c I = (1 - c) u u^T: take its largest column.
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (r[i][i] > r[k][k]) k = i;
  Vec3 col;
  for (int i = 0; i < 3; ++i) col[i] = (r[i][k] + r[k][i]) / 2 - (i == k ? c : 0.0);
  axis = (1 / norm(col)) * col;
  if (s2 > 1e-12) {  // the skew part still tells the sense
    axis = dot(axis, skew) < 0 ? -axis : axis;
  } else {  // a half turn (to rounding): the sense is free, pick the canonical sign
    axis = canonical_sign(axis);
    angle = std::numbers::pi;
  }
}

std::string matrix_text(const Mat4& m) {
  std::string s = "[";
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) s += std::to_string(m[i][j]) + (j < 3 ? " " : i < 3 ? "; " : "]");
  return s;
}

// The linear part W of an affine isometry; throws unless W^T W = 1 (to 1e-6) and the last row is (0,0,0,1).
Mat3 checked_linear_part(const Mat4& a, const char* who) {
  const Mat3 w = linear_part(a);
  bool ok = std::fabs(a[3][0]) + std::fabs(a[3][1]) + std::fabs(a[3][2]) + std::fabs(a[3][3] - 1) < 1e-9;
  for (int i = 0; i < 3 && ok; ++i)
    for (int j = 0; j < 3 && ok; ++j) {
      double g = 0;  // (W^T W)_ij
      for (int k = 0; k < 3; ++k) g += w[k][i] * w[k][j];
      ok = std::isfinite(g) && std::fabs(g - (i == j ? 1.0 : 0.0)) < 1e-6;
    }
  for (int i = 0; i < 3 && ok; ++i) ok = std::isfinite(a[i][3]);
  if (!ok) throw std::invalid_argument(std::string(who) + ": not an affine isometry: " + matrix_text(a));
  return w;
}

// Householder: H_k ... H_1 W = I column by column, so W = H_1 ... H_k. Returns the unit normals in the order
// they act (H_k first), at most three; empty for W = I.
std::vector<Vec3> householder_normals(const Mat3& w) {
  Mat3 cur = w;
  std::vector<Vec3> normals;
  for (int j = 0; j < 3; ++j) {
    Vec3 n{cur[0][j], cur[1][j], cur[2][j]};
    n[j] -= 1;
    const double len = norm(n);
    if (len < 1e-9) continue;
    n = canonical_sign((1 / len) * n);
    Mat3 next{};  // (I - 2 n n^T) cur
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        next[r][c] = cur[r][c] - 2 * n[r] * (n[0] * cur[0][c] + n[1] * cur[1][c] + n[2] * cur[2][c]);
    cur = next;
    normals.insert(normals.begin(), n);  // the reflection found last acts first
  }
  return normals;
}
}  // namespace

Multivector vector(const Vec3& v) {
  Multivector m;
  m.c[kE1] = v[0];
  m.c[kE2] = v[1];
  m.c[kE3] = v[2];
  return m;
}

// X = x + 1/2 x^2 einf + e0 (seed eq. A.8); einf = e- + e+, e0 = (e- - e+)/2.
Multivector point(const Vec3& x) {
  Multivector m = vector(x);
  const double h = 0.5 * dot(x, x);
  m.c[kEplus] = h - 0.5;
  m.c[kEminus] = h + 0.5;
  return m;
}

Vec3 euclidean(const Multivector& X) {
  const double w = X.c[kEminus] - X.c[kEplus];  // -X.einf, the e0 coefficient
  if (!(std::fabs(w) > 1e-300)) throw std::invalid_argument("euclidean: not a finite point: " + to_string(X));
  return {X.c[kE1] / w, X.c[kE2] / w, X.c[kE3] / w};
}

// m = n + d einf: X.m = n.x - d vanishes on the plane n.x = d (seed eq. A.9 up to the sign of d).
Multivector plane(const Vec3& unit_normal, double d) {
  return vector(unit_normal) + d * einf();
}

// T_t = 1 + 1/2 t einf (seed eq. A.10); T^-1 X T = X translated by +t.
Multivector translator(const Vec3& t) {
  return Multivector(1.0) + 0.5 * (vector(t) * einf());
}

// R = cos(a/2) + sin(a/2) (u1 e23 + u2 e31 + u3 e12): R^-1 x R rotates x by a, right-handed about u (seed
// A.6).
Multivector rotor(const Vec3& u, double angle) {
  const double c = std::cos(angle / 2), s = std::sin(angle / 2);
  Multivector m(c);
  m.c[kE23] = s * u[0];
  m.c[kE13] = -s * u[1];
  m.c[kE12] = s * u[2];
  return m;
}

Versor versor_of_plane(const Vec3& unit_normal, double d) {
  return {plane(unit_normal, d), 1};
}
Versor versor_of_translation(const Vec3& t) {
  return {translator(t), 0};
}
Versor compose(const Versor& first, const Versor& then) {
  return {first.mv * then.mv, (first.parity + then.parity) & 1};
}
Versor inverse(const Versor& v) {
  return {versor_inverse(v.mv), v.parity};
}
Versor normalized(const Versor& v) {
  const double n = norm2(v.mv);
  if (n == 0.0 || !std::isfinite(n))
    throw std::invalid_argument("normalized: not a versor: " + to_string(v.mv));
  return {(1.0 / std::sqrt(std::fabs(n))) * v.mv, v.parity};
}

// (-1)^k V^-1 X V (seed eq. A.7), extended to blades of any grade through the grade involution.
Multivector apply(const Versor& v, const Multivector& X) {
  return versor_inverse(v.mv) * ((v.parity ? grade_involution(X) : X) * v.mv);
}
Vec3 apply_to_point(const Versor& v, const Vec3& x) {
  return euclidean(apply(v, point(x)));
}

// Column j of W is the normal of the image of the plane e_j (through 0); w is the image of the origin e0.
// Only the needed blades of the sandwich V^-1 (X V^) are computed, over the non-zero blades of V^-1.
Mat4 to_matrix(const Versor& v) {
  const Multivector inv = versor_inverse(v.mv);
  const Multivector vhat = v.parity ? -v.mv : v.mv;  // the (-1)^k of eq. A.7 for vectors
  int n = 0;
  Blade nz[kBlades];
  for (int i = 0; i < kBlades; ++i)
    if (inv.c[i] != 0.0) nz[n++] = static_cast<Blade>(i);
  auto coefficient = [&](const Multivector& right, Blade k) {  // (inv * right)[k]
    double s = 0;
    for (int q = 0; q < n; ++q) s += blade_sign(nz[q], nz[q] ^ k) * inv.c[nz[q]] * right.c[nz[q] ^ k];
    return s;
  };
  Mat4 m{};
  for (int j = 0; j < 3; ++j) {
    const Multivector right = blade_product(static_cast<Blade>(1 << j), vhat);
    for (int i = 0; i < 3; ++i) m[i][j] = coefficient(right, static_cast<Blade>(1 << i));
  }
  const Multivector right = 0.5 * (blade_product(kEminus, vhat) - blade_product(kEplus, vhat));  // e0 V
  Multivector origin;
  for (Blade b : {kE1, kE2, kE3, kEplus, kEminus}) origin.c[b] = coefficient(right, b);
  const Vec3 w = euclidean(origin);
  for (int i = 0; i < 3; ++i) m[i][3] = w[i];
  m[3] = {0, 0, 0, 1};
  return m;
}

Versor from_matrix(const Mat4& a) {
  Versor vw;
  for (const Vec3& n : householder_normals(checked_linear_part(a, "from_matrix")))
    vw = compose(vw, Versor{vector(n), 1});
  return compose(vw, versor_of_translation(translation_part(a)));
}

// Cartan-Dieudonne with at most four planes: the bisector plane H0 of 0 and w = g(0) gives g = H0 after g',
// where g' = H0 g fixes the origin and has linear part H0_lin W (at most three Householder planes).
std::vector<Plane> reflection_planes(const Mat4& a) {
  Mat3 w = checked_linear_part(a, "reflection_planes");
  const Vec3 t = translation_part(a);
  const double len = norm(t);
  Vec3 n0{};
  if (len > 1e-12) {
    n0 = (1 / len) * t;
    Mat3 hw{};  // (I - 2 n0 n0^T) W
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        hw[r][c] = w[r][c] - 2 * n0[r] * (n0[0] * w[0][c] + n0[1] * w[1][c] + n0[2] * w[2][c]);
    w = hw;
  }
  std::vector<Plane> planes;
  for (const Vec3& n : householder_normals(w)) planes.push_back({n, 0});
  if (len > 1e-12) planes.push_back({n0, len / 2});
  return planes;
}

Screw screw_of_matrix(const Mat4& m) {
  const Mat3 r = linear_part(m);
  if (det(r) < 0) throw std::invalid_argument("screw_of_matrix: improper isometry: " + matrix_text(m));
  Vec3 axis;
  double angle;
  axis_angle(r, axis, angle);
  return detail::screw_of(axis, angle, translation_part(m));
}

Screw motor_log(const Versor& motor) {
  if (motor.parity) throw std::invalid_argument("motor_log: odd versor (improper): " + to_string(motor.mv));
  return screw_of_matrix(to_matrix(motor));
}

// T_{-p} R T_p = R + 1/2 (R p - p R) einf (einf commutes with R, and (p einf)^2 = 0), then the shift along
// the axis. Written out so that a far-away axis point (small angles) causes no cancellation.
Versor motor_exp(const Screw& sc, double s) {
  const Multivector r = rotor(sc.axis, s * sc.angle), b = grade(r, 2), p = vector(sc.point);
  const Multivector line = r + 0.5 * ((b * p - p * b) * einf());  // R p - p R = B p - p B
  return {line * translator((s * sc.shift) * sc.axis), 0};
}

Mat4 screw_matrix(const Screw& sc, double s) {
  const double a = s * sc.angle, h = std::sin(a / 2);
  // x -> R (x - p) + p + s shift u, with (1 - R) p = 2 sin^2(a/2) p - sin(a) u x p for p perpendicular to u.
  const Vec3 p = sc.point - dot(sc.point, sc.axis) * sc.axis;
  const Vec3 t = (2 * h * h) * p - std::sin(a) * cross(sc.axis, p);
  return affine(rotation_matrix(sc.axis, a), t + (s * sc.shift) * sc.axis);
}

ImproperMotion improper_of_matrix(const Mat4& m) {
  const Mat3 r = scaled(linear_part(m), -1);  // R = -W
  if (det(r) < 0) throw std::invalid_argument("improper_of_matrix: proper isometry: " + matrix_text(m));
  Vec3 axis;
  double angle;
  axis_angle(r, axis, angle);
  return detail::improper_of(axis, angle, r, translation_part(m));
}

ImproperMotion improper_decompose(const Versor& odd) {
  if (!odd.parity)
    throw std::invalid_argument("improper_decompose: even versor (proper): " + to_string(odd.mv));
  return improper_of_matrix(to_matrix(odd));
}

Mat4 improper_matrix(const ImproperMotion& im, double s) {
  Mat3 lin = identity3();
  Vec3 extra{};
  const double k = 1 - 2 * s;
  if (im.kind == ElementKind::Mirror || im.kind == ElementKind::Glide) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) lin[i][j] -= 2 * s * im.axis[i] * im.axis[j];
    extra = s * im.glide;
  } else {
    lin = rotation_matrix(im.axis, s * im.angle);
    for (auto& row : lin)
      for (double& x : row) x *= k;
  }
  // x -> L (x - p) + p + extra
  return affine(lin, im.point - mul(lin, im.point) + extra);
}

Mat4 motion_matrix(const Versor& v, double s) {
  return v.parity ? improper_matrix(improper_decompose(v), s) : screw_matrix(motor_log(v), s);
}

Quat quaternion(const Vec3& u, double angle) {
  const double s = std::sin(angle / 2);
  return {s * u[0], s * u[1], s * u[2], std::cos(angle / 2)};
}

Quat quaternion_of_rotor(const Multivector& r) {
  Quat q{r.c[kE23], -r.c[kE13], r.c[kE12], r.c[0]};
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (!(n > 1e-300)) throw std::invalid_argument("quaternion_of_rotor: no rotation part: " + to_string(r));
  for (double& x : q) x /= n;
  return q;
}

Quat quaternion_of_matrix(const Mat3& r) {
  Vec3 axis;
  double angle;
  axis_angle(r, axis, angle);
  return quaternion(axis, angle);  // angle in [0, pi] so w = cos(angle/2) >= 0
}

Quat quaternion_from_to(const Vec3& from, const Vec3& to) {
  const Vec3 c = cross(from, to);
  const double d = dot(from, to), s = norm(c);
  if (s < 1e-12) {
    if (d > 0) return {0, 0, 0, 1};
    // Antiparallel: half turn about any axis perpendicular to `from`.
    Vec3 p = std::fabs(from[0]) < 0.9 ? cross(from, Vec3{1, 0, 0}) : cross(from, Vec3{0, 1, 0});
    return quaternion((1 / norm(p)) * p, std::numbers::pi);
  }
  return quaternion((1 / s) * c, std::atan2(s, d));
}

Vec3 detail::canonical_sign(const Vec3& u) {
  for (double x : u)
    if (std::fabs(x) > 1e-9) return x < 0 ? -u : u;
  return u;
}

Screw detail::screw_of(const Vec3& axis, double angle, const Vec3& t) {
  Screw s;
  s.axis = axis;
  s.angle = angle;
  if (angle == 0) {  // pure translation or identity
    const double len = norm(t);
    if (len > 1e-12) {
      s.axis = (1 / len) * t;
      s.shift = len;
    }
    return s;
  }
  // t = shift u + (I - R) p with p perpendicular to u: p = (t_perp + cot(angle/2) u x t_perp) / 2.
  s.shift = dot(t, axis);
  const Vec3 tp = t - s.shift * axis;
  s.point = 0.5 * (tp + (1 / std::tan(angle / 2)) * cross(axis, tp));
  return s;
}

ImproperMotion detail::improper_of(const Vec3& axis, double angle, const Mat3& r, const Vec3& w) {
  ImproperMotion im;
  im.axis = axis;
  im.angle = angle;
  if (angle == 0) {
    im.kind = ElementKind::Inversion;
    im.point = 0.5 * w;
  } else if (angle > std::numbers::pi - 1e-9) {
    // Reflection in n.x = d is x -> x - 2 (n.x - d) n, so w = 2 d n + glide.
    im.angle = std::numbers::pi;
    im.axis = canonical_sign(axis);
    const double d = dot(w, im.axis) / 2;
    im.point = d * im.axis;
    im.glide = w - (2 * d) * im.axis;
    im.kind = dot(im.glide, im.glide) > 1e-12 ? ElementKind::Glide : ElementKind::Mirror;
  } else {
    // Fixed point c = -R c + w, i.e. (I + R) c = w (I + R is invertible for angle < pi): Cramer's rule.
    im.kind = ElementKind::Rotoinversion;
    Mat3 a = r;
    for (int i = 0; i < 3; ++i) a[i][i] += 1;
    const double d = det(a);
    for (int k = 0; k < 3; ++k) {
      Mat3 ak = a;
      for (int i = 0; i < 3; ++i) ak[i][k] = w[i];
      im.point[k] = det(ak) / d;
    }
  }
  return im;
}

bool same_isometry(const Versor& a, const Versor& b, double tol) {
  return a.parity == b.parity && max_abs_diff(to_matrix(a), to_matrix(b)) <= tol;
}

}  // namespace sgv::ga
