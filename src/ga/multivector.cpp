// Cl(4,1): blades as bitmasks, geometric product from a sign table built at compile time (seed eq. A.1-A.3).
#include "sgv/ga/multivector.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace sgv::ga {
namespace {

// Sum over blade pairs kept by `keep(a, b)` of sign * a_i * b_j on blade a^b (xor). Only the non-zero
// coefficients are visited (versors use at most 16 of the 32 blades).
template <class Keep>
Multivector product(const Multivector& a, const Multivector& b, Keep keep) {
  int nb = 0;
  Blade ib[kBlades];
  double vb[kBlades];
  for (int j = 0; j < kBlades; ++j)
    if (b.c[j] != 0.0) {
      ib[nb] = static_cast<Blade>(j);
      vb[nb++] = b.c[j];
    }
  Multivector r;
  for (int i = 0; i < kBlades; ++i) {
    const double ai = a.c[i];
    if (ai == 0.0) continue;
    const double* sign = kBladeSign.s[i];
    for (int k = 0; k < nb; ++k) {
      const Blade j = ib[k];
      if (keep(static_cast<Blade>(i), j)) r.c[i ^ j] += sign[j] * ai * vb[k];
    }
  }
  return r;
}

// Per-blade signs of the reverse (grades 2, 3 flip: (-1)^(k(k-1)/2)) and of the grade involution (odd flip).
struct GradeSigns {
  double reverse[kBlades], involution[kBlades];
};
constexpr GradeSigns make_grade_signs() {
  GradeSigns g{};
  for (int i = 0; i < kBlades; ++i) {
    const int k = grade_of(static_cast<Blade>(i));
    g.reverse[i] = (k * (k - 1) / 2) % 2 ? -1.0 : 1.0;
    g.involution[i] = k % 2 ? -1.0 : 1.0;
  }
  return g;
}
constexpr GradeSigns kGradeSigns = make_grade_signs();

Multivector times_signs(const Multivector& a, const double (&sign)[kBlades]) {
  Multivector r;
  for (int i = 0; i < kBlades; ++i) r.c[i] = sign[i] * a.c[i];
  return r;
}

}  // namespace

Multivector e1() {
  return Multivector::blade(0b00001);
}
Multivector e2() {
  return Multivector::blade(0b00010);
}
Multivector e3() {
  return Multivector::blade(0b00100);
}
Multivector e_plus() {
  return Multivector::blade(0b01000);
}
Multivector e_minus() {
  return Multivector::blade(0b10000);
}
Multivector e0() {
  return 0.5 * (e_minus() - e_plus());
}
Multivector einf() {
  return e_minus() + e_plus();
}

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
Multivector operator-(const Multivector& a) {
  return -1.0 * a;
}
Multivector operator*(double s, const Multivector& a) {
  Multivector r;
  for (int i = 0; i < kBlades; ++i) r.c[i] = s * a.c[i];
  return r;
}
Multivector operator*(const Multivector& a, double s) {
  return s * a;
}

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
Multivector blade_product(Blade b, const Multivector& a) {
  Multivector r;
  const double* sign = kBladeSign.s[b];
  for (int i = 0; i < kBlades; ++i) r.c[b ^ i] = sign[i] * a.c[i];
  return r;
}
double scalar_product(const Multivector& a, const Multivector& b) {
  double s = 0;
  for (int i = 0; i < kBlades; ++i) s += kBladeSign.s[i][i] * a.c[i] * b.c[i];
  return s;
}

Multivector reverse(const Multivector& a) {
  return times_signs(a, kGradeSigns.reverse);
}
Multivector grade_involution(const Multivector& a) {
  return times_signs(a, kGradeSigns.involution);
}
Multivector grade(const Multivector& a, int k) {
  Multivector r;
  for (int i = 0; i < kBlades; ++i)
    if (grade_of(static_cast<Blade>(i)) == k) r.c[i] = a.c[i];
  return r;
}
double norm2(const Multivector& a) {  // <a ~a>_0 = sum of sign(i,i) reverse(i) a_i^2
  double s = 0;
  for (int i = 0; i < kBlades; ++i) s += kBladeSign.s[i][i] * kGradeSigns.reverse[i] * a.c[i] * a.c[i];
  return s;
}
double max_abs(const Multivector& a) {
  double m = 0;
  for (double x : a.c) m = std::fmax(m, std::fabs(x));
  return m;
}
bool is_zero(const Multivector& a, double tol) {
  return max_abs(a) <= tol;
}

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
