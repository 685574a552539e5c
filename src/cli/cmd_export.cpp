#include "commands.hpp"

namespace sgv::cli {

void add_export_command(CLI::App& app) {
  auto* sub = app.add_subcommand("export", "export a group or a structure as an animated scene (.glb, .gltf, .usda, .usdz, .html)");
  sub->callback([] { throw UserError("'export' is not implemented yet"); });
}

}  // namespace sgv::cli
