// The `wyckoff` layer and its collapse animations against ITA's Wyckoff table as spglib ships it
// (tests/data/wyckoff/Wyckoff.csv, read by the test's own parser) and spglib's operations: for every setting,
// one animation per special position, whose copies end on that position's orbit evaluated from the table's
// coordinate strings, meet |G| / multiplicity at each of its points, and each move along the image of one
// straight path under one operation of the group.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "../symmetry/wyckoff_table_support.hpp"
#include "scene_test_support.hpp"
#include "sgv/scene/build.hpp"
#include "structure_cifs.hpp"

namespace {

using namespace sgv;
using sgv::test::M4;
using V3 = std::array<double, 3>;

struct Frame {
  double B[3][3], Bi[3][3], o[3];
};
Frame frame_of(const nlohmann::json& sgv) {
  Frame f;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) f.B[i][j] = sgv["basis"][j][i].get<double>();
  for (int i = 0; i < 3; ++i) f.o[i] = sgv["origin"][i].get<double>();
  ga::Mat3 b{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) b[i][j] = f.B[i][j];
  ga::Mat3 bi = ga::inverse(b);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) f.Bi[i][j] = bi[i][j];
  return f;
}
V3 fract(const Frame& f, const M4& w) {
  V3 x{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) x[i] += f.Bi[i][j] * (w[j][3] - f.o[j]);
  return x;
}
IMat3 rotation(const Frame& f, const M4& w) {  // W = B^-1 L B, rounded (checked to be integral)
  IMat3 W{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double v = 0;
      for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l) v += f.Bi[i][k] * w[k][l] * f.B[l][j];
      W[i][j] = int(std::lround(v));
      EXPECT_NEAR(v, W[i][j], 1e-9);
    }
  return W;
}
// Cartesian length of the fractional difference a - b less its nearest lattice vector (searched around the
// componentwise rounding: in oblique cells that rounding alone is not the nearest).
double lattice_distance(const Frame& f, const V3& a, const V3& b) {
  double best = 1e300;
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j)
      for (int k = -1; k <= 1; ++k) {
        const int n[3] = {i, j, k};
        V3 d{};
        for (int c = 0; c < 3; ++c) d[c] = (a[c] - b[c]) - std::round(a[c] - b[c]) - n[c];
        double s = 0;
        for (int r = 0; r < 3; ++r) {
          double c = 0;
          for (int q = 0; q < 3; ++q) c += f.B[r][q] * d[q];
          s += c * c;
        }
        best = std::min(best, std::sqrt(s));
      }
  return best;
}
V3 eval_map(const Op& m, const V3& u) {
  V3 x{};
  for (int i = 0; i < 3; ++i) {
    x[i] = double(m.tran[i]) / kDen;
    for (int j = 0; j < 3; ++j) x[i] += m.rot[i][j] * u[j];
  }
  return x;
}

// The table's orbit of a position through the point e: its coordinate strings (times the centring) at the
// parameters x, y, z that put one of them on e modulo the lattice. Empty if none does.
std::vector<V3> table_orbit_through(const Frame& f, const test::TablePosition& tp,
                                    const std::vector<Op>& centring, const V3& e) {
  std::vector<Op> maps;
  for (const Op& c : centring)
    for (const std::string& s : tp.coordinates) maps.push_back(c * test::parse_map(s));
  for (const Op& m : maps) {
    // the parameters used by m: least squares on W u = e - w - n over small lattice shifts n
    for (int n0 = -1; n0 <= 1; ++n0)
      for (int n1 = -1; n1 <= 1; ++n1)
        for (int n2 = -1; n2 <= 1; ++n2) {
          V3 rhs{};
          const int n[3] = {n0, n1, n2};
          for (int i = 0; i < 3; ++i) rhs[i] = e[i] - double(m.tran[i]) / kDen - n[i];
          std::vector<int> used;
          for (int j = 0; j < 3; ++j)
            if (m.rot[0][j] || m.rot[1][j] || m.rot[2][j]) used.push_back(j);
          V3 u{};
          if (!used.empty()) {
            ga::Mat3 A = ga::identity3();  // normal equations on the used columns (identity elsewhere)
            V3 b{};
            for (int j : used) {
              for (int k : used) {
                A[j][k] = 0;
                for (int i = 0; i < 3; ++i) A[j][k] += m.rot[i][j] * m.rot[i][k];
              }
              for (int i = 0; i < 3; ++i) b[j] += m.rot[i][j] * rhs[i];
            }
            u = ga::mul(ga::inverse(A), b);
          }
          if (lattice_distance(f, eval_map(m, u), e) > 1e-6) continue;
          std::vector<V3> orbit;
          for (const Op& k : maps) orbit.push_back(eval_map(k, u));
          return orbit;
        }
  }
  return {};
}

