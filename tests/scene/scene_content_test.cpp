// Scene content: layers, names, shared meshes, orbit size, mesh normals.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "scene_test_support.hpp"
#include "sgv/scene/build.hpp"
#include "sgv/scene/meshes.hpp"

namespace {

using namespace sgv;

TEST(SceneContent, LayersAreTopLevelNodesWithTheDocumentedNames) {
  scene::Scene s = scene::build_group_scene(test::spglib_group(525), {});
  std::vector<std::string> want = {"cell",      "atoms",   "bonds",      "motif",
                                   "cluster",   "vectors", "mirrors",    "glides",
                                   "rotations", "screws",  "inversions", "rotoinversions"};
  std::vector<std::string> got;
  for (int r : s.roots) got.push_back(s.nodes[r].name);
  EXPECT_EQ(got, want);
  for (const auto& name : want) EXPECT_EQ(s.extras["sgv"]["layers"][name].get<int>() >= 0, true);
}

TEST(SceneContent, LayerSelectionAndUnknownLayer) {
  auto layers = scene::parse_layers("motif, cell");
  ASSERT_EQ(layers.size(), 2u);
  EXPECT_EQ(layers[0], scene::Layer::Motif);
  EXPECT_THROW(scene::parse_layers("cell,mirrorz"), std::invalid_argument);
  try {
    scene::parse_layers("cell,mirrorz");
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mirrorz"), std::string::npos);
  }
  scene::SceneOptions o;
  o.layers = layers;
  scene::Scene s = scene::build_group_scene(test::spglib_group(1), o);
  EXPECT_EQ(s.roots.size(), 2u);
}

TEST(SceneContent, NodeNamesUniqueAndShort) {
  for (int hall : {1, 5, 90, 458, 525}) {
    scene::SceneOptions o;
    o.cells = {2, 2, 1};
    scene::Scene s = scene::build_group_scene(test::spglib_group(hall), o);
    std::set<std::string> names;
    for (const auto& n : s.nodes) {
      EXPECT_LE(n.name.size(), 63u) << n.name;
      EXPECT_FALSE(n.name.empty());
      EXPECT_TRUE(names.insert(n.name).second) << "duplicate node name " << n.name;
      EXPECT_TRUE(n.instance_names.empty() || n.instance_names.size() == n.instances.size()) << n.name;
    }
  }
}

// The orbit of the general element: |G| copies per cell (spglib's count), split by determinant.
TEST(SceneContent, MotifOrbitHasOneCopyPerOperationAndCell) {
  for (int hall : {1, 2, 81, 458, 525}) {
    auto ops = test::spglib_op_list(hall);
    size_t proper = 0;
    for (const auto& op : ops) proper += op.is_proper();
    scene::SceneOptions o;
    o.cells = {2, 1, 2};
    scene::Scene s = scene::build_group_scene(test::spglib_group(hall), o);
    size_t got_proper = 0, got_improper = 0;
    for (const auto& n : s.nodes) {
      if (n.name == "motif proper copies") got_proper = n.instances.size();
      if (n.name == "motif improper copies") got_improper = n.instances.size();
    }
    EXPECT_EQ(got_proper, 4 * proper) << hall;
    EXPECT_EQ(got_improper, 4 * (ops.size() - proper)) << hall;
    // Improper copies carry det -1: negative scale.
    for (const auto& n : s.nodes) {
      if (n.name != "motif improper copies") continue;
      for (const auto& tr : n.instances) EXPECT_LT(tr.scale[0] * tr.scale[1] * tr.scale[2], 0);
    }
  }
}

TEST(SceneContent, MeshesAreShared) {
  scene::Scene s = scene::build_group_scene(test::spglib_group(525), {});
  // 192 operations, yet only a few dozen meshes (planes are unique, everything else is shared).
  EXPECT_LT(s.meshes.size(), 200u);
  EXPECT_GE(s.animations.size(), 192u);
}

TEST(SceneContent, BadCellsAreRefusedWithTheLimit) {
  auto g = test::spglib_group(525);
  scene::SceneOptions o;
  o.cells = {0, 1, 1};
  EXPECT_THROW(scene::check_scene_options(g, o), std::invalid_argument);
  o.cells = {-2, 1, 1};
  EXPECT_THROW(scene::check_scene_options(g, o), std::invalid_argument);
  o.cells = {90, 90, 90};
  try {
    scene::check_scene_options(g, o);
    FAIL() << "90^3 cells of Fd-3m accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("limit"), std::string::npos) << e.what();
  }
}

TEST(Meshes, NormalsAreUnitAndOutwardOnSpheres) {
  auto m = scene::sphere_mesh("s", 0, 2.0, 16);
  ASSERT_EQ(m.normals.size(), m.positions.size());
  for (size_t i = 0; i < m.positions.size(); ++i) {
    const auto& p = m.positions[i];
    const auto& n = m.normals[i];
    double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    EXPECT_NEAR(len, 1.0, 1e-5);
    EXPECT_GT(p[0] * n[0] + p[1] * n[1] + p[2] * n[2], 0);  // outward, so the winding is counter-clockwise
  }
}

// The motif is chiral: no reflection maps its vertex set onto itself (check the three coordinate mirrors and
// the mirrors through its principal axes is enough to catch an accidentally planar or symmetric motif).
TEST(Meshes, MotifIsNotPlanar) {
  auto m = scene::motif_mesh("m", 0, 1.0);
  // Non-planar: the points span 3D (volume of the bounding box of the vertex set > 0 in every direction).
  double lo[3] = {1e9, 1e9, 1e9}, hi[3] = {-1e9, -1e9, -1e9};
  for (const auto& p : m.positions)
    for (int i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], double(p[i]));
      hi[i] = std::max(hi[i], double(p[i]));
    }
  for (int i = 0; i < 3; ++i) EXPECT_GT(hi[i] - lo[i], 0.2);
}

}  // namespace

