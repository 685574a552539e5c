#include "sgv/symmetry/op.hpp"

#include <gtest/gtest.h>

namespace sgv {

TEST(Op, ParsesAndPrintsTriplets) {
  Op op = parse_triplet("-y+1/4,x+1/4,z+1/4");
  EXPECT_EQ(op.rot[0][1], -1);
  EXPECT_EQ(op.rot[1][0], 1);
  EXPECT_EQ(op.tran, (IVec3{6, 6, 6}));
  EXPECT_EQ(op.triplet(), "-y+1/4,x+1/4,z+1/4");
  EXPECT_EQ(parse_triplet("1/2+X, Y ,-z").triplet(), "x+1/2,y,-z");
  EXPECT_EQ(parse_triplet("x-y,x,z+0.5").triplet(), "x-y,x,z+1/2");
  EXPECT_EQ(parse_triplet("-x+y,-x,z+2/3").tran[2], 16);
}

TEST(Op, RejectsMalformedTriplets) {
  for (const char* bad : {"", "x,y", "x,y,z,x", "x,y,q", "2x,y,z", "x,y,z+1/7", "x+,y,z", "x,x,z", "x y,y,z"})
    EXPECT_THROW(parse_triplet(bad), std::invalid_argument) << bad;
}

TEST(Op, ComposesInvertsAndWraps) {
  Op a = parse_triplet("-y,x-y,z+1/3");  // 3+ screw in P3_1
  Op a2 = a * a;
  EXPECT_EQ(a2.triplet(), "-x+y,-x,z+2/3");
  EXPECT_EQ((a2 * a).wrapped(), Op::identity());
  EXPECT_EQ(a * a.inverse(), Op::identity());
  EXPECT_EQ(a.rotation_order(), 3);
  EXPECT_EQ(parse_triplet("-x,-y,-z").det(), -1);
  EXPECT_EQ(fraction24(-12), "-1/2");
  EXPECT_EQ(fraction24(30), "5/4");
  EXPECT_EQ(modulo24(-6), 18);
}

// One parser for operations and changes of basis: the same grammar, only the determinant differs.
TEST(Op, ChangeOfBasisSharesTheTripletParser) {
  Op r = parse_change_of_basis("-y+z,x+z,-x+y+z");  // hexagonal -> rhombohedral axes, det 3
  EXPECT_EQ(r.det(), 3);
  EXPECT_EQ(r.triplet(), "-y+z,x+z,-x+y+z");
  EXPECT_EQ(parse_change_of_basis("x-1/4, y+1/4, z"), parse_triplet("x-1/4,y+1/4,z"));
  try {
    parse_triplet("-y+z,x+z,-x+y+z");
    ADD_FAILURE() << "det 3 accepted as an operation";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'-y+z,x+z,-x+y+z'"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
  }
  try {
    parse_change_of_basis("x,x,z");
    ADD_FAILURE() << "a singular change of basis accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'x,x,z'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("singular"), std::string::npos) << e.what();
  }
}

}  // namespace sgv
