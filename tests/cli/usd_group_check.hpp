// Checks an exported group's .usda against the scene contract (docs/scene.md) as USD carries it:
// customLayerData.sgv has `basis` (a, b, c in scene coordinates) and `origin`; customLayerData.operations
// lists each operation's "xyz", time range and moving prims. For each operation and each moving prim, read
// with the tests' own USDA reader: world(end of its range) = G * world(rest), G the operation x -> W x + w
// mapped through basis/origin, and the prim is back at rest in the middle of every other operation's range
// that does not move it.
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include "../exporters/usd_reader.hpp"
#include "sgv/symmetry/op.hpp"

namespace usd_test {

// G in scene coordinates, column-major: p -> B (W B^-1 (p - o) + w) + o.
inline Mat4 scene_operation(const std::string& xyz, const Value& basis, const Value& origin) {
  const sgv::Op op = sgv::parse_triplet(xyz);
  double B[3][3], Bi[3][3], o[3];
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i)
      B[i][j] = basis.items.at(static_cast<size_t>(j)).items.at(static_cast<size_t>(i)).number();
    o[j] = origin.items.at(static_cast<size_t>(j)).number();
  }
  const double det = B[0][0] * (B[1][1] * B[2][2] - B[1][2] * B[2][1]) -
                     B[0][1] * (B[1][0] * B[2][2] - B[1][2] * B[2][0]) +
                     B[0][2] * (B[1][0] * B[2][1] - B[1][1] * B[2][0]);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const int i1 = (j + 1) % 3, i2 = (j + 2) % 3, j1 = (i + 1) % 3, j2 = (i + 2) % 3;
      Bi[i][j] = (B[i1][j1] * B[i2][j2] - B[i1][j2] * B[i2][j1]) / det;
    }
  double W[3][3], w[3];
  for (int i = 0; i < 3; ++i) {
    w[i] = op.tran[static_cast<size_t>(i)] / static_cast<double>(sgv::kDen);
    for (int j = 0; j < 3; ++j) W[i][j] = op.rot[static_cast<size_t>(i)][static_cast<size_t>(j)];
  }
  // L = B W B^-1; t = B w + o - L o.
  double L[3][3] = {}, BW[3][3] = {};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) BW[i][j] += B[i][k] * W[k][j];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) L[i][j] += BW[i][k] * Bi[k][j];
  Mat4 g = identity();
  for (int i = 0; i < 3; ++i) {
    double t = o[i];
    for (int k = 0; k < 3; ++k) t += B[i][k] * w[k] - L[i][k] * o[k];
    g[static_cast<size_t>(12 + i)] = t;
    for (int j = 0; j < 3; ++j) g[static_cast<size_t>(j * 4 + i)] = L[i][j];
  }
  return g;
}

inline double max_diff(const Mat4& a, const Mat4& b) {
  double d = 0;
  for (size_t i = 0; i < 16; ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

struct GroupCheck {
  size_t operations = 0, poses = 0;
  std::vector<std::string> failures;
};

// Geometry of the composed stage (parse_usda composes the layer's internal references): the Mesh prims
// outside `class` scopes, how many of them got their content through a reference, and those without
// points/indices.
struct MeshCheck {
  size_t meshes = 0, referencing = 0;
  std::vector<std::string> empty;
};
inline MeshCheck check_meshes(const Layer& l) {
  MeshCheck r;
  for (const auto& [path, p] : l.prims) {
    if (p.type != "Mesh") continue;
    bool abstract = false;
    for (const Prim* a = &p; a && !abstract; a = a->parent.empty() ? nullptr : &l.prims.at(a->parent))
      abstract = a->specifier == "class";
    if (abstract) continue;
    ++r.meshes;
    if (p.meta.find("references")) ++r.referencing;
    auto has = [&](const char* a) {
      auto it = p.attrs.find(a);
      return it != p.attrs.end() && !it->second.value.items.empty();
    };
    if (!has("points") || !has("faceVertexIndices") || !has("faceVertexCounts")) r.empty.push_back(path);
  }
  return r;
}

inline GroupCheck check_group_layer(const Layer& l, double tol) {
  GroupCheck r;
  const Value& d = l.meta.at("customLayerData");
  const Value& sgv = d.at("sgv");
  const Value& ops = d.at("operations");
  std::vector<std::pair<double, double>> ranges;
  for (const auto& [key, op] : ops.entries)
    ranges.push_back({op.at("startTimeCode").number(), op.at("endTimeCode").number()});
  for (size_t k = 0; k < ops.entries.size(); ++k) {
    const auto& [key, op] = ops.entries[k];
    ++r.operations;
    std::string xyz = op.at("xyz").text;
    if (xyz.size() < 2 || xyz.front() != '"' || xyz.back() != '"') {
      r.failures.push_back(key + ": xyz not quoted: " + xyz);
      continue;
    }
    xyz = xyz.substr(1, xyz.size() - 2);
    const Mat4 g = scene_operation(xyz, sgv.at("basis"), sgv.at("origin"));
    const Value* moving = op.find("moving_prims");
    if (!moving || moving->items.empty()) {
      r.failures.push_back(key + " (" + xyz + "): no moving prims");
      continue;
    }
    for (const auto& m : moving->items) {
      const Mat4 rest = world_matrix(l, m.text, kDefault);
      const Mat4 end = world_matrix(l, m.text, ranges[k].second);
      const double e = max_diff(end, mul(g, rest));
      ++r.poses;
      if (e > tol)
        r.failures.push_back(key + " (" + xyz + ") " + m.text +
                             ": world(end) differs from G world(rest) by " + std::to_string(e));
      // Back at rest in the middle of the next operation that does not move it.
      for (size_t j = k + 1; j < ranges.size(); ++j) {
        const Value* mj = ops.entries[j].second.find("moving_prims");
        bool moves = false;
        if (mj)
          for (const auto& x : mj->items) moves = moves || x.text == m.text;
        if (moves) continue;
        const double mid = 0.5 * (ranges[j].first + ranges[j].second);
        const double er = max_diff(world_matrix(l, m.text, mid), rest);
        if (er > tol)
          r.failures.push_back(key + " " + m.text + ": not at rest during " + ops.entries[j].first + " (" +
                               std::to_string(er) + ")");
        break;
      }
    }
  }
  return r;
}

}  // namespace usd_test
