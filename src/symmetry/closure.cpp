// Versor generators and their closure modulo the lattice with exact keys (seed appendix A.4).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <numeric>
#include <stdexcept>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "sgv/ga/euclidean.hpp"
#include "tables.hpp"

namespace sgv::detail {

ga::Mat3 to_mat3(const IMat3& m) {
  ga::Mat3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = m[i][j];
  return r;
}

std::array<ga::Vec3, 3> characteristic_vectors(const CharacteristicRows& rows, const ga::Mat3& basis,
                                               const ga::Mat3& basis_inv) {
  // normal of (hkl) = B^-T h (row j of B^-1 weighted by h_j); direction [uvw] = B u
  std::array<ga::Vec3, 3> v{};
  for (int n = 0; n < 3; ++n) {
    const ga::Vec3& x = rows.vec[n];
    if (rows.kind[n] == 'h') {
      for (int i = 0; i < 3; ++i)
        v[n][i] = basis_inv[0][i] * x[0] + basis_inv[1][i] * x[1] + basis_inv[2][i] * x[2];
      v[n] = ga::unit(v[n]);
    } else if (rows.kind[n] == 'u') {
      v[n] = ga::unit(ga::mul(basis, x));
    } else {
      v[n] = ga::unit(ga::cross(v[0], v[1]));
    }
  }
  return v;
}
std::array<ga::Vec3, 3> characteristic_vectors(const TypeRow& row, const ga::Mat3& b_ref) {
  CharacteristicRows rows;
  for (int n = 0; n < 3; ++n) {
    const VecRow& r = row.vec[n];
    rows.kind[n] = r.kind;
    rows.vec[n] = {double(r.i), double(r.j), double(r.k)};
  }
  return characteristic_vectors(rows, b_ref, ga::inverse(b_ref));
}

ga::EuclideanVersor word_versor(const std::string& word, const std::array<ga::Vec3, 3>& vectors,
                                const ga::Vec3& through, const ga::Vec3& t) {
  ga::EuclideanVersor v;
  word_versor(word, vectors, through, t, v);
  return v;
}
void word_versor(const std::string& word, const std::array<ga::Vec3, 3>& vectors, const ga::Vec3& through,
                 const ga::Vec3& t, ga::EuclideanVersor& out) {
  // the reflections in the planes n.x = n.o (n + d einf, seed eq. A.9) in the word's order
  ga::EuclideanVersor v;  // the identity: an empty word
  for (std::size_t k = 0; k < word.size(); ++k) {
    const ga::Vec3& n = vectors[word[k] - 'a'];
    if (k == 0)
      v = ga::plane_flector(n, ga::dot(n, through));  // 1, then the plane: the plane
    else
      v = ga::reflected(v, n, ga::dot(n, through));
  }
  ga::translate(v, t, out);  // (exact for t = 0: no branch; straight from registers into out)
  // unit without renormalising: the planes' normals are unit and a translator has A = 1, so A ~A = 1 to
  // rounding (tests check |A ~A - 1| < 1e-12); a NaN from a degenerate cell fails in the rounding to an Op
}

namespace {

// x -> nearest integer r (round half to even by the 1.5 * 2^52 shift; |x| < 2^31), and whether |x - r| <
// 1e-6.
inline bool round_exact(double x, int& r) {
  constexpr double kShift = 6755399441055744.0;
  const double y = (x + kShift) - kShift;
  r = static_cast<int>(y);
  const double d = x - y;
  return d < 1e-6 && d > -1e-6;
}
inline int wrap24(int n) {  // unsigned remainder by a constant (no sign fix-up) for n >= -24 * 2^20
  if (n < -kDen * (1 << 20)) return modulo24(n);
  return static_cast<int>(static_cast<unsigned>(n + kDen * (1 << 20)) % unsigned(kDen));
}
inline IVec3 wrap(const IVec3& t) {
  return {wrap24(t[0]), wrap24(t[1]), wrap24(t[2])};
}
// The same for |n| < 24 * 2^10 (a product's translation, see Code), in 32 bits: for x = n + 24 * 2^10 <
// 49152, x * 43691 / 2^20 = x / 24 + x / (3 * 2^20) exceeds x / 24 by less than 1/64 < 1/24, so its floor is
// floor(x / 24).
inline int wrap24_small(int n) {
  const unsigned x = static_cast<unsigned>(n + kDen * (1 << 10));
  return static_cast<int>(x - unsigned(kDen) * ((x * 43691u) >> 20));
}
inline IVec3 wrap_small(const IVec3& t) {
  return {wrap24_small(t[0]), wrap24_small(t[1]), wrap24_small(t[2])};
}
inline IVec3 sub(const IVec3& a, const IVec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
// a + b for wrapped a, b (components in [0, kDen)): one conditional step instead of a division
inline int wrap_once(int n) {
  return n >= kDen ? n - kDen : n < 0 ? n + kDen : n;
}
inline IVec3 add_wrapped(const IVec3& a, const IVec3& b) {
  return {wrap_once(a[0] + b[0]), wrap_once(a[1] + b[1]), wrap_once(a[2] + b[2])};
}
// Comparisons without early exits: one branch on the combined result (the closure's data-dependent branches
// are what the benchmark's interleaved groups cannot predict).
inline bool same(const IVec3& a, const IVec3& b) {
  return ((a[0] ^ b[0]) | (a[1] ^ b[1]) | (a[2] ^ b[2])) == 0;
}

// An op as three integers, one per row of the augmented matrix [W | 24 w]: code_i = (24 w)_i + 2^16 W_i0 +
// 2^32 W_i1 + 2^48 W_i2, fields signed (arithmetic mod 2^64). The code of a product is linear in the codes of
// its first factor: code(then after first)_i = sum_k (W_then)_ik code(first)_k + (24 w_then)_i, so 9
// multiplications give the product's linear part and translation together. Every field stays below 2^15 in
// magnitude: lifts keep their entries in [-64, 64) (fits_key) and their translations wrapped to [0, 24), a
// generator's translation is below 2^10 (close_group wraps larger ones), so a product's entries are below
// 3 * 64^2 and its translation below 3 * 64 * 24 + 2^10. The translation is the low field sign-extended; the
// code less its translation identifies W: the key.
using Code = std::uint64_t;
constexpr int kMaxGeneratorShift = 1 << 10;  // |24 w| of a generator inside the closure
struct Key {
  Code c[3];
  bool operator==(const Key& o) const { return ((c[0] ^ o.c[0]) | (c[1] ^ o.c[1]) | (c[2] ^ o.c[2])) == 0; }
};
inline Code code_of(const IMat3& m, const IVec3& t, int i) {
  return Code(std::int64_t(t[i])) + (Code(std::int64_t(m[i][0])) << 16) +
         (Code(std::int64_t(m[i][1])) << 32) + (Code(std::int64_t(m[i][2])) << 48);
}
inline int translation_field(Code c) {
  return static_cast<std::int16_t>(c);
}  // the low 16 bits, sign-extended
inline Code linear_field(Code c) {
  return c - Code(std::int64_t(translation_field(c)));
}
inline void decode_row(Code linear, int* w) {
  std::int64_t x = std::int64_t(linear) >> 16;  // W_i0 + 2^16 W_i1 + 2^32 W_i2 (exact: the low field is 0)
  w[0] = static_cast<std::int16_t>(x);
  x = (x - w[0]) >> 16;
  w[1] = static_cast<std::int16_t>(x);
  w[2] = static_cast<int>((x - w[1]) >> 16);
}
inline Key key_of(const Code* c) {
  return {{linear_field(c[0]), linear_field(c[1]), linear_field(c[2])}};
}
// Every linear field of a key in [-64, 64): biased by 64 each must leave bits 7..15 of each field clear (a
// field out of range sets them; the fields below it, in range, carry nothing into it).
inline bool fits_key(const Key& k) {
  constexpr Code kBias = (Code(64) << 16) + (Code(64) << 32) + (Code(64) << 48);
  constexpr Code kHigh = (Code(0xFF80) << 16) + (Code(0xFF80) << 32) + (Code(0xFF80) << 48);
  return (((k.c[0] + kBias) | (k.c[1] + kBias) | (k.c[2] + kBias)) & kHigh) == 0;
}
inline bool is_identity(const IMat3& m) {
  return ((m[0][0] - 1) | m[0][1] | m[0][2] | m[1][0] | (m[1][1] - 1) | m[1][2] | m[2][0] | m[2][1] |
          (m[2][2] - 1)) == 0;
}
inline bool fits_key(const IMat3& m) {
  unsigned out = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out |= static_cast<unsigned>(m[i][j] + 64);
  return out < 128;
}

// Per basis B (columns = cell vectors) and B^-1: the versor -> exact Op step of the closure. cell_basis()
// puts a along x and b in the xy plane, so B and B^-1 are upper triangular, and diagonal for orthogonal axes;
// these shapes skip the products with their zeros (entries below 1e-13 of the largest count as zero).
struct Frame {
  enum class Shape { General, Triangular, Diagonal };
  double b[3][3], bi[3][3];
  double ratio[3][3];  // b_jj / b_ii (diagonal shape)
  double b24[3][3];    // B / 24: Cartesian translation of n/24
  Shape shape = Shape::General;
  // (every member written once from the arguments: reading back entries just stored one by one, as packed
  // pairs, stalls on store forwarding)
  Frame(const ga::Mat3& basis, const ga::Mat3& binv) {
    double big = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) big = std::max(big, std::abs(basis[i][j]));
    auto zero = [&](double x) { return std::abs(x) <= 1e-13 * big; };
    if (zero(basis[1][0]) && zero(basis[2][0]) && zero(basis[2][1]))
      shape =
          zero(basis[0][1]) && zero(basis[0][2]) && zero(basis[1][2]) ? Shape::Diagonal : Shape::Triangular;
    const bool upper = shape != Shape::General;  // the entries below the diagonal are then 0
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const bool below = upper && j < i;
        const double x = below ? 0.0 : basis[i][j];
        b[i][j] = x, bi[i][j] = below ? 0.0 : binv[i][j];
        b24[i][j] = x * (1.0 / kDen);
      }
    if (shape == Shape::Diagonal)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) ratio[i][j] = basis[j][j] * binv[i][i];
  }
  // The exact op of a versor (translation not wrapped): W_frac = B^-1 W B, w_frac = B^-1 t, from the versor's
  // own affine parts (ga::affine_parts), each entry within 1e-6 of an integer (of a multiple of 1/24).
  // Throws std::runtime_error if the versor is no lattice symmetry.
  void op_of(const ga::EuclideanVersor& v, Op& op) const {
    const double* c = v.c.data();
    if ((v.parity == 0) & (c[1] == 0) & (c[2] == 0) & (c[3] == 0) & (c[7] == 0) & (c[0] != 0))  // one branch
      return translator_op(v, op);
    ga::Mat3 w;
    ga::Vec3 t;
    ga::affine_parts(v, w, t);
    double f[12];  // W_frac row by row, then 24 w_frac
    if (shape == Shape::Diagonal) {
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) f[3 * i + j] = w[i][j] * ratio[i][j];
      for (int i = 0; i < 3; ++i) f[9 + i] = kDen * bi[i][i] * t[i];
    } else if (shape == Shape::Triangular) {
      double wb[3][3];  // W B: column j of B has j + 1 entries
      for (int i = 0; i < 3; ++i) {
        wb[i][0] = w[i][0] * b[0][0];
        wb[i][1] = w[i][0] * b[0][1] + w[i][1] * b[1][1];
        wb[i][2] = w[i][0] * b[0][2] + w[i][1] * b[1][2] + w[i][2] * b[2][2];
      }
      for (int j = 0; j < 3; ++j) {  // B^-1 (W B): row i of B^-1 has 3 - i entries
        f[j] = bi[0][0] * wb[0][j] + bi[0][1] * wb[1][j] + bi[0][2] * wb[2][j];
        f[3 + j] = bi[1][1] * wb[1][j] + bi[1][2] * wb[2][j];
        f[6 + j] = bi[2][2] * wb[2][j];
      }
      f[9] = kDen * (bi[0][0] * t[0] + bi[0][1] * t[1] + bi[0][2] * t[2]);
      f[10] = kDen * (bi[1][1] * t[1] + bi[1][2] * t[2]);
      f[11] = kDen * bi[2][2] * t[2];
    } else {
      double wb[3][3];
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) wb[i][j] = w[i][0] * b[0][j] + w[i][1] * b[1][j] + w[i][2] * b[2][j];
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j)
          f[3 * i + j] = bi[i][0] * wb[0][j] + bi[i][1] * wb[1][j] + bi[i][2] * wb[2][j];
        f[9 + i] = kDen * (bi[i][0] * t[0] + bi[i][1] * t[1] + bi[i][2] * t[2]);
      }
    }
    // nearest integers by the 1.5 * 2^52 shift (round half to even); the deviations are summed so that a NaN
    // propagates, and the linear part must fit the key
