// The `wyckoff` layer (docs/wyckoff.md): every special Wyckoff position of a space group (ITA 2016 1.4.4,
// sgv/symmetry/wyckoff.hpp) drawn as its loci in the box, clipped like the symmetry elements (points as small
// spheres, lines as thin rods, planes as faint patches), in its letter's colour; and one animation per
// position in which the general element's orbit collapses onto it. The collapse moves the general point x0
// along the straight path to p, the nearest point of the position's locus; copy g moves along g(path), so it
// stays the image of the moving point under g and ends on g(p): copies whose operations differ by an
// element of p's site-symmetry group meet, |G| / multiplicity at each of the multiplicity points.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>

#include "context.hpp"
#include "motion.hpp"
#include "sgv/scene/meshes.hpp"
#include "sgv/symmetry/wyckoff.hpp"

namespace sgv::scene::detail {

using geom::Affine;
using geom::M3;
using geom::V3;

namespace {

constexpr float kPlaneAlpha = 0.25f;

V3 fract_of(const Op& map) {
  return {double(map.tran[0]) / kDen, double(map.tran[1]) / kDen, double(map.tran[2]) / kDen};
}
// The used parameters' columns of a coordinate map (fractional directions of its locus).
std::vector<V3> directions_of(const Op& map) {
  std::vector<V3> d;
  for (int j = 0; j < 3; ++j) {
    V3 c{double(map.rot[0][j]), double(map.rot[1][j]), double(map.rot[2][j])};
    if (geom::norm(c) > 0) d.push_back(c);
  }
  return d;
}
int max_coefficient(const Op& map) {
  int m = 0;
  for (const auto& row : map.rot)
    for (int x : row) m = std::max(m, std::abs(x));
  return m;
}

// The nearest point to `x` (scene) of the affine subspace through q along `dirs` (scene).
V3 project(const V3& x, const V3& q, const std::vector<V3>& dirs) {
  std::vector<V3> e;  // Gram-Schmidt
  for (V3 d : dirs) {
    for (const V3& b : e) d = d - geom::dot(d, b) * b;
    if (geom::norm(d) > 1e-12) e.push_back(geom::normalized(d));
  }
  V3 p = q;
  for (const V3& b : e) p = p + geom::dot(x - q, b) * b;
  return p;
}

std::string key_of(const std::vector<V3>& pts) {
  std::string k;
  char buf[64];
  for (const V3& p : pts) {
    std::snprintf(buf, sizeof buf, "%.5f %.5f %.5f;", p[0] + 0.0, p[1] + 0.0, p[2] + 0.0);
    k += buf;
  }
  return k;
}

// The operation with the lattice translation that takes the fractional point p into [0, 1)^3.
Op reduced_at(const Op& op, const V3& p) {
  Op g = op;
  for (int i = 0; i < 3; ++i) {
    double img = double(op.tran[i]) / kDen;
    for (int j = 0; j < 3; ++j) img += op.rot[i][j] * p[j];
    g.tran[i] -= int(std::floor(img + 1e-9)) * kDen;
  }
  return g;
}

// Distinct points (mod the lattice) of the orbit of the fractional point p.
std::size_t orbit_size(const SpaceGroup& group, const V3& p) {
  std::vector<V3> pts;
  for (const Operation& o : group.operations) {
    Op g = reduced_at(o.op, p);
    V3 q = fract_of(g);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) q[i] += g.rot[i][j] * p[j];
    bool seen = false;
    for (const V3& r : pts) {
      double d = 0;
      for (int i = 0; i < 3; ++i) d = std::max(d, std::fabs((q[i] - r[i]) - std::round(q[i] - r[i])));
      seen = seen || d < 1e-7;
    }
    if (!seen) pts.push_back(q);
  }
  return pts.size();
}

// The end of the collapse: the nearest point of the position's locus (over its coordinates and their lattice
// translates) to the scene point x0; for lines and planes moved along the locus if that point happens to have
// a larger site group (a point of a more special position).
V3 collapse_target(const Context& ctx, const SpaceGroup& group, const WyckoffPosition& wp, const V3& x0) {
  V3 best{};
  double best_d = 1e300;
  std::vector<V3> best_dirs;
  for (const Op& c : wp.coordinates) {
    std::vector<V3> dirs;
    for (const V3& d : directions_of(c)) dirs.push_back(geom::mul(ctx.M, d));
    for (int i = -1; i <= 1; ++i)
      for (int j = -1; j <= 1; ++j)
        for (int k = -1; k <= 1; ++k) {
          V3 q = ctx.to_scene(fract_of(c) + V3{double(i), double(j), double(k)});
          V3 p = project(x0, q, dirs);
          double d = geom::norm(p - x0);
          if (d < best_d - 1e-12) best_d = d, best = p, best_dirs = dirs;
        }
  }
  for (int step = 0; step < 16 && !best_dirs.empty(); ++step) {
    if (orbit_size(group, geom::mul(ctx.Minv, best - ctx.origin)) == std::size_t(wp.multiplicity)) break;
    best = best + (0.013 * (step + 1)) * geom::normalized(best_dirs[step % best_dirs.size()]);
  }
  return best;
}

int letter_material(Context& ctx, const WyckoffPosition& wp, bool plane) {
  std::string key = "wyckoff " + wp.letter;
  if (!plane) return ctx.material(key);
  // Planes: the letter's colour, faint (blended, double-sided); the legend lists the material's own alpha.
  auto it = ctx.materials.find(key);
  if (it != ctx.materials.end()) return it->second;
  int m = ctx.material(key);
  Material& mat = ctx.scene.materials[m];
  mat.base_color.a = kPlaneAlpha;
  mat.blend = true;
  mat.double_sided = true;
  return m;
}

// The loci of one position meeting the box [0, n]: the coordinates and their lattice translates.
void add_loci(Context& ctx, const WyckoffPosition& wp, int node, const std::string& name,
              const std::array<int, 3>& n) {
  int reach = 2 + [&] {
    int m = 0;
    for (const Op& c : wp.coordinates) m = std::max(m, max_coefficient(c));
    return m;
  }();
  std::set<std::string> seen;
  int points = -1, lines = -1, planes = 0;
  auto translates = [&](auto&& f) {
    int r = wp.dimension == 0 ? 1 : reach;
    for (const Op& c : wp.coordinates)
      for (int i = -r; i <= n[0] + r; ++i)
        for (int j = -r; j <= n[1] + r; ++j)
          for (int k = -r; k <= n[2] + r; ++k) f(c, fract_of(c) + V3{double(i), double(j), double(k)});
  };
  if (wp.dimension == 0) {
    int ball = ctx.mesh("sphere wyckoff " + wp.letter,
                        [&] { return sphere_mesh("", letter_material(ctx, wp, false), 1.0, 12); });
    double r = ctx.rod_radius * 3.5;
    translates([&](const Op&, const V3& f) {
      for (int d = 0; d < 3; ++d)
        if (f[d] < -1e-9 || f[d] > n[d] + 1e-9) return;
      V3 p = ctx.to_scene(f);
      if (!seen.insert(key_of({p})).second) return;
      if (points < 0) points = ctx.add_node(name + " points", node, {}, ball);
      Transform tr;
      tr.translation = p;
      tr.scale = {r, r, r};
      ctx.scene.nodes[points].instances.push_back(tr);
    });
  } else if (wp.dimension == 1) {
    int rod = ctx.mesh("rod wyckoff " + wp.letter,
                       [&] { return cylinder_mesh("", letter_material(ctx, wp, false), 8); });
    double r = ctx.rod_radius * 1.4;
    translates([&](const Op& c, const V3& f) {
      V3 p0, p1, dir = geom::mul(ctx.M, directions_of(c).front());
      if (!clip_line(ctx.Minv, ctx.origin, {0, 0, 0}, n, ctx.to_scene(f), dir, p0, p1)) return;
      if (geom::norm(p1 - p0) < 1e-6) return;
      if (p1 < p0) std::swap(p0, p1);
      if (!seen.insert(key_of({p0, p1})).second) return;
      if (lines < 0) lines = ctx.add_node(name + " lines", node, {}, rod);
      Transform tr;
      tr.translation = p0;
      tr.rotation = geom::quat_from_matrix(geom::frame_y_to(geom::normalized(p1 - p0)));
      tr.scale = {r, geom::norm(p1 - p0), r};
      ctx.scene.nodes[lines].instances.push_back(tr);
    });
  } else if (wp.dimension == 2) {
    int mat = letter_material(ctx, wp, true);
    translates([&](const Op& c, const V3& f) {
      auto d = directions_of(c);
      V3 normal = geom::normalized(geom::cross(geom::mul(ctx.M, d[0]), geom::mul(ctx.M, d[1])));
      auto poly = clip_plane(ctx.M, ctx.origin, {0, 0, 0}, n, ctx.to_scene(f), normal);
      if (poly.size() < 3) return;
      std::vector<V3> sorted = poly;
      std::sort(sorted.begin(), sorted.end());
      std::string key = key_of(sorted);
      if (!seen.insert(key).second) return;
      std::vector<Vec3d> pts(poly.begin(), poly.end());
      int mesh = ctx.mesh("wyckoff plane " + key, [&] { return polygon_mesh("", mat, pts); });
      ctx.add_node(name + " plane " + std::to_string(++planes), node, {}, mesh);
    });
  }
}

}  // namespace

