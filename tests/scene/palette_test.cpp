// Atom colours and sizes for every element Z = 1..118, from the one element table (periodic_table.hpp),
// checked against independent copies (tests/data/elements/): Jmol's CPK colours as pymatgen lists them, and
// the covalent radii of Cordero et al. 2008 as ASE lists them (the same choices: C sp3, Mn/Fe/Co low spin).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <regex>
#include <string>

#include "sgv/scene/build.hpp"
#include "sgv/structure/periodic_table.hpp"

namespace {

using namespace sgv;

std::string data(const std::string& f) {
  return std::string(SGV_TEST_DATA) + "/elements/" + f;
}

// "  Fe: [224, 102, 51]" (the Jmol section, which comes first) -> "#E06633"
std::map<std::string, std::string> jmol_colors() {
  std::ifstream in(data("jmol_colors_pymatgen.yaml"));
  std::map<std::string, std::string> out;
  const std::regex row(R"(^  '?([A-Z][a-z]?)'?: \[(\d+), (\d+), (\d+)\]$)");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "Jmol:");
  while (std::getline(in, line) && line.rfind("  ", 0) == 0) {
    std::smatch m;
    EXPECT_TRUE(std::regex_match(line, m, row)) << line;
    char hex[8];
    std::snprintf(hex, sizeof hex, "#%02X%02X%02X", std::stoi(m[2]), std::stoi(m[3]), std::stoi(m[4]));
    out[m[1]] = hex;
  }
  return out;
}

struct AseRadius {
  std::string symbol;
  double radius = 0;  // 0: "missing" in ASE
};
// "    1.32,  # Fe" in Z order after "    missing,  # X"
std::vector<AseRadius> ase_covalent_radii() {
  std::ifstream in(data("covalent_radii_ase.py"));
  std::vector<AseRadius> out;
  const std::regex row(R"(^    ([0-9.]+|missing),  # ([A-Z][a-z]?)$)");
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (!std::regex_match(line, m, row)) continue;
    out.push_back({m[2], m[1] == "missing" ? 0.0 : std::stod(m[1])});
  }
  return out;
}

float linear(const std::string& hex, int channel) {
  double v = std::stoi(hex.substr(1 + 2 * channel, 2), nullptr, 16) / 255.0;
  return float(v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4));  // IEC 61966-2-1
}

TEST(Palette, ElementTableAgreesWithJmolAndCordero) {
  const auto jmol = jmol_colors();
  ASSERT_EQ(jmol.size(), 109u);  // H..Mt: Jmol has no colours beyond meitnerium
  const auto ase = ase_covalent_radii();
  ASSERT_EQ(ase.size(), 119u);  // X, then Z = 1..118
  for (int z = 1; z <= 118; ++z) {
    const ElementData& e = element(z);
    SCOPED_TRACE(e.symbol);
    EXPECT_EQ(e.z, z);
    EXPECT_EQ(e.symbol, ase[z].symbol);
    EXPECT_EQ(element_number(e.symbol), z);
    // Ds..Og: Mt's colour, the last Jmol gives
    EXPECT_EQ(e.srgb, jmol.at(z <= 109 ? e.symbol : "Mt"));
    if (z <= 96) {
      EXPECT_EQ(e.covalent_radius, ase[z].radius);  // Cordero 2008
    } else {
      EXPECT_EQ(ase[z].radius, 0);  // ASE has none beyond Cm; the table takes Pyykkoe & Atsumi 2009
      EXPECT_GT(e.covalent_radius, 1.2);
      EXPECT_LT(e.covalent_radius, 1.8);
    }
  }
}

// One scene with an atom of every element: its material `atom <El>`, legend colour and sphere radius.
TEST(Palette, SceneDrawsEveryElementInItsJmolColour) {
  const auto jmol = jmol_colors();
  const auto ase = ase_covalent_radii();
  scene::StructureInput in;
  for (int z = 1; z <= 118; ++z) {
    std::string symbol = element(z).symbol;
    in.atoms.push_back(
        {symbol, symbol + "1", {(z % 5) / 5.0, ((z / 5) % 5) / 5.0, (z / 25) / 5.0}, 1.0, {}, 0, {}});
    in.copies.push_back({z - 1, {0, 0, 0}});
  }
  scene::SceneOptions o;
  o.layers = {scene::Layer::Atoms};
  scene::Scene s = scene::build_group_scene(make_space_group(1, Cell{30, 30, 30, 90, 90, 90}), o, &in);
  std::map<std::string, nlohmann::json> legend;
  for (const auto& entry : s.extras["sgv"]["legend"]) legend[entry["material"]] = entry;
  int materials = 0;
  for (int z = 1; z <= 118; ++z) {
    const std::string symbol = element(z).symbol, key = "atom " + symbol;
    SCOPED_TRACE(key);
    const std::string hex = jmol.at(z <= 109 ? symbol : "Mt");
    ASSERT_TRUE(legend.count(key));
    EXPECT_EQ(legend[key]["color"].get<std::string>(), hex);
    for (const auto& m : s.materials) {
      if (m.name != key) continue;
      ++materials;
      EXPECT_NEAR(m.base_color.r, linear(hex, 0), 1e-6);
      EXPECT_NEAR(m.base_color.g, linear(hex, 1), 1e-6);
      EXPECT_NEAR(m.base_color.b, linear(hex, 2), 1e-6);
      EXPECT_EQ(m.base_color.a, 1.0f);
    }
    const scene::Node* node = nullptr;
    for (const auto& n : s.nodes)
      if (n.name == "atoms " + symbol) node = &n;
    ASSERT_NE(node, nullptr);
    ASSERT_EQ(node->instances.size(), 1u);
    // sphere radius 0.35 x covalent radius + 0.1 A (docs/palette.md)
    double r = z <= 96 ? ase[z].radius : element(z).covalent_radius;
    EXPECT_NEAR(node->instances[0].scale[0], 0.35 * r + 0.1, 1e-12);
  }
  EXPECT_EQ(materials, 118);
}

}  // namespace
