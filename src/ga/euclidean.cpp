// Compact Euclidean versors <-> full Cl(4,1) multivectors, and their affine matrices (see euclidean.hpp).
#include "sgv/ga/euclidean.hpp"

#include <cmath>
#include <stdexcept>

namespace sgv::ga {
namespace {

constexpr Blade kEplus = 0b01000, kEminus = 0b10000;

// The Cl(4,1) blade of a compact blade without einf, and the pair (e+, e-) that its einf blade splits into:
// X einf = X e+ + X e- (einf the last factor, so no reordering sign).
Blade euclidean_part(int blade) { return static_cast<Blade>(blade & 7); }

}  // namespace

EuclideanVersor euclidean_versor(const Versor& v) {
  using euclidean_detail::kBladeOf;
  using euclidean_detail::kInf;
  EuclideanVersor e;
  e.parity = v.parity & 1;
  const double scale = max_abs(v.mv), tol = 1e-9 * (scale > 0 ? scale : 1);
  Multivector rest = v.mv;
  for (int i = 0; i < 8; ++i) {
    const int blade = kBladeOf[e.parity][i];
    const Blade b = euclidean_part(blade);
    if (blade & kInf) {
      const double p = rest.c[b | kEplus], m = rest.c[b | kEminus];
      if (std::fabs(p - m) > tol)  // an e0 component: (e- - e+)/2
        throw std::invalid_argument("euclidean_versor: not a Euclidean versor (e0 component): " + to_string(v.mv));
      e.c[i] = 0.5 * (p + m);
      rest.c[b | kEplus] = rest.c[b | kEminus] = 0;
    } else {
      e.c[i] = rest.c[b];
      rest.c[b] = 0;
    }
  }
  if (max_abs(rest) > tol)
    throw std::invalid_argument("euclidean_versor: blades outside the Euclidean versors of parity " +
                                std::to_string(e.parity) + ": " + to_string(v.mv));
  return e;
}

Versor to_versor(const EuclideanVersor& e) {
  using euclidean_detail::kBladeOf;
  using euclidean_detail::kInf;
  Versor v;
  v.mv.c[0] = 0;
  v.parity = e.parity;
  for (int i = 0; i < 8; ++i) {
    const int blade = kBladeOf[e.parity][i];
    const Blade b = euclidean_part(blade);
    if (blade & kInf) v.mv.c[b | kEplus] = v.mv.c[b | kEminus] = e.c[i];
    else v.mv.c[b] = e.c[i];
  }
  return v;
}

Mat4 to_matrix(const EuclideanVersor& v) {
  Mat3 w;
  Vec3 t;
  affine_parts(v, w, t);
  return affine(w, t);
}

void euclidean_detail::throw_not_a_versor() {
  throw std::invalid_argument("normalized: not a Euclidean versor (A ~A = 0)");
}

}  // namespace sgv::ga
