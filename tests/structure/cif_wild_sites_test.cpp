// Real-file habits beyond the syntax, each on a variation of a shipped CIF (tests/data/cifs): mixed-site
// type symbols, site names that are not elements, symbols with the setting as a suffix and no operation
// loop, unknown coordinates, magnetic CIFs. Groups are checked against spglib's table.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

extern "C" {
#include <spglib.h>
}

#include "cif_text.hpp"
#include "sgv/structure/structure.hpp"
#include "sgv/structure/structure_json.hpp"

namespace {

using sgv_test::line_of;
using sgv_test::replace;
using SiteCif = sgv_test::CifDir;

std::string nacl() {
  return sgv_test::shared_cif("NaCl_halite_COD1000041.cif");
}

// The Pauling File writes a mixed site as one type symbol: the majority element is drawn, the mixture kept
// for the metadata (sites and atoms of the JSON), the occupancy as written.
TEST_F(SiteCif, MixedSiteTypeSymbols) {
  std::string t = replace(nacl(), "Na1 Na1+ 4 a 0. 0. 0. 1.", "M1 '0.75Na + 0.25K' 4 a 0. 0. 0. 0.9");
  t = replace(t, "Cl1 Cl1- 4 b", "X1 '0.317Br + 0.660Cl + 0.023I' 4 b");
  sgv::Structure s = sgv::load_structure(write("pauling.cif", t));
  EXPECT_EQ(s.number, 225);
  ASSERT_EQ(s.sites.size(), 2u);
  EXPECT_EQ(s.sites[0].element, "Na");
  EXPECT_EQ(s.sites[0].z, 11);
  EXPECT_DOUBLE_EQ(s.sites[0].occupancy, 0.9);
  ASSERT_EQ(s.sites[0].mixture.size(), 2u);
  EXPECT_EQ(s.sites[0].mixture[1].element, "K");
  EXPECT_DOUBLE_EQ(s.sites[0].mixture[1].fraction, 0.25);
  EXPECT_EQ(s.sites[1].element, "Cl");  // the majority, not the first written
  ASSERT_EQ(s.sites[1].mixture.size(), 3u);
  EXPECT_EQ(s.sites[1].mixture[2].element, "I");
  EXPECT_EQ(s.atoms.size(), 8u);
  nlohmann::json j = sgv::structure_json(s);
  ASSERT_EQ(j["atoms"].size(), 8u);
  for (const auto& a : j["atoms"]) {
    ASSERT_TRUE(a.contains("mixture")) << a.dump();
    if (a["element"] == "Na") {
      EXPECT_EQ(a["mixture"], nlohmann::json::parse(R"([{"element":"Na","fraction":0.75},
                                                        {"element":"K","fraction":0.25}])"));
      EXPECT_DOUBLE_EQ(a["occupancy"].get<double>(), 0.9);
    } else {
      EXPECT_EQ(a["element"], "Cl");
      EXPECT_EQ(a["mixture"][1], nlohmann::json::parse(R"({"element":"Cl","fraction":0.66})"));
    }
  }
  EXPECT_FALSE(
      sgv::structure_json(sgv::load_structure(write("plain.cif", nacl())))["atoms"][0].contains("mixture"));
}

// A type symbol that is a site name ("Wat" water, "T1(o)" tetrahedral site, "M2" metal site, "Oh"): never
// an element from its first letters (tungsten, tritium); the label gives the element when it is an element
// symbol, else the file is refused naming the site and its line.
TEST_F(SiteCif, TypeSymbolsThatAreNamesAreNotElements) {
  const std::string row = "Cl1 Cl1- 4 b 0.5 0.5 0.5";
  const int line = line_of(nacl(), row);
  for (const char* type : {"Wat", "T1(o)", "M2", "Oh", "Tz", "0.5Cl + 0.5Xx"}) {
    SCOPED_TRACE(type);
    // the label says the element
    sgv::Structure s = sgv::load_structure(
        write("label.cif", replace(nacl(), "Cl1 Cl1- 4 b", "Cl1 '" + std::string(type) + "' 4 b")));
    EXPECT_EQ(s.sites[1].element, "Cl");
    // nothing says it: refused
    std::string p = write("bad.cif", replace(nacl(), "Cl1 Cl1- 4 b", "Wat1 '" + std::string(type) + "' 4 b"));
    try {
      sgv::Structure w = sgv::load_structure(p);
      ADD_FAILURE() << type << " was read as " << w.sites[1].element;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()), p + ":" + std::to_string(line) + ": atom 'Wat1': unknown element '" +
                                           type +
                                           "': the type symbol is not an element symbol (O2-, Fe3+) nor a "
                                           "mixture (0.75Si + 0.25Al), and the label is not an element "
                                           "symbol either");
    }
  }
  // deuterium is a type symbol
  sgv::Structure d = sgv::load_structure(write("d.cif", replace(nacl(), "Cl1 Cl1- 4 b", "D1 D 4 b")));
  EXPECT_EQ(d.sites[1].z, 1);
}