#if defined(__SSE2__)
    // two at a time: cvtpd2dq rounds to nearest (half to even, as the shift below; out of range or NaN gives
    // INT_MIN, whose deviation fails), its pairs stored straight into op's 12 ints (rot row by row, then
    // tran); the key's bound checked on the values (not read back from op)
    static_assert(sizeof(Op) == 12 * sizeof(int) && offsetof(Op, tran) == 9 * sizeof(int));
    char* out = reinterpret_cast<char*>(&op);
    const __m128d magnitude = _mm_castsi128_pd(_mm_set1_epi64x(0x7FFFFFFFFFFFFFFFll));
    __m128d dev = _mm_setzero_pd();
    __m128i bound = _mm_setzero_si128();
    for (int k = 0; k < 12; k += 2) {
      const __m128d x = _mm_loadu_pd(f + k);
      const __m128i r = _mm_cvtpd_epi32(x);
      dev = _mm_add_pd(dev, _mm_and_pd(magnitude, _mm_sub_pd(x, _mm_cvtepi32_pd(r))));
      const __m128i biased = _mm_add_epi32(r, _mm_set1_epi32(64));
      if (k < 8)
        bound = _mm_or_si128(bound, biased);
      else if (k == 8)  // W_22 and the first translation
        bound = _mm_or_si128(bound, _mm_and_si128(biased, _mm_set_epi32(0, 0, 0, -1)));
      _mm_storel_epi64(reinterpret_cast<__m128i*>(out + k * sizeof(int)), r);
    }
    const double deviation = _mm_cvtsd_f64(_mm_add_sd(dev, _mm_unpackhi_pd(dev, dev)));
    const unsigned high =
        static_cast<unsigned>(_mm_cvtsi128_si32(bound) | _mm_cvtsi128_si32(_mm_srli_si128(bound, 4)));
    if (!(high < 128) || !(deviation <= 1e-6)) fail(w, t);
