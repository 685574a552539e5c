// A monolayer drawn with its layer group (`sgv export --cif F --layer`: layer_structure, then the structure
// path of the scene with the layer's kind): the scene's operations are Bilbao's general position of the
// layer group (tests/data/subperiodic/crystalline), every atom of the file's slab is drawn once per cell of
// the block at the place the file gives it (read here from the file, Cartesian), and every operation's
// animation carries the drawn atoms onto atoms of the same element, modulo the lattice along a and b only.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>

#include "scene_test_support.hpp"
#include "sgv/ga/linalg.hpp"
#include "sgv/scene/build.hpp"
#include "sgv/structure/bonds.hpp"
#include "sgv/structure/layer.hpp"

namespace {

using namespace sgv;
using sgv::test::M4;

std::set<Op> bilbao_layer_ops(int n) {
  const std::string path =
      std::string(SGV_TEST_DATA) + "/subperiodic/crystalline/layer/" + std::to_string(n) + ".csv";
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::set<Op> s;
  for (std::string line; std::getline(in, line);) {
    while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();
    if (!line.empty()) s.insert(parse_triplet(line));
  }
  return s;
}

// The scene position of a point given by fractional a, b of the file and a height along c in angstrom
// above the slab's centre: the contract's origin and its basis vectors a, b, and c's unit direction.
std::array<double, 3> scene_point(const nlohmann::json& sgv, double fa, double fb, double height) {
  std::array<double, 3> p{}, c{};
  double cn = 0;
  for (int i = 0; i < 3; ++i) {
    c[i] = sgv["basis"][2][i].get<double>();
    cn += c[i] * c[i];
  }
  cn = std::sqrt(cn);
  for (int i = 0; i < 3; ++i)
    p[i] = sgv["origin"][i].get<double>() + fa * sgv["basis"][0][i].get<double>() +
           fb * sgv["basis"][1][i].get<double>() + height * c[i] / cn;
  return p;
}

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

struct Drawn {
  std::string element;
  std::array<double, 3> at;
};

// Every atom instance under node `root` (the layer "atoms", or an animation's moving copy), world positions
// with animation `anim` at time t; the element from the sphere mesh's name ("sphere atom C").
std::vector<Drawn> drawn_atoms(const scene::Scene& s, int root, int anim, double t) {
  const auto world = test::world_matrices(s, anim, t);
  std::vector<Drawn> out;
  std::vector<int> todo{root};
  while (!todo.empty()) {
    const int i = todo.back();
    todo.pop_back();
    for (int c : s.nodes[i].children) todo.push_back(c);
    const auto& node = s.nodes[i];
    if (node.mesh < 0 || s.meshes[node.mesh].name.rfind("sphere atom ", 0) != 0) continue;
    const std::string element = s.meshes[node.mesh].name.substr(12);
    for (const auto& tr : node.instances) {
      std::array<double, 3> p{};
      for (int r = 0; r < 3; ++r)
        p[r] = world[i][r][0] * tr.translation[0] + world[i][r][1] * tr.translation[1] +
               world[i][r][2] * tr.translation[2] + world[i][r][3];
      out.push_back({element, p});
    }
  }
  return out;
}

struct Case {
  const char* file;
  int number;
  // where the file puts ITE's origin in the plane (fractional a, b): graphene's and MoS2's at 0; silicene's
  // -3m point with Si at +-(1/3, 2/3, z) (ITE p -3 m 1, 2d) is the file's (1/2, 0)
  double origin_a, origin_b;
};

TEST(LayerStructureScene, MonolayersWithBilbaosOperationsTheirAtomsOncePerCellAndMappedOntoThemselves) {
  for (const Case& c :
       {Case{"standata/graphene-2dm-3993.cif", 80, 0, 0}, Case{"standata/MoS2-2dm-3150.cif", 78, 0, 0},
        Case{"standata/silicene-2dm-5934.cif", 72, 0.5, 0}}) {
    SCOPED_TRACE(c.file);
    const Structure file = load_structure(std::string(SGV_TEST_DATA) + "/layers/" + c.file);
    const LayerIdentification l = identify_layer_group(file);
    ASSERT_EQ(l.number, c.number);
    // These files are in ITE's setting up to the origin (x_ITE = x - origin), so the scene's operations are
    // compared with Bilbao's as they are.
    ASSERT_TRUE(l.transform.is_identity());
    const Structure slab = layer_structure(file, l);
    scene::SceneOptions so;
    so.kind = GroupKind::Layer;
    so.cells = {2, 2, 1};
    so.animate = scene::AnimateWhat::Structure;
    BondOptions bonds;
    const scene::StructureInput in =
        scene::structure_input(slab, so.cells, &bonds, scene::periodic_directions(GroupKind::Layer));
    const scene::Scene s = scene::build_group_scene(slab.group, so, &in);
    const auto& sgv = s.extras.at("sgv");
    EXPECT_EQ(sgv["kind"], "layer group");
    EXPECT_EQ(sgv["number"], c.number);

    // The operations: Bilbao's general position, once each, one animation each.
    const std::set<Op> want = bilbao_layer_ops(c.number);
    std::set<Op> listed, animated;
    for (const auto& o : sgv["operations"])
      EXPECT_TRUE(listed.insert(parse_triplet(o["xyz"].get<std::string>())).second);
    EXPECT_EQ(listed, want);

    // The file's atoms, Cartesian: a, b fractional from ITE's origin, the height above the slab's centre (the
    // middle of the lowest and highest atom; both slabs lie inside the cell, not across z = 0).
    double lo = 1, hi = 0;
    for (const Atom& a : file.atoms) {
      lo = std::min(lo, a.fract[2]);
      hi = std::max(hi, a.fract[2]);
    }
    const double centre = (lo + hi) / 2;
    auto at = [&](const Atom& a, int i, int j) {
      const double fa = a.fract[0] - c.origin_a, fb = a.fract[1] - c.origin_b;
      return scene_point(sgv, fa - std::floor(fa + 1e-9) + i, fb - std::floor(fb + 1e-9) + j,
                         (a.fract[2] - centre) * file.cell.c);
    };
    int atoms_node = -1;
    for (std::size_t i = 0; i < s.nodes.size(); ++i)
      if (s.nodes[i].name == "atoms") atoms_node = int(i);
    ASSERT_GE(atoms_node, 0);
    const std::vector<Drawn> rest = drawn_atoms(s, atoms_node, -1, 0.0);
    // Once per drawn cell, nothing else but the repeats on the far faces along a and b.
    for (const Atom& a : file.atoms)
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) {
          int n = 0;
          for (const Drawn& d : rest) n += d.element == a.element && distance(d.at, at(a, i, j)) < 1e-6;
          EXPECT_EQ(n, 1) << a.label << " in cell " << i << "," << j;
        }
    for (const Drawn& d : rest) {
      bool known = false;
      for (const Atom& a : file.atoms)
        for (int i = -1; i <= 2; ++i)
          for (int j = -1; j <= 2; ++j)
            known = known || (d.element == a.element && distance(d.at, at(a, i, j)) < 1e-6);
      EXPECT_TRUE(known) << d.element << " at " << d.at[0] << " " << d.at[1] << " " << d.at[2];
    }
    EXPECT_GE(rest.size(), file.atoms.size() * 4);

    // Every animation ends with its copy of the structure on the atoms: same element, the same place modulo
    // a and b, the same height.
    for (int k = 0; k < int(s.animations.size()); ++k) {
      const auto& x = s.animations[k].extras.at("sgv");
      animated.insert(parse_triplet(x.at("xyz").get<std::string>()));
      std::vector<Drawn> moved;
      for (int node : x.at("moving_nodes")) {
        const auto m = drawn_atoms(s, node, k, so.seconds_per_operation);
        moved.insert(moved.end(), m.begin(), m.end());
      }
      ASSERT_FALSE(moved.empty()) << s.animations[k].name;
      for (const Drawn& d : moved) {
        bool on_atom = false;
        for (const Atom& a : file.atoms)
          for (int i = -3; i <= 4 && !on_atom; ++i)
            for (int j = -3; j <= 4 && !on_atom; ++j)
              on_atom = d.element == a.element && distance(d.at, at(a, i, j)) < 1e-5;
        EXPECT_TRUE(on_atom) << s.animations[k].name << ": " << d.element << " at " << d.at[0] << " "
                             << d.at[1] << " " << d.at[2];
      }
    }
    EXPECT_EQ(animated, want);
  }
}

// Not a slab: a bulk layered crystal (graphite, interlayer gap 3.35 A) is refused with one line.
TEST(LayerStructureScene, BulkIsNotASlab) {
  const Structure graphite = load_structure(std::string(SGV_TEST_DATA) + "/cifs/graphite-2H_COD1200017.cif");
  try {
    layer_structure(graphite, identify_layer_group(graphite));
    FAIL() << "graphite accepted as a slab";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not a slab"), std::string::npos) << e.what();
  }
}

}  // namespace
