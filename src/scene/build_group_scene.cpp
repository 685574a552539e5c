// The group scene (seed, section 2): cell and lattice, the general element's orbit, the point-group cluster
// (seed Fig. 1), the characteristic vectors (seed Fig. 8 right), atoms and bonds, then symmetry elements and
// one animation per operation.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <set>
#include <stdexcept>
#include <unordered_map>

#include "context.hpp"
#include "palette.hpp"
#include "sgv/memory.hpp"
#include "sgv/scene/build.hpp"
#include "sgv/scene/meshes.hpp"
#include "sgv/structure/structure_json.hpp"

namespace sgv::scene {

using geom::Affine;
using geom::M3;
using geom::V3;
using namespace geom;  // vector operators on std::array

namespace {

// "#RRGGBB" at 45 %: the darker shade of a primed element.
std::string primed_srgb(std::string_view srgb) {
  static const char* hex = "0123456789ABCDEF";
  std::string out = "#";
  for (int i = 0; i < 3; ++i) {
    const unsigned v = unsigned(std::stoul(std::string(srgb.substr(1 + 2 * i, 2)), nullptr, 16)) * 45 / 100;
    out += hex[v >> 4], out += hex[v & 15];
  }
  return out;
}

constexpr std::array<std::string_view, kLayerCount> kLayerNames{
    "cell",   "atoms",     "bonds",  "motif",      "cluster",        "vectors", "mirrors",
    "glides", "rotations", "screws", "inversions", "rotoinversions", "wyckoff", "moments"};

// The general position of the motif's foot: no special coordinates in any setting (x != y != z, x != 2y,
// ...).
constexpr V3 kMotifFract{0.137, 0.213, 0.319};
constexpr double kEps = 1e-6;

// Crystal Cartesian -> scene: (x, y, z) -> (x, z, -y), proper (det +1), c axis up.
const M3 kCrystalToScene{{{1, 0, 0}, {0, 0, 1}, {0, -1, 0}}};

double wrap01(double x) {
  double f = x - std::floor(x);
  return f >= 1.0 - 1e-9 ? 0.0 : f;
}

}  // namespace

std::string_view layer_name(Layer l) {
  return kLayerNames[static_cast<int>(l)];
}

std::vector<Layer> all_layers() {
  std::vector<Layer> v;
  for (int i = 0; i < kLayerCount; ++i) v.push_back(static_cast<Layer>(i));
  return v;
}

std::vector<Layer> default_layers() {
  std::vector<Layer> v = all_layers();
  v.erase(std::find(v.begin(), v.end(), Layer::Wyckoff));
  return v;
}

std::vector<Layer> parse_layers(std::string_view list) {
  std::vector<Layer> out;
  // "+wyckoff" (any word with a leading '+'): the default layers and these
  if (list.find('+') != std::string_view::npos) out = default_layers();
  size_t pos = 0;
  while (pos <= list.size()) {
    size_t comma = list.find(',', pos);
    if (comma == std::string_view::npos) comma = list.size();
    std::string_view word = list.substr(pos, comma - pos);
    while (!word.empty() && word.front() == ' ') word.remove_prefix(1);
    while (!word.empty() && word.back() == ' ') word.remove_suffix(1);
    if (!word.empty() && word.front() == '+') word.remove_prefix(1);
    auto it = std::find(kLayerNames.begin(), kLayerNames.end(), word);
    if (it == kLayerNames.end()) {
      std::string known;
      for (auto n : kLayerNames) known += (known.empty() ? "" : ",") + std::string(n);
      throw std::invalid_argument("unknown layer '" + std::string(word) + "' (layers: " + known + ")");
    }
    Layer l = static_cast<Layer>(it - kLayerNames.begin());
    if (std::find(out.begin(), out.end(), l) == out.end()) out.push_back(l);
    pos = comma + 1;
  }
  return out;
}

std::array<bool, 3> periodic_directions(GroupKind kind) {
  switch (kind) {
    case GroupKind::Layer:
      return {true, true, false};
    case GroupKind::Rod:
      return {false, false, true};
    case GroupKind::Frieze:
      return {true, false, false};
    default:
      return {true, true, true};
  }
}

Box scene_box(const SceneOptions& o) {
  Box b;
  b.periodic = periodic_directions(o.kind);
  for (int i = 0; i < 3; ++i) {
    b.hi[i] = o.cells[i];
    // the slab, cylinder or band about the layer, rod or frieze (a frieze keeps z in [0, 1])
    if (!b.periodic[i] && !(o.kind == GroupKind::Frieze && i == 2)) b.lo[i] = -1;
  }
  return b;
}

std::size_t estimate_scene_nodes(const SpaceGroup& group, const SceneOptions& o, const StructureInput* s) {
  auto has = [&](Layer l) { return std::find(o.layers.begin(), o.layers.end(), l) != o.layers.end(); };
  std::size_t n1 = std::size_t(std::max(o.cells[0], 0)), n2 = std::size_t(std::max(o.cells[1], 0)),
              n3 = std::size_t(std::max(o.cells[2], 0));
  std::size_t cells = n1 * n2 * n3;
  std::size_t ops = std::max<std::size_t>(group.operations.size(), 1);
  // Atoms and bonds are instances (one node each only where the profile expands instances). Before the layout
  // (no copies yet): every atom at all (n1+1)(n2+1)(n3+1) offsets, about 3 bonds per atom.
  const bool laid_out = s && !s->copies.empty();
  std::size_t atoms = !s ? 0 : laid_out ? s->copies.size() : s->atoms.size() * (n1 + 1) * (n2 + 1) * (n3 + 1);
  std::size_t bonds = !s ? 0 : laid_out ? s->bonds.size() : 3 * atoms;
  std::size_t n = 64;
  if (has(Layer::Atoms) && !o.compact_atoms) n += atoms;
  if (has(Layer::Bonds)) n += bonds;
  if (has(Layer::Cell))
    n += group.centring.size() * (n1 + 1) * (n2 + 1) * (n3 + 1) +          // lattice points
         (n1 + 1) * (n2 + 1) + (n2 + 1) * (n3 + 1) + (n1 + 1) * (n3 + 1);  // cell edges
  if (has(Layer::Motif)) n += ops * cells;
  if (has(Layer::Cluster)) n += 2 * ops;
  bool elements = false;
  for (Layer l : {Layer::Mirrors, Layer::Glides, Layer::Rotations, Layer::Screws, Layer::Inversions,
                  Layer::Rotoinversions})
    elements = elements || has(l);
  if (elements)
    n += 6 * ops * (o.elements_in_one_cell ? 1 : cells);  // parts per element (rod, symbols, arcs)
  // Wyckoff positions (at most 26 special ones): points and lines are instances, planes one node each (a
  // plane position has at most |G| / 2 planes per cell, stacked along the box), two nodes per moving copy.
  if (has(Layer::Wyckoff)) n += 26 * (2 * ops + 4) + ops * (o.elements_in_one_cell ? 3 : n1 + n2 + n3);
  // Moments: an arrow per atom with a moment, and two nodes per arrow in each operation's moving copy.
  if (has(Layer::Moments) && s && detail::has_moments(*s)) {
    std::size_t magnetic = 0;
    if (laid_out)
      for (const auto& c : s->copies) magnetic += s->atoms[c.atom].has_moment;
    else
      for (const auto& a : s->atoms) magnetic += a.has_moment;
    if (!laid_out) magnetic *= (n1 + 1) * (n2 + 1) * (n3 + 1);
    n += magnetic * (1 + 3 * ops);
  }
  // Animations: pivot nodes and the moving copy per operation (with the structure, its atoms too).
  n += 6 * ops + (o.animate == AnimateWhat::Structure ? ops * (atoms * 3 + 1) : ops);
  return n;
}

void check_scene_options(const SpaceGroup& group, const SceneOptions& o, const StructureInput* s) {
  for (int n : o.cells) {
    if (n < 1)
      throw std::invalid_argument("--cells must be at least 1 in each direction (got " + std::to_string(n) +
                                  ")");
    if (n > kMaxCellsPerAxis)
      throw std::invalid_argument("--cells " + std::to_string(n) + " is too large: at most " +
                                  std::to_string(kMaxCellsPerAxis) + " cells per direction");
  }
  const std::array<bool, 3> periodic = periodic_directions(o.kind);
  static const char* axis_names[3] = {"a", "b", "c"};
  for (int i = 0; i < 3; ++i)
    if (!periodic[i] && o.cells[i] != 1)
      throw std::invalid_argument(
          std::string("a ") + std::string(to_string(o.kind)) + " is not periodic along " + axis_names[i] +
          ": its cell count there must be 1 (got " + std::to_string(o.cells[i]) + ")");
  if (!(o.seconds_per_operation > 0) || o.seconds_per_operation > 3600)
    throw std::invalid_argument("--seconds must be in (0, 3600] (got " +
                                std::to_string(o.seconds_per_operation) + ")");
  if (s)
    for (const auto& a : s->atoms)
      if (!element_number(a.element))
        throw std::invalid_argument("structure: atom '" + a.label + "': '" + a.element +
                                    "' is not an element symbol");
  if (o.compact_atoms && s) {
    std::size_t atoms = s->copies.size();
    if (atoms == 0) {  // before the layout: every atom at all (n1+1)(n2+1)(n3+1) offsets
      atoms = s->atoms.size();
      for (int n : o.cells) atoms *= std::size_t(n) + 1;
    }
    if (atoms > kMaxAtomOffsets)
      throw std::invalid_argument("--cells " + std::to_string(o.cells[0]) + "," + std::to_string(o.cells[1]) +
                                  "," + std::to_string(o.cells[2]) + " is too large: about " +
                                  std::to_string(atoms) + " atoms, the limit is " +
                                  std::to_string(kMaxAtomOffsets));
  }
  std::size_t est = estimate_scene_nodes(group, o, s);
  if (est > kMaxSceneNodes)
    throw std::invalid_argument(
        "--cells " + std::to_string(o.cells[0]) + "," + std::to_string(o.cells[1]) + "," +
        std::to_string(o.cells[2]) + " is too large: about " + std::to_string(est) + " nodes, the limit is " +
        std::to_string(kMaxSceneNodes) + " (try fewer cells, or --layers without the per-cell elements)");
}

namespace detail {

std::string Context::unique_name(const std::string& base) {
  std::string b = base.substr(0, kMaxName);
  if (names.insert(b).second) return b;
  for (int k = 2;; ++k) {
    std::string suffix = " #" + std::to_string(k);
    std::string cand = base.substr(0, kMaxName - suffix.size()) + suffix;
    if (names.insert(cand).second) return cand;
  }
}

int Context::material(const std::string& key) {
  auto it = materials.find(key);
  if (it != materials.end()) return it->second;
  const bool primed =
      key.size() > std::strlen(kPrimedSuffix) &&
      key.compare(key.size() - std::strlen(kPrimedSuffix), std::string::npos, kPrimedSuffix) == 0;
  const auto& e = palette::entry(primed ? key.substr(0, key.size() - std::strlen(kPrimedSuffix)) : key);
  Material m;
  m.name = key;
  m.base_color = palette::linear_color(primed ? primed_srgb(e.srgb) : std::string(e.srgb), e.alpha);
  m.roughness = 0.45f;
  if (e.alpha < 1.0f) {
    m.blend = true;
    m.double_sided = true;
  }
  if (key.rfind("highlight", 0) == 0) m.emissive = palette::linear_color(e.srgb);
  scene.materials.push_back(m);
  int idx = int(scene.materials.size()) - 1;
  materials[key] = idx;
  return idx;
}

int Context::mesh(const std::string& key, const std::function<Mesh()>& make) {
  auto it = meshes.find(key);
  if (it != meshes.end()) return it->second;
  Mesh m = make();
  m.name = key;
  scene.meshes.push_back(std::move(m));
  int idx = int(scene.meshes.size()) - 1;
  meshes[key] = idx;
  return idx;
}

int Context::add_node(const std::string& name, int parent, const Transform& tr, int mesh_index) {
  Node n;
  n.name = unique_name(name);
  n.transform = tr;
  n.mesh = mesh_index;
  scene.nodes.push_back(std::move(n));
  int idx = int(scene.nodes.size()) - 1;
  if (parent >= 0)
    scene.nodes[parent].children.push_back(idx);
  else
    scene.roots.push_back(idx);
  return idx;
}

Affine Context::to_scene(const Op& op) const {
  M3 W{};
  V3 w{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) W[i][j] = op.rot[i][j];
    w[i] = double(op.tran[i]) / kDen;
  }
  Affine g;
  g.L = geom::mul(geom::mul(M, W), Minv);
  g.t = geom::mul(M, w) + origin - geom::mul(g.L, origin);
  return g;
}

}  // namespace detail

