// The conformal model (seed A.4-A.10): points, planes, reflections, rotations, translators, matrix round
// trips.
#include "sgv/ga/conformal.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <stdexcept>
#include <vector>

#include "ga_test_util.hpp"

using namespace sgv::ga;
using namespace sgv::ga::testing;

TEST(Conformal, PointsAreNullAndGiveDistances) {  // seed A.8, A.9
  std::mt19937 rng(10);
  for (int trial = 0; trial < 30; ++trial) {
    const Vec3 x = random_vec(rng, 5), y = random_vec(rng, 5);
    const Multivector X = point(x), Y = point(y);
    EXPECT_LE(max_abs(X * X), 1e-11);
    EXPECT_NEAR((X | X).scalar(), 0, 1e-11);
    EXPECT_NEAR((X | einf()).scalar(), -1, 1e-12);
    const double d2 =
        (x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) + (x[2] - y[2]) * (x[2] - y[2]);
    EXPECT_NEAR((X | Y).scalar(), -0.5 * d2, 1e-11);
    expect_vec_near(euclidean(X), x);
    expect_vec_near(euclidean(3.0 * X), x);  // homogeneous
    // The bisecting plane m = A - B is n - d einf up to scale, and contains the midpoint.
    const Multivector m = X - Y;
    const Vec3 mid{(x[0] + y[0]) / 2, (x[1] + y[1]) / 2, (x[2] + y[2]) / 2};
    EXPECT_NEAR((point(mid) | m).scalar(), 0, 1e-10);
  }
  EXPECT_THROW(euclidean(einf()), std::invalid_argument);
  expect_mv_near(point({0, 0, 0}), e0());
}

