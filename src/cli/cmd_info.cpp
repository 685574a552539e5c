#include "commands.hpp"

namespace sgv::cli {

void add_info_command(CLI::App& app) {
  auto* sub = app.add_subcommand("info", "describe a group: symbols, generators, operations, symmetry elements");
  sub->callback([] { throw UserError("'info' is not implemented yet"); });
}

}  // namespace sgv::cli