struct Collapse {
  std::vector<V3> start, end;
  std::vector<IMat3> rot;
};

// Every special position of the table has one animation; its copies end on the table's orbit, meet in groups
// of |G| / multiplicity, start on the general orbit, and move each by the image of one path under one
// operation of the group (spglib's), straight and at constant speed.
void check_wyckoff(const SpaceGroup& g, const std::vector<test::TablePosition>& table,
                   std::array<int, 3> cells, int* collapses = nullptr) {
  const int hall = g.setting.hall_number;
  SCOPED_TRACE("hall " + std::to_string(hall));
  scene::SceneOptions o;
  o.layers = {scene::Layer::Wyckoff};
  o.cells = cells;
  scene::Scene s = scene::build_group_scene(g, o);
  const auto& sgv = s.extras.at("sgv");
  const Frame f = frame_of(sgv);
  const auto ops = test::spglib_op_list(hall);
  std::vector<Op> centring;
  for (const Op& op : ops)
    if (op.rot == Op::identity().rot) centring.push_back(op);
  std::map<std::string, const test::TablePosition*> special;  // "4a" -> row; the general position first
  for (std::size_t i = 1; i < table.size(); ++i)
    special[std::to_string(table[i].multiplicity) + table[i].letter] = &table[i];
  std::set<std::string> seen;
  EXPECT_EQ(sgv.at("wyckoff").size(), special.size());
  for (int a = 0; a < int(s.animations.size()); ++a) {
    const auto& anim = s.animations[a];
    const auto& x = anim.extras.at("sgv");
    if (!x.contains("kind")) continue;  // the operations' animations (scene contract tests)
    ASSERT_EQ(x.at("kind"), "wyckoff");
    const std::string key =
        std::to_string(x.at("multiplicity").get<int>()) + x.at("letter").get<std::string>();
    EXPECT_EQ(anim.name, "wyckoff " + key);
    ASSERT_TRUE(special.count(key)) << anim.name;
    EXPECT_TRUE(seen.insert(key).second) << anim.name;
    const test::TablePosition& tp = *special[key];
    const int mult = tp.multiplicity;  // the table lists the (0,0,0)+ block; the multiplicity counts all
    EXPECT_EQ(x.at("multiplicity").get<int>(), mult);
    float end_t = 0;
    for (const auto& c : anim.channels) end_t = std::max(end_t, c.times.back());
    auto w0 = test::world_matrices(s, a, 0.0), wh = test::world_matrices(s, a, end_t / 2),
         w1 = test::world_matrices(s, a, end_t);
    Collapse c;
    for (int node : x.at("moving_nodes")) {
      c.start.push_back(fract(f, w0[node]));
      c.end.push_back(fract(f, w1[node]));
      c.rot.push_back(rotation(f, w1[node]));
      EXPECT_EQ(rotation(f, w0[node]), c.rot.back());
      // straight at constant speed: the midpoint halfway
      const V3 mid = fract(f, wh[node]);
      V3 want{};
      for (int i = 0; i < 3; ++i) want[i] = 0.5 * (c.start.back()[i] + c.end.back()[i]);
      EXPECT_LT(lattice_distance(f, mid, want), 1e-9);
    }
    ASSERT_EQ(c.end.size(), ops.size());
    // The copies meet: distinct end points (to 1e-6 A, exactly: not modulo the lattice) and their counts.
    std::vector<std::pair<V3, int>> points;
    for (const V3& e : c.end) {
      bool found = false;
      for (auto& [q, count] : points) {
        double d = 0;
        for (int i = 0; i < 3; ++i) d = std::max(d, std::fabs(e[i] - q[i]));
        if (d < 1e-7) {
          EXPECT_LT(lattice_distance(f, e, q), 1e-6);
          ++count, found = true;
          break;
        }
      }
      if (!found) points.push_back({e, 1});
    }
    ASSERT_EQ(int(points.size()), mult) << anim.name;
    for (const auto& [q, count] : points) EXPECT_EQ(count, int(ops.size()) / mult) << anim.name;
    // ... on the table's orbit: the table's coordinates through one end point give exactly the end points.
    std::vector<V3> orbit = table_orbit_through(f, tp, centring, points.front().first);
    ASSERT_EQ(orbit.size(), std::size_t(mult))
        << anim.name << ": the end point is on no coordinate of " << key;
    for (const V3& t : orbit) {
      bool hit = false;
      for (const auto& [q, count] : points) hit = hit || lattice_distance(f, t, q) < 1e-6;
      EXPECT_TRUE(hit) << anim.name;
    }
    // Copy k = one operation (W, w) of spglib's applied to the identity copy's path: start and end both.
    std::size_t id = 0;
    while (id < c.rot.size() && !(c.rot[id] == Op::identity().rot)) ++id;
    ASSERT_LT(id, c.rot.size());
    std::set<Op> used;
    for (std::size_t k = 0; k < c.rot.size(); ++k) {
      bool matched = false;
      for (const Op& op : ops) {
        if (!(op.rot == c.rot[k])) continue;
        if (lattice_distance(f, eval_map(op, c.start[id]), c.start[k]) < 1e-7 &&
            lattice_distance(f, eval_map(op, c.end[id]), c.end[k]) < 1e-7) {
          matched = used.insert(op).second;
          break;
        }
      }
      EXPECT_TRUE(matched) << anim.name << " copy " << k;
    }
    // The path goes to the nearest point of the position: for a point position no point of the table's orbit
    // (at its lattice translation nearest to the general point) is closer.
    double d = lattice_distance(f, c.start[id], c.end[id]);
    EXPECT_GT(d, 0);
    if (x.at("dimension").get<int>() == 0) {
      for (const V3& q : orbit) EXPECT_LE(d, lattice_distance(f, c.start[id], q) + 1e-9) << anim.name;
    }
  }
  EXPECT_EQ(seen.size(), special.size());
  if (collapses) *collapses += int(seen.size());
}

