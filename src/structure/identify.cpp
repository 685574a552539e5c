#include "sgv/structure/identify.hpp"

#include "mat3.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <set>
#include <stdexcept>
#include <unordered_set>

extern "C" {
#include <spglib.h>
}

namespace sgv {
namespace {

using Mat3 = ga::Mat3;
using Vec3 = ga::Vec3;

// The 530 settings' operations from spglib's database: a const table built on first use.
const std::vector<std::vector<Op>>& database() {
  static const std::vector<std::vector<Op>> table = [] {
    std::vector<std::vector<Op>> t(530);
    auto rot = std::make_unique<int[][3][3]>(192);
    auto tra = std::make_unique<double[][3]>(192);
    for (int h = 1; h <= 530; ++h) {
      int n = spg_get_symmetry_from_database(rot.get(), tra.get(), h);
      std::vector<Op> ops(n);
      for (int k = 0; k < n; ++k) {
        for (int i = 0; i < 3; ++i) {
          for (int j = 0; j < 3; ++j) ops[k].rot[i][j] = rot[k][i][j];
          ops[k].tran[i] = static_cast<int>(std::lround(tra[k][i] * kDen));
        }
      }
      t[h - 1] = op_set(ops);
    }
    return t;
  }();
  return table;
}

std::vector<IMat3> rotation_multiset(const std::vector<Op>& ops) {
  std::vector<IMat3> r;
  r.reserve(ops.size());
  for (const auto& o : ops) r.push_back(o.rot);
  std::sort(r.begin(), r.end());
  return r;
}

}  // namespace

bool SettingTransform::is_identity() const {
  return !is_origin_shift() && P == Mat3{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
}

bool SettingTransform::is_origin_shift() const {
  return P == Mat3{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}} && (p[0] != 0 || p[1] != 0 || p[2] != 0);
}

std::vector<Op> op_set(const std::vector<Op>& ops) {
  std::vector<Op> s;
  s.reserve(ops.size());
  for (const auto& o : ops) s.push_back(o.wrapped());
  std::sort(s.begin(), s.end());
  s.erase(std::unique(s.begin(), s.end()), s.end());
  return s;
}

std::vector<Op> setting_ops(int hall_number) {
  if (hall_number < 1 || hall_number > 530)
    throw std::invalid_argument("no setting with Hall number " + std::to_string(hall_number));
  return database()[hall_number - 1];
}

void check_group(const std::vector<Op>& ops, const std::string& where) {
  std::vector<Op> s = op_set(ops);
  if (!std::binary_search(s.begin(), s.end(), Op::identity()))
    throw std::invalid_argument(where + "the symmetry operations do not include the identity x,y,z");
  std::unordered_set<Op, OpHash> set(s.begin(), s.end());
  for (const auto& a : s)
    for (const auto& b : s)
      if (!set.count((a * b).wrapped()))
        throw std::invalid_argument(where + "the symmetry operations do not form a group: " + a.triplet() + " times " +
                                    b.triplet() + " gives " + (a * b).wrapped().triplet() + ", which is not listed");
}

Op transform_op(const Op& o, const SettingTransform& t) {
  // x' = P x + p; (W, w) in x' becomes (P^-1 W P, P^-1 (W p + w - p)) in x.
  const Mat3& P = t.P;
  const Mat3 Pi = mat3::inverse(P);
  Op r;
  Vec3 v{};
  for (int i = 0; i < 3; ++i) {
    v[i] = o.tran[i] / double(kDen) - t.p[i];
    for (int j = 0; j < 3; ++j) v[i] += o.rot[i][j] * t.p[j];
  }
  for (int i = 0; i < 3; ++i) {
    double tr = 0;
    for (int j = 0; j < 3; ++j) {
      tr += Pi[i][j] * v[j];
      double m = 0;
      for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l) m += Pi[i][k] * o.rot[k][l] * P[l][j];
      long mi = std::lround(m);
      if (std::abs(m - mi) > 1e-6)
        throw std::invalid_argument("setting transformation makes " + o.triplet() + " non-integral");
      r.rot[i][j] = static_cast<int>(mi);
    }
    double t24 = tr * kDen;
    long ti = std::lround(t24);
    if (std::abs(t24 - ti) > 1e-4)
      throw std::invalid_argument("setting transformation gives " + o.triplet() +
                                  " a translation that is not a multiple of 1/24");
    r.tran[i] = static_cast<int>(ti);
  }
  return r;
}

