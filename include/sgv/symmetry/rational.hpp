// Exact rational numbers for symmetry-element analysis: locations and screw/glide parts can be finer than the
// 1/24 grid of Op translations (e.g. a 3-fold screw part (1/3)(I+W+W^2)w), so the analysis never rounds.
#pragma once
#include <array>
#include <compare>
#include <cstdint>
#include <numeric>
#include <string>

namespace sgv {

struct Rational {
  std::int64_t num = 0, den = 1;  // den > 0, gcd(num, den) == 1

  constexpr Rational() = default;
  constexpr Rational(std::int64_t n) : num(n), den(1) {}  // NOLINT: implicit from integers is intended
  constexpr Rational(std::int64_t n, std::int64_t d) : num(n), den(d) {
    if (den < 0) num = -num, den = -den;
    std::int64_t g = std::gcd(num < 0 ? -num : num, den);
    if (g > 1) num /= g, den /= g;
  }
  static constexpr Rational from24(int n) { return Rational(n, 24); }

  friend constexpr Rational operator+(Rational a, Rational b) {
    return Rational(a.num * (b.den) + b.num * a.den, a.den * b.den);
  }
  friend constexpr Rational operator-(Rational a, Rational b) {
    return Rational(a.num * b.den - b.num * a.den, a.den * b.den);
  }
  friend constexpr Rational operator*(Rational a, Rational b) {
    return Rational(a.num * b.num, a.den * b.den);
  }
  friend constexpr Rational operator/(Rational a, Rational b) {
    return Rational(a.num * b.den, a.den * b.num);
  }
  constexpr Rational operator-() const { return Rational(-num, den); }
  constexpr Rational& operator+=(Rational b) { return *this = *this + b; }
  constexpr Rational& operator-=(Rational b) { return *this = *this - b; }
  friend constexpr bool operator==(Rational a, Rational b) { return a.num == b.num && a.den == b.den; }
  friend constexpr std::strong_ordering operator<=>(Rational a, Rational b) {
    return a.num * b.den <=> b.num * a.den;
  }

  constexpr bool is_zero() const { return num == 0; }
  constexpr bool is_integer() const { return den == 1; }
  constexpr int sign() const { return num > 0 ? 1 : (num < 0 ? -1 : 0); }
  constexpr std::int64_t floor() const { return num >= 0 ? num / den : -((-num + den - 1) / den); }
  constexpr Rational frac() const { return *this - Rational(floor()); }  // into [0, 1)
  constexpr Rational abs() const { return Rational(num < 0 ? -num : num, den); }
  double to_double() const { return static_cast<double>(num) / static_cast<double>(den); }
  // "0", "1/4", "-1/2", "3", "5/12"
  std::string str() const {
    return den == 1 ? std::to_string(num) : std::to_string(num) + "/" + std::to_string(den);
  }
};

using RVec3 = std::array<Rational, 3>;

inline RVec3 to_rvec(const std::array<int, 3>& t24) {
  return {Rational::from24(t24[0]), Rational::from24(t24[1]), Rational::from24(t24[2])};
}

}  // namespace sgv
