#include "sgv/symmetry/op.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace sgv {

int modulo24(int n) {
  int m = n % kDen;
  return m < 0 ? m + kDen : m;
}

std::string fraction24(int n) {
  if (n == 0) return "0";
  int g = std::gcd(n < 0 ? -n : n, kDen);
  int num = n / g, den = kDen / g;
  if (den == 1) return std::to_string(num);
  return std::to_string(num) + "/" + std::to_string(den);
}

int Op::det() const {
  const auto& m = rot;
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

int Op::trace() const {
  return rot[0][0] + rot[1][1] + rot[2][2];
}

Op Op::inverse() const {
  // W is unimodular for every crystallographic operation: the adjugate divided by det is integral.
  const auto& m = rot;
  int d = det();
  if (d != 1 && d != -1) throw std::domain_error("Op::inverse: det(W) is not +-1");
  Op r;
  r.rot[0][0] = (m[1][1] * m[2][2] - m[1][2] * m[2][1]) * d;
  r.rot[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) * d;
  r.rot[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) * d;
  r.rot[1][0] = (m[1][2] * m[2][0] - m[1][0] * m[2][2]) * d;
  r.rot[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) * d;
  r.rot[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) * d;
  r.rot[2][0] = (m[1][0] * m[2][1] - m[1][1] * m[2][0]) * d;
  r.rot[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) * d;
  r.rot[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) * d;
  for (int i = 0; i < 3; ++i) {
    int t = 0;
    for (int j = 0; j < 3; ++j) t -= r.rot[i][j] * tran[j];
    r.tran[i] = t;
  }
  return r;
}

Op Op::wrapped() const {
  Op r = *this;
  for (int& t : r.tran) t = modulo24(t);
  return r;
}

int Op::rotation_order() const {
  Op p;
  p.rot = rot;
  for (int k = 1; k <= 6; ++k) {
    if (p.rot == Op{}.rot) return k;
    Op q;
    q.rot = rot;
    p.rot = (q * p).rot;
  }
  return 0;  // not a crystallographic rotation
}

std::string Op::triplet(char style) const {
  const char* names = style == 'a' ? "abc" : "xyz";
  std::string out;
  for (int i = 0; i < 3; ++i) {
    std::string s;
    for (int j = 0; j < 3; ++j) {
      int c = rot[i][j];
      if (c == 0) continue;
      if (c < 0)
        s += '-';
      else if (!s.empty())
        s += '+';
      if (c != 1 && c != -1) s += std::to_string(c < 0 ? -c : c) + "*";
      s += names[j];
    }
    if (tran[i] != 0) {
      std::string f = fraction24(tran[i]);
      if (tran[i] > 0 && !s.empty()) s += '+';
      s += f;
    }
    if (s.empty()) s.push_back('0');
    if (i) out += ',';
    out += s;
  }
  return out;
}

namespace {

// The one parser of coordinate triplets: `unimodular` for operations (det +-1), otherwise any invertible
// linear part (a change of basis, ITA 1.5.1.2, e.g. det 3 for rhombohedral axes).
Op parse_linear_triplet(std::string_view text, bool unimodular) {
  auto fail = [&](const std::string& why) {
    throw std::invalid_argument("bad symmetry operation '" + std::string(text) + "': " + why +
                                " (expected a triplet such as -y+1/4,x,z+1/2)");
  };
  Op op;
  op.rot = IMat3{};
  std::vector<std::string_view> parts;
  size_t start = 0;
  for (size_t i = 0; i <= text.size(); ++i) {
    if (i == text.size() || text[i] == ',') {
      parts.push_back(text.substr(start, i - start));
      start = i + 1;
    }
  }
  if (parts.size() != 3) fail("needs three comma-separated parts");
  for (int row = 0; row < 3; ++row) {
    std::string_view p = parts[row];
    size_t i = 0;
    bool any = false;
    long num24 = 0;
    while (i < p.size()) {
      while (i < p.size() && std::isspace(static_cast<unsigned char>(p[i]))) ++i;
      if (i == p.size()) break;
      int sign = 1;
      if (p[i] == '+' || p[i] == '-') {
        sign = p[i] == '-' ? -1 : 1;
        ++i;
        while (i < p.size() && std::isspace(static_cast<unsigned char>(p[i]))) ++i;
      } else if (any) {
        fail("missing + or - between terms");
      }
      if (i == p.size()) fail("dangling sign");
      // number (integer, fraction or decimal), optionally followed by '*' and a variable
      long numer = 1, denom = 1;
      bool has_num = false;
      if (std::isdigit(static_cast<unsigned char>(p[i])) || p[i] == '.') {
        has_num = true;
        size_t j = i;
        while (j < p.size() && (std::isdigit(static_cast<unsigned char>(p[j])) || p[j] == '.')) ++j;
        std::string numtxt(p.substr(i, j - i));
        if (numtxt.size() > 9) fail("number too long");
        size_t dot = numtxt.find('.');
        if (dot == std::string::npos) {
          numer = std::stol(numtxt);
        } else {
          // decimals such as 0.25 or .5: must be an exact multiple of 1/24 within rounding of the digits
          if (numtxt.find('.', dot + 1) != std::string::npos || numtxt.size() == 1) fail("bad number");
          double v = std::stod(numtxt);
          double v24 = v * kDen;
          long r = std::lround(v24);
          if (std::abs(v24 - r) > 0.02) fail("translation " + numtxt + " is not a multiple of 1/24");
          numer = r;
          denom = kDen;
        }
        i = j;
        while (i < p.size() && std::isspace(static_cast<unsigned char>(p[i]))) ++i;
        if (i < p.size() && p[i] == '/') {
          ++i;
          while (i < p.size() && std::isspace(static_cast<unsigned char>(p[i]))) ++i;
          size_t k = i;
          while (k < p.size() && std::isdigit(static_cast<unsigned char>(p[k]))) ++k;
          if (k == i || k - i > 6) fail("bad fraction");
          long d = std::stol(std::string(p.substr(i, k - i)));
          if (d == 0) fail("division by zero");
          denom *= d;
          i = k;
        }
        while (i < p.size() && std::isspace(static_cast<unsigned char>(p[i]))) ++i;
        if (i < p.size() && p[i] == '*') {
          ++i;
          while (i < p.size() && std::isspace(static_cast<unsigned char>(p[i]))) ++i;
        }
      }
      int var = -1;
      if (i < p.size()) {
        char ch = static_cast<char>(std::tolower(static_cast<unsigned char>(p[i])));
        if (ch == 'x' || ch == 'a')
          var = 0;
        else if (ch == 'y' || ch == 'b')
          var = 1;
        else if (ch == 'z' || ch == 'c')
          var = 2;
        if (var >= 0) ++i;
      }
      if (var >= 0) {
        if (denom != 1) fail("fractional coefficient of a coordinate");
        op.rot[row][var] += static_cast<int>(sign * numer);
      } else {
        if (!has_num) fail("unexpected character '" + std::string(1, p[i]) + "'");
        long scaled = numer * kDen;
        if (scaled % denom != 0) fail("translation is not a multiple of 1/24");
        num24 += sign * scaled / denom;
      }
      any = true;
    }
    if (!any) fail("empty part");
    if (num24 > 100 * kDen || num24 < -100 * kDen) fail("translation too large");
    op.tran[row] = static_cast<int>(num24);
  }
  for (auto& r : op.rot)
    for (int v : r)
      if (v > 6 || v < -6) fail("coefficient out of range");
  int d = op.det();
  if (unimodular && d != 1 && d != -1)
    fail("the linear part is not unimodular (det " + std::to_string(d) + ")");
  if (d == 0) fail("the linear part is singular (det 0)");
  return op;
}

}  // namespace

Op parse_triplet(std::string_view text) {
  return parse_linear_triplet(text, true);
}
Op parse_change_of_basis(std::string_view text) {
  return parse_linear_triplet(text, false);
}

std::size_t OpHash::operator()(const Op& op) const noexcept {
  std::size_t h = 1469598103934665603ull;
  auto mix = [&](int v) { h = (h ^ static_cast<std::size_t>(v + 64)) * 1099511628211ull; };
  for (auto& r : op.rot)
    for (int v : r) mix(v);
  for (int t : op.tran) mix(t);
  return h;
}

}  // namespace sgv
