// Test helpers: the International Tables' operations as spglib holds them, as exact sgv::Op.
#pragma once
#include <spglib.h>

#include <cmath>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "sgv/symmetry/space_group.hpp"

namespace sgv {
// GoogleTest prints an Op as its triplet.
inline void PrintTo(const Op& op, std::ostream* os) {
  *os << op.triplet();
}
}  // namespace sgv

namespace sgv::test {

// spg_get_symmetry_from_database: the conventional cell's general position (centring included), wrapped, in
// spglib's order.
inline std::vector<Op> spglib_op_list(int hall) {
  static int rot[192][3][3];
  static double tr[192][3];
  int n = spg_get_symmetry_from_database(rot, tr, hall);
  std::vector<Op> ops;
  for (int i = 0; i < n; ++i) {
    Op o;
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) o.rot[a][b] = rot[i][a][b];
      o.tran[a] = static_cast<int>(std::lround(tr[i][a] * kDen));
    }
    ops.push_back(o.wrapped());
  }
  return ops;
}

// The same as a set.
inline std::set<Op> spglib_ops(int hall) {
  std::vector<Op> ops = spglib_op_list(hall);
  return std::set<Op>(ops.begin(), ops.end());
}

inline std::set<IMat3> spglib_rotations(int hall) {
  std::set<IMat3> r;
  for (const Op& o : spglib_ops(hall)) r.insert(o.rot);
  return r;
}

// spglib's Hall number of (number, choice), e.g. (227, "2") -> 526; 0 if none.
inline int spglib_hall(int number, const std::string& choice) {
  for (int h = 1; h <= 530; ++h) {
    SpglibSpacegroupType t = spg_get_spacegroup_type(h);
    if (t.number == number && choice == t.choice) return h;
  }
  return 0;
}

inline std::set<Op> op_set(const std::vector<Operation>& ops) {
  std::set<Op> s;
  for (const Operation& o : ops) s.insert(o.op);
  return s;
}

// The Cartesian affine matrix of an exact op in basis B (columns = cell vectors): B W B^-1, B w.
inline ga::Mat4 cartesian(const Op& op, const ga::Mat3& b) {
  ga::Mat3 binv{};
  double det = b[0][0] * (b[1][1] * b[2][2] - b[1][2] * b[2][1]) -
               b[0][1] * (b[1][0] * b[2][2] - b[1][2] * b[2][0]) +
               b[0][2] * (b[1][0] * b[2][1] - b[1][1] * b[2][0]);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      int i1 = (j + 1) % 3, i2 = (j + 2) % 3, j1 = (i + 1) % 3, j2 = (i + 2) % 3;
      binv[i][j] = (b[i1][j1] * b[i2][j2] - b[i1][j2] * b[i2][j1]) / det;
    }
  ga::Mat4 m{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l) m[i][j] += b[i][k] * op.rot[k][l] * binv[l][j];
    for (int k = 0; k < 3; ++k) m[i][3] += b[i][k] * op.tran[k] / double(kDen);
  }
  m[3][3] = 1;
  return m;
}

inline double max_diff(const ga::Mat4& a, const ga::Mat4& b) {
  double w = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) w = std::max(w, std::abs(a[i][j] - b[i][j]));
  return w;
}

}  // namespace sgv::test
