// Named objects of the conformal model of Euclidean 3-space (seed, appendix A.4): points, planes, translators,
// rotors, motors and general versors, and their conversion to and from 4x4 affine matrices.
#pragma once
#include <array>

#include "sgv/ga/multivector.hpp"

namespace sgv::ga {

using Vec3 = std::array<double, 3>;
using Mat3 = std::array<std::array<double, 3>, 3>;  // row-major: m[row][col]
using Mat4 = std::array<std::array<double, 4>, 4>;  // affine, row-major, last row (0,0,0,1)

Multivector vector(const Vec3& v);                 // v1 e1 + v2 e2 + v3 e3
Multivector point(const Vec3& x);                  // X = x + 1/2 x^2 einf + e0
Vec3 euclidean(const Multivector& X);              // back from a conformal point (normalised by -X.einf)
Multivector plane(const Vec3& unit_normal, double d);  // m = n - d einf: the plane n.x = d
Multivector translator(const Vec3& t);             // T_t = 1 + 1/2 t einf; T^-1 X T translates X by t
Multivector rotor(const Vec3& unit_axis, double angle);  // rotation by angle about the axis through 0

// A versor: a geometric product of k invertible vectors. Its parity (k mod 2) decides the sign of the
// sandwich X -> (-1)^k V^-1 X V (seed eq. A.7). V = A B means "apply A, then B".
struct Versor {
  Multivector mv{1.0};
  int parity = 0;  // 0 for even (rotations, translations, screws), 1 for odd (reflections, glides, ...)
};

Versor versor_of_plane(const Vec3& unit_normal, double d);  // reflection in the plane n.x = d
Versor versor_of_translation(const Vec3& t);
Versor compose(const Versor& first, const Versor& then);    // first, then `then`: mv = first.mv * then.mv
Versor inverse(const Versor& v);
Versor normalized(const Versor& v);  // scale so that V ~V = +-1 (removes drift after many products)

Multivector apply(const Versor& v, const Multivector& X);  // (-1)^k V^-1 X V
Vec3 apply_to_point(const Versor& v, const Vec3& x);

Mat4 to_matrix(const Versor& v);    // the Euclidean isometry as a 4x4 affine matrix (Cartesian)
// Cartan-Dieudonne: an orthogonal linear part W (Cartesian) is a product of at most three reflections through
// the origin, found with Householder steps; the translation is then a translator: V = V_W T_w.
Versor from_matrix(const Mat4& affine);

// Screw motion of a proper isometry (Chasles): rotation by `angle` about the line through `point` with
// direction `axis` (unit), together with `shift` along `axis`. For a pure translation angle = 0 and
// axis = t/|t|, shift = |t|. For the identity everything is zero.
struct Screw {
  Vec3 point{};
  Vec3 axis{0, 0, 1};
  double angle = 0;  // radians, in [0, pi]; the sense is carried by `axis`
  double shift = 0;
};

// Motor log/exp: a motor M (even versor, a rotation and/or translation) is exp(-B/2) for a bivector B built
// from the screw line; motor_exp(s) = exp(-s B/2) gives the continuous motion with s in [0,1].
Screw motor_log(const Versor& motor);
Versor motor_exp(const Screw& screw, double s = 1.0);

}  // namespace sgv::ga
