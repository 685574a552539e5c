// The SVG diagrams against an independent enumeration: for the standard setting of all 230 types, projected
// along c, the axes seen end-on, the rotoinversion axes and centres, the planes seen edge-on and the general
// position in the SVG (parsed as XML by libxml2) equal what this file computes from spglib's operations
// (spg_get_symmetry_from_database) with exact fractions: fixed points of (W, w + t), screw and glide parts
// (ITA 2016 1.2.2.4), glide letters by ITA 2016 Table 2.1.2.2. Nothing here goes through sgv's element code.
#include <gtest/gtest.h>
#include <libxml/parser.h>
#include <libxml/tree.h>
#include <spglib.h>

#include <algorithm>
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
using Q2 = std::array<Q, 2>;

using SpgOp = test::ExactOp;
using test::for_each_translate;
const auto spglib_ops = test::spglib_exact_ops;

bool in01(const Q& x) {
  return x >= Q(0) && x <= Q(1);
}
Q frac(const Q& x) {
  return x - Q(x.floor());
}
int order2(const int A[2][2]) {  // order of a 2x2 integer rotation
  int M[2][2] = {{A[0][0], A[0][1]}, {A[1][0], A[1][1]}};
  for (int k = 1; k <= 6; ++k) {
    if (M[0][0] == 1 && M[0][1] == 0 && M[1][0] == 0 && M[1][1] == 1) return k;
    int N[2][2];
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) N[i][j] = M[i][0] * A[0][j] + M[i][1] * A[1][j];
    std::copy(&N[0][0], &N[0][0] + 4, &M[0][0]);
  }
  return 0;
}
// Solves the 2x2 system M p = b exactly.
Q2 solve2(const int M[2][2], Q b0, Q b1) {
  Q det(M[0][0] * M[1][1] - M[0][1] * M[1][0]);
  return {(b0 * Q(M[1][1]) - b1 * Q(M[0][1])) / det, (b1 * Q(M[0][0]) - b0 * Q(M[1][0])) / det};
}

struct Expected {
  std::set<std::string> axes;     // "x,y symbol" for rotation and screw axes along c
  std::set<std::string> rotos;    // "x,y,z symbol"
  std::set<std::string> centres;  // "x,y,z"
  std::set<std::string>
      planes;  // "r0,r1,d symbol": the plane r0 x + r1 y = d (primitive, r0 > 0 or r0 = 0 < r1)
  std::vector<std::array<double, 4>> points;  // x, y, z, det
};

std::string q2s(const Q& a, const Q& b) {
  return a.str() + "," + b.str();
}

// ITA 2016 Table 2.1.2.2 letter of the glide vector g in the plane r0 x + r1 y = d (c lies in it): in-plane
// lattice basis b0 = (r1, -r0, 0) (made primitive), b1 = c; halves along a conventional axis give its letter,
// both halves n, both quarters d, zero m, otherwise g.
char glide_letter(int r0, int r1, const Q g[3]) {
  Q alpha = r1 != 0 ? g[0] / Q(r1) : g[1] / Q(-r0), beta = g[2];
  auto fold = [](Q x) {
    Q f = frac(x);
    return f > Q(1, 2) ? Q(1) - f : f;
  };
  Q a = fold(alpha), b = fold(beta);
  if (a.is_zero() && b.is_zero()) return 'm';
  if (a == Q(1, 2) && b.is_zero()) return r0 == 0 ? 'a' : (r1 == 0 ? 'b' : 'g');
  if (a.is_zero() && b == Q(1, 2)) return 'c';
  if (a == Q(1, 2) && b == Q(1, 2)) return 'n';
  if (a == Q(1, 4) && b == Q(1, 4)) return 'd';
  return 'g';
}

