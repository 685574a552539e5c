// The structure in the scene: the atoms and bonds drawn are the structure stage's layout (display_atoms,
// find_bonds) in the scene frame of the metadata (basis, origin), and diamond's cell shows what a
// crystallographer counts: 8 corners + 6 face centres + 4 inside, each inner atom bonded to 4 neighbours at a
// sqrt(3)/4.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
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

// The page's title and legend read scenes[0].extras.sgv: alpha-quartz names itself as its CIF does, and the
// legend counts the atoms of each element in one cell as ITA's multiplicities give them (P3_121: O on 6c, the
// general position; Si on 3a).
TEST(SceneStructure, MetadataNamesTheStructureAndCountsTheAtoms) {
  Structure c = load_structure(std::string(SGV_TEST_DATA) + "/cifs/alpha-quartz_P3121_COD1526860.cif");
  scene::SceneOptions o;
  o.layers = {scene::Layer::Atoms, scene::Layer::Screws};
  scene::StructureInput in = scene::structure_input(c, o.cells, nullptr);
  scene::Scene s = scene::build_group_scene(c.group, o, &in);
  const auto& st = s.extras["sgv"]["structure"];
  EXPECT_EQ(st["name"], "Si O2");  // _chemical_name_systematic: the file has no mineral or common name
  EXPECT_EQ(st["formula"], "O2 Si");
  EXPECT_EQ(st["z"], 3);
  EXPECT_EQ(st["source"], "COD 1526860");
  ASSERT_EQ(st["sites"].size(), 2u);
  EXPECT_EQ(st["sites"][0]["label"], "O1");
  EXPECT_DOUBLE_EQ(st["sites"][0]["fract"][0].get<double>(), 0.413);
  std::map<std::string, int> count;
  for (const auto& e : s.extras["sgv"]["legend"])
    if (e.contains("count")) count[e["element"]] = e["count"];
  EXPECT_EQ(count, (std::map<std::string, int>{{"O", 6}, {"Si", 3}}));
  EXPECT_EQ(s.extras["sgv"]["choice"], "");
  // Every screw axis names its operations and their ITA symbols; the 3_1 axis at 0,0,z among them.
  bool screw31 = false;
  for (const auto& n : s.nodes)
    if (n.extras.contains("sgv") && n.extras["sgv"].contains("symbol")) {
      const auto& ops = n.extras["sgv"]["operations"];
      EXPECT_FALSE(ops.empty()) << n.name;
      ASSERT_EQ(n.extras["sgv"]["ita"].size(), ops.size()) << n.name;
      for (std::size_t k = 0; k < ops.size(); ++k)  // ITA's general position of P3_121, operation (2)
        screw31 = screw31 || (ops[k] == "-y,x-y,z+1/3" && n.extras["sgv"]["ita"][k] == "3+(0,0,1/3) 0,0,z");
    }
  EXPECT_TRUE(screw31);
}
