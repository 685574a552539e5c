// The layer group of a slab (sgv/structure/layer.hpp) on real monolayer cells: 2DMatPedia's graphene, hBN,
// MoS2 and silicene (through Standata, tests/data/layers/standata/) and pymatgen's MoS2 test file. The
// expected layer group is the one whose space-group type (Crystalline.jl's LAYER2SPACE_NUMS,
// tests/data/subperiodic/crystalline/symbols.csv) is the space group the database states for the slab cell;
// the transformation must put every atom on a Wyckoff position of ITE's setting with the multiplicity of
// its site (trigonal prismatic Mo: 1, S above and below it: 2).
#include "sgv/structure/layer.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "sgv/structure/identify.hpp"
#include "sgv/symmetry/subperiodic_group.hpp"
#include "sgv/symmetry/wyckoff.hpp"

namespace sgv {
namespace {

const std::string kData = SGV_SOURCE_DIR "/tests/data/";

// Layer group numbers by the space-group type of their operations with the lattice completed (symbols.csv).
std::multimap<int, int> layers_by_space_group() {
  std::ifstream in(kData + "subperiodic/crystalline/symbols.csv");
  std::multimap<int, int> out;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("layer,", 0) != 0) continue;
    std::stringstream ss(line);
    std::string kind, number, symbol, sg;
    std::getline(ss, kind, ',');
    std::getline(ss, number, ',');
    std::getline(ss, symbol, ',');
    std::getline(ss, sg, ',');
    out.emplace(std::stoi(sg), std::stoi(number));
  }
  EXPECT_EQ(out.size(), 80u);
  return out;
}

struct Case {
  const char* file;
  int stated_space_group;  // the database's: 2DMatPedia's P6/mmm, P-6m2, P-3m1; pymatgen's MoS2 as 2H-MoS2
  double thickness;        // angstrom, from the file's z range
  std::map<std::string, int> multiplicity;  // per element, in ITE's cell
};

TEST(LayerGroup, MonolayersFromTheirDatabases) {
  const auto layers = layers_by_space_group();
  const Case cases[] = {
      {"standata/graphene-2dm-3993.cif", 191, 0.0, {{"C", 2}}},
      {"standata/hBN-2dm-4991.cif", 187, 0.0, {{"B", 1}, {"N", 1}}},
      {"standata/MoS2-2dm-3150.cif", 187, (0.567863 - 0.432137) * 23.12983, {{"Mo", 1}, {"S", 2}}},
      {"standata/silicene-2dm-5934.cif", 164, (0.512272 - 0.487728) * 20.6882, {{"Si", 2}}},
      {"pymatgen/MoS2.cif", 187, (0.303027 - 0.123562) * 17.439502, {{"Mo", 1}, {"S", 2}}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.file);
    const Structure s = load_structure(kData + "layers/" + c.file);
    ASSERT_EQ(layers.count(c.stated_space_group), 1u);
    const int expected = layers.find(c.stated_space_group)->second;
    const LayerIdentification l = identify_layer_group(s);
    EXPECT_EQ(l.number, expected);
    EXPECT_EQ(l.space_group_number, c.stated_space_group);
    EXPECT_NEAR(l.thickness, c.thickness, 1e-4);
    EXPECT_NEAR(l.vacuum, s.cell.c - c.thickness, 1e-4);
    const SubperiodicGroup g = make_subperiodic_group(SubperiodicKind::Layer, l.number);
    EXPECT_EQ(l.hm, g.hm);
    // The layer group's operations, taken to ITE's setting, are the group's.
    std::vector<Op> listed;
    for (const Operation& o : g.operations) listed.push_back(o.op);
    EXPECT_EQ(transform_ops(listed, l.transform), l.operations);
    // Every atom on a Wyckoff position of ITE's setting with the expected multiplicity.
    const auto positions = wyckoff_positions(g);
    const ga::Mat3 P = l.transform.P();
    const ga::Vec3 p = l.transform.p();
    for (const Atom& a : s.atoms) {
      ga::Vec3 x = a.fract;
      for (int i = 0; i < 3; ++i) x[i] -= l.origin[i];
      x[2] -= std::round(x[2]);
      ga::Vec3 y{};
      for (int i = 0; i < 3; ++i) y[i] = P[i][0] * x[0] + P[i][1] * x[1] + P[i][2] * x[2] + p[i];
      EXPECT_LT(std::abs(y[2]) * s.cell.c, 2.0) << a.label << ": the slab is at z = 0";
      const WyckoffPosition& w = wyckoff_position_of(positions, listed, {y[0], y[1], y[2]}, 1e-4);
      EXPECT_EQ(w.multiplicity, c.multiplicity.at(a.element)) << a.label << " on " << w.letter;
    }
  }
}