#else
    constexpr double kShift = 6755399441055744.0;
    double deviation = 0;
    for (int k = 0; k < 12;
         ++k) {  // straight into op (an int copy of a temporary stalls on store forwarding)
      const double y = (f[k] + kShift) - kShift;
      deviation += std::abs(f[k] - y);
      (k < 9 ? op.rot[k / 3][k % 3] : op.tran[k - 9]) = static_cast<int>(y);
    }
    if (!fits_key(op.rot) || !(deviation <= 1e-6)) fail(w, t);
#endif
  }
  // The same for a translator V = a (1 + 1/2 t einf) (the centring generators): W = 1 exactly, t = 2 B / a,
  // so only the translation is rounded.
  void translator_op(const ga::EuclideanVersor& v, Op& op) const {
    const double k = 2 / v.c[0];
    const ga::Vec3 t{k * v.c[4], k * v.c[5], k * v.c[6]};
    constexpr double kShift = 6755399441055744.0;
    double deviation = 0;
    for (int i = 0; i < 3; ++i) {
      const double f = kDen * (bi[i][0] * t[0] + bi[i][1] * t[1] + bi[i][2] * t[2]);
      const double y = (f + kShift) - kShift;
      deviation += std::abs(f - y);
      op.tran[i] = static_cast<int>(y);
    }
    op.rot = Op::identity().rot;
    if (!(deviation <= 1e-6)) fail(ga::Mat3{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}, t);
  }
  // Reports the first entry that is not an integer (a multiple of 1/24), with the full products.
  [[noreturn]] void fail(const ga::Mat3& w, const ga::Vec3& t) const {
    double wb[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) wb[i][j] = w[i][0] * b[0][j] + w[i][1] * b[1][j] + w[i][2] * b[2][j];
    for (int i = 0; i < 3; ++i) {
      int r;
      for (int j = 0; j < 3; ++j) {
        const double f = bi[i][0] * wb[0][j] + bi[i][1] * wb[1][j] + bi[i][2] * wb[2][j];
        if (!round_exact(f, r) || r < -64 || r >= 64)
          throw std::runtime_error("versor product is not a lattice symmetry (matrix entry " +
                                   std::to_string(f) + "): the cell lacks the group's symmetry");
      }
      const double f = bi[i][0] * t[0] + bi[i][1] * t[1] + bi[i][2] * t[2];
      if (!round_exact(f * kDen, r))
        throw std::runtime_error("versor translation " + std::to_string(f) + " is not a multiple of 1/24");
    }
    throw std::runtime_error(
        "versor product is not a lattice symmetry (within 1e-6): the cell lacks the group's symmetry");
  }
  // V followed by the translation n/24 (fractional), into r (which may be v).
  // (B upper triangular but for the General shape: B n in 6 products, not 9)
  void translate(const ga::EuclideanVersor& v, const IVec3& n24, ga::EuclideanVersor& r) const {
    const double x = n24[0], y = n24[1], z = n24[2];
    ga::Vec3 c;
    if (shape != Shape::General) {
      c = {b24[0][0] * x + b24[0][1] * y + b24[0][2] * z, b24[1][1] * y + b24[1][2] * z, b24[2][2] * z};
    } else {
      for (int i = 0; i < 3; ++i) c[i] = b24[i][0] * x + b24[i][1] * y + b24[i][2] * z;
    }
    ga::translate(v, c, r);
  }
};

