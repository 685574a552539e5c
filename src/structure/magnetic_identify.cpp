// Identification of a magnetic CIF's operations with one of the 1651 magnetic space-group types (BNS
// settings, sgv/symmetry/magnetic_group.hpp): exact matching after a setting transformation.
#include <algorithm>
#include <cstdint>
#include <numeric>
#include <set>
#include <stdexcept>
#include <utility>

#include "sgv/structure/identify.hpp"
#include "sgv/symmetry/magnetic_group.hpp"

namespace sgv {
namespace {

using I64 = std::int64_t;
using MagneticSet = std::set<std::pair<Op, int>>;  // (op wrapped to [0, 1), time reversal)

MagneticSet magnetic_set(const std::vector<Op>& ops, const std::vector<int>& time_reversal) {
  MagneticSet m;
  for (size_t k = 0; k < ops.size(); ++k) m.emplace(ops[k].wrapped(), time_reversal[k]);
  return m;
}

I64 det3(const I64 (&m)[3][3]) {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

// (M x + v) / d in 64-bit integers, reduced to a SettingTransform.
SettingTransform reduced(const I64 (&M)[3][3], const I64 (&v)[3], I64 d) {
  if (d < 0) {
    d = -d;
    I64 Mn[3][3], vn[3];
    for (int i = 0; i < 3; ++i) {
      vn[i] = -v[i];
      for (int j = 0; j < 3; ++j) Mn[i][j] = -M[i][j];
    }
    return reduced(Mn, vn, d);
  }
  I64 g = d;
  for (int i = 0; i < 3; ++i) {
    g = std::gcd(g, v[i]);
    for (int j = 0; j < 3; ++j) g = std::gcd(g, M[i][j]);
  }
  IMat3 P{};
  IVec3 p{};
  for (int i = 0; i < 3; ++i) {
    p[i] = static_cast<int>(v[i] / g);
    for (int j = 0; j < 3; ++j) P[i][j] = static_cast<int>(M[i][j] / g);
  }
  return setting_transform(P, p, static_cast<int>(d / g));
}

// a after b: x'' = a(b(x)).
SettingTransform compose(const SettingTransform& a, const SettingTransform& b) {
  I64 M[3][3], v[3];
  for (int i = 0; i < 3; ++i) {
    v[i] = I64(b.den) * a.p_num[i];
    for (int j = 0; j < 3; ++j) {
      M[i][j] = 0;
      for (int k = 0; k < 3; ++k) M[i][j] += I64(a.P_num[i][k]) * b.P_num[k][j];
      v[i] += I64(a.P_num[i][j]) * b.p_num[j];
    }
  }
  return reduced(M, v, I64(a.den) * b.den);
}

// x = P^-1 (x' - p): numerators (d adj(P), -adj(P) p) over det(P).
SettingTransform inverse(const SettingTransform& t) {
  I64 P[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) P[i][j] = t.P_num[i][j];
  I64 adj[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const int r0 = (j + 1) % 3, r1 = (j + 2) % 3, c0 = (i + 1) % 3, c1 = (i + 2) % 3;
      adj[i][j] = P[r0][c0] * P[r1][c1] - P[r0][c1] * P[r1][c0];
    }
  I64 M[3][3], v[3];
  for (int i = 0; i < 3; ++i) {
    v[i] = 0;
    for (int j = 0; j < 3; ++j) {
      M[i][j] = I64(t.den) * adj[i][j];
      v[i] -= adj[i][j] * t.p_num[j];
    }
  }
  return reduced(M, v, det3(P));
}

// The elements (A, a) of the normaliser of a listed setting's group that the search uses: A with entries -1,
// 0, 1 and det +-1 that maps the point group onto itself, a on a grid of 1/8 (1/24 for the hexagonal family).
std::vector<SettingTransform> normaliser(int hall_number) {
  const std::vector<Op> F = setting_ops(hall_number);
  const int number = all_settings().at(hall_number - 1).number;
  std::set<IMat3> rotations;
  for (const Op& o : F) rotations.insert(o.rot);
  std::vector<IMat3> linear;
  {
    for (int code = 0; code < 19683; ++code) {
      IMat3 A{};
      int c = code;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j, c /= 3) A[i][j] = c % 3 - 1;
      I64 Ai[3][3];
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) Ai[i][j] = A[i][j];
      const I64 d = det3(Ai);
      if (d != 1 && d != -1) continue;
      Op a;
      a.rot = A;
      const Op ainv = a.inverse();
      bool keeps = true;
      for (const IMat3& W : rotations) {
        Op w;
        w.rot = W;
        if (!rotations.count((a * w * ainv).rot)) {
          keeps = false;
          break;
        }
      }
      if (keeps) linear.push_back(A);
    }
  }
  // the triclinic normalisers: every unimodular A; origins at 0 (P 1, where a shift changes no operation) or
  // at the inversion centres (P -1)
  const int step = number == 1                      ? kDen
                   : number == 2                    ? kDen / 2
                   : number >= 143 && number <= 194 ? 1
                                                    : kDen / 8;
  const std::set<Op> group(F.begin(), F.end());
  std::vector<SettingTransform> out;
  for (const IMat3& A : linear)
    for (int a0 = 0; a0 < kDen; a0 += step)
      for (int a1 = 0; a1 < kDen; a1 += step)
        for (int a2 = 0; a2 < kDen; a2 += step) {
          IMat3 P{};
          for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) P[i][j] = kDen * A[i][j];
          const SettingTransform n = setting_transform(P, {a0, a1, a2}, kDen);
          bool keeps = true;
          for (const Op& o : F)
            if (!group.count(transform_op(o, n).wrapped())) {
              keeps = false;
              break;
            }
          if (keeps) out.push_back(n);
        }
  return out;
}

