// `sgv export`: a group (or a structure) -> scene -> file. Only wiring: options are checked before any work
// (the group, output extension, directory, cells, layers), then the group is made, the scene built and the
// exporter chosen by the output's extension from one table (add .usda/.usdz/.html writers there).
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "commands.hpp"
#include "common/output_file.hpp"
#include "gltf/gltf_exporter.hpp"
#include "html/html.hpp"
#include "sgv/scene/build.hpp"
#include "sgv/structure/bonds.hpp"
#include "sgv/structure/structure.hpp"
#include "usd/usd.hpp"

namespace sgv::cli {

namespace {

// What every writer may look at: the profile and its single switches.
struct WriteSettings {
  std::string profile = "default";
  bool draco = false, instancing = false, quantize = false;
};
using Writer = void (*)(const scene::Scene&, const std::string& path, const WriteSettings&);

exporters::GltfOptions gltf_options(const WriteSettings& w) {
  exporters::GltfOptions o = exporters::gltf_profile(w.profile);
  o.draco = o.draco || w.draco;
  o.instancing = o.instancing || w.instancing;
  o.quantize = o.quantize || w.quantize;
  return o;
}

// One self-contained page: the GLB (same options as .glb) with the viewer (exporters/html,
// docs/embedding.md).
void write_html_file(const scene::Scene& s, const std::string& path, const WriteSettings& w) {
  exporters::write_file_atomically(path, exporters::to_html(exporters::to_glb(s, gltf_options(w))));
}

void write_gltf_file(const scene::Scene& s, const std::string& path, const WriteSettings& w) {
  exporters::write_gltf(s, path, gltf_options(w));
}

void write_usd_file(const scene::Scene& s, const std::string& path, const WriteSettings&) {
  exporters::write_usd(s, path);
}

struct Format {
  const char* extension;
  Writer write;
};
// The dispatch table: output extension -> writer.
const Format kFormats[] = {
    {".glb", write_gltf_file}, {".gltf", write_gltf_file}, {".html", write_html_file},
    {".usda", write_usd_file}, {".usdz", write_usd_file},
};

Writer writer_for(const std::string& path) {
  std::string ext = exporters::extension_of(path);
  std::string known;
  for (const auto& f : kFormats) {
    if (ext == f.extension) return f.write;
    known += (known.empty() ? "" : ", ") + std::string(f.extension);
  }
  throw UserError("unknown output extension '" + ext + "' for '" + path + "' (known: " + known + ")");
}

void check_directory(const std::string& path) {
  std::filesystem::path p(path);
  std::filesystem::path dir = p.has_parent_path() ? p.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw UserError("cannot write '" + path + "': directory '" + dir.string() + "' does not exist");
  if (::access(dir.c_str(), W_OK) != 0)
    throw UserError("cannot write '" + path + "': directory '" + dir.string() + "' is not writable");
  if (std::filesystem::is_directory(p, ec)) throw UserError("cannot write '" + path + "': it is a directory");
}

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

struct Opts {
  GroupArgs group;
  std::string cif, out, cells, layers, profile = "default", animate = "general";
  std::string block;
  bool draco = false, instancing = false, quantize = false, one_cell = false, no_bonds = false;
  double bond_factor = 1.15;
  double seconds = 2.0;
};

void run_export(const Opts& o, Streams io) {
  // 1. Everything that can be checked without work: the group first, as `sgv info` reads it.
  const std::optional<GroupSpec> spec = group_spec_of(o.group, !o.cif.empty());
  Writer write = writer_for(o.out);
  check_directory(o.out);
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
  if (!(o.bond_factor > 0) || o.bond_factor > 3) throw UserError("--bond-factor must be in (0, 3]");
  if (!o.block.empty() && o.cif.empty()) throw UserError("--block needs --cif FILE");
  if (so.animate == scene::AnimateWhat::Structure && o.cif.empty())
    throw UserError("--animate structure needs --cif FILE");

  // 2. The group (and structure).
  SpaceGroup g;
  std::unique_ptr<scene::StructureInput> structure;
  std::unique_ptr<Structure> cif_structure;
  if (!o.cif.empty()) {
    Structure s = load_structure(o.cif, o.block);
    for (const auto& w : s.warnings) *io.err << "sgv: warning: " + w + "\n";
    g = s.group.operations.empty() ? make_space_group(s.hall_number, s.cell) : s.group;
    structure = std::make_unique<scene::StructureInput>();
    structure->name = s.name;
    for (const auto& a : s.atoms) structure->atoms.push_back({a.element, a.label, a.fract, a.occupancy});
    cif_structure = std::make_unique<Structure>(std::move(s));
  } else {
    if (is_subperiodic(spec->kind))
      throw UserError("export of " + std::string(to_string(spec->kind)) +
                      "s is not implemented yet (sgv info describes them)");
    g = make_group(*spec);
    so.kind = spec->kind;
    if (so.kind == GroupKind::Plane && o.cells.empty()) so.cells = {2, 2, 1};  // a slab of cells
    if (so.kind == GroupKind::Magnetic)
      so.magnetic = scene::magnetic_marks(make_magnetic_space_group(spec->number));
  }
  scene::check_scene_options(g, so, structure.get());  // refuses a block too large, before any layout
  if (cif_structure) {
    // The structure stage lays the atoms out in the block (boundary repeats as crystallographers draw cells)
    // and finds the bonds from covalent radii; the scene draws them.
    bool draw_bonds = std::find(so.layers.begin(), so.layers.end(), scene::Layer::Bonds) != so.layers.end();
    BondOptions bo;
    bo.factor = o.bond_factor;
    // bonds are searched for only when drawn
    *structure = scene::structure_input(*cif_structure, so.cells, !o.no_bonds && draw_bonds ? &bo : nullptr);
  }

  // 3. Scene and file.
  scene::Scene s = scene::build_group_scene(g, so, structure.get());
  structure.reset();  // the scene holds what is drawn: free the input before the file is made
  cif_structure.reset();
  write(s, o.out, {o.profile, o.draco, o.instancing, o.quantize});
}

}  // namespace

void add_export_command(CLI::App& app, Streams io, bool execute) {
  auto* sub = app.add_subcommand(
      "export", "export a group or a structure as an animated scene (.glb, .gltf, .usda, .usdz, .html)");
  auto o = std::make_shared<Opts>();
  add_group_options(*sub, o->group);
  sub->add_option("--cif", o->cif, "draw (and with --animate structure move) the structure in a CIF file");
  sub->add_option("-o,--output", o->out,
                  "output file: .glb, .gltf (+ .bin), .usda, .usdz or .html (a self-contained page)")
      ->required();
  sub->add_option("--cells", o->cells, "N or n1,n2,n3 cells (default 1; plane groups 2,2,1)");
  sub->add_option("--layers", o->layers,
                  "comma list of cell,atoms,bonds,motif,cluster,vectors,mirrors,glides,rotations,screws,"
                  "inversions,rotoinversions (default all)");
  sub->add_option("--block", o->block, "with --cif: the data block to read (default: the first with atoms)");
  sub->add_flag("--no-bonds", o->no_bonds, "with --cif: draw no bonds");
  sub->add_option("--bond-factor", o->bond_factor,
                  "with --cif: bonded when d <= factor * (r_a + r_b), covalent radii (default 1.15)");
  sub->add_flag("--elements-one-cell", o->one_cell,
                "symmetry elements of one cell only, atoms fill the block");
  sub->add_option("--profile", o->profile,
                  "default (opens everywhere) or web (draco + instancing + quantize)");
  sub->add_flag("--draco", o->draco, "KHR_draco_mesh_compression");
  sub->add_flag("--instancing", o->instancing, "EXT_mesh_gpu_instancing");
  sub->add_flag("--quantize", o->quantize, "KHR_mesh_quantization");
  sub->add_option("--animate", o->animate, "general (a copy of the general element) or structure");
  sub->add_option("--seconds", o->seconds, "seconds per operation (default 2)");
  sub->callback([o, io, execute] {
    if (execute) run_export(*o, io);
  });
}

}  // namespace sgv::cli
