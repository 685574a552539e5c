// Every symmetry element of a space group that meets a box of cells (ITA 2016 1.2.3): operations grouped by
// their geometric item, including the elements that appear only after adding lattice translations (W, w + t)
// (the seed's "new planes of reflection", inversion centres at half-cell positions, diamond's d planes).
#pragma once
#include <array>
#include <span>
#include <string>
#include <vector>

#include "sgv/ga/element_kind.hpp"
#include "sgv/symmetry/element.hpp"

namespace sgv {

// Mirror, Glide, Rotation, Screw, Inversion, Rotoinversion; to_string gives "mirror", "glide", ...
using ga::ElementKind;

// Cells lo..hi in fractional coordinates, closed: {0,0,0}..{1,1,1} is one cell, {0,0,0}..{2,2,1} four.
struct Box {
  IVec3 lo{0, 0, 0};
  IVec3 hi{1, 1, 1};
  // The lattice directions: a subperiodic group (layer, rod, frieze) has no lattice translations along the
  // others, so no element is repeated along them.
  std::array<bool, 3> periodic{true, true, true};
};

// One element: a plane with its mirror and/or glides; a line with its rotations (4+, 2, 4- on one 4-fold
// axis) or with its screw rotations (a screw axis and a rotation axis on one line are two elements); an
// inversion centre; a rotoinversion axis with its inversion point (-3, -4, -6 and their inverses).
struct SymmetryElement {
  ElementKind kind = ElementKind::Mirror;
  // ITA's element symbol: "m"; glide "a" "b" "c" "n" "d" "e" "g"; "2" "3" "4" "6"; "2_1" "3_1" "4_2" "6_3"
  // ...;
  // "-1"; "-3" "-4" "-6".
  std::string symbol;
  int order = 1;      // highest order among the operations (rotations and screws); 2 for planes, -1
  std::string label;  // node name, <= 63 characters: "glide d x,3/8,z", "4-fold 0,0,z", "screw 4_1 1/4,0,z"
  Location location;  // the geometric item in ITA's form (plane: point + normal; line: point + direction;
                      // point); rotoinversions: the axis, `point` is the inversion point
  std::vector<OpInfo>
      operations;  // each once modulo lattice translations along the element, ITA symbol included
  // The item clipped to the closed box, fractional coordinates: a plane as a convex polygon (ordered
  // vertices), a line as its two end points (rotoinversions too), a point as one point.
  std::vector<RVec3> clip;
};

// `ops`: the group's general position (centring included; translations may be unwrapped, duplicates are
// ignored). Returns the elements meeting the closed box: planes with positive area in it, lines with positive
// length in it, inversion centres and rotoinversion points inside it. Sorted by kind, then position.
std::vector<SymmetryElement> enumerate_elements(std::span<const Op> ops, const Box& box = {});

}  // namespace sgv
