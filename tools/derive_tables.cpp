// sgv_derive_tables: derives the committed tables of src/symmetry/ from the International Tables' data as
// spglib (settings, operations) and gemmi (change of basis per setting) hold it.
//
//   sgv_derive_tables settings_table.inc generator_table.inc plane_group_table.inc
//   sgv_derive_tables --subperiodic tests/data/subperiodic subperiodic_table.inc
//
// 1. settings_table.inc: the 530 settings (spg_get_spacegroup_type(hall)) and, per setting, the change of
//    basis from the type's reference setting (gemmi's basisop, verified against spglib's operations).
// 2. generator_table.inc: per space-group type (in its reference setting: unique axis b, cell choice 1,
//    origin choice 2, hexagonal axes) the characteristic vectors a, b, c (seed appendix A.3) chosen so that
//    the generator rule of the point group's geometric symbol generates exactly the point group, the
//    invariant point the characteristic planes pass through and, per generator, its translator T_t.
// 3. plane_group_table.inc: the same for the 17 plane groups, from the space group (in a setting whose
//    operations all keep z) whose operations are the plane group's.
// 4. subperiodic_table.inc (--subperiodic): the same for the 80 layer, 75 rod and 7 frieze groups, from an
//    independent table of their operations (derive_subperiodic below).
// Canonical choices (documented in docs/geometric-symbols.md): candidates are ordered by index size; the
// first valid triple wins; the invariant point minimises the translators (fewest non-zero components, then
// smallest), ties broken by the simplest point.
#include <spglib.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <gemmi/symmetry.hpp>
#include <map>
#include <numeric>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

constexpr int D = 24;
using IM = std::array<std::array<int, 3>, 3>;
using IV = std::array<int, 3>;
using M3 = std::array<std::array<double, 3>, 3>;
using V3 = std::array<double, 3>;

struct XOp {
  IM r;
  IV t;  // 1/24, wrapped to [0,24)
  bool operator<(const XOp& o) const { return std::tie(r, t) < std::tie(o.r, o.t); }
  bool operator==(const XOp& o) const { return r == o.r && t == o.t; }
};

int mod24(int n) {
  return ((n % D) + D) % D;
}

XOp mul(const XOp& a, const XOp& b) {  // a(b(x))
  XOp c{};
  for (int i = 0; i < 3; ++i) {
    int s = a.t[i];
    for (int j = 0; j < 3; ++j) {
      int v = 0;
      for (int k = 0; k < 3; ++k) v += a.r[i][k] * b.r[k][j];
      c.r[i][j] = v;
      s += a.r[i][j] * b.t[j];
    }
    c.t[i] = mod24(s);
  }
  return c;
}

IM imul(const IM& a, const IM& b) {
  IM c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[i][j] += a[i][k] * b[k][j];
  return c;
}

const IM kI{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};

struct SpgSetting {
  SpglibSpacegroupType type;
  std::vector<XOp> ops;  // sorted, unique, conventional cell incl. centring
};

std::vector<XOp> spglib_ops(int hall) {
  static int rot[192][3][3];
  static double tr[192][3];
  int n = spg_get_symmetry_from_database(rot, tr, hall);
  std::set<XOp> s;
  for (int i = 0; i < n; ++i) {
    XOp o{};
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) o.r[a][b] = rot[i][a][b];
      o.t[a] = mod24(static_cast<int>(std::lround(tr[i][a] * D)));
    }
    s.insert(o);
  }
  return {s.begin(), s.end()};
}

std::vector<XOp> gemmi_ops(const char* hall) {
  gemmi::GroupOps g = gemmi::symops_from_hall(hall);
  std::set<XOp> s;
  for (const gemmi::Op& op : g.all_ops_sorted()) {
    XOp o{};
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) o.r[a][b] = op.rot[a][b] / gemmi::Op::DEN;
      o.t[a] = mod24(op.tran[a]);
    }
    s.insert(o);
  }
  return {s.begin(), s.end()};
}

// ---- rational-free 4x4 conjugation in doubles (entries are multiples of 1/24) ----
using M4 = std::array<std::array<double, 4>, 4>;
M4 m4(const IM& r, const IV& t, double rs = 1) {
  M4 m{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m[i][j] = r[i][j] * rs;
    m[i][3] = t[i] / double(D);
  }
  m[3][3] = 1;
  return m;
}
M4 m4mul(const M4& a, const M4& b) {
  M4 c{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) c[i][j] += a[i][k] * b[k][j];
  return c;
}
M4 m4inv(const M4& m) {  // affine inverse
  M3 a{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) a[i][j] = m[i][j];
  double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
               a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
               a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  M3 inv{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      int i1 = (j + 1) % 3, i2 = (j + 2) % 3, j1 = (i + 1) % 3, j2 = (i + 2) % 3;
      inv[i][j] = (a[i1][j1] * a[i2][j2] - a[i1][j2] * a[i2][j1]) / det;
    }
  M4 r{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r[i][j] = inv[i][j];
    r[i][3] = -(inv[i][0] * m[0][3] + inv[i][1] * m[1][3] + inv[i][2] * m[2][3]);
  }
  r[3][3] = 1;
  return r;
}
bool to_xop(const M4& m, XOp& o) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      double v = std::round(m[i][j]);
      if (std::abs(v - m[i][j]) > 1e-6) return false;
      o.r[i][j] = static_cast<int>(v);
    }
    double t = m[i][3] * D;
    double v = std::round(t);
    if (std::abs(v - t) > 1e-6) return false;
    o.t[i] = mod24(static_cast<int>(v));
  }
  return true;
}

