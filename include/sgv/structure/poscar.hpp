// VASP's POSCAR/CONTCAR: a cell and every atom of it, no symmetry. Read into the Structure a P 1 CIF gives
// (one site per atom, the identity the only operation), so that the layer group, the export and the
// space group spglib finds in the atoms work as for a CIF.
#pragma once
#include <string>

#include "sgv/structure/structure.hpp"

namespace sgv {

// Reads POSCAR text (VASP 5: the element names above the counts; VASP 6 names such as "Mo_pv" or
// "Fe/abc123" give their element). VASP 4 files (no names line) are read when every coordinate line ends
// with its element, else refused. The scale factor: one number (negative: the cell's volume in cubic
// angstrom) or three (the Cartesian x, y and z). "Selective dynamics" is skipped; Direct or Cartesian
// coordinates; anything after the coordinates (velocities) is ignored. A left-handed lattice is read with c
// reversed (z -> -z), with a warning. Labels are the element and its running number ("S1", "S2").
// `name` stands for the file in messages. Throws std::invalid_argument, one line "NAME:LINE: reason".
Structure read_poscar(const std::string& text, const std::string& name);
// The same from a file; throws std::runtime_error when it cannot be read.
Structure load_poscar(const std::string& path);

// A file name VASP users give POSCARs: POSCAR or CONTCAR, alone or with a prefix or suffix
// ("POSCAR_MoS2", "MoS2.POSCAR", "CONTCAR.relax"), or one ending in ".vasp" or ".poscar" (any case).
bool is_poscar_name(const std::string& path);

// The space-group type spglib finds in the atoms of one cell (spg_get_dataset, tolerance `symprec` in
// angstrom): for a file that lists all atoms without symmetry.
struct FoundSpaceGroup {
  int number = 0;       // 1..230
  int hall_number = 0;  // spglib's choice of setting, 1..530
  double symprec = 0;
};
FoundSpaceGroup find_space_group(const Structure& s, double symprec = 1e-2);

}  // namespace sgv
