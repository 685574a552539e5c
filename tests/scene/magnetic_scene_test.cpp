// The scene of a magnetic group (its family group, docs/magnetic.md): animations and element nodes of primed
// operations say so (`primed`, primed ITA and Seitz symbols, primed element symbols), as spglib's magnetic
// database signs them; a grey group says so once; scenes of other groups carry none of it.
#include <gtest/gtest.h>
#include <spglib.h>

#include <cmath>
#include <map>
#include <set>
#include <string>

#include "sgv/scene/build.hpp"
#include "sgv/scene/diagram.hpp"

namespace {

using namespace sgv;

// spglib's time reversal per wrapped op: -1 only if the op occurs with time reversal alone.
std::map<Op, std::set<int>> spglib_signs(int uni) {
  static int rot[384][3][3];
  static double tr[384][3];
  static int trev[384];
  const int n = spg_get_magnetic_symmetry_from_database(rot, tr, trev, uni, 0);
  std::map<Op, std::set<int>> s;
  for (int i = 0; i < n; ++i) {
    Op o;
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) o.rot[a][b] = rot[i][a][b];
      o.tran[a] = static_cast<int>(std::lround(tr[i][a] * kDen));
    }
    s[o.wrapped()].insert(trev[i] ? -1 : 1);
  }
  return s;
}

scene::Scene magnetic_scene(int uni) {
  const MagneticSpaceGroup g = make_magnetic_space_group(uni);
  scene::SceneOptions o;
  o.kind = GroupKind::Magnetic;
  o.magnetic = scene::magnetic_marks(g);
  return scene::build_group_scene(magnetic_as_space_group(g), o);
}

TEST(MagneticScene, PrimedOperationsAndElementsAsSpglibSignsThem) {
  for (int uni : {2, 3, 546, 548, 1442, 1651}) {
    SCOPED_TRACE("UNI " + std::to_string(uni));
    const std::map<Op, std::set<int>> signs = spglib_signs(uni);
    const scene::Scene s = magnetic_scene(uni);
    const SpglibMagneticSpacegroupType t = spg_get_magnetic_spacegroup_type(uni);
    const nlohmann::json& m = s.extras.at("sgv").at("magnetic");
    EXPECT_EQ(m.at("uni_number"), uni);
    EXPECT_EQ(m.at("bns_number"), t.bns_number);
    EXPECT_EQ(m.at("og_number"), t.og_number);
    EXPECT_EQ(m.at("type"), t.type);
    EXPECT_EQ(m.at("grey"), t.type == 2);
    EXPECT_EQ(m.contains("note"), t.type == 2);
    EXPECT_EQ(s.extras.at("sgv").at("kind"), "magnetic space group");
    ASSERT_EQ(s.animations.size(), signs.size());  // each family operation once
    int primed_animations = 0;
    for (const auto& a : s.animations) {
      const nlohmann::json& x = a.extras.at("sgv");
      const Op op = parse_triplet(x.at("xyz").get<std::string>()).wrapped();
      const bool want = signs.at(op) == std::set<int>{-1};
      EXPECT_EQ(x.at("primed").get<bool>(), want) << a.name;
      EXPECT_EQ(x.at("seitz").get<std::string>().back() == '\'', want) << a.name;
      EXPECT_EQ(x.at("ita").get<std::string>().find('\'') != std::string::npos, want) << a.name;
      primed_animations += want;
    }
    EXPECT_EQ(primed_animations > 0, t.type == 3 || t.type == 4);
    int primed_elements = 0, elements = 0;
    for (const auto& n : s.nodes) {
      if (!n.extras.contains("sgv") || !n.extras["sgv"].contains("primed")) continue;
      ++elements;
      const bool primed = n.extras["sgv"]["primed"];
      EXPECT_EQ(n.extras["sgv"]["symbol"].get<std::string>().back() == '\'', primed) << n.name;
      primed_elements += primed;
    }
    EXPECT_EQ(primed_elements > 0, (t.type == 3 || t.type == 4) && uni != 3);  // P_S1: no element at all
    // primed elements are drawn in their own materials, listed in the legend
    int primed_legend = 0;
    for (const auto& l : s.extras.at("sgv").at("legend"))
      if (l.at("material").get<std::string>().ends_with(" primed")) {
        ++primed_legend;
        EXPECT_NE(l.at("meaning").get<std::string>().find("time reversal"), std::string::npos);
      }
    int primed_materials = 0;
    for (const auto& mat : s.materials) primed_materials += mat.name.ends_with(" primed");
    EXPECT_EQ(primed_legend, primed_materials);
    EXPECT_EQ(primed_materials > 0, primed_elements > 0);
    if (uni != 2 && uni != 3) {
      EXPECT_GT(elements, primed_elements);
    }
  }
}

TEST(MagneticScene, OtherScenesCarryNoTimeReversal) {
  const scene::Scene s = scene::build_group_scene(make_space_group(standard_hall_number(62)), {});
  EXPECT_FALSE(s.extras.at("sgv").contains("magnetic"));
  for (const auto& a : s.animations) EXPECT_FALSE(a.extras.at("sgv").contains("primed"));
  for (const auto& mat : s.materials) EXPECT_FALSE(mat.name.ends_with(" primed")) << mat.name;
  for (const auto& n : s.nodes)
    if (n.extras.contains("sgv")) {
      EXPECT_FALSE(n.extras["sgv"].contains("primed")) << n.name;
    }
}

// The SVG diagram's symmetry elements: an element is primed (data-sgv-primed, a primed symbol) exactly when
// spglib gives its first operation only with time reversal (the operation found through its ITA symbol).
TEST(MagneticScene, DiagramElementsPrimedAsSpglibSignsThem) {
  for (int uni : {546, 548, 1442}) {
    SCOPED_TRACE("UNI " + std::to_string(uni));
    const std::map<Op, std::set<int>> signs = spglib_signs(uni);
    const MagneticSpaceGroup g = make_magnetic_space_group(uni);
    std::map<std::string, Op> op_of_ita;  // the family group's operations by unprimed ITA symbol
    for (const auto& a : magnetic_scene(uni).animations) {
      std::string ita = a.extras.at("sgv").at("ita");
      std::erase(ita, '\'');
      op_of_ita[ita] = parse_triplet(a.extras.at("sgv").at("xyz").get<std::string>()).wrapped();
    }
    scene::DiagramInput in = scene::diagram_input(magnetic_as_space_group(g));
    in.primed = scene::magnetic_marks(g).primed;
    int primed = 0, items = 0;
    for (const auto& panel : scene::build_diagram(in).panels)
      for (const auto& it : panel.items) {
        std::map<std::string, std::string> d(it.data.begin(), it.data.end());
        if (!d.count("ops")) continue;
        const std::string first = d["ops"].substr(0, d["ops"].find(" | "));
        if (!op_of_ita.count(first)) continue;  // an element of a neighbouring cell ("m x,3/4,z")
        const bool want = signs.at(op_of_ita[first]) == std::set<int>{-1};
        EXPECT_EQ(d.count("primed") > 0, want) << first;
        EXPECT_EQ(d["symbol"].back() == '\'', want) << first;
        primed += want;
        ++items;
      }
    EXPECT_GT(primed, 0);
    EXPECT_GT(items, primed);
  }
}

}  // namespace
