// The path from a structure (or a group) to scene files that `sgv export` and `sgv batch` share: the scene
// options as the user gives them, checked before any work, the scene built from a structure, and the writer
// chosen by the output's extension.
#pragma once
#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "sgv/scene/build.hpp"
#include "sgv/scene/diagram.hpp"
#include "sgv/structure/structure.hpp"

namespace sgv::cli {

// The options of the scene and of the file writers (docs/scene.md, docs/gltf.md).
struct SceneArgs {
  std::string cells, layers, profile = "default", animate = "general";
  std::string block;  // `sgv export --cif FILE --block NAME`; `sgv batch` has no --block
  bool draco = false, instancing = false, quantize = false, one_cell = false, no_bonds = false;
  bool no_diagram = false;  // .html: no ITA diagram beside the 3D view
  bool layer = false;       // `sgv export --cif FILE --layer`: the slab with its layer group
  double bond_factor = 1.15;
  double seconds = 2.0;
};

// Registers the options on `sub`; --block only when `with_block`.
void add_scene_options(CLI::App& sub, SceneArgs& args, bool with_block);

// The scene options the arguments name, checked (the first bad one throws UserError); `have_cif`: the scene
// draws a structure (--block and --animate structure need one).
scene::SceneOptions checked_scene_options(const SceneArgs& args, bool have_cif);
// The same for a group of `kind` (options.kind set): a layer group's --cells counts only a and b ("4,4" or
// "4", default 2,2 as for plane groups), a rod or frieze group's one count (default 4); the others are 1.
scene::SceneOptions checked_scene_options(const SceneArgs& args, GroupKind kind, bool have_cif = false);

// `sgv export --cif FILE --layer`: the slab and its layer group as layer_structure draws them; UserError
// (one line, naming the file) for a structure that is not one slab.
Structure layer_slab(const Structure& s);

// Atoms as float offsets (SceneOptions::compact_atoms) only when every output writes floats: USD's text
// keeps the scene's doubles.
void fit_to_outputs(scene::SceneOptions& options, const std::vector<std::string>& extensions);

// The file writer for an output path by its extension (.glb, .gltf, .html, .usda, .usdz); throws UserError
// naming the known ones.
using SceneWriter = void (*)(const scene::Scene&, const std::string& path, const SceneArgs&);
SceneWriter writer_for(const std::string& path);

// ITA's diagrams of `g` (scene/diagram.hpp), for the page beside the 3D view, with the structure's atoms when
// given; null with --no-diagram.
std::shared_ptr<const scene::Diagram> page_diagram(const SpaceGroup& g, const Structure* s,
                                                   const SceneArgs& args);

// The diagrams' input for a structure: its group in the file's setting, its name in the title, its atoms.
scene::DiagramInput diagram_input(const Structure& s);

// The scene of a CIF structure: its group in the file's cell, the atoms laid out in the block and the bonds
// (when drawn), and the page's diagram (page_diagram); with args.layer the slab (layer_slab) as a layer
// group's scene, without the page's diagram (as for --layer-group). Takes the structure so that it is freed
// before the scene is written.
scene::Scene structure_scene(Structure&& s, const scene::SceneOptions& options, const SceneArgs& args);

}  // namespace sgv::cli
