// `sgv export`: a group (or a structure) -> scene -> file. Only wiring: options are checked before any work
// (the group, output extension, directory, cells, layers), then the group is made, the scene built and the
// exporter chosen by the output's extension from one table (export_path.cpp, shared with `sgv batch`).
#include <unistd.h>

#include <filesystem>
#include <memory>

#include "commands.hpp"
#include "common/output_file.hpp"
#include "export_path.hpp"
#include "run.hpp"
#include "sgv/scene/diagram.hpp"
#include "svg/svg.hpp"

namespace sgv::cli {

namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kLeakChecked = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(leak_sanitizer)
constexpr bool kLeakChecked = true;
#else
constexpr bool kLeakChecked = false;
#endif
#else
constexpr bool kLeakChecked = false;
#endif

bool scene_left_to_exit = false;
const scene::Scene* scene_at_exit = nullptr;  // reachable until the end, never freed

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

struct Opts {
  GroupArgs group;
  std::string cif, mcif, poscar_file, out;
  bool poscar = false;
  std::string along;  // .svg: projection direction a, b or c
  SceneArgs scene;
};

// .svg: ITA's symmetry-element and general-position diagrams of one cell (scene/diagram.hpp,
// docs/diagrams.md); with --cif the structure's group in the file's setting and its atoms on the
// general-position side.
void run_diagram_export(const Opts& o, const std::optional<GroupSpec>& spec, Streams io) {
  char along = o.along.empty() ? 'c' : o.along[0];
  if (o.along.size() > 1 || (along != 'a' && along != 'b' && along != 'c'))
    throw UserError("--along must be a, b or c (got '" + o.along + "')");
  if (!o.scene.block.empty() && o.cif.empty()) throw UserError("--block needs --cif FILE");
  check_directory(o.out);
  scene::DiagramInput in;
  if (!o.cif.empty()) {
    Structure s = load_input(o.cif, o.scene.block, o.poscar);
    if (!o.mcif.empty()) require_magnetic(o.cif, s.is_magnetic());
    if (o.scene.layer) s = layer_slab(s);
    for (const auto& w : s.warnings) *io.err << "sgv: warning: " + w + "\n";
    in = diagram_input(s);
    if (o.scene.layer) {  // the slab's cell, the extent along c as for a layer group's diagram
      if (along != 'c') throw UserError("a layer's .svg diagram is drawn along c only");
      scene::SceneOptions one;
      one.kind = GroupKind::Layer;
      in.box = scene::scene_box(one);
    }
  } else {
    GroupKind kind = spec->kind;
    if (kind == GroupKind::Magnetic) {  // the family group, its primed elements marked
      const MagneticSpaceGroup mg = make_magnetic_space_group(spec->number);
      in = scene::diagram_input(magnetic_as_space_group(mg));
      in.primed = scene::magnetic_marks(mg).primed;
    } else {
      if (kind == GroupKind::Rod)
        throw UserError(
            "an .svg diagram is drawn for space, layer and frieze groups (a rod group's projection "
            "along c is its point group's stereogram: sgv export --point-group)");
      if (kind != GroupKind::Space && kind != GroupKind::Layer && kind != GroupKind::Frieze)
        throw UserError(
            "an .svg diagram needs a space, layer or frieze group (ITA's and ITE's diagrams of one cell)");
      if (kind != GroupKind::Space && along != 'c')
        throw UserError("a " + std::string(to_string(kind)) + "'s .svg diagram is drawn along c only");
      in = scene::diagram_input(make_group(*spec));
      if (kind != GroupKind::Space) {  // one cell of the lattice, the whole extent across it (scene_box)
        scene::SceneOptions one;
        one.kind = kind;
        in.box = scene::scene_box(one);
        in.title = std::string(to_string(kind)) + " " + in.title;
      }
    }
  }
  exporters::write_svg(scene::build_diagram(in, along), o.out);
}

void run_export(const Opts& o, Streams io) {
  // 1. Everything that can be checked without work: the group first, as `sgv info` reads it.
  if (o.scene.layer && o.cif.empty()) throw UserError("--layer needs --cif FILE");
  const std::optional<GroupSpec> spec = group_spec_of(o.group, !o.cif.empty());
  if (exporters::extension_of(o.out) == ".svg") return run_diagram_export(o, spec, io);
  if (!o.along.empty()) throw UserError("--along is for .svg diagrams");
  SceneWriter write = writer_for(o.out);
  check_directory(o.out);
  scene::SceneOptions so = o.scene.layer    ? checked_scene_options(o.scene, GroupKind::Layer, true)
                           : !o.cif.empty() ? checked_scene_options(o.scene, true)
                           : is_subperiodic(spec->kind) ? checked_scene_options(o.scene, spec->kind)
                                                        : checked_scene_options(o.scene, false);
  fit_to_outputs(so, {exporters::extension_of(o.out)});

  // 2. The group (or structure) and its scene.
  auto owned = std::make_unique<scene::Scene>();
  scene::Scene& s = *owned;
  if (!o.cif.empty()) {
    Structure st = load_input(o.cif, o.scene.block, o.poscar);
    if (!o.mcif.empty()) require_magnetic(o.cif, st.is_magnetic());
    for (const auto& w : st.warnings) *io.err << "sgv: warning: " + w + "\n";
    s = structure_scene(std::move(st), so, o.scene);
  } else {
    SpaceGroup g = make_group(*spec);
    so.kind = spec->kind;
    if (so.kind == GroupKind::Plane && o.scene.cells.empty()) so.cells = {2, 2, 1};  // a slab of cells
    if (so.kind == GroupKind::Magnetic)
      so.magnetic = scene::magnetic_marks(make_magnetic_space_group(spec->number));
    scene::check_scene_options(g, so, nullptr);  // refuses a block too large, before any layout
    s = scene::build_group_scene(g, so, nullptr);
    // ITA's diagrams for the page; they are of space groups only (a magnetic group's would lack its primes)
    if (so.kind == GroupKind::Space && exporters::extension_of(o.out) == ".html")
      s.diagram = page_diagram(g, nullptr, o.scene);
  }

  // 3. The file.
  write(s, o.out, o.scene);
  if (scene_left_to_exit) scene_at_exit = owned.release();
}

}  // namespace

