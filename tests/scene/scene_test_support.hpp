// Test support for the scene stage: a SpaceGroup filled straight from spglib (the International Tables), with
// a cell whose metric the point group preserves, and an evaluator of the scene model's node transforms at a
// time of one animation (glTF semantics: LINEAR = lerp / slerp, STEP = hold). Written independently of
// src/scene.
#pragma once
#include <spglib.h>

#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "../symmetry/spglib_support.hpp"
#include "sgv/ga/euclidean.hpp"
#include "sgv/scene/scene.hpp"
#include "sgv/symmetry/op.hpp"
#include "sgv/symmetry/space_group.hpp"

namespace sgv::test {

using M4 = ga::Mat4;  // products and differences: ga::matmul, ga::max_abs_diff (sgv/ga/linalg.hpp)

// The point p moved by the affine matrix m (rows of [R | t]).
inline std::array<double, 3> apply(const M4& m, const std::array<double, 3>& p) {
  std::array<double, 3> r{};
  for (int i = 0; i < 3; ++i) r[i] = m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2] + m[i][3];
  return r;
}

inline M4 m4_identity() {
  M4 m{};
  for (int i = 0; i < 4; ++i) m[i][i] = 1;
  return m;
}
// A SpaceGroup from spglib only: operations, centring, setting, and a generic cell whose metric is the
// average of a generic metric over the point group (so every operation is an isometry), and each operation's
// versor from its Cartesian matrix.
inline SpaceGroup spglib_group(int hall) {
  SpaceGroup g;
  SpglibSpacegroupType t = spg_get_spacegroup_type(hall);
  g.setting.number = t.number;
  g.setting.hall_number = hall;
  g.setting.hm = t.international_short;
  g.setting.hm_full = t.international_full;
  g.setting.hall = t.hall_symbol;
  g.setting.choice = t.choice;
  auto ops = spglib_op_list(hall);
  // Generic metric: lengths 5, 6.5, 8; angles 80, 95, 103 degrees.
  const double a = 5, b = 6.5, c = 8, al = 80 * M_PI / 180, be = 95 * M_PI / 180, ga = 103 * M_PI / 180;
  double G0[3][3] = {{a * a, a * b * std::cos(ga), a * c * std::cos(be)},
                     {a * b * std::cos(ga), b * b, b * c * std::cos(al)},
                     {a * c * std::cos(be), b * c * std::cos(al), c * c}};
  double G[3][3] = {};
  std::map<IMat3, int> pg;
  for (const auto& op : ops) pg[op.rot] = 1;
  for (const auto& [W, unused] : pg)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k)
          for (int l = 0; l < 3; ++l) G[i][j] += W[k][i] * G0[k][l] * W[l][j] / double(pg.size());
  // Cholesky G = R^T R with R upper triangular: columns of R are a, b, c with a along x, b in the xy plane.
  double R[3][3] = {};
  R[0][0] = std::sqrt(G[0][0]);
  R[0][1] = G[0][1] / R[0][0];
  R[0][2] = G[0][2] / R[0][0];
  R[1][1] = std::sqrt(G[1][1] - R[0][1] * R[0][1]);
  R[1][2] = (G[1][2] - R[0][1] * R[0][2]) / R[1][1];
  R[2][2] = std::sqrt(G[2][2] - R[0][2] * R[0][2] - R[1][2] * R[1][2]);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) g.basis[i][j] = R[i][j];
  g.cell.a = std::sqrt(G[0][0]);
  g.cell.b = std::sqrt(G[1][1]);
  g.cell.c = std::sqrt(G[2][2]);
  g.cell.alpha = std::acos(G[1][2] / (g.cell.b * g.cell.c)) * 180 / M_PI;
  g.cell.beta = std::acos(G[0][2] / (g.cell.a * g.cell.c)) * 180 / M_PI;
  g.cell.gamma = std::acos(G[0][1] / (g.cell.a * g.cell.b)) * 180 / M_PI;
  for (const auto& op : ops) {
    // the versor through the full Cl(4,1) algebra (Cartan-Dieudonne from the matrix), not the closure
    g.operations.push_back(
        {op, ga::normalized(ga::euclidean_versor(ga::from_matrix(cartesian(op, g.basis))))});
    if (op.rot == Op::identity().rot) g.centring.push_back(op);
  }
  g.characteristic_vectors = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  return g;
}

// --- evaluation of the scene model ---