TEST(Conformal, ReflectionThroughOriginEqA5) {
  // Normal a = (1,1,0) (not unit: a^-1 = a / a^2): x' = -a^-1 x a maps (x,y,z) to (-y,-x,z).
  const Multivector a = vector({1, 1, 0});
  const Multivector x = vector({1, 2, 3});
  expect_mv_near(-1.0 * (versor_inverse(a) * x * a), vector({-2, -1, 3}));
  EXPECT_NEAR((a * a).scalar(), 2, 0);
  expect_mat_near(to_matrix(Versor{a, 1}), {{{0, -1, 0, 0}, {-1, 0, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}});
}

TEST(Conformal, RotationFromTwoReflectionsEqA6) {
  // a, b at 30 degrees: (ab)^-1 x ab is the rotation by 60 degrees about a x b = +z.
  const double h = std::sqrt(3.0) / 2;
  const Multivector a = e1(), b = vector({h, 0.5, 0});
  expect_mat_near(to_matrix(Versor{a * b, 0}),
                  {{{0.5, -h, 0, 0}, {h, 0.5, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}});
  const Multivector x = vector({1, 0, 0});
  expect_mv_near(versor_inverse(a * b) * x * (a * b), vector({0.5, h, 0}));
  // a at 45 degrees to b: quarter turn (x,y,z) -> (-y,x,z); same as rotor(z, 90 deg).
  const Multivector b45 = vector({std::sqrt(0.5), std::sqrt(0.5), 0});
  const Mat4 quarter{{{0, -1, 0, 0}, {1, 0, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}};
  expect_mat_near(to_matrix(Versor{a * b45, 0}), quarter);
  expect_mat_near(to_matrix(Versor{rotor({0, 0, 1}, kPi / 2), 0}), quarter);
  // 120 degrees about [111] permutes the axes cyclically: (x,y,z) -> (z,x,y).
  const double r3 = 1 / std::sqrt(3.0);
  expect_mat_near(to_matrix(Versor{rotor({r3, r3, r3}, 2 * kPi / 3), 0}),
                  {{{0, 0, 1, 0}, {1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 0, 1}}});
}

TEST(Conformal, ThreeReflectionsEqA7) {
  // a b c = e1 e2 e3 (= i) is the inversion; a rotoreflection for non-orthogonal normals.
  const Versor inv{e1() * e2() * e3(), 1};
  expect_mat_near(to_matrix(inv), {{{-1, 0, 0, 0}, {0, -1, 0, 0}, {0, 0, -1, 0}, {0, 0, 0, 1}}});
  expect_vec_near(apply_to_point(inv, {1, 2, 3}), {-1, -2, -3});
  // e1 (e1+e2)/sqrt2 e3: quarter turn about z then reflection in z = 0: -4 as (x,y,z) -> (-y,x,-z).
  const Versor s{e1() * vector({std::sqrt(0.5), std::sqrt(0.5), 0}) * e3(), 1};
  expect_mat_near(to_matrix(s), {{{0, -1, 0, 0}, {1, 0, 0, 0}, {0, 0, -1, 0}, {0, 0, 0, 1}}});
}

TEST(Conformal, ReflectionInOffsetPlane) {
  const Versor m = versor_of_plane({0, 0, 1}, 2);  // the plane z = 2
  expect_vec_near(apply_to_point(m, {1, 2, 3}), {1, 2, 1});
  expect_vec_near(apply_to_point(m, {-1, 5, 2}), {-1, 5, 2});
  expect_mat_near(to_matrix(m), {{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, -1, 4}, {0, 0, 0, 1}}});
  // An oblique plane: (x + y)/sqrt2 = sqrt2, i.e. x + y = 2: (0,0,5) -> (2,2,5).
  const Versor o = versor_of_plane({std::sqrt(0.5), std::sqrt(0.5), 0}, std::sqrt(2.0));
  expect_vec_near(apply_to_point(o, {0, 0, 5}), {2, 2, 5});
  expect_vec_near(apply_to_point(o, {3, 1, 0}), {1, -1, 0});
}

TEST(Conformal, ApplyToPlanes) {
  // The plane x = 1 reflected in x = 3 is x = 5 (its normal turned round: -x = -5).
  expect_mv_near(apply(versor_of_plane({1, 0, 0}, 3), plane({1, 0, 0}, 1)), plane({-1, 0, 0}, -5));
  // The plane x = 1 turned a quarter about z is y = 1; translated by (0,0,2) z = 0 becomes z = 2.
  expect_mv_near(apply(Versor{rotor({0, 0, 1}, kPi / 2), 0}, plane({1, 0, 0}, 1)), plane({0, 1, 0}, 1));
  expect_mv_near(apply(versor_of_translation({0, 0, 2}), plane({0, 0, 1}, 0)), plane({0, 0, 1}, 2));
  // The image of a plane contains the images of its points, for a random odd versor.
  std::mt19937 rng(11);
  const Versor v = compose(compose(Versor{vector({0.3, -0.5, 0.8}), 1}, versor_of_plane({0, 1, 0}, 0.7)),
                           compose(Versor{rotor({0, 0.6, 0.8}, 1.1), 0}, versor_of_plane({1, 0, 0}, -0.2)));
  const Multivector m = plane({0.6, 0, 0.8}, 1.5), mv = apply(v, m);
  for (int k = 0; k < 5; ++k) {
    Vec3 p = random_vec(rng, 3);  // project onto the plane 0.6 x + 0.8 z = 1.5
    const double off = 0.6 * p[0] + 0.8 * p[2] - 1.5;
    p = {p[0] - off * 0.6, p[1], p[2] - off * 0.8};
    EXPECT_NEAR((point(apply_to_point(v, p)) | mv).scalar(), 0, 1e-10);
  }
  // Outer products of transformed vectors equal the transformed outer product (the line m1 ^ m2).
  const Multivector m2 = plane({0, 1, 0}, 0.4);
  expect_mv_near(apply(v, m ^ m2), apply(v, m) ^ apply(v, m2), 1e-10);
}

TEST(Conformal, Translators) {  // seed A.10
  std::mt19937 rng(12);
  for (int trial = 0; trial < 20; ++trial) {
    const Vec3 a = random_vec(rng, 4), b = random_vec(rng, 4), x = random_vec(rng, 4);
    const Vec3 ab{a[0] + b[0], a[1] + b[1], a[2] + b[2]};
    expect_mv_near(translator(a) * translator(b), translator(ab));  // T_a T_b = T_{a+b}
    expect_vec_near(apply_to_point(versor_of_translation(a), x), {x[0] + a[0], x[1] + a[1], x[2] + a[2]});
    expect_mv_near(translator(a) * translator({-a[0], -a[1], -a[2]}), Multivector(1.0));
    // Two parallel planes a distance t/2 apart: m' m X m m' = T^-1 X T (seed A.10).
    const double len = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    const Vec3 n{a[0] / len, a[1] / len, a[2] / len};
    const Versor two = compose(versor_of_plane(n, 0.3), versor_of_plane(n, 0.3 + len / 2));
    expect_vec_near(apply_to_point(two, x), {x[0] + a[0], x[1] + a[1], x[2] + a[2]});
    EXPECT_TRUE(same_isometry(two, versor_of_translation(a)));
  }
}

TEST(Conformal, ComposeAppliesFirstThenSecond) {
  const Versor t = versor_of_translation({1, 0, 0}), r{rotor({0, 0, 1}, kPi / 2), 0};
  expect_vec_near(apply_to_point(compose(t, r), {0, 0, 0}), {0, 1, 0});  // translate, then rotate
  expect_vec_near(apply_to_point(compose(r, t), {0, 0, 0}), {1, 0, 0});  // rotate, then translate
  expect_mat_near(to_matrix(compose(t, r)), matmul(to_matrix(r), to_matrix(t)));
  EXPECT_EQ(compose(versor_of_plane({1, 0, 0}, 0), r).parity, 1);
  EXPECT_EQ(compose(versor_of_plane({1, 0, 0}, 0), versor_of_plane({0, 1, 0}, 0)).parity, 0);
  const Versor v = compose(compose(t, r), versor_of_plane({0, 0.6, 0.8}, 1));
  expect_mat_near(to_matrix(compose(v, inverse(v))), to_matrix(Versor{}));
  const Versor big{7.0 * v.mv, v.parity};
  EXPECT_NEAR(std::fabs(norm2(normalized(big).mv)), 1, 1e-12);
  EXPECT_TRUE(same_isometry(big, v));
  EXPECT_FALSE(same_isometry(v, t));
}

TEST(Conformal, CubicAndHexagonalPointOperationsRoundTrip) {
  // m-3m (48 signed permutations) and 6/mmm (24, Cartesian), each with a random translation.
  std::mt19937 rng(13);
  const std::vector<Mat3> cubic = cubic_point_operations(), hex = hexagonal_point_operations();
  ASSERT_EQ(cubic.size(), 48u);
  ASSERT_EQ(distinct(cubic), 48u);
  ASSERT_EQ(hex.size(), 24u);
  ASSERT_EQ(distinct(hex), 24u);
  for (const auto* ops : {&cubic, &hex})
    for (const Mat3& w : *ops) check_round_trip(w, random_vec(rng, 2), rng);
}

TEST(Conformal, FromMatrixUsesAtMostThreeReflections) {
  // The linear part is a product of at most 3 vectors: its multivector has grades <= 3, no einf part at w =
  // 0.
  for (const Mat3& w : cubic_point_operations()) {
    const Versor v = from_matrix(affine(w, {0, 0, 0}));
    for (int g = 4; g <= 5; ++g) EXPECT_TRUE(is_zero(grade(v.mv, g)));
    for (int b = 8; b < 32; ++b) EXPECT_EQ(v.mv.c[b], 0.0) << to_string(v.mv);
  }
}

TEST(Conformal, AtMostFourPlaneReflections) {
  std::mt19937 rng(16);
  std::vector<Mat3> ops = cubic_point_operations();
  for (const Mat3& w : hexagonal_point_operations()) ops.push_back(w);
  for (const Mat3& w : ops)
    for (const Vec3& t : {Vec3{0, 0, 0}, random_vec(rng, 2)}) {
      const Mat4 m = affine(w, t);
      const std::vector<Plane> planes = reflection_planes(m);
      EXPECT_LE(planes.size(), 4u);
      EXPECT_EQ(planes.size() % 2, det3(w) < 0 ? 1u : 0u);
      Versor v;
      for (const Plane& p : planes) {
        EXPECT_NEAR(p.normal[0] * p.normal[0] + p.normal[1] * p.normal[1] + p.normal[2] * p.normal[2], 1,
                    1e-12);
        v = compose(v, versor_of_plane(p.normal, p.d));
      }
      expect_mat_near(to_matrix(v), m, 1e-12);
      // The versor of an isometry is unique up to a scalar: the planes' product is +-from_matrix.
      const Multivector u = from_matrix(m).mv;
      EXPECT_TRUE(is_zero(v.mv - u, 1e-12) || is_zero(v.mv + u, 1e-12))
          << to_string(v.mv) << " vs " << to_string(u);
    }
  EXPECT_TRUE(reflection_planes(affine(ops[0], {0, 0, 0})).empty());
  const std::vector<Plane> tr = reflection_planes(affine(ops[0], {0, 0, 3}));  // z = 0, then z = 3/2
  ASSERT_EQ(tr.size(), 2u);
  EXPECT_NEAR(tr[0].d, 0, 1e-12);
  EXPECT_NEAR(tr[1].d, 1.5, 1e-12);
  expect_vec_near(tr[1].normal, {0, 0, 1});
}

TEST(Conformal, FromMatrixRejectsNonIsometries) {
  Mat4 shear = affine({{{1, 0.5, 0}, {0, 1, 0}, {0, 0, 1}}}, {0, 0, 0});
  EXPECT_THROW(from_matrix(shear), std::invalid_argument);
  Mat4 scale = affine({{{2, 0, 0}, {0, 2, 0}, {0, 0, 2}}}, {0, 0, 0});
  EXPECT_THROW(from_matrix(scale), std::invalid_argument);
  Mat4 proj = affine({{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}, {0, 0, 0});
  proj[3][0] = 1;
  EXPECT_THROW(from_matrix(proj), std::invalid_argument);
  Mat4 nan = affine({{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}, {0, 0, 0});
  nan[1][1] = std::nan("");
  EXPECT_THROW(from_matrix(nan), std::invalid_argument);
  Mat4 inf_t = affine({{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}, {0, INFINITY, 0});
  EXPECT_THROW(from_matrix(inf_t), std::invalid_argument);
  EXPECT_THROW(reflection_planes(shear), std::invalid_argument);
}

TEST(Conformal, Quaternions) {
  std::mt19937 rng(15);
  for (int trial = 0; trial < 20; ++trial) {
    const Vec3 u = random_unit(rng);
    const double angle = 3.0 * (trial + 0.5) / 20;
    const Quat q = quaternion(u, angle);
    expect_quat_near(quaternion_of_rotor(rotor(u, angle)), q);
    expect_quat_near(quaternion_of_rotor(7.0 * (rotor(u, angle) * translator({1, 2, 3}))), q);
    expect_quat_near(quaternion_of_matrix(linear_part(to_matrix(Versor{rotor(u, angle), 0}))), q);
    // The quaternion rotates like the rotor: q v q* against the matrix.
    const Vec3 v = random_vec(rng, 1);
    expect_vec_near(rotate(q, v), apply_to_point(Versor{rotor(u, angle), 0}, v));
    const Vec3 to = random_unit(rng);
    expect_vec_near(rotate(quaternion_from_to(u, to), u), to);
  }
  expect_vec_near(rotate(quaternion_from_to({0, 0, 1}, {0, 0, -1}), {0, 0, 1}), {0, 0, -1});
  expect_vec_near(rotate(quaternion_from_to({1, 0, 0}, {-1, 0, 0}), {1, 0, 0}), {-1, 0, 0});
  expect_quat_near(quaternion_from_to({0, 1, 0}, {0, 1, 0}), {0, 0, 0, 1});
}
