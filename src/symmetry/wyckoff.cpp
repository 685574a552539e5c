// Wyckoff positions from the exact operations (see sgv/symmetry/wyckoff.hpp and docs/wyckoff.md).
//
// A point's site-symmetry group is its stabiliser; the set of points a site-symmetry group S fixes is an
// affine subspace ("flat"), and a Wyckoff position is a G-orbit of such flats (ITA 1.4.4.2: points whose
// site-symmetry groups are conjugate in G). Every flat is found among
//   - the fixed flats of single operations (W, w + t): planes of mirrors, lines of rotations, points of -1,
//   -3,
//     -4, -6; every such flat is the fixed set of its own stabiliser;
//   - points of a rotation line fixed by a further operation (site groups 222, 32, 422, 622, 23, 432, ...);
//   - the whole space (the general position).
// Flats are compared modulo the lattice by an exact key.
#include "sgv/symmetry/wyckoff.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>
#include <numeric>
#include <set>
#include <stdexcept>

#include "sgv/symmetry/element.hpp"
#include "sgv/symmetry/subperiodic_group.hpp"

namespace sgv {

namespace {

struct TableRow {
  short hall;
  char letter;
  signed char w[9];
  signed char t[3];
};

const TableRow kTable[] = {
#include "wyckoff_table.inc"
};

struct SubperiodicRow {
  char kind;  // 'L' layer, 'R' rod, 'F' frieze
  short number;
  char letter;
  signed char w[9];
  signed char t[3];
};

const SubperiodicRow kSubperiodicTable[] = {
#include "subperiodic_wyckoff_table.inc"
};

// The lattice directions: all three for a space group; a layer, rod or frieze group has no translation along
// the others, so there a fixed point's coordinate and a site operation's lattice shift are exactly 0.
using Periodic = std::array<bool, 3>;
constexpr Periodic kSpace{true, true, true};

IVec3 mat_vec(const IMat3& m, const IVec3& v) {
  IVec3 r{};
  for (int i = 0; i < 3; ++i) r[i] = m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2];
  return r;
}

IMat3 mat_mul(const IMat3& a, const IMat3& b) {
  IMat3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
  return r;
}

const IMat3 kIdentity{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};

IMat3 i_minus(const IMat3& w) {  // M = I - W: (W, w) fixes x iff M x = w
  IMat3 m{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[i][j] = (i == j) - w[i][j];
  return m;
}

IVec3 cross(const IVec3& a, const IVec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

bool is_zero(const IVec3& v) {
  return v[0] == 0 && v[1] == 0 && v[2] == 0;
}

// Divided by the gcd of its components, first non-zero component positive.
IVec3 primitive(IVec3 v) {
  int g = std::gcd(std::gcd(std::abs(v[0]), std::abs(v[1])), std::abs(v[2]));
  if (g == 0) return v;
  int s = v[0] != 0 ? v[0] : (v[1] != 0 ? v[1] : v[2]);
  if (s < 0) g = -g;
  for (int& c : v) c /= g;
  return v;
}

Rational dot(const IVec3& r, const RVec3& p) {
  return r[0] * p[0] + r[1] * p[1] + r[2] * p[2];
}

RVec3 apply(const Op& g, const RVec3& p) {
  RVec3 r;
  for (int i = 0; i < 3; ++i) r[i] = dot(g.rot[i], p) + Rational::from24(g.tran[i]);
  return r;
}

// Row-style Hermite normal form of the integer rows: a Z-basis of the lattice they span.
std::vector<IVec3> hermite_rows(std::vector<IVec3> rows) {
  std::size_t r = 0;
  for (int col = 0; col < 3 && r < rows.size(); ++col) {
    for (;;) {  // Euclid on column `col` over rows r..end
      std::size_t best = rows.size();
      for (std::size_t i = r; i < rows.size(); ++i)
        if (rows[i][col] != 0 && (best == rows.size() || std::abs(rows[i][col]) < std::abs(rows[best][col])))
          best = i;
      if (best == rows.size()) break;
      std::swap(rows[r], rows[best]);
      bool done = true;
      for (std::size_t i = r + 1; i < rows.size(); ++i) {
        int q = rows[i][col] / rows[r][col];
        for (int k = 0; k < 3; ++k) rows[i][k] -= q * rows[r][k];
        if (rows[i][col] != 0) done = false;
      }
      if (done) break;
    }
    if (rows[r][col] == 0) continue;
    if (rows[r][col] < 0)
      for (int& c : rows[r]) c = -c;
    for (std::size_t i = 0; i < r; ++i) {
      int q = rows[i][col] / rows[r][col];
      if (rows[i][col] - q * rows[r][col] < 0) --q;
      for (int k = 0; k < 3; ++k) rows[i][k] -= q * rows[r][k];
    }
    ++r;
  }
  rows.resize(r);
  return rows;
}

// An affine subspace p + (its direction): dim 0 point, 1 line along `dir`, 2 plane with normal row `dir`
// (primitive, first non-zero component positive), 3 the whole space.
struct Flat {
  RVec3 p{};
  int dim = 0;
  IVec3 dir{};
};

// The flat modulo lattice translations: dim, dir and R p mod 1, R a Z-basis of the integer rows annihilating
// the direction (so that R maps Z^3 onto Z^(3-dim) and R p mod 1 is the class of p).
struct FlatKey {
  int dim = 0;
  IVec3 dir{};
  RVec3 c{};
  auto operator<=>(const FlatKey&) const = default;
};

FlatKey key_of(const Flat& f) {
  FlatKey k{f.dim, f.dir, {}};
  if (f.dim == 0) {
    for (int i = 0; i < 3; ++i) k.c[i] = f.p[i].frac();
  } else if (f.dim == 2) {
    k.c[0] = dot(f.dir, f.p).frac();
  } else if (f.dim == 1) {
    std::vector<IVec3> rows;
    for (int i = 0; i < 3; ++i) {
      IVec3 e{};
      e[i] = 1;
      rows.push_back(cross(e, f.dir));
    }
    rows = hermite_rows(rows);
    for (std::size_t i = 0; i < rows.size(); ++i) k.c[i] = dot(rows[i], f.p).frac();
  }
  return k;
}

Flat image(const Op& g, const Flat& f) {
  Flat r{apply(g, f.p), f.dim, f.dir};
  if (f.dim == 1) r.dir = primitive(mat_vec(g.rot, f.dir));
  if (f.dim == 2) {  // normal row n -> n W^-1
    IMat3 inv = g.inverse().rot;
    IVec3 n{};
    for (int j = 0; j < 3; ++j) n[j] = f.dir[0] * inv[0][j] + f.dir[1] * inv[1][j] + f.dir[2] * inv[2][j];
    r.dir = primitive(n);
  }
  return r;
}

// Vectors spanning the flat's direction.
std::vector<IVec3> spanning(const Flat& f) {
  std::vector<IVec3> v;
  if (f.dim == 1) v.push_back(f.dir);
  if (f.dim == 2)
    for (int i = 0; i < 3; ++i) {
      IVec3 e{};
      e[i] = 1;
      IVec3 c = cross(e, f.dir);
      if (!is_zero(c)) v.push_back(c);
    }
  if (f.dim == 3) v = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  return v;
}

// The operations of G (translations adjusted by a lattice vector) that fix every point of the flat.
std::vector<Op> stabiliser(const Flat& f, const std::vector<Op>& ops, const Periodic& periodic) {
  std::vector<Op> s;
  std::vector<IVec3> span = spanning(f);
  for (const Op& g : ops) {
    IMat3 m = i_minus(g.rot);
    bool fixes = true;
    for (const IVec3& v : span) fixes = fixes && is_zero(mat_vec(m, v));
    if (!fixes) continue;
    Op site = g;
    for (int i = 0; i < 3 && fixes; ++i) {
      Rational t = dot(m[i], f.p) - Rational::from24(g.tran[i]);  // M p - w: the lattice shift needed
      if (!t.is_integer() || (!periodic[i] && t != Rational(0))) fixes = false;
      site.tran[i] += static_cast<int>(t.num) * kDen;
    }
    if (fixes) s.push_back(site);
  }
  std::stable_partition(s.begin(), s.end(), [](const Op& o) { return o.rot == kIdentity; });
  return s;
}

// The fixed flats of (W, w + t) for all lattice vectors t, one per class modulo the lattice among those
// meeting the unit cube (which is all of them): with M = I - W the fixed points solve M x = w + t, and for x
// in [0,1]^3 each t_i lies between the sums of the negative and of the positive entries of row i of M.
void fixed_flats(const Op& g, const Periodic& periodic, std::vector<Flat>& out) {
  if (g.rot == kIdentity) return;
  int n = g.rotation_order();
  IMat3 s{}, t{}, pw = kIdentity;  // S = sum W^k (projector onto the fixed space, times n), T = sum k W^k
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) s[i][j] += pw[i][j], t[i][j] += k * pw[i][j];
    pw = mat_mul(g.rot, pw);
  }
  IMat3 m = i_minus(g.rot);
  Flat proto;
  IVec3 axis{};
  for (int j = 0; j < 3; ++j)
    if (is_zero(axis)) axis = {s[0][j], s[1][j], s[2][j]};
  bool proper = g.det() > 0;
  if (proper) {
    proto.dim = 1;
    proto.dir = primitive(axis);
  } else if (g.trace() == 1) {  // a reflection: M has rank 1, its rows are multiples of the normal
    proto.dim = 2;
    for (const auto& row : m)
      if (is_zero(proto.dir)) proto.dir = primitive(row);
  } else {
    proto.dim = 0;  // -1, -3, -4, -6
  }
  int lo[3], hi[3];
  for (int i = 0; i < 3; ++i) {
    lo[i] = hi[i] = 0;
    if (periodic[i])
      for (int j = 0; j < 3; ++j) (m[i][j] < 0 ? lo[i] : hi[i]) += m[i][j];
  }
  for (int a = lo[0]; a <= hi[0]; ++a)
    for (int b = lo[1]; b <= hi[1]; ++b)
      for (int c = lo[2]; c <= hi[2]; ++c) {
        IVec3 v{g.tran[0] + kDen * a, g.tran[1] + kDen * b, g.tran[2] + kDen * c};
        if (!is_zero(mat_vec(s, v))) continue;  // w + t not in the image of M: no fixed point
        // M (-T v / n) = v for v with S v = 0 (M T = n I - S).
        IVec3 tv = mat_vec(t, v);
        Flat f = proto;
        for (int i = 0; i < 3; ++i) f.p[i] = Rational(-tv[i], static_cast<std::int64_t>(kDen) * n);
        out.push_back(f);
      }
}

// Points of the line f fixed by some operation that does not fix the whole line: s in [0, 1) with
// M (p + s u) - w a lattice vector (integral, and 0 along the non-periodic directions, where p and w are 0:
// a line along those meets them only at s = 0).
void points_on_line(const Flat& f, const std::vector<Op>& ops, const Periodic& periodic,
                    std::vector<Flat>& out) {
  for (const Op& g : ops) {
    IMat3 m = i_minus(g.rot);
    IVec3 a = mat_vec(m, f.dir);
    if (is_zero(a)) continue;
    RVec3 b;
    for (int i = 0; i < 3; ++i) b[i] = Rational::from24(g.tran[i]) - dot(m[i], f.p);
    int j = a[0] != 0 ? 0 : (a[1] != 0 ? 1 : 2);
    // s a_j - b_j = k integer, s = (b_j + k) / a_j in [0, 1): |a_j| values of k around -b_j
    std::int64_t k0 = -b[j].floor();
    for (std::int64_t k = k0 - std::abs(a[j]) - 1; k <= k0 + std::abs(a[j]) + 1; ++k) {
      Rational s = (b[j] + Rational(k)) / Rational(a[j]);
      if (s < Rational(0) || !(s < Rational(1))) continue;
      bool ok = true;
      for (int i = 0; i < 3 && ok; ++i) {
        const Rational shift = s * Rational(a[i]) - b[i];
        ok = periodic[i] ? shift.is_integer() : shift == Rational(0);
      }
      if (!ok) continue;
      Flat pt;
      for (int i = 0; i < 3; ++i) pt.p[i] = f.p[i] + s * Rational(f.dir[i]);
      out.push_back(pt);
    }
  }
}

// ---- the oriented site-symmetry symbol (ITA 2016 1.4.4.3, 2.1.3.12) ----

// The symmetry directions of the lattice, in sets, in the order of the Hermann-Mauguin symbol.
std::vector<std::vector<IVec3>> symmetry_directions(const Setting& st, const std::vector<Op>& ops) {
  switch (crystal_system_of(st.number)) {
    case CrystalSystem::Triclinic:
      return {};
    case CrystalSystem::Monoclinic:
      for (const Op& o : ops) {
        if (o.rot == kIdentity) continue;
        IMat3 w = o.rot;
        if (o.det() < 0)
          for (auto& r : w)
            for (int& c : r) c = -c;
        if (w == kIdentity) continue;  // -1
        IMat3 s{};
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) s[i][j] = (i == j) + w[i][j];
        for (int j = 0; j < 3; ++j) {
          IVec3 axis{s[0][j], s[1][j], s[2][j]};
          if (!is_zero(axis)) return {{primitive(axis)}};
        }
      }
      return {};
    case CrystalSystem::Orthorhombic:
      return {{{1, 0, 0}}, {{0, 1, 0}}, {{0, 0, 1}}};
    case CrystalSystem::Tetragonal:
      return {{{0, 0, 1}}, {{1, 0, 0}, {0, 1, 0}}, {{1, -1, 0}, {1, 1, 0}}};
    case CrystalSystem::Trigonal:
    case CrystalSystem::Hexagonal:
      if (st.hm[0] == 'R') {
        if (st.choice == "R") return {{{1, 1, 1}}, {{1, -1, 0}, {0, 1, -1}, {-1, 0, 1}}};
        return {{{0, 0, 1}}, {{1, 0, 0}, {0, 1, 0}, {-1, -1, 0}}};
      }
      return {{{0, 0, 1}}, {{1, 0, 0}, {0, 1, 0}, {-1, -1, 0}}, {{1, -1, 0}, {1, 2, 0}, {-2, -1, 0}}};
    case CrystalSystem::Cubic:
      return {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
              {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}},
              {{1, -1, 0}, {1, 1, 0}, {0, 1, -1}, {0, 1, 1}, {-1, 0, 1}, {1, 0, 1}}};
  }
  return {};
}