// The BNS type's operations in the file's coordinates through x_BNS = t(x_file), with the BNS lattice's
// translations; empty when t does not relate the lattices.
MagneticSet in_file_coordinates(const MagneticSpaceGroup& g, const SettingTransform& t) {
  MagneticSet out;
  try {
    const std::vector<Op> lattice = lattice_translations(t);
    for (const MagneticOperation& o : g.operations) {
      const Op c = transform_op(o.operation.op, t);
      for (const Op& l : lattice) out.emplace((l * c).wrapped(), o.time_reversal);
    }
  } catch (const std::invalid_argument&) {
    out.clear();
  }
  return out;
}

std::vector<Op> spatial(const MagneticSet& m, bool unprimed_only) {
  std::vector<Op> out;
  for (const auto& [op, t] : m)
    if (!unprimed_only || t > 0) out.push_back(op);
  return op_set(out);
}

}  // namespace

MagneticGroupId identify_magnetic_group(const std::vector<Op>& ops, const std::vector<int>& time_reversal,
                                        const Cell& cell) {
  const MagneticSet m = magnetic_set(ops, time_reversal);
  // time reversal is a homomorphism: the sign of a product is the product of the signs
  for (const auto& [a, ta] : m)
    for (const auto& [b, tb] : m) {
      const Op ab = (a * b).wrapped();
      if (!m.count({ab, ta * tb}))
        throw std::invalid_argument(
            "the time reversals do not multiply as the operations do: " + a.triplet() + (ta < 0 ? "'" : "") +
            " times " + b.triplet() + (tb < 0 ? "'" : "") + " gives " + ab.triplet() +
            (ta * tb < 0 ? "'" : "") + ", which is not listed");
    }
  MagneticGroupId id;
  id.type = 1;
  for (const auto& [op, t] : m) {
    if (t > 0) continue;
    const bool pure = op.rot == Op{}.rot;
    const bool zero = op.tran == IVec3{0, 0, 0};
    if (pure && zero) id.type = 2;
    if (pure && !zero && id.type != 2) id.type = 4;
    if (!pure && id.type == 1) id.type = 3;
  }
  const std::vector<Op> family = spatial(m, false);
  const int number = identify_setting(id.type == 4 ? spatial(m, true) : family, cell).number;
  const SettingMatch to_standard = standard_setting(family, cell);
  std::vector<SettingTransform> normalising;  // computed when a candidate needs it
  bool normalising_done = false;
  for (const MagneticSpaceGroupType& type : all_magnetic_types()) {
    if (type.type != id.type || type.number != number) continue;
    const MagneticSpaceGroup g = make_magnetic_space_group(type.uni_number);
    MagneticSet table;
    for (const MagneticOperation& o : g.operations) table.emplace(o.operation.op.wrapped(), o.time_reversal);
    SettingMatch bns_standard;
    try {
      bns_standard = standard_setting(spatial(table, false), g.cell);
    } catch (const std::invalid_argument&) {
      continue;
    }
    if (bns_standard.hall_number != to_standard.hall_number) continue;
    if (!normalising_done) {
      normalising = normaliser(to_standard.hall_number);
      normalising_done = true;
    }
    const SettingTransform from_standard = inverse(bns_standard.transform);
    for (const SettingTransform& n : normalising) {
      const SettingTransform t = compose(from_standard, compose(n, to_standard.transform));
      if (in_file_coordinates(g, t) != m) continue;
      id.uni_number = type.uni_number;
      id.bns_number = type.bns_number;
      id.bns_symbol = type.bns_symbol;
      id.og_number = type.og_number;
      id.og_symbol = type.og_symbol;
      id.to_bns = t;
      return id;
    }
  }
  return id;
}

}  // namespace sgv
