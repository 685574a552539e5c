// The metadata contract (docs/scene.md), checked on the scene model for every one of spglib's 530 settings:
// scenes[0].extras.sgv basis/origin/group; one animation per operation, whose xyz lists exactly spglib's
// operations; for every moving node, world(end) = G world(start) with G mapped through basis/origin.
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <functional>
#include <set>

#include "scene_test_support.hpp"
#include "sgv/scene/build.hpp"
#include "structure_cifs.hpp"

namespace {

using namespace sgv;
using sgv::test::M4;

double scene_size(const nlohmann::json& sgv) {
  double s = 0;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) s = std::max(s, std::fabs(sgv["basis"][j][i].get<double>()));
  return s;
}

void check_contract(const SpaceGroup& g, const scene::SceneOptions& options,
                    const scene::StructureInput* structure = nullptr) {
  int hall = g.setting.hall_number;
  SCOPED_TRACE("hall " + std::to_string(hall));
  scene::Scene s = scene::build_group_scene(g, options, structure);
  const auto& sgv = s.extras.at("sgv");
  EXPECT_EQ(sgv.at("hall_number").get<int>(), hall);
  EXPECT_EQ(sgv.at("number").get<int>(), g.setting.number);
  EXPECT_EQ(sgv.at("hm").get<std::string>(), g.setting.hm);
  ASSERT_TRUE(sgv.contains("geometric_symbol"));
  ASSERT_EQ(sgv.at("basis").size(), 3u);
  ASSERT_EQ(sgv.at("origin").size(), 3u);
  // c up: the c vector's scene Y component is the crystal's Cartesian z (> 0), a has no Y component.
  EXPECT_GT(sgv["basis"][2][1].get<double>(), 0);
  EXPECT_NEAR(sgv["basis"][0][1].get<double>(), 0, 1e-12);

  auto expected = test::spglib_op_list(hall);
  std::set<Op> want(expected.begin(), expected.end()), got;
  ASSERT_EQ(s.animations.size(), expected.size());
  std::set<std::string> names;
  double tol = 1e-7 * scene_size(sgv);
  for (int a = 0; a < int(s.animations.size()); ++a) {
    const auto& anim = s.animations[a];
    EXPECT_TRUE(names.insert(anim.name).second) << "duplicate animation name " << anim.name;
    const auto& x = anim.extras.at("sgv");
    ASSERT_TRUE(x.contains("ita") && x.contains("seitz") && x.contains("moving_nodes"));
    Op op = parse_triplet(x.at("xyz").get<std::string>());
    got.insert(op.wrapped());
    M4 G = test::operation_in_scene(sgv, op);
    float end = 0;
    for (const auto& c : anim.channels) end = std::max(end, c.times.back());
    EXPECT_NEAR(end, options.seconds_per_operation, 1e-6);
    auto w0 = test::world_matrices(s, a, 0.0);
    auto w1 = test::world_matrices(s, a, end);
    ASSERT_EQ(x.at("moving_nodes").size(),
              structure && options.animate == scene::AnimateWhat::Structure ? 2u : 1u);
    for (int node : x.at("moving_nodes")) {
      ASSERT_LT(node, int(s.nodes.size()));
      double d = sgv::ga::max_abs_diff(w1[node], sgv::ga::matmul(G, w0[node]));
      EXPECT_LT(d, tol) << anim.name << " xyz " << x["xyz"] << " node " << s.nodes[node].name;
      // The rest pose is the start of every animation.
      auto rest = test::world_matrices(s, -1, 0.0);
      EXPECT_LT(sgv::ga::max_abs_diff(rest[node], w0[node]), tol);
    }
    // No LINEAR rotation segment of 180 degrees or more (slerp would take the short way).
    for (const auto& c : anim.channels)
      if (c.path == scene::Path::Rotation)
        for (size_t k = 0; k + 1 < c.times.size(); ++k) {
          double d = 0;
          for (int i = 0; i < 4; ++i) d += c.values[4 * k + i] * c.values[4 * k + 4 + i];
          EXPECT_GT(d, 1e-3) << anim.name << " segment " << k;
        }
  }
  EXPECT_EQ(got, want);
}

// Every setting as the product makes it (make_space_group: the closure's versors, the motion read from each
// motor's log or flector's decomposition), checked against spglib's operations.
TEST(SceneContract, AllSettingsOneCell) {
  scene::SceneOptions o;
  for (int hall = 1; hall <= 530; ++hall) check_contract(make_space_group(hall), o);
}

// The same in a generic cell of each setting's metric (the lattice's own symmetry only, no special angles):
// spglib's operations with versors from their matrices through the full Cl(4,1) algebra.
TEST(SceneContract, AllSettingsGenericCell) {
  scene::SceneOptions o;
  for (int hall = 1; hall <= 530; ++hall) check_contract(test::spglib_group(hall), o);
}

