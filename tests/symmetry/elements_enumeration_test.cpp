// Enumeration of symmetry elements in a box of cells. The operations come from spglib's database (the
// International Tables); the expected counts are derived by hand from ITA's general positions and diagrams
// (reasoning in the comments). "Closed cell" = the box [0,1]^3 (elements on the faces count once per face
// position); "half-open" = positions in [0,1)^3.
#include <gtest/gtest.h>

extern "C" {
#include <spglib.h>
}

#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "sgv/symmetry/elements.hpp"
#include "spglib_support.hpp"

namespace sgv {
namespace {
using test::spglib_op_list;

using Count = std::map<std::string, int>;  // "kind symbol" -> number of elements

Count count(const std::vector<SymmetryElement>& els) {
  Count c;
  for (const auto& e : els) c[to_string(e.kind) + " " + e.symbol]++;
  return c;
}

bool half_open(const RVec3& p) {
  for (const auto& c : p)
    if (c < Rational(0) || c >= Rational(1)) return false;
  return true;
}

TEST(ElementsEnumeration, P21c) {
  // P2_1/c (14), unique axis b, cell choice 1 (Hall 81): x,y,z; -x,y+1/2,-z+1/2; -x,-y,-z; x,-y+1/2,z+1/2.
  // -1 + t: centres at t/2: every point with coordinates in {0,1/2,1}: 27 in the closed cell, 8 half-open.
  // -x,y+1/2,-z+1/2 + t: screw (0,1/2+t2,0) never a lattice vector -> only 2_1 axes, at x = t1/2, z = 1/4 +
  // t3/2:
  //   x in {0,1/2,1}, z in {1/4,3/4}: 6 segments in the closed cell (ITA's diagram: 2_1 at x = 0, 1/2, z =
  //   1/4).
  // x,-y+1/2,z+1/2 + t: plane y = 1/4 + t2/2 with glide (t1,0,1/2+t3) -> c glides at y = 1/4, 3/4; no mirror.
  auto els = enumerate_elements(spglib_op_list(81));
  Count c = count(els);
  EXPECT_EQ(c, (Count{{"inversion -1", 27}, {"screw 2_1", 6}, {"glide c", 2}}));
  int inv = 0;
  for (const auto& e : els)
    if (e.kind == ElementKind::Inversion && half_open(e.location.point)) ++inv;
  EXPECT_EQ(inv, 8);
  for (const auto& e : els)
    if (e.kind == ElementKind::Glide) {
      EXPECT_EQ(e.location.text.substr(0, 2), "x,");
      EXPECT_EQ(e.clip.size(), 4u);  // the plane y = 1/4 cuts the cell in a parallelogram
      EXPECT_EQ(e.label.substr(0, 8), "glide c ");
    }
}

TEST(ElementsEnumeration, Pnma) {
  // Pnma (62, Hall 292), ITA: (2) 2(0,0,1/2) 1/4,0,z (3) 2(0,1/2,0) 0,y,0 (4) 2(1/2,0,0) x,1/4,1/4 (5) -1
  // 0,0,0 (6) a x,y,1/4 (7) m x,1/4,z (8) n(0,1/2,1/2) 1/4,y,z. Adding t:
  //   (2): x = 1/4 + t1/2, y = t2/2: x in {1/4,3/4}, y in {0,1/2,1} -> 6 2_1 along c;
  //   (3): x, z in {0,1/2,1} -> 9 2_1 along b;  (4): y, z in {1/4,3/4} -> 4 2_1 along a;
  //   (5): 27 centres; (6) a planes z = 1/4, 3/4; (7) mirrors y = 1/4, 3/4; (8) n planes x = 1/4, 3/4.
  //   No screw part is ever a lattice vector: no 2-fold rotation axis (P 2_1/n 2_1/m 2_1/a).
  Count c = count(enumerate_elements(spglib_op_list(292)));
  EXPECT_EQ(
      c, (Count{{"inversion -1", 27}, {"screw 2_1", 19}, {"glide a", 2}, {"mirror m", 2}, {"glide n", 2}}));
}

TEST(ElementsEnumeration, P42mnm) {
  // P4_2/mnm (136, Hall 419), ITA: (2) 2 0,0,z (3) 4+(0,0,1/2) 0,1/2,z (5) 2(0,1/2,0) 1/4,y,1/4
  // (6) 2(1/2,0,0) x,1/4,1/4 (7) 2 x,x,0 (8) 2 x,-x,0 (9) -1 0,0,0 (10) m x,y,0 (11) -4+ (13) n(1/2,0,1/2)
  // x,1/4,z (14) n(0,1/2,1/2) 1/4,y,z (15) m x,-x,z (16) m x,x,z. Adding t:
  //   (2): 2-fold rotations at (t1/2, t2/2): 9 lines along c.
  //   (3),(4): 4_2 at x = (t1-t2)/2, y = (t1+t2+1)/2, i.e. x + y half-integral: (0,1/2) (1/2,0) (1,1/2)
  //   (1/2,1): 4
  //       screw elements 4_2 (their squares are the rotations 2 already counted on those lines).
  //   (11),(12): -4 inversion points at those 4 lines, z = 1/4, 3/4: 8.
  //   (5),(6): 2_1 at x (resp. y), z in {1/4,3/4}: 4 + 4.
  //   (7): 2 along [110] at z = t3/2, x - y = (t1-t2)/2 with screw (t1+t2)/2 [110]: rotation iff x - y is an
  //       integer. Lines meeting the closed cell with positive length: x - y in {-1/2, 0, 1/2}, z in
  //       {0,1/2,1}: 3 rotations + 6 2_1; (8) likewise along [1-10] (x + y in {1/2, 1, 3/2}): 3 + 6.
  //   (9): 27 centres. (10): mirrors z = 0, 1/2, 1: 3. (13),(14): n planes at 1/4, 3/4: 2 + 2.
  //   (15): x + y = (t1+t2)/2 with glide (t1-t2)/2 [1-10]: a mirror where x + y is an integer (x + y = 1), a
  //       glide (1/2,-1/2,0) - ITA's g - where it is half-integral (1/2, 3/2); (16) likewise: 1 mirror, 2 g.
  Count c = count(enumerate_elements(spglib_op_list(419)));
  EXPECT_EQ(c, (Count{{"rotation 2", 15},
                      {"screw 4_2", 4},
                      {"screw 2_1", 20},
                      {"rotoinversion -4", 8},
                      {"inversion -1", 27},
                      {"mirror m", 5},
                      {"glide n", 4},
                      {"glide g", 4}}));
}

TEST(ElementsEnumeration, Fd3mOrigin2) {
  // Fd-3m origin 2 (227, Hall 526); origin at -3m.
  auto els = enumerate_elements(spglib_op_list(526));
  // Inversion centres: the Wyckoff positions whose site symmetry contains -1 are 16c (0,0,0) and 16d
  // (1/2,1/2,1/2) (.-3m); all others (8a, 8b -43m, 32e .3m, 48f 2.mm, ...) lack -1: 32 in [0,1)^3.
  int inv = 0;
  // d planes normal to a, b, c: for b, W = diag(1,-1,1) with w_y = 1/2 (x+3/4,-y+1/2,z+1/4 in ITA's list)
  // plus the centrings' 0 or 1/2: planes y = w_y/2 in (1/4)Z, each with glides (3/4,0,1/4) and (1/4,0,3/4)
  // (or (1/4,0,1/4) and (3/4,0,3/4)): all d, none a mirror. y = 0, 1/4, 1/2, 3/4, 1: 5 per axis, 15.
  int axial_d = 0;
  // Axes along c: the four 4+ operations of the coset (-y+1/2,x+3/4,z+1/4; -y+1/2,x+1/4,z+3/4;
  // -y,x+3/4,z+3/4; -y,x+1/4,z+1/4 with ITA locations -1/8,5/8; 1/8,3/8; -3/8,3/8; -1/8,1/8) move by
  // ((n-m)/2, (n+m)/2): two lines each per cell: 4_1 at (7/8,5/8) (3/8,1/8) (7/8,1/8) (3/8,5/8), 4_3 at
  // (1/8,3/8) (5/8,7/8) (5/8,3/8) (1/8,7/8). The 2-folds -x+3/4,-y+1/4,z+1/2 + centrings: at
  // (3/8,1/8)+(1/2)Z^2 and (5/8,3/8)+(1/2)Z^2 they are 2_1 (on the 4_1 and 4_3 lines), at (3/8,3/8)+(1/2)Z^2
  // and (5/8,1/8)+(1/2)Z^2 rotations: 8 2-fold axes.
  int screw41 = 0, screw43 = 0, rot2_c = 0, other_c = 0;
  for (const auto& e : els) {
    if (e.kind == ElementKind::Inversion && half_open(e.location.point)) ++inv;
    if (e.kind == ElementKind::Glide && e.symbol == "d") {
      const IVec3& n = e.location.normal;
      if (std::abs(n[0]) + std::abs(n[1]) + std::abs(n[2]) == 1) {
        ++axial_d;
        int i = n[0] ? 0 : (n[1] ? 1 : 2);
        EXPECT_TRUE((e.location.point[i] * Rational(4)).is_integer()) << e.label;
      }
    }
    if ((e.kind == ElementKind::Rotation || e.kind == ElementKind::Screw) &&
        e.location.direction == IVec3{0, 0, 1}) {
      if (e.symbol == "4_1")
        ++screw41;
      else if (e.symbol == "4_3")
        ++screw43;
      else if (e.symbol == "2")
        ++rot2_c;
      else
        ++other_c;
    }
  }
  EXPECT_EQ(inv, 32);
  EXPECT_EQ(axial_d, 15);
  EXPECT_EQ(screw41, 4);
  EXPECT_EQ(screw43, 4);
  EXPECT_EQ(rot2_c, 8);
  EXPECT_EQ(other_c, 0);
  for (const auto& e : els)
    if (e.symbol == "4_1" && e.location.point == RVec3{Rational(3, 8), Rational(1, 8), 0}) {
      // one 4_1 axis carries 4+, 2_1, 4- (ITA 1.2.3)
      ASSERT_EQ(e.operations.size(), 3u);
      EXPECT_EQ(e.operations[0].ita, "4+(0,0,1/4) 3/8,1/8,z");
      EXPECT_EQ(e.operations[1].ita, "2 (0,0,1/2) 3/8,1/8,z");
      EXPECT_EQ(e.operations[2].ita, "4-(0,0,3/4) 3/8,1/8,z");
      EXPECT_EQ(e.label, "screw 4_1 3/8,1/8,z");
    }
}

TEST(ElementsEnumeration, Fd3mOrigin1HasDiamondGlidesAtThreeEighths) {
  // Origin 1 (Hall 525) is origin 2 shifted by (1/8,1/8,1/8): the d planes normal to b move from y = n/4 to
  // y = 1/8 + n/4, giving ITA's 'd (1/4,0,3/4) x,3/8,z'-type elements.
  bool found = false;
  for (const auto& e : enumerate_elements(spglib_op_list(525)))
    if (e.kind == ElementKind::Glide && e.location.text == "x,3/8,z") {
      found = true;
      EXPECT_EQ(e.symbol, "d");
      EXPECT_EQ(e.label, "glide d x,3/8,z");
      ASSERT_EQ(e.operations.size(), 2u);  // g and g + (1/2,0,1/2)
      for (const auto& o : e.operations) EXPECT_EQ(o.ita.substr(0, 2), "d ");
    }
  EXPECT_TRUE(found);
}

TEST(ElementsEnumeration, MirrorAndGlideShareOnePlane) {
  // Cmmm (65, Hall 310): the plane x,y,0 carries the mirror x,y,-z and the n glide x+1/2,y+1/2,-z.
  for (const auto& e : enumerate_elements(spglib_op_list(310)))
    if (e.location.text == "x,y,0") {
      EXPECT_EQ(e.kind, ElementKind::Mirror);
      ASSERT_EQ(e.operations.size(), 2u);
      EXPECT_EQ(e.operations[0].ita, "m  x,y,0");
      EXPECT_EQ(e.operations[1].ita, "n (1/2,1/2,0) x,y,0");
    }
}

TEST(ElementsEnumeration, ScrewAndRotationOnOneLineAreTwoElements) {
  // P6_3/mmc (194, Hall 488): the line 0,0,z carries 6_3+ = -y... (x-y,x,z+1/2), its square 3+ (screw 1 = a
  // lattice vector: a rotation), its cube 2_1. Elements: "3-fold 0,0,z" {3+, 3-} and "screw 6_3 0,0,z" {6_3+,
  // 2_1, 6_3-}.
  int seen = 0;
  for (const auto& e : enumerate_elements(spglib_op_list(488))) {
    if (e.location.text != "0,0,z" || e.kind == ElementKind::Rotoinversion) continue;
    ++seen;
    std::vector<std::string> ita;
    for (const auto& o : e.operations) ita.push_back(o.ita);
    if (e.kind == ElementKind::Rotation) {
      EXPECT_EQ(e.label, "3-fold 0,0,z");
      EXPECT_EQ(ita, (std::vector<std::string>{"3+ 0,0,z", "3- 0,0,z"}));
    } else {
      EXPECT_EQ(e.kind, ElementKind::Screw);
      EXPECT_EQ(e.label, "screw 6_3 0,0,z");
      EXPECT_EQ(ita,
                (std::vector<std::string>{"6+(0,0,1/2) 0,0,z", "2 (0,0,1/2) 0,0,z", "6-(0,0,1/2) 0,0,z"}));
    }
  }
  EXPECT_EQ(seen, 2);
  // Im-3m (229, Hall 529): 3+(1/2,1/2,1/2) x,x,x is a rotation times the I-centring along the axis: it
  // belongs to the rotation axis, not to a screw axis.
  for (const auto& e : enumerate_elements(spglib_op_list(529)))
    if (e.location.text == "x,x,x" && e.kind != ElementKind::Rotoinversion) {
      EXPECT_EQ(e.kind, ElementKind::Rotation);
      EXPECT_EQ(e.operations.size(), 4u);
    }
}

TEST(ElementsEnumeration, DoubleGlidePlaneOfAem2) {
  // Aem2 (39, Hall 191): the plane 0,y,z carries b and c glides (A centring): one element e.
  ASSERT_EQ(spg_get_spacegroup_type(191).number, 39);
  bool found = false;
  for (const auto& e : enumerate_elements(spglib_op_list(191)))
    if (e.location.text == "0,y,z") {
      found = true;
      EXPECT_EQ(e.kind, ElementKind::Glide);
      EXPECT_EQ(e.symbol, "e");
      EXPECT_EQ(e.operations.size(), 2u);
    }
  EXPECT_TRUE(found);
}

// Properties over many groups: every operation of the general position lies on an element (after a lattice
// translation), and every operation of an element maps its clipped item into the element's plane/line/point.
TEST(ElementsEnumeration, EveryOperationOnAnElementAndElementsInvariant) {
  for (int hall :
       {1, 2, 81, 108, 191, 292, 310, 419, 427, 430, 458, 459, 485, 488, 500, 510, 517, 525, 526, 530}) {
    auto ops = spglib_op_list(hall);
    auto els = enumerate_elements(ops, Box{{0, 0, 0}, {1, 1, 1}});
    for (const Op& op : ops) {
      if (op.rot == Op{}.rot) continue;
      bool on = false;
      for (const auto& e : els)
        for (const auto& o : e.operations) on = on || o.op.wrapped() == op;
      EXPECT_TRUE(on) << "hall " << hall << ": " << op.triplet() << " on no element";
    }
    for (const auto& e : els) {
      ASSERT_FALSE(e.operations.empty());
      EXPECT_LE(e.label.size(), 63u);
      for (const auto& o : e.operations) {
        for (const auto& x : e.clip) {
          RVec3 y = to_rvec(o.op.tran);
          for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) y[i] += Rational(o.op.rot[i][j]) * x[j];
          if (e.location.kind == LocationKind::Plane) {
            const IVec3& r = e.location.plane_row;
            EXPECT_EQ(Rational(r[0]) * y[0] + Rational(r[1]) * y[1] + Rational(r[2]) * y[2],
                      e.location.plane_d)
                << e.label;
          } else if (e.kind == ElementKind::Inversion) {
            EXPECT_EQ(y, x) << e.label;
          } else {  // lines: y - point parallel to the direction
            const IVec3& u = e.location.direction;
            RVec3 d;
            for (int i = 0; i < 3; ++i) d[i] = y[i] - e.location.point[i];
            EXPECT_TRUE((d[0] * Rational(u[1]) - d[1] * Rational(u[0])).is_zero() &&
                        (d[1] * Rational(u[2]) - d[2] * Rational(u[1])).is_zero() &&
                        (d[0] * Rational(u[2]) - d[2] * Rational(u[0])).is_zero())
                << e.label;
          }
        }
        if (e.kind == ElementKind::Rotoinversion) {  // fixes its inversion point
          RVec3 y = to_rvec(o.op.tran), x = e.location.point;
          for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) y[i] += Rational(o.op.rot[i][j]) * x[j];
          EXPECT_EQ(y, x) << e.label;
        }
      }
    }
  }
}

