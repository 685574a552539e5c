// Wyckoff positions of a space-group setting, derived from its exact operations (ITA 2016 1.4.4):
// site-symmetry groups as stabilisers, positions as orbits of the fixed-point sets (points, lines, planes) of
// the operations and their intersections, multiplicity |G|/|site group| per conventional cell, ITA's oriented
// site-symmetry symbols. Only the letters and the representative coordinates ITA prints are a convention,
// taken from ITA's table (src/symmetry/wyckoff_table.inc, docs/wyckoff.md). Exact arithmetic throughout.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "sgv/symmetry/op.hpp"
#include "sgv/symmetry/space_group.hpp"
#include "sgv/symmetry/subperiodic_group.hpp"

namespace sgv {

// Coordinates of a Wyckoff position are affine maps of the free parameters x, y, z, held as an Op whose W may
// be singular: point = W (x, y, z) + w, column j of W the coefficients of parameter j (zero if unused).
// "x,2x,z", "-x+1/2,3/4,z+1/2", "1/8,1/8,1/8": ITA's spelling (constants as written, no '*').
std::string coordinate_text(const Op& map);

struct WyckoffPosition {
  std::string letter;    // "a", "b", ...; ITA's alpha (27th letter, Pmmm only) is "A" as spglib writes it
  int multiplicity = 0;  // points per conventional cell, centring included
  std::string site_symmetry;  // ITA's oriented symbol, dots kept: "-43m", "..2", "m..", ".3m", "2/m..", "1"
  int dimension = 0;          // free parameters: 0 (point), 1 (line), 2 (plane), 3 (general position)
  std::vector<Op> site_ops;  // the site-symmetry group of the first coordinate's generic point: operations of
                             // the group, translations not wrapped, that fix it (identity first)
  std::vector<Op>
      coordinates;  // all `multiplicity` positions of one cell, ITA's representative first, centring
                    // vectors outermost (ITA's "(0,0,0)+ (1/2,1/2,0)+" blocks), constants in [0, 1)
};

// All Wyckoff positions, letter a first, the general position last. Throws std::logic_error if the derived
// positions and ITA's letters do not correspond one to one (they do for all 530 settings: tests/symmetry).
std::vector<WyckoffPosition> wyckoff_positions(int hall_number, const std::vector<Op>& ops);
std::vector<WyckoffPosition> wyckoff_positions(const SpaceGroup& g);
// The layer, rod and frieze groups (letters from src/symmetry/subperiodic_wyckoff_table.inc: ITE's for layer
// and rod groups, a frieze's from its layer group, docs/subperiodic.md): fixed points, site operations and
// orbits taken modulo the lattice of the periodic directions only, exact along the others. A frieze's
// coordinates lie in z = 0 (z not a parameter).
std::vector<WyckoffPosition> wyckoff_positions(const SubperiodicGroup& g);

// The Wyckoff position of a point given in decimal fractional coordinates (a CIF atom, in the setting of
// `positions`): the first position, from a, one of whose points lies within `tol` (periodic, per axis) of an
// image of the point under `ops`. The general position always matches.
const WyckoffPosition& wyckoff_position_of(const std::vector<WyckoffPosition>& positions,
                                           const std::vector<Op>& ops, const std::array<double, 3>& fract,
                                           double tol);

}  // namespace sgv
