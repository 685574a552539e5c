// The inclined symmetry elements of the cubic groups (195-230) in the SVG diagrams, along c, against an
// independent enumeration from spglib's operations (spg_get_symmetry_from_database) with exact fractions:
// every axis inclined to the drawing is drawn once where it meets h = 0 in the cell (ITA 2016 Table 2.1.2.7:
// a dot there, a stroke along its projection towards h > 0, its symbol), every plane inclined to the
// drawing once along its trace on h = 0 (Table 2.1.2.6, 2.1.3.6.7), with its letter and line style, on the
// side where it rises; nothing else is drawn with a direction. Read back from the drawn primitives (the
// cell outline gives the screen mapping), not only from the data attributes.
#include <gtest/gtest.h>
#include <libxml/parser.h>
#include <libxml/tree.h>
#include <spglib.h>

#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "sgv/scene/diagram.hpp"
#include "sgv/symmetry/rational.hpp"
#include "sgv/symmetry/space_group.hpp"
#include "spglib_exact.hpp"
#include "svg/svg.hpp"

namespace sgv {
namespace {

using Q = Rational;
using M3 = std::array<std::array<int, 3>, 3>;
using QV = std::array<Q, 3>;

using SpgOp = test::ExactOp;
const auto spglib_ops = test::spglib_exact_ops;

int det3(const M3& W) {
  return W[0][0] * (W[1][1] * W[2][2] - W[1][2] * W[2][1]) -
         W[0][1] * (W[1][0] * W[2][2] - W[1][2] * W[2][0]) +
         W[0][2] * (W[1][0] * W[2][1] - W[1][1] * W[2][0]);
}
QV times(const M3& W, const QV& x) {
  QV y;
  for (int i = 0; i < 3; ++i) y[i] = Q(W[i][0]) * x[0] + Q(W[i][1]) * x[1] + Q(W[i][2]) * x[2];
  return y;
}
// The primitive integer vector along the kernel of M (rank 2): the cross product of two independent rows,
// signed so that its z component is positive.
std::array<int, 3> kernel(const M3& M) {
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b) {
      std::array<int, 3> d{M[a][1] * M[b][2] - M[a][2] * M[b][1], M[a][2] * M[b][0] - M[a][0] * M[b][2],
                           M[a][0] * M[b][1] - M[a][1] * M[b][0]};
      int g = std::gcd(std::gcd(std::abs(d[0]), std::abs(d[1])), std::abs(d[2]));
      if (g == 0) continue;
      int s = d[2] < 0 || (d[2] == 0 && (d[1] < 0 || (d[1] == 0 && d[0] < 0))) ? -1 : 1;
      return {s * d[0] / g, s * d[1] / g, s * d[2] / g};
    }
  return {0, 0, 0};
}
std::string dstr(const std::array<int, 3>& d) {
  return std::to_string(d[0]) + "," + std::to_string(d[1]) + "," + std::to_string(d[2]);
}
bool in01(const Q& x) {
  return x >= Q(0) && x <= Q(1);
}
Q fold(Q x) {  // to [0, 1/2]
  Q f = x - Q(x.floor());
  return f > Q(1, 2) ? Q(1) - f : f;
}
bool is_lattice(const QV& v, const std::vector<QV>& centring) {
  for (const QV& c : centring)
    if ((v[0] - c[0]).is_integer() && (v[1] - c[1]).is_integer() && (v[2] - c[2]).is_integer()) return true;
  return false;
}

struct Expected {
  std::set<std::string> axes;    // "x,y u,v,w symbol": where the axis meets z = 0
  std::set<std::string> planes;  // "r0,r1,d u,v,w symbol paint": the trace r0 x + r1 y = d on z = 0, normal
};

Expected expected_inclined(int hall) {
  auto ops = spglib_ops(hall);
  std::vector<QV> centring;
  for (const SpgOp& o : ops)
    if (o.W == M3{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}) centring.push_back(o.w);
  std::map<std::string, std::set<std::string>> lines;  // "x,y d" -> symbols of the operations on it
  std::map<std::string, std::vector<QV>> planes;       // "r0,r1,d r" -> glide vectors
  test::for_each_translate(ops, 2, [&](const SpgOp& o) {
    const M3& W = o.W;
    int det = det3(W), tr = W[0][0] + W[1][1] + W[2][2];
    M3 P = W;  // the proper part
    if (det < 0)
      for (auto& row : P)
        for (int& x : row) x = -x;
    int ptr = det * tr;
    if (ptr == 3) return;  // 1 or -1
    int n = ptr == -1 ? 2 : (ptr == 0 ? 3 : (ptr == 1 ? 4 : 6));
    M3 M = P;
    for (int i = 0; i < 3; ++i) M[i][i] -= 1;
    std::array<int, 3> d = kernel(M);
    if (d[2] == 0 || (d[0] == 0 && d[1] == 0)) return;  // not inclined to the drawing
    if (det < 0 && n == 2) {                            // a reflection: d is the plane's normal
      QV g = o.w, Ww = times(W, o.w);
      for (int i = 0; i < 3; ++i) g[i] = (o.w[i] + Ww[i]) / Q(2);
      // the plane d . x = d . (w - g) / 2
      Q rhs = (Q(d[0]) * (o.w[0] - g[0]) + Q(d[1]) * (o.w[1] - g[1]) + Q(d[2]) * (o.w[2] - g[2])) / Q(2);
      // the trace d0 x + d1 y = rhs on z = 0 must cross the closed square with positive length
      int neg = 0, pos = 0, zero = 0;
      for (int cx = 0; cx <= 1; ++cx)
        for (int cy = 0; cy <= 1; ++cy) {
          Q f = Q(d[0] * cx + d[1] * cy) - rhs;
          (f.sign() < 0 ? neg : (f.sign() > 0 ? pos : zero))++;
        }
      if (!((neg && pos) || zero >= 2)) return;
      // and the plane must meet the closed cell with positive area (x + z = 0 touches it in an edge)
      int neg3 = 0, pos3 = 0, zero3 = 0;
      for (int c = 0; c < 8; ++c) {
        Q f = Q(d[0] * (c & 1) + d[1] * (c >> 1 & 1) + d[2] * (c >> 2 & 1)) - rhs;
        (f.sign() < 0 ? neg3 : (f.sign() > 0 ? pos3 : zero3))++;
      }
      if (!((neg3 && pos3) || zero3 >= 3)) return;
      int g01 = std::gcd(std::abs(d[0]), std::abs(d[1]));
      int s = d[0] < 0 || (d[0] == 0 && d[1] < 0) ? -1 : 1;
      planes[std::to_string(s * d[0] / g01) + "," + std::to_string(s * d[1] / g01) + "," +
             (rhs * Q(s) / Q(g01)).str() + " " + dstr(d)]
          .push_back(g);
      return;
    }
    if (det < 0 && n != 3) return;  // -4, -6 are not inclined in the cubic groups
    // the line: fixed points of (P, w - s) for a rotation (s its screw part), of (W, w) for -3 (the
    // inversion point), met with z = 0
    QV s{};
    if (det > 0) {
      QV acc = o.w, term = o.w;
      for (int k = 1; k < n; ++k) {
        term = times(W, term);
        for (int i = 0; i < 3; ++i) acc[i] += term[i];
      }
      for (int i = 0; i < 3; ++i) s[i] = acc[i] / Q(n);
    }
    // solve (W - I) x = -(w - s) with x on the line: any solution, then along d to z = 0
    M3 A = W;
    for (int i = 0; i < 3; ++i) A[i][i] -= 1;
    QV b{};
    for (int i = 0; i < 3; ++i) b[i] = -(o.w[i] - s[i]);
    // rows a, c with a non-zero 2x2 minor in the x, y columns; z = 0
    bool solved = false;
    Q fx, fy;
    for (int a = 0; a < 3 && !solved; ++a)
      for (int c = a + 1; c < 3 && !solved; ++c) {
        int m = A[a][0] * A[c][1] - A[a][1] * A[c][0];
        if (m == 0) continue;
        fx = (b[a] * Q(A[c][1]) - b[c] * Q(A[a][1])) / Q(m);
        fy = (b[c] * Q(A[a][0]) - b[a] * Q(A[c][0])) / Q(m);
        solved = true;
      }
    if (!solved) return;
    if (det < 0) {  // -3: (W - I) is regular, the inversion point p; then along d to z = 0
      int D = det3(A);
      QV p;
      for (int c = 0; c < 3; ++c) {
        M3 Ac = A;
        for (int i = 0; i < 3; ++i) Ac[i][c] = 0;
        Q sum(0);  // Cramer: det of A with column c replaced by b
        for (int i = 0; i < 3; ++i) {
          M3 unit = Ac;
          unit[i][c] = 1;
          sum += b[i] * Q(det3(unit));
        }
        p[c] = sum / Q(D);
      }
      fx = p[0] - p[2] / Q(d[2]) * Q(d[0]);
      fy = p[1] - p[2] / Q(d[2]) * Q(d[1]);
    }
    // in the cell and rising into it
    Q ex = fx + Q(d[0], 1000), ey = fy + Q(d[1], 1000);
    if (!in01(fx) || !in01(fy) || !in01(ex) || !in01(ey)) return;
    std::string symbol;
    if (det < 0) {
      symbol = "-3";
    } else {
      // n_j: s = lambda d; the shortest lattice vector along d is d or d/2; for 3 the turn about d
      // gives the sense
      QV half{Q(d[0], 2), Q(d[1], 2), Q(d[2], 2)};
      Q step = is_lattice(half, centring) ? Q(1, 2) : Q(1);
      Q lambda = s[2] / Q(d[2]);
      if (n == 2) {
        Q r = lambda / step;
        lines[fx.str() + "," + fy.str() + " " + dstr(d)].insert(r.is_integer() ? "2" : "2_1");
        return;
      }
      std::array<int, 3> v = d[0] == 0 ? std::array<int, 3>{1, 0, 0} : std::array<int, 3>{0, 1, 0};
      std::array<int, 3> Wv{W[0][0] * v[0] + W[0][1] * v[1] + W[0][2] * v[2],
                            W[1][0] * v[0] + W[1][1] * v[1] + W[1][2] * v[2],
                            W[2][0] * v[0] + W[2][1] * v[1] + W[2][2] * v[2]};
      int turn = (v[1] * Wv[2] - v[2] * Wv[1]) * d[0] + (v[2] * Wv[0] - v[0] * Wv[2]) * d[1] +
                 (v[0] * Wv[1] - v[1] * Wv[0]) * d[2];
      Q jq = lambda / step * Q(3) * Q(turn > 0 ? 1 : -1);
      int j = static_cast<int>(((jq.floor() % 3) + 3) % 3);
      symbol = j == 0 ? "3" : "3_" + std::to_string(j);
    }
    lines[fx.str() + "," + fy.str() + " " + dstr(d)].insert(symbol);
  });
  Expected ex;
  for (const auto& [key, symbols] : lines) {
    // -3 stands for the 3 and the -1 on its line; otherwise one rotation or screw per line
    std::string top = symbols.count("-3") ? "-3" : *symbols.rbegin();
    ex.axes.insert(key + " " + top);
  }
  for (const auto& [key, glides] : planes) {
    // ITA 2016 Table 2.1.2.2 letters in the plane's lattice basis b0 (along the trace, in the drawing) and
    // b1 = r x b0 (rising out of it); e for two glides b0/2 and b1/2 and no mirror
    std::stringstream ks(key);
    std::string tracepart, normalpart;
    ks >> tracepart >> normalpart;
    int r[3];
    std::sscanf(normalpart.c_str(), "%d,%d,%d", &r[0], &r[1], &r[2]);
    int b0[3] = {r[1], -r[0], 0}, g0 = std::gcd(std::abs(b0[0]), std::abs(b0[1]));
    b0[0] /= g0, b0[1] /= g0;
    int b1[3] = {r[1] * b0[2] - r[2] * b0[1], r[2] * b0[0] - r[0] * b0[2], r[0] * b0[1] - r[1] * b0[0]};
    int g1 = std::gcd(std::gcd(std::abs(b1[0]), std::abs(b1[1])), std::abs(b1[2]));
    for (int& x : b1) x /= g1;
    std::set<char> letters;
    std::map<char, std::pair<bool, bool>> parts;  // letter -> (along b0, along b1)
    bool half0 = false, half1 = false;
    for (const QV& g : glides) {
      // g = alpha b0 + beta b1 (b0 and b1 are orthogonal in the cubic metric)
      Q n0(b0[0] * b0[0] + b0[1] * b0[1]), n1(b1[0] * b1[0] + b1[1] * b1[1] + b1[2] * b1[2]);
      Q alpha = (g[0] * Q(b0[0]) + g[1] * Q(b0[1])) / n0;
      Q beta = (g[0] * Q(b1[0]) + g[1] * Q(b1[1]) + g[2] * Q(b1[2])) / n1;
      Q a = fold(alpha), b = fold(beta);
      char letter = 'g';
      if (a.is_zero() && b.is_zero())
        letter = 'm';
      else if (a == Q(1, 2) && b.is_zero())
        letter = b0[0] == 0 ? 'b' : (b0[1] == 0 ? 'a' : 'g');
      else if (a == Q(1, 2) && b == Q(1, 2))
        letter = 'n';
      else if (a == Q(1, 4) && b == Q(1, 4))
        letter = 'd';
      letters.insert(letter);
      parts[letter] = {!a.is_zero(), !b.is_zero()};
      half0 = half0 || ((alpha - Q(1, 2)).is_integer() && beta.is_integer());
      half1 = half1 || (alpha.is_integer() && (beta - Q(1, 2)).is_integer());
    }
    char letter = letters.count('m') ? 'm' : (half0 && half1 ? 'e' : *letters.begin());
    std::string paint = "sgv-m";
    if (letter == 'e')
      paint = "sgv-glide-e";
    else if (letter == 'd')
      paint = "sgv-glide-d";
    else if (letter == 'n')
      paint = "sgv-glide-dashdot";
    else if (letter != 'm') {
      auto [along, rising] = parts[letter];
      paint = along && rising ? "sgv-glide-dashdot" : (rising ? "sgv-glide-dotted" : "sgv-glide-dashed");
    }
    ex.planes.insert(key + " " + std::string(1, letter) + " " + paint);
  }
  return ex;
}

// --- the SVG, read back ---

std::string prop(xmlNode* n, const char* name) {
  xmlChar* v = xmlGetProp(n, reinterpret_cast<const xmlChar*>(name));
  if (!v) return "";
  std::string s(reinterpret_cast<const char*>(v));
  xmlFree(v);
  return s;
}
bool named(xmlNode* n, const char* name) {
  return n->type == XML_ELEMENT_NODE && std::string(reinterpret_cast<const char*>(n->name)) == name;
}
std::vector<std::array<double, 2>> points_of(xmlNode* n) {
  std::vector<std::array<double, 2>> out;
  std::stringstream ss(prop(n, "points"));
  std::string pair;
  while (ss >> pair) {
    auto comma = pair.find(',');
    out.push_back({std::stod(pair.substr(0, comma)), std::stod(pair.substr(comma + 1))});
  }
  return out;
}
std::array<int, 3> parse_dir(const std::string& s) {
  std::array<int, 3> d{};
  std::sscanf(s.c_str(), "%d,%d,%d", &d[0], &d[1], &d[2]);
  if (d[2] < 0 || (d[2] == 0 && (d[1] < 0 || (d[1] == 0 && d[0] < 0)))) d = {-d[0], -d[1], -d[2]};
  return d;
}
Q nearest24(double x) {
  return Q(std::lround(x * 24), 24);
}

struct Found {
  std::set<std::string> axes, planes;
  int drawn_axes = 0, drawn_planes = 0;
  std::vector<std::string> errors;
};

Found read_svg(const std::string& svg) {
  Found f;
  xmlDoc* doc = xmlReadMemory(svg.data(), static_cast<int>(svg.size()), "d.svg", nullptr,
                              XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
  if (!doc) {
    f.errors.push_back("not well-formed");
    return f;
  }
  xmlNode* panel = nullptr;
  for (xmlNode* n = xmlDocGetRootElement(doc)->children; n; n = n->next)
    if (named(n, "g") && prop(n, "data-sgv-panel") == "symmetry-elements") panel = n;
  // the screen mapping from the cell outline: o, o + V, o + U + V, o + U
  std::array<double, 2> o{}, U{}, V{};
  for (xmlNode* g = panel ? panel->children : nullptr; g; g = g->next)
    if (named(g, "g") && prop(g, "data-sgv-role") == "cell")
      for (xmlNode* p = g->children; p; p = p->next)
        if (named(p, "polygon")) {
          auto pts = points_of(p);
          o = pts[0], V = {pts[1][0] - o[0], pts[1][1] - o[1]}, U = {pts[3][0] - o[0], pts[3][1] - o[1]};
        }
  const double det = U[0] * V[1] - U[1] * V[0];
  auto to_cell = [&](std::array<double, 2> s) {  // screen -> (x, y)
    double dx = s[0] - o[0], dy = s[1] - o[1];
    return std::array<double, 2>{(dx * V[1] - dy * V[0]) / det, (U[0] * dy - U[1] * dx) / det};
  };
  auto screen_dir = [&](double u, double v) {
    double x = u * U[0] + v * V[0], y = u * U[1] + v * V[1], n = std::hypot(x, y);
    return std::array<double, 2>{x / n, y / n};
  };
  for (xmlNode* g = panel ? panel->children : nullptr; g; g = g->next) {
    if (!named(g, "g") || prop(g, "data-sgv-direction").empty() || !g->children) continue;
    std::string kind = prop(g, "data-sgv-kind"), symbol = prop(g, "data-sgv-symbol");
    std::array<int, 3> d = parse_dir(prop(g, "data-sgv-direction"));
    if (kind == "rotation" || kind == "screw" || kind == "rotoinversion") {
      ++f.drawn_axes;
      // the dot: the smallest filled circle; the stroke: the first thin polyline, from the dot
      xmlNode *dot = nullptr, *stroke = nullptr;
      int blades = 0, open_circles = 0;
      for (xmlNode* p = g->children; p; p = p->next) {
        std::string cls = prop(p, "class");
        if (named(p, "circle") && cls == "sgv-filled") dot = p;
        if (named(p, "circle") && cls == "sgv-open") ++open_circles;
        if (named(p, "polyline") && cls == "sgv-thin" && !stroke) stroke = p;
        if (named(p, "polyline") && cls == "sgv-blade") ++blades;
      }
      if (!dot || !stroke) {
        f.errors.push_back(symbol + " " + dstr(d) + ": no dot or no stroke");
        continue;
      }
      auto xy = to_cell({std::stod(prop(dot, "cx")), std::stod(prop(dot, "cy"))});
      auto sp = points_of(stroke);
      std::array<double, 2> want = screen_dir(d[0], d[1]);
      double sx = sp[1][0] - sp[0][0], sy = sp[1][1] - sp[0][1], sn = std::hypot(sx, sy);
      if (std::hypot(sp[0][0] - std::stod(prop(dot, "cx")), sp[0][1] - std::stod(prop(dot, "cy"))) > 0.02 ||
          std::abs(sx / sn - want[0]) > 1e-3 || std::abs(sy / sn - want[1]) > 1e-3)
        f.errors.push_back(symbol + " " + dstr(d) + ": the stroke does not run from the dot towards z > 0");
      int n = symbol[0] == '-' ? symbol[1] - '0' : symbol[0] - '0';
      int want_blades = symbol.size() > 2 && symbol[0] != '-' ? n : 0;
      if (blades != want_blades || open_circles != (symbol[0] == '-' ? 1 : 0))
        f.errors.push_back(symbol + " " + dstr(d) + ": " + std::to_string(blades) + " blades, " +
                           std::to_string(open_circles) + " open circles");
      f.axes.insert(nearest24(xy[0]).str() + "," + nearest24(xy[1]).str() + " " + dstr(d) + " " + symbol);
    } else if (kind == "mirror" || kind == "glide") {
      ++f.drawn_planes;
      // every stroke: parallel to one line r0 x + r1 y = c on z = 0, set off to the side where the plane
      // (normal d) rises; the line is read from the strokes
      std::set<std::string> classes, lines;
      for (xmlNode* p = g->children; p; p = p->next) {
        if (!named(p, "polyline")) continue;
        classes.insert(prop(p, "class"));
        auto pts = points_of(p);
        // the stroke's middle moved back across the offset onto the trace
        std::array<double, 2> mid{(pts[0][0] + pts[1][0]) / 2, (pts[0][1] + pts[1][1]) / 2};
        double rr = d[0] * d[0] + d[1] * d[1];
        std::array<double, 2> rise = screen_dir(-d[2] * d[0] / rr, -d[2] * d[1] / rr);
        // back across the documented offset onto the trace: d0 x + d1 y there is a multiple of 1/24
        const double best = scene::kInclinedPlaneOffset;
        auto on = to_cell({mid[0] - rise[0] * best, mid[1] - rise[1] * best});
        double val = d[0] * on[0] + d[1] * on[1];
        std::array<double, 2> along{pts[1][0] - pts[0][0], pts[1][1] - pts[0][1]};
        std::array<double, 2> trace_dir = screen_dir(d[1], -d[0]);
        double cross = along[0] * trace_dir[1] - along[1] * trace_dir[0];
        if (std::abs(val * 24 - std::round(val * 24)) > 2e-3 ||
            std::abs(cross) > 1e-2 * std::hypot(along[0], along[1])) {
          f.errors.push_back(symbol + " " + dstr(d) + ": a stroke off its trace");
          continue;
        }
        Q trace_value = nearest24(val);
        int g01 = std::gcd(std::abs(d[0]), std::abs(d[1]));
        int s = d[0] < 0 || (d[0] == 0 && d[1] < 0) ? -1 : 1;
        lines.insert(std::to_string(s * d[0] / g01) + "," + std::to_string(s * d[1] / g01) + "," +
                     (trace_value * Q(s) / Q(g01)).str());
      }
      if (lines.size() != 1 || classes.size() != 1) {
        f.errors.push_back(symbol + " " + dstr(d) + ": strokes on " + std::to_string(lines.size()) +
                           " lines in " + std::to_string(classes.size()) + " styles");
        continue;
      }
      f.planes.insert(*lines.begin() + " " + dstr(d) + " " + symbol + " " + *classes.begin());
    }
  }
  xmlFreeDoc(doc);
  return f;
}

std::string join(const std::set<std::string>& s) {
  std::string out;
  for (const auto& x : s) out += "\n  " + x;
  return out;
}

TEST(SvgInclined, CubicGroupsAlongCMatchAnIndependentEnumeration) {
  int axes = 0, planes = 0;
  for (int number = 195; number <= 230; ++number) {
    int hall = standard_hall_number(number);
    ASSERT_EQ(spg_get_spacegroup_type(hall).number, number);
    SpaceGroup g = make_space_group(hall);
    Found f = read_svg(exporters::to_svg(scene::build_diagram(scene::diagram_input(g), 'c')));
    Expected ex = expected_inclined(hall);
    EXPECT_TRUE(f.errors.empty()) << "No. " << number << ":" << join({f.errors.begin(), f.errors.end()});
    EXPECT_EQ(f.axes, ex.axes) << "No. " << number << " inclined axes\nSVG:" << join(f.axes)
                               << "\nexpected:" << join(ex.axes);
    EXPECT_EQ(f.planes, ex.planes) << "No. " << number << " inclined planes\nSVG:" << join(f.planes)
                                   << "\nexpected:" << join(ex.planes);
    // each drawn once
    EXPECT_EQ(f.drawn_axes, static_cast<int>(f.axes.size())) << "No. " << number;
    EXPECT_EQ(f.drawn_planes, static_cast<int>(f.planes.size())) << "No. " << number;
    axes += f.drawn_axes, planes += f.drawn_planes;
  }
  // the classes with inclined planes (-43m, m-3m: Nos. 215-230) have them; every cubic group has 3-folds
  EXPECT_GT(planes, 0);
  EXPECT_GT(axes, 36 * 4);
}

}  // namespace
}  // namespace sgv
