// Bad CIFs, generated in a temporary directory: a one-line reason naming the file (and the line where known).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

extern "C" {
#include <spglib.h>
}

#include "cif_text.hpp"
#include "sgv/structure/structure.hpp"

namespace fs = std::filesystem;

namespace {

using sgv_test::line_of;
using sgv_test::replace;
using sgv_test::shared_cif;

class BadCif : public sgv_test::CifDir {
 protected:
  // Loads and expects an exception of type E whose one-line message contains `part` (and the file's path).
  template <class E>
  void expect_error(const std::string& path, const std::string& part) {
    try {
      sgv::load_structure(path);
      ADD_FAILURE() << path << ": no error, expected '" << part << "'";
    } catch (const E& e) {
      std::string m = e.what();
      EXPECT_NE(m.find(path), std::string::npos) << m;
      EXPECT_NE(m.find(part), std::string::npos) << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    } catch (const std::exception& e) {
      ADD_FAILURE() << path << ": wrong exception type: " << e.what();
    }
  }
};

const std::string kNaCl = "NaCl_halite_COD1000041.cif";

TEST_F(BadCif, EmptyFile) {
  expect_error<std::invalid_argument>(write("empty.cif", ""), "no data block");
}

TEST_F(BadCif, RandomBytes) {
  std::mt19937 rng(42);
  std::string bytes(4096, '\0');
  for (char& c : bytes) c = static_cast<char>(rng() & 0xff);
  expect_error<std::runtime_error>(write("random.cif", bytes), "random.cif");
  // printable junk without NUL bytes goes through the CIF parser
  std::string junk;
  for (int i = 0; i < 2000; ++i) junk += static_cast<char>(33 + rng() % 90);
  expect_error<std::runtime_error>(write("junk.cif", junk), "junk.cif");
}

TEST_F(BadCif, TruncatedFiles) {
  std::string t = shared_cif(kNaCl);
  // cut inside the operation loop
  expect_error<std::invalid_argument>(write("cut-ops.cif", t.substr(0, t.find("-x,-y,z"))), "no atoms");
  // operations missing from the loop: the listed ones no longer form a group
  auto from = t.find("-x,-y,z\n"), to = t.find("y,1/2+z,1/2-x\n");
  std::string holes = t.substr(0, from) + t.substr(to);
  int line = line_of(t, "loop_\n_symmetry_equiv_pos_as_xyz");
  expect_error<std::invalid_argument>(
      write("holes.cif", holes),
      ":" + std::to_string(line) + ": the symmetry operations do not form a group");
  // cut right after "loop_" before the atom sites
  expect_error<std::runtime_error>(write("cut-atoms.cif", t.substr(0, t.find("_atom_site_label"))),
                                   "parse error");
  // cut inside a quoted string
  expect_error<std::runtime_error>(write("cut-quote.cif", t.substr(0, t.find("'F m -3 m'") + 4)),
                                   "cut-quote.cif");
  // cut after a few bytes
  expect_error<std::invalid_argument>(write("cut-head.cif", t.substr(0, 200)), "cut-head.cif");
}

TEST_F(BadCif, NoCell) {
  std::string t = replace(shared_cif(kNaCl), "_cell_length_a                   5.62", "");
  expect_error<std::invalid_argument>(write("nocell.cif", t), "no cell: _cell_length_a");
}

TEST_F(BadCif, NoAtoms) {
  std::string t = shared_cif(kNaCl);
  t = t.substr(0, t.find("loop_\n_atom_site_label"));
  expect_error<std::invalid_argument>(write("noatoms.cif", t), "no atoms");
}

TEST_F(BadCif, NonPositiveAndNonNumericCell) {
  std::string t = shared_cif(kNaCl);
  const std::string a = "_cell_length_a                   5.62";
  int line = line_of(t, a);
  expect_error<std::invalid_argument>(write("neg.cif", replace(t, a, "_cell_length_a -5.62")),
                                      ":" + std::to_string(line) + ": _cell_length_a -5.62 is not positive");
  expect_error<std::invalid_argument>(write("zero.cif", replace(t, a, "_cell_length_a 0")),
                                      "is not positive");
  expect_error<std::invalid_argument>(write("text.cif", replace(t, a, "_cell_length_a abc")),
                                      ":" + std::to_string(line) + ": _cell_length_a 'abc' is not a number");
  expect_error<std::invalid_argument>(write("nan.cif", replace(t, a, "_cell_length_a NaN")),
                                      "'NaN' is not a number");
  expect_error<std::invalid_argument>(
      write("angle.cif", replace(t, "_cell_angle_beta                 90", "_cell_angle_beta 200")),
      "not an angle");
  expect_error<std::invalid_argument>(
      write("flat.cif",
            replace(replace(replace(t, "_cell_angle_alpha                90", "_cell_angle_alpha 120"),
                            "_cell_angle_beta                 90", "_cell_angle_beta 120"),
                    "_cell_angle_gamma                90", "_cell_angle_gamma 120")),
      "give no cell");
}

TEST_F(BadCif, UnknownElementAndNaNCoordinate) {
  std::string t = shared_cif(kNaCl);
  const std::string row = "Cl1 Cl1- 4 b 0.5 0.5 0.5 1. 0 d";
  int line = line_of(t, row);
  expect_error<std::invalid_argument>(
      write("xx.cif", replace(replace(t, row, "Xx1 Xx1- 4 b 0.5 0.5 0.5 1. 0 d"), "Na1 Na1+", "Na1 Na1+")),
      ":" + std::to_string(line) + ": atom 'Xx1': unknown element 'Xx1-'");
  expect_error<std::invalid_argument>(
      write("nanx.cif", replace(t, row, "Cl1 Cl1- 4 b nan 0.5 0.5 1. 0 d")),
      ":" + std::to_string(line) + ": _atom_site_fract_x of Cl1 'nan' is not a number");
  expect_error<std::invalid_argument>(write("occ.cif", replace(t, row, "Cl1 Cl1- 4 b 0.5 0.5 0.5 1.5 0 d")),
                                      "occupancy 1.5");
  // '?' as a coordinate leaves the site out with a warning (SiteCif.UnknownCoordinatesLeaveTheSiteOut); with
  // no site left the file is refused
  expect_error<std::invalid_argument>(
      write("q.cif",
            replace(replace(t, row, "Cl1 Cl1- 4 b 0.5 ? 0.5 1. 0 d"), "4 a 0. 0. 0.", "4 a 0. . 0.")),
      "_atom_site_fract_y is '.' (no value); the site is left out; no site of data_1000041 has a position");
}

TEST_F(BadCif, BadOperation) {
  std::string t = shared_cif(kNaCl);
  int line = line_of(t, "-x,-y,z\n");
  expect_error<std::invalid_argument>(write("op.cif", replace(t, "-x,-y,z\n", "-x,-q,z\n")),
                                      ":" + std::to_string(line) + ": bad symmetry operation '-x,-q,z'");
}

TEST_F(BadCif, UnreadablePaths) {
  expect_error<std::runtime_error>(dir + "/does-not-exist.cif", "cannot open");
  expect_error<std::runtime_error>(dir, "is a directory");
  if (geteuid() != 0) {  // root reads everything; the two cases above still run
    std::string p = write("locked.cif", shared_cif(kNaCl));
    fs::permissions(p, fs::perms::none);
    expect_error<std::runtime_error>(p, "cannot open");
  }
}

TEST_F(BadCif, UnknownBlock) {
  try {
    sgv::load_structure(write("nacl.cif", shared_cif(kNaCl)), "nope");
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no data block 'nope' (the file has: 1000041)"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(sgv::load_structure(write("nacl2.cif", shared_cif(kNaCl)), "data_1000041").atoms.size(), 8u);
}

// A second block without atoms first, then two structures: the default is the first block with atoms.
TEST_F(BadCif, SeveralBlocks) {
  std::string text = "data_global\n_journal_year 2001\n" + shared_cif("diamond_COD9008564.cif") +
                     replace(shared_cif(kNaCl), "data_1000041", "data_salt");
  std::string p = write("multi.cif", text);
  sgv::Structure d = sgv::load_structure(p);
  EXPECT_EQ(d.block, "9008564");
  EXPECT_EQ(d.number, 227);
  sgv::Structure s = sgv::load_structure(p, "salt");
  EXPECT_EQ(s.number, 225);
  EXPECT_EQ(s.atoms.size(), 8u);
}

// A name that contradicts the operation loop: the loop wins, with one warning naming the line.
TEST_F(BadCif, NameContradictsLoop) {
  std::string t = shared_cif("barite_COD1000037.cif");
  const std::string hm = "_symmetry_space_group_name_H-M   'P n m a'";
  int line = line_of(t, hm);
  std::string p = write("contra.cif", replace(t, hm, "_symmetry_space_group_name_H-M 'P 21 21 21'"));
  sgv::Structure s = sgv::load_structure(p);
  EXPECT_EQ(s.number, 62);
  EXPECT_EQ(s.atoms.size(), 24u);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find(p + ":" + std::to_string(line) +
                               ": H-M symbol 'P 21 21 21' contradicts the operation loop"),
            std::string::npos)
      << s.warnings[0];
  // a Hall symbol of another origin choice contradicts too (the Hall symbol names the setting)
  std::string d = replace(shared_cif("diamond_COD9008564.cif"), "_symmetry_space_group_name_H-M   'F d 3 m'",
                          "_symmetry_space_group_name_Hall '-F 4vw 2vw 3'");
  sgv::Structure c = sgv::load_structure(write("contra2.cif", d));
  EXPECT_STREQ(spg_get_spacegroup_type(c.hall_number).choice, "1");  // the loop: origin choice 1
  ASSERT_EQ(c.warnings.size(), 1u);
  EXPECT_NE(c.warnings[0].find("Hall symbol '-F 4vw 2vw 3' contradicts"), std::string::npos) << c.warnings[0];
}

}  // namespace