// Capacities: a finite group of integer 3x3 matrices has at most 48 elements (the holohedry m-3m), a
// conventional cell's general position at most 192 (Fm-3m), a group at most 8 generators here. Fixed arrays:
// the closure allocates nothing but its result.
constexpr std::size_t kMaxLinear = 48, kMaxOrder = 192, kMaxGenerators = 8;

// The state of a closure modulo Z^3: the lifts of the linear parts found so far (exact op, translation
// wrapped, and the versor reproducing it) with their codes, keyed by W in an open-addressing table (slots
// hold index + 1, 0 = empty), and T, the group's pure translations mod Z^3 so far.
struct Closure {
  const Frame& frame;
  std::size_t max_order;
  std::size_t n_lifts = 0, n_lattice = 1, n_linear = 0;
  Uninitialized<Operation, kMaxLinear> lifts;  // written one at a time as found: the closure does not fill 48
  Code codes[kMaxLinear + 1][3];               // of the lifts; the one after the last is the candidate's
  Key keys[kMaxLinear];                        // of the lifts, for the lookups
  alignas(16) std::array<std::uint8_t, 128> slots;  // cleared by the constructor (see there)
  IVec3 lattice[kMaxOrder];                         // T: wrapped, 0 first
  IMat3 linear_parts[kMaxGenerators];               // of the generators: T must be invariant under them

