// Compact Euclidean versors of the conformal model, typed as plane-based geometric algebra types them
// (klein's motors, Versor's flectors): the hot path of group generation.
//
// The versors of Euclidean isometries (products of planes n + d einf) never contain e0, so they live in the
// subalgebra spanned by e1, e2, e3 and the null vector einf (einf^2 = 0, einf anticommutes with e1, e2, e3):
// a degenerate Cl(3,0,1). An even versor, a Motor (rotation, translation, screw), has the 8 coefficients
//   {1, e12, e13, e23, e1inf, e2inf, e3inf, e123inf},
// an odd one, a Flector (reflection, glide, inversion, rotoinversion), the 8 coefficients
//   {e1, e2, e3, e123, einf, e12inf, e13inf, e23inf}
// (blade "e12inf" = e1 e2 einf; einf = e- + e+ as in multivector.hpp). So V = A + B einf with A, B in Cl(3):
// the first four coefficients are A, the last four are B. A product of two versors is 64 multiply-adds (16 of
// them vanish because einf^2 = 0), and the affine matrix comes straight from A and B: V = A T_t with
// T_t = 1 + 1/2 t einf (seed eq. A.10), so the linear part is A's rotation (a quaternion) and t = 2 A^-1 B.
//
// Composition reads as Op and affine matrices do: a * b is the isometry "b, then a". Under the seed's
// sandwich X -> (-1)^k V^-1 X V (eq. A.7) the geometric product A B applies A first, so a * b is the
// geometric product b a; then(a, b) = b * a names the other reading ("a, then b": the geometric product a b,
// as a generator word "ab" reads). The kinds are fixed at compile time: Motor * Motor is a Motor, Motor *
// Flector a Flector, ... An operation list holds both kinds as an EuclideanVersor (the coefficients and which
// kind): its products dispatch once on the two kinds, then run the typed product.
#pragma once
#include <array>
#include <cassert>
#include <cmath>
#include <type_traits>
#include <utility>

#include "sgv/ga/conformal.hpp"

namespace sgv::ga {

struct Motor {
  std::array<double, 8> c{1, 0, 0, 0, 0, 0, 0, 0};  // even blades as above; the identity by default
};
struct Flector {
  std::array<double, 8> c{};  // odd blades as above; zero (no isometry) until set
};

// A motor or a flector: what an operation list stores.
struct EuclideanVersor {
  std::array<double, 8> c{1, 0, 0, 0, 0, 0, 0, 0};  // the Motor's or the Flector's; the identity by default
  int parity = 0;                                   // 0 a Motor, 1 a Flector

  EuclideanVersor() = default;
  EuclideanVersor(const Motor& m) : c(m.c), parity(0) {}
  EuclideanVersor(const Flector& f) : c(f.c), parity(1) {}
  bool is_motor() const { return parity == 0; }
  Motor motor() const {
    assert(parity == 0);
    return {c};
  }
  Flector flector() const {
    assert(parity == 1);
    return {c};
  }
};

// Motor, Flector or EuclideanVersor: the functions that read both kinds alike are templates over these.
// (std::enable_if rather than a concept: the CIF reader's translation unit is C++17 under clang, see
// CMakeLists.txt, and includes this header.)
template <class V>
inline constexpr bool is_compact_versor =
    std::is_same_v<V, Motor> || std::is_same_v<V, Flector> || std::is_same_v<V, EuclideanVersor>;
template <class V>
using if_compact_versor = std::enable_if_t<is_compact_versor<V>, int>;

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
  }
  (std::make_index_sequence<8>{});
  (
      [&] {
        constexpr Term term = kProduct<PA, PB>.t[K / 8][K % 8];
        constexpr bool live = (MaskA >> (K / 8) & 1) && (MaskB >> (K % 8) & 1);
        constexpr bool first = live && term.sign != 0 && first_term<PA, PB, MaskA, MaskB>(term.index) == K;
        if constexpr (first && term.sign > 0)
          r[term.index] = a[K / 8] * b[K % 8];
        else if constexpr (first)
          r[term.index] = -(a[K / 8] * b[K % 8]);
        else if constexpr (live && term.sign > 0)
          r[term.index] += a[K / 8] * b[K % 8];
        else if constexpr (live && term.sign < 0)
          r[term.index] -= a[K / 8] * b[K % 8];
      }(),
      ...);
}
// The geometric product a b of coefficient arrays of parities PA and PB: accumulates in locals and stores
// each coefficient once into r (which may be a or b).
template <int PA, int PB, unsigned MaskA = 0xff, unsigned MaskB = 0xff>
inline void geometric_product(const double* a, const double* b, double* r) {
  double acc[8];
  multiply_unrolled<PA, PB, MaskA, MaskB>(a, b, acc, std::make_index_sequence<64>{});
  for (int i = 0; i < 8; ++i) r[i] = acc[i];
}