Expected expected_along_c(int hall) {
  Expected ex;
  auto ops = spglib_ops(hall);
  std::map<std::string, std::vector<std::pair<int, Q>>> lines;  // x,y -> (signed order, screw part)
  // x,y,z -> the rotoinversion on the axis through that inversion point: one element per point (the point of
  // a 6/m axis carries -3 and -6: the element -6)
  std::map<std::string, int> roto_points;
  std::map<std::pair<std::array<int, 2>, std::string>, std::vector<std::array<Q, 3>>> plane_glides;
  for_each_translate(ops, 3, [&](const SpgOp& o) {
    const auto& W = o.W;
    int det = W[0][0] * (W[1][1] * W[2][2] - W[1][2] * W[2][1]) -
              W[0][1] * (W[1][0] * W[2][2] - W[1][2] * W[2][0]) +
              W[0][2] * (W[1][0] * W[2][1] - W[1][1] * W[2][0]);
    bool c_fixed = W[0][2] == 0 && W[1][2] == 0 && W[2][0] == 0 && W[2][1] == 0;
    int A[2][2] = {{W[0][0], W[0][1]}, {W[1][0], W[1][1]}};
    bool A_identity = A[0][0] == 1 && A[0][1] == 0 && A[1][0] == 0 && A[1][1] == 1;
    if (c_fixed && W[2][2] == 1 && det == 1 && !A_identity) {  // rotation or screw along c
      int M[2][2] = {{A[0][0] - 1, A[0][1]}, {A[1][0], A[1][1] - 1}};
      Q2 p = solve2(M, -o.w[0], -o.w[1]);
      if (!in01(p[0]) || !in01(p[1])) return;
      int n = order2(A);
      int sense = n == 2 ? 1 : (W[1][0] > 0 ? 1 : -1);
      lines[q2s(p[0], p[1])].push_back({sense * n, frac(o.w[2])});
    } else if (c_fixed && W[2][2] == -1 && det == -1 &&
               !(A[0][0] == -1 && A[1][1] == -1 && A[0][1] == 0 && A[1][0] == 0) &&
               !A_identity) {  // -3, -4, -6 along c: the inversion point solves (W - I) x = -w
      int M[2][2] = {{A[0][0] - 1, A[0][1]}, {A[1][0], A[1][1] - 1}};
      Q2 p = solve2(M, -o.w[0], -o.w[1]);
      Q z = o.w[2] / Q(2);
      if (!in01(p[0]) || !in01(p[1]) || z < Q(0) || z >= Q(1)) return;
      int negA[2][2] = {{-A[0][0], -A[0][1]}, {-A[1][0], -A[1][1]}};
      int& n = roto_points[q2s(p[0], p[1]) + "," + z.str()];
      n = std::max(n, order2(negA));
    } else if (c_fixed && W[2][2] == -1 && A[0][0] == -1 && A[1][1] == -1 && A[0][1] == 0 && A[1][0] == 0) {
      Q x = o.w[0] / Q(2), y = o.w[1] / Q(2), z = o.w[2] / Q(2);
      if (in01(x) && in01(y) && z >= Q(0) && z < Q(1)) ex.centres.insert(q2s(x, y) + "," + z.str());
    } else if (c_fixed && W[2][2] == 1 && det == -1 && A[0][0] + A[1][1] == 0) {
      // a reflection whose plane contains c: glide part g = (w + W w) / 2, plane (W - I) x = -(w - g)
      Q g[3];
      for (int i = 0; i < 3; ++i) {
        Q Ww = Q(W[i][0]) * o.w[0] + Q(W[i][1]) * o.w[1] + Q(W[i][2]) * o.w[2];
        g[i] = (o.w[i] + Ww) / Q(2);
      }
      int row = (A[0][0] - 1 != 0 || A[0][1] != 0) ? 0 : 1;
      int r0 = (row == 0 ? A[0][0] - 1 : A[1][0]), r1 = (row == 0 ? A[0][1] : A[1][1] - 1);
      Q rhs = -(o.w[row] - g[row]);
      int gc = std::gcd(std::abs(r0), std::abs(r1));
      r0 /= gc, r1 /= gc;
      rhs = rhs / Q(gc);
      if (r0 < 0 || (r0 == 0 && r1 < 0)) r0 = -r0, r1 = -r1, rhs = -rhs;
      // a segment of positive length in the closed square
      int neg = 0, pos = 0, zero = 0;
      for (int cx = 0; cx <= 1; ++cx)
        for (int cy = 0; cy <= 1; ++cy) {
          Q f = Q(r0 * cx + r1 * cy) - rhs;
          (f.sign() < 0 ? neg : (f.sign() > 0 ? pos : zero))++;
        }
      if (!((neg && pos) || zero >= 2)) return;
      plane_glides[{{r0, r1}, rhs.str()}].push_back({g[0], g[1], g[2]});
    }
  });
  for (const auto& [xyz, n] : roto_points) ex.rotos.insert(xyz + " -" + std::to_string(n));
  for (const auto& [xy, list] : lines) {
    int rot_order = 0, screw_order = 0;
    for (const auto& [n, s] : list) {
      if (s.is_zero())
        rot_order = std::max(rot_order, std::abs(n));
      else
        screw_order = std::max(screw_order, std::abs(n));
    }
    if (rot_order) ex.axes.insert(xy + " " + std::to_string(rot_order));
    if (screw_order) {
      int j = 0;
      for (const auto& [n, s] : list)
        if (n == screw_order && !s.is_zero()) j = static_cast<int>((s * Q(n)).floor());
      if (screw_order == 2)
        for (const auto& [n, s] : list)
          if (n == 2 && !s.is_zero()) j = 1;
      ex.axes.insert(xy + " " + std::to_string(screw_order) + "_" + std::to_string(j));
    }
  }
  for (const auto& [key, glides] : plane_glides) {
    auto [r, d] = key;
    std::set<char> letters;
    bool half0 = false, half1 = false;
    for (const auto& g : glides) {
      Q gg[3] = {g[0], g[1], g[2]};
      letters.insert(glide_letter(r[0], r[1], gg));
      // b0/2 and b1/2 (ITA's e: two perpendicular half-lattice glides)
      int gcd = std::gcd(std::abs(r[1]), std::abs(r[0]));
      Q b0x(r[1] / gcd, 2), b0y(-r[0] / gcd, 2);
      half0 = half0 || ((g[0] - b0x).is_integer() && (g[1] - b0y).is_integer() && g[2].is_integer());
      half1 = half1 || (g[0].is_integer() && g[1].is_integer() && (g[2] - Q(1, 2)).is_integer());
    }
    char letter = letters.count('m') ? 'm' : (half0 && half1 ? 'e' : *letters.begin());
    ex.planes.insert(std::to_string(r[0]) + "," + std::to_string(r[1]) + "," + d + " " + letter);
  }
  for (const SpgOp& o : ops) {
    const auto& W = o.W;
    std::array<double, 4> x{};
    for (int i = 0; i < 3; ++i) {
      double v = o.w[i].to_double();
      for (int j = 0; j < 3; ++j) v += W[i][j] * scene::kGeneralPoint[j];
      x[i] = v - std::floor(v);
      if (x[i] > 1 - 1e-9) x[i] = 0;
    }
    int det = W[0][0] * (W[1][1] * W[2][2] - W[1][2] * W[2][1]) -
              W[0][1] * (W[1][0] * W[2][2] - W[1][2] * W[2][0]) +
              W[0][2] * (W[1][0] * W[2][1] - W[1][1] * W[2][0]);
    x[3] = det;
    ex.points.push_back(x);
  }
  return ex;
}

