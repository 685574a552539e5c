#include "palette.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

namespace sgv::scene::palette {

namespace {

// Symmetry elements: Jmol `draw spacegroup` colours (ita-graphics.md) where it names one; the rest chosen to
// stay apart from those. The motif's two colours carry the handedness (proper vs improper copies).
constexpr std::array<Entry, 60> kEntries{{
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
    {"slab", "#8CA0B4", 0.12f,
     "the non-periodic extent: a layer group's slab, a rod group's cylinder, a frieze's band"},
    // Wyckoff positions by letter (ITA's alpha, Pmmm's 27th, is "A"): hues a golden angle apart, so that
    // neighbouring letters differ; planes use the colour at alpha 0.25.
    {"wyckoff a", "#F24830", 1.0f, "Wyckoff position a: points, lines or planes (faint) in the cell"},
    {"wyckoff b", "#28C769", 1.0f, "Wyckoff position b: points, lines or planes (faint) in the cell"},
    {"wyckoff c", "#CB6DF2", 1.0f, "Wyckoff position c: points, lines or planes (faint) in the cell"},
    {"wyckoff d", "#C7C628", 1.0f, "Wyckoff position d: points, lines or planes (faint) in the cell"},
    {"wyckoff e", "#30BBF2", 1.0f, "Wyckoff position e: points, lines or planes (faint) in the cell"},
    {"wyckoff f", "#C75A88", 1.0f, "Wyckoff position f: points, lines or planes (faint) in the cell"},
    {"wyckoff g", "#49F230", 1.0f, "Wyckoff position g: points, lines or planes (faint) in the cell"},
    {"wyckoff h", "#4228C7", 1.0f, "Wyckoff position h: points, lines or planes (faint) in the cell"},
    {"wyckoff i", "#F2AA6D", 1.0f, "Wyckoff position i: points, lines or planes (faint) in the cell"},
    {"wyckoff j", "#28C79F", 1.0f, "Wyckoff position j: points, lines or planes (faint) in the cell"},
    {"wyckoff k", "#F230EB", 1.0f, "Wyckoff position k: points, lines or planes (faint) in the cell"},
    {"wyckoff l", "#A3C75A", 1.0f, "Wyckoff position l: points, lines or planes (faint) in the cell"},
    {"wyckoff m", "#307AF2", 1.0f, "Wyckoff position m: points, lines or planes (faint) in the cell"},
    {"wyckoff n", "#C72836", 1.0f, "Wyckoff position n: points, lines or planes (faint) in the cell"},
    {"wyckoff o", "#6DF288", 1.0f, "Wyckoff position o: points, lines or planes (faint) in the cell"},
    {"wyckoff p", "#7728C7", 1.0f, "Wyckoff position p: points, lines or planes (faint) in the cell"},
    {"wyckoff q", "#F2C930", 1.0f, "Wyckoff position q: points, lines or planes (faint) in the cell"},
    {"wyckoff r", "#5ABEC7", 1.0f, "Wyckoff position r: points, lines or planes (faint) in the cell"},
    {"wyckoff s", "#F230AA", 1.0f, "Wyckoff position s: points, lines or planes (faint) in the cell"},
    {"wyckoff t", "#5DC728", 1.0f, "Wyckoff position t: points, lines or planes (faint) in the cell"},
    {"wyckoff u", "#6D73F2", 1.0f, "Wyckoff position u: points, lines or planes (faint) in the cell"},
    {"wyckoff v", "#C74F28", 1.0f, "Wyckoff position v: points, lines or planes (faint) in the cell"},
    {"wyckoff w", "#30F299", 1.0f, "Wyckoff position w: points, lines or planes (faint) in the cell"},
    {"wyckoff x", "#B45AC7", 1.0f, "Wyckoff position x: points, lines or planes (faint) in the cell"},
    {"wyckoff y", "#DAF230", 1.0f, "Wyckoff position y: points, lines or planes (faint) in the cell"},
    {"wyckoff z", "#2885C7", 1.0f, "Wyckoff position z: points, lines or planes (faint) in the cell"},
    {"wyckoff A", "#F26D94", 1.0f, "Wyckoff position alpha: points, lines or planes (faint) in the cell"},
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