namespace {

// A cubic group in a cell that misses cubic by a little more than CIF precision (0.2% in b): read, with one
// warning and the versors built in the symmetrised cell; by 5% in b: the cell and the operations contradict
// each other.
TEST_F(BadCif, CellWithoutTheSymmetry) {
  std::string t = replace(shared_cif(kNaCl), "_cell_length_b                   5.62", "_cell_length_b 5.633");
  sgv::Structure s = sgv::load_structure(write("nearly.cif", t));
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("does not have the symmetry of"), std::string::npos) << s.warnings[0];
  EXPECT_NE(s.warnings[0].find("symmetrised cell"), std::string::npos) << s.warnings[0];
  std::string far = replace(shared_cif(kNaCl), "_cell_length_b                   5.62", "_cell_length_b 5.9");
  expect_error<std::invalid_argument>(write("tetragonal.cif", far), "contradict each other");
}

}  // namespace

namespace {

using sgv_test::without_op_loop;

// Name only, old symbol without origin choice: both origins are expanded and the one without impossibly
// short contacts is taken, with a warning. COD 9008564 is written in origin choice 1 (C at 0,0,0, 8a);
// read in origin choice 2 that is 16c with C-C a sqrt(2)/4 = 1.26 A, far below the 1.52 A of two C radii
// (Cordero); the bond a sqrt(3)/4 = 1.544 A (a = 3.56679 A) is right. With ":1" there is nothing to choose.
TEST_F(BadCif, NameWithoutOriginChoice) {
  std::string t = without_op_loop(shared_cif("diamond_COD9008564.cif"), "_symmetry_equiv_pos_as_xyz");
  sgv::Structure s = sgv::load_structure(write("noloop.cif", t));
  EXPECT_STREQ(spg_get_spacegroup_type(s.hall_number).choice, "1");
  EXPECT_EQ(s.symmetry_from, "H-M symbol");
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("origin choice 1 taken: its shortest contact is C-C 1.544 A (origin choice 2: "
                               "C-C 1.261 A)"),
            std::string::npos)
      << s.warnings[0];
  EXPECT_EQ(s.atoms.size(), 8u);  // 8a
  sgv::Structure one = sgv::load_structure(write("noloop1.cif", replace(t, "'F d 3 m'", "'F d -3 m :1'")));
  EXPECT_STREQ(spg_get_spacegroup_type(one.hall_number).choice, "1");
  EXPECT_TRUE(one.warnings.empty());
  EXPECT_EQ(one.atoms.size(), 8u);  // 8a
}

