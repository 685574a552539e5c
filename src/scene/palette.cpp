#include "palette.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

namespace sgv::scene::palette {

namespace {

// Symmetry elements: Jmol `draw spacegroup` colours (ita-graphics.md) where it names one; the rest chosen to stay
// apart from those. The motif's two colours carry the handedness (proper vs improper copies).
constexpr std::array<Entry, 33> kEntries{{
    {"cell edge", "#505050", 1.0f, "cell edges"},
    {"lattice point", "#FFD700", 1.0f, "lattice points (centring translations in gold, as Jmol)"},
    {"motif proper", "#1F9E89", 1.0f, "general element, copies by proper operations (det +1)"},
    {"motif improper", "#F0A030", 1.0f, "general element, copies by improper operations (det -1, mirror image)"},
    {"vector a", "#E02020", 1.0f, "characteristic vector a"},
    {"vector b", "#20A020", 1.0f, "characteristic vector b"},
    {"vector c", "#2040E0", 1.0f, "characteristic vector c"},
    {"mirror m", "#FF00FF", 0.35f, "mirror plane m"},
    {"glide a", "#4080FF", 0.35f, "glide plane a"},
    {"glide b", "#0000FF", 0.35f, "glide plane b"},
    {"glide c", "#00FFFF", 0.35f, "glide plane c"},
    {"glide d", "#808080", 0.35f, "glide plane d (diamond)"},
    {"glide n", "#FFA500", 0.35f, "glide plane n (diagonal)"},
    {"glide e", "#A0522D", 0.35f, "double glide plane e"},
    {"glide g", "#90EE90", 0.35f, "general glide plane g"},
    {"glide vector", "#FF2020", 1.0f, "glide vectors (seed: red vectors for the glide motion)"},
    {"axis 2", "#FF0000", 1.0f, "2-fold rotation axes and their 180 degree arcs"},
    {"axis 3", "#00B000", 1.0f, "3-fold rotation axes and their 120 degree arcs"},
    {"axis 4", "#0050FF", 1.0f, "4-fold rotation axes and their 90 degree arcs"},
    {"axis 6", "#E0A000", 1.0f, "6-fold rotation axes and their 60 degree arcs"},
    {"screw right", "#FFA500", 1.0f, "screw axes, right-handed helix (sense after Jmol: orange)"},
    {"screw left", "#4060FF", 1.0f, "screw axes, left-handed helix (sense after Jmol: blue)"},
    {"screw neutral", "#B0B0B0", 1.0f, "screw axes without handedness (2_1, 4_2, 6_3)"},
    {"rotoinversion -3", "#A00040", 1.0f, "-3 rotoinversion axes"},
    {"rotoinversion -4", "#800080", 1.0f, "-4 rotoinversion axes"},
    {"rotoinversion -6", "#4000A0", 1.0f, "-6 rotoinversion axes"},
    {"inversion", "#F4F4F4", 1.0f, "centres of inversion (small spheres; open circles in ITA)"},
    {"symbol inner", "#FFFFFF", 1.0f, "inner marks of end symbols (circle of -3, lens of -4 and 4_2, ...)"},
    {"highlight", "#FFFF40", 1.0f, "the element of the operation whose animation plays"},
    {"highlight plane", "#FFFF40", 0.5f, "the plane of the operation whose animation plays"},
    {"bond", "#A0A0A0", 1.0f, "bonds"},
    {"atom", "#FF1493", 1.0f, "atoms (Jmol CPK colours per element)"},
    {"point", "#FFFFFF", 1.0f, "invariant point of the point-group cluster"},
}};

constexpr std::array<ElementStyle, 60> kElements{{
    {"H", "#FFFFFF", 0.31},  {"He", "#D9FFFF", 0.28}, {"Li", "#CC80FF", 1.28}, {"Be", "#C2FF00", 0.96},
    {"B", "#FFB5B5", 0.84},  {"C", "#909090", 0.76},  {"N", "#3050F8", 0.71},  {"O", "#FF0D0D", 0.66},
    {"F", "#90E050", 0.57},  {"Ne", "#B3E3F5", 0.58}, {"Na", "#AB5CF2", 1.66}, {"Mg", "#8AFF00", 1.41},
    {"Al", "#BFA6A6", 1.21}, {"Si", "#F0C8A0", 1.11}, {"P", "#FF8000", 1.07},  {"S", "#FFFF30", 1.05},
    {"Cl", "#1FF01F", 1.02}, {"Ar", "#80D1E3", 1.06}, {"K", "#8F40D4", 2.03},  {"Ca", "#3DFF00", 1.76},
    {"Sc", "#E6E6E6", 1.70}, {"Ti", "#BFC2C7", 1.60}, {"V", "#A6A6AB", 1.53},  {"Cr", "#8A99C7", 1.39},
    {"Mn", "#9C7AC7", 1.39}, {"Fe", "#E06633", 1.32}, {"Co", "#F090A0", 1.26}, {"Ni", "#50D050", 1.24},
    {"Cu", "#C88033", 1.32}, {"Zn", "#7D80B0", 1.22}, {"Ga", "#C28F8F", 1.22}, {"Ge", "#668F8F", 1.20},
    {"As", "#BD80E3", 1.19}, {"Se", "#FFA100", 1.20}, {"Br", "#A62929", 1.20}, {"Kr", "#5CB8D1", 1.16},
    {"Rb", "#702EB0", 2.20}, {"Sr", "#00FF00", 1.95}, {"Y", "#94FFFF", 1.90},  {"Zr", "#94E0E0", 1.75},
    {"Nb", "#73C2C9", 1.64}, {"Mo", "#54B5B5", 1.54}, {"Ag", "#C0C0C0", 1.45}, {"Cd", "#FFD98F", 1.44},
    {"In", "#A67573", 1.42}, {"Sn", "#668080", 1.39}, {"Sb", "#9E63B5", 1.39}, {"Te", "#D47A00", 1.38},
    {"I", "#940094", 1.39},  {"Cs", "#57178F", 2.44}, {"Ba", "#00C900", 2.15}, {"La", "#70D4FF", 2.07},
    {"W", "#2194D6", 1.62},  {"Pt", "#D0D0E0", 1.36}, {"Au", "#FFD123", 1.36}, {"Hg", "#B8B8D0", 1.32},
    {"Pb", "#575961", 1.46}, {"Bi", "#9E4FB5", 1.48}, {"U", "#008FFF", 1.96},  {"Xe", "#429EB0", 1.40},
}};
constexpr ElementStyle kUnknownElement{"?", "#FF1493", 1.5};

}  // namespace

const Entry& entry(std::string_view key) {
  for (const auto& e : kEntries)
    if (e.key == key) return e;
  throw std::out_of_range("no palette entry '" + std::string(key) + "'");
}
const Entry* begin() { return kEntries.data(); }
const Entry* end() { return kEntries.data() + kEntries.size(); }

Color linear_color(std::string_view srgb, float alpha) {
  auto channel = [&](int i) {
    double v = std::stoi(std::string(srgb.substr(1 + 2 * i, 2)), nullptr, 16) / 255.0;
    return float(v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4));  // sRGB transfer function
  };
  return {channel(0), channel(1), channel(2), alpha};
}

const ElementStyle& element_style(std::string_view symbol) {
  for (const auto& e : kElements)
    if (e.symbol == symbol) return e;
  return kUnknownElement;
}

}  // namespace sgv::scene::palette
