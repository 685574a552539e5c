// Multivectors of the conformal geometric algebra Cl(4,1) (which contains Cl(3,0) as the span of e1,e2,e3).
//
// Basis vectors e1, e2, e3 (square +1), e4 = e+ (square +1), e5 = e- (square -1). The null vectors of the
// conformal model are e0 = (e- - e+)/2 (the origin) and einf = e- + e+ (infinity), with e0.einf = -1
// (seed, appendix A.4). A blade is a bitmask over {e1..e5}; a multivector stores all 32 coefficients.
#pragma once
#include <array>
#include <cstdint>
#include <string>

namespace sgv::ga {

using Blade = std::uint8_t;  // bit i set <=> e_{i+1} is a factor, factors in increasing order
constexpr int kDim = 5;
constexpr int kBlades = 32;

constexpr int grade_of(Blade b) {
  return __builtin_popcount(b);
}

// The geometric product of basis blades: e_a e_b = blade_sign(a, b) e_(a xor b), with (-1)^(swaps to sort the
// factors) and e5 e5 = -1 (seed eqs. A.2, A.3). Built once, at compile time.
struct BladeSignTable {
  double s[kBlades][kBlades];
};
constexpr BladeSignTable make_blade_sign_table() {
  BladeSignTable t{};
  for (int a = 0; a < kBlades; ++a)
    for (int b = 0; b < kBlades; ++b) {
      int swaps = 0;
      for (int x = a >> 1; x != 0; x >>= 1) swaps += __builtin_popcount(x & b);
      t.s[a][b] = ((swaps & 1) ? -1.0 : 1.0) * ((a & b & 0b10000) ? -1.0 : 1.0);
    }
  return t;
}
inline constexpr BladeSignTable kBladeSign = make_blade_sign_table();
constexpr double blade_sign(Blade a, Blade b) {
  return kBladeSign.s[a][b];
}

struct Multivector {
  std::array<double, kBlades> c{};  // c[blade]

  Multivector() = default;
  explicit Multivector(double scalar) { c[0] = scalar; }
  static Multivector blade(Blade b, double coeff = 1.0) {
    Multivector m;
    m.c[b] = coeff;
    return m;
  }
  double operator[](Blade b) const { return c[b]; }
  double& operator[](Blade b) { return c[b]; }
  double scalar() const { return c[0]; }
};

// Basis elements and the conformal null vectors.
Multivector e1();
Multivector e2();
Multivector e3();
Multivector e_plus();   // e4
Multivector e_minus();  // e5
Multivector e0();       // (e- - e+)/2, the origin
Multivector einf();     // e- + e+, the point at infinity

Multivector operator+(const Multivector& a, const Multivector& b);
Multivector operator-(const Multivector& a, const Multivector& b);
Multivector operator-(const Multivector& a);
Multivector operator*(double s, const Multivector& a);
Multivector operator*(const Multivector& a, double s);
Multivector operator*(const Multivector& a, const Multivector& b);  // geometric product (seed eq. A.1)
Multivector operator^(const Multivector& a, const Multivector& b);  // outer product
Multivector operator|(const Multivector& a, const Multivector& b);  // inner product (left contraction)
double scalar_product(const Multivector& a, const Multivector& b);  // <a b>_0
Multivector blade_product(Blade b, const Multivector& a);  // basis blade b times a (a signed permutation)

Multivector reverse(const Multivector& a);           // ~a: reverses the order of vector factors
Multivector grade_involution(const Multivector& a);  // a^: flips the sign of odd grades
Multivector grade(const Multivector& a, int k);      // <a>_k
double norm2(const Multivector& a);                  // <a ~a>_0 (may be negative in Cl(4,1))
double max_abs(const Multivector& a);                // largest |coefficient|, for tolerances
bool is_zero(const Multivector& a, double tol = 1e-12);
// Inverse of a versor (a product of invertible vectors): V^-1 = ~V / (V ~V), where V ~V is a scalar.
Multivector versor_inverse(const Multivector& v);

// e.g. "0.5 + 1*e1^e4" (blades named by e1..e5; e4 = e+, e5 = e-)
std::string to_string(const Multivector& a, int precision = 6);

}  // namespace sgv::ga
