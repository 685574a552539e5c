// The scenes of the 162 subperiodic groups (ITE), checked against the committed Bilbao tables
// (tests/data/subperiodic/crystalline, via Crystalline.jl): one animation per operation of Bilbao's general
// position with world(end) = G world(start), every element node's operations Bilbao's, every operation that
// has an element drawn on one, and nothing repeated across the layer, rod or frieze: the motif's copies,
// lattice points and element geometry stay in the slab, cylinder or band.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "scene_test_support.hpp"
#include "sgv/ga/linalg.hpp"
#include "sgv/scene/build.hpp"
#include "sgv/symmetry/group_spec.hpp"

namespace {

using namespace sgv;
using sgv::test::apply;
using sgv::test::M4;

struct Kind {
  GroupKind kind;
  const char* folder;
  int count;
  std::array<bool, 3> periodic;  // ITE's standard settings, written out here
  std::array<int, 3> cells;
};
const Kind kKinds[] = {{GroupKind::Layer, "layer", 80, {true, true, false}, {2, 2, 1}},
                       {GroupKind::Rod, "rod", 75, {false, false, true}, {1, 1, 3}},
                       {GroupKind::Frieze, "frieze", 7, {true, false, false}, {3, 1, 1}}};

// Bilbao's general position, translations wrapped along the periodic directions; across them every
// translation is 0 (checked).
std::set<Op> bilbao_ops(const Kind& k, int n) {
  const std::string path =
      std::string(SGV_TEST_DATA) + "/subperiodic/crystalline/" + k.folder + "/" + std::to_string(n) + ".csv";
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::set<Op> s;
  for (std::string line; std::getline(in, line);) {
    while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();
    if (line.empty()) continue;
    if (k.kind == GroupKind::Frieze) line += ",z";  // the frieze's x,y with z fixed
    s.insert(parse_triplet(line));
  }
  return s;
}

Op wrapped_along(Op o, const std::array<bool, 3>& periodic) {
  for (int i = 0; i < 3; ++i)
    if (periodic[i]) o.tran[i] = ((o.tran[i] % kDen) + kDen) % kDen;
  return o;
}

// Scene -> fractional through the contract's basis and origin.
struct Frame {
  ga::Mat3 Bi{};
  std::array<double, 3> o{};
  explicit Frame(const nlohmann::json& sgv) {
    ga::Mat3 B{};
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) B[i][j] = sgv["basis"][j][i].get<double>();
    for (int i = 0; i < 3; ++i) o[i] = sgv["origin"][i].get<double>();
    Bi = ga::inverse(B);
  }
  std::array<double, 3> fract(const std::array<double, 3>& x) const {
    return ga::mul(Bi, ga::Vec3{x[0] - o[0], x[1] - o[1], x[2] - o[2]});
  }
};

int child_named(const scene::Scene& s, const std::string& name) {
  for (std::size_t i = 0; i < s.nodes.size(); ++i)
    if (s.nodes[i].name == name) return int(i);
  return -1;
}

// The largest distance from the rod's axis (x = y = 0) of a fractional point, in angstrom.
double off_axis(const nlohmann::json& sgv, const std::array<double, 3>& f) {
  double x[3] = {0, 0, 0};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 2; ++j) x[i] += sgv["basis"][j][i].get<double>() * f[j];
  return std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
}

