// Compact Euclidean versors of the conformal model: the hot path of group generation.
//
// The versors of Euclidean isometries (products of planes n + d einf) never contain e0, so they live in the
// subalgebra spanned by e1, e2, e3 and the null vector einf (einf^2 = 0, einf anticommutes with e1, e2, e3): a
// degenerate Cl(3,0,1), as in plane-based geometric algebra (klein's motors). An even versor has 8 coefficients
//   {1, e12, e13, e23, e1inf, e2inf, e3inf, e123inf},
// an odd one the 8 coefficients
//   {e1, e2, e3, e123, einf, e12inf, e13inf, e23inf}
// (blade "e12inf" = e1 e2 einf; einf = e- + e+ as in multivector.hpp). So V = A + B einf with A, B in Cl(3):
// the first four coefficients are A, the last four are B. A product of two versors is 64 multiply-adds (16 of
// them vanish because einf^2 = 0), and the affine matrix comes straight from A and B: V = A T_t with
// T_t = 1 + 1/2 t einf (seed eq. A.10), so the linear part is A's rotation (a quaternion) and t = 2 A^-1 B.
#pragma once
#include <array>
#include <cmath>
#include <utility>

#include "sgv/ga/conformal.hpp"

namespace sgv::ga {

struct EuclideanVersor {
  std::array<double, 8> c{1, 0, 0, 0, 0, 0, 0, 0};  // see the blade order above; identity by default
  int parity = 0;                                     // 0 even (coefficients on even blades), 1 odd
};

namespace euclidean_detail {

// Blades as bitmasks over (e1, e2, e3, einf) = bits 0..3, factors in increasing order.
inline constexpr int kInf = 8;
inline constexpr int kBladeOf[2][8] = {{0, 3, 5, 6, 9, 10, 12, 15}, {1, 2, 4, 7, 8, 11, 13, 14}};

// Geometric product of basis blades a b = sign * blade (a xor b); sign 0 when einf meets einf.
struct BladeProduct {
  int blade = 0;
  int sign = 0;
};
constexpr BladeProduct blade_product(int a, int b) {
  if (a & b & kInf) return {0, 0};
  int swaps = 0;
  for (int x = a >> 1; x != 0; x >>= 1) swaps += __builtin_popcount(x & b);
  return {a ^ b, (swaps & 1) ? -1 : 1};
}
constexpr int index_of(int parity, int blade) {
  for (int i = 0; i < 8; ++i)
    if (kBladeOf[parity][i] == blade) return i;
  return -1;
}

// For factor parities pa, pb: term (i, j) adds sign * a[i] * b[j] to r[index].
struct Term {
  int index = 0;
  int sign = 0;
};
struct ProductTable {
  Term t[8][8];
};
constexpr ProductTable make_product_table(int pa, int pb) {
  ProductTable p{};
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) {
      const BladeProduct bp = blade_product(kBladeOf[pa][i], kBladeOf[pb][j]);
      p.t[i][j] = {bp.sign ? index_of((pa + pb) & 1, bp.blade) : 0, bp.sign};
    }
  return p;
}
template <int PA, int PB>
inline constexpr ProductTable kProduct = make_product_table(PA, PB);

// The first term (in the order K = 8 i + j) that writes coefficient `index`, 64 if none: it assigns, the
// others accumulate. Coefficients outside the masks (bit i = coefficient i may be non-zero) are known zeros.
template <int PA, int PB, unsigned MaskA, unsigned MaskB>
constexpr std::size_t first_term(int index) {
  for (std::size_t k = 0; k < 64; ++k) {
    const Term t = kProduct<PA, PB>.t[k / 8][k % 8];
    if ((MaskA >> (k / 8) & 1) && (MaskB >> (k % 8) & 1) && t.sign != 0 && t.index == index) return k;
  }
  return 64;
}
// One statement per non-vanishing term, signs and targets fixed at compile time; r need not be initialised.
template <int PA, int PB, unsigned MaskA, unsigned MaskB, std::size_t... K>
inline void multiply_unrolled(const double* a, const double* b, double* r, std::index_sequence<K...>) {
  [&]<std::size_t... I>(std::index_sequence<I...>) {  // coefficients no term writes
    ((first_term<PA, PB, MaskA, MaskB>(I) == 64 ? void(r[I] = 0) : void()), ...);
  }(std::make_index_sequence<8>{});
  (
      [&] {
        constexpr Term term = kProduct<PA, PB>.t[K / 8][K % 8];
        constexpr bool live = (MaskA >> (K / 8) & 1) && (MaskB >> (K % 8) & 1);
        constexpr bool first = live && term.sign != 0 && first_term<PA, PB, MaskA, MaskB>(term.index) == K;
        if constexpr (first && term.sign > 0) r[term.index] = a[K / 8] * b[K % 8];
        else if constexpr (first) r[term.index] = -(a[K / 8] * b[K % 8]);
        else if constexpr (live && term.sign > 0) r[term.index] += a[K / 8] * b[K % 8];
        else if constexpr (live && term.sign < 0) r[term.index] -= a[K / 8] * b[K % 8];
      }(),
      ...);
}
// Accumulates in locals and stores each coefficient once into r (which may be a or b).
template <int PA, int PB, unsigned MaskA = 0xff, unsigned MaskB = 0xff>
inline void multiply(const EuclideanVersor& a, const EuclideanVersor& b, EuclideanVersor& r) {
  double acc[8];
  multiply_unrolled<PA, PB, MaskA, MaskB>(a.c.data(), b.c.data(), acc, std::make_index_sequence<64>{});
  for (int i = 0; i < 8; ++i) r.c[i] = acc[i];
  r.parity = (PA + PB) & 1;
}
template <int PA, int PB, unsigned MaskA = 0xff, unsigned MaskB = 0xff>
inline EuclideanVersor multiply(const EuclideanVersor& a, const EuclideanVersor& b) {
  EuclideanVersor r;
  multiply<PA, PB, MaskA, MaskB>(a, b, r);
  return r;
}

// <~A B>_1 term by term: A = the first four coefficients, B the last four without their einf factor.
constexpr int grade(int blade) { return __builtin_popcount(blade); }
template <int P, std::size_t... K>
inline void translation_unrolled(const double* c, Vec3& t, std::index_sequence<K...>) {
  (
      [&] {
        constexpr int a = kBladeOf[P][K / 4], b = kBladeOf[P][4 + K % 4] & ~kInf;
        constexpr BladeProduct bp = blade_product(a, b);
        constexpr int rev = (grade(a) == 2 || grade(a) == 3) ? -1 : 1;  // ~A flips grades 2 and 3
        constexpr int axis = bp.blade == 1 ? 0 : bp.blade == 2 ? 1 : bp.blade == 4 ? 2 : -1;
        if constexpr (axis >= 0 && bp.sign * rev > 0) t[axis] += c[K / 4] * c[4 + K % 4];
        else if constexpr (axis >= 0) t[axis] -= c[K / 4] * c[4 + K % 4];
      }(),
      ...);
}

}  // namespace euclidean_detail

