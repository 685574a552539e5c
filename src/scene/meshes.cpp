// Mesh builders: OpenMesh holds the connectivity and computes the normals (unit face normals summed per
// vertex); each smooth patch has its own vertices so that edges between patches (cylinder caps) stay sharp.
// Tubes (helices, arcs) are regular grids of rings and are written directly (`direct_tube`).
#include "sgv/scene/meshes.hpp"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "geom.hpp"

namespace sgv::scene {
using namespace geom;  // vector operators on std::array

namespace {

using geom::V3;
using OMesh = OpenMesh::TriMesh_ArrayKernelT<>;
constexpr double kPi = std::numbers::pi;

struct Builder {
  OMesh m;
  std::vector<OMesh::VertexHandle> vh;
  int add(const V3& p) {
    vh.push_back(m.add_vertex(OMesh::Point(float(p[0]), float(p[1]), float(p[2]))));
    return int(vh.size()) - 1;
  }
  void tri(int a, int b, int c) { m.add_face(vh[a], vh[b], vh[c]); }
  void quad(int a, int b, int c, int d) {
    tri(a, b, c);
    tri(a, c, d);
  }
  Mesh finish(const std::string& name, int material) {
    m.request_face_normals();
    m.request_vertex_normals();
    m.update_normals();
    Mesh out;
    out.name = name;
    out.material = material;
    out.positions.reserve(m.n_vertices());
    out.normals.reserve(m.n_vertices());
    for (auto v : m.vertices()) {
      auto p = m.point(v);
      auto n = m.normal(v);
      out.positions.push_back({p[0], p[1], p[2]});
      float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      if (len > 0)
        out.normals.push_back({n[0] / len, n[1] / len, n[2] / len});
      else
        out.normals.push_back({0, 1, 0});
    }
    out.indices.reserve(m.n_faces() * 3);
    for (auto f : m.faces())
      for (auto v : m.fv_range(f)) out.indices.push_back(std::uint32_t(v.idx()));
    return out;
  }
};

// A disc cap of a ring (centre c, ring points), facing `outward` winding given by `flip`.
void cap(Builder& b, const V3& c, const std::vector<V3>& ring, bool flip) {
  int ci = b.add(c);
  int first = -1;
  for (const auto& p : ring) {
    int i = b.add(p);
    if (first < 0) first = i;
  }
  int n = int(ring.size());
  for (int k = 0; k < n; ++k) {
    int a = first + k, d = first + (k + 1) % n;
    if (flip)
      b.tri(ci, d, a);
    else
      b.tri(ci, a, d);
  }
}

std::vector<V3> ring_y(double y, double r, int segments) {
  std::vector<V3> ring;
  for (int k = 0; k < segments; ++k) {
    double phi = 2 * kPi * k / segments;
    ring.push_back({r * std::cos(phi), y, -r * std::sin(phi)});  // counter-clockwise seen from +Y
  }
  return ring;
}

// Side of a frustum between two rings (same segment count), normals outward.
void frustum_side(Builder& b, const std::vector<V3>& lo, const std::vector<V3>& hi) {
  int n = int(lo.size());
  int base = -1;
  for (int k = 0; k < n; ++k) {
    int i = b.add(lo[k]);
    b.add(hi[k]);
    if (base < 0) base = i;
  }
  for (int k = 0; k < n; ++k) {
    int a = base + 2 * k, a2 = base + 2 * ((k + 1) % n);
    b.quad(a, a2, a2 + 1, a + 1);
  }
}

// Rod/cone/arrow pieces along +Y.
void add_frustum(Builder& b, double y0, double r0, double y1, double r1, int segments, bool cap0, bool cap1) {
  auto lo = ring_y(y0, r0, segments);
  auto hi = ring_y(y1, std::max(r1, 1e-4), segments);
  frustum_side(b, lo, hi);
  if (cap0 && r0 > 0) cap(b, {0, y0, 0}, lo, true);
  if (cap1 && r1 > 0) cap(b, {0, y1, 0}, hi, false);
}

// The rings of a tube of radius r along a path: parallel-transport frames (the first one's u across the
// first tangent), `sides` points per ring at angles 2 pi k / sides from u towards v = t x u; `radial` holds
// the unit offsets from the path point (the smooth normals of the tube's side).
struct TubeRings {
  std::vector<V3> points, radial;  // ring i, side k at i * sides + k
  V3 first_tangent, last_tangent;
};

TubeRings tube_rings(const std::vector<V3>& path, double r, bool closed, int sides) {
  int n = int(path.size());
  if (n < 2) throw std::invalid_argument("tube needs at least two points");
  auto tangent = [&](int i) {
    V3 t;
    if (closed)
      t = path[(i + 1) % n] - path[(i - 1 + n) % n];
    else if (i == 0)
      t = path[1] - path[0];
    else if (i == n - 1)
      t = path[n - 1] - path[n - 2];
    else
      t = path[i + 1] - path[i - 1];
    return geom::normalized(t);
  };
  TubeRings out;
  out.first_tangent = tangent(0);
  out.last_tangent = tangent(n - 1);
  const V3 t0 = out.first_tangent;
  V3 helper = std::fabs(t0[0]) < 0.9 ? V3{1, 0, 0} : V3{0, 1, 0};
  V3 u = geom::normalized(geom::cross(t0, helper));
  std::vector<double> c(sides), s(sides);
  for (int k = 0; k < sides; ++k) {
    double phi = 2 * kPi * k / sides;
    c[k] = std::cos(phi);
    s[k] = std::sin(phi);
  }
  out.points.reserve(std::size_t(n) * sides);
  out.radial.reserve(std::size_t(n) * sides);
  for (int i = 0; i < n; ++i) {
    V3 t = tangent(i);
    u = geom::normalized(u - geom::dot(u, t) * t);
    V3 v = geom::cross(t, u);
    for (int k = 0; k < sides; ++k) {
      V3 w = c[k] * u + s[k] * v;
      out.radial.push_back(w);
      out.points.push_back(path[i] + r * w);
    }
  }
  return out;
}

// Appends a mesh's triangles to a builder (the builder computes their normals with its own).
void append(Builder& b, const Mesh& m) {
  const int base = int(b.vh.size());
  for (const auto& p : m.positions) b.add({p[0], p[1], p[2]});
  for (std::size_t i = 0; i + 2 < m.indices.size(); i += 3)
    b.tri(base + int(m.indices[i]), base + int(m.indices[i + 1]), base + int(m.indices[i + 2]));
}

// A tube is a regular grid of rings, so it is written straight into the mesh without a half-edge structure:
// the side's normals are the rings' radial directions (the smooth tube's own), each end cap a flat fan with
// its own vertices facing out of the tube along the path (the ring runs counter-clockwise about the tangent).
Mesh direct_tube(const std::string& name, int material, const std::vector<V3>& path, double r, bool closed,
                 int sides) {
  const int n = int(path.size());
  const TubeRings rings = tube_rings(path, r, closed, sides);
  const int segs = closed ? n : n - 1;
  Mesh out;
  out.name = name;
  out.material = material;
  const std::size_t verts = rings.points.size() + (closed ? 0 : 2 * std::size_t(sides + 1));
  out.positions.reserve(verts);
  out.normals.reserve(verts);
  out.indices.reserve(std::size_t(segs) * sides * 6 + (closed ? 0 : 6 * std::size_t(sides)));
  auto vertex = [&](const V3& p, const V3& normal) {
    out.positions.push_back({float(p[0]), float(p[1]), float(p[2])});
    out.normals.push_back({float(normal[0]), float(normal[1]), float(normal[2])});
    return std::uint32_t(out.positions.size() - 1);
  };
  auto tri = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    out.indices.insert(out.indices.end(), {a, b, c});
  };
  for (std::size_t i = 0; i < rings.points.size(); ++i) vertex(rings.points[i], rings.radial[i]);
  for (int i = 0; i < segs; ++i) {
    const std::uint32_t lo = std::uint32_t(i * sides), hi = std::uint32_t(((i + 1) % n) * sides);
    for (int k = 0; k < sides; ++k) {
      const std::uint32_t k2 = std::uint32_t((k + 1) % sides);
      tri(lo + k, lo + k2, hi + k2);
      tri(lo + k, hi + k2, hi + k);
    }
  }
  if (!closed) {
    // the start cap faces back along the path, the end cap forwards
    const int ends[2] = {0, n - 1};
    for (int e = 0; e < 2; ++e) {
      const V3 normal = e == 0 ? -1.0 * rings.first_tangent : rings.last_tangent;
      const std::uint32_t centre = vertex(path[ends[e]], normal);
      for (int k = 0; k < sides; ++k) vertex(rings.points[std::size_t(ends[e]) * sides + k], normal);
      for (int k = 0; k < sides; ++k) {
        const std::uint32_t a = centre + 1 + k, d = centre + 1 + (k + 1) % sides;
        if (e == 0)
          tri(centre, d, a);
        else
          tri(centre, a, d);
      }
    }
  }
  return out;
}

}  // namespace

