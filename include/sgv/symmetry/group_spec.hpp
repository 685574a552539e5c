// One group specification for every user of the symmetry stage: what the user typed plus which kind of group
// it names, parsed once, and the group made from it. Space groups are named by their setting (a Hall number
// 1-530), point groups by their class and orientation, plane groups by their number 1-17; further kinds
// (layer, rod, frieze, magnetic groups) are further GroupKind values with their own parse and make branches.
#pragma once
#include <string>
#include <string_view>

#include "sgv/symmetry/plane_group.hpp"
#include "sgv/symmetry/point_group.hpp"
#include "sgv/symmetry/space_group.hpp"
#include "sgv/symmetry/subperiodic_group.hpp"

namespace sgv {

enum class GroupKind { Space, Plane, Point, Layer, Rod, Frieze, Magnetic };
// "space group", "plane group", "point group", "layer group", "rod group", "frieze group",
// "magnetic space group"
std::string_view to_string(GroupKind);
// Layer, Rod, Frieze as a SubperiodicKind; throws std::invalid_argument for the other kinds.
SubperiodicKind subperiodic_kind(GroupKind kind);
bool is_subperiodic(GroupKind kind);

struct GroupSpec {
  GroupKind kind = GroupKind::Space;
  int number = 0;      // Space: the Hall number 1-530; Plane: 1-17; Point: the class 1-32 in ITA order;
                       // Layer 1-80, Rod 1-75, Frieze 1-7 (ITE)
                       // Magnetic: the UNI number 1-1651 (magnetic_group.hpp)
  std::string symbol;  // Space: the setting's HM symbol; Plane: "p2mg"; Point: the HM symbol in the
                       // orientation asked for ("-4m2" and "-42m" are one class, drawn differently)
};

// What the user typed, read as a group of `kind`:
//   Space: find_hall_number ("227", "227:1", "Fd-3m", "F d -3 m", a Hall symbol, a geometric symbol).
//   Plane: find_plane_group ("17", "p6mm", "p6m").
//   Point: make_point_group ("m-3m", "-4m2", "43", "geo:4").
//   Layer, Rod, Frieze: find_subperiodic_group ("61", "p 4/m m m", "p63mc").
//   Magnetic: find_magnetic_group ("548", "62.450", "59.9.486", "P_anma").
// Throws std::invalid_argument with a one-line message naming the text.
GroupSpec parse_group_spec(std::string_view text, GroupKind kind = GroupKind::Space);
// A space-group setting by Hall number; throws std::invalid_argument outside 1-530.
GroupSpec space_group_spec(int hall_number);

// The group of a spec as one SpaceGroup value, so that one scene builder draws every kind (with the spec's
// kind in SceneOptions): a point group through point_group_as_space_group, a plane group through
// plane_group_as_space_group, a subperiodic group through subperiodic_group_as_space_group, a magnetic
// group through magnetic_as_space_group (its operations without their time reversal).
SpaceGroup make_group(const GroupSpec& spec);

// A point group about the centre of its reference cell (fractional 1/2,1/2,1/2, the invariant point;
// operations conjugated there, versors too), lattice-free: no Hall number, no centring but the identity.
SpaceGroup point_group_as_space_group(const PointGroup& pg);
// A plane group as the space group of its slab (c = 1, all operations keep z).
SpaceGroup plane_group_as_space_group(const PlaneGroup& pg);

}  // namespace sgv