std::vector<Op> transform_ops(const std::vector<Op>& listed, const SettingTransform& t) {
  std::vector<Op> out;
  out.reserve(listed.size());
  for (const auto& o : listed) out.push_back(transform_op(o, t));
  return op_set(out);
}

SettingMatch identify_setting(const std::vector<Op>& ops, const Cell& cell) {
  const std::vector<Op> s = op_set(ops);
  const auto& db = database();
  const auto rots = rotation_multiset(s);
  // 1. exactly one of the 530 settings
  for (int h = 1; h <= 530; ++h) {
    if (db[h - 1] == s) {
      SettingMatch m;
      m.hall_number = h;
      m.number = spg_get_spacegroup_type(h).number;
      m.exact = true;
      return m;
    }
  }
  // 2. a listed setting with a shifted origin: same linear parts, translations w + (W - I) p (p in 1/24)
  std::unordered_set<Op, OpHash> set(s.begin(), s.end());
  for (int h = 1; h <= 530; ++h) {
    const auto& d = db[h - 1];
    if (d.size() != s.size() || rotation_multiset(d) != rots) continue;
    for (int p0 = 0; p0 < kDen; ++p0)
      for (int p1 = 0; p1 < kDen; ++p1)
        for (int p2 = 0; p2 < kDen; ++p2) {
          const int p[3] = {p0, p1, p2};
          bool all = true;
          for (const auto& o : d) {
            Op c = o;
            for (int i = 0; i < 3; ++i) {
              int t = o.tran[i] - p[i];
              for (int j = 0; j < 3; ++j) t += o.rot[i][j] * p[j];
              c.tran[i] = t;
            }
            if (!set.count(c.wrapped())) {
              all = false;
              break;
            }
          }
          if (all) {
            SettingMatch m;
            m.hall_number = h;
            m.number = spg_get_spacegroup_type(h).number;
            m.transform.p = {p0 / double(kDen), p1 / double(kDen), p2 / double(kDen)};
            return m;
          }
        }
  }
  // 3. a general basis change: spglib standardises two general orbits of the group (spg_get_dataset gives
  // x_s = P x + p); the result is checked by conjugating the listed operations back.
  const Vec3 seeds[2] = {{0.1123, 0.2347, 0.3571}, {0.6311, 0.0937, 0.8219}};
  std::vector<std::array<double, 3>> pos;
  std::vector<int> types;
  for (int k = 0; k < 2; ++k) {
    std::vector<Vec3> orbit;
    for (const auto& o : s) {
      Vec3 x{};
      for (int i = 0; i < 3; ++i) {
        x[i] = o.tran[i] / double(kDen);
        for (int j = 0; j < 3; ++j) x[i] += o.rot[i][j] * seeds[k][j];
        x[i] -= std::floor(x[i]);
      }
      bool dup = false;
      for (const auto& y : orbit) dup = dup || fract_distance(x, y) < 1e-6;
      if (!dup) orbit.push_back(x);
    }
    for (const auto& x : orbit) {
      pos.push_back({x[0], x[1], x[2]});
      types.push_back(k + 1);
    }
  }
  double lattice[3][3];
  for (int j = 0; j < 3; ++j) {
    Vec3 e{};
    e[j] = 1;
    Vec3 c = cartesian(cell, e);
    for (int i = 0; i < 3; ++i) lattice[i][j] = c[i];
  }
  SpglibDataset* ds = spg_get_dataset(lattice, reinterpret_cast<double(*)[3]>(pos.data()), types.data(),
                                      static_cast<int>(pos.size()), 1e-5);
  if (!ds) throw std::invalid_argument("the symmetry operations match none of the 530 space-group settings");
  SettingMatch m;
  m.hall_number = ds->hall_number;
  m.number = ds->spacegroup_number;
  for (int i = 0; i < 3; ++i) {
    m.transform.p[i] = ds->origin_shift[i];
    for (int j = 0; j < 3; ++j) m.transform.P[i][j] = ds->transformation_matrix[i][j];
  }
  spg_free_dataset(ds);
  bool ok = false;
  try {
    ok = transform_ops(db[m.hall_number - 1], m.transform) == s;
  } catch (const std::invalid_argument&) {
    ok = false;
  }
  if (!ok)
    throw std::invalid_argument("the symmetry operations match none of the 530 space-group settings (spglib finds " +
                                std::to_string(m.number) + " but the operations differ)");
  return m;
}

}  // namespace sgv