bool parallel(const IVec3& a, const IVec3& b) {
  return is_zero(cross(a, b));
}

// The symbol of the site group's operations along one direction d: rotations about d, rotoinversions about d,
// a mirror perpendicular to d (-W a 2-fold about d). "" when there are none.
std::string direction_symbol(const std::vector<IMat3>& site, const IVec3& d) {
  int n = 1;
  bool mirror = false, inv3 = false, inv4 = false;
  for (const IMat3& w0 : site) {
    bool proper = Op{w0, {}}.det() > 0;
    IMat3 w = w0;
    if (!proper)
      for (auto& r : w)
        for (int& c : r) c = -c;
    if (w == kIdentity || mat_vec(w, d) != d) continue;  // -W (or W) must be a rotation about d
    int order = Op{w, {}}.rotation_order();
    if (proper)
      n = std::max(n, order);
    else if (order == 2)
      mirror = true;
    else if (order == 3)
      inv3 = true;  // -3
    else if (order == 4)
      inv4 = true;  // -4 (-6 = 3 with a perpendicular mirror)
  }
  if (n > 1 && mirror) return n == 3 ? "-6" : std::to_string(n) + "/m";
  if (inv3) return "-3";
  if (inv4) return "-4";
  if (n > 1) return std::to_string(n);
  return mirror ? "m" : "";
}