TEST(WyckoffScene, AllSettingsCollapseOntoTheTablesOrbits) {
  auto table = test::read_table();
  ASSERT_EQ(table.size(), 530u);
  int collapses = 0;
  for (int hall = 1; hall <= 530; ++hall)
    check_wyckoff(make_space_group(hall), table.at(hall), {1, 1, 1}, &collapses);
  EXPECT_EQ(collapses, 3467 - 530);  // every position of the table but the general ones
}

TEST(WyckoffScene, GenericCellAndBlockOfCells) {
  auto table = test::read_table();
  for (int hall : {2, 57, 81, 108, 142, 400, 458, 488, 517, 525})
    check_wyckoff(test::spglib_group(hall), table.at(hall), {2, 1, 2});
}

// Off by default: the default layers draw no Wyckoff position and animate only the operations; with the
// layer, the operations' animations are the same ones in the same order, then one per special position.
TEST(WyckoffScene, OffByDefaultAndOperationsUnchanged) {
  const SpaceGroup g = make_space_group(525);  // Fd-3m origin choice 1: 8a at 0,0,0 and 3/4,1/4,3/4
  scene::Scene plain = scene::build_group_scene(g, {});
  EXPECT_FALSE(plain.extras["sgv"].contains("wyckoff"));
  EXPECT_FALSE(plain.extras["sgv"]["layers"].contains("wyckoff"));
  scene::SceneOptions o;
  o.layers = scene::parse_layers("+wyckoff");
  EXPECT_EQ(o.layers.size(), scene::all_layers().size());
  scene::Scene with = scene::build_group_scene(g, o);
  ASSERT_EQ(with.animations.size(), plain.animations.size() + 8);  // 227: a..h special, i general
  for (std::size_t k = 0; k < plain.animations.size(); ++k) {
    EXPECT_EQ(with.animations[k].name, plain.animations[k].name);
    EXPECT_EQ(with.animations[k].extras["sgv"]["xyz"], plain.animations[k].extras["sgv"]["xyz"]);
  }
  EXPECT_EQ(with.extras["sgv"]["operations"], plain.extras["sgv"]["operations"]);
  const auto& w = with.extras["sgv"]["wyckoff"];
  ASSERT_EQ(w.size(), 8u);
  EXPECT_EQ(w[0]["letter"], "a");
  EXPECT_EQ(w[0]["multiplicity"], 8);
  EXPECT_EQ(w[0]["site_symmetry"], "-43m");
  EXPECT_EQ(w[0]["animation"], "wyckoff 8a");
  const scene::Node& node = with.nodes[w[0]["node"].get<int>()];
  EXPECT_EQ(node.name, "wyckoff 8a");
  EXPECT_EQ(node.extras["sgv"]["site_symmetry"], "-43m");
  // 8a of Fd-3m origin choice 2 in one cell: the diamond positions on or in the cell, boundary repeats
  // included (8 corners, 6 face centres, 4 inside = 18).
  std::size_t spheres = 0;
  for (int child : node.children)
    if (with.nodes[child].name == "wyckoff 8a points") spheres = with.nodes[child].instances.size();
  EXPECT_EQ(spheres, 18u);
  // Legend: one entry per letter drawn, the plane letters faint.
  std::set<std::string> legend;
  for (const auto& e : with.extras["sgv"]["legend"]) legend.insert(e["material"].get<std::string>());
  for (const char* l : {"a", "b", "c", "d", "e", "f", "g", "h"})
    EXPECT_TRUE(legend.count(std::string("wyckoff ") + l));
  EXPECT_FALSE(legend.count("wyckoff i"));
}