namespace detail {

double atom_radius(const std::string& element) {
  return 0.35 * palette::element_style(element).covalent_radius + 0.1;
}

// Partial occupancy (a mixed or split site) is drawn translucent, with the occupancy as opacity.
std::string occupancy_text(double occupancy) {
  if (occupancy >= 1 - 1e-6) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, " occupancy %.3g", occupancy);
  return buf;
}

int atom_mesh(Context& ctx, const std::string& element, double occupancy) {
  std::string key = "atom " + element + occupancy_text(occupancy);
  return ctx.mesh("sphere " + key, [&] {
    int mat;
    auto it = ctx.materials.find(key);
    if (it != ctx.materials.end()) {
      mat = it->second;
    } else {
      Material m;
      m.name = key;
      m.base_color = palette::linear_color(palette::element_style(element).srgb);
      if (occupancy < 1 - 1e-6) {
        m.base_color.a = static_cast<float>(std::clamp(occupancy, 0.15, 1.0));
        m.blend = true;
      }
      ctx.scene.materials.push_back(m);
      mat = int(ctx.scene.materials.size()) - 1;
      ctx.materials[key] = mat;
    }
    return sphere_mesh("", mat, 1.0, 16);
  });
}

// Atoms as one node per element and occupancy (in order of first appearance), each atom an instance of its
// node. `n` atoms; kind_of(i) indexes `kinds`; pos(i) and name(i) give the atom's scene position and name.
// Every node's instances are counted first and allocated once (a million atoms: no regrowth, no copies).
struct AtomKind {
  std::string element;
  double occupancy = 1;
};
template <typename KindOf, typename Pos, typename Name>
void add_atoms(Context& ctx, std::size_t n, const std::vector<AtomKind>& kinds, KindOf kind_of, Pos pos,
               Name name, int parent, const std::string& prefix) {
  struct Group {
    int node = -1;
    double radius = 0;
    std::size_t count = 0;
  };
  std::map<std::string, int> group_by_key;
  std::vector<int> group_of_kind;
  std::vector<Group> groups;
  for (const auto& k : kinds) {
    auto [it, fresh] = group_by_key.try_emplace(k.element + occupancy_text(k.occupancy), int(groups.size()));
    if (fresh) groups.push_back({-1, atom_radius(k.element), 0});
    group_of_kind.push_back(it->second);
  }
  for (std::size_t i = 0; i < n; ++i) {
    int k = kind_of(i);
    Group& g = groups[group_of_kind[k]];
    if (g.node < 0)
      g.node = ctx.add_node(prefix + kinds[k].element + occupancy_text(kinds[k].occupancy), parent, {},
                            atom_mesh(ctx, kinds[k].element, kinds[k].occupancy));
    ++g.count;
  }
  const bool compact = ctx.options.compact_atoms;
  for (const auto& g : groups) {
    if (g.node < 0) continue;
    Node& node = ctx.scene.nodes[g.node];
    if (compact) {
      const float r = static_cast<float>(g.radius);
      node.offset_scale = {r, r, r};
      node.instance_offsets.reserve(g.count);
      advise_huge_pages(node.instance_offsets);
      continue;
    }
    node.instances.reserve(g.count);
    advise_huge_pages(node.instances);
    if (!ctx.options.atom_instance_names) continue;
    node.instance_names.reserve(g.count);
    advise_huge_pages(node.instance_names);
  }
  for (std::size_t i = 0; i < n && compact; ++i) {
    const auto p = pos(i);
    ctx.scene.nodes[groups[group_of_kind[kind_of(i)]].node].instance_offsets.push_back(
        {static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])});
  }
  for (std::size_t i = 0; i < n && !compact; ++i) {
    const Group& g = groups[group_of_kind[kind_of(i)]];
    Transform tr;
    tr.translation = pos(i);
    tr.scale = {g.radius, g.radius, g.radius};
    Node& node = ctx.scene.nodes[g.node];
    node.instances.push_back(tr);
    if (ctx.options.atom_instance_names) node.instance_names.push_back(name(i));
  }
}

