// CIFs as they come from the databases, outside the strict syntax: each is a variation of a shipped CIF
// (tests/data/cifs) written here; the group is checked against spglib's table.
#include <gtest/gtest.h>

extern "C" {
#include <spglib.h>
}

#include "cif_text.hpp"
#include "sgv/structure/structure.hpp"

namespace {

using sgv_test::line_of;
using sgv_test::replace;

std::string nacl() {
  return sgv_test::shared_cif("NaCl_halite_COD1000041.cif");
}

// Halite as COD 1000041 gives it: F m -3 m (225), Na at 0 0 0 and Cl at 1/2 1/2 1/2.
void expect_halite(const sgv::Structure& s) {
  EXPECT_EQ(s.number, 225);
  EXPECT_EQ(spg_get_spacegroup_type(s.hall_number).number, 225);
  ASSERT_EQ(s.sites.size(), 2u);
  EXPECT_EQ(s.sites[0].element, "Na");
  EXPECT_EQ(s.sites[1].element, "Cl");
  EXPECT_DOUBLE_EQ(s.sites[1].fract[0], 0.5);
  EXPECT_EQ(s.atoms.size(), 8u);  // 4 Na + 4 Cl in the F cell
}

// The monoclinic cell of the tests below: P 1 2/m 1 (10, unique axis b), beta = 91 degrees.
std::string monoclinic(const std::string& cell) {
  return "data_mono\n" + cell +
         "_symmetry_space_group_name_H-M 'P 1 2/m 1'\n"
         "loop_\n_symmetry_equiv_pos_as_xyz\nx,y,z\n-x,y,-z\n-x,-y,-z\nx,-y,z\n"
         "loop_\n_atom_site_label\n_atom_site_type_symbol\n_atom_site_fract_x\n_atom_site_fract_y\n"
         "_atom_site_fract_z\nSi1 Si 0.1 0.2 0.3\nO1 O 0 0 0\n";
}

void expect_monoclinic(const sgv::Structure& s) {
  EXPECT_EQ(s.number, 10);
  EXPECT_EQ(spg_get_spacegroup_type(s.hall_number).number, 10);
  EXPECT_STREQ(spg_get_spacegroup_type(s.hall_number).choice, "b");
  EXPECT_DOUBLE_EQ(s.cell.a, 5);
  EXPECT_DOUBLE_EQ(s.cell.b, 6);
  EXPECT_DOUBLE_EQ(s.cell.c, 7);
  EXPECT_DOUBLE_EQ(s.cell.alpha, 90);
  EXPECT_DOUBLE_EQ(s.cell.beta, 91);
  ASSERT_EQ(s.sites.size(), 2u);
  EXPECT_EQ(s.sites[0].element, "Si");
  EXPECT_EQ(s.atoms.size(), 4u + 1u);  // Si in the general position 4o, O on 1a (ITA 10)
}

using WildCif = sgv_test::CifDir;

// CIF 1.1 syntax: data block names, like data names, are case-insensitive (ICSD writes "data_56291-ICSD").
TEST_F(WildCif, BlockNamesAreCaseInsensitive) {
  std::string other = "data_other\n_cell_length_a 1\n";
  std::string p = write("icsd.cif", other + replace(nacl(), "data_1000041", "data_56291-ICSD"));
  for (const char* asked : {"56291-icsd", "56291-ICSD", "data_56291-Icsd", "DATA_56291-icsd"}) {
    SCOPED_TRACE(asked);
    sgv::Structure s = sgv::load_structure(p, asked);
    EXPECT_EQ(s.block, "56291-ICSD");  // as the file writes it
    expect_halite(s);
    EXPECT_TRUE(s.warnings.empty());
  }
  try {
    sgv::load_structure(p, "56291-icsdx");
    ADD_FAILURE() << "no error for a block the file does not have";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("the file has: other, 56291-ICSD"), std::string::npos) << e.what();
  }
}

// A one-row loop gives one value: "loop_ _cell_angle_beta 91.0" is beta = 91, not a missing angle.
TEST_F(WildCif, CellTagsInOneRowLoops) {
  const std::string pairs =
      "_cell_length_a 5\n_cell_length_b 6\n_cell_length_c 7\n_cell_angle_alpha 90\n"
      "_cell_angle_gamma 90\n";
  sgv::Structure s =
      sgv::load_structure(write("beta.cif", monoclinic(pairs + "loop_\n_cell_angle_beta\n91.0\n")));
  expect_monoclinic(s);
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();

  // several _cell_ tags in one loop of one row
  s = sgv::load_structure(
      write("lengths.cif", monoclinic("loop_\n_cell_length_a\n_cell_length_b\n_cell_length_c\n5 6 7\n"
                                      "_cell_angle_alpha 90\n_cell_angle_beta 91\n_cell_angle_gamma 90\n")));
  expect_monoclinic(s);
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();

  // two values of one tag are refused, naming the tag and the loop's line
  std::string two = monoclinic(pairs + "loop_\n_cell_angle_beta\n91.0\n92.0\n");
  std::string p = write("two.cif", two);
  try {
    sgv::load_structure(p);
    ADD_FAILURE() << "no error for two values of _cell_angle_beta";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), p + ":" + std::to_string(line_of(two, "loop_\n_cell_angle_beta")) +
                                         ": _cell_angle_beta has 2 values in a loop; one is expected");
  }
}

