// The subperiodic groups of ITE (International Tables Vol. E): 80 layer groups (periodic along a and b, z the
// non-periodic direction), 75 rod groups (periodic along c) and 7 frieze groups (in the plane z = 0, periodic
// along x), in ITE's standard settings, generated from versors as the space groups are: characteristic
// vectors through an invariant point, translators, centring (docs/subperiodic.md).
#pragma once
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "sgv/symmetry/space_group.hpp"

namespace sgv {

enum class SubperiodicKind { Layer, Rod, Frieze };
std::string_view to_string(SubperiodicKind);  // "layer group", "rod group", "frieze group"
int subperiodic_count(SubperiodicKind);       // 80, 75, 7

struct SubperiodicGroup {
  SubperiodicKind kind = SubperiodicKind::Layer;
  int number = 1;                     // ITE's number within its kind
  std::string hm;                     // ITE's short symbol, positions separated: "p 4/m m m", "p 6_3 m c"
  std::string geometric_symbol;       // as for space groups (docs/geometric-symbols.md)
  std::string point_group_hm;         // "4/mmm"
  std::string point_group_geometric;  // "42"
  std::array<bool, 3> periodic{};     // the lattice directions: layer {1,1,0}, rod {0,0,1}, frieze {1,0,0}
  int space_group_number = 0;         // the type of the space group its operations generate with the lattice
                                      // completed along the non-periodic directions (ITE 1.2.5)
  Cell cell;                          // display cell; along a non-periodic direction only a length scale
  ga::Mat3 basis{};
  std::array<ga::Vec3, 3> characteristic_vectors{};
  ga::Vec3 invariant_point{};  // fractional, 0 along the non-periodic directions
  std::vector<Generator> generators;
  std::vector<Op> centring;  // identity first; c-centred layer groups add (1/2,1/2,0)
  // The general position, centring included: translations wrapped to [0,1) along the periodic directions;
  // along the others they are exactly 0 (no operation of a standard setting moves the layer, rod or frieze)
  std::vector<Operation> operations;
};

// 1..subperiodic_count(kind); throws std::invalid_argument.
SubperiodicGroup make_subperiodic_group(SubperiodicKind kind, int number);
// The same with the versors in `cell` (a structure's): its metric must be the group's (hexagonal a = b, gamma
// 120 for the hexagonal groups, ...), which the operations' exact keys assume.
SubperiodicGroup make_subperiodic_group(SubperiodicKind kind, int number, const Cell& cell);
// "61", "p4/mmm", "p 4/m m m", "P4/mmm", "p 6_3 m c", "p63mc": ITE's number or short symbol (blanks and '_'
// ignored). Throws std::invalid_argument naming the text.
int find_subperiodic_group(SubperiodicKind kind, std::string_view text);

// The group as the one SpaceGroup value the shared code takes (hall_number 0: no space-group setting).
SpaceGroup subperiodic_group_as_space_group(const SubperiodicGroup& g);

}  // namespace sgv
