// The export path shared by `sgv export` and `sgv batch`: option checks, the structure's scene, and the
// dispatch table output extension -> writer (add a format there).
#include "export_path.hpp"

#include <algorithm>
#include <memory>
#include <stdexcept>

#include "commands.hpp"
#include "common/output_file.hpp"
#include "gltf/gltf_exporter.hpp"
#include "html/html.hpp"
#include "sgv/structure/bonds.hpp"
#include "sgv/structure/layer.hpp"
#include "sgv/structure/periodic_table.hpp"
#include "svg/svg.hpp"
#include "usd/usd.hpp"

namespace sgv::cli {

namespace {

exporters::GltfOptions gltf_options(const SceneArgs& w) {
  exporters::GltfOptions o = exporters::gltf_profile(w.profile);
  o.draco = o.draco || w.draco;
  o.instancing = o.instancing || w.instancing;
  o.quantize = o.quantize || w.quantize;
  return o;
}

// One self-contained page: the GLB (same options as .glb) with the viewer (exporters/html,
// docs/embedding.md).
void write_html_file(const scene::Scene& s, const std::string& path, const SceneArgs& w) {
  exporters::HtmlOptions ho;
  if (s.diagram) ho.diagram_svg = exporters::to_svg(*s.diagram);
  exporters::write_file_atomically(path, exporters::to_html(exporters::to_glb(s, gltf_options(w)), ho));
}

void write_gltf_file(const scene::Scene& s, const std::string& path, const SceneArgs& w) {
  exporters::write_gltf(s, path, gltf_options(w));
}

void write_usd_file(const scene::Scene& s, const std::string& path, const SceneArgs&) {
  exporters::write_usd(s, path);
}

struct Format {
  const char* extension;
  SceneWriter write;
};
// The dispatch table: output extension -> writer.
const Format kFormats[] = {
    {".glb", write_gltf_file}, {".gltf", write_gltf_file}, {".html", write_html_file},
    {".usda", write_usd_file}, {".usdz", write_usd_file},
};

int parse_count(const std::string& text, const std::string& whole) {
  size_t used = 0;
  long v = 0;
  try {
    v = std::stol(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size())
    throw UserError("--cells '" + whole + "': expected N or n1,n2,n3 (whole numbers)");
  if (v < 1) throw UserError("--cells '" + whole + "': every count must be at least 1");
  if (v > scene::kMaxCellsPerAxis)
    throw UserError("--cells '" + whole + "' is too large: at most " +
                    std::to_string(scene::kMaxCellsPerAxis) + " cells per direction");
  return int(v);
}

std::array<int, 3> parse_cells(const std::string& text) {
  std::vector<std::string> parts;
  size_t pos = 0;
  while (true) {
    size_t c = text.find(',', pos);
    parts.push_back(text.substr(pos, c == std::string::npos ? std::string::npos : c - pos));
    if (c == std::string::npos) break;
    pos = c + 1;
  }
  if (parts.size() == 1) {
    int n = parse_count(parts[0], text);
    return {n, n, n};
  }
  if (parts.size() != 3) throw UserError("--cells '" + text + "': expected N or n1,n2,n3");
  return {parse_count(parts[0], text), parse_count(parts[1], text), parse_count(parts[2], text)};
}

}  // namespace

SceneWriter writer_for(const std::string& path) {
  std::string ext = exporters::extension_of(path);
  std::string known;
  for (const auto& f : kFormats) {
    if (ext == f.extension) return f.write;
    known += (known.empty() ? "" : ", ") + std::string(f.extension);
  }
  known += ", .svg";  // `sgv export` only: the diagrams are not a scene
  throw UserError("unknown output extension '" + ext + "' for '" + path + "' (known: " + known + ")");
}

void add_scene_options(CLI::App& sub, SceneArgs& o, bool with_block) {
  sub.add_option("--cells", o.cells, "N or n1,n2,n3 cells (default 1; plane groups 2,2,1)");
  sub.add_option(
      "--layers", o.layers,
      "comma list of cell,atoms,bonds,motif,cluster,vectors,mirrors,glides,rotations,screws,"
      "inversions,rotoinversions,wyckoff (default all but wyckoff); '+wyckoff': the default and wyckoff");
  if (with_block)
    sub.add_option("--block", o.block, "with --cif: the data block to read (default: the first with atoms)");
  sub.add_flag("--no-bonds", o.no_bonds, "with --cif: draw no bonds");
  sub.add_option("--bond-factor", o.bond_factor,
                 "with --cif: bonded when d <= factor * (r_a + r_b), covalent radii (default 1.15)");
  sub.add_flag("--elements-one-cell", o.one_cell, "symmetry elements of one cell only, atoms fill the block");
  sub.add_option("--profile", o.profile, "default (opens everywhere) or web (draco + instancing + quantize)");
  sub.add_flag("--draco", o.draco, "KHR_draco_mesh_compression");
  sub.add_flag("--instancing", o.instancing, "EXT_mesh_gpu_instancing");
  sub.add_flag("--quantize", o.quantize, "KHR_mesh_quantization");
  sub.add_option("--animate", o.animate, "general (a copy of the general element) or structure");
  sub.add_option("--seconds", o.seconds, "seconds per operation (default 2)");
  sub.add_flag("--no-diagram", o.no_diagram, ".html: no ITA symmetry-element diagram beside the 3D view");
}

scene::SceneOptions checked_scene_options(const SceneArgs& o, GroupKind kind, bool have_cif) {
  if (!is_subperiodic(kind)) {
    scene::SceneOptions so = checked_scene_options(o, have_cif);
    so.kind = kind;
    return so;
  }
  SceneArgs rest = o;
  rest.cells.clear();
  scene::SceneOptions so = checked_scene_options(rest, have_cif);
  so.kind = kind;
  const std::string name(to_string(kind));
  if (kind == GroupKind::Layer) {
    so.cells = {2, 2, 1};
    if (!o.cells.empty()) {
      const std::size_t comma = o.cells.find(',');
      if (comma != std::string::npos && o.cells.find(',', comma + 1) != std::string::npos)
        throw UserError("--cells '" + o.cells + "': a " + name +
                        " is periodic along a and b only: give n1,n2 or N (e.g. --cells 4,4)");
      const int n1 = parse_count(o.cells.substr(0, comma), o.cells);
      const int n2 = comma == std::string::npos ? n1 : parse_count(o.cells.substr(comma + 1), o.cells);
      so.cells = {n1, n2, 1};
    }
  } else {
    const int axis = kind == GroupKind::Rod ? 2 : 0;
    int n = 4;
    if (!o.cells.empty()) {
      if (o.cells.find(',') != std::string::npos)
        throw UserError("--cells '" + o.cells + "': a " + name + " is periodic along " +
                        "ac"[axis == 0 ? 0 : 1] + " only: give one count (e.g. --cells 6)");
      n = parse_count(o.cells, o.cells);
    }
    so.cells = {1, 1, 1};
    so.cells[axis] = n;
  }
  if (std::find(so.layers.begin(), so.layers.end(), scene::Layer::Wyckoff) != so.layers.end())
    throw UserError("the wyckoff layer is drawn for space groups only (sgv info lists a " + name +
                    "'s Wyckoff positions)");
  return so;
}

void fit_to_outputs(scene::SceneOptions& so, const std::vector<std::string>& extensions) {
  for (const auto& e : extensions)
    if (e == ".usda" || e == ".usdz") so.compact_atoms = false;
}

scene::SceneOptions checked_scene_options(const SceneArgs& o, bool have_cif) {
  scene::SceneOptions so;
  if (!o.cells.empty()) so.cells = parse_cells(o.cells);
  if (!o.layers.empty()) so.layers = scene::parse_layers(o.layers);
  if (!(o.seconds > 0) || o.seconds > 3600) throw UserError("--seconds must be in (0, 3600]");
  so.seconds_per_operation = o.seconds;
  so.elements_in_one_cell = o.one_cell;
  if (o.animate == "structure")
    so.animate = scene::AnimateWhat::Structure;
  else if (o.animate != "general")
    throw UserError("--animate must be 'general' or 'structure' (got '" + o.animate + "')");
  if (o.profile != "default" && o.profile != "web")
    throw UserError("--profile must be 'default' or 'web' (got '" + o.profile + "')");
  so.atom_instance_names = !gltf_options(o).instancing;  // instanced atoms are written without names
  so.compact_atoms = gltf_options(o).instancing;         // and as float offsets, what the file holds
  if (!(o.bond_factor > 0) || o.bond_factor > 3) throw UserError("--bond-factor must be in (0, 3]");
  if (!o.block.empty() && !have_cif) throw UserError("--block needs --cif FILE");
  if (so.animate == scene::AnimateWhat::Structure && !have_cif)
    throw UserError("--animate structure needs --cif FILE");
  return so;
}

// The structure's versor group, or its listed setting's when the reader left it empty.
static SpaceGroup structure_group(const Structure& s) {
  return s.group.operations.empty() ? make_space_group(s.hall_number, s.cell) : s.group;
}

scene::DiagramInput diagram_input(const Structure& s) {
  scene::DiagramInput in = scene::diagram_input(structure_group(s));
  in.title = (s.name.empty() ? "" : s.name + ", ") + in.title;
  for (const auto& a : s.atoms)
    in.atoms.push_back({a.label, a.element, element(a.z).srgb, {a.fract[0], a.fract[1], a.fract[2]}});
  if (auto marks = scene::magnetic_marks(s)) in.primed = marks->primed;  // a magnetic CIF's primes
  return in;
}

std::shared_ptr<const scene::Diagram> page_diagram(const SpaceGroup& g, const Structure* s,
                                                   const SceneArgs& o) {
  if (o.no_diagram) return nullptr;
  return std::make_shared<const scene::Diagram>(
      scene::build_diagram(s ? diagram_input(*s) : scene::diagram_input(g)));
}

Structure layer_slab(const Structure& s) {
  try {
    return layer_structure(s, identify_layer_group(s));
  } catch (const std::invalid_argument& e) {
    throw UserError(s.path + ": " + e.what());
  }
}

scene::Scene structure_scene(Structure&& s, const scene::SceneOptions& options, const SceneArgs& o) {
  const Structure cif = o.layer ? layer_slab(s) : std::move(s);
  scene::SceneOptions so = options;
  so.magnetic = scene::magnetic_marks(cif);  // a magnetic CIF's primed operations
  const SpaceGroup g = structure_group(cif);
  scene::StructureInput structure;
  structure.name = cif.name;
  for (const auto& a : cif.atoms)
    structure.atoms.push_back(
        {a.element, a.label, a.fract, a.occupancy, {}, 0, {}, cif.sites[a.site].has_moment, a.moment});
  scene::check_scene_options(g, so, &structure);  // refuses a block too large, before any layout
  // The structure stage lays the atoms out in the block (boundary repeats as crystallographers draw cells)
  // and finds the bonds from covalent radii; the scene draws them.
  bool draw_bonds = std::find(so.layers.begin(), so.layers.end(), scene::Layer::Bonds) != so.layers.end();
  BondOptions bo;
  bo.factor = o.bond_factor;
  // bonds are searched for only when drawn
  structure = scene::structure_input(cif, so.cells, !o.no_bonds && draw_bonds ? &bo : nullptr,
                                     scene::periodic_directions(so.kind));
  scene::Scene out = scene::build_group_scene(g, so, &structure);
  if (so.kind == GroupKind::Space) out.diagram = page_diagram(g, &cif, o);
  return out;
}

}  // namespace sgv::cli
