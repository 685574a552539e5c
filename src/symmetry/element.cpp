// Analysis of one operation (W, w): ITA 2016 1.2.2.4 / ITA 11.2, ../shared/reference/ita-interpretation.md.
#include "sgv/symmetry/element.hpp"

#include <array>
#include <cstdlib>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "element_internal.hpp"

namespace sgv {
namespace detail {

IVec3 primitive(IVec3 u) {
  int g = std::gcd(std::gcd(std::abs(u[0]), std::abs(u[1])), std::abs(u[2]));
  if (g > 1)
    for (int& c : u) c /= g;
  return u;
}

IVec3 cross(const IVec3& a, const IVec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// Kernel of a rank-2 integer matrix: the cross product of two independent rows.
IVec3 kernel_rank2(const IMat3& m) {
  for (auto [i, j] : {std::pair{0, 1}, std::pair{0, 2}, std::pair{1, 2}}) {
    IVec3 c = cross(m[i], m[j]);
    if (c != IVec3{0, 0, 0}) return primitive(c);
  }
  throw std::logic_error("kernel_rank2: matrix rank is not 2");
}

RVec3 mat_vec(const IMat3& w, const RVec3& x) {
  RVec3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (w[i][j]) r[i] += Rational(w[i][j]) * x[j];
  return r;
}

// Solves rows . x = rhs (consistent, full column rank) by Gaussian elimination over the rationals.
RVec3 solve(std::vector<std::array<Rational, 4>> rows) {
  int r = 0;
  std::array<int, 3> pivot_row{-1, -1, -1};
  for (int c = 0; c < 3 && r < static_cast<int>(rows.size()); ++c) {
    int p = -1;
    for (int i = r; i < static_cast<int>(rows.size()); ++i)
      if (!rows[i][c].is_zero()) {
        p = i;
        break;
      }
    if (p < 0) continue;
    std::swap(rows[r], rows[p]);
    Rational inv = Rational(1) / rows[r][c];
    for (auto& v : rows[r]) v = v * inv;
    for (int i = 0; i < static_cast<int>(rows.size()); ++i) {
      if (i == r || rows[i][c].is_zero()) continue;
      Rational f = rows[i][c];
      for (int k = 0; k < 4; ++k) rows[i][k] -= f * rows[r][k];
    }
    pivot_row[c] = r++;
  }
  RVec3 x{};
  for (int c = 0; c < 3; ++c) {
    if (pivot_row[c] < 0) throw std::logic_error("solve: singular system");
    x[c] = rows[pivot_row[c]][3];
  }
  return x;
}

std::string coordinate(Rational coef, char var, Rational off) {
  if (coef.is_zero()) return off.str();
  std::string s = coef == Rational(1) ? "" : coef == Rational(-1) ? "-" : coef.str();
  s += var;
  if (off.sign() > 0) s += "+" + off.str();
  if (off.sign() < 0) s += off.str();
  return s;
}

bool congruent(const RVec3& a, const RVec3& b) {
  for (int i = 0; i < 3; ++i)
    if (!(a[i] - b[i]).is_integer()) return false;
  return true;
}

Rational dot(const IVec3& r, const RVec3& x) {
  return Rational(r[0]) * x[0] + Rational(r[1]) * x[1] + Rational(r[2]) * x[2];
}

// Index set to zero in ITA's point on a line: z if the line is not normal to z, else x, else y
// ("x,x-1/6,1/6", "x-1/3,x-1/6,x", "-x+1/2,1/4,x").
int line_zero_index(const IVec3& u) {
  return u[2] != 0 ? 2 : (u[0] != 0 ? 0 : 1);
}

std::string line_text(const IVec3& u, const RVec3& p) {
  static constexpr char names[] = "xyz";
  int v = u[0] != 0 ? 0 : (u[1] != 0 ? 1 : 2);
  std::string s;
  for (int i = 0; i < 3; ++i) {
    if (i) s += ',';
    s += coordinate(Rational(u[i]), names[v], p[i]);
  }
  return s;
}

RVec3 canonical_line_point(const IVec3& u, const RVec3& p) {
  int k = line_zero_index(u);
  Rational s = -p[k] / Rational(u[k]);
  RVec3 q;
  for (int i = 0; i < 3; ++i) q[i] = p[i] + s * Rational(u[i]);
  return q;
}

PlaneGeometry plane_geometry(const IVec3& row, Rational d) {
  PlaneGeometry g;
  g.row = row;
  g.d = d;
  static constexpr char names[] = "xyz";
  int nz = 0;
  for (int c : row) nz += c != 0;
  int i = row[0] != 0 ? 0 : (row[1] != 0 ? 1 : 2);  // the coordinate that carries the offset ("x+1/2,-x,z")
  g.point = RVec3{};
  g.point[i] = d / Rational(row[i]);
  std::array<std::string, 3> c;
  if (nz == 1) {
    for (int m = 0; m < 3; ++m) c[m] = m == i ? g.point[i].str() : std::string(1, names[m]);
    int j = (i + 1) % 3, k = (i + 2) % 3;
    if (j > k) std::swap(j, k);
    g.basis = {IVec3{}, IVec3{}};
    g.basis[0][j] = 1;
    g.basis[1][k] = 1;
  } else if (nz == 2) {
    int j = (i == 0 && row[1] != 0) ? 1 : 2;  // the second non-zero index
    int k = 3 - i - j;
    IVec3 dir{};
    dir[i] = row[j];
    dir[j] = -row[i];
    dir = ita_direction_sign(dir);
    c[k] = std::string(1, names[k]);
    c[i] = coordinate(Rational(dir[i]), names[i], g.point[i]);
    c[j] = coordinate(Rational(dir[j]), names[i], g.point[j]);
    IVec3 ek{};
    ek[k] = 1;
    g.basis = {dir, ek};
  } else {
    // Not met in ITA settings (every plane contains a lattice axis); x and y stay free.
    Rational rz(row[2]);
    c[0] = "x";
    c[1] = "y";
    std::string z = (d / rz).str();
    if (row[0])
      z += (Rational(-row[0]) / rz).sign() > 0 ? "+" + (Rational(-row[0]) / rz).str() + "x"
                                               : (Rational(-row[0]) / rz).str() + "x";
    if (row[1])
      z += (Rational(-row[1]) / rz).sign() > 0 ? "+" + (Rational(-row[1]) / rz).str() + "y"
                                               : (Rational(-row[1]) / rz).str() + "y";
    c[2] = z;
    g.basis = {cross(row, IVec3{0, 0, 1}), cross(row, IVec3{1, 0, 0})};
  }
  g.text = c[0] + "," + c[1] + "," + c[2];
  return g;
}

// Glide letter from the glide vector g in the plane's lattice basis (ITA 2016 Table 2.1.2.2):
// half an axis -> a, b, c; half a basis diagonal -> n; a quarter of it -> d; a mirror -> m; otherwise g.
char glide_letter(const PlaneGeometry& pl, const RVec3& g) {
  auto coef = [&](const IVec3& b) -> Rational {
    for (int m = 0; m < 3; ++m)
      if (b[m] != 0) return g[m] / Rational(b[m]);
    return Rational(0);
  };
  auto reduced = [](Rational x) {
    Rational f = x.frac();
    if (f > Rational(1, 2)) f = f - Rational(1);
    return f.abs();
  };
  int nz = 0;
  for (int c : pl.row) nz += c != 0;
  if (nz == 3) {
    bool zero = true;
    for (const auto& c : g) zero = zero && c.is_integer();
    return zero ? 'm' : 'g';
  }
  Rational a = reduced(coef(pl.basis[0])), b = reduced(coef(pl.basis[1]));
  const Rational half(1, 2), quarter(1, 4);
  auto axis_letter = [](const IVec3& v) -> char {
    int n = 0, idx = 0;
    for (int m = 0; m < 3; ++m)
      if (v[m]) ++n, idx = m;
    return n == 1 ? static_cast<char>('a' + idx) : 'g';
  };
  if (a.is_zero() && b.is_zero()) return 'm';
  if (a == half && b.is_zero()) return axis_letter(pl.basis[0]);
  if (b == half && a.is_zero()) return axis_letter(pl.basis[1]);
  if (a == half && b == half) return 'n';
  if (a == quarter && b == quarter) return 'd';
  return 'g';
}

}  // namespace detail

using namespace detail;

IVec3 ita_direction_sign(IVec3 u) {
  int nz = 0, pos = 0;
  for (int c : u) nz += c != 0, pos += c > 0;
  bool flip = false;
  if (nz == 1) {
    flip = pos == 0;
  } else if (nz == 2) {
    int first =
        u[0] == 0 ? 1 : (u[1] == 0 ? 2 : 0);  // cyclically first non-zero: (x,y)->x, (y,z)->y, (z,x)->z
    flip = u[first] < 0;
  } else if (nz == 3) {
    flip = pos % 2 == 0;
  }
  if (flip)
    for (int& c : u) c = -c;
  return u;
}

std::string format_rvec(const RVec3& v) {
  return v[0].str() + "," + v[1].str() + "," + v[2].str();
}

std::string to_string(OpType t) {
  return t == OpType::Reflection ? "m" : std::to_string(static_cast<int>(t));
}

std::string to_string(Sense s) {
  return s == Sense::Plus ? "+" : (s == Sense::Minus ? "-" : "");
}

std::string to_string(LocationKind k) {
  switch (k) {
    case LocationKind::None:
      return "none";
    case LocationKind::Point:
      return "point";
    case LocationKind::Line:
      return "line";
    case LocationKind::Plane:
      return "plane";
  }
  return "?";
}

OpInfo analyze_op(const Op& op, std::span<const Op> centring) {
  OpInfo info;
  info.op = op;
  const IMat3& W = op.rot;
  const int det = op.det(), tr = op.trace();
  const RVec3 w = to_rvec(op.tran);
  // 1. type and order from det and trace (ITA 1.2.2.4, table in ita-interpretation.md)
  using enum OpType;
  static constexpr OpType proper[] = {Two, Three, Four, Six, One};  // tr -1, 0, 1, 2, 3
  static constexpr OpType improper[] = {BarOne, BarSix, BarFour, BarThree,
                                        Reflection};  // tr -3, -2, -1, 0, 1
  static constexpr int proper_order[] = {2, 3, 4, 6, 1}, improper_order[] = {2, 6, 4, 6, 2};
  if (det == 1 && tr >= -1 && tr <= 3) {
    info.type = proper[tr + 1];
    info.order = proper_order[tr + 1];
  } else if (det == -1 && tr >= -3 && tr <= 1) {
    info.type = improper[tr + 3];
    info.order = improper_order[tr + 3];
  } else {
    throw std::invalid_argument("not a crystallographic operation: " + op.triplet());
  }
  if (op.rotation_order() != info.order)
    throw std::invalid_argument("not a crystallographic operation: " + op.triplet());
  const IMat3 I{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  IMat3 WmI = W;
  for (int i = 0; i < 3; ++i) WmI[i][i] -= 1;

  // 4. intrinsic part w_g = (1/k)(I + W + ... + W^{k-1}) w
  {
    RVec3 sum{}, x = w;
    for (int p = 0; p < info.order; ++p) {
      for (int i = 0; i < 3; ++i) sum[i] += x[i];
      x = mat_vec(W, x);
    }
    for (auto& c : sum) c = c / Rational(info.order);
    info.intrinsic = info.type == One ? w : sum;
  }

  // 2. axis: (det W . W - I) u = 0, and 3. sense
  if (info.type != One && info.type != BarOne) {
    IMat3 M = W;
    for (auto& r : M)
      for (int& v : r) v *= det;
    for (int i = 0; i < 3; ++i) M[i][i] -= 1;
    IVec3 u = ita_direction_sign(kernel_rank2(M));
    info.has_axis = true;
    info.axis = u;
    if (info.order > 2) {
      IVec3 x{};
      for (int i = 0; i < 3; ++i) {
        x = IVec3{};
        x[i] = 1;
        if (cross(u, x) != IVec3{0, 0, 0}) break;
      }
      IVec3 y{};
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) y[i] += det * W[i][j] * x[j];
      int d = u[0] * (x[1] * y[2] - x[2] * y[1]) - u[1] * (x[0] * y[2] - x[2] * y[0]) +
              u[2] * (x[0] * y[1] - x[1] * y[0]);
      info.sense = d > 0 ? Sense::Plus : Sense::Minus;
    }
  }

  // 5. location
  RVec3 wl;
  for (int i = 0; i < 3; ++i) wl[i] = w[i] - info.intrinsic[i];
  Location& loc = info.location;
  const OpType t = info.type;
  const std::string type = to_string(t), sense = to_string(info.sense);
  if (t == One) {
    // identity or lattice/centring translation: no location
  } else if (t == BarOne) {
    loc.kind = LocationKind::Point;
    for (int i = 0; i < 3; ++i) loc.point[i] = w[i] / Rational(2);
    loc.text = format_rvec(loc.point);
  } else if (t == Reflection) {
    loc.kind = LocationKind::Plane;
    loc.normal = info.axis;
    int row = 0;
    while (WmI[row] == IVec3{0, 0, 0}) ++row;
    IVec3 r = WmI[row];
    int g = std::gcd(std::gcd(std::abs(r[0]), std::abs(r[1])), std::abs(r[2]));
    Rational d = -wl[row] / Rational(g);
    for (int& c : r) c /= g;
    IVec3 rs = ita_direction_sign(r);
    if (rs != r) d = -d;
    PlaneGeometry pl = plane_geometry(rs, d);
    loc.plane_row = rs;
    loc.plane_d = d;
    loc.point = pl.point;
    loc.text = pl.text;
    info.glide = glide_letter(pl, info.intrinsic);
    if (info.glide != 'm' && !centring.empty()) {
      // ITA 2016 Table 2.1.2.2, e: the plane carries two glide reflections with perpendicular glide vectors
      // b0/2 and b1/2 of its conventional lattice (b0, b1: pl.basis), and no mirror. The glides
      // of the plane are w_g + t for the lattice vectors t in it, centring included: a centring vector c
      // with an integer row . c lies in the plane after a conventional translation (I centring and the
      // diagonal planes of Nos. 107, 108, 121, 139, 140, 217, 229).
      int unit = 0;
      while (std::abs(rs[unit]) != 1) ++unit;
      const std::array<RVec3, 2> halves{
          RVec3{Rational(pl.basis[0][0], 2), Rational(pl.basis[0][1], 2), Rational(pl.basis[0][2], 2)},
          RVec3{Rational(pl.basis[1][0], 2), Rational(pl.basis[1][1], 2), Rational(pl.basis[1][2], 2)}};
      bool mirror = false;
      std::array<bool, 2> seen{};
      for (const Op& c : centring) {
        if (c.rot != I) continue;
        RVec3 cv = to_rvec(c.tran);
        Rational off = dot(rs, cv);
        if (!off.is_integer()) continue;  // moves the plane by a non-lattice amount
        cv[unit] -= off * Rational(rs[unit]);
        RVec3 g2;
        for (int i = 0; i < 3; ++i) g2[i] = info.intrinsic[i] + cv[i];
        if (congruent(g2, RVec3{})) mirror = true;
        for (int h = 0; h < 2; ++h) seen[h] = seen[h] || congruent(g2, halves[h]);
      }
      info.double_glide = !mirror && seen[0] && seen[1];
    }
  } else if (det == 1) {  // rotations and screw rotations: a line
    loc.kind = LocationKind::Line;
    loc.direction = info.axis;
    std::vector<std::array<Rational, 4>> rows;
    for (int i = 0; i < 3; ++i)
      rows.push_back({Rational(WmI[i][0]), Rational(WmI[i][1]), Rational(WmI[i][2]), -wl[i]});
    std::array<Rational, 4> fix{};
    fix[line_zero_index(info.axis)] = Rational(1);
    rows.push_back(fix);
    loc.point = solve(rows);
    loc.text = line_text(info.axis, loc.point);
  } else {  // -3, -4, -6: the axis through the inversion point (W - I) x = -w
    loc.kind = LocationKind::Line;
    loc.direction = info.axis;
    std::vector<std::array<Rational, 4>> rows;
    for (int i = 0; i < 3; ++i)
      rows.push_back({Rational(WmI[i][0]), Rational(WmI[i][1]), Rational(WmI[i][2]), -w[i]});
    loc.point = solve(rows);
    loc.text =
        line_text(info.axis, canonical_line_point(info.axis, loc.point)) + "; " + format_rvec(loc.point);
  }

  // Seitz symbol {R|w} in ASCII: rotation part type+sense+direction, translation components
  {
    std::string r = type;
    if (t != One && t != BarOne) {
      r += sense;
      for (int c : info.axis) r += std::to_string(c);
    }
    info.seitz = "{" + r + "|" + w[0].str() + " " + w[1].str() + " " + w[2].str() + "}";
  }

  // 6. ITA symbol, spacing as printed in ITA's symmetry-operation blocks
  bool has_intrinsic =
      !(info.intrinsic[0].is_zero() && info.intrinsic[1].is_zero() && info.intrinsic[2].is_zero());
  std::string vec = "(" + format_rvec(info.intrinsic) + ")";
  if (t == One) {
    info.ita = has_intrinsic ? "t " + vec : "1";
  } else if (t == BarOne) {
    info.ita = "-1  " + loc.text;
  } else if (t == Reflection) {
    char L = info.glide;
    if (L == 'm' || L == 'a' || L == 'b' || L == 'c')
      info.ita = std::string(1, L) + "  " + loc.text;
    else
      info.ita = std::string(1, L) + " " + vec + " " + loc.text;
  } else if (det == 1) {
    std::string head = type + sense;
    if (head.size() == 1) head += ' ';
    info.ita = has_intrinsic ? head + vec + " " + loc.text : head + " " + loc.text;
  } else {
    info.ita = type + sense + " " + loc.text;
  }
  return info;
}

}  // namespace sgv