void add_atom_nodes(Context& ctx, const std::vector<DrawnAtom>& atoms, int parent,
                    const std::string& prefix) {
  std::vector<AtomKind> kinds;
  std::map<std::pair<std::string, double>, int> kind_index;
  std::vector<int> kind_of(atoms.size());
  for (std::size_t i = 0; i < atoms.size(); ++i) {
    auto [it, fresh] = kind_index.try_emplace({atoms[i].element, atoms[i].occupancy}, int(kinds.size()));
    if (fresh) kinds.push_back({atoms[i].element, atoms[i].occupancy});
    kind_of[i] = it->second;
  }
  add_atoms(
      ctx, atoms.size(), kinds, [&](std::size_t i) { return kind_of[i]; },
      [&](std::size_t i) { return atoms[i].pos; },
      [&](std::size_t i) -> const std::string& { return atoms[i].name; }, parent, prefix);
}

}  // namespace detail

namespace {

using detail::Context;
using detail::DrawnAtom;

// A rod (the shared unit cylinder) from p to q as a TRS.
Transform rod_between(const V3& p, const V3& q, double r) {
  V3 d = q - p;
  double len = geom::norm(d);
  Transform tr;
  tr.translation = p;
  tr.rotation = geom::quat_from_matrix(geom::frame_y_to(geom::normalized(d)));
  tr.scale = {r, len, r};
  return tr;
}

Transform at(const V3& p) {
  Transform tr;
  tr.translation = p;
  return tr;
}

void add_cell(Context& ctx, const SpaceGroup& group) {
  int root = ctx.layer(Layer::Cell);
  auto [n1, n2, n3] = ctx.options.cells;
  int cyl = ctx.mesh("rod cell edge", [&] { return cylinder_mesh("", ctx.material("cell edge"), 8); });
  const std::array<int, 3> n{n1, n2, n3};
  const char* axis_names[3] = {"a", "b", "c"};
  // A subperiodic group's lattice spans only its periodic directions: its cell edges lie in the layer's
  // plane z = 0, on the rod's axis, on the frieze's line (the extent across is drawn by add_extent).
  const std::array<bool, 3>& periodic = ctx.box.periodic;
  auto last = [&](int d) { return periodic[d] ? n[d] : 0; };
  for (int axis = 0; axis < 3; ++axis) {
    if (!periodic[axis]) continue;
    int u = (axis + 1) % 3, v = (axis + 2) % 3;
    int node = ctx.add_node(std::string("cell edges along ") + axis_names[axis], root, {}, cyl);
    for (int i = 0; i <= last(u); ++i)
      for (int j = 0; j <= last(v); ++j) {
        V3 f{};
        f[u] = i;
        f[v] = j;
        V3 g = f;
        g[axis] = n[axis];
        ctx.scene.nodes[node].instances.push_back(
            rod_between(ctx.to_scene(f), ctx.to_scene(g), ctx.rod_radius * 0.6));
      }
  }
  if (ctx.options.lattice_free()) return;  // point groups: no lattice
  int ball = ctx.mesh("sphere lattice point",
                      [&] { return sphere_mesh("", ctx.material("lattice point"), 1.0, 12); });
  int node = ctx.add_node("lattice points", root, {}, ball);
  double r = ctx.rod_radius * 2.2;
  std::vector<std::string> inames;
  for (const Op& c : group.centring) {
    V3 t{double(c.tran[0]) / kDen, double(c.tran[1]) / kDen, double(c.tran[2]) / kDen};
    for (int i = periodic[0] ? -1 : 0; i <= last(0); ++i)
      for (int j = periodic[1] ? -1 : 0; j <= last(1); ++j)
        for (int k = periodic[2] ? -1 : 0; k <= last(2); ++k) {
          V3 f{wrap01(t[0]) + i, wrap01(t[1]) + j, wrap01(t[2]) + k};
          bool inside = true;
          for (int d = 0; d < 3; ++d) inside = inside && f[d] > -kEps && f[d] < n[d] + kEps;
          if (!inside) continue;
          Transform tr = at(ctx.to_scene(f));
          tr.scale = {r, r, r};
          ctx.scene.nodes[node].instances.push_back(tr);
        }
  }
}

// The extent across a subperiodic group's lattice, translucent (material "slab"): a layer's slab over the
// drawn cells, a rod's cylinder (the largest in the drawn prism), a frieze's band in the plane z = 0.
void add_extent(Context& ctx) {
  const Box& b = ctx.box;
  const int root = ctx.layer(Layer::Cell);
  auto corner = [&](int x, int y, int z) { return ctx.to_scene(V3{double(x), double(y), double(z)}); };
  if (ctx.options.kind == GroupKind::Layer) {
    std::vector<Vec3d> base{corner(b.lo[0], b.lo[1], b.lo[2]), corner(b.hi[0], b.lo[1], b.lo[2]),
                            corner(b.hi[0], b.hi[1], b.lo[2]), corner(b.lo[0], b.hi[1], b.lo[2])};
    const V3 h = corner(b.lo[0], b.lo[1], b.hi[2]) - corner(b.lo[0], b.lo[1], b.lo[2]);
    int mesh = ctx.mesh("slab", [&] { return prism_mesh("", ctx.material("slab"), base, h); });
    ctx.add_node("slab", root, {}, mesh);
  } else if (ctx.options.kind == GroupKind::Rod) {
    int mesh = ctx.mesh("cylinder slab", [&] { return cylinder_mesh("", ctx.material("slab"), 48); });
    Transform tr = rod_between(corner(0, 0, b.lo[2]), corner(0, 0, b.hi[2]), ctx.rod_extent);
    tr.scale[0] = tr.scale[2] = ctx.rod_extent;
    ctx.add_node("cylinder", root, tr, mesh);
  } else if (ctx.options.kind == GroupKind::Frieze) {
    std::vector<Vec3d> band{corner(b.lo[0], b.lo[1], 0), corner(b.hi[0], b.lo[1], 0),
                            corner(b.hi[0], b.hi[1], 0), corner(b.lo[0], b.hi[1], 0)};
    int mesh = ctx.mesh("band", [&] { return polygon_mesh("", ctx.material("slab"), band); });
    ctx.add_node("band", root, {}, mesh);
  }
}

// Copies of the motif: one node per handedness, the copies as instances named by their operation.
struct CopySet {
  int node = -1;
  std::vector<std::string> names;
};

void add_motif_orbit(Context& ctx, const SpaceGroup& group, int motif_proper, int motif_improper,
                     const Affine& start) {
  int root = ctx.layer(Layer::Motif);
  int proper = ctx.add_node("motif proper copies", root, {}, motif_proper);
  int improper = ctx.add_node("motif improper copies", root, {}, motif_improper);
  auto [n1, n2, n3] = ctx.options.cells;
  for (const Operation& operation : group.operations) {
    const Op& op = operation.op;
    // Reduce the image of the foot into cell (0,0,0), then repeat over the box.
    V3 img{};
    for (int i = 0; i < 3; ++i) {
      img[i] = double(op.tran[i]) / kDen;
      for (int j = 0; j < 3; ++j) img[i] += op.rot[i][j] * kMotifFract[j];
    }
    IVec3 base{};
    const std::array<bool, 3>& periodic = ctx.box.periodic;  // no lattice translation across a layer or rod
    for (int i = 0; i < 3; ++i)
      if (periodic[i]) base[i] = -int(std::floor(img[i] + 1e-9)) * kDen;
    if (ctx.options.lattice_free()) base = {0, 0, 0};
    int m1 = ctx.options.lattice_free() || !periodic[0] ? 1 : n1,
        m2 = ctx.options.lattice_free() || !periodic[1] ? 1 : n2,
        m3 = ctx.options.lattice_free() || !periodic[2] ? 1 : n3;
    for (int i = 0; i < m1; ++i)
      for (int j = 0; j < m2; ++j)
        for (int k = 0; k < m3; ++k) {
          Op shifted = op;
          IVec3 cellv{i, j, k};
          for (int d = 0; d < 3; ++d) shifted.tran[d] += base[d] + cellv[d] * kDen;
          Affine g = ctx.to_scene(shifted) * start;
          int node = op.is_proper() ? proper : improper;
          ctx.scene.nodes[node].instances.push_back(geom::trs_of(g));
          ctx.scene.nodes[node].instance_names.push_back("motif " + shifted.triplet());
        }
  }
}

void add_cluster(Context& ctx, const SpaceGroup& group, int motif_proper, int motif_improper,
                 const V3& centre) {
  int root = ctx.layer(Layer::Cluster);
  int proper = ctx.add_node("cluster proper copies", root, {}, motif_proper);
  int improper = ctx.add_node("cluster improper copies", root, {}, motif_improper);
  // The motif next to the invariant point, in a direction on no plane and no axis of any point group.
  V3 offset = (1.6 * ctx.motif_size) * geom::normalized(V3{0.53, 0.31, 0.79});
  Affine start;
  start.t = centre + offset;
  std::set<IMat3> seen;
  for (const Operation& operation : group.operations) {
    if (!seen.insert(operation.op.rot).second) continue;  // the point group: distinct linear parts
    Op linear = operation.op;
    linear.tran = {0, 0, 0};
    Affine g = ctx.to_scene(linear);  // about fractional 0,0,0; move to the invariant point
    Affine about;
    about.L = g.L;
    about.t = centre - geom::mul(g.L, centre);
    int node = linear.is_proper() ? proper : improper;
    ctx.scene.nodes[node].instances.push_back(geom::trs_of(about * start));
    ctx.scene.nodes[node].instance_names.push_back("cluster " + linear.triplet());
  }
  int dot = ctx.mesh("sphere point", [&] { return sphere_mesh("", ctx.material("point"), 1.0, 12); });
  Transform tr = at(centre);
  double r = ctx.rod_radius * 2.5;
  tr.scale = {r, r, r};
  ctx.add_node("cluster invariant point", root, tr, dot);
}

void add_vectors(Context& ctx, const SpaceGroup& group, const V3& centre) {
  int root = ctx.layer(Layer::Vectors);
  double len = 3.0 * ctx.motif_size;
  const char* labels[3] = {"a", "b", "c"};
  for (int i = 0; i < 3; ++i) {
    V3 v = geom::mul(kCrystalToScene, group.characteristic_vectors[i]);
    if (geom::norm(v) < 1e-9) continue;
    std::string key = std::string("vector ") + labels[i];
    int mesh =
        ctx.mesh("arrow " + key, [&] { return arrow_mesh("", ctx.material(key), len, ctx.rod_radius); });
    Transform tr = at(centre);
    tr.rotation = geom::quat_from_matrix(geom::frame_y_to(geom::normalized(v)));
    int node = ctx.add_node("characteristic vector " + std::string(labels[i]), root, tr, mesh);
    ctx.scene.nodes[node].extras["sgv"] = {
        {"label", labels[i]},
        {"vector", {v[0], v[1], v[2]}},
        {"crystal_cartesian",
         {group.characteristic_vectors[i][0], group.characteristic_vectors[i][1],
          group.characteristic_vectors[i][2]}}};
  }
}

V3 copy_fract(const StructureAtom& a, const AtomCopy& c) {
  return {a.fract[0] + c.offset[0], a.fract[1] + c.offset[1], a.fract[2] + c.offset[2]};
}
// "Na1 [3,0,12]" (std::to_chars: this runs once per atom)
std::string copy_name(const StructureAtom& a, const AtomCopy& c) {
  const std::string& label = a.label.empty() ? a.element : a.label;
  char buf[48];
  char* p = buf;
  *p++ = ' ';
  *p++ = '[';
  for (int k = 0; k < 3; ++k) {
    p = std::to_chars(p, buf + sizeof buf - 2, c.offset[k]).ptr;
    *p++ = k < 2 ? ',' : ']';
  }
  std::string name;
  name.reserve(label.size() + std::size_t(p - buf));
  name += label;
  name.append(buf, p);
  return name;
}

// Throws std::invalid_argument unless the structure is laid out: copies of existing atoms, bonds between
// copies.
void check_layout(const StructureInput& s) {
  if (s.copies.empty() && !s.atoms.empty())
    throw std::invalid_argument(
        "structure: the atoms are not laid out in the block of cells (see structure_input)");
  for (const auto& c : s.copies)
    if (c.atom < 0 || std::size_t(c.atom) >= s.atoms.size())
      throw std::invalid_argument("structure: atom copy of atom " + std::to_string(c.atom) + " out of range");
  for (auto [i, j] : s.bonds)
    if (i < 0 || j < 0 || std::size_t(i) >= s.copies.size() || std::size_t(j) >= s.copies.size())
      throw std::invalid_argument("structure: bond " + std::to_string(i) + "-" + std::to_string(j) +
                                  " between atoms that are not drawn");
}

// The drawn copies with their scene positions and names (bonds and --animate structure need them listed).
std::vector<DrawnAtom> atoms_in_box(const Context& ctx, const StructureInput& s) {
  std::vector<DrawnAtom> out;
  out.reserve(s.copies.size());
  for (const auto& c : s.copies) {
    const auto& a = s.atoms[c.atom];
    out.push_back({a.element, copy_name(a, c), ctx.to_scene(copy_fract(a, c)), a.occupancy});
  }
  return out;
}

// Bonds from the structure stage (find_bonds: covalent radii, its cut-off factor), one rod each.
void add_bonds(Context& ctx, const std::vector<DrawnAtom>& atoms, const StructureInput& s) {
  int root = ctx.layer(Layer::Bonds);
  int cyl = ctx.mesh("rod bond", [&] { return cylinder_mesh("", ctx.material("bond"), 10); });
  int node = ctx.add_node("bonds", root, {}, cyl);
  ctx.scene.nodes[node].instances.reserve(s.bonds.size());
  for (auto [i, j] : s.bonds)
    ctx.scene.nodes[node].instances.push_back(rod_between(atoms[i].pos, atoms[j].pos, ctx.rod_radius * 1.5));
}

// Each atom node (one per element and occupancy, its instances named "label [i,j,k]") lists the Wyckoff
// positions of its cell atoms by label: extras.sgv.sites = {"C1": {wyckoff, multiplicity, site_symmetry}}.
void add_atom_sites(Context& ctx, const StructureInput& s) {
  std::map<std::string, int> by_name;
  for (int child : ctx.scene.nodes[ctx.layer(Layer::Atoms)].children)
    by_name[ctx.scene.nodes[child].name] = child;
  for (const auto& a : s.atoms) {
    if (a.wyckoff.empty()) continue;
    auto it = by_name.find("atoms " + a.element + detail::occupancy_text(a.occupancy));
    if (it == by_name.end()) continue;
    ctx.scene.nodes[it->second].extras["sgv"]["sites"][a.label.empty() ? a.element : a.label] = {
        {"wyckoff", a.wyckoff}, {"multiplicity", a.multiplicity}, {"site_symmetry", a.site_symmetry}};
  }
}

nlohmann::json versor_json(const ga::Versor& v) {
  nlohmann::json c = nlohmann::json::array();
  for (double x : v.mv.c) c.push_back(std::fabs(x) < 1e-15 ? 0.0 : x);
  return {{"parity", v.parity},
          {"coefficients", c},
          {"blade_order", "index = bitmask over (e1, e2, e3, e+, e-), factors in increasing order"}};
}

}  // namespace