// The contract check sees a wrong versor: the group of the product with one versor moved off its operation
// fails it, and one whose versor is of the wrong kind is refused. (An identity versor on a non-identity
// operation, what a group without versors would carry, fails as well: there is no other source of motion.)
TEST(SceneContract, FailsForACorruptedVersor) {
  scene::SceneOptions o;
  auto failures_of = [&](const SpaceGroup& g) {
    ::testing::TestPartResultArray results;
    {
      ::testing::ScopedFakeTestPartResultReporter reporter(
          ::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD, &results);
      check_contract(g, o);
    }
    return results.size();
  };
  for (int hall : {2, 90, 458, 525}) {
    SCOPED_TRACE("hall " + std::to_string(hall));
    const SpaceGroup good = make_space_group(hall);
    EXPECT_EQ(failures_of(good), 0);
    const std::size_t k = good.operations.size() / 2;  // not the identity, which comes first
    SpaceGroup moved = good;                           // a quarter of a off: no lattice translation
    moved.operations[k].versor =
        ga::translated(moved.operations[k].versor, ga::mul(good.basis, ga::Vec3{0.25, 0, 0}));
    EXPECT_GT(failures_of(moved), 0);
    for (std::size_t j = 1; j < good.operations.size(); ++j)  // another operation's versor of the same kind
      if (good.operations[j].op.rot != good.operations[k].op.rot &&
          good.operations[j].versor.parity == good.operations[k].versor.parity) {
        SpaceGroup swapped = good;
        swapped.operations[k].versor = good.operations[j].versor;
        EXPECT_GT(failures_of(swapped), 0);
        break;
      }
    SpaceGroup identity = good;
    bool changed = false;
    for (Operation& x : identity.operations)
      if (x.op.is_proper() && !(x.op == Op::identity())) x.versor = ga::EuclideanVersor{}, changed = true;
    if (changed) {
      EXPECT_GT(failures_of(identity), 0);
    }
    SpaceGroup wrong_kind = good;
    wrong_kind.operations[k].versor = wrong_kind.operations[k].versor.is_motor()
                                          ? ga::EuclideanVersor(ga::plane_flector({0, 0, 1}, 0))
                                          : ga::EuclideanVersor(ga::Motor{});
    EXPECT_THROW(scene::build_group_scene(wrong_kind, o), std::invalid_argument);
  }
}

TEST(SceneContract, BlockOfCellsAndOtherDuration) {
  scene::SceneOptions o;
  o.cells = {2, 1, 3};
  o.seconds_per_operation = 0.5;
  for (int hall : {1, 81, 300, 458, 485, 525, 529}) check_contract(test::spglib_group(hall), o);
}

// The real path: groups generated from versors (make_space_group), the motion read from each versor (motor
// log, improper decomposition), checked against spglib's operations. A spread over every crystal system and
// centring.
TEST(SceneContract, VersorGroupsFromEveryCrystalSystem) {
  scene::SceneOptions o;
  o.cells = {1, 2, 1};
  for (int hall : {1,   2,   6,   9,   18,  57,  81,  90,  108, 142, 163, 210, 275, 336, 360,
                   400, 430, 433, 434, 445, 458, 462, 477, 488, 501, 517, 525, 526, 529, 530})
    check_contract(make_space_group(hall), o);
}

// --animate structure: the whole structure moves as one parent node per operation, under the same contract.
TEST(SceneContract, AnimatedStructure) {
  // diamond, Fd-3m origin choice 2 (Hall 526): C at 8a 1/8,1/8,1/8, laid out by the structure stage
  Structure c = read_structure(test::diamond_cif(2), "diamond.cif");
  ASSERT_EQ(c.hall_number, 526);
  scene::SceneOptions o;
  o.animate = scene::AnimateWhat::Structure;
  BondOptions bonds;
  scene::StructureInput diamond = scene::structure_input(c, o.cells, &bonds);
  ASSERT_EQ(diamond.copies.size(), 8u);  // no atom on a cell boundary: the 8 of the cell, once each
  check_contract(c.group, o, &diamond);
  scene::Scene s = scene::build_group_scene(c.group, o, &diamond);
  // One animated transform node per operation, however many atoms: channels target only the motion node and
  // the visibility switches.
  for (const auto& a : s.animations) EXPECT_LE(a.channels.size(), 6u);
}

// A proper operation moves along its screw: halfway, the motion applied twice gives G (exact between keys).
TEST(SceneContract, ProperMotionIsContinuousScrew) {
  for (int hall : {90, 108, 433, 462, 488, 525}) {
    SpaceGroup g = test::spglib_group(hall);
    scene::Scene s = scene::build_group_scene(g, {});
    const auto& sgv = s.extras.at("sgv");
    for (int a = 0; a < int(s.animations.size()); ++a) {
      const auto& x = s.animations[a].extras["sgv"];
      Op op = parse_triplet(x["xyz"].get<std::string>());
      if (!op.is_proper()) continue;
      int node = x["moving_nodes"][0];
      M4 w0 = test::world_matrices(s, a, 0.0)[node];
      M4 wh = test::world_matrices(s, a, 1.0)[node];
      // H = wh w0^-1 (w0 is a rigid map: inverse by transpose)
      M4 w0i = test::m4_identity();
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) w0i[i][j] = w0[j][i];
        w0i[i][3] = 0;
        for (int j = 0; j < 3; ++j) w0i[i][3] -= w0[j][i] * w0[j][3];
      }
      M4 H = sgv::ga::matmul(wh, w0i);
      M4 G = test::operation_in_scene(sgv, op);
      EXPECT_LT(sgv::ga::max_abs_diff(sgv::ga::matmul(H, H), G), 1e-7 * scene_size(sgv))
          << s.animations[a].name;
    }
  }
}

}  // namespace
