// Helpers shared by the operation analysis (element.cpp) and the element enumeration (elements.cpp).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "sgv/symmetry/op.hpp"
#include "sgv/symmetry/rational.hpp"

namespace sgv::detail {

IVec3 primitive(IVec3 u);
IVec3 cross(const IVec3& a, const IVec3& b);
RVec3 mat_vec(const IMat3& w, const RVec3& x);
Rational dot(const IVec3& r, const RVec3& x);
bool congruent(const RVec3& a, const RVec3& b);  // equal modulo integer vectors
// ITA's text for the line p + t u ("x,x-1/6,1/6") and its canonical point on the line.
std::string line_text(const IVec3& u, const RVec3& p);
RVec3 canonical_line_point(const IVec3& u, const RVec3& p);

// A plane row . x = d with ITA's text, point and in-plane lattice basis (an axis among them when possible).
struct PlaneGeometry {
  IVec3 row{};
  Rational d;
  RVec3 point{};
  std::array<IVec3, 2> basis{};
  std::string text;
};
PlaneGeometry plane_geometry(const IVec3& row, Rational d);

}  // namespace sgv::detail