std::string site_symbol(const Setting& st, const std::vector<std::vector<IVec3>>& sets,
                        const std::vector<Op>& site) {
  std::vector<IMat3> w;
  bool inversion = false;
  for (const Op& o : site) {
    w.push_back(o.rot);
    IMat3 minus{};
    for (int i = 0; i < 3; ++i) minus[i][i] = -1;
    if (o.rot == minus) inversion = true;
  }
  // One symbol per orbit (under the site group) of the directions of a set that carry an element.
  std::vector<std::vector<std::string>> parts(sets.size());
  int count = 0;
  for (std::size_t k = 0; k < sets.size(); ++k) {
    std::vector<IVec3> seen;
    for (const IVec3& d : sets[k]) {
      std::string sym = direction_symbol(w, d);
      if (sym.empty()) continue;
      bool known = false;
      for (const IVec3& e : seen) known = known || parallel(e, d);
      if (known) continue;
      for (const IMat3& m : w) seen.push_back(mat_vec(m, d));
      parts[k].push_back(sym);
      ++count;
    }
  }
  if (count == 0) return inversion ? "-1" : "1";
  // Two or three different symbols in one set: ITA puts the 2 first in tetragonal groups ("m2m." at x,0,0,
  // "m.2m" at x,x,0 and at x,-x,0) and last in cubic ones ("mm2.." at x,1/2,0, "m.m2" at 0,y,y).
  CrystalSystem system = crystal_system_of(st.number);
  for (auto& p : parts) {
    auto two = [](const std::string& sym) { return sym == "2"; };
    if (system == CrystalSystem::Tetragonal) std::stable_partition(p.begin(), p.end(), two);
    if (system == CrystalSystem::Cubic) std::stable_partition(p.begin(), p.end(), std::not_fn(two));
  }
  // Short symbols as in the point-group symbols: 2/m -> m beside other symbols; m-3m for 4/m -3 2/m.
  bool cubic = system == CrystalSystem::Cubic;
  std::string out;
  for (std::size_t k = 0; k < sets.size(); ++k) {
    if (parts[k].empty()) {
      out += '.';
      continue;
    }
    for (std::string sym : parts[k]) {
      if (count > 1 && sym == "2/m") sym = "m";
      if (cubic && k == 0 && sym == "4/m" && !parts[1].empty()) sym = "m";
      out += sym;
    }
  }
  return out;
}