TEST(ElementsEnumeration, BiggerBoxHasMoreElements) {
  // 2 x 2 x 1 cells of P2_1/c: centres x, y in {0,...,4}/2, z in {0,1/2,1}: 5*5*3 = 75; 2_1 axes x in
  // {0,...,2} (5 values), z in {1/4, 3/4}: 10; c planes y = 1/4, 3/4, 5/4, 7/4: 4.
  Count c = count(enumerate_elements(spglib_op_list(81), Box{{0, 0, 0}, {2, 2, 1}}));
  EXPECT_EQ(c, (Count{{"inversion -1", 75}, {"screw 2_1", 10}, {"glide c", 4}}));
  EXPECT_THROW(enumerate_elements(spglib_op_list(81), Box{{0, 0, 0}, {0, 1, 1}}), std::invalid_argument);
}

}  // namespace
}  // namespace sgv

namespace sgv {
namespace {
using test::spglib_op_list;

// All 530 settings: the analysis of every operation is self-consistent (the location is fixed by the reduced
// operation, the intrinsic part is invariant, k applications give the translation k w_g) and the enumeration
// handles every setting's plane and axis orientations.
TEST(ElementsEnumeration, AllSettingsAnalyseAndEnumerate) {
  for (int hall = 1; hall <= 530; ++hall) {
    auto ops = spglib_op_list(hall);
    std::vector<Op> centring;
    for (const Op& op : ops)
      if (op.rot == Op{}.rot) centring.push_back(op);
    for (const Op& op : ops) {
      OpInfo a = analyze_op(op, centring);
      RVec3 w = to_rvec(op.tran);
      auto apply = [&](const RVec3& x, const RVec3& t) {
        RVec3 y = t;
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) y[i] += Rational(op.rot[i][j]) * x[j];
        return y;
      };
      RVec3 wl;
      for (int i = 0; i < 3; ++i) wl[i] = w[i] - a.intrinsic[i];
      if (a.location.kind == LocationKind::Line && op.det() > 0) {
        EXPECT_EQ(apply(a.location.point, wl), a.location.point) << hall << " " << op.triplet();
      } else if (a.location.kind !=
                 LocationKind::None) {  // planes, -1 and the inversion points of -3, -4, -6
        EXPECT_EQ(apply(a.location.point, a.location.kind == LocationKind::Plane ? wl : w), a.location.point)
            << hall << " " << op.triplet();
      }
      EXPECT_EQ(apply(a.intrinsic, RVec3{}), a.intrinsic) << hall << " " << op.triplet();
      Op p = Op::identity();
      for (int k = 0; k < a.order; ++k) p = op * p;
      for (int i = 0; i < 3; ++i) EXPECT_EQ(Rational::from24(p.tran[i]), a.intrinsic[i] * Rational(a.order));
    }
    std::vector<SymmetryElement> els;
    EXPECT_NO_THROW(els = enumerate_elements(ops)) << hall;
    EXPECT_FALSE(els.empty() && ops.size() > 1) << hall;
    std::set<std::string> labels;  // labels serve as node names: unique within a box
    for (const auto& e : els) EXPECT_TRUE(labels.insert(e.label).second) << hall << " " << e.label;
  }
}

// ITA 2016 Table 2.1.2.2: e is a plane with the two perpendicular glides b0/2 and b1/2 of its lattice. In
// I4mm (107) the diagonal planes x+1/2,-x,z and x-1/2,x,z, equivalent under the 4-fold, both carry c
// (0,0,1/2) and (1/2,-1/2,0) (the I centring moved into the plane by a lattice vector): both e. In F-43c
// (219) the diagonal planes carry c and (1/2,1/2,1/2), not perpendicular halves: c. In R3m (160, hexagonal
// axes) the glides between the mirrors are g, in R3c (161) the planes 2x,x,z carry a c glide: c; no
// rhombohedral plane is e.
TEST(ElementsEnumeration, DoubleGlidePlanesFollowIta2016) {
  auto letters = [](int number) {
    std::map<std::string, std::string> m;  // location text -> symbol
    for (const auto& e : enumerate_elements(spglib_op_list(standard_hall_number(number))))
      if (e.kind == ElementKind::Glide || e.kind == ElementKind::Mirror) m[e.location.text] = e.symbol;
    return m;
  };
  auto i4mm = letters(107);
  EXPECT_EQ(i4mm["x+1/2,-x,z"], "e");
  EXPECT_EQ(i4mm["x-1/2,x,z"], "e");
  EXPECT_EQ(i4mm["x,x,z"], "m");
  for (int number : {108, 121, 139, 140, 217, 229}) {
    int e = 0;
    for (const auto& [text, symbol] : letters(number)) e += symbol == "e";
    EXPECT_GT(e, 0) << number;
  }
  auto f43c = letters(219);
  EXPECT_EQ(f43c["x,x,z"], "c");
  EXPECT_EQ(f43c["x+1/2,-x,z"], "c");
  for (int number : {160, 161, 166, 167})
    for (const auto& [text, symbol] : letters(number)) EXPECT_NE(symbol, "e") << number << " " << text;
  EXPECT_EQ(letters(161)["2x,x,z"], "c");
  EXPECT_EQ(letters(225)["x,y,1/4"], "e");  // Fm-3m: a and b glides, unchanged
}

}  // namespace
}  // namespace sgv
