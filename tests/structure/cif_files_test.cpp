// Every CIF in tests/data/cifs/: group and setting identified (checked against spglib), atoms per cell from
// the ITA Wyckoff multiplicities of the listed sites, the file's operations equal to the setting's, bonds
// plausible.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <string>

extern "C" {
#include <spglib.h>
}

#include "sgv/structure/bonds.hpp"
#include "sgv/structure/identify.hpp"
#include "sgv/structure/structure.hpp"
#include "versor_check.hpp"

namespace {

std::string cif(const std::string& f) {
  return std::string(SGV_TEST_DATA) + "/cifs/" + f;
}

struct Expected {
  const char* file;
  int number;
  const char* choice;        // spglib's setting choice of the file's setting ("" when the type has one)
  size_t ops;                // operations in the conventional cell, centring included (ITA general position)
  std::vector<int> wyckoff;  // ITA multiplicity of each listed site, in file order
  int positions;             // distinct positions in the cell
  double occupancy_sum;      // atoms a chemist counts (Z x formula)
};

// Multiplicities from the Wyckoff letters in the files (or, where the file gives none, from the coordinates)
// and ITA Vol. A: e.g. Fm-3m 4a, 4b; Fd-3m (origin 1) 8a at 0,0,0; P3121 6c general, 3a x,0,1/3.
const std::vector<Expected> kFiles = {
    {"NaCl_halite_COD1000041.cif", 225, "", 192, {4, 4}, 8, 8},              // Na 4a, Cl 4b
    {"diamond_COD9008564.cif", 227, "1", 192, {8}, 8, 8},                    // C 8a (origin choice 1)
    {"alpha-quartz_P3121_COD1526860.cif", 152, "", 6, {6, 3}, 9, 9},         // O 6c, Si 3a
    {"barite_COD1000037.cif", 62, "", 8, {4, 4, 4, 4, 8}, 24, 24},           // 4c x4, O3 8d
    {"barringerite_Fe2P_COD1011335.cif", 189, "", 12, {3, 3, 1, 4}, 11, 9},  // 3f 3g 1b 4h (occ 1/2)
    {"corundum_COD9000779.cif", 167, "H", 36, {12, 18}, 30, 30},             // Al 12c, O 18e
    {"graphite-2H_COD1200017.cif", 186, "", 12, {2, 2}, 4, 4},               // 2a, 2b
    {"moissanite-3C_SiC_COD1011031.cif", 216, "", 96, {4, 4}, 8, 8},         // Si 4a, C 4c
    {"spinel_MgAl2O4_origin2_COD9002741.cif", 227, "2", 192, {8, 8, 16, 16, 32}, 56, 56},  // 8a Mg/Al, 16d
                                                                                           // Al/Mg, 32e
};

class CifFile : public ::testing::TestWithParam<Expected> {};

TEST_P(CifFile, GroupSettingAndAtoms) {
  const Expected& e = GetParam();
  sgv::Structure s = sgv::load_structure(cif(e.file));
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
  // the identified setting, as spglib's database names it
  SpglibSpacegroupType t = spg_get_spacegroup_type(s.hall_number);
  EXPECT_EQ(t.number, e.number);
  EXPECT_EQ(s.number, e.number);
  EXPECT_STREQ(t.choice, e.choice);
  EXPECT_TRUE(s.transform.is_identity());
  EXPECT_EQ(s.ops.size(), e.ops);

  // spglib's own identification from the file's operations agrees
  std::vector<std::array<std::array<int, 3>, 3>> rot(s.ops.size());
  std::vector<std::array<double, 3>> tra(s.ops.size());
  for (size_t k = 0; k < s.ops.size(); ++k)
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) rot[k][i][j] = s.ops[k].rot[i][j];
      tra[k][i] = s.ops[k].tran[i] / double(sgv::kDen);
    }
  double lattice[3][3];
  for (int j = 0; j < 3; ++j) {
    sgv::ga::Vec3 u{};
    u[j] = 1;
    auto c = sgv::cartesian(s.cell, u);
    for (int i = 0; i < 3; ++i) lattice[i][j] = c[i];
  }
  SpglibSpacegroupType from_ops = spg_get_spacegroup_type_from_symmetry(
      reinterpret_cast<int(*)[3][3]>(rot.data()), reinterpret_cast<double(*)[3]>(tra.data()),
      static_cast<int>(s.ops.size()), lattice, 1e-5);
  EXPECT_EQ(from_ops.number, e.number);

  // the file's operations are exactly the listed setting's, as sets modulo lattice translations
  EXPECT_EQ(sgv::op_set(s.ops), sgv::setting_ops(s.hall_number));

  // atoms per site and per cell: ITA multiplicities
  ASSERT_EQ(s.sites.size(), e.wyckoff.size());
  std::map<int, int> per_site;
  for (const auto& a : s.atoms) {
    ++per_site[a.site];
    for (double x : a.fract) {
      EXPECT_GE(x, 0.0);
      EXPECT_LT(x, 1.0);
    }
  }
  for (size_t k = 0; k < e.wyckoff.size(); ++k)
    EXPECT_EQ(per_site[static_cast<int>(k)], e.wyckoff[k]) << s.sites[k].label;
  EXPECT_EQ(sgv::position_count(s), e.positions);
  EXPECT_NEAR(sgv::occupancy_sum(s), e.occupancy_sum, 1e-6);

  // spglib finds the same space-group type in the expanded cell (species by element and occupancy, one per
  // position; mixed positions become their own species)
  std::map<int, std::string> species;
  for (const auto& a : s.atoms) species[a.position] += a.element + std::to_string(a.occupancy) + ";";
  std::map<std::string, int> type_of;
  std::vector<std::array<double, 3>> pos;
  std::vector<int> types;
  std::set<int> seen;
  for (const auto& a : s.atoms) {
    if (!seen.insert(a.position).second) continue;
    pos.push_back({a.fract[0], a.fract[1], a.fract[2]});
    auto [it, _] = type_of.emplace(species[a.position], static_cast<int>(type_of.size()) + 1);
    types.push_back(it->second);
  }
  SpglibDataset* ds = spg_get_dataset(lattice, reinterpret_cast<double(*)[3]>(pos.data()), types.data(),
                                      static_cast<int>(pos.size()), 1e-3);
  ASSERT_NE(ds, nullptr);
  EXPECT_EQ(ds->spacegroup_number, e.number);
  spg_free_dataset(ds);
}

