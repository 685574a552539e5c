// Cl(4,1): blades as bitmasks, geometric product from a sign table built at compile time (seed eq. A.1-A.3).
#include "sgv/ga/multivector.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace sgv::ga {
namespace {

// Sign of the product of basis blades a*b: (-1)^(swaps to sort the factors) times e5^2 = -1 if both hold e5.
constexpr int blade_sign(int a, int b) {
  int swaps = 0;
  for (int x = a >> 1; x != 0; x >>= 1) swaps += __builtin_popcount(x & b);
  int s = (swaps & 1) ? -1 : 1;
  if (a & b & 0b10000) s = -s;  // e5 e5 = -1; e1..e4 square to +1
  return s;
}

struct SignTable {
  signed char s[kBlades][kBlades];
};
constexpr SignTable make_sign_table() {
  SignTable t{};
  for (int a = 0; a < kBlades; ++a)
    for (int b = 0; b < kBlades; ++b) t.s[a][b] = static_cast<signed char>(blade_sign(a, b));
  return t;
}
constexpr SignTable kSign = make_sign_table();

// The non-zero coefficients of a multivector (sparse iteration keeps products of versors cheap).
struct Sparse {
  int n = 0;
  Blade b[kBlades];
  double v[kBlades];
};
Sparse sparse(const Multivector& a) {
  Sparse s;
  for (int i = 0; i < kBlades; ++i)
    if (a.c[i] != 0.0) {
      s.b[s.n] = static_cast<Blade>(i);
      s.v[s.n++] = a.c[i];
    }
  return s;
}

// Sum over blade pairs kept by `keep(a, b)` of sign * a_i * b_j on blade a^b (xor).
template <class Keep>
Multivector product(const Multivector& a, const Multivector& b, Keep keep) {
  const Sparse sa = sparse(a), sb = sparse(b);
  Multivector r;
  for (int i = 0; i < sa.n; ++i)
    for (int j = 0; j < sb.n; ++j) {
      const Blade x = sa.b[i], y = sb.b[j];
      if (keep(x, y)) r.c[x ^ y] += kSign.s[x][y] * sa.v[i] * sb.v[j];
    }
  return r;
}

// Multiply coefficients by +-1 chosen per grade (bit g of `negate` set: grade g flips sign).
Multivector flip_grades(const Multivector& a, unsigned negate) {
  Multivector r = a;
  for (int i = 0; i < kBlades; ++i)
    if ((negate >> grade_of(static_cast<Blade>(i))) & 1u) r.c[i] = -r.c[i];
  return r;
}

}  // namespace

Multivector e1() { return Multivector::blade(0b00001); }
Multivector e2() { return Multivector::blade(0b00010); }
Multivector e3() { return Multivector::blade(0b00100); }
Multivector e_plus() { return Multivector::blade(0b01000); }
Multivector e_minus() { return Multivector::blade(0b10000); }
Multivector e0() { return 0.5 * (e_minus() - e_plus()); }
Multivector einf() { return e_minus() + e_plus(); }

Multivector operator+(const Multivector& a, const Multivector& b) {
  Multivector r;
  for (int i = 0; i < kBlades; ++i) r.c[i] = a.c[i] + b.c[i];
  return r;
}
Multivector operator-(const Multivector& a, const Multivector& b) {
  Multivector r;
  for (int i = 0; i < kBlades; ++i) r.c[i] = a.c[i] - b.c[i];
  return r;
}
Multivector operator-(const Multivector& a) { return -1.0 * a; }
Multivector operator*(double s, const Multivector& a) {
  Multivector r;
  for (int i = 0; i < kBlades; ++i) r.c[i] = s * a.c[i];
  return r;
}
Multivector operator*(const Multivector& a, double s) { return s * a; }

Multivector operator*(const Multivector& a, const Multivector& b) {
  return product(a, b, [](Blade, Blade) { return true; });
}
// Outer product: only blades without common factors survive.
Multivector operator^(const Multivector& a, const Multivector& b) {
  return product(a, b, [](Blade x, Blade y) { return (x & y) == 0; });
}
// Left contraction: blade x contracts onto y iff x is a subset of y (grade(y) - grade(x) remains).
Multivector operator|(const Multivector& a, const Multivector& b) {
  return product(a, b, [](Blade x, Blade y) { return (x & ~y) == 0; });
}
double scalar_product(const Multivector& a, const Multivector& b) {
  double s = 0;
  for (int i = 0; i < kBlades; ++i) s += kSign.s[i][i] * a.c[i] * b.c[i];
  return s;
}

// Reverse: grade k gets (-1)^(k(k-1)/2), i.e. grades 2, 3 flip.
Multivector reverse(const Multivector& a) { return flip_grades(a, 0b001100); }
Multivector grade_involution(const Multivector& a) { return flip_grades(a, 0b101010); }
Multivector grade(const Multivector& a, int k) {
  Multivector r;
  for (int i = 0; i < kBlades; ++i)
    if (grade_of(static_cast<Blade>(i)) == k) r.c[i] = a.c[i];
  return r;
}
double norm2(const Multivector& a) { return scalar_product(a, reverse(a)); }
double max_abs(const Multivector& a) {
  double m = 0;
  for (double x : a.c) m = std::fmax(m, std::fabs(x));
  return m;
}
bool is_zero(const Multivector& a, double tol) { return max_abs(a) <= tol; }

Multivector versor_inverse(const Multivector& v) {
  const double n = norm2(v);  // V ~V is a scalar for a versor
  if (n == 0.0 || !std::isfinite(n))
    throw std::invalid_argument("versor_inverse: not invertible: " + to_string(v));
  return (1.0 / n) * reverse(v);
}

std::string to_string(const Multivector& a, int precision) {
  static const char* const kNames[] = {"e1", "e2", "e3", "e4", "e5"};
  std::string out;
  char buf[64];
  for (int i = 0; i < kBlades; ++i) {
    if (a.c[i] == 0.0) continue;
    std::snprintf(buf, sizeof buf, "%.*g", precision, a.c[i]);
    if (!out.empty()) out += buf[0] == '-' ? " - " : " + ";
    out += (!out.empty() && buf[0] == '-') ? buf + 1 : buf;
    for (int k = 0, first = 1; k < kDim; ++k)
      if (i >> k & 1) {
        out += first ? "*" : "^";
        out += kNames[k];
        first = 0;
      }
  }
  return out.empty() ? "0" : out;
}

}  // namespace sgv::ga