// V T_t, V followed by the translation t (Cartesian): V T_t = A + (B + 1/2 A t) einf, so only B changes. The
// Cl(3) product A t has the same coefficients in the blade slots of both parities (even A on 1, e12, e13, e23
// gives e1, e2, e3, e123; odd A on e1, e2, e3, e123 gives 1, e12, e13, e23): one formula for both kinds. Into
// r (which may be c).
inline void translate(const double* c, const Vec3& t, double* r) {
  const double x = 0.5 * t[0], y = 0.5 * t[1], z = 0.5 * t[2];
  const double b4 = c[4] + (c[0] * x + c[1] * y + c[2] * z), b5 = c[5] + (c[0] * y - c[1] * x + c[3] * z),
               b6 = c[6] + (c[0] * z - c[2] * x - c[3] * y), b7 = c[7] + (c[1] * z - c[2] * y + c[3] * x);
  r[0] = c[0], r[1] = c[1], r[2] = c[2], r[3] = c[3];
  r[4] = b4, r[5] = b5, r[6] = b6, r[7] = b7;
}

// <~A B>_1 term by term: A = the first four coefficients, B the last four without their einf factor.
constexpr int grade(int blade) {
  return __builtin_popcount(blade);
}
template <int P, std::size_t... K>
inline void translation_unrolled(const double* c, Vec3& t, std::index_sequence<K...>) {
  (
      [&] {
        constexpr int a = kBladeOf[P][K / 4], b = kBladeOf[P][4 + K % 4] & ~kInf;
        constexpr BladeProduct bp = blade_product(a, b);
        constexpr int rev = (grade(a) == 2 || grade(a) == 3) ? -1 : 1;  // ~A flips grades 2 and 3
        constexpr int axis = bp.blade == 1 ? 0 : bp.blade == 2 ? 1 : bp.blade == 4 ? 2 : -1;
        if constexpr (axis >= 0 && bp.sign * rev > 0)
          t[axis] += c[K / 4] * c[4 + K % 4];
        else if constexpr (axis >= 0)
          t[axis] -= c[K / 4] * c[4 + K % 4];
      }(),
      ...);
}

// A's rotation as a quaternion (x, y, z, w): (e23, -e13, e12, 1) for a motor's A = 1 + e12 + e13 + e23 parts,
// and (e1, e2, e3, -e123) for a flector's (e123 is central, e123 e1 = e23, ...; the linear part is then -R).
template <int P>
inline std::array<double, 4> quaternion_of(const double* c) {
  if constexpr (P == 0)
    return {c[3], -c[2], c[1], c[0]};
  else
    return {c[0], c[1], c[2], -c[3]};
}

// The linear part W (Cartesian) and the translation t of x -> W x + t, without sandwiching points: W = +-R(q)
// and t = 2 <A^-1 B>_1 from V = A + B einf = A T_t. V need not be normalised.
template <int P>
inline void affine_parts(const double* c, Mat3& w, Vec3& t) {
  const auto [x, y, z, s] = quaternion_of<P>(c);
  const double n = x * x + y * y + z * z + s * s, k = 2 / n, sign = P ? -1.0 : 1.0;
  const double xx = k * x * x, yy = k * y * y, zz = k * z * z, xy = k * x * y, xz = k * x * z, yz = k * y * z,
               sx = k * s * x, sy = k * s * y, sz = k * s * z;
  w = {{{sign * (1 - yy - zz), sign * (xy - sz), sign * (xz + sy)},
        {sign * (xy + sz), sign * (1 - xx - zz), sign * (yz - sx)},
        {sign * (xz - sy), sign * (yz + sx), sign * (1 - xx - yy)}}};
  // t = 2 <~A B>_1 / n, the 16 terms of the Cl(3) product with signs fixed at compile time
  t = {0, 0, 0};
  translation_unrolled<P>(c, t, std::make_index_sequence<16>{});
  t = {k * t[0], k * t[1], k * t[2]};
}