nlohmann::json add_wyckoff(Context& ctx, const SpaceGroup& group, const Affine& motif_start) {
  nlohmann::json out = nlohmann::json::array();
  if (!ctx.has_layer(Layer::Wyckoff) || ctx.options.kind != GroupKind::Space) return out;
  std::vector<WyckoffPosition> positions;
  try {
    positions = wyckoff_positions(group);
  } catch (const std::logic_error& e) {
    throw std::invalid_argument(std::string("the wyckoff layer needs the group in a listed ITA setting: ") +
                                e.what());
  }
  const std::array<int, 3> box =
      ctx.options.elements_in_one_cell ? std::array<int, 3>{1, 1, 1} : ctx.options.cells;
  const int layer = ctx.layer(Layer::Wyckoff);
  const int motif[2] = {ctx.meshes.at("motif proper"), ctx.meshes.at("motif improper")};
  const float duration = float(ctx.options.seconds_per_operation);
  const V3 x0 = motif_start.t;
  for (const WyckoffPosition& wp : positions) {
    if (wp.dimension == 3) continue;  // the general position: the motif layer
    const std::string name = "wyckoff " + std::to_string(wp.multiplicity) + wp.letter;
    nlohmann::json info = {{"letter", wp.letter},
                           {"multiplicity", wp.multiplicity},
                           {"site_symmetry", wp.site_symmetry},
                           {"dimension", wp.dimension}};
    int node = ctx.add_node(name, layer);
    ctx.scene.nodes[node].extras["sgv"] = info;
    add_loci(ctx, wp, node, name, box);

    // The collapse: copy g at g(x0 + s (p - x0)), s = 0..1, g taken with the lattice translation that puts
    // g(p) in cell 0,0,0 (copies meeting at one point of the special orbit then coincide exactly).
    const V3 p = collapse_target(ctx, group, wp, x0);
    const V3 pf = geom::mul(ctx.Minv, p - ctx.origin);
    int orbit = ctx.add_node(name + " orbit", node);
    Animation anim;
    anim.name = name;
    std::vector<int> moving;
    for (std::size_t k = 0; k < group.operations.size(); ++k) {
      const Op g = reduced_at(group.operations[k].op, pf);
      const Affine G = ctx.to_scene(g);
      Transform tr = geom::trs_of(G);
      const V3 start = geom::apply(G, x0), end = geom::apply(G, p);
      tr.translation = start;
      std::string copy = name + " copy " + std::to_string(k + 1);
      int n_copy = ctx.add_node(copy, orbit, tr);
      int n_shape = ctx.add_node(copy + " shape", n_copy, hidden(), motif[g.is_proper() ? 0 : 1]);
      moving.push_back(n_copy);
      Channel c{n_copy, Path::Translation, Interpolation::Linear, {0.0f, duration}, {}};
      c.values = {start[0], start[1], start[2], end[0], end[1], end[2]};
      anim.channels.push_back(std::move(c));
      anim.channels.push_back(step_visible(n_shape, duration));
    }
    anim.extras["sgv"] = info;
    anim.extras["sgv"]["kind"] = "wyckoff";
    anim.extras["sgv"]["coordinates"] = coordinate_text(wp.coordinates.front());
    anim.extras["sgv"]["point"] = {pf[0], pf[1], pf[2]};
    anim.extras["sgv"]["moving_nodes"] = moving;
    ctx.scene.animations.push_back(std::move(anim));

    nlohmann::json entry = info;
    nlohmann::json coords = nlohmann::json::array();
    for (const Op& c : wp.coordinates) coords.push_back(coordinate_text(c));
    entry["coordinates"] = coords;
    entry["node"] = node;
    entry["animation"] = name;
    out.push_back(entry);
  }
  return out;
}

}  // namespace sgv::scene::detail