Mesh sphere_mesh(const std::string& name, int material, double radius, int segments) {
  Builder b;
  int rings = std::max(segments / 2, 3);
  int top = b.add({0, radius, 0});
  for (int i = 1; i < rings; ++i) {
    double th = kPi * i / rings;
    for (int k = 0; k < segments; ++k) {
      double phi = 2 * kPi * k / segments;
      b.add({radius * std::sin(th) * std::cos(phi), radius * std::cos(th),
             -radius * std::sin(th) * std::sin(phi)});
    }
  }
  int bottom = b.add({0, -radius, 0});
  auto at = [&](int i, int k) { return 1 + (i - 1) * segments + (k % segments); };
  for (int k = 0; k < segments; ++k) b.tri(top, at(1, k), at(1, k + 1));
  for (int i = 1; i < rings - 1; ++i)
    for (int k = 0; k < segments; ++k) b.quad(at(i, k), at(i + 1, k), at(i + 1, k + 1), at(i, k + 1));
  for (int k = 0; k < segments; ++k) b.tri(bottom, at(rings - 1, k + 1), at(rings - 1, k));
  return b.finish(name, material);
}

Mesh cylinder_mesh(const std::string& name, int material, int segments) {
  Builder b;
  add_frustum(b, 0, 1, 1, 1, segments, true, true);
  return b.finish(name, material);
}

