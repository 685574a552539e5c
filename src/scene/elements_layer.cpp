// Symmetry elements meeting the displayed cells (sgv/symmetry/elements.hpp), drawn after ITA's graphical
// symbols (ITA 2016 tables 2.1.2.2-2.1.2.7; shared/reference/ita-graphics.md) in the Jmol palette: planes as
// translucent double-sided polygons clipped to the box with their glide vectors as double-headed arrows of
// the glide vector; rotation axes as rods with end symbols (lens, triangle, square, hexagon) and an arc of
// their rotation angle (seed Fig. 4 right: "angles indicated by colours and arc segments"); screw axes with
// winged symbols and a helix of the screw's pitch and hand; inversion centres as small spheres; rotoinversion
// axes with their symbol
// (-3 triangle + circle, -4 square + lens, -6 hexagon + triangle) and a sphere at the inversion point.
#include <cmath>
#include <cstdio>
#include <numbers>

#include "context.hpp"
#include "motion.hpp"
#include "sgv/scene/meshes.hpp"
#include "sgv/symmetry/elements.hpp"

namespace sgv::scene::detail {

namespace {

constexpr double kPi = std::numbers::pi;

V3 to_v3(const RVec3& r) {
  return {r[0].to_double(), r[1].to_double(), r[2].to_double()};
}

std::string fmt(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", x);
  return buf;
}

Transform placed(const V3& p, const V3& up, double scale = 1.0) {
  Transform tr;
  tr.translation = p;
  tr.rotation = geom::quat_from_matrix(geom::frame_y_to(geom::normalized(up)));
  tr.scale = {scale, scale, scale};
  return tr;
}

// Shortest lattice translation along the integer direction u, as a fraction of u (centring included).
double lattice_fraction(const IVec3& u, const std::vector<Op>& centring) {
  double best = 1.0;
  for (const Op& c : centring)
    for (int k = 1; k < 12; ++k) {
      double f = k / 12.0;
      bool ok = true;
      for (int i = 0; i < 3 && ok; ++i) {
        double d = f * u[i] - double(c.tran[i]) / kDen;
        ok = std::fabs(d - std::round(d)) < 1e-9;
      }
      if (ok && f < best) best = f;
    }
  return best;
}

// In a magnetic group an element is primed when its first operation occurs only with time reversal.
bool is_primed(const Context& ctx, const SymmetryElement& e) {
  return ctx.options.magnetic && !e.operations.empty() &&
         ctx.options.magnetic->primed.count(e.operations[0].op.wrapped()) > 0;
}
// The element node's extras: its ITA symbol, location and operations (the page plays those when the element
// is clicked), as xyz triplets with the translations the element carries (not wrapped), and their ITA
// symbols ("4+(0,0,1/4) 1/4,0,z"), for tooltips; in a magnetic group `primed` and the symbol primed ("m'",
// "2_1'").
nlohmann::json element_extras(const Context& ctx, const SymmetryElement& e) {
  nlohmann::json ops = nlohmann::json::array(), ita = nlohmann::json::array();
  for (const auto& o : e.operations) {
    ops.push_back(o.op.triplet());
    ita.push_back(o.ita);
  }
  // Member by member with moves (an initializer list would copy the arrays of strings).
  nlohmann::json j = nlohmann::json::object();
  j["symbol"] = e.symbol;
  j["location"] = e.location.text;
  j["operations"] = std::move(ops);
  j["ita"] = std::move(ita);
  if (ctx.options.magnetic) {
    j["primed"] = is_primed(ctx, e);
    if (is_primed(ctx, e)) j["symbol"] = e.symbol + "'";
  }
  return j;
}
// A primed element's material: its palette colour in a darker shade (Context::material, docs/magnetic.md).
std::string primed(const Context& ctx, const SymmetryElement& e, const std::string& material) {
  return is_primed(ctx, e) ? material + kPrimedSuffix : material;
}

// A rod group's elements are cut to its cylinder (the prism's corners are outside the drawing).
std::vector<V3> rod_clipped(const Context& ctx, const std::vector<V3>& polygon) {
  if (ctx.rod_extent <= 0) return polygon;
  return clip_to_cylinder(ctx.to_scene(V3{0, 0, 0}), ctx.rod_axis(), ctx.rod_extent, polygon);
}

void add_plane(Context& ctx, const SymmetryElement& e) {
  Layer layer = e.kind == ElementKind::Mirror ? Layer::Mirrors : Layer::Glides;
  if (!ctx.has_layer(layer)) return;
  std::vector<V3> corners;
  for (const auto& r : e.clip) corners.push_back(ctx.to_scene(to_v3(r)));
  std::vector<Vec3d> pts;
  V3 c{0, 0, 0};
  for (const V3& p : rod_clipped(ctx, corners)) {
    pts.push_back(p);
    c = c + p;
  }
  if (pts.size() < 3) return;
  c = (1.0 / pts.size()) * c;
  std::string mat = primed(ctx, e, e.kind == ElementKind::Mirror ? "mirror m" : "glide " + e.symbol);
  int mesh = ctx.mesh("plane " + e.label, [&] { return polygon_mesh("", ctx.material(mat), pts); });
  int node = ctx.add_node(e.label, ctx.layer(layer), {}, mesh);
  ctx.scene.nodes[node].extras["sgv"] = element_extras(ctx, e);
  // Glide vectors (seed Fig. 2 right: red vectors for the glide motion), one per glide on the plane.
  int k = 0;
  for (const auto& op : e.operations) {
    if (op.glide == 'm' || op.glide == 0) continue;
    V3 g = geom::mul(ctx.M, to_v3(op.intrinsic));
    double len = geom::norm(g);
    if (len < 1e-9) continue;
    std::string key = "double arrow glide " + fmt(len);
    int arrow = ctx.mesh(
        key, [&] { return double_arrow_mesh("", ctx.material("glide vector"), len, ctx.rod_radius); });
    ctx.add_node(e.label + " vector " + std::to_string(++k), node, placed(c, g), arrow);
  }
}

void add_axis(Context& ctx, const SymmetryElement& e, const std::vector<Op>& centring) {
  bool roto = e.kind == ElementKind::Rotoinversion;
  Layer layer =
      roto ? Layer::Rotoinversions : (e.kind == ElementKind::Screw ? Layer::Screws : Layer::Rotations);
  if (!ctx.has_layer(layer) || e.clip.size() < 2) return;
  V3 p0 = ctx.to_scene(to_v3(e.clip[0])), p1 = ctx.to_scene(to_v3(e.clip[1]));
  if (ctx.rod_extent > 0 &&
      !clip_to_cylinder(ctx.to_scene(V3{0, 0, 0}), ctx.rod_axis(), ctx.rod_extent, p0, p1))
    return;
  V3 d = p1 - p0;
  double len = geom::norm(d);
  if (len < 1e-9) return;
  int n = std::abs(e.order);
  if (roto && !e.symbol.empty() && e.symbol[0] == '-') n = std::abs(std::stoi(e.symbol));
  // Screw n_j: hand and pitch of the minimal screw motion (right-handed for j < n/2, left for j > n/2).
  int j = 0, hand = 0;
  if (e.kind == ElementKind::Screw) {
    auto us = e.symbol.find('_');
    if (us != std::string::npos) j = std::stoi(e.symbol.substr(us + 1));
    hand = 2 * j < n ? 1 : (2 * j > n ? -1 : 0);
  }
  std::string mat = roto ? "rotoinversion -" + std::to_string(n)
                         : (e.kind == ElementKind::Screw ? (hand > 0   ? "screw right"
                                                            : hand < 0 ? "screw left"
                                                                       : "screw neutral")
                                                         : "axis " + std::to_string(n));
  mat = primed(ctx, e, mat);
  if (roto && n != 3 && n != 4 && n != 6) return;
  if (!roto && n != 2 && n != 3 && n != 4 && n != 6) return;
  int node = ctx.add_node(e.label, ctx.layer(layer));
  ctx.scene.nodes[node].extras["sgv"] = element_extras(ctx, e);
  // The rod.
  int rod = ctx.mesh("rod " + mat, [&] { return cylinder_mesh("", ctx.material(mat), 10); });
  Transform tr = placed(p0, d);
  double r = ctx.rod_radius * (roto ? 0.8 : 1.0);
  tr.scale = {r, len, r};
  ctx.add_node(e.label + " rod", node, tr, rod);
  // End symbols at both ends (seen end-on as in ITA's diagrams).
  double sr = ctx.rod_radius * 5, thick = ctx.rod_radius * 0.8;
  int wings = e.kind == ElementKind::Screw ? (hand < 0 ? -1 : 1) : 0;
  SymbolShape shape = symbol_shape_for_order(n);
  std::string skey =
      "symbol " + mat + " " + std::to_string(n) + (wings ? (wings > 0 ? " wings+" : " wings-") : "");
  int plate =
      ctx.mesh(skey, [&] { return symbol_plate_mesh("", ctx.material(mat), shape, sr, thick, wings); });
  // Inner marks: 4_2, 6_2, 6_4 a lens; 6_3 a triangle; -3 a circle; -4 a lens; -6 a triangle.
  int inner = -1;
  SymbolShape inner_shape = SymbolShape::Circle;
  bool has_inner = false;
  if (roto) {
    has_inner = true;
    inner_shape = n == 3 ? SymbolShape::Circle : n == 4 ? SymbolShape::Lens : SymbolShape::Triangle;
  } else if (e.kind == ElementKind::Screw && ((n == 4 && j == 2) || (n == 6 && (j == 2 || j == 4)))) {
    has_inner = true;
    inner_shape = SymbolShape::Lens;
  } else if (e.kind == ElementKind::Screw && n == 6 && j == 3) {
    has_inner = true;
    inner_shape = SymbolShape::Triangle;
  }
  if (has_inner) {
    double ir = sr * (inner_shape == SymbolShape::Circle ? 0.3 : 0.5);
    inner = ctx.mesh("symbol inner " + std::to_string(int(inner_shape)), [&] {
      return symbol_plate_mesh("", ctx.material("symbol inner"), inner_shape, ir, thick * 1.6, 0);
    });
  }
  const V3 ends[2] = {p0, p1};
  for (int k = 0; k < 2; ++k) {
    int s = ctx.add_node(e.label + (k ? " symbol end" : " symbol start"), node, placed(ends[k], d), plate);
    if (inner >= 0) ctx.add_node(e.label + (k ? " inner end" : " inner start"), s, {}, inner);
  }
  V3 mid = 0.5 * (p0 + p1);
  if (e.kind == ElementKind::Rotation) {
    // The rotation angle 360/n as a coloured arc around the axis.
    int arc = ctx.mesh("arc " + std::to_string(n) + (is_primed(ctx, e) ? kPrimedSuffix : ""), [&] {
      return arc_mesh("", ctx.material(mat), ctx.rod_radius * 7, 2 * kPi / n, ctx.rod_radius * 0.6);
    });
    ctx.add_node(e.label + " arc", node, placed(mid, d), arc);
  }
  if (e.kind == ElementKind::Screw && n > 0) {
    const IVec3& u = e.operations.front().axis;  // an integer lattice direction (not in 24ths)
    double period = lattice_fraction(u, centring) *
                    geom::norm(geom::mul(ctx.M, V3{double(u[0]), double(u[1]), double(u[2])}));
    double pitch = std::max(1, std::min(j, n - j)) * period;
    // A rod group's screw axis is the rod's: its helix is the one its powers move the general element on,
    // through the element's foot (radius its distance from the axis, phased to pass through it).
    double radius = ctx.rod_radius * 4, tube = ctx.rod_radius * 0.5;
    Transform tr = placed(p0, d);
    if (ctx.rod_extent > 0) {
      const V3 u = geom::normalized(d), w = ctx.motif_foot - p0;
      const V3 across = w - geom::dot(w, u) * u;
      radius = geom::norm(across);
      tube = ctx.rod_radius * 1.2;
      const M3 frame = geom::frame_y_to(u);
      const V3 local = geom::mul(geom::transpose(frame), w);  // the foot in the helix's frame
      const double turn = hand < 0 ? -1 : 1;
      const double delta = std::atan2(-local[2], local[0]) - turn * 2 * kPi * local[1] / pitch;
      const M3 spin{
          {{std::cos(delta), 0, std::sin(delta)}, {0, 1, 0}, {-std::sin(delta), 0, std::cos(delta)}}};
      tr.rotation = geom::quat_from_matrix(geom::mul(frame, spin));
    }
    std::string hkey = "helix " + fmt(pitch) + " " + fmt(len) + " " + fmt(radius) +
                       (hand < 0 ? " left" : " right") + (is_primed(ctx, e) ? kPrimedSuffix : "");
    int helix = ctx.mesh(
        hkey, [&] { return helix_mesh("", ctx.material(mat), radius, pitch, len, hand < 0 ? -1 : 1, tube); });
    ctx.add_node(e.label + " helix", node, tr, helix);
  }
  if (roto && !e.location.text.empty()) {
    V3 ip = ctx.to_scene(to_v3(e.location.point));
    int ball = ctx.mesh("sphere " + mat, [&] { return sphere_mesh("", ctx.material(mat), 1.0, 12); });
    Transform bt;
    bt.translation = ip;
    double br = ctx.rod_radius * 2.5;
    bt.scale = {br, br, br};
    ctx.add_node(e.label + " point", node, bt, ball);
  }
}

void add_inversion(Context& ctx, const SymmetryElement& e) {
  if (!ctx.has_layer(Layer::Inversions) || e.clip.empty()) return;
  const std::string mat = primed(ctx, e, "inversion");
  int ball = ctx.mesh("sphere " + mat, [&] { return sphere_mesh("", ctx.material(mat), 1.0, 12); });
  Transform tr;
  tr.translation = ctx.to_scene(to_v3(e.clip[0]));
  double r = ctx.rod_radius * 3;
  tr.scale = {r, r, r};
  int node = ctx.add_node(e.label, ctx.layer(Layer::Inversions), tr, ball);
  ctx.scene.nodes[node].extras["sgv"] = element_extras(ctx, e);
}

// Does the element pass through the scene point c (point groups: only the elements through the invariant
// point)?
bool passes_through(const Context& ctx, const SymmetryElement& e, const V3& c) {
  double tol = 1e-6 * (1 + geom::norm(c));
  std::vector<V3> pts;
  for (const auto& r : e.clip) pts.push_back(ctx.to_scene(to_v3(r)));
  if (pts.empty()) return false;
  if (pts.size() == 1) return geom::norm(pts[0] - c) < tol;
  V3 d = geom::normalized(pts[1] - pts[0]);
  if (pts.size() == 2) {
    V3 w = c - pts[0];
    return geom::norm(w - geom::dot(w, d) * d) < tol;
  }
  V3 n = geom::normalized(geom::cross(pts[1] - pts[0], pts[2] - pts[0]));
  return std::fabs(geom::dot(n, c - pts[0])) < tol;
}

}  // namespace

void add_elements(Context& ctx, const SpaceGroup& group, const V3& centre) {
  bool any = false;
  for (Layer l : {Layer::Mirrors, Layer::Glides, Layer::Rotations, Layer::Screws, Layer::Inversions,
                  Layer::Rotoinversions})
    any = any || ctx.has_layer(l);
  if (!any) return;
  std::vector<Op> ops;
  for (const auto& o : group.operations) ops.push_back(o.op);
  Box box = ctx.box;  // one cell: the first along the periodic directions, the whole extent across
  if (ctx.options.elements_in_one_cell)
    for (int i = 0; i < 3; ++i)
      if (box.periodic[i]) box.hi[i] = box.lo[i] + 1;
  for (const auto& e : enumerate_elements(ops, box)) {
    if (ctx.options.lattice_free() && !passes_through(ctx, e, centre)) continue;
    switch (e.kind) {
      case ElementKind::Mirror:
      case ElementKind::Glide:
        add_plane(ctx, e);
        break;
      case ElementKind::Rotation:
      case ElementKind::Screw:
      case ElementKind::Rotoinversion:
        add_axis(ctx, e, group.centring);
        break;
      case ElementKind::Inversion:
        add_inversion(ctx, e);
        break;
    }
  }
}

}  // namespace sgv::scene::detail