// The geometric product a b: "apply a, then b" (as compose()), written straight into r (which may be a or
// b): hot loops use this form, since a returned temporary may be copied through the stack.
inline void multiply(const EuclideanVersor& a, const EuclideanVersor& b, EuclideanVersor& r) {
  using namespace euclidean_detail;
  switch (a.parity * 2 + b.parity) {
    case 0: return multiply<0, 0>(a, b, r);
    case 1: return multiply<0, 1>(a, b, r);
    case 2: return multiply<1, 0>(a, b, r);
    default: return multiply<1, 1>(a, b, r);
  }
}
inline EuclideanVersor operator*(const EuclideanVersor& a, const EuclideanVersor& b) {
  EuclideanVersor r;
  multiply(a, b, r);
  return r;
}

// V T_t, V followed by the translation t (Cartesian): V T_t = A + (B + 1/2 A t) einf, so only B changes. The
// Cl(3) product A t has the same coefficients in the blade slots of both parities (even A on 1, e12, e13, e23
// gives e1, e2, e3, e123; odd A on e1, e2, e3, e123 gives 1, e12, e13, e23): no branch on the parity. Into r
// (which may be v).
inline void translate(const EuclideanVersor& v, const Vec3& t, EuclideanVersor& r) {
  const double* c = v.c.data();
  const double x = 0.5 * t[0], y = 0.5 * t[1], z = 0.5 * t[2];
  const double b4 = c[4] + (c[0] * x + c[1] * y + c[2] * z), b5 = c[5] + (c[0] * y - c[1] * x + c[3] * z),
               b6 = c[6] + (c[0] * z - c[2] * x - c[3] * y), b7 = c[7] + (c[1] * z - c[2] * y + c[3] * x);
  r.c[0] = c[0], r.c[1] = c[1], r.c[2] = c[2], r.c[3] = c[3];
  r.c[4] = b4, r.c[5] = b5, r.c[6] = b6, r.c[7] = b7;
  r.parity = v.parity;
}
inline EuclideanVersor translated(const EuclideanVersor& v, const Vec3& t) {
  EuclideanVersor r;
  translate(v, t, r);
  return r;
}

