// Crystallography -> format-neutral scene: the Space Group Visualizer's picture of a group (seed, section 2)
// as layers of shared meshes, and one animation per operation of the general position (docs/scene.md).
//
// Scene frame: Y up with the crystal's c axis up: crystal Cartesian (x, y, z) -> scene (x, z, -y), a proper
// rotation; 1 unit = 1 angstrom. scenes[0].extras.sgv carries `basis` (a, b, c in scene coordinates),
// `origin` (scene position of fractional 0,0,0), `number`, `hall_number`, `hm`, `geometric_symbol`, `legend`,
// `generators`, `layers`; animations[i].extras.sgv carries `xyz`, `ita`, `seitz`, `moving_nodes`, and for
// every node in `moving_nodes` world(end) = G world(start) with G the operation mapped through basis/origin.
#pragma once
#include <array>
#include <cstddef>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "sgv/scene/scene.hpp"
#include "sgv/structure/bonds.hpp"
#include "sgv/symmetry/elements.hpp"
#include "sgv/symmetry/group_spec.hpp"
#include "sgv/symmetry/magnetic_group.hpp"
#include "sgv/symmetry/space_group.hpp"

namespace sgv::scene {

// One top-level node per kind; the names are the `--layers` vocabulary.
enum class Layer {
  Cell,
  Atoms,
  Bonds,
  Motif,
  Cluster,
  Vectors,
  Mirrors,
  Glides,
  Rotations,
  Screws,
  Inversions,
  Rotoinversions,
  Wyckoff,  // special Wyckoff positions and their collapse animations (space groups; off by default)
  Moments   // magnetic moments as arrows on their atoms (magnetic CIFs; drawn only when there are moments)
};
constexpr int kLayerCount = 14;
std::string_view layer_name(Layer);  // "cell", "atoms", ...
std::vector<Layer> all_layers();
// What `sgv export` draws without --layers: every layer but `wyckoff` (tens of positions and one more
// animation each would bury the operations; docs/wyckoff.md).
std::vector<Layer> default_layers();
// "cell,motif,mirrors" -> layers; throws std::invalid_argument naming an unknown layer.
std::vector<Layer> parse_layers(std::string_view comma_list);

// A structure to draw (and optionally animate), as the structure stage lays it out: the atoms of one cell,
// the drawn copies of them in the block of cells (display_offsets / display_atoms: boundary repeats as
// crystallographers draw cells) and the bonds between the copies (find_bonds). structure_input makes it.
struct StructureAtom {
  std::string element;  // "C", "Na", ... (an element symbol: the structure stage resolves it)
  std::string label;    // "C1"
  std::array<double, 3> fract{};
  double occupancy = 1;  // partial occupancy is drawn translucent
  // The atom's Wyckoff position in its group (empty letter: unknown), written to the atom nodes' extras.
  std::string wyckoff;
  int multiplicity = 0;
  std::string site_symmetry;
  // Magnetic CIFs: the moment in Bohr magnetons along the unit vectors of a, b, c (Atom::moment).
  bool has_moment = false;
  std::array<double, 3> moment{};
};
// One drawn copy of a cell atom (index into StructureInput::atoms): the atom's fract plus a lattice offset,
// named "label [i,j,k]" (16 bytes each: the compact form for millions of atoms).
using AtomCopy = AtomOffset;
// What the title and the page's tooltips say of a structure (scenes[0].extras.sgv.structure).
struct StructureAbout {
  std::string name;                  // display_name: mineral, common or systematic name, else the data block
  std::string formula;               // formula_of: _chemical_formula_sum, else the cell's Hill formula
  int z = 0;                         // formula units per cell (0: unknown)
  std::string source;                // database codes and DOI, e.g. "COD 1526860, doi:10.1180/..."
  std::string block;                 // the data block
  std::vector<StructureAtom> sites;  // the asymmetric unit, as listed
};
struct StructureInput {
  std::string name;
  StructureAbout about;
  std::vector<StructureAtom> atoms;       // the full contents of one cell (Structure::atoms)
  std::vector<AtomCopy> copies;           // the drawn atoms; empty: not laid out yet (estimate_scene_nodes
                                          // assumes every atom repeated at all (n1+1)(n2+1)(n3+1) offsets)
  std::vector<std::array<int, 2>> bonds;  // indices into `copies`
};

// The one structure -> scene path: the cell content of `s`, its copies in the block of `cells` and, unless
// `bonds` is null, the bonds found between them with those options. Boundary repeats along the `periodic`
// directions only; with a non-periodic one (a layer) the atoms carry no Wyckoff letters (those are the space
// group's).
StructureInput structure_input(const Structure& s, const std::array<int, 3>& cells, const BondOptions* bonds,
                               const std::array<bool, 3>& periodic = {true, true, true});

enum class AnimateWhat { General, Structure };

// What the scene shows (the symmetry stage's kind, include/sgv/symmetry/group_spec.hpp); written as `kind` in
// the metadata ("space group", "plane group", "point group").
using sgv::GroupKind;

// A magnetic group's time reversal for the scene of its family group (docs/magnetic.md): element nodes and
// animations of primed operations carry `primed` and primed symbols; a grey group says so once.
struct MagneticMarks {
  std::set<Op> primed;  // the wrapped operations that occur only combined with time reversal
  bool grey = false;    // type II: every operation occurs with both signs (primed stays empty)
  nlohmann::json info;  // scenes[0].extras.sgv.magnetic: uni_number, bns_number, bns_symbol, og_number, type
};
MagneticMarks magnetic_marks(const MagneticSpaceGroup& g);
// The marks of a magnetic CIF's group (Structure::time_reversal); empty for a file without time reversal.
std::optional<MagneticMarks> magnetic_marks(const Structure& s);

// Moment arrows (layer `moments`, docs/magnetic.md): centred on the atom, this long per Bohr magneton.
constexpr double kAngstromPerBohrMagneton = 0.6;

struct SceneOptions {
  std::array<int, 3> cells{1, 1, 1};  // n1, n2, n3
  std::vector<Layer> layers = default_layers();
  double seconds_per_operation = 2.0;
  bool elements_in_one_cell = false;  // symmetry elements of cell (0,0,0) only, atoms fill the block
  AnimateWhat animate = AnimateWhat::General;
  GroupKind kind = GroupKind::Space;
  std::optional<MagneticMarks> magnetic;  // set for a magnetic group
  // Readable names of the atoms' instances ("Na1 +1+0+0"), for exporters that write each instance as a node;
  // off when every instance goes to GPU instancing (a million atoms: 32 bytes or more each, never written).
  bool atom_instance_names = true;
  // Atoms as Node::instance_offsets (float32, 12 bytes each) instead of Node::instances, for exporters that
  // write float instances (glTF with EXT_mesh_gpu_instancing): what lets 10^7 atoms fit (kMaxAtomOffsets).
  // Needs atom_instance_names off.
  bool compact_atoms = false;
  // Point groups: no lattice. The general element's orbit is the operations' images only (not wrapped into
  // the cell), the motif sits next to the invariant point, and only elements through that point are drawn.
  bool lattice_free() const { return kind == GroupKind::Point; }
};

// The lattice directions of a kind (ITE's standard settings): all three but a layer's c, a rod's a and b, a
// frieze's b and c.
std::array<bool, 3> periodic_directions(GroupKind kind);
// The drawn box, fractional and closed: the cells along the periodic directions; along the others a layer's
// slab z in [-1, 1], a rod's prism x, y in [-1, 1] (the cylinder of radius |a| drawn in it), a frieze's band
// y in [-1, 1] (z in [0, 1], the slab of a plane group). The group's elements are clipped to it and repeated
// only along the periodic directions (Box::periodic); the non-periodic counts in options.cells must be 1.
Box scene_box(const SceneOptions& options);

// Upper bound of the scene's size (nodes), for refusing a block of cells before allocating anything.
constexpr std::size_t kMaxSceneNodes = 2'000'000;
// With compact_atoms the atoms are not nodes: at most this many, estimated before the layout. Peak memory
// for n atoms is about 28 bytes each (the layout's 16-byte copies and the scene's 12-byte offsets) + 20 MB:
// 25 M atoms, 720 MB.
constexpr std::size_t kMaxAtomOffsets = 25'000'000;
constexpr int kMaxCellsPerAxis = 250;
std::size_t estimate_scene_nodes(const SpaceGroup& group, const SceneOptions& options,
                                 const StructureInput* structure = nullptr);
// Throws std::invalid_argument (naming the limit) for cells < 1, > kMaxCellsPerAxis, a scene estimated above
// kMaxSceneNodes nodes (compact atoms counted apart, at most kMaxAtomOffsets), or a non-positive duration.
void check_scene_options(const SpaceGroup& group, const SceneOptions& options,
                         const StructureInput* structure = nullptr);

// `group` is any kind as one SpaceGroup value (sgv::make_group); options.kind says which kind it is.
Scene build_group_scene(const SpaceGroup& group, const SceneOptions& options,
                        const StructureInput* structure = nullptr);

}  // namespace sgv::scene
