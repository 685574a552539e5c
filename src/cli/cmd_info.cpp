// `sgv info GROUP | --hall N | --point-group HM | --plane-group N | --cif FILE [--json]`: wiring only; the
// JSON and the text are built in sgv/symmetry/symmetry_json.hpp and sgv/structure/structure_json.hpp.
#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "sgv/structure/structure_json.hpp"
#include "sgv/symmetry/plane_group.hpp"
#include "sgv/symmetry/point_group.hpp"
#include "sgv/symmetry/symmetry_json.hpp"

namespace sgv::cli {

namespace {

void print(const std::string& s) { std::fwrite(s.data(), 1, s.size(), stdout); }

// `sgv info --cif FILE [--block NAME] [--json]`: the structure's setting and the atoms of one cell; warnings
// (e.g. a name that contradicts the operation loop) go to stderr, one line each.
void info_cif(const std::string& path, const std::string& block, bool json) {
  Structure s = load_structure(path, block);
  for (const auto& w : s.warnings) std::fprintf(stderr, "sgv: warning: %s\n", w.c_str());
  print(json ? structure_json(s).dump(2) + "\n" : structure_text(s));
}

}  // namespace

void add_info_command(CLI::App& app, bool execute) {
  auto* sub = app.add_subcommand("info", "describe a group: symbols, generators, operations, symmetry elements");
  struct Opts {
    std::string group, point_group, cif, block;
    int hall = 0, plane_group = 0;
    bool json = false, wyckoff = false;
  };
  auto o = std::make_shared<Opts>();
  sub->add_option("group", o->group, "space group: 227, 227:1, 146:R, Fd-3m, 'F d -3 m', a Hall or geometric symbol");
  sub->add_option("--hall", o->hall, "space-group setting by Hall number 1-530");
  sub->add_option("--point-group", o->point_group, "a crystallographic point group: m-3m, 4/mmm, -42m, 43, ...");
  sub->add_option("--plane-group", o->plane_group, "a plane group by number 1-17");
  sub->add_option("--cif", o->cif, "describe the structure in a CIF file instead of a group");
  sub->add_option("--block", o->block, "the CIF data block (default: the first with atoms)");
  sub->add_flag("--json", o->json, "print JSON");
  sub->add_flag("--wyckoff", o->wyckoff, "with the text output: the Wyckoff positions (ITA's table)");
  sub->callback([o, sub, execute] {
    if (!execute) return;
    int given = !o->group.empty() + (sub->count("--hall") > 0) + !o->point_group.empty() +
                (sub->count("--plane-group") > 0) + !o->cif.empty();
    if (given != 1)
      throw UserError("info needs exactly one of GROUP, --hall N, --point-group HM, --plane-group N, --cif FILE");
    if (!o->cif.empty()) return info_cif(o->cif, o->block, o->json);
    if (!o->point_group.empty()) {
      PointGroup pg = make_point_group(o->point_group);
      print(o->json ? point_group_json(pg).dump(2) + "\n" : point_group_text(pg));
      return;
    }
    if (sub->count("--plane-group")) {
      if (o->plane_group < 1 || o->plane_group > 17)
        throw UserError("plane group " + std::to_string(o->plane_group) + " is not in 1-17");
      PlaneGroup pg = make_plane_group(o->plane_group);
      print(o->json ? plane_group_json(pg).dump(2) + "\n" : plane_group_text(pg));
      return;
    }
    int hall = o->hall;
    if (sub->count("--hall")) {
      if (hall < 1 || hall > 530)
        throw UserError("Hall number " + std::to_string(hall) + " is not in 1-530 (spglib's numbering of the ITA settings)");
    } else {
      hall = find_hall_number(o->group);
    }
    SpaceGroup g = make_space_group(hall);
    print(o->json ? space_group_json(g).dump(2) + "\n" : space_group_text(g) + (o->wyckoff ? wyckoff_text(g) : ""));
  });
}

}  // namespace sgv::cli
