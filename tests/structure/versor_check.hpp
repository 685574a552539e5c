// Shared by the structure tests: an Operation's versor, read in a cell, must be its exact Op.
#pragma once
#include <gtest/gtest.h>

#include "sgv/structure/structure.hpp"

namespace sgv_test {

// Cartesian image of fractional points under (W, w) against the versor's matrix, to 1e-8 angstrom.
inline void expect_versor_is_op(const sgv::Operation& o, const sgv::Cell& cell, const std::string& what) {
  const sgv::ga::Mat4 M = sgv::ga::to_matrix(o.versor);
  for (const sgv::ga::Vec3& x :
       {sgv::ga::Vec3{0, 0, 0}, sgv::ga::Vec3{0.1, 0.2, 0.3}, sgv::ga::Vec3{0.7, -0.4, 0.9}}) {
    sgv::ga::Vec3 y{};
    for (int i = 0; i < 3; ++i) {
      y[i] = o.op.tran[i] / double(sgv::kDen);
      for (int j = 0; j < 3; ++j) y[i] += o.op.rot[i][j] * x[j];
    }
    const sgv::ga::Vec3 cx = sgv::cartesian(cell, x), cy = sgv::cartesian(cell, y);
    for (int i = 0; i < 3; ++i) {
      double v = M[i][3];
      for (int j = 0; j < 3; ++j) v += M[i][j] * cx[j];
      ASSERT_NEAR(v, cy[i], 1e-8) << what << " " << o.op.triplet();
    }
  }
}

}  // namespace sgv_test