// V followed by the reflection in the plane n.x = d (the vector n + d einf, seed eq. A.9): the plane's four
// coefficients e1, e2, e3, einf are the only ones multiplied.
inline EuclideanVersor reflected(const EuclideanVersor& v, const Vec3& n, double d) {
  using namespace euclidean_detail;
  const EuclideanVersor m{{n[0], n[1], n[2], 0, d, 0, 0, 0}, 1};
  return v.parity ? multiply<1, 1, 0xff, 0x17>(v, m) : multiply<0, 1, 0xff, 0x17>(v, m);
}

// <V ~V>_0 = A ~A: the sum of squares of the four coefficients without einf (for both parities).
inline double norm2(const EuclideanVersor& v) {
  return v.c[0] * v.c[0] + v.c[1] * v.c[1] + v.c[2] * v.c[2] + v.c[3] * v.c[3];
}

// The translator T_t = 1 + 1/2 t einf (seed eq. A.10): coefficients on e1inf, e2inf, e3inf.
inline EuclideanVersor euclidean_translator(const Vec3& t) {
  EuclideanVersor v;
  v.c = {1, 0, 0, 0, 0.5 * t[0], 0.5 * t[1], 0.5 * t[2], 0};
  return v;
}

// The linear part W (Cartesian) and the translation t of x -> W x + t, without sandwiching points. A is a
// rotor (even) or rotor times e123 (odd, W = -R): as a quaternion (x, y, z, w) = (e23, -e13, e12, 1) for even
// A = 1 + e12 + e13 + e23 parts, and (e1, e2, e3, -e123) for odd A (e123 is central, e123 e1 = e23, ...).
// t = 2 <A^-1 B>_1 from V = A + B einf = A T_t. V need not be normalised.
inline void affine_parts(const EuclideanVersor& v, Mat3& w, Vec3& t) {
  const double* c = v.c.data();
  double x, y, z, s;
  if (v.parity == 0) x = c[3], y = -c[2], z = c[1], s = c[0];
  else x = c[0], y = c[1], z = c[2], s = -c[3];
  const double n = x * x + y * y + z * z + s * s, k = 2 / n, sign = v.parity ? -1.0 : 1.0;
  const double xx = k * x * x, yy = k * y * y, zz = k * z * z, xy = k * x * y, xz = k * x * z, yz = k * y * z,
               sx = k * s * x, sy = k * s * y, sz = k * s * z;
  w = {{{sign * (1 - yy - zz), sign * (xy - sz), sign * (xz + sy)},
        {sign * (xy + sz), sign * (1 - xx - zz), sign * (yz - sx)},
        {sign * (xz - sy), sign * (yz + sx), sign * (1 - xx - yy)}}};
  // t = 2 <~A B>_1 / n, the 16 terms of the Cl(3) product with signs fixed at compile time
  t = {0, 0, 0};
  if (v.parity == 0) euclidean_detail::translation_unrolled<0>(c, t, std::make_index_sequence<16>{});
  else euclidean_detail::translation_unrolled<1>(c, t, std::make_index_sequence<16>{});
  t = {k * t[0], k * t[1], k * t[2]};
}

// Conversions to and from the full Cl(4,1) multivector. from_versor throws std::invalid_argument if the
// versor has e0 components or blades of the wrong parity (it is then not a Euclidean versor).
EuclideanVersor euclidean_versor(const Versor& v);
Versor to_versor(const EuclideanVersor& v);
Mat4 to_matrix(const EuclideanVersor& v);

namespace euclidean_detail {
[[noreturn]] void throw_not_a_versor();
}
// Scaled so that A ~A = 1; throws std::invalid_argument if A ~A is 0 or not finite. Inline: every generator
// versor is normalised.
inline EuclideanVersor normalized(const EuclideanVersor& v) {
  const double n = norm2(v);
  if (!(n > 0) || !std::isfinite(n)) euclidean_detail::throw_not_a_versor();
  const double k = 1 / std::sqrt(n);
  EuclideanVersor r;
  for (int i = 0; i < 8; ++i) r.c[i] = v.c[i] * k;
  r.parity = v.parity;
  return r;
}

}  // namespace sgv::ga