StructureInput structure_input(const Structure& s, const std::array<int, 3>& cells, const BondOptions* bonds,
                               const std::array<bool, 3>& periodic) {
  StructureInput in;
  in.name = s.name;
  in.about.name = display_name(s);
  in.about.formula = formula_of(s, &in.about.z);
  in.about.source = s.about.database;
  if (!s.about.doi.empty()) in.about.source += (in.about.source.empty() ? "doi:" : ", doi:") + s.about.doi;
  in.about.block = s.block;
  for (const auto& a : s.sites)
    in.about.sites.push_back({a.element, a.label, a.fract, a.occupancy, {}, 0, {}});
  in.atoms.reserve(s.atoms.size());
  const bool space = periodic == std::array<bool, 3>{true, true, true};
  const std::vector<AtomWyckoff> wyckoff =
      space ? atom_wyckoff_positions(s) : std::vector<AtomWyckoff>(s.atoms.size());
  for (std::size_t i = 0; i < s.atoms.size(); ++i) {
    const Atom& a = s.atoms[i];
    in.atoms.push_back({a.element, a.label, a.fract, a.occupancy, wyckoff[i].letter, wyckoff[i].multiplicity,
                        wyckoff[i].site_symmetry, s.sites[a.site].has_moment, a.moment});
  }
  const IVec3 n{cells[0], cells[1], cells[2]};
  if (!bonds) {
    in.copies = display_offsets(s, n, periodic);  // 16 bytes per atom, no positions
    return in;
  }
  std::vector<DisplayAtom> shown = display_atoms(s, n, periodic);
  in.copies.reserve(shown.size());
  for (const auto& d : shown) in.copies.push_back({d.atom, d.offset});
  for (const Bond& b : find_bonds(s, shown, *bonds)) in.bonds.push_back({b.a, b.b});
  return in;
}