Mesh arrow_mesh(const std::string& name, int material, double length, double r) {
  Builder b;
  double head = std::min(8 * r, 0.5 * length);
  add_frustum(b, 0, r, length - head, r, 12, true, false);
  add_frustum(b, length - head, 2.5 * r, length, 0, 12, true, false);
  return b.finish(name, material);
}

Mesh double_arrow_mesh(const std::string& name, int material, double length, double r) {
  Builder b;
  double head = std::min(6 * r, 0.3 * length), h = length / 2;
  add_frustum(b, -h + head, r, h - head, r, 10, false, false);
  add_frustum(b, h - head, 2.5 * r, h, 0, 10, true, false);
  add_frustum(b, -h + head, 2.5 * r, -h, 0, 10, true, false);
  return b.finish(name, material);
}

Mesh tube_mesh(const std::string& name, int material, const std::vector<Vec3d>& path, double r, bool closed,
               int sides) {
  return direct_tube(name, material, path, r, closed, sides);
}

Mesh arc_mesh(const std::string& name, int material, double radius, double angle, double r) {
  int n = std::max(4, int(std::ceil(std::fabs(angle) / (kPi / 24))));
  std::vector<Vec3d> path;
  for (int i = 0; i <= n; ++i) {
    double phi = angle * i / n;  // counter-clockwise seen from +Y: right-handed about +Y
    path.push_back({radius * std::cos(phi), 0, -radius * std::sin(phi)});
  }
  return tube_mesh(name, material, path, r, false, 6);
}

Mesh helix_mesh(const std::string& name, int material, double radius, double pitch, double length, int hand,
                double r) {
  double turns = length / pitch;
  int n = std::max(8, int(std::ceil(turns * 12)));  // 12 points per turn: a smooth enough spring, small files
  std::vector<Vec3d> path;
  for (int i = 0; i <= n; ++i) {
    double s = double(i) / n;
    double phi =
        hand * 2 * kPi * turns * s;  // right-handed: positive rotation about +Y while advancing along +Y
    path.push_back({radius * std::cos(phi), length * s, -radius * std::sin(phi)});
  }
  return tube_mesh(name, material, path, r, false, 4);
}

Mesh polygon_mesh(const std::string& name, int material, const std::vector<Vec3d>& points) {
  if (points.size() < 3) throw std::invalid_argument("polygon needs at least three points");
  Builder b;
  for (const auto& p : points) b.add(p);
  for (int k = 1; k + 1 < int(points.size()); ++k) b.tri(0, k, k + 1);
  return b.finish(name, material);
}

Mesh prism_mesh(const std::string& name, int material, const std::vector<Vec3d>& base, const Vec3d& height) {
  if (base.size() < 3) throw std::invalid_argument("prism needs at least three points");
  Builder b;
  const int n = int(base.size());
  for (const auto& p : base) b.add(p);
  for (const auto& p : base) b.add({p[0] + height[0], p[1] + height[1], p[2] + height[2]});
  // consistently wound; outwards when `height` is along the base's right-hand normal
  for (int k = 1; k + 1 < n; ++k) b.tri(0, k + 1, k), b.tri(n, n + k, n + k + 1);
  for (int k = 0; k < n; ++k) b.quad(k, (k + 1) % n, n + (k + 1) % n, n + k);
  return b.finish(name, material);
}

