#include "palette.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

namespace sgv::scene::palette {

namespace {

// Symmetry elements: Jmol `draw spacegroup` colours (ita-graphics.md) where it names one; the rest chosen to
// stay apart from those. The motif's two colours carry the handedness (proper vs improper copies).
constexpr std::array<Entry, 32> kEntries{{
    {"cell edge", "#505050", 1.0f, "cell edges"},
    {"lattice point", "#FFD700", 1.0f, "lattice points (centring translations in gold, as Jmol)"},
    {"motif proper", "#1F9E89", 1.0f, "general element, copies by proper operations (det +1)"},
    {"motif improper", "#F0A030", 1.0f,
     "general element, copies by improper operations (det -1, mirror image)"},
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
    {"point", "#FFFFFF", 1.0f, "invariant point of the point-group cluster"},
}};

}  // namespace

const Entry& entry(std::string_view key) {
  for (const auto& e : kEntries)
    if (e.key == key) return e;
  throw std::out_of_range("no palette entry '" + std::string(key) + "'");
}
const Entry* begin() {
  return kEntries.data();
}
const Entry* end() {
  return kEntries.data() + kEntries.size();
}

Color linear_color(std::string_view srgb, float alpha) {
  auto channel = [&](int i) {
    double v = std::stoi(std::string(srgb.substr(1 + 2 * i, 2)), nullptr, 16) / 255.0;
    return float(v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4));  // sRGB transfer function
  };
  return {channel(0), channel(1), channel(2), alpha};
}

const ElementData& element_style(std::string_view symbol) {
  int z = element_number(symbol);
  if (z == 0)
    throw std::invalid_argument("structure: '" + std::string(symbol) + "' is not an element symbol");
  return element(z);
}

}  // namespace sgv::scene::palette
