// Element data for drawing structures: symbols, Jmol CPK colours and covalent radii (a const table, Z
// = 1..118), the one table of the structure stage (element resolution, bonds) and the scene (atom materials
// and sizes).
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace sgv {

struct ElementData {
  int z = 0;
  const char* symbol = "";
  const char* srgb = "";  // "#RRGGBB", the Jmol CPK colour (jmol.sourceforge.net/jscolors; Jmol ends at Mt,
                          // Ds..Og take Mt's colour)
  double covalent_radius = 0;  // angstrom: Cordero et al., Dalton Trans. 2008, 2832 (Z <= 96; C sp3, Mn/Fe/Co
                               // low spin); Pyykkoe & Atsumi, Chem. Eur. J. 15 (2009) 186 for Z > 96
};

// Z = 1..118; throws std::out_of_range otherwise.
const ElementData& element(int z);
// "Fe" -> 26 (exact capitalisation as in the periodic table; "D" and "T" are hydrogen); 0 when unknown.
int element_number(std::string_view symbol);
// The element of a CIF type symbol: an element symbol (any case, two letters before one) followed by the end
// or a non-letter: "O2-", "Fe3+", "Si4", "Na1+", "O-2", "C0", "Mg", "Ca1", "O1a", "SI4+", "D" -> Z; 0 when
// the symbol is a name ("Wat", "Oh", "T1(o)", "M2"): no guessing from its first letters.
int element_of_type_symbol(std::string_view type_symbol);

// One element of a mixed site.
struct MixtureComponent {
  std::string element;  // "Si"
  int z = 0;
  double fraction = 0;  // 0.75
};
// A mixed-site type symbol as the Pauling File writes it, "0.75Si + 0.25Al", "0.660Mg + 0.317Fe + 0.023Ca"
// (charges allowed: "0.5Fe2+ + 0.5Mg"): the components in the order written; empty when the text is not
// such a mixture of two or more elements.
std::vector<MixtureComponent> parse_mixture(std::string_view type_symbol);

// The element of an atom label read when the site has no type symbol: an element symbol (any case, two
// letters before one) followed by the end or by a character that is not a letter: "Si1", "O2a", "Fe",
// "CA1", "O(3)" -> Z; "Wat", "T1(o)", "M2", "OW1" -> 0 (a label is a name, not a type: no guessing from
// its first letters, and no D or T for hydrogen).
int element_of_label(std::string_view label);

}  // namespace sgv