// ---- derivation ----

// A Wyckoff position as derived from the group, before ITA's letter and representative: its first flat, the
// keys of all flats of its orbit, and the multiplicity.
struct Derived {
  Flat flat;
  std::set<FlatKey> orbit;
  int multiplicity = 0;
};

std::vector<Derived> derive(const std::vector<Op>& ops, const Periodic& periodic) {
  std::vector<Flat> flats{Flat{{}, 3, {}}};
  for (const Op& g : ops) fixed_flats(g, periodic, flats);
  std::vector<Derived> out;
  std::set<FlatKey> done;
  auto add = [&](const Flat& f) {  // true for the first flat of a new orbit
    if (done.count(key_of(f))) return false;
    Derived d;
    d.flat = f;
    for (const Op& g : ops) d.orbit.insert(key_of(image(g, f)));
    done.insert(d.orbit.begin(), d.orbit.end());
    d.multiplicity = static_cast<int>(ops.size() / stabiliser(f, ops, periodic).size());
    out.push_back(std::move(d));
    return true;
  };
  for (const Flat& f : flats) {
    // Points with two rotation axes or an axis and a mirror: one line per orbit suffices, as G maps any such
    // point onto the orbit's first line.
    if (!add(f) || f.dim != 1) continue;
    std::vector<Flat> points;
    points_on_line(f, ops, periodic, points);
    for (const Flat& p : points) add(p);
  }
  std::stable_sort(out.begin(), out.end(), [](const Derived& a, const Derived& b) {
    return std::pair(a.multiplicity, a.flat.dim) < std::pair(b.multiplicity, b.flat.dim);
  });
  return out;
}