  Closure(const Frame& f, std::size_t max) : frame(f), max_order(max) {
    if (max_order > kMaxOrder)
      throw std::invalid_argument("closure: max_order " + std::to_string(max) + " exceeds " +
                                  std::to_string(kMaxOrder));
    clear_slots();
    lattice[0] = {0, 0, 0};
    Operation& e = lifts[0];  // the identity, entry by entry (assigning Op{} and EuclideanVersor{} built them
                              // on the stack and read them back at once, a store-forwarding stall)
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) e.op.rot[i][j] = i == j;
      e.op.tran[i] = 0;
    }
    for (double& x : e.versor.c) x = 0;
    e.versor.c[0] = 1;
    e.versor.parity = 0;
    // its codes, code_of(1, 0, i), as constants (not read back from the op just written)
    constexpr Code kIdentity[3] = {Code(1) << 16, Code(1) << 32, Code(1) << 48};
    for (int i = 0; i < 3; ++i) codes[0][i] = kIdentity[i], keys[0].c[i] = kIdentity[i];
    slots[slot_of(Key{{kIdentity[0], kIdentity[1], kIdentity[2]}})] = 1;
    n_lifts = 1;
  }
  // Empties the slots by eight 16-byte stores, written out: GCC turns a member initialiser, and even a loop
  // of these stores, into `rep stos`, whose start-up cost was ~5% of the closure's time.
  void clear_slots() {
#if defined(__SSE2__)
    __m128i* p = reinterpret_cast<__m128i*>(slots.data());
    const __m128i z = _mm_setzero_si128();
    _mm_store_si128(p + 0, z);
    _mm_store_si128(p + 1, z);
    _mm_store_si128(p + 2, z);
    _mm_store_si128(p + 3, z);
    _mm_store_si128(p + 4, z);
    _mm_store_si128(p + 5, z);
    _mm_store_si128(p + 6, z);
    _mm_store_si128(p + 7, z);
    static_assert(sizeof(slots) == 8 * sizeof(__m128i));
#else
    slots.fill(0);
#endif
  }
  [[noreturn]] void exceeded() const {
    throw std::runtime_error("closure exceeds " + std::to_string(max_order) + " operations");
  }
  std::size_t slot_of(const Key& key) const {  // the key's slot, or the empty slot where it belongs
    const std::uint64_t h = key.c[0] * 0x9E3779B97F4A7C15ull ^ key.c[1] * 0xC2B2AE3D27D4EB4Full ^ key.c[2];
    std::size_t s = (h * 0x165667B19E3779F9ull) >> 57;
    while (slots[s] != 0 && keys[slots[s] - 1] != key) s = (s + 1) & (slots.size() - 1);
    return s;
  }
  bool in_lattice(const IVec3& d) const {
    for (std::size_t k = 0; k < n_lattice; ++k)
      if (same(lattice[k], d)) return true;
    return false;
  }
  // T <- the smallest group containing T and d that the generators' linear parts map to itself.
  void join_lattice(const IVec3& d0) {
    const IVec3 d = wrap(d0);
    if (in_lattice(d)) return;
    const std::size_t n = n_lattice;  // T + <d>
    for (IVec3 kd = d; !in_lattice(kd); kd = add_wrapped(kd, d)) {
      if (n_lattice + n > max_order / n_lifts) exceeded();
      for (std::size_t j = 0; j < n; ++j) lattice[n_lattice++] = add_wrapped(lattice[j], kd);
    }
    for (std::size_t g = 0; g < n_linear; ++g) {
      const IMat3& m = linear_parts[g];
      IVec3 md{};
      for (int i = 0; i < 3; ++i) md[i] = m[i][0] * d[0] + m[i][1] * d[1] + m[i][2] * d[2];
      join_lattice(md);
    }
  }
  // Looks up the candidate (codes[n_lifts], translation not wrapped): a known linear part adds w - w_W to T
  // and returns false; a new one gets its W from the codes and its versor from fill(versor), is committed
  // with its translation wrapped (the versor multiplied by the matching lattice translator), and true
  // returned.
  template <class Fill>
  bool commit(Fill&& fill) {
    Code* c = codes[n_lifts];
    const Key key = key_of(c);
    const std::size_t s = slot_of(key);
    const IVec3 t{translation_field(c[0]), translation_field(c[1]), translation_field(c[2])};
    if (slots[s] != 0) {
      const IVec3 d = wrap_small(sub(t, lifts[slots[s] - 1].op.tran));
      if (!in_lattice(d)) join_lattice(d);
      return false;
    }
    const IVec3 w = wrap_small(t);
    if (n_lifts == kMaxLinear || (n_lifts + 1) * n_lattice > max_order) exceeded();
    if (!fits_key(key))
      throw std::runtime_error("versor product is not a lattice symmetry of bounded entries");
    Operation& r = lifts[n_lifts];
    for (int i = 0; i < 3; ++i) decode_row(key.c[i], r.op.rot[i].data());
    // products of unit versors are unit (A ~A is multiplicative; the generators are normalised), and so are
    // translators: no renormalisation (tests check |A ~A - 1| < 1e-12)
    fill(r.versor);
    if (!same(w, t)) frame.translate(r.versor, sub(w, t), r.versor);
    r.op.tran = w;
    for (int i = 0; i < 3; ++i) c[i] = key.c[i] + Code(std::int64_t(w[i]));
    keys[n_lifts] = key;
    slots[s] = static_cast<std::uint8_t>(++n_lifts);
    return true;
  }
  // `then` after `first`: first is a lift (its codes), then any op with its versor; the codes, as the versor
  // product then_versor * first's, read "then times first".
  bool add_product(std::size_t first, const Op& then, const ga::EuclideanVersor& then_versor) {
    const Code* f = codes[first];
    Code* r = codes[n_lifts];
    for (int i = 0; i < 3; ++i)
      r[i] = Code(std::int64_t(then.rot[i][0])) * f[0] + Code(std::int64_t(then.rot[i][1])) * f[1] +
             Code(std::int64_t(then.rot[i][2])) * f[2] + Code(std::int64_t(then.tran[i]));
    return commit([&](ga::EuclideanVersor& v) { ga::multiply(then_versor, lifts[first].versor, v); });
  }
};

}  // namespace