using sgv_test::corundum_rhombohedral;
using sgv_test::without_op_loop;

// Symbol-only files with the setting as a suffix (ICSD, AMCSD, Pauling File): rhombohedral axes follow the
// cell whatever the suffix; an origin-choice suffix is taken as written.
TEST_F(SiteCif, SymbolSuffixesWithoutOperationLoop) {
  const std::string hex = sgv_test::shared_cif("corundum_COD9000779.cif");
  for (const char* hm : {"R -3 c H", "R -3 c HR", "R -3 c :H", "R-3cH"}) {
    SCOPED_TRACE(hm);
    sgv::Structure s =
        sgv::load_structure(write("h.cif", replace(hex, "'R -3 c'", std::string("'") + hm + "'")));
    EXPECT_EQ(spg_get_spacegroup_type(s.hall_number).number, 167);
    EXPECT_STREQ(spg_get_spacegroup_type(s.hall_number).choice, "H");
    EXPECT_EQ(s.atoms.size(), 30u);  // 12 Al (12c) + 18 O (18e)
  }
  for (const char* hm : {"R -3 c R", "R -3 c", "R -3 c :R", "R -3 c HR"}) {
    SCOPED_TRACE(hm);
    sgv::Structure s = sgv::load_structure(
        write("r.cif", replace(corundum_rhombohedral(), "'R -3 c'", std::string("'") + hm + "'")));
    EXPECT_EQ(spg_get_spacegroup_type(s.hall_number).number, 167);
    EXPECT_STREQ(spg_get_spacegroup_type(s.hall_number).choice, "R");
    EXPECT_EQ(s.atoms.size(), 10u);  // 4 Al (4c) + 6 O (6e)
  }
  const std::string diamond =
      without_op_loop(sgv_test::shared_cif("diamond_COD9008564.cif"), "_symmetry_equiv_pos_as_xyz");
  // C at 0,0,0: 8a in origin choice 1, 16c in origin choice 2 (ITA 227)
  for (auto [hm, choice, atoms] : {std::tuple{"F d -3 m (origin choice 1)", "1", 8u},
                                   {"F d -3 m S", "1", 8u},
                                   {"F d -3 m:1", "1", 8u},
                                   {"F d -3 m (origin choice 2)", "2", 16u},
                                   {"F d -3 m Z", "2", 16u}}) {
    SCOPED_TRACE(hm);
    sgv::Structure s =
        sgv::load_structure(write("d.cif", replace(diamond, "'F d 3 m'", std::string("'") + hm + "'")));
    EXPECT_STREQ(spg_get_spacegroup_type(s.hall_number).choice, choice);
    EXPECT_EQ(s.atoms.size(), atoms);
    EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
  }
}

