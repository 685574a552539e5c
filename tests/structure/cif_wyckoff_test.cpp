// `sgv info --cif F --json`: each atom's Wyckoff letter, multiplicity and site symmetry. Expected values: the
// textbook descriptions of spinel (Mg 8a, Al 16d, O 32e in Fd-3m origin choice 2; ITA's -43m, .-3m, .3m) and
// of rock salt (Na 4a, Cl 4b, m-3m).
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "sgv/structure/structure_json.hpp"

namespace sgv {
namespace {

const char* kSpinel = R"(data_spinel
_cell_length_a 8.0838
_cell_length_b 8.0838
_cell_length_c 8.0838
_cell_angle_alpha 90
_cell_angle_beta 90
_cell_angle_gamma 90
_symmetry_space_group_name_Hall '-F 4vw 2vw 3'
loop_
_atom_site_label
_atom_site_fract_x
_atom_site_fract_y
_atom_site_fract_z
Mg 0.125 0.125 0.125
Al 0.5 0.5 0.5
O 0.2624 0.2624 0.2624
)";

const char* kRockSalt = R"(data_nacl
_cell_length_a 5.64
_cell_length_b 5.64
_cell_length_c 5.64
_cell_angle_alpha 90
_cell_angle_beta 90
_cell_angle_gamma 90
_symmetry_space_group_name_H-M 'F m -3 m'
loop_
_atom_site_label
_atom_site_fract_x
_atom_site_fract_y
_atom_site_fract_z
Na 0 0 0
Cl 0.5 0.5 0.5
)";

struct Expect {
  std::string letter, site_symmetry;
  int multiplicity, atoms;
};

void check(const char* cif, const std::map<std::string, Expect>& expected) {
  nlohmann::json j = structure_json(read_structure(cif, "test.cif"));
  std::map<std::string, int> count;
  for (const auto& a : j.at("atoms")) {
    std::string label = a.at("label");
    const Expect& e = expected.at(label);
    EXPECT_EQ(a.at("wyckoff"), e.letter) << label;
    EXPECT_EQ(a.at("multiplicity"), e.multiplicity) << label;
    EXPECT_EQ(a.at("site_symmetry"), e.site_symmetry) << label;
    ++count[label];
  }
  for (const auto& [label, e] : expected) EXPECT_EQ(count[label], e.atoms) << label;
}

TEST(CifWyckoff, Spinel) {
  check(kSpinel, {{"Mg", {"a", "-43m", 8, 8}}, {"Al", {"d", ".-3m", 16, 16}}, {"O", {"e", ".3m", 32, 32}}});
}

TEST(CifWyckoff, RockSalt) {
  check(kRockSalt, {{"Na", {"a", "m-3m", 4, 4}}, {"Cl", {"b", "m-3m", 4, 4}}});
}

TEST(CifWyckoff, TextShowsThem) {
  std::string t = structure_text(read_structure(kSpinel, "test.cif"));
  EXPECT_NE(t.find(" 8a -43m"), std::string::npos) << t;
  EXPECT_NE(t.find("32e .3m"), std::string::npos) << t;
}

}  // namespace
}  // namespace sgv
