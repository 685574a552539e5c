// Magnetic CIFs written by hand: the spellings of the operation, centring and moment loops; the magnetic
// group identified (checked against spglib's magnetic database); bad input refused or warned in one line.
#include <gtest/gtest.h>

#include <string>

extern "C" {
#include <spglib.h>
}

#include "cif_text.hpp"
#include "sgv/structure/structure.hpp"

namespace {

using sgv_test::line_of;

// A magnetic CIF in a 4 x 5 x 6 A cell: the operation loop as given, Mn on a general position and its moment.
std::string mcif(const std::string& ops_tag, const std::string& ops, const std::string& moment_prefix,
                 const std::string& moments, const std::string& extra = "") {
  return "data_m\n_cell_length_a 4\n_cell_length_b 5\n_cell_length_c 6\n_cell_angle_alpha 90\n"
         "_cell_angle_beta 90\n_cell_angle_gamma 90\n" +
         extra + "loop_\n" + ops_tag + "\n" + ops +
         "loop_\n_atom_site_label\n_atom_site_type_symbol\n_atom_site_fract_x\n_atom_site_fract_y\n"
         "_atom_site_fract_z\nMn1 Mn 0.1 0.2 0.3\n"
         "loop_\n" +
         moment_prefix + "label\n" + moment_prefix + "crystalaxis_x\n" + moment_prefix + "crystalaxis_y\n" +
         moment_prefix + "crystalaxis_z\n" + moments;
}

sgv::Structure read(const std::string& text) {
  return sgv::read_structure(text, "m.mcif");
}

// P 2/m' (BNS 10.45 in spglib's numbering, type III): 1, 2, -1', m'.
const char* kP2mPrimed = "x,y,z,+1\n-x,y,-z,+1\n-x,-y,-z,-1\nx,-y,z,-1\n";

TEST(McifInput, SpellingsOfOperationsAndMoments) {
  for (const char* ops_tag :
       {"_space_group_symop_magn_operation.xyz", "_space_group_symop.magn_operation_xyz",
        "_space_group_symop_magn_operation_xyz"})
    for (const char* prefix : {"_atom_site_moment.", "_atom_site_moment_"}) {
      SCOPED_TRACE(std::string(ops_tag) + " " + prefix);
      const sgv::Structure s = read(mcif(ops_tag, kP2mPrimed, prefix, "Mn1 1 2 3\n"));
      ASSERT_TRUE(s.is_magnetic());
      EXPECT_EQ(s.atoms.size(), 4u);
      ASSERT_TRUE(s.sites[0].has_moment);
      EXPECT_EQ(s.sites[0].moment[1], 2);
      ASSERT_NE(s.magnetic.uni_number, 0);
      // spglib's database: the identified type has the file's operations' signs (time reversal of 2 and m)
      const SpglibMagneticSpacegroupType t = spg_get_magnetic_spacegroup_type(s.magnetic.uni_number);
      EXPECT_EQ(s.magnetic.bns_number, t.bns_number);
      EXPECT_EQ(s.magnetic.type, 3);
      EXPECT_EQ(t.type, 3);
      EXPECT_EQ(t.number, 10);  // the family group P 2/m
    }
}

TEST(McifInput, MomentOfAMissingSiteIsWarnedInOneLine) {
  const std::string text = mcif("_space_group_symop_magn_operation.xyz", kP2mPrimed, "_atom_site_moment.",
                                "Mn1 1 0 0\nFe9 0 0 1\n");
  const sgv::Structure s = read(text);
  bool found = false;
  for (const std::string& w : s.warnings)
    if (w.find("a moment for 'Fe9', which is not in the atom-site loop; ignored") != std::string::npos) {
      found = true;
      EXPECT_EQ(w.find('\n'), std::string::npos);
      EXPECT_EQ(w.rfind("m.mcif:" + std::to_string(line_of(text, "Fe9 0 0 1")) + ": ", 0), 0u) << w;
    }
  EXPECT_TRUE(found);
}

TEST(McifInput, TimeReversalOtherThanPlusMinusOneIsRefused) {
  for (const char* bad : {"x,y,z,+1\n-x,y,-z,+2\n", "x,y,z,+1\n-x,y,-z\n", "x,y,z,+1\n-x,y,-z,0\n"}) {
    SCOPED_TRACE(bad);
    try {
      read(mcif("_space_group_symop_magn_operation.xyz", bad, "_atom_site_moment.", "Mn1 1 0 0\n"));
      ADD_FAILURE() << "read";
    } catch (const std::invalid_argument& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("does not end in the time reversal ,+1 or ,-1"), std::string::npos) << m;
      EXPECT_EQ(m.find('\n'), std::string::npos);
    }
  }
}