MagneticMarks magnetic_marks(const MagneticSpaceGroup& g) {
  MagneticMarks m;
  m.grey = g.grey();
  std::set<Op> unprimed;
  for (const MagneticOperation& o : g.operations)
    if (o.time_reversal > 0) unprimed.insert(o.operation.op);
  for (const MagneticOperation& o : g.operations)
    if (o.time_reversal < 0 && !unprimed.count(o.operation.op)) m.primed.insert(o.operation.op);
  m.info = {{"uni_number", g.info.uni_number},
            {"bns_number", g.info.bns_number},
            {"bns_symbol", g.info.bns_symbol},
            {"og_number", g.info.og_number},
            {"og_symbol", g.info.og_symbol},
            {"type", g.info.type},
            {"grey", m.grey}};
  if (m.grey) m.info["note"] = "grey group: every operation also occurs combined with time reversal 1'";
  return m;
}

std::optional<MagneticMarks> magnetic_marks(const Structure& s) {
  if (s.time_reversal.empty()) return std::nullopt;
  MagneticMarks m;
  for (std::size_t k = 0; k < s.ops.size() && k < s.time_reversal.size(); ++k)
    if (s.time_reversal[k] < 0) m.primed.insert(s.ops[k].wrapped());
  m.info = {{"source", "magnetic CIF"}, {"grey", false}, {"primed_operations", m.primed.size()}};
  return m;
}

