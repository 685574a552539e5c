// The USD timeline of the synthetic scene, read back with the tests' own reader: operations one after
// another, the same motion as the glTF channels (keys, interpolation between them, STEP holds, clamping), the
// final key at the end of each range, the rest pose wherever an operation does not move a node, and world
// poses.
#include <gtest/gtest.h>

#include <cmath>

#include "usd/usd.hpp"
#include "usd_reader.hpp"
#include "usd_synthetic.hpp"

using namespace sgv::scene;
using usd_test::Vec4;

namespace {

constexpr double kFps = 24;
const std::string kPivot = "/synthetic_test/motif/pivot_2_0_y_0";
const std::string kCopy = kPivot + "/copy";

struct Timeline {
  Scene scene = usd_test::synthetic_scene();
  usd_test::Layer layer = usd_test::parse_usda(sgv::exporters::to_usda(scene));
  std::vector<std::pair<double, double>> ranges;  // from the layer's own metadata
  Timeline() {
    for (const auto& [key, op] : layer.meta.at("customLayerData").at("operations").entries)
      ranges.push_back({op.at("startTimeCode").number(), op.at("endTimeCode").number()});
  }
  Vec4 at(const std::string& prim, const std::string& op, double t) const {
    return usd_test::eval(layer.prims.at(prim).attrs.at(op), t);
  }
};

const char* op_name(Path p) {
  return p == Path::Translation ? "xformOp:translate"
         : p == Path::Rotation  ? "xformOp:orient"
                                : "xformOp:scale";
}

// glTF's value of a channel at time t (seconds): clamped outside the keys, LINEAR = lerp (slerp for
// rotations, shortest arc), STEP = the earlier key. Quaternions returned (w, x, y, z) as USD writes them.
Vec4 gltf_value(const Channel& ch, double t) {
  const size_t w = ch.path == Path::Rotation ? 4 : 3;
  auto key = [&](size_t i) {
    Vec4 v{0, 0, 0, 0};
    for (size_t j = 0; j < w; ++j) v[j] = ch.values[i * w + j];
    return v;
  };
  size_t n = ch.times.size(), i = 0;
  Vec4 r;
  if (t <= ch.times[0])
    r = key(0);
  else if (t >= ch.times[n - 1])
    r = key(n - 1);
  else {
    while (ch.times[i + 1] < t) ++i;
    const double u = (t - ch.times[i]) / (ch.times[i + 1] - ch.times[i]);
    Vec4 a = key(i), b = key(i + 1);
    if (ch.interpolation == Interpolation::Step)
      r = a;
    else if (ch.path != Path::Rotation) {
      for (int j = 0; j < 3; ++j) r[j] = a[j] + u * (b[j] - a[j]);
    } else {
      double d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
      if (d < 0) {
        d = -d;
        for (auto& x : b) x = -x;
      }
      const double th = std::acos(std::min(1.0, d));
      for (int j = 0; j < 4; ++j)
        r[j] = th < 1e-9 ? a[j] : (std::sin((1 - u) * th) * a[j] + std::sin(u * th) * b[j]) / std::sin(th);
    }
  }
  if (ch.path == Path::Rotation) return {r[3], r[0], r[1], r[2]};
  return r;
}

Vec4 rest_of(const Node& n, Path p) {
  const auto& t = n.transform;
  if (p == Path::Translation) return {t.translation[0], t.translation[1], t.translation[2], 0};
  if (p == Path::Scale) return {t.scale[0], t.scale[1], t.scale[2], 0};
  return {t.rotation[3], t.rotation[0], t.rotation[1], t.rotation[2]};
}

void expect_near(const Vec4& a, const Vec4& b, size_t n, const std::string& what, double tol = 1e-12) {
  double s = 1;
  if (n == 4 && a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] < 0) s = -1;  // q and -q: same rotation
  for (size_t j = 0; j < n; ++j) {
    EXPECT_NEAR(a[j], s * b[j], tol) << what << " [" << j << "]";
  }
}

std::string node_path(int n) {
  return n == 4 ? kPivot : n == 5 ? kCopy : throw std::runtime_error("unexpected node");
}

}  // namespace

TEST(UsdAnimation, RangesOneAfterAnother) {
  Timeline tl;
  ASSERT_EQ(tl.ranges.size(), 3u);
  EXPECT_EQ(tl.ranges[0], (std::pair<double, double>{0, 48}));
  EXPECT_EQ(tl.ranges[1], (std::pair<double, double>{48, 96}));
  EXPECT_EQ(tl.ranges[2], (std::pair<double, double>{96, 132}));
}

TEST(UsdAnimation, FollowsEveryChannelAndEndsOnItsFinalKey) {
  Timeline tl;
  for (size_t k = 0; k < tl.scene.animations.size(); ++k) {
    const auto [start, end] = tl.ranges[k];
    for (const auto& ch : tl.scene.animations[k].channels) {
      const std::string prim = node_path(ch.node);
      const size_t w = ch.path == Path::Rotation ? 4 : 3;
      const std::string what = tl.scene.animations[k].name + " " + op_name(ch.path);
      // The pose at the end of the range is the channel's final key.
      expect_near(tl.at(prim, op_name(ch.path), end), gltf_value(ch, 1e9), w, what + " at end");
      // Between the range start (plus the hold gap) and its end, USD's interpolation gives glTF's motion.
      for (int i = 1; i < 64; ++i) {
        const double sec = (end - start) / kFps * i / 64.0;
        if (ch.interpolation == Interpolation::Step &&
            std::any_of(ch.times.begin(), ch.times.end(),
                        [&](float kt) { return std::abs(kt - sec) * kFps < 2e-3; }))
          continue;  // the step itself takes the hold gap
        expect_near(tl.at(prim, op_name(ch.path), start + sec * kFps), gltf_value(ch, sec), w,
                    what + " at " + std::to_string(sec) + " s", 1e-9);
      }
    }
  }
}

