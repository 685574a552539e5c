// Motor log/exp (screw motions, Chasles) and the decomposition of improper isometries used for animation.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <stdexcept>

#include "ga_test_util.hpp"
#include "sgv/ga/conformal.hpp"

using namespace sgv::ga;
using namespace sgv::ga::testing;

namespace {

// Invariants of a screw of M, and exp(log(M)) = M at s = 1, half-way squared = M, s = 0 the identity.
void check_screw(const Versor& m) {
  const Screw sc = motor_log(m);
  const Mat4 mm = to_matrix(m);
  EXPECT_NEAR(dot(sc.axis, sc.axis), 1, 1e-12);
  EXPECT_GE(sc.angle, 0);
  EXPECT_LE(sc.angle, kPi);
  const Vec3 moved = mat_apply(mm, sc.point);  // a point on the axis only slides along it
  expect_vec_near(moved, {sc.point[0] + sc.shift * sc.axis[0], sc.point[1] + sc.shift * sc.axis[1],
                          sc.point[2] + sc.shift * sc.axis[2]});
  EXPECT_NEAR(dot(sc.point, sc.axis), 0, 1e-10);
  EXPECT_TRUE(same_isometry(motor_exp(sc, 1), m, 1e-10));
  expect_mat_near(screw_matrix(sc, 1), mm);
  expect_mat_near(motion_matrix(m, 1), mm);
  expect_mat_near(to_matrix(motor_exp(sc, 0)), to_matrix(Versor{}));
  const Versor half = motor_exp(sc, 0.5);
  EXPECT_TRUE(same_isometry(compose(half, half), m, 1e-10));
  for (double s : {0.25, 0.7}) expect_mat_near(screw_matrix(sc, s), to_matrix(motor_exp(sc, s)));
}

Vec3 scaled_axis(const Vec3& u, double s) {
  return {s * u[0], s * u[1], s * u[2]};
}

Mat3 negated(Mat3 m) {
  for (auto& row : m)
    for (double& x : row) x = -x;
  return m;
}

}  // namespace

TEST(Motor, ExpLogOfRandomMotors) {
  std::mt19937 rng(20);
  std::uniform_real_distribution<double> ang(0.01, kPi - 0.01);
  for (int trial = 0; trial < 40; ++trial) {
    const Versor r{rotor(random_unit(rng), ang(rng)), 0};
    const Versor t = versor_of_translation(random_vec(rng, 3));
    check_screw(trial % 2 ? compose(r, t) : compose(t, r));
  }
}

TEST(Motor, ExpLogOfProperCrystallographicOperations) {
  std::mt19937 rng(21);
  for (const auto& ops : {cubic_point_operations(), hexagonal_point_operations()})
    for (const Mat3& w : ops)
      if (det3(w) > 0) {
        check_screw(from_matrix(affine(w, {0, 0, 0})));
        check_screw(from_matrix(affine(w, random_vec(rng, 1))));
      }
}

TEST(Motor, IdentityAndPureTranslation) {
  const Screw id = motor_log(Versor{});
  EXPECT_EQ(id.angle, 0);
  EXPECT_EQ(id.shift, 0);
  expect_vec_near(id.point, {0, 0, 0});
  check_screw(Versor{});
  const Screw tr = motor_log(versor_of_translation({1, 2, 2}));
  EXPECT_EQ(tr.angle, 0);
  EXPECT_NEAR(tr.shift, 3, 1e-12);
  expect_vec_near(tr.axis, {1.0 / 3, 2.0 / 3, 2.0 / 3});
  expect_vec_near(apply_to_point(motor_exp(tr, 0.5), {0, 0, 0}), {0.5, 1, 1});
  check_screw(versor_of_translation({1, 2, 2}));
  check_screw(versor_of_translation({0, 0, 1e-13}));  // below tolerance: the identity, still consistent
}