// A tag given twice (AMCSD files repeat "_chemical_formula_sum ''"): gemmi 0.5.7 refuses the file ("duplicate
// tag"); pymatgen's CifBlock.from_str keeps the last value (data[key] = value), and so does sgv, with one
// warning per tag naming the lines.
TEST_F(WildCif, DuplicatedTagKeepsTheLastValueWithOneWarning) {
  std::string t =
      replace(nacl(), "_chemical_formula_sum            'Cl Na'",
              "_chemical_formula_sum 'Na Cl'\n_chemical_formula_sum ''\n_chemical_formula_sum 'Cl Na'");
  t = replace(t, "_cell_length_a                   5.62", "_cell_length_a 5.60\n_cell_length_a 5.62");
  std::string p = write("amcsd.cif", t);
  sgv::Structure s = sgv::load_structure(p);
  expect_halite(s);
  EXPECT_EQ(s.formula, "Cl Na");  // the last of the three
  EXPECT_DOUBLE_EQ(s.cell.a, 5.62);
  int f1 = line_of(t, "_chemical_formula_sum 'Na Cl'"), a1 = line_of(t, "_cell_length_a 5.60");
  ASSERT_EQ(s.warnings.size(), 2u);
  EXPECT_EQ(s.warnings[0], p + ":" + std::to_string(f1 + 2) +
                               ": duplicate tag _chemical_formula_sum (also at lines " + std::to_string(f1) +
                               ", " + std::to_string(f1 + 1) + "); the last value 'Cl Na' is taken");
  EXPECT_EQ(s.warnings[1], p + ":" + std::to_string(a1 + 1) +
                               ": duplicate tag _cell_length_a (also at line " + std::to_string(a1) +
                               "); the last value '5.62' is taken");

  // AMCSD's own case: the empty formula twice; the tag may also repeat inside a loop
  std::string amcsd = replace(nacl(), "_chemical_formula_sum            'Cl Na'",
                              "_chemical_formula_sum ''\n_chemical_formula_sum ''");
  amcsd = replace(amcsd, "_atom_site_fract_z\n", "_atom_site_fract_z\n_atom_site_fract_x\n");
  amcsd = replace(amcsd, "Na1 Na1+ 4 a 0. 0. 0.", "Na1 Na1+ 4 a 0.7 0. 0. 0.");
  amcsd = replace(amcsd, "Cl1 Cl1- 4 b 0.5 0.5 0.5", "Cl1 Cl1- 4 b 0.7 0.5 0.5 0.5");
  s = sgv::load_structure(write("amcsd2.cif", amcsd));
  expect_halite(s);
  EXPECT_EQ(s.formula, "");
  ASSERT_EQ(s.warnings.size(), 2u);
  EXPECT_NE(s.warnings[0].find("duplicate tag _chemical_formula_sum"), std::string::npos) << s.warnings[0];
  EXPECT_NE(s.warnings[1].find(":" + std::to_string(line_of(amcsd, "loop_\n_atom_site_label")) +
                               ": duplicate tag _atom_site_fract_x"),
            std::string::npos)
      << s.warnings[1];

  // a duplicated block name is still refused (which block would be meant?)
  std::string twice = nacl() + replace(nacl(), "_cell_length_a                   5.62", "_cell_length_a 5.7");
  try {
    sgv::load_structure(write("twice.cif", twice));
    ADD_FAILURE() << "no error for two blocks data_1000041";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("duplicate block name"), std::string::npos) << e.what();
  }
}

// Without _atom_site_type_symbol the label names the element only when it is an element symbol followed by
// a non-letter or the end (Si1, O2a, Fe): the site labels "T1(o)" (tetrahedral site), "Wat" (water), "M2"
// (metal site) are names, not tritium, tungsten or an element M.
TEST_F(WildCif, LabelsWithoutTypeSymbolMustBeElementSymbols) {
  std::string t = replace(nacl(), "_atom_site_type_symbol\n", "");
  t = replace(t, "Na1 Na1+ 4 a", "Na1 4 a");
  t = replace(t, "Cl1 Cl1- 4 b", "Cl1 4 b");
  sgv::Structure s = sgv::load_structure(write("labels.cif", t));
  expect_halite(s);
  for (const char* label : {"Cl", "CL2", "Cl1a", "Cl(3)", "Cl_b"}) {
    SCOPED_TRACE(label);
    s = sgv::load_structure(write("ok.cif", replace(t, "Cl1 4 b", std::string(label) + " 4 b")));
    expect_halite(s);
    EXPECT_EQ(s.sites[1].label, label);
  }
  const std::string row = "Cl1 4 b 0.5 0.5 0.5";
  int line = line_of(t, row);
  for (const char* label : {"T1(o)", "Wat", "M2", "ClW", "D1"}) {
    SCOPED_TRACE(label);
    std::string p = write("bad.cif", replace(t, "Cl1 4 b", std::string(label) + " 4 b"));
    try {
      sgv::load_structure(p);
      ADD_FAILURE() << label << " was read as an element";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()), p + ":" + std::to_string(line) + ": atom '" + label +
                                           "': unknown element: the label is not an element symbol followed "
                                           "by a non-letter (Si1, O2a) and the site has no "
                                           "_atom_site_type_symbol");
    }
  }
  // with a type symbol the label is free
  std::string typed = replace(nacl(), "Cl1 Cl1- 4 b", "Wat Cl1- 4 b");
  s = sgv::load_structure(write("typed.cif", typed));
  expect_halite(s);
  EXPECT_EQ(s.sites[1].label, "Wat");
}

}  // namespace