int rank_of_columns(const IMat3& w, IVec3& line, IVec3& normal) {
  std::vector<IVec3> cols;
  for (int j = 0; j < 3; ++j) {
    IVec3 c{w[0][j], w[1][j], w[2][j]};
    if (!is_zero(c)) cols.push_back(c);
  }
  if (cols.empty()) return 0;
  line = primitive(cols[0]);
  for (std::size_t i = 1; i < cols.size(); ++i) {
    IVec3 n = cross(cols[0], cols[i]);
    if (is_zero(n)) continue;
    normal = primitive(n);
    for (std::size_t k = i + 1; k < cols.size(); ++k)
      if (dot(n, {cols[k][0], cols[k][1], cols[k][2]}) != Rational(0)) return 3;
    return 2;
  }
  return 1;
}

}  // namespace

std::string coordinate_text(const Op& map) {
  std::string out;
  for (int i = 0; i < 3; ++i) {
    std::string s;
    for (int j = 0; j < 3; ++j) {
      int c = map.rot[i][j];
      if (c == 0) continue;
      if (c < 0)
        s += '-';
      else if (!s.empty())
        s += '+';
      if (c != 1 && c != -1) s += std::to_string(std::abs(c));
      s += "xyz"[j];
    }
    if (map.tran[i] != 0) {
      if (map.tran[i] > 0 && !s.empty()) s += '+';
      s += fraction24(map.tran[i]);
    }
    if (s.empty()) s = "0";
    if (i) out += ',';
    out += s;
  }
  return out;
}