// Transforms a set of ops with x_set = Q x_ref + q: g_set = (Q,q) g (Q,q)^-1, wrapped, deduplicated.
bool transform_ops(const std::vector<XOp>& ref, const M4& cob, std::vector<XOp>& out) {
  M4 inv = m4inv(cob);
  std::set<XOp> s;
  for (const XOp& g : ref) {
    XOp o{};
    if (!to_xop(m4mul(cob, m4mul(m4(g.r, g.t), inv)), o)) return false;
    s.insert(o);
  }
  out.assign(s.begin(), s.end());
  return true;
}

// ---- point groups: HM (spglib spelling) -> geometric symbol (reference/geometric-symbols.md) ----
struct PgInfo {
  const char* hm;
  const char* geo;
};
const PgInfo kPg[] = {
    {"1", "1~"},    {"-1", "(22)~"}, {"2", "2~"},     {"m", "1"},      {"2/m", "2~2"},  {"222", "2~2~"},
    {"mm2", "2"},   {"mmm", "22"},   {"4", "4~"},     {"-4", "(42)~"}, {"4/m", "4~2"},  {"422", "4~2~"},
    {"4mm", "4"},   {"-42m", "42~"}, {"4/mmm", "42"}, {"3", "3~"},     {"-3", "(62)~"}, {"32", "3~2~"},
    {"3m", "3"},    {"-3m", "62~"},  {"6", "6~"},     {"-6", "3~2"},   {"6/m", "6~2"},  {"622", "6~2~"},
    {"6mm", "6"},   {"-6m2", "32"},  {"6/mmm", "62"}, {"23", "3~3~"},  {"m-3", "43~"},  {"432", "4~3~"},
    {"-43m", "33"}, {"m-3m", "43"},
};

std::string geo_of(const std::string& hm) {
  for (const PgInfo& p : kPg)
    if (hm == p.hm) return p.geo;
  throw std::runtime_error("unknown point group " + hm);
}

// The generator rule: each generator is a word over {a,b,c} (seed Table 2).
struct Rule {
  int p = 1, q = 2;  // q = 2 when the symbol has one digit (c is then only kept perpendicular)
  std::vector<std::string> gens;
};
Rule rule_of(const std::string& geo) {
  Rule r;
  if (geo.front() == '(') {  // (pq)~
    r.p = geo[1] - '0';
    r.q = geo[2] - '0';
    r.gens = {"abc"};
    return r;
  }
  r.p = geo[0] - '0';
  bool pbar = geo.size() > 1 && geo[1] == '~';
  std::size_t i = pbar ? 2 : 1;
  if (i >= geo.size()) {  // one digit
    if (r.p == 1)
      r.gens = pbar ? std::vector<std::string>{} : std::vector<std::string>{"a"};
    else
      r.gens = pbar ? std::vector<std::string>{"ab"} : std::vector<std::string>{"a", "b"};
    return r;
  }
  r.q = geo[i] - '0';
  bool qbar = i + 1 < geo.size() && geo[i + 1] == '~';
  if (!pbar && !qbar)
    r.gens = {"a", "b", "c"};
  else if (pbar && !qbar)
    r.gens = {"ab", "c"};
  else if (!pbar && qbar)
    r.gens = {"a", "bc"};
  else
    r.gens = {"ab", "bc"};
  return r;
}