// Name only, rhombohedral type: the axes follow the cell. Corundum in its rhombohedral cell (a = 5.128 A,
// alpha = 55.28 deg): 2 Al2O3, 4 Al (4c) + 6 O (6e).
TEST_F(BadCif, RhombohedralAxesFromTheCell) {
  std::string t = shared_cif("corundum_COD9000779.cif");
  sgv::Structure hex = sgv::load_structure(write("hex.cif", t));
  EXPECT_STREQ(spg_get_spacegroup_type(hex.hall_number).choice, "H");
  t = sgv_test::corundum_rhombohedral();
  sgv::Structure rho = sgv::load_structure(write("rho.cif", t));
  EXPECT_STREQ(spg_get_spacegroup_type(rho.hall_number).choice, "R");
  EXPECT_TRUE(rho.warnings.empty()) << rho.warnings.front();
  EXPECT_EQ(rho.atoms.size(), 10u);
}

}  // namespace

namespace {

// A loop without the centring translations (the 48 operations of F m -3 m with zero translation): the name's
// lattice letter adds them, with one warning; rock salt keeps its 8 atoms.
TEST_F(BadCif, LoopWithoutCentring) {
  std::string t = shared_cif(kNaCl);
  auto a = t.find("_symmetry_equiv_pos_as_xyz\n") + 27, b = t.find("loop_", a);
  std::istringstream ops(t.substr(a, b - a));
  std::string kept;
  int n = 0;
  for (std::string l; std::getline(ops, l);)
    if (l.find('/') == std::string::npos) {
      kept += l + "\n";
      ++n;
    }
  ASSERT_EQ(n, 48);
  sgv::Structure s = sgv::load_structure(write("nocentring.cif", t.substr(0, a) + kept + t.substr(b)));
  EXPECT_EQ(s.number, 225);
  EXPECT_EQ(s.ops.size(), 192u);
  EXPECT_EQ(s.atoms.size(), 8u);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("lacks the centring translations of '-F 4 2 3'"), std::string::npos)
      << s.warnings[0];
}

}  // namespace
