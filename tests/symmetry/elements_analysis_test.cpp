// Fields of the operation analysis beyond the ITA symbol string: type, order, sense, axis, intrinsic part,
// location, glide letter (including e), Seitz symbol. Expected values worked out by hand from ITA 1.2.2.4.
#include <gtest/gtest.h>

#include <vector>

#include "sgv/symmetry/element.hpp"

namespace sgv {
namespace {

RVec3 r3(Rational a, Rational b, Rational c) {
  return {a, b, c};
}

TEST(ElementsAnalysis, FourFoldScrewOfFd3m) {
  // Fd-3m origin 2, -y+1/4,x+1/4,z+1/4: 4+ about [001]; w_g = (1/4)(I+W+W^2+W^3)w = (0,0,1/4);
  // w_l = (1/4,1/4,0): fixed points -y+1/4 = x, x+1/4 = y -> x = 0, y = 1/4.
  OpInfo a = analyze_op(parse_triplet("-y+1/4,x+1/4,z+1/4"));
  EXPECT_EQ(a.type, OpType::Four);
  EXPECT_EQ(a.order, 4);
  EXPECT_EQ(a.sense, Sense::Plus);
  EXPECT_TRUE(a.has_axis);
  EXPECT_EQ(a.axis, (IVec3{0, 0, 1}));
  EXPECT_EQ(a.intrinsic, r3(0, 0, Rational(1, 4)));
  EXPECT_EQ(a.location.kind, LocationKind::Line);
  EXPECT_EQ(a.location.point, r3(0, Rational(1, 4), 0));
  EXPECT_EQ(a.location.direction, (IVec3{0, 0, 1}));
  EXPECT_EQ(a.ita, "4+(0,0,1/4) 0,1/4,z");
  EXPECT_EQ(a.seitz, "{4+001|1/4 1/4 1/4}");
}

TEST(ElementsAnalysis, InversionMirrorTranslationIdentity) {
  OpInfo inv = analyze_op(parse_triplet("-x+1/2,-y,-z+1/2"));
  EXPECT_EQ(inv.type, OpType::BarOne);
  EXPECT_EQ(inv.order, 2);
  EXPECT_FALSE(inv.has_axis);
  EXPECT_EQ(inv.location.kind, LocationKind::Point);
  EXPECT_EQ(inv.location.point, r3(Rational(1, 4), 0, Rational(1, 4)));
  EXPECT_EQ(inv.seitz, "{-1|1/2 0 1/2}");

  OpInfo m = analyze_op(parse_triplet("x,-y+1/2,z"));
  EXPECT_EQ(m.type, OpType::Reflection);
  EXPECT_EQ(m.glide, 'm');
  EXPECT_EQ(m.axis, (IVec3{0, 1, 0}));  // the associated 2-fold
  EXPECT_EQ(m.location.kind, LocationKind::Plane);
  EXPECT_EQ(m.location.normal, (IVec3{0, 1, 0}));
  EXPECT_EQ(m.location.point, r3(0, Rational(1, 4), 0));
  EXPECT_EQ(m.seitz, "{m010|0 1/2 0}");

  OpInfo t = analyze_op(parse_triplet("x+1/2,y+1/2,z"));
  EXPECT_EQ(t.type, OpType::One);
  EXPECT_EQ(t.location.kind, LocationKind::None);
  EXPECT_EQ(t.intrinsic, r3(Rational(1, 2), Rational(1, 2), 0));
  EXPECT_EQ(t.ita, "t (1/2,1/2,0)");
  EXPECT_EQ(analyze_op(Op::identity()).ita, "1");
  EXPECT_EQ(analyze_op(Op::identity()).seitz, "{1|0 0 0}");
}

TEST(ElementsAnalysis, RotoinversionKeepsInversionPoint) {
  // I-42d style -4+: y+1/2,-x+1/2,-z+1/2 (W - I)x = -w: x = 1/2, y = 0, z = 1/4
  OpInfo a = analyze_op(parse_triplet("y+1/2,-x+1/2,-z+1/2"));
  EXPECT_EQ(a.type, OpType::BarFour);
  EXPECT_EQ(a.order, 4);
  EXPECT_EQ(a.sense, Sense::Plus);
  EXPECT_EQ(a.axis, (IVec3{0, 0, 1}));
  EXPECT_EQ(a.location.point, r3(Rational(1, 2), 0, Rational(1, 4)));
  EXPECT_EQ(a.intrinsic, r3(0, 0, 0));
  // -3 along ITA's [-11-1] direction (cubic 3-fold convention)
  OpInfo b = analyze_op(parse_triplet("-z,x,y"));
  EXPECT_EQ(b.type, OpType::BarThree);
  EXPECT_EQ(b.order, 6);
  EXPECT_EQ(b.axis, (IVec3{-1, 1, -1}));
}

TEST(ElementsAnalysis, ExactScrewPartsFinerThanOneTwentyFourth) {
  // P3_1 with a translation of 1/24 along x: the screw part is (1/3)(I+W+W^2)w, finer than 1/24.
  Op op = parse_triplet("-y+1/24,x-y,z+1/3");
  OpInfo a = analyze_op(op);
  EXPECT_EQ(a.type, OpType::Three);
  EXPECT_EQ(a.intrinsic, r3(0, 0, Rational(1, 3)));
  // the location solves exactly: fixed point of (W, w_l) with w_l = (1/24, 0, 0)
  RVec3 p = a.location.point;
  EXPECT_EQ(-p[1] + Rational(1, 24), p[0]);
  EXPECT_EQ(p[0] - p[1], p[1]);
}

TEST(ElementsAnalysis, DoubleGlideNeedsTheCentring) {
  // Aem2 (39): -x,y+1/2,z is a b glide on 0,y,z; with the A centring (0,1/2,1/2) the same plane also
  // carries the c glide -x,y+1,z+1/2, so the plane is ITA's double glide plane e.
  std::vector<Op> a_centring{Op::identity(), Op::translation({0, 12, 12})};
  OpInfo b = analyze_op(parse_triplet("-x,y+1/2,z"), a_centring);
  EXPECT_EQ(b.glide, 'b');
  EXPECT_TRUE(b.double_glide);
  EXPECT_EQ(b.glide_letter(), 'e');
  EXPECT_EQ(b.ita, "b  0,y,z");
  EXPECT_FALSE(analyze_op(parse_triplet("-x,y+1/2,z")).double_glide);  // no context, no e
  // Cmmm: n on x,y,0 shares its plane with the mirror: not e
  std::vector<Op> c_centring{Op::identity(), Op::translation({12, 12, 0})};
  OpInfo n = analyze_op(parse_triplet("x+1/2,y+1/2,-z"), c_centring);
  EXPECT_EQ(n.glide, 'n');
  EXPECT_FALSE(n.double_glide);
  // Fd-3m: the d plane x,1/8,z carries d(1/4,0,1/4) and d(3/4,0,3/4) = its inverse modulo the lattice: not e
  std::vector<Op> f_centring{Op::identity(), Op::translation({0, 12, 12}), Op::translation({12, 0, 12}),
                             Op::translation({12, 12, 0})};
  OpInfo d = analyze_op(parse_triplet("x+1/4,-y+1/4,z+1/4"), f_centring);
  EXPECT_EQ(d.glide, 'd');
  EXPECT_FALSE(d.double_glide);
  // Fm-3m: x+1/2,y,-z+1/2 is an a glide on x,y,1/4, and the centring (1/2,1/2,0) gives the b glide there: e
  OpInfo e = analyze_op(parse_triplet("x+1/2,y,-z+1/2"), f_centring);
  EXPECT_EQ(e.glide, 'a');
  EXPECT_EQ(e.glide_letter(), 'e');
}

TEST(ElementsAnalysis, DirectionSignsFollowIta) {
  EXPECT_EQ(ita_direction_sign({-1, 1, 0}), (IVec3{1, -1, 0}));
  EXPECT_EQ(ita_direction_sign({1, 0, -1}), (IVec3{-1, 0, 1}));
  EXPECT_EQ(ita_direction_sign({0, -1, 1}), (IVec3{0, 1, -1}));
  EXPECT_EQ(ita_direction_sign({1, -1, 1}), (IVec3{-1, 1, -1}));
  EXPECT_EQ(ita_direction_sign({-1, -1, -1}), (IVec3{1, 1, 1}));
  EXPECT_EQ(ita_direction_sign({-1, -2, 0}), (IVec3{1, 2, 0}));
  EXPECT_EQ(ita_direction_sign({0, 0, -1}), (IVec3{0, 0, 1}));
}

TEST(ElementsAnalysis, RejectsNonCrystallographicMatrices) {
  Op bad;
  bad.rot = {{{1, 1, 0}, {0, 1, 0}, {0, 0, 1}}};  // a shear: det 1, trace 3 but not the identity
  // trace 3 with det 1 is read as the identity type only if W = I; a shear must not pass silently
  EXPECT_THROW(analyze_op(bad), std::invalid_argument);
}

}  // namespace
}  // namespace sgv
