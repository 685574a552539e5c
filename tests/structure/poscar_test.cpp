// POSCAR input (sgv/structure/poscar.hpp): real files from pymatgen's test suite with the space groups their
// structures are known to have, the Standata monolayers written as POSCARs against the same cells as CIFs,
// the format's variants (scale as volume, three scales, Cartesian, Selective dynamics, VASP 4 names at the
// line ends, left-handed lattices) and the one-line refusals.
#include "sgv/structure/poscar.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sgv/ga/linalg.hpp"
#include "sgv/structure/layer.hpp"

namespace sgv {
namespace {

const std::string kPoscar = std::string(SGV_TEST_DATA) + "/poscar/";
const std::string kLayers = std::string(SGV_TEST_DATA) + "/layers/";

// The space groups of the structures the files hold, as their names and pymatgen's tests say (SOURCES.md):
// heterosite FePO4 Pnma, hcp P6_3/mmc, fcc Fm-3m (a supercell), bcc Im-3m, rock salt MnO Fm-3m.
TEST(Poscar, SpglibFindsTheKnownSpaceGroups) {
  struct Case {
    const char* file;
    int number;
    std::size_t atoms;
  };
  for (const Case& c : {Case{"pymatgen/POSCAR", 62, 24}, Case{"pymatgen/POSCAR_hcp", 194, 2},
                        Case{"pymatgen/POSCAR_fcc", 225, 8}, Case{"pymatgen/POSCAR_bcc", 229, 2},
                        Case{"pymatgen/POSCAR_MnO", 225, 2}}) {
    const Structure s = load_poscar(kPoscar + c.file);
    EXPECT_EQ(s.number, 1) << c.file;  // the file itself has no symmetry
    EXPECT_EQ(s.atoms.size(), c.atoms) << c.file;
    EXPECT_EQ(find_space_group(s).number, c.number) << c.file;
  }
}

// pymatgen's POSCAR is VASP 4 with the elements at the line ends and the volume as its scale factor:
// pymatgen's test reads it as Fe4P4O16, and the cell's volume must be the one written.
TEST(Poscar, Vasp4NamesAtTheLineEndsAndVolumeScale) {
  const Structure s = load_poscar(kPoscar + "pymatgen/POSCAR");
  EXPECT_EQ(hill_formula(s, 1), "Fe4 O16 P4");
  EXPECT_EQ(s.atoms[0].element, "Fe");
  EXPECT_EQ(s.atoms[4].element, "P");
  EXPECT_EQ(s.atoms[8].element, "O");
  const ga::Mat3 B = cell_basis(s.cell);
  EXPECT_NEAR(ga::det(B), 300.65685512, 1e-6);
  const double f = std::cbrt(300.65685512 / (10.41176687 * 6.06717188 * 4.75948954));
  EXPECT_NEAR(s.cell.a, 10.41176687 * f, 1e-8);
  EXPECT_NEAR(s.cell.c, 4.75948954 * f, 1e-8);
  EXPECT_NEAR(s.atoms[0].fract[0], 0.21872822, 1e-12);  // Direct coordinates kept as written
}

// The Standata monolayers as POSCARs (standata/to_poscar.py) and as CIFs (layers/standata/to_cif.py): the
// same cell, the same atoms, the same layer group, and the group the 2DMatPedia entry names.
TEST(Poscar, MonolayersMatchTheirCifs) {
  struct Case {
    const char* stem;
    int layer;
    int space_group;
  };
  for (const Case& c :
       {Case{"graphene-2dm-3993", 80, 191}, Case{"MoS2-2dm-3150", 78, 187}, Case{"hBN-2dm-4991", 78, 187}}) {
    const Structure p = load_poscar(kPoscar + "standata/" + c.stem + ".poscar");
    const Structure cif = load_structure(kLayers + "standata/" + c.stem + ".cif");
    EXPECT_NEAR(p.cell.a, cif.cell.a, 1e-6) << c.stem;
    EXPECT_NEAR(p.cell.b, cif.cell.b, 1e-6) << c.stem;
    EXPECT_NEAR(p.cell.c, cif.cell.c, 1e-6) << c.stem;
    EXPECT_NEAR(p.cell.gamma, cif.cell.gamma, 1e-6) << c.stem;
    EXPECT_NEAR(p.cell.alpha, 90, 1e-9) << c.stem;
    ASSERT_EQ(p.atoms.size(), cif.atoms.size()) << c.stem;
    for (std::size_t i = 0; i < p.atoms.size(); ++i) {
      EXPECT_EQ(p.atoms[i].element, cif.atoms[i].element) << c.stem;
      EXPECT_EQ(p.atoms[i].label, cif.atoms[i].label) << c.stem;
      EXPECT_LT(fract_distance(p.atoms[i].fract, cif.atoms[i].fract), 1e-6) << c.stem << " " << i;
    }
    EXPECT_EQ(find_space_group(p).number, c.space_group) << c.stem;
    const LayerIdentification lp = identify_layer_group(p), lc = identify_layer_group(cif);
    EXPECT_EQ(lp.number, c.layer) << c.stem;
    EXPECT_EQ(lc.number, c.layer) << c.stem;
    EXPECT_EQ(lp.hm, lc.hm) << c.stem;
    EXPECT_EQ(lp.space_group_number, c.space_group) << c.stem;
  }
}

double cartesian_distance(const Structure& s, int i, int j) {
  ga::Vec3 d{};
  for (int k = 0; k < 3; ++k) {
    d[k] = s.atoms[i].fract[k] - s.atoms[j].fract[k];
    d[k] -= std::round(d[k]);
  }
  return ga::norm(cartesian(s.cell, d));
}

// One structure (NaCl's conventional cell, a = 5.64, two of its atoms) written four ways: Direct, Cartesian
// with a scale, three scales, and a left-handed lattice: the same cell lengths and Na-Cl distance a/2.
TEST(Poscar, VariantsOfTheFormatGiveOneStructure) {
  const std::string direct = "NaCl\n1.0\n5.64 0 0\n0 5.64 0\n0 0 5.64\nNa Cl\n1 1\nDirect\n0 0 0\n0.5 0 0\n";
  const std::string cartesian =
      "NaCl\n2.82\n2 0 0\n0 2 0\n0 0 2\nNa Cl\n1 1\nSelective dynamics\nCartesian\n0 0 0 T T T\n1 0 0 F F "
      "F\n";
  const std::string three = "NaCl\n2.82 5.64 1.41\n2 0 0\n0 1 0\n0 0 4\nNa Cl\n1 1\nd\n0 0 0\n0.5 0 0\n";
  const std::string left =
      "NaCl\n1.0\n5.64 0 0\n0 5.64 0\n0 0 -5.64\nNa Cl\n1 1\nDirect\n0 0 0\n0.5 0 0.25\n";
  for (const std::string& text : {direct, cartesian, three, left}) {
    const Structure s = read_poscar(text, "x");
    EXPECT_NEAR(s.cell.a, 5.64, 1e-12) << text;
    EXPECT_NEAR(s.cell.b, 5.64, 1e-12) << text;
    EXPECT_NEAR(s.cell.c, 5.64, 1e-12) << text;
    EXPECT_NEAR(s.cell.alpha, 90, 1e-9) << text;
    ASSERT_EQ(s.atoms.size(), 2u) << text;
    EXPECT_EQ(s.atoms[0].element, "Na");
    EXPECT_EQ(s.atoms[1].element, "Cl");
    EXPECT_NEAR(ga::det(cell_basis(s.cell)), 5.64 * 5.64 * 5.64, 1e-9);
    const double d = cartesian_distance(s, 0, 1);
    EXPECT_NEAR(d, text == left ? std::hypot(2.82, 1.41) : 2.82, 1e-9) << text;
  }
  const Structure l = read_poscar(left, "x");
  ASSERT_EQ(l.warnings.size(), 1u);
  EXPECT_NE(l.warnings[0].find("left-handed"), std::string::npos);
  EXPECT_NEAR(l.atoms[1].fract[2], 0.75, 1e-12);  // z -> -z, wrapped
  // VASP 6 writes POTCAR names ("Na_pv", "Cl/hash") on the names line
  EXPECT_EQ(read_poscar("x\n1\n5 0 0\n0 5 0\n0 0 5\nNa_pv Cl/1a2b\n1 1\nDirect\n0 0 0\n0.5 0.5 0.5\n", "x")
                .atoms[0]
                .element,
            "Na");
}

TEST(Poscar, BadInputIsOneLineNamingTheLine) {
  const std::string head = "x\n1.0\n4 0 0\n0 4 0\n0 0 4\n";
  struct Case {
    std::string text, where, why;
  };
  for (const Case& c : {
           Case{head + "Si\n\nDirect\n0 0 0\n", "f:7:", "no atom counts"},
           Case{head + "Si\nDirect\n0 0 0\n", "f:7:", "counts"},
           Case{head + "Si\n2\nDirect\n0 0 0\n", "f:7:", "2 atoms counted but only 1"},
           Case{head + "Si\n1\nDirect\n0 zero 0\n", "f:9:", "'zero' is not a number"},
           Case{head + "Si\n1\nDirect\n0 0\n", "f:9:", "3 numbers expected"},
           Case{head + "Si O\n1\nDirect\n0 0 0\n", "f:7:", "2 element names"},
           Case{head + "Xx\n1\nDirect\n0 0 0\n", "f:6:", "'Xx' is not an element"},
           Case{head + "1\nDirect\n0 0 0\n", "f:6:", "no element names"},
           Case{head + "Si\n1\nPolar\n0 0 0\n", "f:8:", "expected Direct or Cartesian"},
           Case{"x\nscale\n4 0 0\n0 4 0\n0 0 4\nSi\n1\nDirect\n0 0 0\n", "f:2:", "not a number"},
           Case{"x\n1.0\n4 0 0\n8 0 0\n0 0 4\nSi\n1\nDirect\n0 0 0\n", "f:3:", "volume 0"},
           Case{"x\n1.0\n4 0 0\n", "f:", "the file ends before line 4"},
           Case{"", "f:", "the file ends before line 2"},
       }) {
    try {
      read_poscar(c.text, "f");
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const std::invalid_argument& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
      EXPECT_EQ(m.rfind(c.where, 0), 0u) << m;
      EXPECT_NE(m.find(c.why), std::string::npos) << m;
    }
  }
}

// Every real file cut after each line, with each line dropped, and with each word replaced by "x": a
// structure (atoms wrapped into [0, 1)) or one line std::invalid_argument, nothing else.
TEST(Poscar, MutatedFilesAreReadOrRefusedInOneLine) {
  int refused = 0, read = 0;
  for (const char* f : {"pymatgen/POSCAR", "pymatgen/POSCAR_MnO", "standata/MoS2-2dm-3150.poscar",
                        "standata/graphene-2dm-3993.poscar", "standata/hBN-2dm-4991.poscar"}) {
    std::ifstream in(kPoscar + f);
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    ASSERT_GT(lines.size(), 8u) << f;
    std::vector<std::string> texts;
    for (std::size_t k = 0; k < lines.size(); ++k) {
      std::string cut, dropped;
      for (std::size_t i = 0; i < lines.size(); ++i) {
        if (i < k) cut += lines[i] + "\n";
        if (i != k) dropped += lines[i] + "\n";
      }
      texts.push_back(cut);
      texts.push_back(dropped);
      std::istringstream ws(lines[k]);
      std::vector<std::string> w;
      for (std::string t; ws >> t;) w.push_back(t);
      for (std::size_t j = 0; j < w.size(); ++j) {
        std::string text;
        for (std::size_t i = 0; i < lines.size(); ++i) {
          if (i != k) {
            text += lines[i] + "\n";
            continue;
          }
          for (std::size_t m = 0; m < w.size(); ++m) text += (m == j ? std::string("x") : w[m]) + " ";
          text += "\n";
        }
        texts.push_back(text);
      }
    }
    for (const std::string& t : texts) {
      try {
        const Structure s = read_poscar(t, "m");
        for (const Atom& a : s.atoms)
          for (double x : a.fract) EXPECT_TRUE(x >= 0 && x < 1) << t;
        ++read;
      } catch (const std::invalid_argument& e) {
        EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
        ++refused;
      }
    }
  }
  EXPECT_GT(refused, 100);
  EXPECT_GT(read, 10);  // a dropped or mangled trailing line, a comment word, the T/F flags
}

TEST(Poscar, FileNames) {
  for (const char* yes : {"POSCAR", "CONTCAR", "dir/POSCAR", "POSCAR_MoS2", "MoS2.POSCAR", "CONTCAR.relax",
                          "poscar", "Si.vasp", "graphene.poscar", "run-3/CONTCAR-2"})
    EXPECT_TRUE(is_poscar_name(yes)) << yes;
  for (const char* no : {"Si.cif", "POSCAR.cif", "POSCARS", "myposcar.txt", "graphene-2dm-3993.json", "vasp"})
    EXPECT_FALSE(is_poscar_name(no)) << no;
}

}  // namespace
}  // namespace sgv