TEST(Motor, HalfTurnsHaveADeterministicAxis) {
  // 2-fold along x through (0,1,0): (x, 2-y, -z); the axis is given as -x but reported as +x.
  const Versor two = compose(compose(versor_of_translation({0, -1, 0}), Versor{rotor({-1, 0, 0}, kPi), 0}),
                             versor_of_translation({0, 1, 0}));
  expect_mat_near(to_matrix(two), {{{1, 0, 0, 0}, {0, -1, 0, 2}, {0, 0, -1, 0}, {0, 0, 0, 1}}});
  Screw s = motor_log(two);
  EXPECT_NEAR(s.angle, kPi, 1e-12);
  expect_vec_near(s.axis, {1, 0, 0});
  expect_vec_near(s.point, {0, 1, 0});
  EXPECT_NEAR(s.shift, 0, 1e-12);
  check_screw(two);
  // 2_1 screw: (x - 1/2, 2-y, -z): shift follows the chosen axis sign.
  const Versor screw21 = compose(two, versor_of_translation({-0.5, 0, 0}));
  s = motor_log(screw21);
  expect_vec_near(s.axis, {1, 0, 0});
  EXPECT_NEAR(s.shift, -0.5, 1e-12);
  check_screw(screw21);
  // Half turn about (0,-1,1)/sqrt2: the first non-zero component is made positive.
  const double h = std::sqrt(0.5);
  s = motor_log(Versor{rotor({0, -h, h}, kPi), 0});
  expect_vec_near(s.axis, {0, h, -h});
  check_screw(Versor{rotor({0, -h, h}, kPi), 0});
}

TEST(Motor, RotationsWithoutTranslationAndNearEdges) {
  const Screw s = motor_log(Versor{rotor({0, 0, -1}, kPi / 2), 0});
  expect_vec_near(s.axis, {0, 0, -1});
  EXPECT_NEAR(s.angle, kPi / 2, 1e-12);
  EXPECT_NEAR(s.shift, 0, 1e-12);
  expect_vec_near(s.point, {0, 0, 0});
  std::mt19937 rng(22);
  for (double a : {1e-10, 1e-7, 1e-4, kPi - 1e-4, kPi - 1e-7, kPi - 1e-10, kPi}) {
    const Vec3 u = random_unit(rng);
    check_screw(Versor{rotor(u, a), 0});
    const Versor m = compose(Versor{rotor(u, a), 0}, versor_of_translation(random_vec(rng, 1)));
    const Screw sc = motor_log(m);
    EXPECT_TRUE(same_isometry(motor_exp(sc, 1), m, 1e-10)) << a;
    // Near a half turn the sense is read from the matrix: the reversed axis would be off by 2 (pi - a).
    check_screw(Versor{rotor(scaled_axis(u, -1), a), 0});
    expect_mat_near(screw_matrix(sc, 1), to_matrix(m));
  }
  EXPECT_THROW(motor_log(versor_of_plane({1, 0, 0}, 0)), std::invalid_argument);
  EXPECT_THROW(screw_of_matrix(affine(negated(cubic_point_operations()[0]), {0, 0, 0})),
               std::invalid_argument);
}

TEST(Motor, ExpIsContinuousInS) {
  // Small steps in s give small steps in the multivector (no sign flips: a quaternion track can follow it).
  const Versor m = compose(Versor{rotor({0, 0.6, 0.8}, 3.0), 0}, versor_of_translation({1, -2, 0.5}));
  const Screw sc = motor_log(m);
  Versor prev = motor_exp(sc, 0);
  for (int k = 1; k <= 100; ++k) {
    const Versor cur = motor_exp(sc, k / 100.0);
    EXPECT_LT(max_abs(cur.mv - prev.mv), 0.1) << k;
    prev = cur;
  }
}

