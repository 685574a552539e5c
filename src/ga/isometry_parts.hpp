// Internal to src/ga: the steps shared by the two readings of an isometry's motion, from its affine matrix
// (conformal.cpp) and from the coefficients of a motor or flector (euclidean.cpp).
#pragma once
#include "sgv/ga/conformal.hpp"

namespace sgv::ga::detail {

// The first component with |u_i| > 1e-9 made positive (the deterministic sign of an axis or normal).
Vec3 canonical_sign(const Vec3& u);
// The screw of x -> R x + t, R the rotation by `angle` in [0, pi] about the unit `axis` (angle 0: none).
Screw screw_of(const Vec3& axis, double angle, const Vec3& t);
// The motion of x -> -R x + w, R as above (also given as its matrix `r`; axis_angle's conventions).
ImproperMotion improper_of(const Vec3& axis, double angle, const Mat3& r, const Vec3& w);

}  // namespace sgv::ga::detail