SymbolShape symbol_shape_for_order(int order) {
  switch (order) {
    case 2:
      return SymbolShape::Lens;
    case 3:
      return SymbolShape::Triangle;
    case 4:
      return SymbolShape::Square;
    case 6:
      return SymbolShape::Hexagon;
    default:
      return SymbolShape::Circle;
  }
}

Mesh symbol_plate_mesh(const std::string& name, int material, SymbolShape shape, double radius,
                       double thickness, int wings) {
  // Outline in the XZ plane as (angle, radius) pairs with increasing angle: star-shaped about the centre, so
  // a fan from the centre triangulates it.
  std::vector<std::pair<double, double>> outline;
  int corners = 0;
  switch (shape) {
    case SymbolShape::Triangle:
      corners = 3;
      break;
    case SymbolShape::Square:
      corners = 4;
      break;
    case SymbolShape::Hexagon:
      corners = 6;
      break;
    default:
      break;
  }
  if (corners > 0) {
    double off = shape == SymbolShape::Square ? kPi / 4 : kPi / 2;
    for (int k = 0; k < corners; ++k) {
      double phi = off + 2 * kPi * k / corners;
      outline.push_back({phi, radius});
      if (wings != 0) {
        // A hook leaving each corner in the sense of the screw rotation.
        double side = 2 * kPi / corners;
        outline.push_back({phi + wings * 0.12 * side, radius * 1.45});
        outline.push_back({phi + wings * 0.22 * side, radius * 0.95});
      }
    }
  } else {
    // Lens: two circular arcs meeting at +-X (width ratio 0.45); circle: 24-gon.
    int n = 24;
    for (int k = 0; k < n; ++k) {
      double phi = 2 * kPi * k / n;
      double rr = radius;
      if (shape == SymbolShape::Lens) {
        double c = std::cos(phi), s = std::sin(phi);
        double e = 0.42;  // semi-minor / semi-major
        rr = radius * e / std::sqrt(e * e * c * c + s * s);
        rr *= 1.0 - 0.25 * s * s * (1 - std::fabs(c));  // pointed tips, flatter sides
      }
      outline.push_back({phi, rr});
      if (wings != 0 && shape == SymbolShape::Lens && (k == 0 || k == n / 2)) {
        outline.push_back({phi + wings * 0.10, radius * 1.15});
        outline.push_back({phi + wings * 0.20, radius * 0.55});
      }
    }
  }
  // Angles must increase: for negative wings the hook points precede the corner.
  for (auto& o : outline) o.first = std::fmod(o.first + 4 * kPi, 2 * kPi);
  std::sort(outline.begin(), outline.end());
  std::vector<V3> top, bot;
  double h = thickness / 2;
  for (auto [phi, rr] : outline) {
    top.push_back({rr * std::cos(phi), h, -rr * std::sin(phi)});
    bot.push_back({rr * std::cos(phi), -h, -rr * std::sin(phi)});
  }
  Builder b;
  cap(b, {0, h, 0}, top, false);
  cap(b, {0, -h, 0}, bot, true);
  // Side wall, one quad per outline edge with its own vertices (sharp rims).
  int n = int(top.size());
  for (int k = 0; k < n; ++k) {
    int k2 = (k + 1) % n;
    int a = b.add(bot[k]), c = b.add(bot[k2]), d = b.add(top[k2]), e = b.add(top[k]);
    b.quad(a, c, d, e);
  }
  return b.finish(name, material);
}

Mesh motif_mesh(const std::string& name, int material, double size) {
  // Foot ball at the origin, then up +Y, across +X, then towards -Z and a little down: three mutually
  // non-coplanar segments make the motif chiral (its mirror image cannot be rotated onto it).
  double s = size;
  Builder b;
  std::vector<V3> path = {{0, 0, 0}, {0, 0.55 * s, 0}, {0.35 * s, 0.7 * s, 0}, {0.45 * s, 0.7 * s, -0.3 * s}};
  append(b, direct_tube("", material, path, 0.06 * s, false, 8));
  // Foot: a small sphere; tip: a flat "flag" plate so that orientation reads at a glance.
  append(b, sphere_mesh("", material, 0.13 * s, 10));
  {
    // Flag triangle hanging from the last segment, bent out of its plane.
    V3 p0 = path[3], p1 = {0.45 * s, 0.45 * s, -0.3 * s}, p2 = {0.55 * s, 0.62 * s, -0.05 * s};
    int a = b.add(p0), c = b.add(p1), d = b.add(p2);
    b.tri(a, c, d);
    int a2 = b.add(p0), c2 = b.add(p1), d2 = b.add(p2);
    b.tri(a2, d2, c2);
  }
  return b.finish(name, material);
}

}  // namespace sgv::scene