INSTANTIATE_TEST_SUITE_P(SharedData, CifFile, ::testing::ValuesIn(kFiles), [](const auto& info) {
  std::string n = info.param.file;
  n = n.substr(0, n.find('_'));
  for (char& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
});

// Neighbours of each atom of the middle cell of a 3x3x3 block: all of its bonds are inside the block.
std::map<int, std::vector<double>> middle_cell_bonds(const sgv::Structure& s,
                                                     std::vector<sgv::DisplayAtom>* out = nullptr) {
  auto atoms = sgv::display_atoms(s, {3, 3, 3});
  auto bonds = sgv::find_bonds(s, atoms);
  std::map<int, std::vector<double>> nb;
  for (const auto& b : bonds)
    for (int k : {b.a, b.b})
      if (atoms[k].offset == sgv::IVec3{1, 1, 1}) nb[k].push_back(b.length);
  if (out) *out = atoms;
  return nb;
}

TEST(CifBonds, DiamondHasFourBondsOf154) {
  sgv::Structure s = sgv::load_structure(cif("diamond_COD9008564.cif"));
  auto nb = middle_cell_bonds(s);
  ASSERT_EQ(nb.size(), 8u);
  const double d = 3.56679 * std::sqrt(3.0) / 4;  // a sqrt(3)/4 = 1.5445 A
  for (const auto& [k, lengths] : nb) {
    EXPECT_EQ(lengths.size(), 4u);
    for (double l : lengths) EXPECT_NEAR(l, d, 1e-6);
  }
}

// Rock salt: Na-Cl bonds (covalent radii 1.66 + 1.02 = 2.68 A, x 1.15 > a/2 = 2.81 A): six per atom, no Na-Na
// or Cl-Cl. The covalent radii are the documented choice (no ionic radii).
TEST(CifBonds, RockSaltIsOctahedral) {
  sgv::Structure s = sgv::load_structure(cif("NaCl_halite_COD1000041.cif"));
  std::vector<sgv::DisplayAtom> atoms;
  auto nb = middle_cell_bonds(s, &atoms);
  ASSERT_EQ(nb.size(), 8u);
  for (const auto& [k, lengths] : nb) {
    EXPECT_EQ(lengths.size(), 6u);
    for (double l : lengths) EXPECT_NEAR(l, 5.62 / 2, 1e-6);
  }
  auto bonds = sgv::find_bonds(s, atoms);
  for (const auto& b : bonds) EXPECT_NE(s.atoms[atoms[b.a].atom].element, s.atoms[atoms[b.b].atom].element);
}

TEST(CifBonds, QuartzIsCornerSharingTetrahedra) {
  sgv::Structure s = sgv::load_structure(cif("alpha-quartz_P3121_COD1526860.cif"));
  auto nb = middle_cell_bonds(s);
  std::vector<sgv::DisplayAtom> atoms = sgv::display_atoms(s, {3, 3, 3});
  for (const auto& [k, lengths] : nb) {
    const auto& el = s.atoms[atoms[k].atom].element;
    EXPECT_EQ(lengths.size(), el == "Si" ? 4u : 2u) << el;
    for (double l : lengths) EXPECT_NEAR(l, 1.61, 0.02);  // Si-O in alpha-quartz
  }
  EXPECT_EQ(nb.size(), 9u);
}

// Split half-occupied P (4h, z = +-0.125, 0.86 A apart) and the Mg/Al sharing spinel's sites are
// alternatives, not bonds.
TEST(CifBonds, DisorderedAlternativesAreNotBonded) {
  for (const char* f : {"barringerite_Fe2P_COD1011335.cif", "spinel_MgAl2O4_origin2_COD9002741.cif"}) {
    sgv::Structure s = sgv::load_structure(cif(f));
    auto atoms = sgv::display_atoms(s, {2, 2, 2});
    for (const auto& b : sgv::find_bonds(s, atoms)) EXPECT_GT(b.length, 1.5) << f;
  }
}

// The grid finds exactly the pairs a brute-force search finds, across cell boundaries too.
TEST(CifBonds, GridEqualsBruteForce) {
  for (const char* f : {"spinel_MgAl2O4_origin2_COD9002741.cif", "barite_COD1000037.cif",
                        "alpha-quartz_P3121_COD1526860.cif"}) {
    sgv::Structure s = sgv::load_structure(cif(f));
    auto atoms = sgv::display_atoms(s, {2, 2, 2});
    auto bonds = sgv::find_bonds(s, atoms);
    std::set<std::pair<int, int>> grid, brute;
    for (const auto& b : bonds) grid.insert({b.a, b.b});
    sgv::BondOptions o;
    for (size_t i = 0; i < atoms.size(); ++i)
      for (size_t j = i + 1; j < atoms.size(); ++j) {
        double d2 = 0;
        for (int k = 0; k < 3; ++k) d2 += std::pow(atoms[i].cart[k] - atoms[j].cart[k], 2);
        double r = 0;
        for (size_t m : {i, j}) {
          const std::string& el = s.atoms[atoms[m].atom].element;
          r += el == "O"    ? 0.66
               : el == "Mg" ? 1.41
               : el == "Al" ? 1.21
               : el == "Ba" ? 2.15
               : el == "S"  ? 1.05
                            : 1.11;
        }
        double d = std::sqrt(d2);
        if (d <= o.factor * r && d > o.min_factor * r)
          brute.insert({static_cast<int>(i), static_cast<int>(j)});
      }
    EXPECT_EQ(grid, brute) << f;
    EXPECT_FALSE(grid.empty());
  }
}

// Boundary repeats, as crystallographers draw the rock-salt cell: 14 Na (8 corners, 6 faces), 13 Cl (12
// edges, the centre); diamond: 8 corners + 6 faces + 4 inside = 18.
TEST(CifDisplay, BoundaryRepeats) {
  sgv::Structure nacl = sgv::load_structure(cif("NaCl_halite_COD1000041.cif"));
  auto atoms = sgv::display_atoms(nacl);
  int na = 0, cl = 0;
  for (const auto& a : atoms) (nacl.atoms[a.atom].element == "Na" ? na : cl)++;
  EXPECT_EQ(na, 14);
  EXPECT_EQ(cl, 13);
  EXPECT_EQ(sgv::display_atoms(nacl, {1, 1, 1}, false).size(), 8u);
  EXPECT_EQ(sgv::display_atoms(nacl, {2, 3, 4}, false).size(), 8u * 24);
  // 2x2x2 block: Na on the fcc lattice of a 2a cube: 5^3/2 rounded up = 63 points with even coordinate sum
  int na2 = 0;
  for (const auto& a : sgv::display_atoms(nacl, {2, 2, 2})) na2 += nacl.atoms[a.atom].element == "Na";
  EXPECT_EQ(na2, 63);
  sgv::Structure c = sgv::load_structure(cif("diamond_COD9008564.cif"));
  EXPECT_EQ(sgv::display_atoms(c).size(), 18u);
  for (const auto& a : sgv::display_atoms(c))
    for (double x : a.fract) {
      EXPECT_GE(x, 0.0);
      EXPECT_LE(x, 1.0);
    }
}

}  // namespace

