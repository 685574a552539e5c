// The displayed block of cells: atoms with their boundary repeats, and bonds from covalent radii.
#pragma once
#include <vector>

#include "sgv/structure/structure.hpp"

namespace sgv {

// One drawn atom: an atom of the cell placed in the displayed block of cells.
struct DisplayAtom {
  int atom = 0;           // index into Structure::atoms
  IVec3 offset{0, 0, 0};  // lattice translation added to the atom's fract
  ga::Vec3 fract{};       // atom.fract + offset: in [0, n] (boundary repeats on the far faces)
  ga::Vec3 cart{};        // Cartesian, angstrom
};

// Atoms of the block of n1 x n2 x n3 cells starting at the origin. With `boundary_repeats`, atoms on faces,
// edges and corners (within `tol` of a cell boundary) are also drawn on the opposite boundary of the block,
// as crystallographers draw cells (an atom at the origin of one cell appears at all 8 corners).
std::vector<DisplayAtom> display_atoms(const Structure& s, const IVec3& cells = {1, 1, 1},
                                       bool boundary_repeats = true, double tol = kPositionTolerance);
// Boundary repeats along the directions `repeats` only (a layer's slab: not along c).
std::vector<DisplayAtom> display_atoms(const Structure& s, const IVec3& cells,
                                       const std::array<bool, 3>& repeats, double tol = kPositionTolerance);

// The same atoms, in the same order, as (atom index, lattice offset) only: 16 bytes each instead of 64, for
// blocks of millions of atoms that need no Cartesian positions here.
struct AtomOffset {
  int atom = 0;
  IVec3 offset{0, 0, 0};
};
std::vector<AtomOffset> display_offsets(const Structure& s, const IVec3& cells = {1, 1, 1},
                                        bool boundary_repeats = true, double tol = kPositionTolerance);
std::vector<AtomOffset> display_offsets(const Structure& s, const IVec3& cells,
                                        const std::array<bool, 3>& repeats, double tol = kPositionTolerance);

struct Bond {
  int a = 0, b = 0;   // indices into the DisplayAtom list, a < b
  double length = 0;  // angstrom
};

struct BondOptions {
  double factor = 1.15;     // bonded when d <= factor * (r_a + r_b), covalent radii (Cordero 2008)
  double min_factor = 0.5;  // and d > min_factor * (r_a + r_b): closer pairs are alternative positions of a
                            // disordered or mixed site (e.g. Mg/Al sharing a site, half-occupied split sites)
};

// Bonds between the displayed atoms, found with a uniform grid (cell list): O(N) for N displayed atoms.
// Bonds that cross a cell boundary inside the block are found like any other; partners outside the block are
// not drawn.
std::vector<Bond> find_bonds(const Structure& s, const std::vector<DisplayAtom>& atoms,
                             const BondOptions& options = {});

}  // namespace sgv
