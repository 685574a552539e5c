#include "sgv/structure/identify.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <unordered_set>

extern "C" {
#include <spglib.h>
}

namespace sgv {
namespace {

using Vec3 = ga::Vec3;
using I64 = std::int64_t;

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

I64 det3(const IMat3& m) {
  return I64(m[0][0]) * (I64(m[1][1]) * m[2][2] - I64(m[1][2]) * m[2][1]) -
         I64(m[0][1]) * (I64(m[1][0]) * m[2][2] - I64(m[1][2]) * m[2][0]) +
         I64(m[0][2]) * (I64(m[1][0]) * m[2][1] - I64(m[1][1]) * m[2][0]);
}

// adj(m) = det(m) m^-1
std::array<std::array<I64, 3>, 3> adjugate(const IMat3& m) {
  std::array<std::array<I64, 3>, 3> r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      int i1 = (j + 1) % 3, i2 = (j + 2) % 3, j1 = (i + 1) % 3, j2 = (i + 2) % 3;
      r[i][j] = I64(m[i1][j1]) * m[i2][j2] - I64(m[i1][j2]) * m[i2][j1];
    }
  return r;
}

// The smallest divisor d of `grid` with x within tol of a multiple of 1/d; 0 when there is none.
int denominator_of(double x, int grid, double tol) {
  for (int d = 1; d <= grid; ++d)
    if (grid % d == 0 && std::abs(x * d - std::round(x * d)) <= tol * d) return d;
  return 0;
}

// spglib's (P, p) as exact fractions. P relates two lattices of the same group: entries in 1/24 (1/2 for F,
// I, C centring, 1/3 for rhombohedral axes). A component of p is a fraction (in 1/144: 1/24 of the file's
// cell seen in the listed one) where the operations fix it; where they leave it free (a polar direction)
// spglib's value is arbitrary and any value serves: the nearest multiple of 1/24. The caller verifies the
// result exactly.
SettingTransform exact_transform(const double (&P)[3][3], const double (&p)[3]) {
  constexpr double kTol = 1e-5;
  int den = 1;
  for (const auto& row : P)
    for (double x : row) {
      int d = denominator_of(x, kDen, kTol);
      if (d == 0) throw std::invalid_argument("the basis change found is not rational");
      den = std::lcm(den, d);
    }
  for (double x : p) {
    int d = denominator_of(x, 6 * kDen, kTol);
    den = std::lcm(den, d ? d : kDen);
  }
  IMat3 pn{};
  IVec3 tn{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) pn[i][j] = static_cast<int>(std::lround(P[i][j] * den));
    tn[i] = static_cast<int>(std::lround(p[i] * den));
  }
  return setting_transform(pn, tn, den);
}

// spglib standardises two general orbits of the group (spg_get_dataset gives x_s = P x + p, the default
// setting of the type); the result is checked by conjugating the listed operations back.
SettingMatch spglib_setting(const std::vector<Op>& s, const Cell& cell) {
  const auto& db = database();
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
  double P[3][3], p[3];
  for (int i = 0; i < 3; ++i) {
    p[i] = ds->origin_shift[i];
    for (int j = 0; j < 3; ++j) P[i][j] = ds->transformation_matrix[i][j];
  }
  spg_free_dataset(ds);
  bool ok = false;
  try {
    m.transform = exact_transform(P, p);
    ok = transform_ops(db[m.hall_number - 1], m.transform) == s;
  } catch (const std::invalid_argument&) {
    ok = false;
  }
  if (!ok)
    throw std::invalid_argument(
        "the symmetry operations match none of the 530 space-group settings (spglib finds " +
        std::to_string(m.number) + " but the operations differ)");
  return m;
}

}  // namespace

bool SettingTransform::linear_is_identity() const {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (P_num[i][j] != (i == j ? den : 0)) return false;
  return true;
}

bool SettingTransform::is_identity() const {
  return linear_is_identity() && p_num == IVec3{0, 0, 0};
}

bool SettingTransform::is_origin_shift() const {
  return linear_is_identity() && p_num != IVec3{0, 0, 0};
}

