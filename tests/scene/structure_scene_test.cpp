// The structure in the scene: the atoms and bonds drawn are the structure stage's layout (display_atoms,
// find_bonds) in the scene frame of the metadata (basis, origin), and diamond's cell shows what a
// crystallographer counts: 8 corners + 6 face centres + 4 inside, each inner atom bonded to 4 neighbours at a
// sqrt(3)/4.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sgv/scene/build.hpp"
#include "structure_cifs.hpp"

namespace {

using namespace sgv;

// The node drawing `mesh_prefix` meshes under the layer `layer` (the layer root is named like the layer).
const scene::Node* drawing_node(const scene::Scene& s, const std::string& layer,
                                const std::string& mesh_prefix) {
  for (const auto& n : s.nodes)
    if (n.name == layer)
      for (int c : n.children)
        if (s.nodes[c].mesh >= 0 && s.meshes[s.nodes[c].mesh].name.rfind(mesh_prefix, 0) == 0)
          return &s.nodes[c];
  return nullptr;
}

// origin + sum_j fract_j basis_j: the scene position the metadata contract gives a fractional point.
std::array<double, 3> scene_position(const nlohmann::json& sgv, const ga::Vec3& f) {
  std::array<double, 3> p{};
  for (int i = 0; i < 3; ++i) {
    p[i] = sgv["origin"][i].get<double>();
    for (int j = 0; j < 3; ++j) p[i] += f[j] * sgv["basis"][j][i].get<double>();
  }
  return p;
}

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

TEST(SceneStructure, AtomsAndBondsAreTheStructureStagesLayout) {
  Structure c = read_structure(test::diamond_cif(1), "diamond.cif");
  ASSERT_EQ(c.hall_number, 525);
  ASSERT_EQ(c.atoms.size(), 8u);
  scene::SceneOptions o;
  o.layers = {scene::Layer::Atoms, scene::Layer::Bonds};
  BondOptions bond_options;
  scene::StructureInput in = scene::structure_input(c, o.cells, &bond_options);
  scene::Scene s = scene::build_group_scene(c.group, o, &in);
  const auto& sgv = s.extras["sgv"];

  const std::vector<DisplayAtom> shown = display_atoms(c, {1, 1, 1});
  const std::vector<Bond> bonds = find_bonds(c, shown);
  EXPECT_EQ(shown.size(),
            18u);  // 8 corners, 6 face centres (4a with boundary repeats), 4 inside (the 4 others)
  EXPECT_EQ(bonds.size(), 16u);  // the 4 inner atoms, 4 bonds each; no two boundary atoms are bonded

  const scene::Node* atoms = drawing_node(s, "atoms", "sphere atom C");
  ASSERT_NE(atoms, nullptr);
  ASSERT_EQ(atoms->instances.size(), shown.size());
  ASSERT_EQ(atoms->instance_names.size(), shown.size());
  for (std::size_t k = 0; k < shown.size(); ++k) {
    const auto& d = shown[k];
    EXPECT_LT(distance(atoms->instances[k].translation, scene_position(sgv, d.fract)), 1e-9) << k;
    std::string name = c.atoms[d.atom].label + " [" + std::to_string(d.offset[0]) + "," +
                       std::to_string(d.offset[1]) + "," + std::to_string(d.offset[2]) + "]";
    EXPECT_EQ(atoms->instance_names[k], name);
  }

  const scene::Node* rods = drawing_node(s, "bonds", "rod bond");
  ASSERT_NE(rods, nullptr);
  ASSERT_EQ(rods->instances.size(), bonds.size());
  const double length = 3.567 * std::sqrt(3.0) / 4;  // C-C in diamond, 1.5446 A
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    const auto& rod = rods->instances[k];  // the unit cylinder from atom a, its length along the scaled y
    EXPECT_LT(distance(rod.translation, scene_position(sgv, shown[bonds[k].a].fract)), 1e-9) << k;
    EXPECT_NEAR(rod.scale[1], length, 1e-9) << k;
    EXPECT_NEAR(bonds[k].length, length, 1e-9) << k;
  }
}

// Without the bond search the compact copies are the same atoms in the same order.
TEST(SceneStructure, CompactCopiesWithoutBondsAreTheSameAtoms) {
  Structure c = read_structure(test::diamond_cif(1), "diamond.cif");
  const std::array<int, 3> cells{2, 1, 3};
  BondOptions bond_options;
  scene::StructureInput with = scene::structure_input(c, cells, &bond_options);
  scene::StructureInput without = scene::structure_input(c, cells, nullptr);
  EXPECT_TRUE(without.bonds.empty());
  EXPECT_FALSE(with.bonds.empty());
  ASSERT_EQ(with.copies.size(), without.copies.size());
  for (std::size_t k = 0; k < with.copies.size(); ++k) {
    EXPECT_EQ(with.copies[k].atom, without.copies[k].atom);
    EXPECT_EQ(with.copies[k].offset, without.copies[k].offset);
  }
}

TEST(SceneStructure, UnknownElementAndMissingLayoutAreRefused) {
  Structure c = read_structure(test::diamond_cif(2), "diamond.cif");
  scene::SceneOptions o;
  scene::StructureInput in = scene::structure_input(c, o.cells, nullptr);
  in.atoms[0].element = "Xx";
  try {
    scene::build_group_scene(c.group, o, &in);
    ADD_FAILURE() << "an unknown element symbol was drawn";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'Xx' is not an element symbol"), std::string::npos) << e.what();
  }
  scene::StructureInput unplaced = scene::structure_input(c, o.cells, nullptr);
  unplaced.copies.clear();
  EXPECT_THROW(scene::build_group_scene(c.group, o, &unplaced), std::invalid_argument);
}

}  // namespace