TEST(UsdAnimation, RestPoseHoldsWhereAnOperationDoesNotMoveANode) {
  Timeline tl;
  for (int node : {4, 5})
    for (Path p : {Path::Translation, Path::Rotation, Path::Scale}) {
      const auto& attrs = tl.layer.prims.at(node_path(node)).attrs;
      if (!attrs.count(op_name(p)) || attrs.at(op_name(p)).samples.empty()) continue;
      for (size_t k = 0; k < tl.scene.animations.size(); ++k) {
        const auto& chs = tl.scene.animations[k].channels;
        if (std::any_of(chs.begin(), chs.end(),
                        [&](const Channel& c) { return c.node == node && c.path == p; }))
          continue;
        const auto [start, end] = tl.ranges[k];
        for (double u : {0.01, 0.25, 0.5, 0.75, 1.0})
          expect_near(
              tl.at(node_path(node), op_name(p),
                    start + 2 * sgv::exporters::kUsdHoldGap +
                        u * (end - start - 2 * sgv::exporters::kUsdHoldGap)),
              rest_of(tl.scene.nodes[static_cast<size_t>(node)], p), p == Path::Rotation ? 4 : 3,
              "node " + std::to_string(node) + " " + op_name(p) + " during " + tl.scene.animations[k].name);
      }
    }
  // The default values are the rest pose.
  for (int node : {4, 5})
    for (Path p : {Path::Translation, Path::Rotation, Path::Scale})
      if (tl.layer.prims.at(node_path(node)).attrs.count(op_name(p)))
        expect_near(tl.at(node_path(node), op_name(p), usd_test::kDefault),
                    rest_of(tl.scene.nodes[static_cast<size_t>(node)], p), p == Path::Rotation ? 4 : 3,
                    "default");
  // Node 5's scale is animated by the mirror only: before, during the others and after, it is (1,1,1).
  expect_near(tl.at(kCopy, "xformOp:scale", 0), {1, 1, 1, 0}, 3, "start");
  expect_near(tl.at(kCopy, "xformOp:scale", 132), {1, 1, 1, 0}, 3, "end of the timeline");
}

// world(end) = G * world(start) for the moving node, with G written by hand for the synthetic operations.
TEST(UsdAnimation, WorldPoseAtTheEndIsTheOperation) {
  Timeline tl;
  using M = usd_test::Mat4;
  const M rot2 = {-1, 0, 0,  0, 0, 1, 0,   0,
                  0,  0, -1, 0, 1, 0, 0.5, 1};  // 2-fold about y through (0.5, *, 0.25)
  const M mirror = {1, 0, 0,  0, 0, 1,   0,   0,
                    0, 0, -1, 0, 0, 0.5, 0.7, 1};  // z -> 0.7 - z (plane z = 0.35), y + 0.5
  const M* ops[] = {&rot2, &mirror};
  for (int k = 0; k < 2; ++k) {
    const auto [start, end] = tl.ranges[static_cast<size_t>(k)];
    // At exactly `start` the previous operation's end pose still shows: the start pose is the rest pose, the
    // attributes' default values (which the timeline returns to between operations, see the rest-pose test).
    (void)start;
    const M expected = usd_test::mul(*ops[k], usd_test::world_matrix(tl.layer, kCopy, usd_test::kDefault));
    const M got = usd_test::world_matrix(tl.layer, kCopy, end);
    for (int i = 0; i < 16; ++i)
      EXPECT_NEAR(got[static_cast<size_t>(i)], expected[static_cast<size_t>(i)], 1e-12) << k << " " << i;
  }
  // The mirror turns the handedness: determinant of the 3x3 part is -1 at the end, +1 at the start.
  auto det = [](const M& m) {
    return m[0] * (m[5] * m[10] - m[9] * m[6]) - m[4] * (m[1] * m[10] - m[9] * m[2]) +
           m[8] * (m[1] * m[6] - m[5] * m[2]);
  };
  EXPECT_NEAR(det(usd_test::world_matrix(tl.layer, kCopy, usd_test::kDefault)), 1, 1e-12);
  EXPECT_NEAR(det(usd_test::world_matrix(tl.layer, kCopy, tl.ranges[1].second)), -1, 1e-12);
}

TEST(UsdAnimation, TimeCodesPerSecondOption) {
  auto s = usd_test::synthetic_scene();
  sgv::exporters::UsdOptions o;
  o.time_codes_per_second = 60;
  const auto layer = usd_test::parse_usda(sgv::exporters::to_usda(s, o));
  EXPECT_DOUBLE_EQ(layer.meta.at("endTimeCode").number(), 5.5 * 60);
  EXPECT_DOUBLE_EQ(layer.meta.at("customLayerData").at("operations").at("op2").at("startTimeCode").number(),
                   120);
  o.time_codes_per_second = 0;
  EXPECT_THROW(sgv::exporters::to_usda(s, o), std::invalid_argument);
}