TEST(McifInput, SignsThatDoNotMultiplyAreRefused) {
  // 2 and m unprimed but -1 = 2 m primed
  try {
    read(mcif("_space_group_symop_magn_operation.xyz", "x,y,z,+1\n-x,y,-z,+1\n-x,-y,-z,-1\nx,-y,z,+1\n",
              "_atom_site_moment.", "Mn1 1 0 0\n"));
    ADD_FAILURE() << "read";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("the time reversals do not multiply as the operations do"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos);
  }
}

TEST(McifInput, DeclaredBnsNumberThatContradictsTheOperationsIsWarned) {
  const sgv::Structure s =
      read(mcif("_space_group_symop_magn_operation.xyz", kP2mPrimed, "_atom_site_moment.", "Mn1 1 0 0\n",
                "_space_group_magn.number_BNS 10.42\n"));
  EXPECT_EQ(s.magnetic.declared_bns_number, "10.42");
  bool found = false;
  for (const std::string& w : s.warnings)
    found = found || w.find("BNS number 10.42 contradicts the operations (BNS " + s.magnetic.bns_number) !=
                         std::string::npos;
  EXPECT_TRUE(found);
}

TEST(McifInput, GreyGroupAndAntiTranslation) {
  // P 2/m 1' (type II): every operation with and without time reversal
  const sgv::Structure grey = read(
      mcif("_space_group_symop_magn_operation.xyz",
           "x,y,z,+1\n-x,y,-z,+1\n-x,-y,-z,+1\nx,-y,z,+1\nx,y,z,-1\n-x,y,-z,-1\n-x,-y,-z,-1\nx,-y,z,-1\n",
           "_atom_site_moment.", "Mn1 0 0 0\n"));
  ASSERT_NE(grey.magnetic.uni_number, 0);
  EXPECT_EQ(grey.magnetic.type, 2);
  EXPECT_EQ(spg_get_magnetic_spacegroup_type(grey.magnetic.uni_number).type, 2);
  EXPECT_EQ(spg_get_magnetic_spacegroup_type(grey.magnetic.uni_number).number, 10);
  // P_a 2/m (type IV): the anti-translation (1/2, 0, 0)' as a centring
  const std::string ops = "x,y,z,+1\n-x,y,-z,+1\n-x,-y,-z,+1\nx,-y,z,+1\n";
  std::string text = mcif("_space_group_symop_magn_operation.xyz", ops, "_atom_site_moment.", "Mn1 1 0 0\n");
  text = sgv_test::replace(text, "loop_\n_atom_site_label",
                           "loop_\n_space_group_symop_magn_centering.xyz\nx,y,z,+1\nx+1/2,y,z,-1\n"
                           "loop_\n_atom_site_label");
  const sgv::Structure black_white = read(text);
  ASSERT_NE(black_white.magnetic.uni_number, 0);
  const SpglibMagneticSpacegroupType t = spg_get_magnetic_spacegroup_type(black_white.magnetic.uni_number);
  EXPECT_EQ(black_white.magnetic.type, 4);
  EXPECT_EQ(t.type, 4);
  EXPECT_EQ(t.number, 10);  // the unprimed subgroup P 2/m
  EXPECT_EQ(black_white.atoms.size(), 8u);
}

}  // namespace