// Graphene in other cells than the database's: shifted by an arbitrary vector in the plane (a P 1 file need
// not have its origin on a symmetry element) it is p 6/m m m with the carbons on 2b; in the orthohexagonal
// cell (a, a sqrt 3), whose axes make the 3-fold rotations non-integral, it is refused (not identified as
// the subgroup the axes show).
TEST(LayerGroup, GrapheneInOtherCells) {
  auto cif = [](double b, double gamma, const std::vector<std::array<double, 3>>& atoms) {
    std::string t =
        "data_g\n_cell_length_a 2.465\n_cell_length_b " + std::to_string(b) +
        "\n_cell_length_c 20\n_cell_angle_alpha 90\n_cell_angle_beta 90\n_cell_angle_gamma " +
        std::to_string(gamma) +
        "\n_space_group_name_H-M_alt 'P 1'\nloop_\n_space_group_symop_operation_xyz\nx,y,z\nloop_\n"
        "_atom_site_label\n_atom_site_type_symbol\n_atom_site_fract_x\n_atom_site_fract_y\n"
        "_atom_site_fract_z\n";
    int n = 0;
    for (const auto& x : atoms)
      t += "C" + std::to_string(++n) + " C " + std::to_string(x[0]) + " " + std::to_string(x[1]) + " " +
           std::to_string(x[2]) + "\n";
    return read_structure(t, "graphene.cif");
  };
  const double dx = 0.1234, dy = 0.0567, z = 0.3;
  const Structure shifted =
      cif(2.465, 120, {{1.0 / 3 + dx, 2.0 / 3 + dy, z}, {2.0 / 3 + dx, 1.0 / 3 + dy, z}});
  const Structure ortho = cif(2.465 * std::sqrt(3.0), 90,
                              {{0, 1.0 / 3, z}, {0.5, 1.0 / 6, z}, {0.5, 5.0 / 6, z}, {0, 2.0 / 3, z}});
  {
    const Structure* s = &shifted;
    const LayerIdentification l = identify_layer_group(*s);
    EXPECT_EQ(l.number, 80);
    EXPECT_EQ(l.space_group_number, 191);
    const SubperiodicGroup g = make_subperiodic_group(SubperiodicKind::Layer, 80);
    std::vector<Op> listed;
    for (const Operation& o : g.operations) listed.push_back(o.op);
    const auto positions = wyckoff_positions(g);
    const ga::Mat3 P = l.transform.P();
    const ga::Vec3 p = l.transform.p();
    for (const Atom& a : s->atoms) {
      ga::Vec3 x = a.fract, y{};
      for (int i = 0; i < 3; ++i) x[i] -= l.origin[i];
      for (int i = 0; i < 3; ++i) y[i] = P[i][0] * x[0] + P[i][1] * x[1] + P[i][2] * x[2] + p[i];
      EXPECT_EQ(wyckoff_position_of(positions, listed, {y[0], y[1], y[2]}, 1e-4).letter, "b") << a.label;
    }
  }
  try {
    identify_layer_group(ortho);
    ADD_FAILURE() << "the orthohexagonal cell is accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("only 8 of the 24 point operations"), std::string::npos) << e.what();
  }
}

// Not one slab: a bulk crystal (graphite, layers 3.4 A apart), two layers in one cell, c oblique.
TEST(LayerGroup, RefusesWhatIsNotOneSlab) {
  auto refused = [](const Structure& s, const std::string& says) {
    try {
      identify_layer_group(s);
      ADD_FAILURE() << "accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    }
  };
  refused(load_structure(kData + "cifs/graphite-2H_COD1200017.cif"), "not a slab");
  const std::string two_layers = R"(data_two
_cell_length_a 2.465
_cell_length_b 2.465
_cell_length_c 30
_cell_angle_alpha 90
_cell_angle_beta 90
_cell_angle_gamma 120
_space_group_name_H-M_alt 'P 1'
loop_
_space_group_symop_operation_xyz
x,y,z
loop_
_atom_site_label
_atom_site_type_symbol
_atom_site_fract_x
_atom_site_fract_y
_atom_site_fract_z
C1 C 0.333333 0.666667 0.25
C2 C 0.666667 0.333333 0.25
C3 C 0.333333 0.666667 0.75
C4 C 0.666667 0.333333 0.75
)";
  refused(read_structure(two_layers, "two.cif"), "more than one layer");
  std::string oblique = two_layers;
  oblique.replace(oblique.find("_cell_angle_beta 90"), 19, "_cell_angle_beta 80");
  refused(read_structure(oblique, "oblique.cif"), "not perpendicular");
}

}  // namespace
}  // namespace sgv
