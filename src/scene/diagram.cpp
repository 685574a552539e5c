// ITA's symmetry-element and general-position diagrams (ITA 2016 2.1.3.6, Tables 2.1.2.2-2.1.2.7): every
// element of one cell from enumerate_elements, sorted by how it lies to the projection direction (seen
// end-on, edge-on, parallel to the drawing, inclined), drawn in ITA's symbols with exact data attributes.
#include "sgv/scene/diagram.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <stdexcept>

#include "sgv/symmetry/elements.hpp"

namespace sgv::scene {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMargin = 70;
constexpr double kSymbol = 0.034 * kDiagramCell;  // radius of an end-on symbol
constexpr double kCircle = 0.026 * kDiagramCell;  // general-position circle

struct Frame {
  int iu = 0, iv = 1, ih = 2;  // down, right, projection
  Point2 U{}, V{}, origin{};   // screen vectors of the down and right axes, screen position of 0,0
  Point2 at(double u, double v) const {
    return {origin[0] + u * U[0] + v * V[0], origin[1] + u * U[1] + v * V[1]};
  }
  Point2 at(const Rational& u, const Rational& v) const { return at(u.to_double(), v.to_double()); }
};

Point2 add(Point2 a, Point2 b, double s = 1) {
  return {a[0] + s * b[0], a[1] + s * b[1]};
}
Point2 unit(Point2 d) {
  double n = std::hypot(d[0], d[1]);
  return n > 0 ? Point2{d[0] / n, d[1] / n} : Point2{1, 0};
}

Primitive path(Shape shape, std::vector<Point2> pts, Paint paint) {
  Primitive p;
  p.shape = shape;
  p.paint = paint;
  p.points = std::move(pts);
  return p;
}
Primitive polygon(std::vector<Point2> pts, Paint paint) {
  return path(Shape::Polygon, std::move(pts), paint);
}
Primitive polyline(std::vector<Point2> pts, Paint paint) {
  return path(Shape::Polyline, std::move(pts), paint);
}
Primitive circle(Point2 c, double r, Paint paint) {
  Primitive p;
  p.shape = Shape::Circle;
  p.paint = paint;
  p.points = {c};
  p.radius = r;
  return p;
}
Primitive text(Point2 at, std::string s, Paint paint = Paint::Label) {
  Primitive p;
  p.shape = Shape::Text;
  p.paint = paint;
  p.points = {at};
  p.text = std::move(s);
  return p;
}

// Regular n-gon about c, one vertex at angle a0 (radians, screen).
std::vector<Point2> ngon(Point2 c, int n, double r, double a0) {
  std::vector<Point2> v;
  for (int k = 0; k < n; ++k) {
    double a = a0 + 2 * kPi * k / n;
    v.push_back({c[0] + r * std::cos(a), c[1] + r * std::sin(a)});
  }
  return v;
}
// The 2-fold's lens: two circular arcs through (c -+ r, c), half-height h.
std::vector<Point2> lens(Point2 c, double r, double h) {
  std::vector<Point2> v;
  const int n = 10;
  for (int side = 0; side < 2; ++side)
    for (int k = 0; k < n; ++k) {
      double t = -1 + 2.0 * k / n;
      double x = side == 0 ? t : -t;
      double y = h * (1 - x * x);
      v.push_back({c[0] + r * x, c[1] + (side == 0 ? -y : y)});
    }
  return v;
}
double polygon_start(int n) {
  return n == 3 ? -kPi / 2 : (n == 4 ? kPi / 4 : 0);
}

// ITA's symbol for an axis seen end-on: rotation n (filled n-gon, lens for 2), screw n_j (the same with
// blades whose turn gives the sense; 4_2, 6_2, 6_4 with a lens inside, 6_3 with a triangle), rotoinversion
// (-3 filled triangle, -4 open square with a lens, -6 open hexagon with a triangle; the centre of -3 is the
// inversion centre's own circle).
std::vector<Primitive> end_on_symbol(Point2 c, const std::string& symbol) {
  std::vector<Primitive> out;
  const double r = kSymbol;
  if (symbol[0] == '-') {
    int n = symbol[1] - '0';
    if (n == 3) {
      out.push_back(polygon(ngon(c, 3, r, polygon_start(3)), Paint::Filled));
    } else if (n == 4) {
      out.push_back(polygon(ngon(c, 4, r, polygon_start(4)), Paint::Open));
      out.push_back(polygon(lens(c, 0.55 * r, 0.3 * r), Paint::Filled));
    } else if (n == 6) {
      out.push_back(polygon(ngon(c, 6, r, polygon_start(6)), Paint::Open));
      out.push_back(polygon(ngon(c, 3, 0.55 * r, polygon_start(3)), Paint::Filled));
    }
    return out;
  }
  int n = symbol[0] - '0';
  int j = symbol.size() > 2 ? symbol[2] - '0' : 0;
  std::vector<Point2> corners =
      n == 2 ? std::vector<Point2>{{c[0] - r, c[1]}, {c[0] + r, c[1]}} : ngon(c, n, r, polygon_start(n));
  out.push_back(polygon(n == 2 ? lens(c, r, 0.42 * r) : corners, Paint::Filled));
  if (j > 0) {
    // blades: at each corner a short stroke along the turn (counter-clockwise for j < n/2, ITA's right-handed
    // 3_1, 4_1, 6_1, 6_2; clockwise for 3_2, 4_3, 6_5, 6_4); 2_1, 4_2, 6_3 turn one way (no sense)
    double sense = 2 * j > n ? -1 : 1;
    for (const Point2& p : corners) {
      Point2 radial = unit({p[0] - c[0], p[1] - c[1]});
      Point2 tangent{radial[1] * sense, -radial[0] * sense};
      out.push_back(polyline({p, add(p, tangent, 0.8 * r)}, Paint::Blade));
    }
    if ((n == 4 && j == 2) || (n == 6 && (j == 2 || j == 4)))
      out.push_back(polygon(lens(c, 0.55 * r, 0.25 * r), Paint::Open));
    if (n == 6 && j == 3) out.push_back(polygon(ngon(c, 3, 0.5 * r, polygon_start(3)), Paint::Open));
  }
  return out;
}

std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

std::string ops_attr(const SymmetryElement& e) {
  std::vector<std::string> v;
  for (const auto& o : e.operations) v.push_back(o.ita);
  return join(v, " | ");
}

// The same operations as xyz triplets, translations as the element carries them (a page plays them).
std::string xyz_attr(const SymmetryElement& e) {
  std::vector<std::string> v;
  for (const auto& o : e.operations) v.push_back(o.op.triplet());
  return join(v, " | ");
}

std::string dir_attr(const IVec3& d) {
  return std::to_string(d[0]) + "," + std::to_string(d[1]) + "," + std::to_string(d[2]);
}

std::string num(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", std::abs(x) < 5e-13 ? 0.0 : x);
  return b;
}

// ITA prints one height for elements at h and h + 1/2, and none for 0: the non-zero heights in [0, 1/2).
std::string height_label(std::vector<Rational> heights) {
  std::set<Rational> low;
  for (const Rational& h : heights) {
    Rational l = h >= Rational(1, 2) ? h - Rational(1, 2) : h;
    if (!l.is_zero()) low.insert(l);
  }
  std::vector<std::string> s;
  for (const Rational& h : low) s.push_back(h.str());
  return join(s, ",");
}

// In a magnetic group an element is primed when its first operation occurs only with time reversal: its
// symbol gains a prime and the item data-sgv-primed (the SVG draws it in the primed ink, docs/magnetic.md).
DiagramItem element_item(const SymmetryElement& e, const std::set<Op>& primed) {
  const bool is_primed = !e.operations.empty() && primed.count(e.operations[0].op.wrapped()) > 0;
  DiagramItem it;
  it.data.push_back({"kind", to_string(e.kind)});
  it.data.push_back({"symbol", is_primed ? e.symbol + "'" : e.symbol});
  it.data.push_back({"ops", ops_attr(e)});
  if (is_primed) it.data.push_back({"primed", "true"});
  it.data.push_back({"xyz", xyz_attr(e)});
  return it;
}

Frame make_frame(const Cell& cell, char along) {
  Frame f;
  if (along == 'c')
    f.iu = 0, f.iv = 1, f.ih = 2;
  else if (along == 'a')
    f.iu = 1, f.iv = 2, f.ih = 0;
  else if (along == 'b')
    f.iu = 2, f.iv = 0, f.ih = 1;
  else
    throw std::invalid_argument(std::string("projection direction must be a, b or c (got '") + along + "')");
  const double len[3] = {cell.a, cell.b, cell.c};
  const double ang[3] = {cell.alpha, cell.beta, cell.gamma};
  double theta = ang[3 - f.iu - f.iv] * kPi / 180;  // the angle between the two drawn axes
  double lu = len[f.iu], lv = len[f.iv], s = kDiagramCell / std::max(lu, lv);
  f.V = {lv * s, 0};
  f.U = {lu * s * std::cos(theta), lu * s * std::sin(theta)};
  return f;
}

// ITA 2016 Table 2.1.2.2 (and 2.1.2.6 for inclined planes): the line style of a plane from its letter and
// whether its glide vector has a component along the drawing plane (`in_plane`) and one out of it (`normal`).
Paint plane_paint(const std::string& symbol, bool in_plane, bool normal) {
  if (symbol == "m") return Paint::Mirror;
  if (symbol == "e") return Paint::GlideDashDotDot;
  if (symbol == "d") return Paint::GlideD;
  if (symbol == "n") return Paint::GlideDashDot;
  return normal && in_plane ? Paint::GlideDashDot : (normal ? Paint::GlideDotted : Paint::GlideDashed);
}

// Cartesian direction of the lattice direction d (a along x, b in the xy plane).
std::array<double, 3> cartesian(const Cell& cell, const std::array<double, 3>& d) {
  const double r = kPi / 180, ca = std::cos(cell.alpha * r), cb = std::cos(cell.beta * r),
               cg = std::cos(cell.gamma * r), sg = std::sin(cell.gamma * r);
  const double cy = (ca - cb * cg) / sg, cz = std::sqrt(std::max(0.0, 1 - cb * cb - cy * cy));
  return {d[0] * cell.a + d[1] * cell.b * cg + d[2] * cell.c * cb, d[1] * cell.b * sg + d[2] * cell.c * cy,
          d[2] * cell.c * cz};
}

// How much the projection shortens lengths along an inclined axis's own plane: |cos| of the angle between
// the axis and the normal of the drawing plane (1/sqrt(3) for a cubic <111> seen along c).
double inclined_shortening(const Cell& cell, const Frame& f, const IVec3& d) {
  std::array<double, 3> eu{}, ev{}, dd{double(d[0]), double(d[1]), double(d[2])};
  eu[f.iu] = 1, ev[f.iv] = 1;
  auto u = cartesian(cell, eu), v = cartesian(cell, ev), a = cartesian(cell, dd);
  std::array<double, 3> n{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  double nn = std::hypot(n[0], n[1], n[2]), na = std::hypot(a[0], a[1], a[2]);
  return nn > 0 && na > 0 ? std::abs(n[0] * a[0] + n[1] * a[1] + n[2] * a[2]) / (nn * na) : 1;
}

// ITA 2016 Table 2.1.2.7: an inclined axis is drawn where it meets the plane h = 0 (a dot), with a short
// stroke along its projection towards h > 0 carrying its symbol: the n-gon of the plane normal to the axis
// as projected (for a cubic 3-fold a triangle pointing back to the dot), screw blades, -3 with a small
// circle. `q` is the unit screen direction of the projection, `k` the shortening across it.
std::vector<Primitive> inclined_axis_symbol(Point2 foot, Point2 q, double k, const std::string& symbol) {
  std::vector<Primitive> out;
  const double r = 1.05 * kSymbol, len = 0.08 * kDiagramCell;
  const Point2 p{-q[1], q[0]}, c = add(foot, q, len);
  auto local = [&](double x, double y) { return add(add(c, p, x), q, k * y); };
  const bool roto = symbol[0] == '-';
  const int n = roto ? symbol[1] - '0' : symbol[0] - '0';
  const int j = !roto && symbol.size() > 2 ? symbol[2] - '0' : 0;
  out.push_back(polyline({foot, add(c, q, k * r + 0.3 * len)}, Paint::Thin));
  std::vector<Point2> corners;
  if (n == 2) {
    corners = {local(-r, 0), local(r, 0)};
    std::vector<Point2> l;
    for (const Point2& s : lens({0, 0}, r, 0.42 * r)) l.push_back(local(s[0], s[1]));
    out.push_back(polygon(l, Paint::Filled));
  } else {
    for (int m = 0; m < n; ++m) {
      double a = -kPi / 2 + 2 * kPi * m / n;  // one corner back towards the dot
      corners.push_back(local(r * std::cos(a), r * std::sin(a)));
    }
    out.push_back(polygon(corners, Paint::Filled));
  }
  if (j > 0) {  // blades as on the end-on symbols, the turn seen from the h > 0 end
    double sense = 2 * j > n ? -1 : 1;
    for (const Point2& s : corners) {
      Point2 radial = unit({s[0] - c[0], s[1] - c[1]});
      out.push_back(polyline({s, add(s, {radial[1] * sense, -radial[0] * sense}, 0.8 * r)}, Paint::Blade));
    }
  }
  if (roto) out.push_back(circle(c, 0.32 * r, Paint::Open));
  out.push_back(circle(foot, 0.22 * kSymbol, Paint::Filled));
  return out;
}

// The trace of a plane on h = 0 (row[iu] u + row[iv] v = d) clipped to the closed cell, if of positive
// length.
bool trace_in_cell(const SymmetryElement& e, const Frame& f, std::array<Rational, 4>& seg) {
  const IVec3& r = e.location.plane_row;
  const Rational d = e.location.plane_d, ru(r[f.iu]), rv(r[f.iv]), zero(0), one(1);
  std::vector<std::array<Rational, 2>> hits;
  auto keep = [&](Rational u, Rational v) {
    if (u < zero || u > one || v < zero || v > one) return;
    for (const auto& h : hits)
      if (h[0] == u && h[1] == v) return;
    hits.push_back({u, v});
  };
  for (Rational side : {zero, one}) {
    if (!rv.is_zero()) keep(side, (d - ru * side) / rv);
    if (!ru.is_zero()) keep((d - rv * side) / ru, side);
  }
  if (hits.size() < 2) return false;
  seg = {hits[0][0], hits[0][1], hits[1][0], hits[1][1]};
  return true;
}

// ITA 2016 2.1.3.6.7 and Table 2.1.2.6: a plane inclined to the drawing is shown by short strokes of its line
// style along its trace on h = 0, set off a little to the side where it rises above the drawing, as inserts
// around the points where the traces of the inclined planes cross (0,0, 1/2,0, ... in the cubic groups); a
// trace that crosses none gets one stroke at its middle. The two planes of a pair through one trace (normals
// [101] and [-101]) land on opposite sides of it. A plane whose trace misses the cell is data only (the one
// translated by a lattice vector along the projection draws).
void draw_inclined_planes(const std::vector<const SymmetryElement*>& planes, const Frame& f,
                          const std::set<Op>& primed, DiagramPanel& panel) {
  const int iu = f.iu, iv = f.iv, ih = f.ih;
  std::vector<std::array<Rational, 4>> traces(planes.size());
  std::vector<bool> has(planes.size());
  for (std::size_t k = 0; k < planes.size(); ++k) has[k] = trace_in_cell(*planes[k], f, traces[k]);
  const double reach = 0.032 * kDiagramCell, off = kInclinedPlaneOffset;
  for (std::size_t k = 0; k < planes.size(); ++k) {
    const SymmetryElement& e = *planes[k];
    DiagramItem it = element_item(e, primed);
    it.data.push_back({"direction", dir_attr(e.location.normal)});
    if (!has[k]) {
      panel.items.push_back(std::move(it));
      continue;
    }
    const auto& tr = traces[k];
    it.data.push_back({"trace", tr[0].str() + "," + tr[1].str() + "," + tr[2].str() + "," + tr[3].str()});
    const IVec3& r = e.location.plane_row;
    // the crossings with the other traces
    std::vector<std::array<Rational, 2>> at;
    for (std::size_t m = 0; m < planes.size(); ++m) {
      if (m == k || !has[m]) continue;
      const IVec3& r2 = planes[m]->location.plane_row;
      Rational det = Rational(r[iu]) * Rational(r2[iv]) - Rational(r[iv]) * Rational(r2[iu]);
      if (det.is_zero()) continue;
      const Rational d1 = e.location.plane_d, d2 = planes[m]->location.plane_d;
      std::array<Rational, 2> x{(d1 * Rational(r2[iv]) - d2 * Rational(r[iv])) / det,
                                (d2 * Rational(r[iu]) - d1 * Rational(r2[iu])) / det};
      if (std::find(at.begin(), at.end(), x) == at.end()) at.push_back(x);
    }
    Point2 a = f.at(tr[0], tr[1]), b = f.at(tr[2], tr[3]);
    if (at.empty()) at.push_back({(tr[0] + tr[2]) / Rational(2), (tr[1] + tr[3]) / Rational(2)});
    // the rising side: the point of the plane at h = 1 above the trace is (u, v) - row[ih] (ru, rv) / |r|^2
    const double ru = r[iu], rv = r[iv], rh = r[ih], rr = ru * ru + rv * rv;
    Point2 side = unit(add({-rh * ru / rr * f.U[0], -rh * ru / rr * f.U[1]},
                           {-rh * rv / rr * f.V[0], -rh * rv / rr * f.V[1]}));
    // the glide vector's parts along the trace and out of the drawing (Table 2.1.2.6's line styles)
    const RVec3& g = e.operations.front().intrinsic;
    const Rational gu = g[iu] + g[ih] * Rational(r[ih] * r[iu], r[iu] * r[iu] + r[iv] * r[iv]),
                   gv = g[iv] + g[ih] * Rational(r[ih] * r[iv], r[iu] * r[iu] + r[iv] * r[iv]);
    Paint paint = plane_paint(e.symbol, !gu.is_zero() || !gv.is_zero(), !g[ih].is_zero());
    Point2 t = unit({b[0] - a[0], b[1] - a[1]});
    const double length = std::hypot(b[0] - a[0], b[1] - a[1]);
    Point2 glide_dir = add({gu.to_double() * f.U[0], gu.to_double() * f.U[1]},
                           {gv.to_double() * f.V[0], gv.to_double() * f.V[1]});
    const bool reverse = glide_dir[0] * t[0] + glide_dir[1] * t[1] < 0;
    for (const auto& x : at) {
      Point2 p = f.at(x[0], x[1]);
      double s = (p[0] - a[0]) * t[0] + (p[1] - a[1]) * t[1];
      double s0 = std::max(0.0, s - reach), s1 = std::min(length, s + reach);
      Point2 q0 = add(add(a, t, s0), side, off), q1 = add(add(a, t, s1), side, off);
      Primitive stroke = polyline(reverse ? std::vector<Point2>{q1, q0} : std::vector<Point2>{q0, q1}, paint);
      stroke.arrow_end = paint == Paint::GlideD;  // d: the arrow gives the sense of the glide
      it.shapes.push_back(stroke);
    }
    panel.items.push_back(std::move(it));
  }
}

struct EndOnStack {
  std::vector<const SymmetryElement*> lines, rotos, centres;
};

void build_elements_panel(const std::vector<SymmetryElement>& els, const Frame& f, const Cell& cell,
                          const std::set<Op>& primed, DiagramPanel& panel) {
  const int iu = f.iu, iv = f.iv, ih = f.ih;
  const Rational one(1);
  std::map<std::pair<Rational, Rational>, EndOnStack> stacks;
  std::map<std::vector<Rational>, std::vector<Rational>> in_plane_heights;  // projected segment -> heights
  int parallel_count = 0;
  std::set<std::pair<std::string, Rational>> parallel_drawn;  // symbol, height mod 1/2
  std::vector<const SymmetryElement*> inclined_planes;
  auto line_attr = [&](const RVec3& a, const RVec3& b) {
    return a[iu].str() + "," + a[iv].str() + "," + b[iu].str() + "," + b[iv].str();
  };
  auto screen = [&](const RVec3& p) { return f.at(p[iu], p[iv]); };

  // pass 1: what coincides in projection
  for (const auto& e : els) {
    bool line = e.kind == ElementKind::Rotation || e.kind == ElementKind::Screw;
    bool roto = e.kind == ElementKind::Rotoinversion;
    if (line || roto) {
      const IVec3 d = e.location.direction;
      if (d[iu] == 0 && d[iv] == 0) {
        const RVec3& p = roto ? e.location.point : e.clip[0];
        if (roto && p[ih] == one) continue;
        auto& s = stacks[{p[iu], p[iv]}];
        (roto ? s.rotos : s.lines).push_back(&e);
      } else if (d[ih] == 0) {
        const RVec3& p = roto ? e.location.point : e.clip[0];
        if (p[ih] == one) continue;
        in_plane_heights[{e.clip[0][iu], e.clip[0][iv], e.clip[1][iu], e.clip[1][iv]}].push_back(p[ih]);
      }
    } else if (e.kind == ElementKind::Inversion) {
      const RVec3& p = e.location.point;
      if (p[ih] == one) continue;
      stacks[{p[iu], p[iv]}].centres.push_back(&e);
    }
  }

  // planes
  for (const auto& e : els) {
    if (e.kind != ElementKind::Mirror && e.kind != ElementKind::Glide) continue;
    const IVec3 row = e.location.plane_row;
    const OpInfo& first = e.operations.front();
    if (row[ih] == 0) {  // seen edge-on: the clipped polygon projects onto a segment
      Rational smin, smax;
      RVec3 a = e.clip[0], b = e.clip[0];
      smin = smax = Rational(row[iv]) * a[iu] - Rational(row[iu]) * a[iv];
      for (const auto& p : e.clip) {
        Rational s = Rational(row[iv]) * p[iu] - Rational(row[iu]) * p[iv];
        if (s < smin) smin = s, a = p;
        if (s > smax) smax = s, b = p;
      }
      DiagramItem it = element_item(e, primed);
      it.data.push_back({"line", line_attr(a, b)});
      const RVec3& g = first.intrinsic;
      Paint paint = plane_paint(e.symbol, !g[iu].is_zero() || !g[iv].is_zero(), !g[ih].is_zero());
      Primitive p = polyline({screen(a), screen(b)}, paint);
      it.shapes.push_back(p);
      if (paint == Paint::GlideD) {  // ITA's d: arrow heads along the trace
        Point2 m0 = screen(a), m1 = screen(b), mid{(m0[0] + m1[0]) / 2, (m0[1] + m1[1]) / 2};
        Point2 dir = unit({m1[0] - m0[0], m1[1] - m0[1]});
        Primitive arrow = polyline({add(mid, dir, -0.05 * kDiagramCell), mid}, Paint::Thin);
        arrow.arrow_end = true;
        it.shapes.push_back(arrow);
      }
      panel.items.push_back(std::move(it));
    } else if (row[iu] == 0 && row[iv] == 0) {  // parallel to the drawing: a corner symbol with its height
      Rational h = e.location.plane_d / Rational(row[ih]);
      if (h == one) continue;
      DiagramItem it = element_item(e, primed);
      it.data.push_back({"height", h.str()});
      Rational low = h >= Rational(1, 2) ? h - Rational(1, 2) : h;
      if (parallel_drawn.insert({e.symbol, low}).second) {
        const double s = 0.07 * kDiagramCell;
        Point2 q = add(f.origin, {0.1 * kDiagramCell + parallel_count * 2.2 * s, -0.1 * kDiagramCell});
        ++parallel_count;
        it.shapes.push_back(
            polyline({add(q, {s, 0}), q, add(q, {0, s})}, e.symbol == "m" ? Paint::Mirror : Paint::Thin));
        if (e.symbol != "m") {
          // the bent arrow: along the glide vector's projection (both for e, n's diagonal)
          std::vector<RVec3> glides;
          for (const auto& o : e.operations) glides.push_back(o.intrinsic);
          for (const auto& g : glides) {
            Point2 d = unit(add({g[iu].to_double() * f.U[0], g[iu].to_double() * f.U[1]},
                                {g[iv].to_double() * f.V[0], g[iv].to_double() * f.V[1]}));
            Primitive arrow = polyline({q, add(q, d, 1.1 * s)}, Paint::Thin);
            arrow.arrow_end = true;
            it.shapes.push_back(arrow);
          }
        }
        std::string label = height_label({h});
        if (!label.empty()) it.shapes.push_back(text(add(q, {0, -6}), label));
      }
      panel.items.push_back(std::move(it));
    } else {  // inclined (cubic, and the trigonal planes seen along a or b): below
      inclined_planes.push_back(&e);
    }
  }
  draw_inclined_planes(inclined_planes, f, primed, panel);

  // axes in the drawing plane and inclined axes
  std::set<std::vector<Rational>> in_plane_drawn;
  struct InclinedStack {
    std::vector<DiagramItem> items;
    std::vector<std::string> symbols;
    bool inside = false;
    IVec3 up{};
  };
  std::map<std::array<Rational, 5>, InclinedStack> inclined_stacks;  // foot u, v and direction
  for (const auto& e : els) {
    bool line = e.kind == ElementKind::Rotation || e.kind == ElementKind::Screw;
    bool roto = e.kind == ElementKind::Rotoinversion;
    if (!line && !roto) continue;
    const IVec3 d = e.location.direction;
    if (d[iu] == 0 && d[iv] == 0) continue;  // end-on, below
    const RVec3& p = roto ? e.location.point : e.clip[0];
    DiagramItem it = element_item(e, primed);
    const RVec3 &a = e.clip[0], &b = e.clip[1];
    if (d[ih] == 0) {
      if (p[ih] == one) continue;
      it.data.push_back({"line", line_attr(a, b)});
      it.data.push_back({"height", p[ih].str()});
      std::vector<Rational> key{a[iu], a[iv], b[iu], b[iv]};
      if (in_plane_drawn.insert(key).second) {
        // ITA: arrows outside the cell where the axis leaves it; half heads for screws
        Point2 s0 = screen(a), s1 = screen(b);
        Point2 dir = unit({s1[0] - s0[0], s1[1] - s0[1]});
        const double len = 0.06 * kDiagramCell;
        for (int end = 0; end < 2; ++end) {
          Point2 from = end ? s1 : s0;
          Point2 to = add(from, dir, end ? len : -len);
          Primitive arrow = polyline({from, to}, Paint::Mirror);
          arrow.arrow_end = true;
          arrow.half_arrow = e.kind == ElementKind::Screw;
          it.shapes.push_back(arrow);
          if (roto) it.shapes.push_back(circle(add(from, dir, end ? len / 2 : -len / 2), 3, Paint::Open));
        }
        std::string label = height_label(in_plane_heights[key]);
        if (!label.empty()) it.shapes.push_back(text(add(s1, dir, len * 1.3), label));
      }
    } else {  // inclined: stacked by the point where the line meets h = 0, drawn below
      it.data.push_back({"line", line_attr(a, b)});
      it.data.push_back({"direction", dir_attr(d)});
      IVec3 up = d[ih] > 0 ? d : IVec3{-d[0], -d[1], -d[2]};
      const RVec3& on = roto ? e.location.point : a;
      Rational t = -on[ih] / Rational(up[ih]);
      Rational fu = on[iu] + t * Rational(up[iu]), fv = on[iv] + t * Rational(up[iv]);
      it.data.push_back({"foot", fu.str() + "," + fv.str()});
      auto& s = inclined_stacks[{fu, fv, Rational(up[0]), Rational(up[1]), Rational(up[2])}];
      s.items.push_back(it);
      s.symbols.push_back(e.symbol);
      // drawn where the line meets h = 0 in the cell and rises into it (at a corner, the lines that leave the
      // cell at once are drawn by their translates at the other corners)
      Rational eu = fu + Rational(up[iu], 1000), ev = fv + Rational(up[iv], 1000);
      s.inside = eu >= Rational(0) && eu <= one && ev >= Rational(0) && ev <= one;
      s.up = up;
      continue;
    }
    panel.items.push_back(std::move(it));
  }
  // One symbol per inclined line that meets h = 0 in the cell: -3 where a -3 is on it (it stands for 3 and
  // -1, ITA Table 2.1.2.7), otherwise the line's rotation or screw; the other elements of the line are data
  // only.
  for (auto& [key, s] : inclined_stacks) {
    std::size_t top = 0;
    for (std::size_t k = 0; k < s.symbols.size(); ++k)
      if (s.symbols[k][0] == '-' || (s.symbols[top][0] != '-' && s.symbols[k][0] > s.symbols[top][0]))
        top = k;
    if (s.inside) {
      Point2 foot = f.at(key[0], key[1]);
      Point2 q = unit(add({s.up[iu] * f.U[0], s.up[iu] * f.U[1]}, {s.up[iv] * f.V[0], s.up[iv] * f.V[1]}));
      s.items[top].shapes = inclined_axis_symbol(foot, q, inclined_shortening(cell, f, s.up), s.symbols[top]);
    }
    for (auto& it : s.items) panel.items.push_back(std::move(it));
  }

  // end-on stacks: the highest-order line draws unless a rotoinversion of higher order is there (-3 on 3, -4
  // on 2, -6 on 3); a centre adds its small circle on top (ITA's 2/m, 4/m, 6/m, -3 symbols)
  for (auto& [uv, s] : stacks) {
    Point2 c = f.at(uv.first, uv.second);
    std::string at = uv.first.str() + "," + uv.second.str();
    int line_order = 0;
    const SymmetryElement* top = nullptr;
    for (const auto* e : s.lines)
      if (e->order > line_order) line_order = e->order, top = e;
    int roto_order = 0;
    for (const auto* e : s.rotos) roto_order = std::max(roto_order, e->symbol[1] - '0');
    bool roto_draws = roto_order > line_order;
    for (const auto* e : s.lines) {
      DiagramItem it = element_item(*e, primed);
      it.data.push_back({"at", at});
      if (e == top && !roto_draws) it.shapes = end_on_symbol(c, e->symbol);
      panel.items.push_back(std::move(it));
    }
    bool roto_drawn = false;
    std::vector<Rational> roto_heights;
    for (const auto* e : s.rotos) roto_heights.push_back(e->location.point[ih]);
    for (const auto* e : s.rotos) {
      DiagramItem it = element_item(*e, primed);
      it.data.push_back({"at", at});
      it.data.push_back({"height", e->location.point[ih].str()});
      if (roto_draws && !roto_drawn && e->symbol[1] - '0' == roto_order) {
        it.shapes = end_on_symbol(c, e->symbol);
        roto_drawn = true;
      }
      panel.items.push_back(std::move(it));
    }
    std::vector<Rational> heights;
    for (const auto* e : s.centres) heights.push_back(e->location.point[ih]);
    bool on_axis = !s.lines.empty() || !s.rotos.empty();
    for (std::size_t k = 0; k < s.centres.size(); ++k) {
      const auto* e = s.centres[k];
      DiagramItem it = element_item(*e, primed);
      it.data.push_back({"at", at});
      it.data.push_back({"height", e->location.point[ih].str()});
      if (k == 0) {
        it.shapes.push_back(circle(c, on_axis ? 0.38 * kSymbol : 0.32 * kSymbol, Paint::Open));
        std::string label = height_label(heights);
        if (!label.empty())
          it.shapes.push_back(text(add(c, {on_axis ? 1.1 * kSymbol : 0.5 * kSymbol, -0.6 * kSymbol}), label));
      }
      panel.items.push_back(std::move(it));
    }
  }
}

// The images of kGeneralPoint: circles with +/- heights, a comma for det W < 0; two images on one spot share
// a circle split in halves (ITA).
void build_general_panel(const DiagramInput& in, const Frame& f, DiagramPanel& panel) {
  const int iu = f.iu, iv = f.iv, ih = f.ih;
  struct Image {
    std::array<double, 3> x;
    bool proper;
    std::string label;
    std::string xyz;  // the operation that maps the general point here
  };
  std::vector<Image> images;
  auto wrap = [](double v) {
    v -= std::floor(v);
    return v > 1 - 1e-9 ? 0.0 : v;
  };
  for (const Op& op : in.ops) {
    std::array<double, 3> x{};
    for (int i = 0; i < 3; ++i) {
      double v = op.tran[i] / double(kDen);
      for (int j = 0; j < 3; ++j) v += op.rot[i][j] * kGeneralPoint[j];
      x[i] = in.box.periodic[i] ? wrap(v) : v;
    }
    bool dup = false;
    for (const auto& im : images) {
      double dmax = 0;
      for (int i = 0; i < 3; ++i) dmax = std::max(dmax, std::abs(im.x[i] - x[i]));
      dup = dup || dmax < 1e-6;
    }
    if (dup) continue;
    // ITA's height label: +, -, 1/2+, ... for +-z + t; +x, 1/2-y, ... where the height comes from x or y
    const auto& r = op.rot[ih];
    int var = r[ih] != 0 ? ih : (r[iu] != 0 ? iu : iv);
    Rational off = Rational::from24(op.tran[ih]).frac();
    std::string label = (off.is_zero() ? "" : off.str()) + (r[var] > 0 ? "+" : "-");
    if (var != ih || r[iu] != 0 || r[iv] != 0) label += std::string(1, "xyz"[var]);
    images.push_back({x, op.det() > 0, label, op.triplet()});
  }
  std::vector<bool> done(images.size(), false);
  for (std::size_t i = 0; i < images.size(); ++i) {
    if (done[i]) continue;
    std::vector<std::size_t> spot{i};
    for (std::size_t j = i + 1; j < images.size(); ++j)
      if (!done[j] && std::abs(images[j].x[iu] - images[i].x[iu]) < 1e-6 &&
          std::abs(images[j].x[iv] - images[i].x[iv]) < 1e-6)
        spot.push_back(j);
    Point2 c = f.at(images[i].x[iu], images[i].x[iv]);
    for (std::size_t k = 0; k < spot.size(); ++k) {
      const Image& im = images[spot[k]];
      done[spot[k]] = true;
      DiagramItem it;
      it.data.push_back({"point", num(im.x[0]) + "," + num(im.x[1]) + "," + num(im.x[2])});
      it.data.push_back({"handed", im.proper ? "+" : "-"});
      it.data.push_back({"xyz", im.xyz});
      if (spot.size() == 1) {
        it.shapes.push_back(circle(c, kCircle, Paint::Thin));
        it.shapes.push_back(text(add(c, {kCircle * 0.9, -kCircle * 0.9}), im.label));
        if (!im.proper) it.shapes.push_back(text(add(c, {-0.15 * kCircle, 0.35 * kCircle}), ","));
      } else {  // split circle: the first image left, the second right (more than two do not meet)
        double side = k == 0 ? -1 : 1;
        std::vector<Point2> half;
        double a0 = k == 0 ? kPi / 2 : -kPi / 2;  // left half: from down through left to up
        for (int m = 0; m <= 12; ++m) {
          double a = a0 + kPi * m / 12.0;
          half.push_back({c[0] + kCircle * std::cos(a), c[1] + kCircle * std::sin(a)});
        }
        it.shapes.push_back(polygon(half, Paint::Thin));
        it.shapes.push_back(
            text(add(c, {side * kCircle * (side < 0 ? 2.2 : 0.9), -kCircle * 0.9}), im.label));
        if (!im.proper) it.shapes.push_back(text(add(c, {side * 0.45 * kCircle, 0.35 * kCircle}), ","));
      }
      panel.items.push_back(std::move(it));
    }
  }
  for (const auto& a : in.atoms) {
    DiagramItem it;
    it.data.push_back({"atom", a.label});
    it.data.push_back({"point", num(a.fract[0]) + "," + num(a.fract[1]) + "," + num(a.fract[2])});
    Point2 c = f.at(a.fract[iu], a.fract[iv]);
    Primitive p = circle(c, 0.012 * kDiagramCell, Paint::Atom);
    p.colour = a.colour;
    it.shapes.push_back(p);
    panel.items.push_back(std::move(it));
  }
}

DiagramItem cell_item(const Frame& f) {
  DiagramItem it;
  it.data.push_back({"role", "cell"});
  Point2 o = f.at(0.0, 0.0), u = f.at(1.0, 0.0), v = f.at(0.0, 1.0), uv = f.at(1.0, 1.0);
  it.shapes.push_back(polygon({o, v, uv, u}, Paint::CellEdge));
  static const char* names = "abc";
  it.shapes.push_back(text(add(o, {-16, -8}), "0"));
  it.shapes.push_back(text(add(u, unit(f.U), 18), std::string(1, names[f.iu])));
  it.shapes.push_back(text(add(v, unit(f.V), 14), std::string(1, names[f.iv])));
  return it;
}

}  // namespace

Diagram build_diagram(const DiagramInput& in, char along) {
  Frame f = make_frame(in.cell, along);
  // each panel: the cell's bounding box plus margins
  double xmin = std::min({0.0, f.U[0], f.U[0] + f.V[0]}), xmax = std::max({f.V[0], f.U[0] + f.V[0], 0.0});
  double ymin = std::min({0.0, f.U[1], f.V[1]}), ymax = std::max({f.U[1], f.U[1] + f.V[1], 0.0});
  const double pw = xmax - xmin + 2 * kMargin, ph = ymax - ymin + 2 * kMargin, top = 50;
  Diagram d;
  d.title = in.title + " along " + std::string(1, along);
  d.width = 2 * pw;
  d.height = ph + top;
  d.data.push_back({"along", std::string(1, along)});
  if (in.hall_number) d.data.push_back({"hall-number", std::to_string(in.hall_number)});
  d.data.push_back(
      {"general-point", num(kGeneralPoint[0]) + "," + num(kGeneralPoint[1]) + "," + num(kGeneralPoint[2])});

  std::vector<SymmetryElement> els = enumerate_elements(in.ops, in.box);
  for (int panel = 0; panel < 2; ++panel) {
    Frame pf = f;
    pf.origin = {panel * pw + kMargin - xmin, top + kMargin - ymin};
    DiagramPanel p;
    p.name = panel == 0 ? "symmetry-elements" : "general-position";
    p.title = panel == 0 ? "Symmetry elements" : "General position";
    p.items.push_back(cell_item(pf));
    DiagramItem title;
    title.data.push_back({"role", "title"});
    title.shapes.push_back(text({panel * pw + kMargin, top - 10}, p.title, Paint::Title));
    p.items.push_back(title);
    if (panel == 0)
      build_elements_panel(els, pf, in.cell, in.primed, p);
    else
      build_general_panel(in, pf, p);
    d.panels.push_back(std::move(p));
  }
  return d;
}

DiagramInput diagram_input(const SpaceGroup& g) {
  DiagramInput in;
  in.title = g.setting.hm + " (No. " + std::to_string(g.setting.number) + ")";
  in.hall_number = g.setting.hall_number;
  in.cell = g.cell;
  for (const auto& o : g.operations) in.ops.push_back(o.op);
  return in;
}

}  // namespace sgv::scene
