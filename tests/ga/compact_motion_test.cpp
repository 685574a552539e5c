// The motions read from a motor's or a flector's coefficients (euclidean.hpp: motor_log, improper_decompose)
// against the same read from the full Cl(4,1) multivector (conformal.hpp, through its matrix), the reference.
#include <gtest/gtest.h>

#include <random>

#include "ga_test_util.hpp"
#include "sgv/ga/euclidean.hpp"

namespace sgv::ga {
namespace {

using namespace testing;

void expect_same_screw(const Versor& v, double tol = 1e-10) {
  SCOPED_TRACE(to_string(v.mv));
  const Screw ref = motor_log(v);
  const Motor m = euclidean_versor(v).motor();
  for (double scale : {1.0, -2.5}) {  // the log does not assume a unit motor, nor its sign
    Motor ms = m;
    for (double& c : ms.c) c *= scale;
    const Screw s = motor_log(ms);
    expect_vec_near(s.axis, ref.axis, tol);
    expect_vec_near(s.point, ref.point, tol * (1 + norm(ref.point)));  // far away for small angles
    EXPECT_NEAR(s.angle, ref.angle, tol);
    EXPECT_NEAR(s.shift, ref.shift, tol);
    expect_mat_near(screw_matrix(s, 1), to_matrix(v), 1e-10);
    expect_mat_near(motion_matrix(EuclideanVersor(ms), 0.4), motion_matrix(v, 0.4), 10 * tol);
  }
}

void expect_same_improper(const Versor& v, double tol = 1e-10) {
  SCOPED_TRACE(to_string(v.mv));
  const ImproperMotion ref = improper_decompose(v);
  const Flector f = euclidean_versor(v).flector();
  for (double scale : {1.0, -0.5}) {
    Flector fs = f;
    for (double& c : fs.c) c *= scale;
    const ImproperMotion im = improper_decompose(fs);
    EXPECT_EQ(im.kind, ref.kind);
    expect_vec_near(im.axis, ref.axis, tol);
    expect_vec_near(im.point, ref.point, tol * (1 + norm(ref.point)));
    EXPECT_NEAR(im.angle, ref.angle, tol);
    expect_vec_near(im.glide, ref.glide, tol);
    expect_mat_near(improper_matrix(im, 1), to_matrix(v), 1e-10);
    expect_mat_near(motion_matrix(EuclideanVersor(fs), 0.7), motion_matrix(v, 0.7), 10 * tol);
  }
}

TEST(CompactMotion, RandomMotorsAndFlectors) {
  std::mt19937 rng(30);
  for (int k = 0; k < 200; ++k) {
    Versor v;
    for (int p = 0; p < 1 + k % 4; ++p)
      v = compose(v, versor_of_plane(random_unit(rng), random_vec(rng, 2)[0]));
    if (v.parity)
      expect_same_improper(v);
    else
      expect_same_screw(v);
  }
}

// Every operation of m-3m and 6/mmm, through the origin and off it: half turns, mirrors and glides, where the
// sign of the axis is a convention the two readings must share.
TEST(CompactMotion, CrystallographicOperations) {
  std::mt19937 rng(31);
  for (const auto& ops : {cubic_point_operations(), hexagonal_point_operations()})
    for (const Mat3& w : ops)
      for (const Vec3& t : {Vec3{0, 0, 0}, Vec3{0.5, 0, 0.25}, random_vec(rng, 1)}) {
        const Versor v = from_matrix(affine(w, t));
        if (v.parity)
          expect_same_improper(v);
        else
          expect_same_screw(v);
      }
}

TEST(CompactMotion, NearTheEdges) {
  std::mt19937 rng(32);
  expect_same_screw(Versor{});
  expect_same_screw(versor_of_translation({1, 2, 2}));
  expect_same_screw(versor_of_translation({0, 0, 1e-13}));
  // Near 0 and pi the matrix reading loses digits (its angle is good to ~1e-16 absolute, so to 1e-6
  // relative at 1e-10); exactly 0 and pi are the cases the conventions decide, and there both agree to
  // rounding.
  for (double a : {1e-10, 1e-7, 1e-4, kPi / 2, kPi - 1e-4, kPi - 1e-7, kPi - 1e-10, kPi}) {
    const Vec3 u = random_unit(rng);
    const double tol = (a < 1e-3 || a > kPi - 1e-3) && a != kPi ? 1e-5 : 1e-10;
    const Versor t = versor_of_translation(random_vec(rng, 1));
    expect_same_screw(compose(Versor{rotor(u, a), 0}, t), tol);
    // (a rotoinversion near pi has its fixed point where I + R is nearly singular: only a mirror at pi)
    if (a < 2 || a == kPi) expect_same_improper(compose(Versor{rotor(u, a) * e1() * e2() * e3(), 1}, t), tol);
  }
  // A half turn about (0,-1,1)/sqrt2 reports the axis with its first non-zero component positive.
  const double h = std::sqrt(0.5);
  const Screw s = motor_log(euclidean_versor(Versor{rotor({0, -h, h}, kPi), 0}).motor());
  expect_vec_near(s.axis, {0, h, -h});
  EXPECT_NEAR(s.angle, kPi, 1e-15);
}

}  // namespace
}  // namespace sgv::ga
