#include "sgv/structure/periodic_table.hpp"

#include <cctype>
#include <stdexcept>
#include <string>
#include <vector>

namespace sgv {
namespace {

// Jmol CPK colours (jmol.sourceforge.net/jscolors; Ds..Og, which Jmol leaves out, take Mt's colour).
// Covalent radii: Cordero et al. 2008 for Z <= 96 (C sp3, Mn/Fe/Co low spin), Pyykkoe & Atsumi 2009 beyond.
constexpr ElementData kElements[118] = {
    {1, "H", "#FFFFFF", 0.31},    {2, "He", "#D9FFFF", 0.28},   {3, "Li", "#CC80FF", 1.28},
    {4, "Be", "#C2FF00", 0.96},   {5, "B", "#FFB5B5", 0.84},    {6, "C", "#909090", 0.76},
    {7, "N", "#3050F8", 0.71},    {8, "O", "#FF0D0D", 0.66},    {9, "F", "#90E050", 0.57},
    {10, "Ne", "#B3E3F5", 0.58},  {11, "Na", "#AB5CF2", 1.66},  {12, "Mg", "#8AFF00", 1.41},
    {13, "Al", "#BFA6A6", 1.21},  {14, "Si", "#F0C8A0", 1.11},  {15, "P", "#FF8000", 1.07},
    {16, "S", "#FFFF30", 1.05},   {17, "Cl", "#1FF01F", 1.02},  {18, "Ar", "#80D1E3", 1.06},
    {19, "K", "#8F40D4", 2.03},   {20, "Ca", "#3DFF00", 1.76},  {21, "Sc", "#E6E6E6", 1.70},
    {22, "Ti", "#BFC2C7", 1.60},  {23, "V", "#A6A6AB", 1.53},   {24, "Cr", "#8A99C7", 1.39},
    {25, "Mn", "#9C7AC7", 1.39},  {26, "Fe", "#E06633", 1.32},  {27, "Co", "#F090A0", 1.26},
    {28, "Ni", "#50D050", 1.24},  {29, "Cu", "#C88033", 1.32},  {30, "Zn", "#7D80B0", 1.22},
    {31, "Ga", "#C28F8F", 1.22},  {32, "Ge", "#668F8F", 1.20},  {33, "As", "#BD80E3", 1.19},
    {34, "Se", "#FFA100", 1.20},  {35, "Br", "#A62929", 1.20},  {36, "Kr", "#5CB8D1", 1.16},
    {37, "Rb", "#702EB0", 2.20},  {38, "Sr", "#00FF00", 1.95},  {39, "Y", "#94FFFF", 1.90},
    {40, "Zr", "#94E0E0", 1.75},  {41, "Nb", "#73C2C9", 1.64},  {42, "Mo", "#54B5B5", 1.54},
    {43, "Tc", "#3B9E9E", 1.47},  {44, "Ru", "#248F8F", 1.46},  {45, "Rh", "#0A7D8C", 1.42},
    {46, "Pd", "#006985", 1.39},  {47, "Ag", "#C0C0C0", 1.45},  {48, "Cd", "#FFD98F", 1.44},
    {49, "In", "#A67573", 1.42},  {50, "Sn", "#668080", 1.39},  {51, "Sb", "#9E63B5", 1.39},
    {52, "Te", "#D47A00", 1.38},  {53, "I", "#940094", 1.39},   {54, "Xe", "#429EB0", 1.40},
    {55, "Cs", "#57178F", 2.44},  {56, "Ba", "#00C900", 2.15},  {57, "La", "#70D4FF", 2.07},
    {58, "Ce", "#FFFFC7", 2.04},  {59, "Pr", "#D9FFC7", 2.03},  {60, "Nd", "#C7FFC7", 2.01},
    {61, "Pm", "#A3FFC7", 1.99},  {62, "Sm", "#8FFFC7", 1.98},  {63, "Eu", "#61FFC7", 1.98},
    {64, "Gd", "#45FFC7", 1.96},  {65, "Tb", "#30FFC7", 1.94},  {66, "Dy", "#1FFFC7", 1.92},
    {67, "Ho", "#00FF9C", 1.92},  {68, "Er", "#00E675", 1.89},  {69, "Tm", "#00D452", 1.90},
    {70, "Yb", "#00BF38", 1.87},  {71, "Lu", "#00AB24", 1.87},  {72, "Hf", "#4DC2FF", 1.75},
    {73, "Ta", "#4DA6FF", 1.70},  {74, "W", "#2194D6", 1.62},   {75, "Re", "#267DAB", 1.51},
    {76, "Os", "#266696", 1.44},  {77, "Ir", "#175487", 1.41},  {78, "Pt", "#D0D0E0", 1.36},
    {79, "Au", "#FFD123", 1.36},  {80, "Hg", "#B8B8D0", 1.32},  {81, "Tl", "#A6544D", 1.45},
    {82, "Pb", "#575961", 1.46},  {83, "Bi", "#9E4FB5", 1.48},  {84, "Po", "#AB5C00", 1.40},
    {85, "At", "#754F45", 1.50},  {86, "Rn", "#428296", 1.50},  {87, "Fr", "#420066", 2.60},
    {88, "Ra", "#007D00", 2.21},  {89, "Ac", "#70ABFA", 2.15},  {90, "Th", "#00BAFF", 2.06},
    {91, "Pa", "#00A1FF", 2.00},  {92, "U", "#008FFF", 1.96},   {93, "Np", "#0080FF", 1.90},
    {94, "Pu", "#006BFF", 1.87},  {95, "Am", "#545CF2", 1.80},  {96, "Cm", "#785CE3", 1.69},
    {97, "Bk", "#8A4FE3", 1.68},  {98, "Cf", "#A136D4", 1.68},  {99, "Es", "#B31FD4", 1.65},
    {100, "Fm", "#B31FBA", 1.67}, {101, "Md", "#B30DA6", 1.73}, {102, "No", "#BD0D87", 1.76},
    {103, "Lr", "#C70066", 1.61}, {104, "Rf", "#CC0059", 1.57}, {105, "Db", "#D1004F", 1.49},
    {106, "Sg", "#D90045", 1.43}, {107, "Bh", "#E00038", 1.41}, {108, "Hs", "#E6002E", 1.34},
    {109, "Mt", "#EB0026", 1.29}, {110, "Ds", "#EB0026", 1.28}, {111, "Rg", "#EB0026", 1.21},
    {112, "Cn", "#EB0026", 1.22}, {113, "Nh", "#EB0026", 1.36}, {114, "Fl", "#EB0026", 1.43},
    {115, "Mc", "#EB0026", 1.62}, {116, "Lv", "#EB0026", 1.75}, {117, "Ts", "#EB0026", 1.65},
    {118, "Og", "#EB0026", 1.57},
};

}  // namespace

const ElementData& element(int z) {
  if (z < 1 || z > 118) throw std::out_of_range("no element with Z = " + std::to_string(z));
  return kElements[z - 1];
}

int element_number(std::string_view symbol) {
  if (symbol == "D" || symbol == "T") return 1;  // deuterium, tritium
  for (const auto& e : kElements)
    if (symbol == e.symbol) return e.z;
  return 0;
}

namespace {

// An element symbol (any case, two letters before one) followed by the end or a non-letter; a lone "T" is
// a site name ("T1(o)", tetrahedral), "D" deuterium only where `deuterium`.
int symbol_then_non_letter(std::string_view text, bool deuterium) {
  auto letter = [&](size_t i) {
    return i < text.size() && std::isalpha(static_cast<unsigned char>(text[i]));
  };
  if (!letter(0)) return 0;
  std::string sym(1, static_cast<char>(std::toupper(static_cast<unsigned char>(text[0]))));
  if (letter(1)) {
    // two letters: a two-letter symbol, or a one-letter symbol and a name ("Wat", "Oh"): no element
    sym += static_cast<char>(std::tolower(static_cast<unsigned char>(text[1])));
    return letter(2) ? 0 : element_number(sym);
  }
  if (sym == "T" || (sym == "D" && !deuterium)) return 0;
  return element_number(sym);
}

}  // namespace

int element_of_type_symbol(std::string_view text) {
  return symbol_then_non_letter(text, true);
}

std::vector<MixtureComponent> parse_mixture(std::string_view text) {
  std::vector<MixtureComponent> out;
  size_t i = 0;
  auto skip = [&] {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
  };
  for (;;) {
    skip();
    size_t start = i;
    while (i < text.size() && (std::isdigit(static_cast<unsigned char>(text[i])) || text[i] == '.')) ++i;
    if (i == start || i == text.size()) return {};
    MixtureComponent c;
    try {
      c.fraction = std::stod(std::string(text.substr(start, i - start)));
    } catch (const std::exception&) {
      return {};
    }
    size_t sym = i;
    while (i < text.size() && std::isalpha(static_cast<unsigned char>(text[i]))) ++i;
    if (i - sym < 1 || i - sym > 2) return {};
    c.z = element_number(text.substr(sym, i - sym));
    if (c.z == 0 || !(c.fraction > 0)) return {};
    while (i < text.size() &&
           (std::isdigit(static_cast<unsigned char>(text[i])) || text[i] == '+' || text[i] == '-') &&
           !(text[i] == '+' && i + 1 < text.size() && std::isspace(static_cast<unsigned char>(text[i + 1]))))
      ++i;  // a charge ("Fe2+") up to the separating " + "
    c.element = element(c.z).symbol;
    out.push_back(c);
    skip();
    if (i == text.size()) break;
    if (text[i] != '+') return {};
    ++i;
  }
  return out.size() >= 2 ? out : std::vector<MixtureComponent>{};
}

int element_of_label(std::string_view label) {
  return symbol_then_non_letter(label, false);
}

}  // namespace sgv
