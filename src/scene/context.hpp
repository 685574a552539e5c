// Shared state of one scene build: name registry, material and mesh caches, the crystal -> scene frame.
// Internal to src/scene.
#pragma once
#include <functional>
#include <map>
#include <string>
#include <unordered_set>

#include "geom.hpp"
#include "sgv/scene/build.hpp"
#include "sgv/symmetry/op.hpp"

namespace sgv::scene::detail {
using namespace geom;  // vector operators on std::array

constexpr std::size_t kMaxName = 63;  // Blender cuts names at 63 characters

// The material key of a primed element (a magnetic group's operation with time reversal): the palette key
// with this suffix, drawn in a darker shade of the palette colour and listed in the legend as primed.
inline constexpr const char* kPrimedSuffix = " primed";

struct Context {
  Scene& scene;
  const SceneOptions& options;
  geom::M3 M{};  // fractional -> scene (columns a, b, c in scene coordinates)
  geom::M3 Minv{};
  geom::V3 origin{};            // scene position of fractional 0,0,0
  geom::M3 crystal_to_scene{};  // the group's Cartesian frame -> scene (proper rotation)
  Box box;                      // the drawn box (scene_box)
  double rod_extent = 0;        // a rod group: the radius of its cylinder about the c axis (0 otherwise)
  geom::V3 motif_foot{};        // scene position of the general element (the identity's copy)
  double motif_size = 0.5;
  double rod_radius = 0.05;
  std::unordered_set<std::string> names;
  std::map<std::string, int> materials;
  std::map<std::string, int> meshes;
  std::map<Layer, int> layer_nodes;

  Context(Scene& s, const SceneOptions& o) : scene(s), options(o) {}

  std::string unique_name(const std::string& base);
  int material(const std::string& palette_key);
  // Returns the cached mesh named `key`, building it on first use.
  int mesh(const std::string& key, const std::function<Mesh()>& make);
  int add_node(const std::string& name, int parent, const Transform& tr = {}, int mesh = -1);
  bool has_layer(Layer l) const { return layer_nodes.count(l) > 0; }
  int layer(Layer l) const { return layer_nodes.at(l); }

  geom::V3 to_scene(const geom::V3& fract) const { return geom::mul(M, fract) + origin; }
  // A rod group: the cylinder's axis (the c axis through fractional 0,0,0) as a unit scene direction.
  geom::V3 rod_axis() const { return geom::normalized(geom::column(M, 2)); }
  // The operation x -> W x + w (fractional) as an isometry of scene space.
  geom::Affine to_scene(const Op& op) const;
};

struct DrawnAtom {
  std::string element;
  std::string name;
  geom::V3 pos;  // scene
  double occupancy = 1;
};
// Atoms as one node per element (instances of one sphere mesh), under `parent`, names prefix + element.
void add_atom_nodes(Context& ctx, const std::vector<DrawnAtom>& atoms, int parent, const std::string& prefix);

// Animated parts are shown only while their animation plays: scale 0 at rest, 1 (STEP) from 0 to `end`.
inline Transform hidden() {
  Transform t;
  t.scale = {0, 0, 0};
  return t;
}
inline Channel step_visible(int node, float end) {
  Channel c;
  c.node = node;
  c.path = Path::Scale;
  c.interpolation = Interpolation::Step;
  c.times = {0.0f, end};
  c.values = {1, 1, 1, 1, 1, 1};
  return c;
}

// A magnetic moment drawn as an arrow (layer `moments`): one per drawn copy of an atom with a moment.
struct MomentArrow {
  DrawnAtom atom;     // the copy it sits on
  std::string site;   // the site's label: one colour per site
  geom::V3 moment{};  // scene coordinates, Bohr magnetons
};
inline constexpr const char* kMomentMaterial = "moment ";  // material "moment Mn1", one per site
bool has_moments(const StructureInput& s);
// The arrows of the drawn copies: moment components along the unit vectors of a, b, c -> scene.
std::vector<MomentArrow> moment_arrows(const Context& ctx, const StructureInput& s);
// The static layer: one node per site, an instance per arrow (centred on its atom).
void add_moments(Context& ctx, const std::vector<MomentArrow>& arrows);
// An arrow in an operation's moving copy: a node at the atom whose local +Y is the moment (its scale along
// +Y animates to `reversal`, through zero when -1), its child the centred arrow mesh. Returns the node.
int add_moving_arrow(Context& ctx, const MomentArrow& a, int parent, const std::string& prefix);
nlohmann::json moments_json(const Context& ctx, const std::vector<MomentArrow>& arrows);
void add_moment_legend(const Context& ctx, nlohmann::json& legend);

// Builders of the parts (one file each).
// With options.lattice_free(), only the elements through `centre` (scene) are drawn.
void add_elements(Context& ctx, const SpaceGroup& group, const geom::V3& centre);
// `structure`: atoms moved as one copy per operation (empty: only the general element moves).
// `arrows`: the moment arrows, moved with their atoms and reversed where theta det(W) = -1.
void add_animations(Context& ctx, const SpaceGroup& group, const geom::Affine& motif_start,
                    const std::vector<DrawnAtom>& structure, const std::vector<MomentArrow>& arrows);
// The `wyckoff` layer (space groups): each special position's loci in the box and its collapse animation
// (the general element's orbit moving onto the position), appended after the operations' animations.
// Returns the positions' metadata for scenes[0].extras.sgv.wyckoff.
nlohmann::json add_wyckoff(Context& ctx, const SpaceGroup& group, const geom::Affine& motif_start);

}  // namespace sgv::scene::detail