void leave_scene_to_exit() {
  scene_left_to_exit = !kLeakChecked;
}

void add_export_command(CLI::App& app, Streams io, bool execute) {
  auto* sub = app.add_subcommand("export",
                                 "export a group or a structure as an animated scene (.glb, .gltf, .usda, "
                                 ".usdz, .html) or diagrams (.svg)");
  auto o = std::make_shared<Opts>();
  add_group_options(*sub, o->group);
  sub->add_option("--cif", o->cif, "draw (and with --animate structure move) the structure in a CIF file");
  sub->add_option("--mcif", o->mcif, "the same for a magnetic CIF (the file must have magnetic operations)");
  sub->add_option("--poscar", o->poscar_file,
                  "the same for a VASP POSCAR or CONTCAR (--cif reads one too when its name is POSCAR*, "
                  "CONTCAR*, *.vasp or *.poscar)");
  sub->add_option("-o,--output", o->out,
                  "output file: .glb, .gltf (+ .bin), .usda, .usdz, .html (a self-contained page) or .svg "
                  "(ITA's symmetry-element and general-position diagrams)")
      ->required();
  add_scene_options(*sub, o->scene, true);
  sub->add_flag("--layer", o->scene.layer,
                "with --cif: draw the slab (vacuum along c, e.g. a monolayer) with its layer group (ITE)");
  sub->add_option("--along", o->along, ".svg: the projection direction a, b or c (default c)");
  sub->callback([o, io, execute] {
    if (!execute) return;
    take_mcif(o->cif, o->mcif);
    take_poscar(o->cif, o->poscar_file, o->poscar);
    run_export(*o, io);
  });
}

}  // namespace sgv::cli