Op op_of_versor(const ga::EuclideanVersor& v, const ga::Mat3& basis, const ga::Mat3& basis_inv) {
  Op op;
  Frame(basis, basis_inv).op_of(v, op);
  return op;
}

// Dimino's algorithm (Butler, Fundamental Algorithms for Permutation Groups, 1991, ch. 7) on the linear
// parts, with the translations tracked modulo Z^3: the group is a union of cosets lift(W) + T. H_0 = {1}; for
// each generator g not yet in H_{i-1}, H_i = <H_{i-1}, g> is built coset by coset: each new coset H_{i-1} r
// adds the versor products h r (new by construction), and r s for every generator s so far is looked up: a
// new W starts another coset, a known W gives a translation w - w_W of the group (a Schreier generator of T).
// Each generator's exact op is rounded from its versor's matrix (Frame::op_of, which rejects a versor that is
// no lattice symmetry); every new element's versor is the geometric product of its factors' versors and its
// op the exact product of their ops (so the product's matrix need not be rounded again; tests check that
// every versor reproduces its op). A generator that is a pure translation adds its translation to T. At the
// end each lift is multiplied by the translators of T (the identity's coset first, then each centring
// translation's, as ITA lists them).
std::vector<Operation> close_group(std::span<const ga::EuclideanVersor> generators, const ga::Mat3& basis,
                                   const ga::Mat3& basis_inv, std::size_t max_order, Op* generator_ops) {
  std::vector<Operation> ops;
  close_group(generators, basis, basis_inv, max_order, generator_ops, ops);
  return ops;
}
void close_group(std::span<const ga::EuclideanVersor> generators, const ga::Mat3& basis,
                 const ga::Mat3& basis_inv, std::size_t max_order, Op* generator_ops,
                 std::vector<Operation>& ops) {
  if (generators.size() > kMaxGenerators)
    throw std::invalid_argument("closure: more than " + std::to_string(kMaxGenerators) + " generators");
  const Frame frame(basis, basis_inv);
  Closure cl(frame, max_order);
  Uninitialized<Op, kMaxGenerators>
      local_ops;  // all rounded first: copying an op right after it was written stalls
  Op* gen_ops = generator_ops ? generator_ops : local_ops.data();
  for (std::size_t k = 0; k < generators.size(); ++k) frame.op_of(generators[k], gen_ops[k]);
  struct Gen {  // a generator with a linear part: its exact op (translation not wrapped) and versor
    const Op* op;
    const ga::EuclideanVersor* versor;
  };
  Gen gens[kMaxGenerators];
  std::size_t n_gens = 0;
  Uninitialized<Operation, kMaxGenerators> wrapped;  // the rare generators moved back by lattice vectors
  IVec3 translations[kMaxGenerators];
  std::size_t n_translations = 0;
  for (std::size_t k = 0; k < generators.size(); ++k) {
    const Op& op = gen_ops[k];
    if (is_identity(op.rot)) {
      translations[n_translations++] = op.tran;
      continue;
    }
    gens[n_gens] = {&op, &generators[k]};
    for (int t : op.tran)  // keeps the codes' translation field in range (the versor follows)
      if (t <= -kMaxGeneratorShift || t >= kMaxGeneratorShift) {
        Operation& g = wrapped[n_gens];
        g.op = op;
        g.op.tran = wrap(op.tran);
        frame.translate(generators[k], sub(g.op.tran, op.tran), g.versor);
        gens[n_gens] = {&g.op, &g.versor};
        break;
      }
    ++n_gens;
    cl.linear_parts[cl.n_linear++] = op.rot;
  }
  for (std::size_t k = 0; k < n_translations; ++k) cl.join_lattice(translations[k]);

  std::size_t reps[kMaxLinear];  // coset representatives of the current step (indices into lifts)
  for (std::size_t i = 0; i < n_gens; ++i) {
    const std::size_t prev = cl.n_lifts;  // |H_{i-1}|
    std::size_t n_reps = 0;
    auto add_coset = [&](std::size_t rep) {  // H_{i-1} rep, all at once (h = 0 is rep itself)
      reps[n_reps++] = rep;
      for (std::size_t h = 1; h < prev; ++h)
        if (!cl.add_product(h, cl.lifts[rep].op, cl.lifts[rep].versor))
          throw std::logic_error("close_group: a coset element was already there");
    };
    const Gen& g = gens[i];
    for (int r = 0; r < 3; ++r) cl.codes[cl.n_lifts][r] = code_of(g.op->rot, g.op->tran, r);
    if (!cl.commit([&](ga::EuclideanVersor& v) { v = *g.versor; }))
      continue;  // g already in H_{i-1} (its translation joined T)
    add_coset(prev);
    for (std::size_t r = 0; r < n_reps; ++r)
      for (std::size_t s = 0; s <= i; ++s) {
        const std::size_t next = cl.n_lifts;
        if (cl.add_product(reps[r], *gens[s].op, *gens[s].versor)) add_coset(next);
      }
  }

  ops.clear();
  ops.reserve(cl.n_lifts * cl.n_lattice);
  ops.insert(ops.end(), cl.lifts.data(),
             cl.lifts.data() + cl.n_lifts);  // (written long before: whole copies do not stall)
  for (std::size_t k = 1; k < cl.n_lattice; ++k)
    for (std::size_t j = 0; j < cl.n_lifts; ++j) {
      const Operation& l = cl.lifts[j];
      Operation& o = ops.emplace_back(l);  // then translated in place
      IVec3 shift;
      for (int i = 0; i < 3; ++i) {
        const int t = l.op.tran[i] + cl.lattice[k][i];
        const int over = -int(t >= kDen) & kDen;  // wrapped without a branch
        o.op.tran[i] = t - over;
        shift[i] = cl.lattice[k][i] - over;
      }
      frame.translate(l.versor, shift, o.versor);
    }
}

