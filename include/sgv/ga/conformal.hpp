// Named objects of the conformal model of Euclidean 3-space (seed, appendix A.4): points, planes,
// translators, rotors, motors and general versors, and their conversion to and from 4x4 affine matrices.
#pragma once
#include <array>
#include <vector>

#include "sgv/ga/element_kind.hpp"
#include "sgv/ga/linalg.hpp"
#include "sgv/ga/multivector.hpp"

namespace sgv::ga {

Multivector vector(const Vec3& v);     // v1 e1 + v2 e2 + v3 e3
Multivector point(const Vec3& x);      // X = x + 1/2 x^2 einf + e0
Vec3 euclidean(const Multivector& X);  // back from a conformal point (normalised by -X.einf)
// The plane n.x = d as m = n + d einf, so that X.m = n.x - d (X.einf = -1). The seed writes m = n - d einf
// (A.9) with d measured the other way; the Euclidean plane, not the sign of d, is the contract here.
Multivector plane(const Vec3& unit_normal, double d);
Multivector translator(const Vec3& t);                   // T_t = 1 + 1/2 t einf; T^-1 X T translates X by t
Multivector rotor(const Vec3& unit_axis, double angle);  // rotation by angle about the axis through 0

// A versor: a geometric product of k invertible vectors. Its parity (k mod 2) decides the sign of the
// sandwich X -> (-1)^k V^-1 X V (seed eq. A.7). V = A B means "apply A, then B".
struct Versor {
  Multivector mv{1.0};
  int parity = 0;  // 0 for even (rotations, translations, screws), 1 for odd (reflections, glides, ...)
};

Versor versor_of_plane(const Vec3& unit_normal, double d);  // reflection in the plane n.x = d
Versor versor_of_translation(const Vec3& t);
Versor compose(const Versor& first, const Versor& then);  // first, then `then`: mv = first.mv * then.mv
Versor inverse(const Versor& v);
Versor normalized(const Versor& v);  // scale so that V ~V = +-1 (removes drift after many products)

// (-1)^k V^-1 X V for a vector X (points, planes; seed eq. A.7). A blade of grade g gets (-1)^(k g), i.e. the
// odd versor acts on the grade involution of X, so that outer products of transformed vectors stay
// consistent.
Multivector apply(const Versor& v, const Multivector& X);
Vec3 apply_to_point(const Versor& v, const Vec3& x);

Mat4 to_matrix(const Versor& v);  // the Euclidean isometry as a 4x4 affine matrix (Cartesian)
// Cartan-Dieudonne: an orthogonal linear part W (Cartesian) is a product of at most three reflections through
// the origin, found with Householder steps; the translation is then a translator: V = V_W T_w (first W, then
// translate by w: x -> W x + w). Throws std::invalid_argument if W is not orthogonal (tolerance 1e-6) or the
// last row is not (0,0,0,1).
Versor from_matrix(const Mat4& affine);
// The same isometry as at most four plane reflections (Cartan-Dieudonne in E(3)), in the order they act:
// compose(versor_of_plane(p1), versor_of_plane(p2), ...) is the isometry. Not always the fewest (a rotation
// about an axis off the origin gives four): the bisector plane of 0 and g(0) first moves g(0) back to the
// origin, then up to three planes through 0. Same errors as from_matrix.
struct Plane {
  Vec3 normal{0, 0, 1};  // unit
  double d = 0;          // the plane normal.x = d
};
std::vector<Plane> reflection_planes(const Mat4& affine);

// Screw motion of a proper isometry (Chasles): rotation by `angle` about the line through `point` with
// direction `axis` (unit), together with `shift` along `axis`. For a pure translation angle = 0 and
// axis = t/|t|, shift = |t|. For the identity everything is zero.
struct Screw {
  Vec3 point{};
  Vec3 axis{0, 0, 1};
  double angle = 0;  // radians, in [0, pi]; the sense is carried by `axis`
  double shift = 0;
};

// Motor log/exp: a motor M (even versor, a rotation and/or translation) is the exponential of a bivector
// built from its screw line (Chasles); motor_exp(screw, s) is the motion M^s along that screw, s in [0,1]:
// T_{-p} R(axis, s angle) T_{p + s shift axis} (first, then). motor_exp(motor_log(M), 1) is M's isometry (the
// multivector may differ in sign). For a rotation by pi the axis sign is a free choice: its first component
// with |u_i| > 1e-9 is made positive, and `shift` follows. motor_log throws std::invalid_argument for odd
// versors.
Screw motor_log(const Versor& motor);
Versor motor_exp(const Screw& screw, double s = 1.0);
Screw screw_of_matrix(const Mat4& proper);              // the same from a proper affine isometry (det W = +1)
Mat4 screw_matrix(const Screw& screw, double s = 1.0);  // to_matrix(motor_exp(screw, s))

// An improper isometry x -> W x + w (det W = -1) as an animation passes "through" its element. W = -R(axis,
// angle) with R a rotation, angle in [0, pi]:
//   angle = 0:      Inversion through `point` (W = -1); animate a uniform scale 1 -> -1 about `point`.
//   angle = pi:     Mirror or Glide (|glide| > 1e-6): reflection in the plane through `point` with unit
//   normal
//                   `axis`, followed by `glide` (in the plane); animate a scale 1 -> -1 along `axis` about
//                   the plane, plus s * glide.
//   otherwise:      Rotoinversion: rotation by `angle` about the axis through `point`, then inversion through
//                   `point` (ITA's -n has angle 2pi/n: -3 120 deg, -4 90 deg, -6 60 deg); animate rotation by
//                   s * angle together with the uniform scale 1 -> -1 about `point`.
// `point` is the fixed point (inversion, rotoinversion) or the foot of the perpendicular from the origin on
// the mirror plane. Axis sign as for Screw.
struct ImproperMotion {
  ElementKind kind = ElementKind::Inversion;  // Inversion, Mirror, Glide or Rotoinversion
  Vec3 point{};
  Vec3 axis{0, 0, 1};
  double angle = 0;
  Vec3 glide{};  // Mirror and Glide only
};
ImproperMotion improper_decompose(const Versor& odd);  // throws std::invalid_argument for even versors
ImproperMotion improper_of_matrix(const Mat4& improper);
// The pose at s in [0,1]: the identity at s = 0 and the isometry at s = 1; at s = 1/2 the scale passes 0.
// Linear part (1 - 2s) R(axis, s angle) about `point` (inversion, rotoinversion), or
// 1 - 2s axis axis^T about the plane plus s glide (mirror, glide).
Mat4 improper_matrix(const ImproperMotion& m, double s = 1.0);
// The animation pose of any versor at s: screw_matrix(motor_log) for even, improper_matrix for odd versors.
Mat4 motion_matrix(const Versor& v, double s);

// Rotations as glTF quaternions (x, y, z, w).
using Quat = std::array<double, 4>;
Quat quaternion(const Vec3& unit_axis, double angle);  // (sin(a/2) axis, cos(a/2))
// The rotation part of a rotor or motor (its Euclidean even blades 1, e23, e31, e12), normalised; the sign of
// the multivector is kept, so a continuous family of motors gives a continuous quaternion track.
Quat quaternion_of_rotor(const Multivector& rotor);
Quat quaternion_of_matrix(const Mat3& rotation);  // w >= 0
Quat quaternion_from_to(const Vec3& from,
                        const Vec3& to);  // shortest rotation taking unit `from` to unit `to`

// Same Euclidean isometry (V and -V are the same): compares the matrices to `tol`.
bool same_isometry(const Versor& a, const Versor& b, double tol = 1e-9);

}  // namespace sgv::ga