ga::Mat3 SettingTransform::P() const {
  ga::Mat3 m{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[i][j] = P_num[i][j] / double(den);
  return m;
}

Vec3 SettingTransform::p() const {
  return {p_num[0] / double(den), p_num[1] / double(den), p_num[2] / double(den)};
}

SettingTransform setting_transform(const IMat3& P_num, const IVec3& p_num, int den) {
  if (den <= 0) throw std::invalid_argument("setting transformation: denominator " + std::to_string(den));
  if (det3(P_num) == 0) throw std::invalid_argument("singular setting transformation");
  int g = den;
  for (const auto& row : P_num)
    for (int v : row) g = std::gcd(g, v);
  for (int v : p_num) g = std::gcd(g, v);
  SettingTransform t;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) t.P_num[i][j] = P_num[i][j] / g;
    t.p_num[i] = p_num[i] / g;
  }
  t.den = den / g;
  return t;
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
        throw std::invalid_argument(where + "the symmetry operations do not form a group: " + a.triplet() +
                                    " times " + b.triplet() + " gives " + (a * b).wrapped().triplet() +
                                    ", which is not listed");
}

Op transform_op(const Op& o, const SettingTransform& t) {
  // x' = (P x + p) / d (numerators P, p); (W, w) in x' becomes (P^-1 W P, P^-1 (W p + d w - p)) in x,
  // computed as adj(P) (...) / det(P) in integers: exact, or not an operation of the file's lattice.
  const IMat3& P = t.P_num;
  const I64 det = det3(P);
  const auto adj = adjugate(P);
  I64 v[3];  // 24 (W p - p) + d w, in 1/24
  for (int i = 0; i < 3; ++i) {
    v[i] = I64(t.den) * o.tran[i] - I64(kDen) * t.p_num[i];
    for (int j = 0; j < 3; ++j) v[i] += I64(kDen) * o.rot[i][j] * t.p_num[j];
  }
  Op r;
  for (int i = 0; i < 3; ++i) {
    I64 tr = 0;
    for (int j = 0; j < 3; ++j) {
      tr += adj[i][j] * v[j];
      I64 m = 0;
      for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l) m += adj[i][k] * o.rot[k][l] * P[l][j];
      if (m % det != 0)
        throw std::invalid_argument("setting transformation makes " + o.triplet() + " non-integral");
      r.rot[i][j] = static_cast<int>(m / det);
    }
    if (tr % det != 0)
      throw std::invalid_argument("setting transformation gives " + o.triplet() +
                                  " a translation that is not a multiple of 1/24");
    r.tran[i] = static_cast<int>(tr / det);
  }
  return r;
}

std::vector<Op> lattice_translations(const SettingTransform& t) {
  std::vector<Op> gens, out{Op::identity()};
  for (int i = 0; i < 3; ++i) {
    IVec3 e{0, 0, 0};
    e[i] = kDen;
    gens.push_back(transform_op(Op::translation(e), t).wrapped());
  }
  for (size_t k = 0; k < out.size(); ++k)  // closure modulo the file's lattice: |det P| elements at most
    for (const Op& g : gens) {
      Op n = (g * out[k]).wrapped();
      if (std::find(out.begin(), out.end(), n) == out.end()) out.push_back(n);
    }
  return op_set(out);
}

std::vector<Op> transform_ops(const std::vector<Op>& listed, const SettingTransform& t) {
  std::vector<Op> out;
  const std::vector<Op> lattice = lattice_translations(t);
  out.reserve(listed.size() * lattice.size());
  for (const auto& o : listed) {
    const Op c = transform_op(o, t);
    for (const Op& l : lattice) out.push_back(l * c);
  }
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
            m.transform = setting_transform({{{kDen, 0, 0}, {0, kDen, 0}, {0, 0, kDen}}}, {p0, p1, p2}, kDen);
            return m;
          }
        }
  }
  // 3. a general basis change (spglib)
  return spglib_setting(s, cell);
}

Cell symmetrised_cell(const std::vector<Op>& ops, const Cell& cell) {
  const ga::Mat3 B = cell_basis(cell);
  double G[3][3] = {}, avg[3][3] = {};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) G[i][j] += B[k][i] * B[k][j];
  for (const Op& o : ops)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k)
          for (int l = 0; l < 3; ++l) avg[i][j] += o.rot[k][i] * G[k][l] * o.rot[l][j] / double(ops.size());
  Cell c;
  c.a = std::sqrt(avg[0][0]);
  c.b = std::sqrt(avg[1][1]);
  c.c = std::sqrt(avg[2][2]);
  c.alpha = std::acos(avg[1][2] / (c.b * c.c)) * 180 / M_PI;
  c.beta = std::acos(avg[0][2] / (c.a * c.c)) * 180 / M_PI;
  c.gamma = std::acos(avg[0][1] / (c.a * c.b)) * 180 / M_PI;
  return c;
}

SettingMatch standard_setting(const std::vector<Op>& ops, const Cell& cell) {
  // CIF cells fit their operations only to their decimals, and spglib's tolerance is tight
  const std::vector<Op> s = op_set(ops);
  return spglib_setting(s, symmetrised_cell(s, cell));
}

}  // namespace sgv