TEST(Improper, EndpointsForAllCubicAndHexagonalOperations) {
  std::mt19937 rng(23);
  using K = ElementKind;
  std::map<K, int> cubic, hex;
  for (int which = 0; which < 2; ++which)
    for (const Mat3& w : which ? hexagonal_point_operations() : cubic_point_operations()) {
      if (det3(w) > 0) continue;
      for (const Vec3& t : {Vec3{0, 0, 0}, random_vec(rng, 1)}) {
        const Mat4 m = affine(w, t);
        const Versor v = from_matrix(m);
        const ImproperMotion im = improper_decompose(v);
        expect_mat_near(improper_matrix(im, 1), m);
        expect_mat_near(motion_matrix(v, 1), m);
        expect_mat_near(improper_matrix(im, 0), to_matrix(Versor{}));
        EXPECT_NEAR(dot(im.axis, im.axis), 1, 1e-12);
        if (im.angle > 3) {  // a reflection: a glide iff its square is a translation, not the identity
          EXPECT_EQ(im.kind, max_abs_diff(matmul(m, m), to_matrix(Versor{})) > 1e-9 ? K::Glide : K::Mirror);
        }
        if (im.kind == K::Mirror || im.kind == K::Glide) {
          EXPECT_NEAR(dot(im.glide, im.axis), 0, 1e-12);  // the glide lies in the plane
          expect_vec_near(mat_apply(m, im.point),
                          {im.point[0] + im.glide[0], im.point[1] + im.glide[1], im.point[2] + im.glide[2]});
        } else {
          expect_vec_near(mat_apply(m, im.point), im.point);  // the inversion point is fixed
          expect_vec_near(mat_apply(improper_matrix(im, 0.3), im.point), im.point);
        }
        if (t[0] == 0 && t[1] == 0 && t[2] == 0) ++(which ? hex : cubic)[im.kind];
      }
    }
  // m-3m: -1, 9 mirrors, 8 x -3, 6 x -4;  6/mmm: -1, 7 mirrors, 2 x -3, 2 x -6.
  EXPECT_EQ(cubic[K::Inversion], 1);
  EXPECT_EQ(cubic[K::Mirror], 9);
  EXPECT_EQ(cubic[K::Rotoinversion], 14);
  EXPECT_EQ(hex[K::Inversion], 1);
  EXPECT_EQ(hex[K::Mirror], 7);
  EXPECT_EQ(hex[K::Rotoinversion], 4);
}

TEST(Improper, NamedElements) {
  using K = ElementKind;
  // Glide plane x = 1/4 with glide (0, 1/2, 0): (-x + 1/2, y + 1/2, z).
  ImproperMotion g = improper_of_matrix({{{-1, 0, 0, 0.5}, {0, 1, 0, 0.5}, {0, 0, 1, 0}, {0, 0, 0, 1}}});
  EXPECT_EQ(g.kind, K::Glide);
  expect_vec_near(g.axis, {1, 0, 0});
  expect_vec_near(g.point, {0.25, 0, 0});
  expect_vec_near(g.glide, {0, 0.5, 0});
  // Its half-way pose squashes the plane normal to 0: x -> 1/4, y + 1/4.
  expect_mat_near(improper_matrix(g, 0.5), {{{0, 0, 0, 0.25}, {0, 1, 0, 0.25}, {0, 0, 1, 0}, {0, 0, 0, 1}}});
  // Inversion through (1/8, 1/8, 1/8).
  g = improper_decompose(from_matrix(affine(negated(cubic_point_operations()[0]), {0.25, 0.25, 0.25})));
  EXPECT_EQ(g.kind, K::Inversion);
  expect_vec_near(g.point, {0.125, 0.125, 0.125});
  // -4+ at the origin, ITA (y, -x, -z): inversion after the quarter turn +z.
  g = improper_of_matrix({{{0, 1, 0, 0}, {-1, 0, 0, 0}, {0, 0, -1, 0}, {0, 0, 0, 1}}});
  EXPECT_EQ(g.kind, K::Rotoinversion);
  expect_vec_near(g.axis, {0, 0, 1});
  EXPECT_NEAR(g.angle, kPi / 2, 1e-12);
  expect_vec_near(g.point, {0, 0, 0});
  // -3+ along [111] through (1/4, 0, 0): W = -(z, x, y), w = (I + R) p.
  const Mat4 m3{{{0, 0, -1, 0.25}, {-1, 0, 0, 0.25}, {0, -1, 0, 0}, {0, 0, 0, 1}}};
  g = improper_of_matrix(m3);
  EXPECT_EQ(g.kind, K::Rotoinversion);
  const double r3 = 1 / std::sqrt(3.0);
  expect_vec_near(g.axis, {r3, r3, r3});
  EXPECT_NEAR(g.angle, 2 * kPi / 3, 1e-12);
  expect_vec_near(g.point, {0.25, 0, 0});
  expect_mat_near(improper_matrix(g, 1), m3);
  EXPECT_THROW(improper_decompose(Versor{}), std::invalid_argument);
  EXPECT_THROW(improper_of_matrix(to_matrix(Versor{})), std::invalid_argument);
}