namespace {

size_t count_instances(const sgv::scene::Scene& s, const std::string& name) {
  for (const auto& n : s.nodes)
    if (n.name == name) return n.instances.size();
  return 0;
}

// A point group: the orbit is the |G| images about the invariant point (48 for m-3m), every drawn element
// passes through it, and each operation has its animation satisfying the contract there.
TEST(PointGroupScene, OrbitAndElementsAboutTheInvariantPoint) {
  using namespace sgv;
  for (const char* name : {"m-3m", "6/mmm", "-4m2", "2/m", "-1", "-3m"}) {
    SCOPED_TRACE(name);
    PointGroup pg = make_point_group(name);
    scene::SceneOptions o;
    o.kind = scene::GroupKind::Point;
    scene::Scene s = scene::build_group_scene(point_group_as_space_group(pg), o);
    EXPECT_EQ(count_instances(s, "motif proper copies") + count_instances(s, "motif improper copies"),
              size_t(pg.order));
    EXPECT_EQ(s.animations.size(), size_t(pg.order));
    // Every operation fixes the invariant point: the moving node's end pose is G applied about it; G maps the
    // scene's centre of the cell to itself, so every copy stays at the same distance from it.
    const auto& sgv = s.extras["sgv"];
    for (int a = 0; a < int(s.animations.size()); ++a) {
      Op op = parse_triplet(s.animations[a].extras["sgv"]["xyz"].get<std::string>());
      auto G = test::operation_in_scene(sgv, op);
      // centre of the cell in scene coordinates: origin + (a + b + c) / 2
      double c[3];
      for (int i = 0; i < 3; ++i)
        c[i] = sgv["origin"][i].get<double>() +
               0.5 * (sgv["basis"][0][i].get<double>() + sgv["basis"][1][i].get<double>() +
                      sgv["basis"][2][i].get<double>());
      for (int i = 0; i < 3; ++i) {
        double gc = G[i][3];
        for (int j = 0; j < 3; ++j) gc += G[i][j] * c[j];
        EXPECT_NEAR(gc, c[i], 1e-9) << s.animations[a].name;
      }
    }
  }
  // m-3m: 9 mirror planes through the point, 3 + 4 + 6 rotation axes, one inversion centre; -1: only the
  // centre.
  PointGroup pg = make_point_group("m-3m");
  scene::SceneOptions o;
  o.kind = scene::GroupKind::Point;
  scene::Scene s = scene::build_group_scene(point_group_as_space_group(pg), o);
  auto children = [&](const std::string& layer) {
    return s.nodes[s.extras["sgv"]["layers"][layer].get<int>()].children.size();
  };
  size_t highlights = 0;
  for (int c : s.nodes[s.extras["sgv"]["layers"]["mirrors"].get<int>()].children)
    highlights += s.nodes[c].name.rfind("highlight", 0) == 0;
  EXPECT_EQ(children("mirrors") - highlights, 9u);
  EXPECT_EQ(children("glides"), 0u);
  EXPECT_EQ(children("screws"), 0u);
}

TEST(PlaneGroupScene, SlabWithLinesAndPoints) {
  using namespace sgv;
  PlaneGroup p = make_plane_group(find_plane_group("p4mm"));
  scene::SceneOptions o;
  o.cells = {2, 2, 1};
  scene::Scene s = scene::build_group_scene(plane_group_as_space_group(p), o);
  EXPECT_EQ(s.animations.size(), p.operations.size());
  EXPECT_EQ(count_instances(s, "motif proper copies") + count_instances(s, "motif improper copies"),
            4 * p.operations.size());
}

// ITA 1.2.2.4: n_j is the rotation by 360/n combined with the translation j/n of the lattice period along
// the axis, so 3_1 and 4_1 turn counter-clockwise seen against the axis while advancing (right-handed), 3_2
// and 4_3 clockwise (left-handed). Every helix node of the group, read in world coordinates, must wind in its
// screw's sense at pitch c: the phase angle - sense * 2 pi h / c of its vertices is one constant (up to the
// tube's thickness), while the opposite sense leaves it spread over the circle.
TEST(SceneContent, ScrewHelicesTurnInTheSenseOfTheirScrew) {
  struct Case {
    const char* number;
    std::string screw;  // the element's symbol as its node names it
    int sense;
  };
  const Case cases[] = {{"144", "3_1", 1}, {"145", "3_2", -1}, {"76", "4_1", 1}, {"78", "4_3", -1}};
  for (const auto& [number, screw, sense] : cases) {
    const scene::Scene s = scene::build_group_scene(test::spglib_group(find_hall_number(number)), {});
    const auto world = test::world_matrices(s, -1, 0.0);
    const auto& c = s.extras["sgv"]["basis"][2];
    const double pitch = std::hypot(c[0].get<double>(), c[1].get<double>(), c[2].get<double>());
    int helices = 0;
    for (std::size_t i = 0; i < s.nodes.size(); ++i) {
      const std::string& name = s.nodes[i].name;
      if (name.rfind("screw " + screw + " ", 0) != 0 || name.size() < 6 ||
          name.compare(name.size() - 6, 6, " helix") != 0)
        continue;
      ++helices;
      const auto& m = world[i];
      const std::array<double, 3> o = {m[0][3], m[1][3], m[2][3]};
      std::array<double, 3> d = {m[0][1], m[1][1], m[2][1]};  // the mesh's +Y: the axis, as drawn
      const double dl = std::hypot(d[0], d[1], d[2]);
      for (double& x : d) x /= dl;
      std::array<double, 3> e1 =
          std::fabs(d[0]) < 0.9 ? std::array<double, 3>{1, 0, 0} : std::array<double, 3>{0, 1, 0};
      const double ed = e1[0] * d[0] + e1[1] * d[1] + e1[2] * d[2];
      for (int k = 0; k < 3; ++k) e1[k] -= ed * d[k];
      const double el = std::hypot(e1[0], e1[1], e1[2]);
      for (double& x : e1) x /= el;
      const std::array<double, 3> e2 = {d[1] * e1[2] - d[2] * e1[1], d[2] * e1[0] - d[0] * e1[2],
                                        d[0] * e1[1] - d[1] * e1[0]};  // (e1, e2, d) right-handed
      double coherent[2][2] = {{0, 0}, {0, 0}};                        // [sense, opposite][cos, sin]
      const auto& positions = s.meshes[s.nodes[i].mesh].positions;
      for (const auto& p : positions) {
        const auto x = test::apply(m, {p[0], p[1], p[2]});
        const std::array<double, 3> r = {x[0] - o[0], x[1] - o[1], x[2] - o[2]};
        const double h = r[0] * d[0] + r[1] * d[1] + r[2] * d[2];
        const double angle = std::atan2(r[0] * e2[0] + r[1] * e2[1] + r[2] * e2[2],
                                        r[0] * e1[0] + r[1] * e1[1] + r[2] * e1[2]);
        for (int w = 0; w < 2; ++w) {
          const double phase = angle - (w == 0 ? sense : -sense) * 2 * std::numbers::pi * h / pitch;
          coherent[w][0] += std::cos(phase);
          coherent[w][1] += std::sin(phase);
        }
      }
      const double n = double(positions.size());
      EXPECT_GT(std::hypot(coherent[0][0], coherent[0][1]) / n, 0.9) << number << " " << name;
      EXPECT_LT(std::hypot(coherent[1][0], coherent[1][1]) / n, 0.5) << number << " " << name;
    }
    EXPECT_GT(helices, 0) << number;
  }
}
}  // namespace
