// The `moments` layer (docs/magnetic.md): each atom's magnetic moment as an arrow centred on the atom,
// 0.6 angstrom per Bohr magneton, one colour per magnetic site. A moment is an axial vector: an operation
// maps it to theta det(W) W m (theta the time reversal), so in an operation's moving copy an arrow is carried
// by the motion as a polar vector and reversed on top where theta det(W) = -1.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>

#include "context.hpp"
#include "palette.hpp"
#include "sgv/scene/meshes.hpp"

namespace sgv::scene::detail {

namespace {

// Site colours (matplotlib's tab10, Tableau), in order of the sites' first arrow.
constexpr const char* kSiteColours[] = {"#D62728", "#1F77B4", "#2CA02C", "#9467BD", "#FF7F0E",
                                        "#17BECF", "#E377C2", "#8C564B", "#BCBD22", "#7F7F7F"};

double arrow_length(const MomentArrow& a) {
  return kAngstromPerBohrMagneton * geom::norm(a.moment);
}

int moment_material(Context& ctx, const std::string& site) {
  const std::string key = kMomentMaterial + site;
  auto it = ctx.materials.find(key);
  if (it != ctx.materials.end()) return it->second;
  int sites = 0;
  for (const auto& [k, idx] : ctx.materials) sites += k.rfind(kMomentMaterial, 0) == 0;
  Material m;
  m.name = key;
  m.base_color = palette::linear_color(kSiteColours[sites % std::size(kSiteColours)]);
  m.roughness = 0.45f;
  ctx.scene.materials.push_back(m);
  return ctx.materials[key] = int(ctx.scene.materials.size()) - 1;
}

int arrow_mesh_of(Context& ctx, const MomentArrow& a) {
  const double len = arrow_length(a);
  char buf[48];
  std::snprintf(buf, sizeof buf, " %.4f", len);
  const double r = std::min(1.5 * ctx.rod_radius, len / 12);
  return ctx.mesh("arrow moment " + a.site + buf,
                  [&] { return arrow_mesh("", moment_material(ctx, a.site), len, r); });
}

// The arrow from atom - m/2 to atom + m/2 (scene).
Transform centred(const MomentArrow& a) {
  const V3 d = geom::normalized(a.moment);
  Transform tr;
  tr.translation = a.atom.pos - (0.5 * arrow_length(a)) * d;
  tr.rotation = geom::quat_from_matrix(geom::frame_y_to(d));
  return tr;
}

}  // namespace

bool has_moments(const StructureInput& s) {
  for (const auto& a : s.atoms)
    if (a.has_moment && std::hypot(a.moment[0], a.moment[1], a.moment[2]) > 1e-9) return true;
  return false;
}

std::vector<MomentArrow> moment_arrows(const Context& ctx, const StructureInput& s) {
  // magCIF's components are along the unit vectors of a, b, c: scene = M diag(1/a, 1/b, 1/c) m
  const V3 length{geom::norm(geom::column(ctx.M, 0)), geom::norm(geom::column(ctx.M, 1)),
                  geom::norm(geom::column(ctx.M, 2))};
  std::vector<MomentArrow> out;
  for (const auto& c : s.copies) {
    const StructureAtom& a = s.atoms[c.atom];
    if (!a.has_moment) continue;
    const V3 u{a.moment[0] / length[0], a.moment[1] / length[1], a.moment[2] / length[2]};
    const V3 m = geom::mul(ctx.M, u);
    if (geom::norm(m) < 1e-9) continue;
    const V3 f{a.fract[0] + c.offset[0], a.fract[1] + c.offset[1], a.fract[2] + c.offset[2]};
    const std::string& label = a.label.empty() ? a.element : a.label;
    std::string name = label + " [" + std::to_string(c.offset[0]) + "," + std::to_string(c.offset[1]) + "," +
                       std::to_string(c.offset[2]) + "]";
    out.push_back({{a.element, std::move(name), ctx.to_scene(f), a.occupancy}, label, m});
  }
  return out;
}

void add_moments(Context& ctx, const std::vector<MomentArrow>& arrows) {
  const int root = ctx.layer(Layer::Moments);
  std::map<std::string, int> node_of_mesh;  // one node per site and length
  for (const auto& a : arrows) {
    const int mesh = arrow_mesh_of(ctx, a);
    auto [it, fresh] = node_of_mesh.try_emplace(ctx.scene.meshes[mesh].name, -1);
    if (fresh) {
      it->second = ctx.add_node("moments " + a.site, root, {}, mesh);
      ctx.scene.nodes[it->second].extras["sgv"] = {
          {"site", a.site}, {"magnitude", geom::norm(a.moment)}, {"moments", nlohmann::json::array()}};
    }
    Node& node = ctx.scene.nodes[it->second];
    node.instances.push_back(centred(a));
    node.instance_names.push_back("moment " + a.atom.name);
    node.extras["sgv"]["moments"].push_back({a.moment[0], a.moment[1], a.moment[2]});
  }
}

int add_moving_arrow(Context& ctx, const MomentArrow& a, int parent, const std::string& prefix) {
  Transform at_atom;
  at_atom.translation = a.atom.pos;
  at_atom.rotation = geom::quat_from_matrix(geom::frame_y_to(geom::normalized(a.moment)));
  const int node = ctx.add_node(prefix + "moment " + a.atom.name, parent, at_atom);
  Transform tail;
  tail.translation = {0, -0.5 * arrow_length(a), 0};
  ctx.add_node(prefix + "moment arrow " + a.atom.name, node, tail, arrow_mesh_of(ctx, a));
  return node;
}

nlohmann::json moments_json(const Context& ctx, const std::vector<MomentArrow>& arrows) {
  std::map<std::string, int> per_site;
  for (const auto& a : arrows) ++per_site[a.site];
  return {
      {"arrows", arrows.size()},
      {"sites", per_site},
      {"angstrom_per_bohr_magneton", kAngstromPerBohrMagneton},
      {"colour", "by site"},
      {"layer", ctx.layer(Layer::Moments)},
      {"contract",
       "arrows centred on their atoms; an operation maps a moment m to theta det(W) W m: its animation "
       "carries "
       "each arrow with the motion and, where moment_reversal is -1, scales it along itself from 1 through 0 "
       "to -1, so that at the end every arrow is the transformed moment"}};
}

void add_moment_legend(const Context& ctx, nlohmann::json& legend) {
  for (const auto& [key, idx] : ctx.materials) {
    if (key.rfind(kMomentMaterial, 0) != 0) continue;
    const Color& c = ctx.scene.materials[idx].base_color;
    std::string srgb;  // the site colour as listed above
    for (const char* s : kSiteColours)
      if (palette::linear_color(s).r == c.r && palette::linear_color(s).g == c.g &&
          palette::linear_color(s).b == c.b)
        srgb = s;
    legend.push_back({{"material", key},
                      {"color", srgb},
                      {"alpha", 1.0},
                      {"meaning", "magnetic moments of site " + key.substr(std::strlen(kMomentMaterial)) +
                                      " (arrows centred on the atom, 0.6 angstrom per Bohr magneton)"}});
  }
}

}  // namespace sgv::scene::detail
