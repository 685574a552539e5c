// Test helpers of the diagram tests: spglib's operations (tests/symmetry/spglib_support.hpp) as exact
// fractions, and their lattice translates. Nothing here goes through sgv's own element code.
#pragma once
#include <array>
#include <vector>

#include "../symmetry/spglib_support.hpp"
#include "sgv/symmetry/rational.hpp"

namespace sgv::test {

struct ExactOp {
  std::array<std::array<int, 3>, 3> W;
  std::array<Rational, 3> w;
};

// spg_get_symmetry_from_database's general position of a Hall number, centring included, w in [0, 1).
inline std::vector<ExactOp> spglib_exact_ops(int hall) {
  std::vector<ExactOp> ops;
  for (const Op& op : spglib_op_list(hall)) {
    ExactOp o;
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) o.W[a][b] = op.rot[a][b];
      o.w[a] = Rational::from24(op.tran[a]);
    }
    ops.push_back(o);
  }
  return ops;
}

// Every (W, w + t) with t an integer vector in [-reach, reach]^3.
template <class F>
void for_each_translate(const std::vector<ExactOp>& ops, int reach, F f) {
  for (const ExactOp& o : ops)
    for (int t0 = -reach; t0 <= reach; ++t0)
      for (int t1 = -reach; t1 <= reach; ++t1)
        for (int t2 = -reach; t2 <= reach; ++t2) {
          ExactOp s = o;
          s.w[0] += Rational(t0), s.w[1] += Rational(t1), s.w[2] += Rational(t2);
          f(s);
        }
}

}  // namespace sgv::test