inline M4 trs_matrix(const scene::Vec3d& t, const scene::Quat& q, const scene::Vec3d& s) {
  double x = q[0], y = q[1], z = q[2], w = q[3];
  double n = std::sqrt(x * x + y * y + z * z + w * w);
  x /= n;
  y /= n;
  z /= n;
  w /= n;
  double R[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                    {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                    {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
  M4 m = m4_identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m[i][j] = R[i][j] * s[j];
    m[i][3] = t[i];
  }
  return m;
}

// Value of a channel at time t (clamped), glTF sampler semantics.
inline std::vector<double> sample(const scene::Channel& c, double t) {
  int width = c.path == scene::Path::Rotation ? 4 : 3;
  int n = int(c.times.size());
  auto key = [&](int i) {
    return std::vector<double>(c.values.begin() + i * width, c.values.begin() + (i + 1) * width);
  };
  if (t <= c.times.front()) return key(0);
  if (t >= c.times.back()) return key(n - 1);
  int i = 0;
  while (i + 1 < n && c.times[i + 1] <= t) ++i;
  if (c.interpolation == scene::Interpolation::Step) return key(i);
  double u = (t - c.times[i]) / (c.times[i + 1] - c.times[i]);
  auto a = key(i), b = key(i + 1);
  std::vector<double> r(width);
  if (width == 4) {
    double d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
    if (d < 0) {
      for (auto& x : b) x = -x;
      d = -d;
    }
    double th = std::acos(std::min(1.0, d));
    double wa = 1 - u, wb = u;
    if (th > 1e-9) {
      wa = std::sin((1 - u) * th) / std::sin(th);
      wb = std::sin(u * th) / std::sin(th);
    }
    for (int k = 0; k < 4; ++k) r[k] = wa * a[k] + wb * b[k];
  } else {
    for (int k = 0; k < 3; ++k) r[k] = (1 - u) * a[k] + u * b[k];
  }
  return r;
}

// World matrices of all nodes with animation `anim` (or none, -1) applied at time t.
inline std::vector<M4> world_matrices(const scene::Scene& s, int anim, double t) {
  int n = int(s.nodes.size());
  std::vector<scene::Transform> local(n);
  for (int i = 0; i < n; ++i) local[i] = s.nodes[i].transform;
  if (anim >= 0)
    for (const auto& c : s.animations[anim].channels) {
      auto v = sample(c, t);
      auto& tr = local[c.node];
      if (c.path == scene::Path::Translation)
        tr.translation = {v[0], v[1], v[2]};
      else if (c.path == scene::Path::Scale)
        tr.scale = {v[0], v[1], v[2]};
      else
        tr.rotation = {v[0], v[1], v[2], v[3]};
    }
  std::vector<M4> world(n, m4_identity());
  std::vector<int> parent(n, -1);
  for (int i = 0; i < n; ++i)
    for (int ch : s.nodes[i].children) parent[ch] = i;
  std::vector<bool> done(n, false);
  std::function<void(int)> visit = [&](int i) {
    if (done[i]) return;
    M4 m = trs_matrix(local[i].translation, local[i].rotation, local[i].scale);
    if (parent[i] >= 0) {
      visit(parent[i]);
      m = ga::matmul(world[parent[i]], m);
    }
    world[i] = m;
    done[i] = true;
  };
  for (int i = 0; i < n; ++i) visit(i);
  return world;
}

// G of an operation mapped through the contract's basis/origin: x_scene -> B W B^-1 (x - o) + B w + o.
inline M4 operation_in_scene(const nlohmann::json& sgv, const Op& op) {
  double B[3][3];
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) B[i][j] = sgv["basis"][j][i].get<double>();
  double o[3] = {sgv["origin"][0].get<double>(), sgv["origin"][1].get<double>(),
                 sgv["origin"][2].get<double>()};
  double det = B[0][0] * (B[1][1] * B[2][2] - B[1][2] * B[2][1]) -
               B[0][1] * (B[1][0] * B[2][2] - B[1][2] * B[2][0]) +
               B[0][2] * (B[1][0] * B[2][1] - B[1][1] * B[2][0]);
  double Bi[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      int i1 = (j + 1) % 3, i2 = (j + 2) % 3, j1 = (i + 1) % 3, j2 = (i + 2) % 3;
      Bi[i][j] = (B[i1][j1] * B[i2][j2] - B[i1][j2] * B[i2][j1]) / det;
    }
  M4 F = m4_identity(), Fi = m4_identity(), W = m4_identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      F[i][j] = B[i][j];
      Fi[i][j] = Bi[i][j];
      W[i][j] = op.rot[i][j];
    }
    F[i][3] = o[i];
    W[i][3] = double(op.tran[i]) / kDen;
  }
  for (int i = 0; i < 3; ++i) {
    Fi[i][3] = 0;
    for (int j = 0; j < 3; ++j) Fi[i][3] -= Bi[i][j] * o[j];
  }
  return ga::matmul(F, ga::matmul(W, Fi));
}

}  // namespace sgv::test