// Loci: points, lines and planes clipped to the box. Pmmm (Hall 227): 1a..1h points, 2i..2t lines along the
// axes, 2u..2z planes.
TEST(WyckoffScene, PointsLinesAndPlanes) {
  scene::SceneOptions o;
  o.layers = {scene::Layer::Wyckoff};
  scene::Scene s = scene::build_group_scene(make_space_group(227), o);
  std::map<std::string, const scene::Node*> by_name;
  for (const auto& n : s.nodes) by_name[n.name] = &n;
  ASSERT_TRUE(by_name.count("wyckoff 1a points"));
  EXPECT_EQ(by_name["wyckoff 1a points"]->instances.size(), 8u);  // 0,0,0: the 8 corners
  EXPECT_EQ(by_name["wyckoff 1h points"]->instances.size(), 1u);  // 1/2,1/2,1/2
  int lines = 0, planes = 0;
  for (const auto& [name, n] : by_name) {
    if (name.size() > 6 && name.substr(name.size() - 6) == " lines") lines += int(n->instances.size());
    if (name.find(" plane ") != std::string::npos) ++planes;
  }
  // 2i x,0,0: the 4 cell edges along a (y, z in {0, 1}); 2j x,0,1/2 and 2k x,1/2,0 two each, 2l one: 9
  // lines along each axis. 4y x,y,0: the faces z = 0 and z = 1, 4z x,y,1/2 one: 3 planes normal to each.
  EXPECT_EQ(by_name["wyckoff 2i lines"]->instances.size(), 4u);
  EXPECT_EQ(by_name["wyckoff 2t lines"]->instances.size(), 1u);  // 1/2,1/2,z: the cell's centre line
  EXPECT_EQ(lines, 27);
  EXPECT_EQ(planes, 9);
  for (const auto& m : s.materials)
    if (m.name == "wyckoff u") {
      EXPECT_TRUE(m.blend);
      EXPECT_LT(m.base_color.a, 0.5f);
    }
}

// A CIF: each atom node lists the Wyckoff positions of its atoms by label (diamond: C on 8a, -43m).
TEST(WyckoffScene, AtomNodesCarryTheirPositions) {
  Structure c = read_structure(test::diamond_cif(2), "diamond.cif");
  scene::SceneOptions o;
  BondOptions bonds;
  scene::StructureInput in = scene::structure_input(c, o.cells, &bonds);
  ASSERT_FALSE(in.atoms.empty());
  for (const auto& a : in.atoms) EXPECT_EQ(a.wyckoff, "a");
  scene::Scene s = scene::build_group_scene(c.group, o, &in);
  bool found = false;
  for (const auto& n : s.nodes)
    if (n.name == "atoms C") {
      found = true;
      ASSERT_TRUE(n.extras.contains("sgv"));
      const auto& site = n.extras["sgv"]["sites"][in.atoms[0].label];
      EXPECT_EQ(site["wyckoff"], "a");
      EXPECT_EQ(site["multiplicity"], 8);
      EXPECT_EQ(site["site_symmetry"], "-43m");
    }
  EXPECT_TRUE(found);
}

}  // namespace
