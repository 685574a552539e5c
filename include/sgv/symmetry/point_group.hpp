// The 32 crystallographic point groups and the 10 plane point groups from their geometric symbols
// (seed Tables 1 and 2, reference/geometric-symbols.md): three characteristic vectors a, b, c with
// angle(a,b) = pi/p, angle(b,c) = pi/q, angle(a,c) = pi/2, and the generator rule of the symbol.
#pragma once
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "sgv/symmetry/space_group.hpp"

namespace sgv {

struct PointGroup {
  std::string hm;  // e.g. "m-3m", "-4m2" (the orientation asked for)
  int number = 0;  // the class 1..32 in the International Tables' order (1, -1, 2, m, ..., m-3m)
  std::string geometric_symbol;  // ASCII: "43", "4~3~", "(42)~", "1~"
  CrystalSystem crystal_system = CrystalSystem::Triclinic;
  int order = 1;
  int representative_number = 1;  // the space-group type whose lattice orientation is used (115 for -4m2)
  Cell cell;                      // reference_cell of the crystal system (hexagonal axes for trigonal)
  ga::Mat3 basis{};               // cell_basis(cell): the operations' Op are in this basis
  std::array<ga::Vec3, 3> characteristic_vectors{};  // Cartesian unit normals a, b, c
  std::vector<std::string> generators;               // words of the generator rule: "a", "bc", "abc", ...
  std::vector<Operation> operations;                 // translation 0; versors through the origin
};

// Accepts the 32 classes in their usual spellings and orientations: "1", "-1", "2", "m", "2/m", "222", "mm2",
// "mmm", "4", "-4", "4/m", "422", "4mm", "-42m", "-4m2", "4/mmm", "3", "-3", "32" ("321", "312"), "3m"
// ("3m1", "31m"), "-3m" ("-3m1", "-31m"), "6", "-6", "6/m", "622", "6mm", "-6m2", "-62m", "6/mmm", "23",
// "m-3", "432", "-43m", "m-3m", full symbols ("4/m 2/m 2/m") and old cubic ones ("m3m"), or a geometric
// symbol ("43"; "geo:4" for 4mm, since a bare "4" is the HM symbol). Throws std::invalid_argument naming the
// text.
PointGroup make_point_group(std::string_view name);
const std::vector<std::string>& point_group_names();  // the 32 classes, spglib's spelling, in ITA order
std::string point_group_hm_of_geometric(std::string_view geometric);  // "43" -> "m-3m"

// The 10 plane point groups (seed Table 1): geometric 1~ 2~ 1 2 3~ 3 4~ 4 6~ 6 for
// international 1 2 m mm(2mm) 3 3m 4 4m(4mm) 6 6m(6mm). Operations are 3D ops keeping z.
struct PlanePointGroup {
  std::string hm;                // "1", "2", "m", "2mm", "3", "3m", "4", "4mm", "6", "6mm"
  std::string geometric_symbol;  // seed Table 1
  int order = 1;
  Cell cell;
  ga::Mat3 basis{};
  std::array<ga::Vec3, 2> characteristic_vectors{};  // a, b in the plane
  std::vector<Operation> operations;
};
PlanePointGroup make_plane_point_group(std::string_view name);  // HM ("mm", "2mm", "4m") or geometric ("4")
const std::vector<std::string>& plane_point_group_names();      // the 10 in the order above

}  // namespace sgv