// ---- metrics ----
M3 basis_of(double a, double b, double c, double al, double be, double ga) {
  const double d = M_PI / 180;
  double ca = std::cos(al * d), cb = std::cos(be * d), cg = std::cos(ga * d), sg = std::sin(ga * d);
  double cx = c * cb, cy = c * (ca - cb * cg) / sg;
  double cz = std::sqrt(c * c - cx * cx - cy * cy);
  return {{{a, b * cg, cx}, {0, b * sg, cy}, {0, 0, cz}}};
}
M3 inv3(const M3& a) {
  M4 m{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[i][j] = a[i][j];
  m[3][3] = 1;
  M4 r = m4inv(m);
  M3 o{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) o[i][j] = r[i][j];
  return o;
}
V3 mv(const M3& m, const V3& v) {
  return {m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2], m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
          m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2]};
}
V3 unit(V3 v) {
  double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return {v[0] / n, v[1] / n, v[2] / n};
}
double dot(const V3& a, const V3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// A generic cell for the reference setting of each crystal system (only the search uses it; the result is
// metric-independent within the system and the tests re-check it with sgv's own display cells).
M3 generic_basis(int number) {
  if (number <= 2) return basis_of(1, 1.13, 1.29, 77, 83, 71);
  if (number <= 15) return basis_of(1, 1.17, 1.31, 90, 103, 90);
  if (number <= 74) return basis_of(1, 1.19, 1.37, 90, 90, 90);
  if (number <= 142) return basis_of(1, 1, 1.41, 90, 90, 90);
  if (number <= 194) return basis_of(1, 1, 1.6, 90, 90, 120);
  return basis_of(1, 1, 1, 90, 90, 90);
}

struct Cand {
  char kind;  // 'h': normal of the lattice plane (hkl); 'u': lattice direction [uvw]; 'x': a x b
  IV v;
  V3 cart;
};

std::vector<Cand> candidates(const M3& B, bool planar) {
  M3 Binv = inv3(B);
  std::vector<Cand> out;
  for (char kind : {'h', 'u'})
    for (int i = -2; i <= 2; ++i)
      for (int j = -2; j <= 2; ++j)
        for (int k = -2; k <= 2; ++k) {
          if (!i && !j && !k) continue;
          if (std::gcd(std::gcd(std::abs(i), std::abs(j)), std::abs(k)) != 1) continue;
          if (planar && k != 0) continue;
          V3 c{};
          if (kind == 'h')
            c = {Binv[0][0] * i + Binv[1][0] * j + Binv[2][0] * k,
                 Binv[0][1] * i + Binv[1][1] * j + Binv[2][1] * k,
                 Binv[0][2] * i + Binv[1][2] * j + Binv[2][2] * k};  // B^-T h
          else
            c = mv(B, {double(i), double(j), double(k)});
          out.push_back({kind, {i, j, k}, unit(c)});
        }
  auto weight = [](const Cand& c) {
    int s = 0, neg = 0;
    for (int x : c.v) s += std::abs(x), neg += x < 0;
    return std::tuple(s, c.kind, neg, -c.v[0], -c.v[1], -c.v[2]);
  };
  std::stable_sort(out.begin(), out.end(),
                   [&](const Cand& a, const Cand& b) { return weight(a) < weight(b); });
  std::vector<Cand> uniq;  // drop directions already present (e.g. (100) = [100] in cubic)
  for (const Cand& c : out) {
    bool dup = false;
    for (const Cand& u : uniq) dup = dup || dot(u.cart, c.cart) > 1 - 1e-9;
    if (!dup) uniq.push_back(c);
  }
  return uniq;
}

M3 reflection(const V3& n) {
  M3 m{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[i][j] = (i == j) - 2 * n[i] * n[j];
  return m;
}
M3 m3mul(const M3& a, const M3& b) {
  M3 c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[i][j] += a[i][k] * b[k][j];
  return c;
}

// Linear part (fractional) of a word like "ab": reflect in a, then in b (seed eq. A.5).
bool word_matrix(const std::string& w, const std::array<V3, 3>& abc, const M3& B, const M3& Binv, IM& out) {
  M3 m{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  for (char ch : w) m = m3mul(reflection(abc[ch - 'a']), m);
  M3 f = m3mul(Binv, m3mul(m, B));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double v = std::round(f[i][j]);
      if (std::abs(v - f[i][j]) > 1e-6) return false;
      out[i][j] = static_cast<int>(v);
    }
  return true;
}

std::size_t closure_size(const std::vector<IM>& gens) {
  std::set<IM> s{kI};
  std::vector<IM> todo{kI};
  while (!todo.empty()) {
    IM x = todo.back();
    todo.pop_back();
    for (const IM& g : gens) {
      IM y = imul(g, x);
      if (s.insert(y).second) todo.push_back(y);
      if (s.size() > 48) return 0;
    }
  }
  return s.size();
}

struct Derived {
  std::string geo;
  Rule rule;
  std::array<Cand, 3> vec;
  std::vector<IM> gen_rot;
};

// Finds the characteristic vectors of the point group `pg` (set of integer matrices) in basis B.
Derived derive_vectors(const std::string& geo, const std::set<IM>& pg, const M3& B, bool planar) {
  Derived d;
  d.geo = geo;
  d.rule = rule_of(geo);
  M3 Binv = inv3(B);
  std::vector<Cand> cs = candidates(B, planar);
  std::vector<Cand> cc = cs;  // candidates for c
  if (planar)
    cc = {{'h', {0, 0, 1}, unit({Binv[2][0], Binv[2][1], Binv[2][2]})}};  // 2D: c is the normal (001)
  else
    cc.push_back({'x', {0, 0, 0}, {}});  // c = a x b (needed only for triclinic -1)
  const double ab = std::cos(M_PI / d.rule.p), bc = std::cos(M_PI / d.rule.q);
  auto near = [](double x, double y) { return std::abs(x - y) < 1e-9; };
  for (const Cand& a : cs) {
    for (const Cand& b : cs) {
      if (!near(dot(a.cart, b.cart), ab)) continue;
      if (d.rule.p == 1 && !(b.kind == a.kind && b.v == IV{-a.v[0], -a.v[1], -a.v[2]})) continue;
      for (Cand c : cc) {
        if (c.kind == 'x') {
          if (d.rule.p == 1) continue;
          c.cart = unit(cross(a.cart, b.cart));
        }
        if (!near(dot(a.cart, c.cart), 0)) continue;
        if (!(d.rule.p == 1 || near(dot(b.cart, c.cart), bc))) continue;
        std::array<V3, 3> abc{a.cart, b.cart, c.cart};
        std::vector<IM> gr;
        bool ok = true;
        for (const std::string& w : d.rule.gens) {
          IM m{};
          ok = ok && word_matrix(w, abc, B, Binv, m) && pg.count(m);
          gr.push_back(m);
        }
        if (!ok) continue;
        if (closure_size(gr) != pg.size()) continue;
        d.vec = {a, b, c};
        d.gen_rot = gr;
        return d;
      }
    }
  }
  throw std::runtime_error("no characteristic vectors for " + geo);
}

// Translator cost: fewest non-zero components, then smallest |t|.
int tcost(const IV& t) {
  int nz = 0, s = 0;
  for (int x : t) nz += x != 0, s += std::abs(x);
  return 1000 * nz + s;
}
IV centre(IV t) {  // components into (-12, 12]
  for (int& x : t) {
    x = mod24(x);
    if (x > 12) x -= D;
  }
  return t;
}
// The canonical translator t = w - (I - W) o, minimised over the centring vectors.
IV best_translator(const IM& W, const IV& w, const IV& o, const std::vector<IV>& cen) {
  IV best{};
  int bc = 1 << 30;
  for (const IV& c : cen) {
    IV t{};
    for (int i = 0; i < 3; ++i) {
      int wo = 0;
      for (int j = 0; j < 3; ++j) wo += W[i][j] * o[j];
      t[i] = w[i] + c[i] - (o[i] - wo);
    }
    t = centre(t);
    int k = tcost(t);
    if (k < bc || (k == bc && t > best)) bc = k, best = t;
  }
  return best;
}

struct TypeRow {
  int number = 0, ref_hall = 0;
  Derived d;
  IV o{};
  std::vector<IV> trans;
};

// `fixed`: coordinates of the invariant point held at 0 (the non-periodic directions of a subperiodic group,
// where a translator component is exact and must stay 0).
TypeRow derive_type(int number, int ref_hall, const std::string& geo, const std::vector<XOp>& ops,
                    const M3& B, bool planar, std::array<bool, 3> fixed = {}) {
  TypeRow row;
  row.number = number;
  row.ref_hall = ref_hall;
  std::set<IM> pg;
  std::vector<IV> cen;
  for (const XOp& o : ops) {
    pg.insert(o.r);
    if (o.r == kI) cen.push_back(o.t);
  }
  row.d = derive_vectors(geo, pg, B, planar);
  // the translation of the operation with each generator's linear part
  std::vector<IV> w;
  for (const IM& W : row.d.gen_rot)
    for (const XOp& o : ops)
      if (o.r == W) {
        w.push_back(o.t);
        break;
      }
  // invariant point: on the 1/24 grid, minimising the translators, then the point itself
  int best = 1 << 30;
  const int xmax = fixed[0] ? 1 : D, ymax = fixed[1] ? 1 : D, zmax = planar || fixed[2] ? 1 : D;
  for (int x = 0; x < xmax; ++x)
    for (int y = 0; y < ymax; ++y)
      for (int z = 0; z < zmax; ++z) {
        IV o{x, y, z};
        int cost = 0;
        std::vector<IV> ts;
        for (std::size_t g = 0; g < w.size(); ++g) {
          ts.push_back(best_translator(row.d.gen_rot[g], w[g], o, cen));
          cost += tcost(ts.back());
        }
        int ocost = tcost(centre(o));
        cost = cost * 100000 + ocost;
        if (cost < best) best = cost, row.o = o, row.trans = ts;
      }
  // self-check: the generators and the lattice (with centring) close to exactly `ops`
  std::set<XOp> g;
  std::vector<XOp> gens;
  for (const IV& c : cen) gens.push_back({kI, c});
  for (std::size_t i = 0; i < w.size(); ++i) {
    const IM& W = row.d.gen_rot[i];
    IV t{};
    for (int r = 0; r < 3; ++r) {
      int wo = 0;
      for (int j = 0; j < 3; ++j) wo += W[r][j] * row.o[j];
      t[r] = mod24(row.trans[i][r] + row.o[r] - wo);
    }
    gens.push_back({W, t});
  }
  std::vector<XOp> todo{{kI, {0, 0, 0}}};
  g.insert(todo[0]);
  while (!todo.empty()) {
    XOp x = todo.back();
    todo.pop_back();
    for (const XOp& y : gens) {
      XOp z = mul(y, x);
      if (g.insert(z).second) todo.push_back(z);
    }
  }
  if (std::vector<XOp>(g.begin(), g.end()) != ops)
    throw std::runtime_error("generators do not reproduce type " + std::to_string(number));
  return row;
}

std::string quote(const char* s) {  // a C string literal (Hall symbols contain '"')
  std::string r = "\"";
  for (const char* c = s; *c; ++c) r += *c == '"' ? std::string("\\\"") : std::string(1, *c);
  return r + "\"";
}

void write_vec(FILE* f, const Cand& c) {
  std::fprintf(f, "{'%c', %d, %d, %d}", c.kind, c.v[0], c.v[1], c.v[2]);
}

// {number, ref_hall, "geo", {vectors}, {point}, {translators}}: the fields of a TypeRow
void write_type(FILE* f, const TypeRow& r) {
  std::fprintf(f, "{%d, %d, \"%s\", {", r.number, r.ref_hall, r.d.geo.c_str());
  for (int i = 0; i < 3; ++i) {
    if (i) std::fprintf(f, ", ");
    write_vec(f, r.d.vec[i]);
  }
  std::fprintf(f, "}, {%d, %d, %d}, {", r.o[0], r.o[1], r.o[2]);
  for (std::size_t i = 0; i < 3; ++i) {
    IV t = i < r.trans.size() ? r.trans[i] : IV{0, 0, 0};
    std::fprintf(f, "%s{%d, %d, %d}", i ? ", " : "", t[0], t[1], t[2]);
  }
  std::fprintf(f, "}}");
}

void write_row(FILE* f, const TypeRow& r, const char* label) {
  std::fprintf(f, "    ");
  write_type(f, r);
  std::fprintf(f, ",  // %s\n", label);
}

// ---- subperiodic groups (ITE): the 80 layer, 75 rod and 7 frieze groups ----
// Their operations come from an independent table (tests/data/subperiodic/crystalline/, Bilbao's general
// positions as Crystalline.jl holds them), their symbols from its symbols.csv. Per group: the most generic
// display cell of its lattice system in which every operation is an isometry, the space-group type spglib
// identifies for the operations with the lattice completed, and the characteristic vectors, invariant point
// and translators as for the space groups, the invariant point held at 0 along the non-periodic directions.
struct SubKind {
  const char* name;
  char key;                      // 'L', 'R', 'F' in the table
  std::array<bool, 3> periodic;  // layer a, b; rod c; frieze a (z is the frieze's fixed plane)
  int count;
  bool planar;
  std::vector<std::array<double, 6>> cells;  // oblique, rectangular, square, hexagonal: first that fits
};

std::string read_text(const std::string& path) {
  FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw std::runtime_error("cannot read " + path);
  std::string s;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) s.append(buf, n);
  std::fclose(f);
  return s;
}

// "𝑝4₂/mmc" (mathematical italic lattice letter, subscript digits) -> "p 4_2/m m c": one blank between the
// symbol's positions, a screw's subscript as _n.
std::string ite_symbol(std::string u) {
  const std::pair<const char*, const char*> letters[] = {
      {"\xF0\x9D\x91\x9D", "p"}, {"\xF0\x9D\x91\x90", "c"}, {"\xF0\x9D\x93\x85", "p"}};
  for (const auto& [from, to] : letters)
    for (std::size_t i; (i = u.find(from)) != std::string::npos;) u.replace(i, std::strlen(from), to);
  for (char d = '0'; d <= '9'; ++d) {
    const std::string sub = std::string("\xE2\x82") + char(0x80 + (d - '0'));
    for (std::size_t i; (i = u.find(sub)) != std::string::npos;)
      u.replace(i, sub.size(), std::string("_") + d);
  }
  std::string out(1, u[0]);
  for (std::size_t i = 1; i < u.size();) {
    std::string tok;
    if (u[i] == '-' || std::isdigit(static_cast<unsigned char>(u[i]))) {
      if (u[i] == '-') tok += u[i++];
      tok += u[i++];
      if (i + 1 < u.size() && u[i] == '_') tok += u.substr(i, 2), i += 2;
      if (i + 1 < u.size() && u[i] == '/') tok += u.substr(i, 2), i += 2;
    } else {
      tok = u[i++];
    }
    out += " " + tok;
  }
  return out;
}

void derive_subperiodic(const std::string& dir, const char* out_path) {
  const std::vector<SubKind> kinds = {
      {"layer",
       'L',
       {true, true, false},
       80,
       false,
       {{5.0, 5.8, 4, 90, 90, 76}, {4.6, 5.4, 4, 90, 90, 90}, {5, 5, 4, 90, 90, 90}, {5, 5, 4, 90, 90, 120}}},
      {"rod",
       'R',
       {false, false, true},
       75,
       false,
       {{5.0, 5.8, 4.2, 90, 90, 76},
        {4.6, 5.4, 4.2, 90, 90, 90},
        {5, 5, 4.2, 90, 90, 90},
        {5, 5, 4.2, 90, 90, 120}}},
      {"frieze", 'F', {true, false, false}, 7, true, {{5.0, 4.0, 1, 90, 90, 90}}}};
  // symbols.csv: kind,number,symbol,space_group_type
  std::map<std::pair<std::string, int>, std::string> symbols;
  {
    const std::string text = read_text(dir + "/crystalline/symbols.csv");
    std::size_t pos = 0;
    while (pos < text.size()) {
      std::size_t end = text.find('\n', pos);
      if (end == std::string::npos) end = text.size();
      const std::string line = text.substr(pos, end - pos);
      pos = end + 1;
      if (line.empty() || line[0] == '#') continue;
      const std::size_t c1 = line.find(','), c2 = line.find(',', c1 + 1), c3 = line.find(',', c2 + 1);
      symbols[{line.substr(0, c1), std::stoi(line.substr(c1 + 1, c2 - c1 - 1))}] =
          line.substr(c2 + 1, c3 - c2 - 1);
    }
  }
  FILE* f = std::fopen(out_path, "w");
  if (!f) throw std::runtime_error(std::string("cannot write ") + out_path);
  std::fprintf(
      f,
      "// Generated by tools/derive_tables.cpp (--subperiodic) from the operations of\n"
      "// tests/data/subperiodic/crystalline/ and spglib %d.%d.%d; do not edit. Per subperiodic group (ITE,\n"
      "// standard setting): kind ('L' layer, 'R' rod, 'F' frieze), number, ITE short symbol, display cell\n"
      "// (a, b, c, alpha, beta, gamma), and as in generator_table.inc the space-group type and Hall number\n"
      "// spglib identifies for the operations with the lattice completed, the point-group geometric "
      "symbol,\n"
      "// characteristic vectors, invariant point (0 along the non-periodic directions) and translators.\n",
      spg_get_major_version(), spg_get_minor_version(), spg_get_micro_version());
  for (const SubKind& k : kinds)
    for (int n = 1; n <= k.count; ++n) {
      const std::string where = std::string(k.name) + " group " + std::to_string(n);
      const std::string text = read_text(dir + "/crystalline/" + k.name + "/" + std::to_string(n) + ".csv");
      std::set<XOp> set;
      std::size_t pos = 0;
      while (pos < text.size()) {
        std::size_t end = text.find('\n', pos);
        if (end == std::string::npos) end = text.size();
        std::string line = text.substr(pos, end - pos);
        pos = end + 1;
        while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();
        if (line.empty()) continue;
        if (k.planar) line += ",z";  // the frieze's plane embedded as x,y,z with z fixed
        const gemmi::Op g = gemmi::parse_triplet(line);
        XOp o{};
        for (int a = 0; a < 3; ++a) {
          for (int b = 0; b < 3; ++b) o.r[a][b] = g.rot[a][b] / gemmi::Op::DEN;
          if (!k.periodic[a] && g.tran[a] != 0)
            throw std::runtime_error(where + ": translation along a non-periodic direction in " + line);
          o.t[a] = mod24(g.tran[a]);
        }
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b)
            if (k.periodic[a] != k.periodic[b] && o.r[a][b] != 0)
              throw std::runtime_error(where + ": " + line + " mixes periodic and non-periodic directions");
        set.insert(o);
      }
      const std::vector<XOp> ops(set.begin(), set.end());
      // the first display cell in which every W is an isometry (W^T G W = G)
      M3 B{};
      std::array<double, 6> cell{};
      bool fits = false;
      for (const auto& c : k.cells) {
        B = basis_of(c[0], c[1], c[2], c[3], c[4], c[5]);
        fits = true;
        for (const XOp& o : ops)
          for (int i = 0; i < 3 && fits; ++i)
            for (int j = 0; j < 3 && fits; ++j) {
              double wg = 0, g = 0;  // (B W)_i . (B W)_j against B_i . B_j
              for (int r = 0; r < 3; ++r) {
                double bwi = 0, bwj = 0;
                for (int m = 0; m < 3; ++m) bwi += B[r][m] * o.r[m][i], bwj += B[r][m] * o.r[m][j];
                wg += bwi * bwj;
                g += B[r][i] * B[r][j];
              }
              fits = std::abs(wg - g) < 1e-9;
            }
        if (fits) {
          cell = c;
          break;
        }
      }
      if (!fits) throw std::runtime_error(where + ": no display cell fits its operations");
      std::vector<std::array<std::array<int, 3>, 3>> rot(ops.size());
      std::vector<std::array<double, 3>> tr(ops.size());
      for (std::size_t i = 0; i < ops.size(); ++i)
        for (int a = 0; a < 3; ++a) {
          rot[i][a] = ops[i].r[a];
          tr[i][a] = ops[i].t[a] / double(D);
        }
      double lattice[3][3];
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) lattice[a][b] = B[a][b];
      const SpglibSpacegroupType t = spg_get_spacegroup_type_from_symmetry(
          reinterpret_cast<int(*)[3][3]>(rot.data()), reinterpret_cast<double(*)[3]>(tr.data()),
          static_cast<int>(ops.size()), lattice, 1e-5);
      if (t.number == 0) throw std::runtime_error(where + ": spglib identifies no space group");
      std::array<bool, 3> fixed{};
      for (int a = 0; a < 3; ++a) fixed[a] = !k.periodic[a];
      const TypeRow row =
          derive_type(t.number, t.hall_number, geo_of(t.pointgroup_international), ops, B, k.planar, fixed);
      std::string sym = symbols.at({k.name, n});
      if (k.key == 'R' && n == 7) sym += "1";  // the source's "p2/c1": ITE's p 2/c 1 1
      const std::string hm = ite_symbol(sym);
      std::fprintf(f, "    {'%c', %d, \"%s\", {%g, %g, %g, %g, %g, %g}, ", k.key, n, hm.c_str(), cell[0],
                   cell[1], cell[2], cell[3], cell[4], cell[5]);
      write_type(f, row);
      std::fprintf(f, "},  // %s\n", where.c_str());
    }
  std::fclose(f);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::string(argv[1]) == "--subperiodic") {
    try {
      derive_subperiodic(argv[2], argv[3]);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "sgv_derive_tables: %s\n", e.what());
      return 1;
    }
    return 0;
  }
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s settings_table.inc generator_table.inc plane_group_table.inc\n", argv[0]);
    return 2;
  }
  try {
    std::vector<SpgSetting> settings(531);
    for (int h = 1; h <= 530; ++h) settings[h] = {spg_get_spacegroup_type(h), spglib_ops(h)};

    // gemmi's reference setting (basisop x,y,z) per type, and per Hall number its change of basis.
    std::map<int, int> ref_hall;
    std::vector<std::string> cob_text(531);
    std::vector<M4> cob(531);
    for (int h = 1; h <= 530; ++h) {
      int n = settings[h].type.number;
      bool found = false;
      for (const gemmi::SpaceGroup& sg : gemmi::spacegroup_tables::main) {
        if (sg.number != n || gemmi_ops(sg.hall) != settings[h].ops) continue;
        if (sg.basisop_idx == 0) ref_hall[n] = h;
        cob_text[h] = sg.basisop_str();
        found = true;
        break;
      }
      if (!found) throw std::runtime_error("no gemmi entry for Hall number " + std::to_string(h));
    }
    // gemmi's basisop maps setting -> reference or the reverse; keep the direction that reproduces spglib,
    // written as x_set = Q x_ref + q (Q integer for all 530, also for rhombohedral axes).
    std::vector<std::string> cob_out(531);
    for (int h = 1; h <= 530; ++h) {
      int n = settings[h].type.number;
      gemmi::Op b = gemmi::parse_triplet(cob_text[h]);
      M4 m{};
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) m[i][j] = b.rot[i][j] / double(gemmi::Op::DEN);
        m[i][3] = b.tran[i] / double(gemmi::Op::DEN);
      }
      m[3][3] = 1;
      bool done = false;
      for (const M4& q : {m, m4inv(m)}) {
        std::vector<XOp> t;
        if (!transform_ops(settings[ref_hall[n]].ops, q, t) || t != settings[h].ops) continue;
        XOp x{};
        if (!to_xop(q, x)) continue;  // Q must be integer
        gemmi::Op g;
        for (int i = 0; i < 3; ++i) {
          for (int j = 0; j < 3; ++j) g.rot[i][j] = x.r[i][j] * gemmi::Op::DEN;
          g.tran[i] = static_cast<int>(std::lround(q[i][3] * D));
        }
        cob_out[h] = g.triplet();
        done = true;
        break;
      }
      if (!done) throw std::runtime_error("no change of basis for Hall number " + std::to_string(h));
    }

    FILE* f = std::fopen(argv[1], "w");
    std::fprintf(
        f,
        "// Generated by tools/derive_tables.cpp from spglib %d.%d.%d (spg_get_spacegroup_type) and gemmi's\n"
        "// basisop table; do not edit. Re-checked against spglib by tests/symmetry/tables_test.cpp.\n"
        "// number, hall_number, HM (the setting's own symbol), HM full, Hall symbol, choice, spglib's "
        "short\n"
        "// symbol, change of basis from the type's reference setting: x_set = Q x_ref + q as a triplet.\n",
        spg_get_major_version(), spg_get_minor_version(), spg_get_micro_version());
    for (int h = 1; h <= 530; ++h) {
      const SpglibSpacegroupType& t = settings[h].type;
      std::string hm = t.international;  // "P 2_1/c = P 1 2_1/c 1": keep the setting's own symbol
      if (auto eq = hm.find(" = "); eq != std::string::npos) hm = hm.substr(eq + 3);
      std::fprintf(f, "    {%d, %d, %s, %s, %s, %s, %s, %s},\n", t.number, h, quote(hm.c_str()).c_str(),
                   quote(t.international_full).c_str(), quote(t.hall_symbol).c_str(), quote(t.choice).c_str(),
                   quote(t.international_short).c_str(), quote(cob_out[h].c_str()).c_str());
    }
    std::fclose(f);

    f = std::fopen(argv[2], "w");
    std::fprintf(
        f,
        "// Generated by tools/derive_tables.cpp from spglib's operations; do not edit.\n"
        "// Per space-group type in its reference setting: number, reference Hall number, point-group\n"
        "// geometric symbol, characteristic vectors a, b, c ('h' = normal of lattice plane (hkl), 'u' =\n"
        "// lattice direction [uvw], 'x' = a x b), invariant point (1/24), translator of each generator\n"
        "// in the order of the generator rule (1/24).\n");
    for (int n = 1; n <= 230; ++n) {
      int h = ref_hall.at(n);
      TypeRow row = derive_type(n, h, geo_of(settings[h].type.pointgroup_international), settings[h].ops,
                                generic_basis(n), false);
      write_row(f, row, settings[h].type.international_short);
    }
    std::fclose(f);

    // Plane groups: the space-group type whose operations in some setting all keep z (ITA 1.4: the plane
    // group is that group's section); the first such Hall number.
    struct Pg2 {
      const char* name;
      int sg;
      const char* geo;
    };
    const Pg2 kPlane[17] = {{"p1", 1, "1~"},   {"p2", 3, "2~"},    {"pm", 6, "1"},     {"pg", 7, "1"},
                            {"cm", 8, "1"},    {"p2mm", 25, "2"},  {"p2mg", 28, "2"},  {"p2gg", 32, "2"},
                            {"c2mm", 35, "2"}, {"p4", 75, "4~"},   {"p4mm", 99, "4"},  {"p4gm", 100, "4"},
                            {"p3", 143, "3~"}, {"p3m1", 156, "3"}, {"p31m", 157, "3"}, {"p6", 168, "6~"},
                            {"p6mm", 183, "6"}};
    f = std::fopen(argv[3], "w");
    std::fprintf(
        f,
        "// Generated by tools/derive_tables.cpp; do not edit. Per plane group 1..17: the space-group\n"
        "// type and Hall number whose operations all keep z (the plane group embedded as x,y,z), the\n"
        "// plane point group's geometric symbol (seed Table 1), characteristic vectors, invariant point\n"
        "// and translators, as in generator_table.inc.\n");
    for (const Pg2& p : kPlane) {
      int found = 0;
      for (int h = 1; h <= 530 && !found; ++h) {
        if (settings[h].type.number != p.sg) continue;
        bool keeps = true;
        for (const XOp& o : settings[h].ops)
          keeps = keeps && o.r[2] == IV{0, 0, 1} && o.r[0][2] == 0 && o.r[1][2] == 0 && o.t[2] == 0;
        if (keeps) found = h;
      }
      if (!found) throw std::runtime_error(std::string("no z-keeping setting for ") + p.name);
      int n = p.sg;
      M3 B = n <= 2     ? basis_of(1, 1.17, 1, 90, 90, 76)
             : n <= 74  ? basis_of(1, 1.19, 1, 90, 90, 90)
             : n <= 142 ? basis_of(1, 1, 1, 90, 90, 90)
                        : basis_of(1, 1, 1, 90, 90, 120);
      if (n == 3) B = basis_of(1, 1.17, 1, 90, 90, 76);
      TypeRow row = derive_type(n, found, p.geo, settings[found].ops, B, true);
      write_row(f, row, p.name);
    }
    std::fclose(f);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sgv_derive_tables: %s\n", e.what());
    return 1;
  }
  return 0;
}