namespace {

// A letter and ITA's (ITE's) representative coordinates, as the tables hold them.
struct Representative {
  char letter;
  Op map;
};

template <class Row>
Representative representative_of(const Row& row) {
  Representative r{row.letter, {}};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r.map.rot[i][j] = row.w[3 * i + j];
    r.map.tran[i] = row.t[i];
  }
  return r;
}

// The positions of the group `ops` (lattice directions `periodic`), one per table letter: the derived orbits
// matched one to one to the table's representatives by their keys. `sets` are the symmetry directions of the
// site symbols, `st` gives their crystal system; `group` names the group in errors.
std::vector<WyckoffPosition> assemble(const std::vector<Op>& ops, const Periodic& periodic, const Setting& st,
                                      const std::vector<std::vector<IVec3>>& sets,
                                      const std::vector<Representative>& table, const std::string& group) {
  std::vector<Derived> derived = derive(ops, periodic);
  std::vector<Op> centring;
  for (const Op& o : ops)
    if (o.rot == kIdentity) centring.push_back(o.wrapped());
  std::sort(centring.begin(), centring.end());
  std::vector<bool> used(derived.size(), false);
  std::vector<WyckoffPosition> out;
  for (const Representative& row : table) {
    const Op& rep = row.map;
    Flat f;
    IVec3 line{}, normal{};
    f.dim = rank_of_columns(rep.rot, line, normal);
    f.dir = f.dim == 1 ? line : (f.dim == 2 ? normal : IVec3{});
    f.p = to_rvec(rep.tran);
    FlatKey key = key_of(f);
    std::size_t k = 0;
    while (k < derived.size() && !derived[k].orbit.count(key)) ++k;
    std::string name = "Wyckoff position " + std::string(1, row.letter) + " of " + group;
    if (k == derived.size() || used[k])
      throw std::logic_error(name + ": the table's representative " + coordinate_text(rep) +
                             " matches no derived position");
    used[k] = true;
    WyckoffPosition wp;
    wp.letter = std::string(1, row.letter);
    wp.multiplicity = derived[k].multiplicity;
    wp.dimension = derived[k].flat.dim;
    wp.site_ops = stabiliser(f, ops, periodic);
    wp.site_symmetry = site_symbol(st, sets, wp.site_ops);  // oriented: for this representative
    // The points: images of the representative under G, one per class modulo the lattice and the centring,
    // then each class's centring translates. (Along a non-periodic direction every constant is 0, so
    // wrapping changes only the lattice directions.)
    std::vector<Op> reps;
    std::set<Op> seen;
    auto class_key = [&](const Op& m) {
      Op best = m.wrapped();
      for (const Op& c : centring) best = std::min(best, (c * m).wrapped());
      return best;
    };
    reps.push_back(rep.wrapped());
    seen.insert(class_key(rep));
    for (const Op& g : ops) {
      Op m = (g * rep).wrapped();
      if (seen.insert(class_key(m)).second) reps.push_back(m);
    }
    for (const Op& c : centring)
      for (const Op& m : reps) wp.coordinates.push_back((c * m).wrapped());
    if (static_cast<int>(wp.coordinates.size()) != wp.multiplicity)
      throw std::logic_error(name + ": " + std::to_string(wp.coordinates.size()) + " points, multiplicity " +
                             std::to_string(wp.multiplicity));
    out.push_back(std::move(wp));
  }
  for (std::size_t k = 0; k < derived.size(); ++k)
    if (!used[k])
      throw std::logic_error(group + ": the derived position " + format_rvec(derived[k].flat.p) + " (" +
                             std::to_string(derived[k].flat.dim) + " parameters)" +
                             " has no letter in the table");
  return out;
}

}  // namespace

std::vector<WyckoffPosition> wyckoff_positions(int hall_number, const std::vector<Op>& ops) {
  std::vector<Representative> table;
  const TableRow* row = std::lower_bound(std::begin(kTable), std::end(kTable), hall_number,
                                         [](const TableRow& r, int h) { return r.hall < h; });
  for (; row != std::end(kTable) && row->hall == hall_number; ++row) table.push_back(representative_of(*row));
  const Setting& st = all_settings().at(hall_number - 1);
  return assemble(ops, kSpace, st, symmetry_directions(st, ops), table,
                  "Hall " + std::to_string(hall_number));
}

