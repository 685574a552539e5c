// The geometric meaning of one symmetry operation (W, w): type, axis, sense, screw/glide part, location,
// glide letter, Seitz and ITA symbols (ITA 2016 1.2.2.4, ITA 11.2;
// ../shared/reference/ita-interpretation.md). Exact: every quantity is an integer vector or a Rational, no
// floating point.
#pragma once
#include <span>
#include <string>

#include "sgv/symmetry/op.hpp"
#include "sgv/symmetry/rational.hpp"

namespace sgv {

// The type of an operation: its rotation part, from det W and tr W (ITA 2016 1.2.2.4, Table 1.2.2.1). The
// value is ITA's n with -2 for m (glide reflections are of type m too); to_string spells it as ITA does:
// "1", "2", "3", "4", "6", "-1", "-3", "-4", "-6", "m".
enum class OpType : int {
  One = 1,
  Two = 2,
  Three = 3,
  Four = 4,
  Six = 6,
  BarOne = -1,
  Reflection = -2,
  BarThree = -3,
  BarFour = -4,
  BarSix = -6
};
std::string to_string(OpType);

// The sense of rotation of 3, 4, 6, -3, -4, -6 about their axis (ITA 1.2.2.4); None for 1, 2, -1, m.
enum class Sense { None, Plus, Minus };
std::string to_string(Sense);  // "", "+", "-"

// What the operation's location is (the `kind` of its JSON location).
enum class LocationKind { None, Point, Line, Plane };
std::string to_string(LocationKind);  // "none", "point", "line", "plane"

// Where the operation acts. kind: Point (-1), Line (rotations, screws; rotoinversions -3, -4, -6, whose
// `point` is the inversion point on the axis), Plane (m and glides), None (identity and translations).
struct Location {
  LocationKind kind = LocationKind::None;
  RVec3 point{};      // a point on the element (ITA's choice, as in the symbol); inversion point if any
  IVec3 direction{};  // line direction [uvw] (smallest integer lattice direction, ITA sign)
  IVec3 normal{};     // plane normal as the lattice direction of the associated 2-fold (ITA 1.2.2.4)
  IVec3 plane_row{};  // plane equation plane_row . x = plane_d (primitive integer row, ITA sign)
  Rational plane_d{};
  std::string text;  // ITA's text form: "0,0,z", "x,3/8,z", "x+1/2,-x,z", "0,0,z; 0,0,0", "1/4,1/4,0"
};

struct OpInfo {
  Op op;  // as given (translation not wrapped)
  OpType type = OpType::One;
  int order = 1;
  Sense sense = Sense::None;
  bool has_axis = false;  // false for 1 and -1
  IVec3 axis{};           // rotation axis; for m and rotoinversions the axis of the associated rotation
  RVec3 intrinsic{};      // screw or glide part w_g (for a translation: w itself)
  Location location;
  char glide = 0;  // glides: 'a', 'b', 'c', 'n', 'd', 'g' from the glide vector (the letter in `ita`);
                   // 'm' for a mirror; 0 for the other types
  bool double_glide =
      false;          // with the centring known: the plane also carries a second glide (ITA's e plane)
  std::string seitz;  // "{4+001|1/4 1/4 1/4}", "{m010|0 1/2 0}", "{-1|0 0 0}" (see docs/symmetry-elements.md)
  std::string ita;    // "4+(0,0,1/4) 0,0,z", "d (1/4,0,3/4) x,3/8,z", "-1  0,0,0", "t (1/2,1/2,0)"

  bool is_translation() const { return type == OpType::One; }
  // 'e' for a double glide plane, else `glide`.
  char glide_letter() const { return double_glide ? 'e' : glide; }
};

// Analyses one operation. `centring` (optional): the group's centring translations (identity may be
// included); with it, `double_glide` is set for a glide whose plane also carries a non-parallel glide (ITA's
// 'e').
OpInfo analyze_op(const Op& op, std::span<const Op> centring = {});

// ITA's choice of sign for a lattice direction: [1-10], [01-1], [-101], [1-1-1], [-11-1], [-1-11], [120]...
// (one non-zero component: positive; two: the cyclically first positive; three: an odd number positive).
IVec3 ita_direction_sign(IVec3 u);

// "1/4,0,-1/3": exact coordinates as ITA prints them.
std::string format_rvec(const RVec3& v);

}  // namespace sgv