// <V ~V>_0 = A ~A: the sum of squares of the four coefficients without einf (for both kinds).
inline double norm2(const double* c) {
  return c[0] * c[0] + c[1] * c[1] + c[2] * c[2] + c[3] * c[3];
}

// ~V: a motor's grade-2 blades (e12 .. e3inf) change sign, a flector's grade-3 blades (e123, e12inf ..).
inline constexpr double kReverse[2][8] = {{1, -1, -1, -1, -1, -1, -1, 1}, {1, 1, 1, -1, 1, -1, -1, -1}};

[[noreturn]] void throw_not_a_versor();

}  // namespace euclidean_detail

namespace euclidean_detail {
// a * b of kinds PA, PB: the geometric product b a, of kind R.
template <class R, int PA, int PB, class A, class B>
inline R composed(const A& a, const B& b) {
  R r;
  geometric_product<PB, PA>(b.c.data(), a.c.data(), r.c.data());
  return r;
}
}  // namespace euclidean_detail

// --- composition: a * b = b, then a (the geometric product b a) ---
inline Motor operator*(const Motor& a, const Motor& b) {
  return euclidean_detail::composed<Motor, 0, 0>(a, b);
}
inline Flector operator*(const Motor& a, const Flector& b) {
  return euclidean_detail::composed<Flector, 0, 1>(a, b);
}
inline Flector operator*(const Flector& a, const Motor& b) {
  return euclidean_detail::composed<Flector, 1, 0>(a, b);
}
inline Motor operator*(const Flector& a, const Flector& b) {
  return euclidean_detail::composed<Motor, 1, 1>(a, b);
}
// r = a * b (b, then a), written straight into r (which may be a or b), one dispatch on the two kinds: hot
// loops use this form, since a returned temporary may be copied through the stack.
inline void multiply(const EuclideanVersor& a, const EuclideanVersor& b, EuclideanVersor& r) {
  using euclidean_detail::geometric_product;
  const double *x = b.c.data(), *y = a.c.data();
  switch (b.parity * 2 + a.parity) {
    case 0:
      geometric_product<0, 0>(x, y, r.c.data());
      break;
    case 1:
      geometric_product<0, 1>(x, y, r.c.data());
      break;
    case 2:
      geometric_product<1, 0>(x, y, r.c.data());
      break;
    default:
      geometric_product<1, 1>(x, y, r.c.data());
      break;
  }
  r.parity = (a.parity + b.parity) & 1;
}
inline EuclideanVersor operator*(const EuclideanVersor& a, const EuclideanVersor& b) {
  EuclideanVersor r;
  multiply(a, b, r);
  return r;
}
// "first, then next": next * first, the geometric product first next (of the kind the factors give).
template <class A, class B, if_compact_versor<A> = 0, if_compact_versor<B> = 0>
inline auto then(const A& first, const B& next) {
  return next * first;
}

// --- translations and reflections ---
// The translator T_t = 1 + 1/2 t einf (seed eq. A.10): coefficients on e1inf, e2inf, e3inf.
inline Motor euclidean_translator(const Vec3& t) {
  return {{1, 0, 0, 0, 0.5 * t[0], 0.5 * t[1], 0.5 * t[2], 0}};
}
// The reflection in the plane n.x = d (unit n): the vector n + d einf (seed eq. A.9).
inline Flector plane_flector(const Vec3& n, double d) {
  return {{n[0], n[1], n[2], 0, d, 0, 0, 0}};
}

// V, then the translation t (Cartesian): then(V, euclidean_translator(t)) with only the four B coefficients
// computed (see euclidean_detail::translate). Into r (which may be v); the same formula for both kinds.
inline void translate(const EuclideanVersor& v, const Vec3& t, EuclideanVersor& r) {
  euclidean_detail::translate(v.c.data(), t, r.c.data());
  r.parity = v.parity;
}
template <class V, if_compact_versor<V> = 0>
inline V translated(const V& v, const Vec3& t) {
  V r = v;
  euclidean_detail::translate(v.c.data(), t, r.c.data());
  return r;
}

