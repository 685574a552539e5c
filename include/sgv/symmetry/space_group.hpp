// Space groups generated from versors (seed, appendix A.4): the contract other stages code against.
// Implemented in src/symmetry/ (owner: the symmetry work). Fields may be added; do not rename without
// updating every user.
#pragma once
#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "sgv/ga/conformal.hpp"
#include "sgv/ga/euclidean.hpp"
#include "sgv/symmetry/op.hpp"

namespace sgv {

enum class CrystalSystem { Triclinic, Monoclinic, Orthorhombic, Tetragonal, Trigonal, Hexagonal, Cubic };
std::string to_string(CrystalSystem);         // "triclinic", ...
CrystalSystem crystal_system_of(int number);  // from the space-group type number 1..230

// A cell from its six parameters (lengths in angstrom, angles in degrees).
struct Cell {
  double a = 1, b = 1, c = 1, alpha = 90, beta = 90, gamma = 90;
};
// Cartesian basis: columns are the cell vectors a, b, c; a along x, b in the xy plane (the usual convention).
// Throws std::invalid_argument for non-positive lengths or angles that give no cell.
ga::Mat3 cell_basis(const Cell& cell);
Cell cell_of_basis(const ga::Mat3& basis);  // the inverse: six parameters of the columns' lattice

// One of the 530 ITA settings (spglib's Hall numbers).
struct Setting {
  int number = 0;       // space-group type 1..230
  int hall_number = 0;  // 1..530
  std::string hm;       // short Hermann-Mauguin symbol as spglib spells it, e.g. "F d -3 m"
  std::string hm_full;  // e.g. "F 41/d -3 2/m"
  std::string hall;     // Hall symbol, e.g. "-F 4vw 2vw 3"
  std::string choice;   // setting choice: "", "1", "2", "b", "c1", "H", "R", "abc", ...
};

const std::vector<Setting>& all_settings();  // 530 entries, index = hall_number - 1
// A group given as the user types it: "227", "227:1", "146:R", "Fd-3m", "F d -3 m", "F 41/d -3 2/m",
// "F d 3 m", a Hall symbol, or a geometric symbol. A bare number is the standard setting (unique axis b,
// cell choice 1, origin choice 2, hexagonal axes). A Hall symbol is read first (blanks collapsed), so that
// "P 4 2" is P 4 2 2 (Hall number 366), not P4_2. Throws std::invalid_argument naming the text.
int find_hall_number(std::string_view spec);
int standard_hall_number(int number);  // the standard (reference) setting of a type 1..230
// The geometric symbol of a setting (docs/geometric-symbols.md), e.g. "F43 {aT(0,1/4,1/4),b,c} @(0,1/4,0)
// :2".
std::string geometric_symbol(int hall_number);

struct Operation {
  Op op;                       // exact, translation wrapped to [0,1)
  ga::EuclideanVersor versor;  // the same isometry in Cartesian coordinates of the group's cell: a motor if
                               // op is proper, a flector if not (ga/euclidean.hpp); ga::to_versor gives the
                               // full Cl(4,1) multivector
};

// a after b: the exact product and the versor product, both read right factor first (Op::operator*,
// ga/euclidean.hpp), so they are the same isometry; the translation is not wrapped.
inline Operation operator*(const Operation& a, const Operation& b) {
  return {a.op * b.op, a.versor * b.versor};
}

struct Generator {
  std::string name;  // e.g. "a T(1/4,1/4,1/4)" - the characteristic-vector product and its translator
  Op op;             // the versor's exact isometry (translation not wrapped)
  ga::EuclideanVersor
      versor;  // a motor or a flector, as in Operation (ga::to_versor for the full multivector)
};

struct SpaceGroup {
  Setting setting;
  std::string geometric_symbol;  // documented notation, see docs/geometric-symbols.md
  CrystalSystem crystal_system = CrystalSystem::Triclinic;
  char lattice = 'P';                                // P, A, B, C, I, F, R
  std::string point_group_hm;                        // e.g. "m-3m"
  std::string point_group_geometric;                 // e.g. "43"
  Cell cell;                                         // the cell the versors are expressed in
  ga::Mat3 basis{};                                  // cell_basis(cell)
  std::array<ga::Vec3, 3> characteristic_vectors{};  // a, b, c: Cartesian unit plane normals
  ga::Vec3 invariant_point{};  // fractional point the characteristic planes pass through
  std::vector<Generator> generators;
  std::vector<Op> centring;           // the centring translations (identity included)
  std::vector<Operation> operations;  // the full general position of the conventional cell, centring included
};

// A sensible display cell per crystal system so that nothing looks more symmetric than it is
// (tetragonal c/a != 1, monoclinic beta != 90 degrees, ...).
Cell default_cell(int hall_number);
Cell reference_cell(
    CrystalSystem system);  // the display cell of the reference setting (unique axis b, hexagonal axes)
// Generates the group by closure of the generator versors modulo the lattice (exact keys).
SpaceGroup make_space_group(int hall_number);
SpaceGroup make_space_group(int hall_number, const Cell& cell);

// The closure itself, for any generator versors: each generator's versor is rounded to an exact Op in the
// fractional basis `basis` (columns = cell vectors); the group is closed by versor products, each product's
// Op the exact product of its factors' Ops, translations wrapped to [0,1) (the versor multiplied by the
// matching translator), deduplicated by the exact key of the linear part. Throws std::runtime_error if a
// generator is not a lattice symmetry or the group exceeds max_order (at most 192, the general position of
// Fm-3m).
std::vector<Operation> close_versors(const std::vector<ga::Versor>& generators, const ga::Mat3& basis,
                                     std::size_t max_order = 192);

}  // namespace sgv
