// The CLI only wires stages together: each subcommand registers itself on the app and runs through the
// library. Errors are exceptions with a one-line message; main() prints it and exits non-zero.
#pragma once
#include <CLI/CLI.hpp>

namespace sgv::cli {

// Each adds its subcommand (options and callback) to `app`. With execute = false the callback does nothing
// (parsing and option conversion only, for the command-line fuzz harness); the options stay owned by it.
void add_list_command(CLI::App& app, bool execute = true);
void add_info_command(CLI::App& app, bool execute = true);
void add_export_command(CLI::App& app, bool execute = true);

// Thrown for bad input: main prints "sgv: <what>" and exits with 1.
struct UserError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace sgv::cli
