#include "commands.hpp"

namespace sgv::cli {

void add_list_command(CLI::App& app) {
  auto* sub = app.add_subcommand("list", "list all 530 space-group settings");
  sub->callback([] { throw UserError("'list' is not implemented yet"); });
}

}  // namespace sgv::cli
