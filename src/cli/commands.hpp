// The CLI only wires stages together: each subcommand registers itself on the app and runs through the
// library. Errors are exceptions with a one-line message; run() prints it and returns non-zero.
#pragma once
#include <CLI/CLI.hpp>
#include <optional>
#include <ostream>
#include <string>

#include "sgv/structure/structure.hpp"
#include "sgv/symmetry/group_spec.hpp"

namespace sgv::cli {

// Where a command writes: its result (stdout in main) and its warnings (stderr in main).
struct Streams {
  std::ostream* out;
  std::ostream* err;
};

// Each adds its subcommand (options and callback) to `app`. With execute = false the callback does nothing
// (parsing and option conversion only, for the command-line fuzz harness); the options stay owned by it.
void add_list_command(CLI::App& app, Streams io, bool execute = true);
void add_info_command(CLI::App& app, Streams io, bool execute = true);
void add_export_command(CLI::App& app, Streams io, bool execute = true);
void add_batch_command(CLI::App& app, Streams io, bool execute = true);

// Thrown for bad input: run() prints "sgv: <what>" and returns 1.
struct UserError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Thrown by a command that ran to its end but reports an outcome by its exit status (`sgv batch`: some
// inputs refused, or interrupted): run() returns `status` and prints nothing more.
struct ExitStatus {
  int status;
};

// `--mcif FILE` (info, export): the same as --cif FILE, and the file must be a magnetic CIF. Moves the name
// into `cif`; throws UserError when both are given.
void take_mcif(std::string& cif, const std::string& mcif);
// Throws UserError unless the structure has magnetic operations (for --mcif).
void require_magnetic(const std::string& path, bool has_magnetic_operations);
// `--poscar FILE` (info, export): a VASP POSCAR/CONTCAR read as --cif FILE reads a P 1 CIF. Moves the name
// into `cif` and sets `poscar`; throws UserError when --cif or --mcif names a file too.
void take_poscar(std::string& cif, const std::string& poscar_file, bool& poscar);
// The structure in `path`: a POSCAR when `poscar` is set or the name is a POSCAR's (is_poscar_name: POSCAR,
// CONTCAR, *.vasp, *.poscar), else the CIF's data block `block`. A POSCAR has no blocks: --block is refused.
Structure load_input(const std::string& path, const std::string& block, bool poscar);

// The first line of a message, at most 400 characters, so that no multi-line text reaches stderr.
std::string first_line(const char* what);

// The group options of every command that takes a group (GROUP, --hall, --point-group, --plane-group),
// registered and read in one place so that `info` and `export` accept the same arguments and refuse the same
// ones alike.
struct GroupArgs {
  std::string group, point_group, plane_group, magnetic;
  int hall = 0;
  CLI::Option *group_option = nullptr, *hall_option = nullptr, *point_option = nullptr,
              *plane_option = nullptr, *magnetic_option = nullptr;
  // --layer-group, --rod-group, --frieze-group (ITE)
  std::string subperiodic[3];
  CLI::Option* subperiodic_option[3] = {nullptr, nullptr, nullptr};
};
void add_group_options(CLI::App& sub, GroupArgs& args);
// The group the options name, or none when the command reads `--cif` instead (`cif_given`). Throws UserError
// unless exactly one of them is given, std::invalid_argument for a group that does not parse.
std::optional<GroupSpec> group_spec_of(const GroupArgs& args, bool cif_given);
// The subperiodic options (group_args_subperiodic.cpp): registered by add_group_options; how many are given;
// the spec of the one given.
void add_subperiodic_options(CLI::App& sub, GroupArgs& args);
int subperiodic_given(const GroupArgs& args);
GroupSpec subperiodic_spec(const GroupArgs& args);

}  // namespace sgv::cli