Scene build_group_scene(const SpaceGroup& group, const SceneOptions& options,
                        const StructureInput* structure) {
  check_scene_options(group, options, structure);
  Scene scene;
  Context ctx(scene, options);
  scene.name = group.setting.hm.empty() ? "group" : group.setting.hm;

  // Frame: the box of cells is centred on the scene origin.
  ctx.crystal_to_scene = kCrystalToScene;
  ctx.M = geom::mul(kCrystalToScene, group.basis);
  ctx.Minv = geom::inverse(ctx.M);
  auto [n1, n2, n3] = options.cells;
  ctx.box = scene_box(options);
  ctx.origin =
      -geom::mul(ctx.M, V3{(ctx.box.lo[0] + ctx.box.hi[0]) / 2.0, (ctx.box.lo[1] + ctx.box.hi[1]) / 2.0,
                           (ctx.box.lo[2] + ctx.box.hi[2]) / 2.0});
  double la = geom::norm(geom::column(ctx.M, 0)), lb = geom::norm(geom::column(ctx.M, 1)),
         lc = geom::norm(geom::column(ctx.M, 2));
  double volume = std::fabs(geom::det(ctx.M));
  double order = std::max<double>(group.operations.size(), 1);
  ctx.rod_radius = 0.008 * (la + lb + lc) / 3;
  ctx.motif_size = std::min(0.18 * std::min({la, lb, lc}), 0.9 * std::cbrt(volume / order));
  // A layer's or frieze's c only sets the scale of its slab or band: the size follows the plane's a and b.
  if (options.kind == GroupKind::Layer)
    ctx.motif_size = std::min(0.18 * std::min(la, lb), 0.9 * std::cbrt(volume / order));
  if (options.kind == GroupKind::Frieze) {
    const double area = geom::norm(geom::cross(geom::column(ctx.M, 0), geom::column(ctx.M, 1)));
    ctx.motif_size = std::min(0.18 * std::min(la, lb), 0.9 * std::sqrt(area / order));
  }

  const bool moments = structure && detail::has_moments(*structure);
  for (Layer l : all_layers())
    if (std::find(options.layers.begin(), options.layers.end(), l) != options.layers.end() &&
        (l != Layer::Moments || moments))
      ctx.layer_nodes[l] = ctx.add_node(std::string(layer_name(l)), -1);

  int motif_proper =
      ctx.mesh("motif proper", [&] { return motif_mesh("", ctx.material("motif proper"), ctx.motif_size); });
  int motif_improper = ctx.mesh(
      "motif improper", [&] { return motif_mesh("", ctx.material("motif improper"), ctx.motif_size); });
  Affine motif_start;
  motif_start.t = ctx.to_scene(kMotifFract);
  V3 centre = ctx.to_scene(V3{group.invariant_point[0], group.invariant_point[1], group.invariant_point[2]});
  if (options.lattice_free())  // next to the invariant point, off every plane and axis through it
    motif_start.t = centre + (0.28 * std::min({la, lb, lc})) * geom::normalized(V3{0.53, 0.31, 0.79});
  ctx.motif_foot = motif_start.t;

  if (options.kind == GroupKind::Rod) {  // the inscribed radius of the prism [-1, 1]^2 about the c axis
    const V3 a = geom::column(ctx.M, 0), b = geom::column(ctx.M, 1);
    ctx.rod_extent = geom::norm(geom::cross(a, b)) / std::max(geom::norm(a), geom::norm(b));
  }
  if (ctx.has_layer(Layer::Cell)) add_cell(ctx, group);
  if (ctx.has_layer(Layer::Cell) && is_subperiodic(options.kind)) add_extent(ctx);
  if (ctx.has_layer(Layer::Motif)) add_motif_orbit(ctx, group, motif_proper, motif_improper, motif_start);
  if (ctx.has_layer(Layer::Cluster)) add_cluster(ctx, group, motif_proper, motif_improper, centre);
  if (ctx.has_layer(Layer::Vectors)) add_vectors(ctx, group, centre);
  std::vector<DrawnAtom> drawn;  // the structure copy each animation moves (--animate structure)
  if (structure) check_layout(*structure);
  if (structure && ctx.has_layer(Layer::Atoms)) {  // a million atoms: straight from the copies into instances
    const StructureInput& st = *structure;
    std::vector<detail::AtomKind> kinds;
    for (const auto& a : st.atoms) kinds.push_back({a.element, a.occupancy});
    detail::add_atoms(
        ctx, st.copies.size(), kinds, [&](std::size_t i) { return st.copies[i].atom; },
        [&](std::size_t i) { return ctx.to_scene(copy_fract(st.atoms[st.copies[i].atom], st.copies[i])); },
        [&](std::size_t i) { return copy_name(st.atoms[st.copies[i].atom], st.copies[i]); },
        ctx.layer(Layer::Atoms), "atoms ");
    add_atom_sites(ctx, st);
  }
  if (structure && (ctx.has_layer(Layer::Bonds) || options.animate == AnimateWhat::Structure)) {
    auto atoms = atoms_in_box(ctx, *structure);
    if (ctx.has_layer(Layer::Bonds)) add_bonds(ctx, atoms, *structure);
    if (options.animate == AnimateWhat::Structure) drawn = std::move(atoms);
  }
  std::vector<detail::MomentArrow> arrows;
  if (structure && ctx.has_layer(Layer::Moments)) {
    arrows = detail::moment_arrows(ctx, *structure);
    detail::add_moments(ctx, arrows);
  }
  detail::add_elements(ctx, group, centre);
  detail::add_animations(ctx, group, motif_start, drawn, arrows);
  nlohmann::json wyckoff = detail::add_wyckoff(ctx, group, motif_start);

  // Metadata contract (docs/scene.md): scenes[0].extras.sgv.
  nlohmann::json sgv;
  nlohmann::json basis = nlohmann::json::array();
  for (int j = 0; j < 3; ++j) {
    V3 col = geom::column(ctx.M, j);
    basis.push_back({col[0], col[1], col[2]});
  }
  sgv["basis"] = basis;
  sgv["origin"] = {ctx.origin[0], ctx.origin[1], ctx.origin[2]};
  sgv["kind"] = to_string(options.kind);
  sgv["number"] = group.setting.number;  // within its kind: 1..230, 1..17 or 1..32
  sgv["hall_number"] = group.setting.hall_number;
  sgv["hm"] = group.setting.hm;
  sgv["hm_full"] = group.setting.hm_full;
  sgv["hall"] = group.setting.hall;
  sgv["geometric_symbol"] = group.geometric_symbol;
  sgv["point_group"] = {{"hm", group.point_group_hm}, {"geometric", group.point_group_geometric}};
  sgv["cell"] = {{"a", group.cell.a},         {"b", group.cell.b},       {"c", group.cell.c},
                 {"alpha", group.cell.alpha}, {"beta", group.cell.beta}, {"gamma", group.cell.gamma}};
  sgv["cells"] = {n1, n2, n3};
  if (is_subperiodic(options.kind)) {  // the lattice directions and the drawn box (fractional)
    sgv["periodic"] = ctx.box.periodic;
    sgv["box"] = {{"lo", ctx.box.lo}, {"hi", ctx.box.hi}};
    if (options.kind == GroupKind::Rod) sgv["cylinder_radius"] = ctx.rod_extent;
  }
  sgv["units"] = "angstrom";
  sgv["up"] =
      "+Y is the crystal's c direction (Cartesian z); scene = (x, z, -y) of the crystal's Cartesian frame";
  sgv["invariant_point"] = {group.invariant_point[0], group.invariant_point[1], group.invariant_point[2]};
  nlohmann::json gens = nlohmann::json::array();
  for (const auto& g : group.generators)
    gens.push_back(
        {{"name", g.name}, {"xyz", g.op.triplet()}, {"versor", versor_json(ga::to_versor(g.versor))}});
  sgv["generators"] = gens;
  nlohmann::json layers = nlohmann::json::object();
  for (auto [l, node] : ctx.layer_nodes) layers[std::string(layer_name(l))] = node;
  sgv["layers"] = layers;
  nlohmann::json legend = nlohmann::json::array();
  for (const auto* e = palette::begin(); e != palette::end(); ++e)
    if (ctx.materials.count(std::string(e->key)))
      legend.push_back({{"material", e->key},
                        {"color", e->srgb},
                        {"alpha", scene.materials[ctx.materials.at(std::string(e->key))].base_color.a},
                        {"meaning", e->meaning}});
  for (const auto& [key, idx] : ctx.materials)
    if (key.rfind("atom ", 0) == 0) {
      std::string element = key.substr(5, key.find(' ', 5) - 5);
      const Material& m = scene.materials[idx];
      nlohmann::json entry = {{"material", key},
                              {"color", palette::element_style(element).srgb},
                              {"alpha", m.base_color.a},
                              {"meaning", "atoms of " + key.substr(5)},
                              {"element", element}};
      if (structure) {  // atoms of this material in one cell
        int count = 0;
        for (const auto& a : structure->atoms)
          count += "atom " + a.element + detail::occupancy_text(a.occupancy) == key;
        entry["count"] = count;
      }
      legend.push_back(entry);
    }
  for (const auto* e = palette::begin(); e != palette::end(); ++e)  // a magnetic group's primed elements
    if (ctx.materials.count(std::string(e->key) + detail::kPrimedSuffix))
      legend.push_back({{"material", std::string(e->key) + detail::kPrimedSuffix},
                        {"color", primed_srgb(e->srgb)},
                        {"alpha", e->alpha},
                        {"meaning", std::string(e->meaning) + ", primed (combined with time reversal)"}});
  if (ctx.has_layer(Layer::Moments)) detail::add_moment_legend(ctx, legend);
  sgv["legend"] = legend;
  if (ctx.has_layer(Layer::Wyckoff)) sgv["wyckoff"] = wyckoff;
  if (ctx.has_layer(Layer::Moments)) sgv["moments"] = detail::moments_json(ctx, arrows);
  sgv["crystal_system"] = to_string(group.crystal_system);
  sgv["choice"] = group.setting.choice;
  if (structure) {
    const StructureAbout& ab = structure->about;
    nlohmann::json sites = nlohmann::json::array();
    for (const auto& a : ab.sites)
      sites.push_back(
          {{"label", a.label}, {"element", a.element}, {"fract", a.fract}, {"occupancy", a.occupancy}});
    sgv["structure"] = {{"name", ab.name.empty() ? structure->name : ab.name},
                        {"formula", ab.formula},
                        {"z", ab.z},
                        {"source", ab.source},
                        {"block", ab.block},
                        {"sites", sites}};
  }
  // The operations again, in animation order: Blender's importer keeps scene extras but drops animation
  // extras, and the add-on (tools/blender/sgv_blender.py) lists the operations from here.
  nlohmann::json operations = nlohmann::json::array();
  for (const auto& a : scene.animations) {
    const nlohmann::json& e = a.extras["sgv"];
    if (!e.contains("xyz")) continue;  // the Wyckoff collapses: listed in `wyckoff`
    operations.push_back(
        {{"animation", a.name}, {"xyz", e["xyz"]}, {"ita", e["ita"]}, {"seitz", e["seitz"]}});
    if (e.contains("primed")) operations.back()["primed"] = e["primed"];
  }
  if (options.magnetic) sgv["magnetic"] = options.magnetic->info;
  sgv["operations"] = operations;
  scene.extras["sgv"] = sgv;
  return scene;
}

}  // namespace sgv::scene