// V, then the reflection in the plane n.x = d (unit n): the plane's four coefficients e1, e2, e3, einf are
// the only ones multiplied.
inline Flector reflected(const Motor& v, const Vec3& n, double d) {
  Flector r;
  euclidean_detail::geometric_product<0, 1, 0xff, 0x17>(v.c.data(), plane_flector(n, d).c.data(), r.c.data());
  return r;
}
inline Motor reflected(const Flector& v, const Vec3& n, double d) {
  Motor r;
  euclidean_detail::geometric_product<1, 1, 0xff, 0x17>(v.c.data(), plane_flector(n, d).c.data(), r.c.data());
  return r;
}
inline EuclideanVersor reflected(const EuclideanVersor& v, const Vec3& n, double d) {
  return v.is_motor() ? EuclideanVersor(reflected(v.motor(), n, d))
                      : EuclideanVersor(reflected(v.flector(), n, d));
}

// --- norms, inverses ---
// <V ~V>_0 = A ~A: the sum of squares of the four coefficients without einf (for both kinds).
template <class V, if_compact_versor<V> = 0>
inline double norm2(const V& v) {
  return euclidean_detail::norm2(v.c.data());
}

// Scaled so that A ~A = 1; throws std::invalid_argument if A ~A is 0 or not finite. Inline: every generator
// versor is normalised.
template <class V, if_compact_versor<V> = 0>
inline V normalized(const V& v) {
  const double n = norm2(v);
  if (!(n > 0) || !std::isfinite(n)) euclidean_detail::throw_not_a_versor();
  const double k = 1 / std::sqrt(n);
  V r = v;
  for (double& x : r.c) x *= k;
  return r;
}
// V^-1 = ~V / (V ~V) (V ~V = A ~A is a scalar for these versors): the inverse isometry.
template <class V, if_compact_versor<V> = 0>
inline V inverse(const V& v) {
  int parity = 0;
  if constexpr (std::is_same_v<V, Flector>)
    parity = 1;
  else if constexpr (std::is_same_v<V, EuclideanVersor>)
    parity = v.parity;
  const double k = 1 / norm2(v);
  V r = v;
  for (int i = 0; i < 8; ++i) r.c[i] = v.c[i] * (k * euclidean_detail::kReverse[parity][i]);
  return r;
}

// --- isometries ---
// The linear part W (Cartesian) and the translation t of x -> W x + t, without sandwiching points (A's
// quaternion and 2 A^-1 B, see euclidean_detail::affine_parts). V need not be normalised.
inline void affine_parts(const Motor& v, Mat3& w, Vec3& t) {
  euclidean_detail::affine_parts<0>(v.c.data(), w, t);
}
inline void affine_parts(const Flector& v, Mat3& w, Vec3& t) {
  euclidean_detail::affine_parts<1>(v.c.data(), w, t);
}
inline void affine_parts(const EuclideanVersor& v, Mat3& w, Vec3& t) {
  if (v.parity == 0)
    euclidean_detail::affine_parts<0>(v.c.data(), w, t);
  else
    euclidean_detail::affine_parts<1>(v.c.data(), w, t);
}
template <class V, if_compact_versor<V> = 0>
inline Mat4 to_matrix(const V& v) {
  Mat3 w;
  Vec3 t;
  affine_parts(v, w, t);
  return affine(w, t);
}

// The screw of a motor (Chasles), read from its coefficients: the rotation from A's quaternion, the
// translation 2 A^-1 B; the same conventions as motor_log of the full multivector (conformal.hpp), which
// tests compare it with.
Screw motor_log(const Motor& m);
// The improper motion of a flector (inversion, mirror with glide, rotoinversion), read from its coefficients
// as improper_decompose of the full multivector.
ImproperMotion improper_decompose(const Flector& f);
// The animation pose at s in [0,1]: screw_matrix(motor_log) or improper_matrix(improper_decompose).
Mat4 motion_matrix(const EuclideanVersor& v, double s);

// Conversions to and from the full Cl(4,1) multivector (the reference the tests compare against).
// euclidean_versor throws std::invalid_argument if the versor has e0 components or blades of the wrong
// parity (it is then not a Euclidean versor).
EuclideanVersor euclidean_versor(const Versor& v);
Versor to_versor(const EuclideanVersor& v);
inline Versor to_versor(const Motor& v) {
  return to_versor(EuclideanVersor(v));
}
inline Versor to_versor(const Flector& v) {
  return to_versor(EuclideanVersor(v));
}

}  // namespace sgv::ga
