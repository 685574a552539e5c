// `sgv info --cif FILE --json`: the structure as JSON (the setting, the file's operations, the sites and
// `atoms`, the full contents of one cell, each {"label", "element", "fract"}).
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sgv/structure/poscar.hpp"
#include "sgv/structure/structure.hpp"

namespace sgv {

nlohmann::json structure_json(const Structure& s);
// The same as readable text for `sgv info --cif FILE` (one atom per line).
std::string structure_text(const Structure& s);
// What spglib finds in the atoms of a file without symmetry (a POSCAR): `spglib` in `sgv info --json`
// ({"number", "hall_number", "hm", "symprec"}) and one line of text.
nlohmann::json found_space_group_json(const FoundSpaceGroup& f);
std::string found_space_group_text(const FoundSpaceGroup& f);

// Each atom's Wyckoff position (in `s.atoms` order), found in the listed setting (x_listed = P x_file + p)
// to the structure stage's position tolerance: what `atoms` in structure_json prints.
struct AtomWyckoff {
  std::string letter;
  int multiplicity = 0;
  std::string site_symmetry;
};
std::vector<AtomWyckoff> atom_wyckoff_positions(const Structure& s);

}  // namespace sgv