std::vector<WyckoffPosition> wyckoff_positions(const SubperiodicGroup& g) {
  const bool frieze = g.kind == SubperiodicKind::Frieze;
  const char kind = g.kind == SubperiodicKind::Layer ? 'L' : (g.kind == SubperiodicKind::Rod ? 'R' : 'F');
  std::vector<Representative> table;
  for (const SubperiodicRow& row : kSubperiodicTable)
    if (row.kind == kind && row.number == g.number) table.push_back(representative_of(row));
  // A frieze group's operations fix z (x,y,z with z fixed), so in space every fixed flat contains the z
  // direction: the table's points in z = 0 are matched as lines along z and put back into z = 0 below.
  if (frieze)
    for (Representative& r : table) r.map.rot[2][2] = 1;
  std::vector<Op> ops;
  for (const Operation& o : g.operations) ops.push_back(o.op);
  // The site symbols are oriented as for the space-group type of the same crystal system. A monoclinic
  // layer or rod group's symbol is the single one of its unique axis, as in ITE's tables (p 2/m 1 1: 2/m, 2,
  // m; p 1 1 2/m: the same), the axis fixed by the 2-fold rotation or normal to the mirror. A frieze's symbol
  // has the rotation point (z) first, then x and y (p 2 m g: 2.., .m.).
  Setting st;
  st.number = g.space_group_number;
  st.hm = g.hm;
  auto sets = symmetry_directions(st, ops);
  if (crystal_system_of(st.number) == CrystalSystem::Monoclinic)
    for (const Op& o : ops) {
      IMat3 r = o.rot;  // the 2-fold rotation, or the mirror times -1
      if (o.det() < 0)
        for (auto& row : r)
          for (int& v : row) v = -v;
      if (r == kIdentity) continue;
      for (int k = 0; k < 3; ++k)
        if (r[k][k] == 1) sets = {{{k == 0, k == 1, k == 2}}};
    }
  if (frieze) sets = {{{0, 0, 1}}, {{1, 0, 0}}, {{0, 1, 0}}};
  auto out = assemble(ops, g.periodic, st, sets, table,
                      std::string(to_string(g.kind)) + " " + std::to_string(g.number));
  if (frieze)
    for (WyckoffPosition& wp : out) {
      wp.dimension -= 1;
      for (Op& m : wp.coordinates) m.rot[2][2] = 0;
    }
  return out;
}

std::vector<WyckoffPosition> wyckoff_positions(const SpaceGroup& g) {
  std::vector<Op> ops;
  for (const Operation& o : g.operations) ops.push_back(o.op);
  return wyckoff_positions(g.setting.hall_number, ops);
}

const WyckoffPosition& wyckoff_position_of(const std::vector<WyckoffPosition>& positions,
                                           const std::vector<Op>& ops, const std::array<double, 3>& fract,
                                           double tol) {
  auto near_integer = [tol](double v) { return std::abs(v - std::round(v)) <= tol; };
  for (const WyckoffPosition& wp : positions) {
    const Op& rep = wp.coordinates.front();
    for (const Op& g : ops) {
      std::array<double, 3> y{};
      for (int i = 0; i < 3; ++i)
        y[i] = g.rot[i][0] * fract[0] + g.rot[i][1] * fract[1] + g.rot[i][2] * fract[2] +
               g.tran[i] / double(kDen);
      // The parameters from the rows in which one parameter stands alone (every ITA representative has one).
      std::array<double, 3> u{};
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) {
          const auto& r = rep.rot[i];
          if (std::abs(r[j]) == 1 && r[(j + 1) % 3] == 0 && r[(j + 2) % 3] == 0) {
            u[j] = (y[i] - rep.tran[i] / double(kDen)) * r[j];
            break;
          }
        }
      bool on = true;
      for (int i = 0; i < 3 && on; ++i) {
        double v =
            rep.rot[i][0] * u[0] + rep.rot[i][1] * u[1] + rep.rot[i][2] * u[2] + rep.tran[i] / double(kDen);
        on = near_integer(v - y[i]);
      }
      if (on) return wp;
    }
  }
  return positions.back();
}

}  // namespace sgv