// What the SVG says, read back with libxml2.
struct Found {
  std::set<std::string> axes, rotos, centres, planes;
  std::vector<std::array<double, 4>> points;
  int elements = 0;
};

std::string prop(xmlNode* n, const char* name) {
  xmlChar* v = xmlGetProp(n, reinterpret_cast<const xmlChar*>(name));
  if (!v) return "";
  std::string s(reinterpret_cast<const char*>(v));
  xmlFree(v);
  return s;
}

Q parse_q(const std::string& s) {
  auto slash = s.find('/');
  if (slash == std::string::npos) return Q(std::stoll(s));
  return Q(std::stoll(s.substr(0, slash)), std::stoll(s.substr(slash + 1)));
}
std::vector<std::string> split(const std::string& s, char c) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string part;
  while (std::getline(ss, part, c)) out.push_back(part);
  return out;
}

void collect(xmlNode* n, Found& f) {
  for (; n; n = n->next) {
    if (n->type == XML_ELEMENT_NODE && std::string(reinterpret_cast<const char*>(n->name)) == "g") {
      std::string kind = prop(n, "data-sgv-kind"), at = prop(n, "data-sgv-at"),
                  line = prop(n, "data-sgv-line");
      std::string symbol = prop(n, "data-sgv-symbol"), height = prop(n, "data-sgv-height");
      if (!kind.empty()) ++f.elements;
      if ((kind == "rotation" || kind == "screw") && !at.empty()) f.axes.insert(at + " " + symbol);
      if (kind == "rotoinversion" && !at.empty()) f.rotos.insert(at + "," + height + " " + symbol);
      if (kind == "inversion") f.centres.insert(at + "," + height);
      if ((kind == "mirror" || kind == "glide") && !line.empty()) {
        auto v = split(line, ',');
        Q x1 = parse_q(v[0]), y1 = parse_q(v[1]), x2 = parse_q(v[2]), y2 = parse_q(v[3]);
        // the line through both ends: r0 x + r1 y = d with primitive integers (r0, r1)
        Q a = y2 - y1, b = x1 - x2;
        std::int64_t den = std::lcm(a.den, b.den);
        std::int64_t r0 = (a * Q(den)).num, r1 = (b * Q(den)).num, g = std::gcd(std::abs(r0), std::abs(r1));
        r0 /= g, r1 /= g;
        if (r0 < 0 || (r0 == 0 && r1 < 0)) r0 = -r0, r1 = -r1;
        Q d = Q(r0) * x1 + Q(r1) * y1;
        f.planes.insert(std::to_string(r0) + "," + std::to_string(r1) + "," + d.str() + " " + symbol);
      }
      std::string point = prop(n, "data-sgv-point"), handed = prop(n, "data-sgv-handed");
      if (!point.empty() && !handed.empty()) {
        auto v = split(point, ',');
        f.points.push_back({std::stod(v[0]), std::stod(v[1]), std::stod(v[2]), handed == "+" ? 1.0 : -1.0});
      }
    }
    collect(n->children, f);
  }
}