void check_group(const Kind& k, int n) {
  SCOPED_TRACE(std::string(k.folder) + " group " + std::to_string(n));
  const SpaceGroup g = make_group(GroupSpec{k.kind, n, ""});
  scene::SceneOptions so;
  so.kind = k.kind;
  so.cells = k.cells;
  const scene::Scene s = scene::build_group_scene(g, so);
  const auto& sgv = s.extras.at("sgv");
  EXPECT_EQ(sgv["kind"], std::string(to_string(k.kind)));
  EXPECT_EQ(sgv["number"], n);
  EXPECT_EQ(sgv["periodic"], nlohmann::json(k.periodic));
  const std::set<Op> want = bilbao_ops(k, n);
  for (const Op& o : want)
    for (int i = 0; i < 3; ++i) ASSERT_TRUE(k.periodic[i] || o.tran[i] == 0) << o.triplet();
  std::set<Op> want_wrapped;
  for (const Op& o : want) want_wrapped.insert(wrapped_along(o, k.periodic));
  const Frame frame(sgv);

  // One animation per operation, each moving its copy by exactly that operation (unwrapped across).
  std::set<Op> animated;
  const auto rest = test::world_matrices(s, -1, 0.0);
  for (int a = 0; a < int(s.animations.size()); ++a) {
    const auto& x = s.animations[a].extras.at("sgv");
    const Op op = parse_triplet(x.at("xyz").get<std::string>());
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(k.periodic[i] || op.tran[i] == 0) << op.triplet();
    EXPECT_TRUE(animated.insert(wrapped_along(op, k.periodic)).second) << op.triplet();
    const M4 G = test::operation_in_scene(sgv, op);
    const auto w1 = test::world_matrices(s, a, so.seconds_per_operation);
    for (int node : x.at("moving_nodes"))
      EXPECT_LT(ga::max_abs_diff(w1[node], ga::matmul(G, rest[node])), 1e-6) << op.triplet();
  }
  EXPECT_EQ(animated, want_wrapped);

  // Elements: each node's operations are Bilbao's; every operation but the translations is on one.
  const IMat3 one{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  std::set<IMat3> drawn, linear_parts;
  for (const auto& node : s.nodes) {
    auto it = node.extras.find("sgv");
    if (it == node.extras.end() || !it->contains("operations") || !it->contains("symbol")) continue;
    for (const auto& t : (*it)["operations"]) {
      const Op op = parse_triplet(t.get<std::string>());
      for (int i = 0; i < 3; ++i) EXPECT_TRUE(k.periodic[i] || op.tran[i] == 0) << node.name << " " << t;
      EXPECT_TRUE(want_wrapped.count(wrapped_along(op, k.periodic))) << node.name << " " << t;
      if (op.rot != one) drawn.insert(op.rot);
    }
  }
  for (const Op& o : want)
    if (o.rot != one) linear_parts.insert(o.rot);
  EXPECT_EQ(drawn, linear_parts);

  // Nothing repeated across: the motif's copies are Bilbao's images of the foot, shifted only along the
  // lattice, |G| per drawn cell; lattice points have coordinate 0 across.
  const int motif = child_named(s, "motif proper copies"), motif_i = child_named(s, "motif improper copies");
  ASSERT_GE(motif, 0);
  const std::size_t copies = s.nodes[motif].instances.size() + s.nodes[motif_i].instances.size();
  EXPECT_EQ(copies, want.size() * std::size_t(k.cells[0] * k.cells[1] * k.cells[2]));
  const int lattice = child_named(s, "lattice points");
  ASSERT_GE(lattice, 0);
  for (const auto& tr : s.nodes[lattice].instances) {
    const auto f = frame.fract({tr.translation[0], tr.translation[1], tr.translation[2]});
    for (int i = 0; i < 3; ++i)
      if (!k.periodic[i]) {
        EXPECT_NEAR(f[i], 0, 1e-9);
      }
  }
  // Element geometry (planes, axes and points, meshes in world space) within the drawn extent across.
  const double cylinder = sgv.value("cylinder_radius", 0.0);
  if (k.kind == GroupKind::Rod) {
    EXPECT_GT(cylinder, 1.0);
  }
  for (const char* layer : {"mirrors", "glides", "rotations", "screws", "inversions", "rotoinversions"}) {
    if (!sgv["layers"].contains(layer)) continue;
    std::vector<int> todo{sgv["layers"][layer].get<int>()};
    while (!todo.empty()) {
      const int i = todo.back();
      todo.pop_back();
      for (int c : s.nodes[i].children) todo.push_back(c);
      const auto& node = s.nodes[i];
      // the element's own geometry: planes, rods (not the end symbols, arcs and helices around them)
      const bool plane = node.extras.contains("sgv") && node.mesh >= 0;
      const bool rod = node.name.size() > 4 && node.name.compare(node.name.size() - 4, 4, " rod") == 0;
      if (!(plane || rod) || node.mesh < 0) continue;
      for (const auto& p : s.meshes[node.mesh].positions) {
        const auto f = frame.fract(apply(rest[i], {p[0], p[1], p[2]}));
        const double tol = rod ? 0.05 : 1e-5;  // a rod's surface is its radius off the line
        for (int d = 0; d < 3; ++d) {
          if (k.periodic[d]) continue;
          const double lo = k.kind == GroupKind::Frieze && d == 2 ? 0 : -1;
          EXPECT_GE(f[d], lo - tol) << node.name;
          EXPECT_LE(f[d], 1 + tol) << node.name;
        }
        if (k.kind == GroupKind::Rod) {
          EXPECT_LE(off_axis(sgv, f), cylinder + 0.2) << node.name;
        }
      }
    }
  }
}

TEST(SubperiodicScene, EveryGroupHasBilbaosOperationsAndElementsAndNothingAcross) {
  for (const Kind& k : kKinds)
    for (int n = 1; n <= k.count; ++n) check_group(k, n);
}

// A rod's 4_1 screw is drawn as the helix its powers move the general element on: every copy of the motif by
// a 4-fold screw of p 4_1 (rod group 24) lies on the helix tube's centre line.
TEST(SubperiodicScene, RodScrewHelixPassesThroughTheMotifCopies) {
  scene::SceneOptions so;
  so.kind = GroupKind::Rod;
  so.cells = {1, 1, 3};
  const scene::Scene s = scene::build_group_scene(make_group(GroupSpec{GroupKind::Rod, 24, ""}), so);
  const auto rest = test::world_matrices(s, -1, 0.0);
  int helix = -1;
  for (std::size_t i = 0; i < s.nodes.size(); ++i)
    if (s.nodes[i].name.find("4_1") != std::string::npos &&
        s.nodes[i].name.find(" helix") != std::string::npos)
      helix = int(i);
  ASSERT_GE(helix, 0);
  std::vector<std::array<double, 3>> tube;
  for (const auto& p : s.meshes[s.nodes[helix].mesh].positions)
    tube.push_back(apply(rest[helix], {p[0], p[1], p[2]}));
  const int motif = child_named(s, "motif proper copies");
  ASSERT_GE(motif, 0);
  int checked = 0;
  double radius = 0;
  for (std::size_t c = 0; c < s.nodes[motif].instances.size(); ++c) {
    const std::string& name = s.nodes[motif].instance_names[c];  // p 4_1: every operation a screw or 1
    const auto& t = s.nodes[motif].instances[c].translation;
    auto nearest = [&](double x, double y, double z) {
      double best = 1e300;
      for (const auto& q : tube) best = std::min(best, std::hypot(q[0] - x, q[1] - y, q[2] - z));
      return best;
    };
    radius = std::hypot(t[0], t[2]);  // the rod's axis is the scene's Y axis through the box centre
    EXPECT_LT(nearest(t[0], t[1], t[2]), 0.35 * radius) << name;
    // the point opposite across the axis at the same height is not on it (one turn per c, not a coil)
    EXPECT_GT(nearest(-t[0], t[1], -t[2]), 0.8 * radius) << name;
    ++checked;
  }
  EXPECT_EQ(checked, 12);  // 4 operations x 3 cells
  EXPECT_GT(radius, 1.0);
}

}  // namespace
