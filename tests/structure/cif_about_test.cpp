// What a CIF says about itself for titles (StructureAbout): names, formula, Z and source as the files write
// them, and the Hill formula computed from the expanded cell checked against each file's own
// _chemical_formula_sum and _cell_formula_units_Z (independent of the expansion).
#include <gtest/gtest.h>

#include <cctype>
#include <map>
#include <sstream>
#include <string>

#include "sgv/structure/structure.hpp"

namespace {

using namespace sgv;

std::string cif(const std::string& f) {
  return std::string(SGV_TEST_DATA) + "/cifs/" + f;
}

// "Al2 Mg O4" -> {Al: 2, Mg: 1, O: 4}
std::map<std::string, double> counts(const std::string& formula) {
  std::map<std::string, double> out;
  std::istringstream in(formula);
  for (std::string tok; in >> tok;) {
    std::size_t k = 0;
    while (k < tok.size() && std::isalpha(static_cast<unsigned char>(tok[k]))) ++k;
    out[tok.substr(0, k)] += k < tok.size() ? std::stod(tok.substr(k)) : 1;
  }
  return out;
}

TEST(CifAbout, QuartzNamesFormulaZAndSource) {
  const Structure s = load_structure(cif("alpha-quartz_P3121_COD1526860.cif"));
  EXPECT_EQ(s.about.mineral_name, "");
  EXPECT_EQ(s.about.systematic_name, "Si O2");
  EXPECT_EQ(s.about.formula_sum, "O2 Si");
  EXPECT_EQ(s.about.z, 3);
  EXPECT_EQ(s.about.database, "COD 1526860");
  EXPECT_EQ(s.about.doi, "");
  EXPECT_EQ(display_name(s), "Si O2");
}

TEST(CifAbout, MineralNameFirst) {
  const Structure s = load_structure(cif("corundum_COD9000779.cif"));
  EXPECT_EQ(display_name(s), "Corundum");
  EXPECT_EQ(s.about.z, 6);
  EXPECT_EQ(s.about.database, "COD 9000779");
}

// Files that state the formula but not Z: Z from the cell (ITA / the structure papers: diamond Z = 8 in
// Fd-3m, spinel MgAl2O4 Z = 8).
TEST(CifAbout, ZFromTheFormulaWhenTheFileDoesNotSayIt) {
  for (const char* f : {"diamond_COD9008564.cif", "spinel_MgAl2O4_origin2_COD9002741.cif"}) {
    const Structure s = load_structure(cif(f));
    ASSERT_EQ(s.about.z, 0) << f;
    int z = 0;
    formula_of(s, &z);
    EXPECT_EQ(z, 8) << f;
  }
}

TEST(CifAbout, NameFallsBackToTheBlock) {
  const Structure s = read_structure(
      "data_my_block\n_cell_length_a 4\n_cell_length_b 4\n_cell_length_c 4\n_cell_angle_alpha 90\n"
      "_cell_angle_beta 90\n_cell_angle_gamma 90\n_symmetry_space_group_name_H-M 'P 1'\n"
      "_database_code_ICSD 56291\n_journal_paper_doi 10.1000/xyz\n"
      "loop_\n_atom_site_label\n_atom_site_fract_x\n_atom_site_fract_y\n_atom_site_fract_z\n"
      "C1 0 0 0\nC2 0.5 0.5 0.5\nH1 0.1 0.1 0.1\nO1 0.2 0.3 0.4\n",
      "block.cif");
  EXPECT_EQ(display_name(s), "my_block");
  EXPECT_EQ(s.about.database, "ICSD 56291");
  EXPECT_EQ(s.about.doi, "10.1000/xyz");
  int z = 0;
  EXPECT_EQ(formula_of(s, &z), "C2 H O");  // Hill: C, H, then alphabetical
  EXPECT_EQ(z, 1);
}

// The cell's contents divided by the file's Z give the file's formula, for every test CIF that states both.
TEST(CifAbout, HillFormulaOfTheCellMatchesTheFile) {
  for (const char* f :
       {"NaCl_halite_COD1000041.cif", "alpha-quartz_P3121_COD1526860.cif", "barite_COD1000037.cif",
        "barringerite_Fe2P_COD1011335.cif", "corundum_COD9000779.cif", "graphite-2H_COD1200017.cif",
        "moissanite-3C_SiC_COD1011031.cif"}) {
    const Structure s = load_structure(cif(f));
    ASSERT_GT(s.about.z, 0) << f;
    const std::string hill = hill_formula(s, s.about.z);
    EXPECT_EQ(counts(hill), counts(s.about.formula_sum)) << f << ": " << hill;
    int z = 0;  // without Z, the greatest common divisor: at most the file's Z, the same formula scaled
    hill_formula(s, 0, &z);
    EXPECT_EQ(s.about.z % z, 0) << f;
  }
  // Hill order: carbon first (the file writes 'Si C').
  EXPECT_EQ(hill_formula(load_structure(cif("moissanite-3C_SiC_COD1011031.cif")), 4), "C Si");
}

}  // namespace
