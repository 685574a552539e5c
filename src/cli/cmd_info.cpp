// `sgv info GROUP | --hall N | --point-group HM | --plane-group N | --cif FILE [--json] [--wyckoff]`: wiring
// only; the JSON and the text are built in sgv/symmetry/symmetry_json.hpp and
// sgv/structure/structure_json.hpp.
#include <memory>
#include <string>

#include "commands.hpp"
#include "sgv/structure/layer.hpp"
#include "sgv/structure/structure_json.hpp"
#include "sgv/symmetry/magnetic_json.hpp"
#include "sgv/symmetry/subperiodic_json.hpp"
#include "sgv/symmetry/symmetry_json.hpp"

namespace sgv::cli {

namespace {

struct Opts {
  GroupArgs group;
  std::string cif, mcif, poscar_file, block;
  bool json = false, wyckoff = false, layer = false, poscar = false;
};

// The description of one group: the point and plane groups as themselves (their own JSON), not as the
// SpaceGroup value the scene draws.
std::string describe(const GroupSpec& spec, bool json, bool wyckoff) {
  switch (spec.kind) {
    case GroupKind::Point: {
      PointGroup pg = make_point_group(spec.symbol);
      return json ? point_group_json(pg).dump(2) + "\n" : point_group_text(pg);
    }
    case GroupKind::Plane: {
      PlaneGroup pg = make_plane_group(spec.number);
      return json ? plane_group_json(pg).dump(2) + "\n" : plane_group_text(pg);
    }
    case GroupKind::Magnetic: {
      MagneticSpaceGroup mg = make_magnetic_space_group(spec.number);
      return json ? magnetic_group_json(mg).dump(2) + "\n" : magnetic_group_text(mg);
    }
    case GroupKind::Layer:
    case GroupKind::Rod:
    case GroupKind::Frieze: {
      const SubperiodicGroup g = make_subperiodic_group(subperiodic_kind(spec.kind), spec.number);
      if (json) return subperiodic_group_json(g).dump(2) + "\n";
      return subperiodic_group_text(g) + (wyckoff ? wyckoff_text(wyckoff_positions(g), g.centring) : "");
    }
    case GroupKind::Space:
      break;
  }
  SpaceGroup g = make_space_group(spec.number);
  return json ? space_group_json(g).dump(2) + "\n" : space_group_text(g) + (wyckoff ? wyckoff_text(g) : "");
}

// `sgv info --cif FILE [--block NAME] [--json]`: the structure's setting and the atoms of one cell; warnings
// (e.g. a name that contradicts the operation loop) go to stderr, one line each.
// With --layer also its layer group (a slab with vacuum along c: sgv/structure/layer.hpp), `layer` in the
// JSON; a structure that is no slab is refused.
// A POSCAR (no symmetry in the file: P 1) also gets the space group spglib finds in its atoms, `spglib` in
// the JSON.
std::string describe_cif(const Opts& o, Streams io) {
  Structure s = load_input(o.cif, o.block, o.poscar);
  if (!o.mcif.empty()) require_magnetic(o.cif, s.is_magnetic());
  const bool poscar = o.poscar || is_poscar_name(o.cif);
  const FoundSpaceGroup found = poscar ? find_space_group(s) : FoundSpaceGroup{};
  if (!o.layer) {
    for (const auto& w : s.warnings) *io.err << "sgv: warning: " + w + "\n";
    if (!poscar) return o.json ? structure_json(s).dump(2) + "\n" : structure_text(s);
    if (!o.json) return structure_text(s) + found_space_group_text(found);
    nlohmann::json j = structure_json(s);
    j["spglib"] = found_space_group_json(found);
    return j.dump(2) + "\n";
  }
  LayerIdentification l;
  try {
    l = identify_layer_group(s);
  } catch (const std::invalid_argument& e) {
    throw UserError(o.cif + ": " + e.what());
  }
  for (const auto& w : s.warnings) *io.err << "sgv: warning: " + w + "\n";
  if (!o.json) return structure_text(s) + (poscar ? found_space_group_text(found) : "") + layer_text(l);
  nlohmann::json j = structure_json(s);
  if (poscar) j["spglib"] = found_space_group_json(found);
  j["layer"] = layer_json(l);
  return j.dump(2) + "\n";
}

}  // namespace

void add_info_command(CLI::App& app, Streams io, bool execute) {
  auto* sub =
      app.add_subcommand("info", "describe a group: symbols, generators, operations, symmetry elements");
  auto o = std::make_shared<Opts>();
  add_group_options(*sub, o->group);
  sub->add_option("--cif", o->cif, "describe the structure in a CIF file instead of a group");
  sub->add_option("--mcif", o->mcif,
                  "describe the magnetic structure in a magnetic CIF (as --cif; the file must have magnetic "
                  "operations)");
  sub->add_option("--poscar", o->poscar_file,
                  "describe the structure in a VASP POSCAR or CONTCAR (as a P 1 CIF, with the space group "
                  "spglib finds in the atoms); --cif reads one too when its name is POSCAR*, CONTCAR*, "
                  "*.vasp or *.poscar");
  sub->add_option("--block", o->block, "the CIF data block (default: the first with atoms)");
  sub->add_flag("--json", o->json, "print JSON");
  sub->add_flag("--wyckoff", o->wyckoff, "with the text output: the Wyckoff positions (ITA's table)");
  sub->add_flag("--layer", o->layer,
                "with --cif: the layer group (ITE) of a slab with vacuum along c, e.g. a monolayer");
  sub->callback([o, io, execute] {
    if (!execute) return;
    take_mcif(o->cif, o->mcif);
    take_poscar(o->cif, o->poscar_file, o->poscar);
    if (!o->block.empty() && o->cif.empty()) throw UserError("--block needs --cif FILE");
    if (o->layer && o->cif.empty()) throw UserError("--layer needs --cif FILE");
    std::optional<GroupSpec> spec = group_spec_of(o->group, !o->cif.empty());
    *io.out << (spec ? describe(*spec, o->json, o->wyckoff) : describe_cif(*o, io));
  });
}

}  // namespace sgv::cli