// Two origin choices, no choice in the symbol and no loop: the origin whose expansion holds Z x formula
// atoms, else the one without impossibly short contacts; the warning says which and why. Spinel (COD
// 9002741, origin choice 2) and diamond (COD 9008564, origin choice 1) both come out right.
TEST_F(SiteCif, OriginChoiceFromTheAtoms) {
  std::string spinel = sgv_test::shared_cif("spinel_MgAl2O4_origin2_COD9002741.cif");
  spinel = without_op_loop(spinel, "_symmetry_equiv_pos_as_xyz");
  spinel = replace(replace(spinel, "_symmetry_space_group_name_Hall  '-F 4vw 2vw 3'\n", ""), "'F d -3 m :2'",
                   "'F d -3 m'");
  sgv::Structure s = sgv::load_structure(write("spinel.cif", spinel));
  EXPECT_STREQ(spg_get_spacegroup_type(s.hall_number).choice, "2");
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("origin choice 2 taken: its shortest contact is"), std::string::npos)
      << s.warnings[0];
  EXPECT_NEAR(sgv::occupancy_sum(s), 56, 1e-6);  // Z = 8 MgAl2O4

  // diamond with Z = 8 written: the count decides
  std::string d =
      without_op_loop(sgv_test::shared_cif("diamond_COD9008564.cif"), "_symmetry_equiv_pos_as_xyz");
  d = replace(d, "_cell_volume ", "_cell_formula_units_Z 8\n_cell_volume ");
  s = sgv::load_structure(write("diamondZ.cif", d));
  EXPECT_STREQ(spg_get_spacegroup_type(s.hall_number).choice, "1");
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("origin choice 1 taken: its 8 atoms are Z = 8 times the formula 'C' (origin "
                               "choice 2: 16)"),
            std::string::npos)
      << s.warnings[0];
  // the C-C bond: a sqrt(3)/4 (a = 3.56679 A)
  const sgv::Cell& c = s.cell;
  double shortest = 1e9;
  for (const auto& a : s.atoms)
    for (const auto& b : s.atoms) {
      if (&a == &b) continue;
      for (int x = -1; x <= 1; ++x)
        for (int y = -1; y <= 1; ++y)
          for (int z = -1; z <= 1; ++z) {
            double dx = (b.fract[0] - a.fract[0] + x) * c.a, dy = (b.fract[1] - a.fract[1] + y) * c.a,
                   dz = (b.fract[2] - a.fract[2] + z) * c.a;
            shortest = std::min(shortest, std::sqrt(dx * dx + dy * dy + dz * dz));
          }
    }
  EXPECT_NEAR(shortest, 3.56679 * std::sqrt(3.0) / 4, 1e-6);
}

// A coordinate written '?' (unknown) or '.' (inapplicable): that site is left out with one warning naming
// it and its line; the file is refused only when no site is left.
TEST_F(SiteCif, UnknownCoordinatesLeaveTheSiteOut) {
  std::string t = replace(nacl(), "Cl1 Cl1- 4 b 0.5 0.5 0.5 1. 0 d",
                          "Cl1 Cl1- 4 b 0.5 0.5 0.5 1. 0 d\nH9 H 4 b 0.5 ? 0.5 1. 0 d");
  for (const char* v : {"?", "."}) {
    SCOPED_TRACE(v);
    std::string text = replace(t, "0.5 ? 0.5", std::string("0.5 ") + v + " 0.5");
    std::string p = write("q.cif", text);
    sgv::Structure s = sgv::load_structure(p);
    EXPECT_EQ(s.number, 225);
    ASSERT_EQ(s.sites.size(), 2u);
    EXPECT_EQ(s.atoms.size(), 8u);
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_EQ(s.warnings[0], p + ":" + std::to_string(line_of(text, "H9 H")) +
                                 ": atom 'H9': _atom_site_fract_y is '" + v +
                                 "' (no value); the site is left out");
  }
  std::string none =
      replace(replace(nacl(), "4 a 0. 0. 0.", "4 a ? 0. 0."), "4 b 0.5 0.5 0.5", "4 b . 0.5 0.5");
  std::string p = write("none.cif", none);
  try {
    sgv::load_structure(p);
    ADD_FAILURE() << "no error without any position";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              p + ":" + std::to_string(line_of(none, "Na1 Na1+")) +
                  ": atom 'Na1': _atom_site_fract_x is '?' (no value); the site is left "
                  "out; no site of data_1000041 has a position");
  }
}

