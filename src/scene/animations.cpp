// One animation per operation of the general position (docs/scene.md). The motion follows the versor's
// continuous form exactly at every key: a pivot node on the element (axis, plane or point, its local +Z the
// axis or plane normal), an animated child, and an "unpivot" grandchild undoing the pivot, so the child's
// channels are in the element's own frame:
//   proper (screw, motor log): rotation angle*s about +Z and translation shift*s along +Z - slerp and linear
//     interpolation are exact between keys, and no rotation segment reaches 180 degrees;
//   reflection (glide): scale (1, 1, 1-2s) along the normal, translation glide*s in the plane;
//   inversion: uniform scale 1-2s; rotoinversion: rotation angle*s about +Z with uniform scale 1-2s.
// The listed moving node has no mesh itself; its visible shape is a child shown (scale 0 -> 1, STEP) only
// while the animation plays, so the rest pose keeps world(start) and no copy clutters the scene.
#include <cmath>
#include <numbers>
#include <set>

#include "context.hpp"
#include "motion.hpp"
#include "palette.hpp"
#include "sgv/scene/meshes.hpp"
#include "sgv/symmetry/element.hpp"

namespace sgv::scene::detail {

using ga::ElementKind;
using geom::Affine;
using geom::M3;
using geom::V3;

namespace {

constexpr double kPi = std::numbers::pi;

// Where the operation's element is drawn while it plays, and in which layer.
Layer layer_of(const Motion& m) {
  switch (m.kind) {
    case ElementKind::Mirror:
      return Layer::Mirrors;
    case ElementKind::Glide:
      return Layer::Glides;
    case ElementKind::Inversion:
      return Layer::Inversions;
    case ElementKind::Rotoinversion:
      return Layer::Rotoinversions;
    case ElementKind::Rotation:
      return Layer::Rotations;
    case ElementKind::Screw:
      return Layer::Screws;
  }
  return Layer::Rotations;
}

int add_highlight(Context& ctx, const Motion& m, const std::string& name) {
  if (ga::is_proper(m.kind) && m.angle < 1e-6) return -1;  // translations: the moving copy shows them
  Layer l = layer_of(m);
  if (!ctx.has_layer(l)) return -1;
  int parent = ctx.layer(l);
  const Box& box = ctx.box;
  if (m.kind == ElementKind::Mirror || m.kind == ElementKind::Glide) {
    auto poly = clip_plane(ctx.M, ctx.origin, box.lo, box.hi, m.point, m.axis);
    if (ctx.rod_extent > 0)
      poly = clip_to_cylinder(ctx.to_scene(V3{0, 0, 0}), ctx.rod_axis(), ctx.rod_extent, poly);
    if (poly.empty()) return -1;
    std::string key = "highlight plane";
    // Polygons are unique per plane; share them between operations on the same plane.
    char buf[96];
    std::snprintf(buf, sizeof buf, "plane %.4f %.4f %.4f %.4f", m.axis[0], m.axis[1], m.axis[2],
                  geom::dot(m.axis, m.point));
    int mesh = ctx.mesh(std::string("highlight ") + buf, [&] {
      std::vector<Vec3d> pts(poly.begin(), poly.end());
      return polygon_mesh("", ctx.material(key), pts);
    });
    return ctx.add_node("highlight " + name, parent, hidden(), mesh);
  }
  V3 p0, p1;
  bool line = m.kind != ElementKind::Inversion;
  if (line && !clip_line(ctx.Minv, ctx.origin, box.lo, box.hi, m.point, m.axis, p0, p1))
    return -1;  // misses the box
  if (line && ctx.rod_extent > 0 &&
      !clip_to_cylinder(ctx.to_scene(V3{0, 0, 0}), ctx.rod_axis(), ctx.rod_extent, p0, p1))
    return -1;
  int node = ctx.add_node("highlight " + name, parent, hidden());
  if (line) {
    {
      int rod = ctx.mesh("rod highlight", [&] { return cylinder_mesh("", ctx.material("highlight"), 10); });
      V3 d = p1 - p0;
      Transform tr;
      tr.translation = p0;
      tr.rotation = geom::quat_from_matrix(geom::frame_y_to(geom::normalized(d)));
      double r = ctx.rod_radius * 2.0;
      tr.scale = {r, geom::norm(d), r};
      ctx.add_node("highlight axis " + name, node, tr, rod);
    }
  }
  if (m.kind == ElementKind::Inversion || m.kind == ElementKind::Rotoinversion) {
    int ball =
        ctx.mesh("sphere highlight", [&] { return sphere_mesh("", ctx.material("highlight"), 1.0, 12); });
    Transform tr;
    tr.translation = m.point;
    double r = ctx.rod_radius * 4.0;
    tr.scale = {r, r, r};
    ctx.add_node("highlight point " + name, node, tr, ball);
  }
  return node;
}

// Keys s in [0, 1]: enough that no rotation segment spans 180 degrees or more (at most 90 degrees each).
std::vector<double> key_fractions(const Motion& m) {
  int segments = 1;
  if (ga::is_proper(m.kind) || m.kind == ElementKind::Rotoinversion)
    segments = std::max(1, int(std::ceil(m.angle / (kPi / 2) - 1e-9)));
  std::vector<double> s;
  for (int i = 0; i <= segments; ++i) s.push_back(double(i) / segments);
  return s;
}

}  // namespace

void add_animations(Context& ctx, const SpaceGroup& group, const Affine& motif_start,
                    const std::vector<DrawnAtom>& structure, const std::vector<MomentArrow>& arrows) {
  std::vector<DrawnAtom> magnetic_atoms;  // moved with their arrows when the structure is not
  if (structure.empty())
    for (const auto& a : arrows) magnetic_atoms.push_back(a.atom);
  int parent = ctx.has_layer(Layer::Motif) ? ctx.layer(Layer::Motif) : ctx.add_node("operations", -1);
  int motif = ctx.meshes.at("motif proper");
  float duration = float(ctx.options.seconds_per_operation);
  std::set<std::string> used;
  for (std::size_t k = 0; k < group.operations.size(); ++k) {
    const Op& op = group.operations[k].op;
    Motion m = motion_of(group.operations[k], ctx.crystal_to_scene, ctx.origin);
    std::string xyz = op.triplet();
    OpInfo info = analyze_op(op, group.centring);
    const int time_reversal =
        ctx.options.magnetic && ctx.options.magnetic->primed.count(op.wrapped()) ? -1 : 1;
    std::string ita = primed_ita(info.ita, time_reversal);
    std::string seitz = primed_seitz(info.seitz, time_reversal);
    std::string name = ita;
    if (!used.insert(name).second) {
      name = ita + " [" + xyz + "]";
      for (int d = 2; !used.insert(name).second; ++d) name = ita + " #" + std::to_string(d);
    }

    // Pivot: local +Z along the axis / plane normal, at the element's point.
    M3 R0 = geom::frame_z_to(geom::normalized(m.axis));
    Transform pivot;
    pivot.translation = m.point;
    pivot.rotation = geom::quat_from_matrix(R0);
    Transform unpivot;
    unpivot.rotation = geom::quat_from_matrix(geom::transpose(R0));
    unpivot.translation = -geom::mul(geom::transpose(R0), m.point);

    int n_pivot = ctx.add_node("op " + name, parent, pivot);
    int n_motion = ctx.add_node("op " + name + " motion", n_pivot);
    int n_unpivot = ctx.add_node("op " + name + " unpivot", n_motion, unpivot);
    int n_copy = ctx.add_node("op " + name + " general element", n_unpivot, geom::trs_of(motif_start));
    int n_shape = ctx.add_node("op " + name + " shape", n_copy, hidden(), motif);
    std::vector<int> moving{n_copy};
    std::vector<int> shown{n_shape};
    int arrows_parent = -1;
    if (!structure.empty()) {
      // The whole structure as one moving parent (one animated node per operation, never per atom).
      int n_struct = ctx.add_node("op " + name + " structure", n_unpivot);
      int n_struct_shape = ctx.add_node("op " + name + " structure shape", n_struct, hidden());
      add_atom_nodes(ctx, structure, n_struct_shape, "op " + name + " ");
      moving.push_back(n_struct);
      shown.push_back(n_struct_shape);
      arrows_parent = n_struct_shape;
    } else if (!arrows.empty()) {  // the magnetic atoms and their arrows
      int n_mom = ctx.add_node("op " + name + " moments", n_unpivot);
      arrows_parent = ctx.add_node("op " + name + " moments shape", n_mom, hidden());
      add_atom_nodes(ctx, magnetic_atoms, arrows_parent, "op " + name + " ");
      moving.push_back(n_mom);
      shown.push_back(arrows_parent);
    }
    // A moment maps to theta det(W) W m: the motion carries an arrow as W m, so it is reversed on top where
    // theta det(W) = -1 (an unprimed improper or a primed proper operation).
    const int reversal = time_reversal * (op.is_proper() ? 1 : -1);
    std::vector<int> arrow_nodes;
    for (const auto& a : arrows)
      arrow_nodes.push_back(add_moving_arrow(ctx, a, arrows_parent, "op " + name + " "));

    Animation anim;
    anim.name = name;
    std::vector<double> s = key_fractions(m);
    Channel tr{n_motion, Path::Translation, Interpolation::Linear, {}, {}};
    Channel rot{n_motion, Path::Rotation, Interpolation::Linear, {}, {}};
    Channel sc{n_motion, Path::Scale, Interpolation::Linear, {}, {}};
    V3 glide_local = geom::mul(geom::transpose(R0), m.glide);
    for (double si : s) {
      float t = float(si * duration);
      tr.times.push_back(t);
      rot.times.push_back(t);
      sc.times.push_back(t);
      V3 T{0, 0, 0}, S{1, 1, 1};
      double angle = 0;
      switch (m.kind) {
        case ElementKind::Rotation:
        case ElementKind::Screw:
          T = {0, 0, m.shift * si};
          angle = m.angle * si;
          break;
        case ElementKind::Mirror:
        case ElementKind::Glide:
          T = si * glide_local;
          S = {1, 1, 1 - 2 * si};
          break;
        case ElementKind::Inversion:
          S = {1 - 2 * si, 1 - 2 * si, 1 - 2 * si};
          break;
        case ElementKind::Rotoinversion:
          angle = m.angle * si;
          S = {1 - 2 * si, 1 - 2 * si, 1 - 2 * si};
          break;
      }
      Quat q = geom::quat_axis_angle({0, 0, 1}, angle);
      tr.values.insert(tr.values.end(), T.begin(), T.end());
      rot.values.insert(rot.values.end(), q.begin(), q.end());
      sc.values.insert(sc.values.end(), S.begin(), S.end());
    }
    anim.channels = {tr, rot, sc};
    for (int node : shown) anim.channels.push_back(step_visible(node, duration));
    if (reversal < 0)  // along the arrow, 1 -> 0 (half way) -> -1: linear keys are exact
      for (int node : arrow_nodes)
        anim.channels.push_back(
            {node, Path::Scale, Interpolation::Linear, {0.0f, duration}, {1, 1, 1, 1, -1, 1}});
    int hl = add_highlight(ctx, m, name);
    if (hl >= 0) anim.channels.push_back(step_visible(hl, duration));
    anim.extras["sgv"] = {
        {"xyz", xyz}, {"ita", ita}, {"seitz", seitz}, {"moving_nodes", moving}, {"proper", op.is_proper()}};
    if (ctx.options.magnetic) {
      anim.extras["sgv"]["primed"] = time_reversal < 0;
      anim.extras["sgv"]["time_reversal"] = time_reversal;
    }
    if (!arrows.empty()) {
      anim.extras["sgv"]["moment_arrows"] = arrow_nodes;
      anim.extras["sgv"]["moment_reversal"] = reversal;
    }
    ctx.scene.animations.push_back(std::move(anim));
  }
}

}  // namespace sgv::scene::detail
