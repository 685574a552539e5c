// The scene's one palette (docs/palette.md): symmetry elements after the Jmol viewer's `draw spacegroup`
// (shared/reference/ita-graphics.md), atoms in Jmol's CPK colours. Internal to src/scene.
#pragma once
#include <string>
#include <string_view>

#include "sgv/scene/scene.hpp"
#include "sgv/structure/periodic_table.hpp"

namespace sgv::scene::palette {

struct Entry {
  std::string_view key;      // material name in the file
  std::string_view srgb;     // "#RRGGBB" as documented
  float alpha;               // < 1: translucent (blended, double-sided)
  std::string_view meaning;  // the legend text
};

// Looks up an entry by key; throws std::out_of_range for an unknown key (a programming error).
const Entry& entry(std::string_view key);
// All entries in legend order.
const Entry* begin();
const Entry* end();

// sRGB "#RRGGBB" -> linear RGBA.
Color linear_color(std::string_view srgb, float alpha = 1.0f);

// Atoms: the element table's Jmol CPK colour (srgb) and covalent radius (angstrom), by symbol ("Fe"; "D" and
// "T" are hydrogen). Throws std::invalid_argument for a symbol that is no element: the structure stage
// resolves every site's element, so an unknown symbol is a caller's error (check_scene_options reports it
// first).
const ElementData& element_style(std::string_view symbol);

}  // namespace sgv::scene::palette