// A magnetic CIF (magCIF, as MAGNDATA writes it): the spatial group from the operations without their time
// reversal, the moments carried to every atom (m' = theta det(W) W m, an axial vector). Hand-made: C 2'/m'
// 1 1 with an anti-centring, i.e. the operations 1, -1', 2x, mx' times (0,0,0) and (1/2,1/2,0)'; Mn on
// (x,0,0) with its moment along a (the only direction 2x leaves alone).
TEST_F(SiteCif, MagneticCifSpatialStructureAndMoments) {
  for (const char* spelling : {"dot", "underscore"}) {
    SCOPED_TRACE(spelling);
    const bool dot = std::string(spelling) == "dot";
    std::string ops_tag =
        dot ? "_space_group_symop_magn_operation.xyz" : "_space_group_symop.magn_operation_xyz";
    std::string cen_tag =
        dot ? "_space_group_symop_magn_centering.xyz" : "_space_group_symop.magn_centering_xyz";
    std::string mom = dot ? "_atom_site_moment.crystalaxis_" : "_atom_site_moment_crystalaxis_";
    std::string text =
        "data_mag\n_cell_length_a 4\n_cell_length_b 5\n_cell_length_c 6\n_cell_angle_alpha 90\n"
        "_cell_angle_beta 90\n_cell_angle_gamma 90\n"
        "loop_\n" +
        ops_tag +
        "\nx,y,z,+1\n-x,-y,-z,-1\nx,-y,-z,+1\n-x,y,z,-1\n"
        "loop_\n" +
        cen_tag +
        "\nx,y,z,+1\nx+1/2,y+1/2,z,-1\n"
        "loop_\n_atom_site_label\n_atom_site_type_symbol\n_atom_site_fract_x\n"
        "_atom_site_fract_y\n_atom_site_fract_z\nMn1 Mn 0.1 0 0\nO1 O 0 0.5 0.5\n"
        "loop_\n" +
        std::string(dot ? "_atom_site_moment.label" : "_atom_site_moment_label") + "\n" + mom + "x\n" + mom +
        "y\n" + mom + "z\nMn1 1.5 0 0\n";
    std::string p = write("mag.mcif", text);
    sgv::Structure s = sgv::load_structure(p);
    // C 2/m 1 1 (12, unique axis a)
    EXPECT_EQ(s.number, 12);
    EXPECT_EQ(spg_get_spacegroup_type(s.hall_number).number, 12);
    EXPECT_EQ(s.ops.size(), 8u);  // 4 point operations x 2 centrings
    ASSERT_EQ(s.time_reversal.size(), s.ops.size());
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_EQ(s.warnings[0], p + ":" + std::to_string(line_of(text, "loop_\n" + ops_tag)) +
                                 ": magnetic data read (8 operations with time reversal, 1 moments), moments "
                                 "drawn in the layer 'moments'");
    ASSERT_TRUE(s.sites[0].has_moment);
    EXPECT_FALSE(s.sites[1].has_moment);
    // Mn at (0.1, 0, 0) and its images, m' = theta det(W) W m by hand
    int seen = 0;
    for (const auto& a : s.atoms) {
      if (a.element != "Mn") continue;
      ++seen;
      double x = a.fract[0], y = a.fract[1];
      const double mx = 1.5, mz = 0;
      if (std::abs(x - 0.1) < 1e-9 && std::abs(y) < 1e-9) {  // identity
        EXPECT_NEAR(a.moment[0], mx, 1e-12);
        EXPECT_NEAR(a.moment[2], mz, 1e-12);
      } else if (std::abs(x - 0.9) < 1e-9 && std::abs(y) < 1e-9) {
        // -1' (theta -1, det -1, W = -I) and mx' (W = diag(-1, 1, 1)) both give m' = -m
        EXPECT_NEAR(a.moment[0], -mx, 1e-12);
        EXPECT_NEAR(a.moment[2], -mz, 1e-12);
      } else if (std::abs(x - 0.6) < 1e-9 && std::abs(y - 0.5) < 1e-9) {
        // (x+1/2, y+1/2, z)': m' = -m
        EXPECT_NEAR(a.moment[0], -mx, 1e-12);
        EXPECT_NEAR(a.moment[2], -mz, 1e-12);
      } else if (std::abs(x - 0.4) < 1e-9 && std::abs(y - 0.5) < 1e-9) {
        // -1' then the anti-centring: m' = m
        EXPECT_NEAR(a.moment[0], mx, 1e-12);
        EXPECT_NEAR(a.moment[2], mz, 1e-12);
      } else {
        ADD_FAILURE() << "Mn at " << x << " " << y;
      }
      EXPECT_NEAR(a.moment[1], 0, 1e-12);
    }
    EXPECT_EQ(seen, 4);
    nlohmann::json j = sgv::structure_json(s);
    int with_moment = 0;
    for (const auto& a : j["atoms"])
      if (a.contains("moment")) {
        ++with_moment;
        EXPECT_EQ(a["element"], "Mn");
        EXPECT_EQ(a["moment"].size(), 3u);
      }
    EXPECT_EQ(with_moment, 4);
  }
}

}  // namespace