namespace {
IVec3 mul(const IMat3& m, const int* v) {
  IVec3 r{};
  for (int i = 0; i < 3; ++i) r[i] = m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2];
  return r;
}
}  // namespace

// A characteristic vector written in the setting's coordinates: (hkl) transforms with Q^-T (~ adj(Q)^T),
// [uvw] with Q.
std::string vector_text(const detail::VecRow& v, const IMat3& q) {
  const int x[3] = {v.i, v.j, v.k};
  IVec3 r{};
  if (v.kind == 'u') {
    r = mul(q, x);
  } else {
    Op o;
    o.rot = q;
    int d = o.det();
    // adj(Q) = det * Q^-1; Op::inverse needs det +-1, so form the adjugate directly
    IMat3 adj{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        int i1 = (j + 1) % 3, i2 = (j + 2) % 3, j1 = (i + 1) % 3, j2 = (i + 2) % 3;
        adj[i][j] = q[i1][j1] * q[i2][j2] - q[i1][j2] * q[i2][j1];
      }
    for (int i = 0; i < 3; ++i)
      r[i] = (adj[0][i] * x[0] + adj[1][i] * x[1] + adj[2][i] * x[2]) * (d < 0 ? -1 : 1);
    int g = std::gcd(std::gcd(std::abs(r[0]), std::abs(r[1])), std::abs(r[2]));
    if (g > 1)
      for (int& c : r) c /= g;
  }
  std::string s = v.kind == 'u' ? "[" : "(";
  for (int c : r) s += c < 0 ? "-" + std::to_string(-c) : std::to_string(c);  // -1 as "-1" (no overbar)
  return s + (v.kind == 'u' ? "]" : ")");
}

std::string fraction_vector(const IVec3& t) {
  return "(" + fraction24(t[0]) + "," + fraction24(t[1]) + "," + fraction24(t[2]) + ")";
}

}  // namespace sgv::detail
