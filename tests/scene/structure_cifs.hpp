// A small CIF for the scene's structure tests: diamond (a = 3.567 A, C at Wyckoff 8a of Fd-3m) in either
// origin choice of ITA Vol. A, read by the structure stage like any file.
#pragma once
#include <string>

namespace sgv::test {

// Origin choice 1 (Hall 525): 8a at 0,0,0 and 1/4,1/4,1/4 (+ F centring), on the cell's corners and faces.
// Origin choice 2 (Hall 526): 8a at 1/8,1/8,1/8 and 7/8,3/8,3/8 (+ F centring), on no cell face.
inline std::string diamond_cif(int origin_choice) {
  return std::string("data_diamond\n_symmetry_space_group_name_H-M 'F d -3 m:") +
         (origin_choice == 1 ? "1" : "2") +
         "'\n_cell_length_a 3.567\n_cell_length_b 3.567\n_cell_length_c 3.567\n"
         "_cell_angle_alpha 90\n_cell_angle_beta 90\n_cell_angle_gamma 90\n"
         "loop_\n_atom_site_label\n_atom_site_type_symbol\n_atom_site_fract_x\n_atom_site_fract_y\n_atom_"
         "site_fract_z\n" +
         (origin_choice == 1 ? "C1 C 0 0 0\n" : "C1 C 0.125 0.125 0.125\n");
}

}  // namespace sgv::test
