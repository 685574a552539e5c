#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "sgv/structure/structure_json.hpp"

namespace sgv::cli {

namespace {
// `sgv info --cif FILE [--block NAME] [--json]`: the structure's setting and the atoms of one cell; warnings
// (e.g. a name that contradicts the operation loop) go to stderr, one line each.
void info_cif(const std::string& path, const std::string& block, bool json) {
  Structure s = load_structure(path, block);
  for (const auto& w : s.warnings) std::fprintf(stderr, "sgv: warning: %s\n", w.c_str());
  std::string out = json ? structure_json(s).dump(2) + "\n" : structure_text(s);
  std::fwrite(out.data(), 1, out.size(), stdout);
}
}  // namespace

void add_info_command(CLI::App& app) {
  auto* sub = app.add_subcommand("info", "describe a group: symbols, generators, operations, symmetry elements");
  struct Opts {
    std::string cif, block;
    bool json = false;
  };
  auto o = std::make_shared<Opts>();
  sub->add_option("--cif", o->cif, "describe the structure in a CIF file instead of a group");
  sub->add_option("--block", o->block, "the CIF data block (default: the first with atoms)");
  sub->add_flag("--json", o->json, "print JSON");
  sub->callback([o] {
    if (!o->cif.empty()) return info_cif(o->cif, o->block, o->json);
    throw UserError("'info' is not implemented yet");
  });
}

}  // namespace sgv::cli