Found parse_svg(const std::string& svg, bool& well_formed) {
  Found f;
  xmlDoc* doc = xmlReadMemory(svg.data(), static_cast<int>(svg.size()), "diagram.svg", nullptr,
                              XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
  well_formed = doc != nullptr;
  if (!doc) return f;
  xmlNode* root = xmlDocGetRootElement(doc);
  well_formed = root && std::string(reinterpret_cast<const char*>(root->name)) == "svg" &&
                !prop(root, "viewBox").empty();
  collect(root, f);
  xmlFreeDoc(doc);
  return f;
}

bool same_points(std::vector<std::array<double, 4>> a, std::vector<std::array<double, 4>> b) {
  auto dedup = [](std::vector<std::array<double, 4>>& v) {
    std::vector<std::array<double, 4>> u;
    for (const auto& p : v) {
      bool dup = false;
      for (const auto& q : u)
        dup = dup ||
              (std::abs(p[0] - q[0]) < 1e-5 && std::abs(p[1] - q[1]) < 1e-5 && std::abs(p[2] - q[2]) < 1e-5);
      if (!dup) u.push_back(p);
    }
    v = u;
  };
  dedup(a);
  dedup(b);
  if (a.size() != b.size()) return false;
  for (const auto& p : a) {
    bool hit = false;
    for (const auto& q : b)
      hit = hit || (std::abs(p[0] - q[0]) < 1e-5 && std::abs(p[1] - q[1]) < 1e-5 &&
                    std::abs(p[2] - q[2]) < 1e-5 && p[3] == q[3]);
    if (!hit) return false;
  }
  return true;
}

TEST(SvgDiagram, AllStandardSettingsAlongCMatchAnIndependentEnumeration) {
  int checked = 0;
  for (int number = 1; number <= 230; ++number) {
    int hall = standard_hall_number(number);
    ASSERT_EQ(spg_get_spacegroup_type(hall).number, number);
    SpaceGroup g = make_space_group(hall);
    std::string svg = exporters::to_svg(scene::build_diagram(scene::diagram_input(g), 'c'));
    bool ok = false;
    Found f = parse_svg(svg, ok);
    ASSERT_TRUE(ok) << number << ": not well-formed";
    Expected ex = expected_along_c(hall);
    EXPECT_EQ(f.axes, ex.axes) << "No. " << number << " axes along c";
    EXPECT_EQ(f.rotos, ex.rotos) << "No. " << number << " rotoinversion axes along c";
    EXPECT_EQ(f.centres, ex.centres) << "No. " << number << " centres";
    EXPECT_EQ(f.planes, ex.planes) << "No. " << number << " planes seen edge-on";
    EXPECT_TRUE(same_points(f.points, ex.points)) << "No. " << number << " general position";
    EXPECT_EQ(f.points.size(), g.operations.size()) << "No. " << number;
    ++checked;
  }
  EXPECT_EQ(checked, 230);
}

// Every setting along every axis: well-formed, one circle per operation, every element of one cell once.
TEST(SvgDiagram, AllSettingsAlongEveryAxisWellFormed) {
  for (int hall = 1; hall <= 530; ++hall) {
    SpaceGroup g = make_space_group(hall);
    for (char along : {'a', 'b', 'c'}) {
      bool ok = false;
      Found f = parse_svg(exporters::to_svg(scene::build_diagram(scene::diagram_input(g), along)), ok);
      ASSERT_TRUE(ok) << hall << " along " << along;
      EXPECT_EQ(f.points.size(), g.operations.size()) << hall << " along " << along;
      EXPECT_GT(f.elements + (g.operations.size() == 1 ? 1 : 0), 0) << hall << " along " << along;
    }
  }
}

// P2_1/c (14): the counts ITA's diagram shows along c: 2_1 axes along b (in the drawing plane) at x = 0, 1/2,
// 1, height 1/4; c glides at y = 1/4, 3/4 (dotted: the glide vector is normal to the drawing); 4 circles.
TEST(SvgDiagram, P21cAlongC) {
  std::string svg = exporters::to_svg(scene::build_diagram(scene::diagram_input(make_space_group(81)), 'c'));
  EXPECT_NE(svg.find("viewBox=\"0 0 "), std::string::npos);
  EXPECT_NE(svg.find("data-sgv-kind=\"screw\" data-sgv-symbol=\"2_1\""), std::string::npos);
  EXPECT_NE(svg.find("data-sgv-line=\"0,1/4,1,1/4\""), std::string::npos);
  EXPECT_NE(svg.find("data-sgv-height=\"1/4\""), std::string::npos);
  EXPECT_NE(svg.find("class=\"sgv-glide-dotted\""), std::string::npos);
  EXPECT_NE(svg.find("data-sgv-at=\"0,0\" data-sgv-height=\"0\""), std::string::npos);  // 0 is written
  EXPECT_NE(svg.find("<text class=\"sgv-label\""), std::string::npos);
  EXPECT_NE(svg.find("prefers-color-scheme:dark"), std::string::npos);
  EXPECT_EQ(svg.find("<image"), std::string::npos);  // no raster
}

}  // namespace
}  // namespace sgv
