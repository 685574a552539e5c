// The `moments` layer and the moment-flip contract (docs/magnetic.md) on four published magnetic structures
// (tests/data/cifs-wild/dans_diffraction/, MAGNDATA entries as Dans_Diffraction ships them): the test reads
// each file with gemmi and expands the moments itself from the file's xyz strings (m' = theta det(W) W m
// in the basis of the axes' unit vectors), then checks every arrow of the scene: at rest, and at the end of
// every operation's animation against the moment of the atom it lands on and against the operation applied
// to the arrow's own start. A perturbed scene and a perturbed file fail the same check.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <gemmi/cif.hpp>
#include <gemmi/numb.hpp>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "scene_test_support.hpp"
#include "sgv/scene/build.hpp"
#include "sgv/structure/structure.hpp"

namespace {

using namespace sgv;
using sgv::test::M4;
using V3 = std::array<double, 3>;
using M3 = std::array<V3, 3>;

std::string mcif(const std::string& name) {
  return std::string(SGV_TEST_DATA) + "/cifs-wild/dans_diffraction/" + name;
}

// The file as gemmi reads it: magnetic operations (operations x centrings), sites and their moments.
struct FileOp {
  Op op;
  int theta = 1;
};
struct FileSite {
  std::string label;
  V3 fract{};
  V3 moment{};  // along the unit vectors of a, b, c (mu_B)
};
struct MagFile {
  std::vector<FileOp> ops;
  std::vector<FileSite> sites;  // the sites with a moment
  V3 length{};                  // a, b, c
};

std::vector<FileOp> triplets(gemmi::cif::Block& b, std::initializer_list<const char*> tags) {
  std::vector<FileOp> out;
  for (const char* tag : tags)
    for (const std::string& v : b.find_values(tag)) {
      const std::string t = gemmi::cif::as_string(v);
      const std::size_t comma = t.rfind(',');
      out.push_back({parse_triplet(t.substr(0, comma)), std::stoi(t.substr(comma + 1))});
    }
  return out;
}

MagFile read_mag_file(const std::string& path) {
  gemmi::cif::Document doc = gemmi::cif::read_file(path);
  gemmi::cif::Block& b = doc.blocks.at(0);
  MagFile f;
  const auto ops =
      triplets(b, {"_space_group_symop_magn_operation.xyz", "_space_group_symop.magn_operation_xyz"});
  auto centrings =
      triplets(b, {"_space_group_symop_magn_centering.xyz", "_space_group_symop.magn_centering_xyz"});
  if (centrings.empty()) centrings.push_back({parse_triplet("x,y,z"), 1});
  for (const auto& c : centrings)
    for (const auto& o : ops) f.ops.push_back({(c.op * o.op).wrapped(), c.theta * o.theta});
  const char* cell[3] = {"_cell_length_a", "_cell_length_b", "_cell_length_c"};
  for (int i = 0; i < 3; ++i) f.length[i] = gemmi::cif::as_number(*b.find_value(cell[i]));
  std::map<std::string, V3> fract;
  for (auto row : b.find("_atom_site_", {"label", "fract_x", "fract_y", "fract_z"}))
    fract[row.str(0)] = {gemmi::cif::as_number(row[1]), gemmi::cif::as_number(row[2]),
                         gemmi::cif::as_number(row[3])};
  for (const char* prefix : {"_atom_site_moment.", "_atom_site_moment_"})
    for (auto row : b.find(prefix, {"label", "crystalaxis_x", "crystalaxis_y", "crystalaxis_z"}))
      f.sites.push_back(
          {row.str(0),
           fract.at(row.str(0)),
           {gemmi::cif::as_number(row[1]), gemmi::cif::as_number(row[2]), gemmi::cif::as_number(row[3])}});
  return f;
}

double periodic(const V3& a, const V3& b) {
  double d = 0;
  for (int i = 0; i < 3; ++i) d = std::max(d, std::fabs(a[i] - b[i] - std::round(a[i] - b[i])));
  return d;
}

// theta det(W) W m in the unit-vector basis: D W D^-1 m, D = diag(a, b, c).
V3 transformed(const FileOp& o, const V3& m, const V3& length) {
  V3 out{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      out[i] += o.theta * o.op.det() * o.op.rot[i][j] * length[i] / length[j] * m[j];
  return out;
}

// The moment the file puts at fractional position x (of any of its magnetic sites); false where it puts
// none. Every operation reaching x must agree (else the file contradicts itself: counted by `conflicts`).
bool file_moment_at(const MagFile& f, const V3& x, V3& m, int& conflicts) {
  bool found = false;
  for (const auto& s : f.sites)
    for (const auto& o : f.ops) {
      V3 y{};
      for (int i = 0; i < 3; ++i) {
        y[i] = double(o.op.tran[i]) / kDen;
        for (int j = 0; j < 3; ++j) y[i] += o.op.rot[i][j] * s.fract[j];
      }
      if (periodic(x, y) > 2e-3) continue;
      const V3 mm = transformed(o, s.moment, f.length);
      if (found && std::hypot(mm[0] - m[0], mm[1] - m[1], mm[2] - m[2]) > 1e-6) ++conflicts;
      m = mm;
      found = true;
    }
  return found;
}

struct Frame {
  M3 M{};  // fractional -> scene
  M3 Minv{};
  V3 origin{};
};
Frame frame_of(const scene::Scene& s) {
  Frame f;
  const auto& sgv = s.extras.at("sgv");
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) f.M[i][j] = sgv.at("basis")[j][i].get<double>();
  for (int i = 0; i < 3; ++i) f.origin[i] = sgv.at("origin")[i].get<double>();
  f.Minv = ga::inverse(f.M);
  return f;
}
V3 xform(const M3& A, const V3& x) {
  return ga::mul(A, x);
}
V3 xform(const M4& A, const V3& x, double w) {
  V3 y{};
  for (int i = 0; i < 3; ++i) y[i] = A[i][0] * x[0] + A[i][1] * x[1] + A[i][2] * x[2] + A[i][3] * w;
  return y;
}
// unit-vector components (mu_B) -> scene vector
V3 to_scene(const Frame& fr, const MagFile& f, const V3& m) {
  return xform(fr.M, V3{m[0] / f.length[0], m[1] / f.length[1], m[2] / f.length[2]});
}
double dist(const V3& a, const V3& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}
double mesh_length(const scene::Mesh& m) {  // the arrow meshes run along +Y from 0
  double y = 0;
  for (const auto& p : m.positions) y = std::max(y, double(p[1]));
  return y;
}

// World matrix of one node with animation `anim` (-1: none) at time t: the chain of its ancestors only (the
// scenes hold thousands of nodes; sgv::test::world_matrices evaluates them all).
struct Chains {
  std::vector<int> parent;
  explicit Chains(const scene::Scene& s) : parent(s.nodes.size(), -1) {
    for (std::size_t i = 0; i < s.nodes.size(); ++i)
      for (int c : s.nodes[i].children) parent[c] = int(i);
  }
  M4 world(const scene::Scene& s, int anim, double t, int node) const {
    M4 m = sgv::test::m4_identity();
    for (int i = node; i >= 0; i = parent[i]) {
      scene::Transform tr = s.nodes[i].transform;
      if (anim >= 0)
        for (const auto& c : s.animations[anim].channels) {
          if (c.node != i) continue;
          const auto v = sgv::test::sample(c, t);
          if (c.path == scene::Path::Translation) tr.translation = {v[0], v[1], v[2]};
          if (c.path == scene::Path::Scale) tr.scale = {v[0], v[1], v[2]};
          if (c.path == scene::Path::Rotation) tr.rotation = {v[0], v[1], v[2], v[3]};
        }
      m = ga::matmul(sgv::test::trs_matrix(tr.translation, tr.rotation, tr.scale), m);
    }
    return m;
  }
};

struct Tally {
  int arrows_at_rest = 0, arrows_moved = 0, reversed = 0, primed_ops = 0;
  int mismatches = 0, conflicts = 0, missing = 0;
};

Tally check_scene(const scene::Scene& s, const MagFile& f) {
  Tally t;
  const Frame fr = frame_of(s);
  const auto& sgv = s.extras.at("sgv");
  const double scale = sgv.at("moments").at("angstrom_per_bohr_magneton");
  auto fract_of = [&](const V3& p) {
    return xform(fr.Minv, V3{p[0] - fr.origin[0], p[1] - fr.origin[1], p[2] - fr.origin[2]});
  };
  auto expect_near = [&](const V3& got, const V3& want) {
    if (dist(got, want) > 2e-4 * std::max(1.0, ga::norm(want))) {
      ++t.mismatches;
      if (std::getenv("SGV_DEBUG"))
        std::fprintf(stderr, "got %g %g %g want %g %g %g\n", got[0], got[1], got[2], want[0], want[1],
                     want[2]);
    }
  };
  // at rest: the layer's instances
  const int layer = sgv.at("layers").at("moments");
  for (int child : s.nodes[layer].children) {
    const auto& node = s.nodes[child];
    const double len = mesh_length(s.meshes[node.mesh]);
    for (const auto& tr : node.instances) {
      const M4 m = sgv::test::trs_matrix(tr.translation, tr.rotation, tr.scale);
      const V3 tail = xform(m, {0, 0, 0}, 1), tip = xform(m, {0, len, 0}, 1);
      const V3 centre{(tail[0] + tip[0]) / 2, (tail[1] + tip[1]) / 2, (tail[2] + tip[2]) / 2};
      V3 want{};
      if (!file_moment_at(f, fract_of(centre), want, t.conflicts)) {
        ++t.missing;
        continue;
      }
      expect_near({(tip[0] - tail[0]) / scale, (tip[1] - tail[1]) / scale, (tip[2] - tail[2]) / scale},
                  to_scene(fr, f, want));
      ++t.arrows_at_rest;
    }
  }
  for (std::size_t k = 0; k < s.animations.size(); ++k) {
    const auto& a = s.animations[k];
    const auto& x = a.extras.at("sgv");
    if (!x.contains("moment_arrows")) continue;
    const Op op = parse_triplet(x.at("xyz").get<std::string>()).wrapped();
    int theta = 0;
    for (const auto& o : f.ops)
      if (o.op == op) theta = o.theta;
    if (theta == 0) {
      ++t.missing;
      continue;
    }
    t.primed_ops += theta < 0;
    double end = 0;
    for (const auto& c : a.channels) end = std::max(end, double(c.times.back()));
    const Chains chains(s);
    // the operation as a map of scene vectors: M W M^-1
    M3 W{}, L{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) W[i][j] = op.rot[i][j];
    L = ga::mul(ga::mul(fr.M, W), fr.Minv);
    const bool flips = theta * op.det() < 0;
    for (int node : x.at("moment_arrows")) {
      const int arrow = s.nodes[node].children.at(0);
      const double len = mesh_length(s.meshes[s.nodes[arrow].mesh]);
      auto vec = [&](double time) {
        const M4 w = chains.world(s, int(k), time, arrow);
        const V3 tail = xform(w, {0, 0, 0}, 1), tip = xform(w, {0, len, 0}, 1);
        return V3{(tip[0] - tail[0]) / scale, (tip[1] - tail[1]) / scale, (tip[2] - tail[2]) / scale};
      };
      // the atom it lands on: the centre of the arrow at the end
      const V3 centre = xform(chains.world(s, int(k), end, node), {0, 0, 0}, 1);
      V3 want{};
      if (!file_moment_at(f, fract_of(centre), want, t.conflicts)) {
        ++t.missing;
        continue;
      }
      const V3 got = vec(end);
      expect_near(got, to_scene(fr, f, want));
      // the same from the arrow's start: theta det(W) L v (the rest pose with the copy shown)
      const V3 v0 = vec(0), Lv = xform(L, v0);
      const double sign = theta * op.det();
      expect_near(got, {sign * Lv[0], sign * Lv[1], sign * Lv[2]});
      // half way a reversed arrow has shrunk to nothing; under a proper motion the others keep their length
      // (an improper motion flattens the whole copy half way)
      const double half = ga::norm(vec(end / 2));
      if (flips ? half > 1e-6 : op.det() > 0 && std::fabs(half - ga::norm(v0)) > 1e-4) ++t.mismatches;
      ++t.arrows_moved;
      t.reversed += flips;
    }
  }
  return t;
}

scene::Scene moments_scene(const Structure& st, scene::AnimateWhat what) {
  scene::SceneOptions o;
  o.magnetic = scene::magnetic_marks(st);
  o.animate = what;
  const scene::StructureInput in = scene::structure_input(st, o.cells, nullptr);
  return scene::build_group_scene(st.group, o, &in);
}

struct Case {
  const char* file;
  int operations;  // the magnetic group's operations in the file's cell, as listed (ops x centrings)
  bool primed;     // type III or IV; Ca3CoMnO6 is R3c (type I), where only its c glides reverse moments
};

class MomentFlip : public ::testing::TestWithParam<Case> {};

TEST_P(MomentFlip, EveryArrowEndsAsTheTransformedMomentOfTheAtomItLandsOn) {
  const std::string path = mcif(GetParam().file);
  const MagFile f = read_mag_file(path);
  ASSERT_FALSE(f.sites.empty());
  const Structure st = load_structure(path);
  for (auto what : {scene::AnimateWhat::General, scene::AnimateWhat::Structure}) {
    const scene::Scene s = moments_scene(st, what);
    ASSERT_TRUE(s.extras["sgv"]["layers"].contains("moments"));
    // one animation per operation of the file (operations x centrings, distinct modulo lattice translations)
    std::set<Op> distinct;
    for (const auto& o : f.ops) distinct.insert(o.op);
    EXPECT_EQ(s.animations.size(), distinct.size());
    EXPECT_EQ(int(distinct.size()), GetParam().operations);
    const Tally t = check_scene(s, f);
    EXPECT_EQ(t.mismatches, 0);
    EXPECT_EQ(t.conflicts, 0);
    EXPECT_EQ(t.missing, 0);
    EXPECT_GT(t.arrows_at_rest, 0);
    EXPECT_EQ(t.arrows_moved, t.arrows_at_rest * int(s.animations.size()));
    EXPECT_GT(t.reversed, 0);
    EXPECT_EQ(t.primed_ops > 0, GetParam().primed);
    RecordProperty(std::string("arrows_") + (what == scene::AnimateWhat::General ? "general" : "structure"),
                   t.arrows_moved);
  }
}

TEST_P(MomentFlip, APerturbedSceneOrFileFails) {
  const std::string path = mcif(GetParam().file);
  const MagFile f = read_mag_file(path);
  const Structure st = load_structure(path);
  scene::Scene s = moments_scene(st, scene::AnimateWhat::General);
  ASSERT_EQ(check_scene(s, f).mismatches, 0);
  {  // an arrow that is not reversed where it must be
    scene::Scene bad = s;
    bool done = false;
    for (auto& a : bad.animations)
      for (auto& c : a.channels)
        if (!done && c.path == scene::Path::Scale && c.values.size() == 6 && c.values[4] == -1) {
          c.values[4] = 1;
          done = true;
        }
    ASSERT_TRUE(done);
    EXPECT_GT(check_scene(bad, f).mismatches, 0);
  }
  {  // a reversal where there is none: the first arrow of an operation that keeps its moments
    scene::Scene bad = s;
    bool done = false;
    for (auto& a : bad.animations) {
      const auto& x = a.extras["sgv"];
      if (done || x["moment_reversal"] != 1 || x["xyz"] == "x,y,z") continue;
      a.channels.push_back({x["moment_arrows"][0].get<int>(),
                            scene::Path::Scale,
                            scene::Interpolation::Linear,
                            {0.0f, a.channels[0].times.back()},
                            {1, 1, 1, 1, -1, 1}});
      done = true;
    }
    ASSERT_TRUE(done);
    EXPECT_GT(check_scene(bad, f).mismatches, 0);
  }
  {  // the file with the time reversal of one operation other than a translation changed
    MagFile g = f;
    for (auto& o : g.ops)
      if (o.op.rot != parse_triplet("x,y,z").rot) {
        o.theta = -o.theta;
        break;
      }
    const Tally t = check_scene(s, g);
    EXPECT_GT(t.mismatches + t.conflicts, 0);
  }
}

INSTANTIATE_TEST_SUITE_P(Mcifs, MomentFlip,
                         ::testing::Values(Case{"LaMnO3.mcif", 8, true}, Case{"MnO.mcif", 128, true},
                                           Case{"Sr3LiRuO6_C2'c'.mcif", 12, true},
                                           Case{"Ca3CoMnO6.mcif", 18, false}),
                         [](const auto& info) {
                           std::string n = info.param.file;
                           return n.substr(0, n.find_first_of("_.'"));
                         });

// Without moments nothing of the layer appears: every non-magnetic CIF of tests/data/cifs/ gives the same
// scene with and without `moments` in the layers, and no animation carries moment fields.
TEST(MomentsLayer, NonMagneticStructuresUnchanged) {
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(SGV_TEST_DATA) + "/cifs")) {
    if (e.path().extension() != ".cif") continue;
    const Structure st = load_structure(e.path().string());
    ASSERT_TRUE(st.time_reversal.empty()) << e.path();
    const scene::StructureInput in = scene::structure_input(st, {1, 1, 1}, nullptr);
    scene::SceneOptions with, without;
    without.layers.erase(std::find(without.layers.begin(), without.layers.end(), scene::Layer::Moments));
    const scene::Scene a = scene::build_group_scene(st.group, with, &in),
                       b = scene::build_group_scene(st.group, without, &in);
    ASSERT_EQ(a.nodes.size(), b.nodes.size()) << e.path();
    for (std::size_t i = 0; i < a.nodes.size(); ++i) EXPECT_EQ(a.nodes[i].name, b.nodes[i].name);
    EXPECT_EQ(a.extras.dump(), b.extras.dump()) << e.path();
    ASSERT_EQ(a.animations.size(), b.animations.size());
    for (const auto& an : a.animations) EXPECT_FALSE(an.extras["sgv"].contains("moment_arrows")) << an.name;
    EXPECT_FALSE(a.extras["sgv"]["layers"].contains("moments"));
    ++files;
  }
  EXPECT_GE(files, 9);
}

}  // namespace