#include "sgv/structure/structure_json.hpp"

namespace {

TEST(CifJson, AtomsOfOneCell) {
  sgv::Structure s = sgv::load_structure(cif("moissanite-3C_SiC_COD1011031.cif"));
  nlohmann::json j = sgv::structure_json(s);
  EXPECT_EQ(j["number"], 216);
  EXPECT_EQ(j["choice"], "");
  ASSERT_EQ(j["atoms"].size(), 8u);
  int si = 0, c = 0;
  for (const auto& a : j["atoms"]) {
    ASSERT_TRUE(a.contains("label") && a.contains("element") && a.contains("fract"));
    ASSERT_EQ(a["fract"].size(), 3u);
    (a["element"] == "Si" ? si : c)++;
    // F-43m 4a (0,0,0)+F and 4c (1/4,1/4,1/4)+F
    double off = a["element"] == "Si" ? 0.0 : 0.25;
    std::vector<double> f = a["fract"];
    int halves = 0;
    for (double x : f) {
      EXPECT_TRUE(std::abs(x - off) < 1e-9 || std::abs(x - off - 0.5) < 1e-9) << x;
      halves += std::abs(x - off - 0.5) < 1e-9;
    }
    EXPECT_TRUE(halves == 0 || halves == 2);
  }
  EXPECT_EQ(si, 4);
  EXPECT_EQ(c, 4);
  EXPECT_EQ(j["file_operations"].size(), 96u);
  EXPECT_EQ(j["operations"].size(), 96u);
  EXPECT_EQ(j["crystal_system"], "cubic");
  EXPECT_EQ(j["point_group"], "-43m");
}

}  // namespace

namespace {

// The versor group in the file's setting: its exact operations are the file's (as sets modulo lattice
// translations), and every versor, read in the file's cell, is its Op: B^-1 M(V) B = (W, w).
void expect_versors_are_the_file_ops(const sgv::Structure& s, const std::string& what) {
  std::vector<sgv::Op> group_ops;
  for (const auto& o : s.group.operations) group_ops.push_back(o.op);
  EXPECT_EQ(sgv::op_set(group_ops), sgv::op_set(s.ops)) << what;
  EXPECT_EQ(group_ops.size(), sgv::op_set(s.ops).size()) << what;
  for (const auto& o : s.group.operations) sgv_test::expect_versor_is_op(o, s.cell, what);
}

TEST(CifVersorGroup, EqualsTheFileOperationsInItsSetting) {
  for (const auto& e : kFiles) {
    sgv::Structure s = sgv::load_structure(cif(e.file));
    EXPECT_EQ(s.group.setting.hall_number, s.hall_number) << e.file;
    expect_versors_are_the_file_ops(s, e.file);
  }
}

}  // namespace