namespace {

// spglib's type of the expanded cell, from the atoms alone (one type per element).
int spglib_number(const sgv::Structure& s) {
  double lattice[3][3];
  for (int j = 0; j < 3; ++j) {
    sgv::ga::Vec3 e{};
    e[j] = 1;
    sgv::ga::Vec3 c = sgv::cartesian(s.cell, e);
    for (int i = 0; i < 3; ++i) lattice[i][j] = c[i];
  }
  std::vector<std::array<double, 3>> pos;
  std::vector<int> types;
  for (const auto& a : s.atoms) {
    pos.push_back({a.fract[0], a.fract[1], a.fract[2]});
    types.push_back(a.z);
  }
  SpglibDataset* ds = spg_get_dataset(lattice, reinterpret_cast<double(*)[3]>(pos.data()), types.data(),
                                      static_cast<int>(pos.size()), 1e-3);
  int n = ds ? ds->spacegroup_number : 0;
  if (ds) spg_free_dataset(ds);
  return n;
}

using SettingCif = sgv_test::CifDir;

// Settings outside the 530, given by their operation loop, with a cell larger than the listed one (AMCSD
// keeps the cell of a related structure): "C -1" (P -1 in a C-centred cell), "F 1" (P 1 with F centring).
// The type is identified through a standard setting, the file's own operations and cell are kept.
TEST_F(SettingCif, CentredCellsOutsideTheListedSettings) {
  const std::string head =
      "data_c\n_cell_length_a 5.1\n_cell_length_b 8.9\n_cell_length_c 9.3\n_cell_angle_alpha 91\n"
      "_cell_angle_beta 100\n_cell_angle_gamma 89.7\nloop_\n_space_group_symop_operation_xyz\n";
  const std::string atoms =
      "loop_\n_atom_site_label\n_atom_site_type_symbol\n_atom_site_fract_x\n_atom_site_fract_y\n"
      "_atom_site_fract_z\nSi1 Si 0.11 0.23 0.37\nO1 O 0.61 0.07 0.82\n";
  struct Case {
    const char* name;
    const char* ops;
    int number;
    size_t ops_count, atoms;
  };
  for (const Case& c : {Case{"C -1", "x,y,z\n-x,-y,-z\nx+1/2,y+1/2,z\n-x+1/2,-y+1/2,-z\n", 2, 4, 8},
                        Case{"F 1", "x,y,z\nx,y+1/2,z+1/2\nx+1/2,y,z+1/2\nx+1/2,y+1/2,z\n", 1, 4, 8}}) {
    SCOPED_TRACE(c.name);
    sgv::Structure s = sgv::load_structure(write("c.cif", head + c.ops + atoms));
    EXPECT_EQ(s.number, c.number);
    EXPECT_EQ(spg_get_spacegroup_type(s.hall_number).number, c.number);
    EXPECT_FALSE(s.transform.linear_is_identity());  // related to the listed setting by a basis change
    EXPECT_EQ(s.ops.size(), c.ops_count);            // the file's own operations
    EXPECT_EQ(s.group.operations.size(), c.ops_count);
    EXPECT_EQ(s.atoms.size(), c.atoms);  // every site in general position: 4 images each
    EXPECT_EQ(spglib_number(s), c.number);
    EXPECT_DOUBLE_EQ(s.cell.a, 5.1);  // the file's cell
  }
  // AMCSD's Bi2O3 in "C -4 2 b" (PyXtal's copy, tests/data/cifs-wild): type 117 (P -4 b 2), 16 operations
  // in the file's C cell, twice the listed cell
  sgv::Structure bi = sgv::load_structure(std::string(SGV_TEST_DATA) + "/cifs-wild/pyxtal/C-42b.cif");
  EXPECT_EQ(bi.number, 117);
  EXPECT_EQ(bi.ops.size(), 16u);
  EXPECT_EQ(bi.group.operations.size(), 16u);
  EXPECT_EQ(spglib_number(bi), 117);
  EXPECT_DOUBLE_EQ(bi.cell.a, 10.93);
}

}  // namespace
