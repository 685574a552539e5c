// 3x3 helpers shared by the structure stage's sources (settings, cells).
#pragma once
#include <cmath>
#include <stdexcept>

#include "sgv/ga/conformal.hpp"

namespace sgv::mat3 {

inline ga::Mat3 mul(const ga::Mat3& a, const ga::Mat3& b) {
  ga::Mat3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) r[i][j] += a[i][k] * b[k][j];
  return r;
}

inline ga::Vec3 mul(const ga::Mat3& a, const ga::Vec3& v) {
  ga::Vec3 r{};
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) r[i] += a[i][k] * v[k];
  return r;
}

// The adjugate over the determinant; throws std::invalid_argument for a singular matrix.
inline ga::Mat3 inverse(const ga::Mat3& m) {
  double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
               m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  if (std::abs(det) < 1e-12) throw std::invalid_argument("singular setting transformation or basis");
  ga::Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      int i1 = (j + 1) % 3, i2 = (j + 2) % 3, j1 = (i + 1) % 3, j2 = (i + 2) % 3;
      r[i][j] = (m[i1][j1] * m[i2][j2] - m[i1][j2] * m[i2][j1]) / det;
    }
  return r;
}

}  // namespace sgv::mat3
