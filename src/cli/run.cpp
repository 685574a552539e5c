// sgv::cli::run: the app (one subcommand per cmd_*.cpp) and the one place errors become a line on stderr.
#include "run.hpp"

#include <exception>
#include <functional>
#include <iostream>
#include <new>
#include <string>
#include <string_view>
#include <vector>

#include "commands.hpp"

#ifndef SGV_VERSION
#define SGV_VERSION "0.0.0"
#endif

namespace sgv::cli {

std::string first_line(const char* what) {
  std::string msg = what ? what : "";
  if (auto nl = msg.find('\n'); nl != std::string::npos) msg.resize(nl);
  if (msg.size() > 400) msg = msg.substr(0, 400) + "...";
  return msg;
}

namespace {

// A Hall symbol of a centrosymmetric group starts with '-' ("-F 4vw 2vw 3"), which CLI11 reads as the short
// option -F. An argument "-X..." where -X is no option of sgv or its subcommands and X is a lattice letter of
// the Hall symbols (P A B C I R F; ITA 1.4.2.5) or the argument has a blank in it, is therefore a group: it
// goes behind
// "--", where CLI11 reads positionals. ("-o/tmp/my file.glb" is -o with its value.)
// Returns the arguments in CLI11's order for parse(std::vector) (reversed).
std::vector<std::string> arguments_for_cli11(CLI::App& app, int argc, const char* const* argv) {
  std::vector<std::string> front, groups;
  bool positional_only = false;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i] ? argv[i] : "";
    bool group =
        !positional_only && a.size() > 1 && a[0] == '-' && a[1] != '-' &&
        (a.find(' ') != std::string::npos || std::string_view("PABCIRF").find(a[1]) != std::string::npos);
    if (group) {
      const std::string flag = a.substr(0, 2);
      group = app.get_option_no_throw(flag) == nullptr;
      for (CLI::App* sub : app.get_subcommands(std::function<bool(CLI::App*)>{}))
        if (sub->get_option_no_throw(flag) != nullptr) group = false;
    }
    if (a == "--") positional_only = true;
    (group ? groups : front).push_back(std::move(a));
  }
  if (!groups.empty() && !positional_only) front.push_back("--");
  front.insert(front.end(), groups.begin(), groups.end());
  return {front.rbegin(), front.rend()};
}

}  // namespace

int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err, bool execute) {
  // Each message is written whole, so that a line on stderr is one write.
  auto fail = [&err](const std::string& line, int status) {
    err << "sgv: " + line + "\n" << std::flush;
    return status;
  };
  try {
    CLI::App app{"sgv - crystal symmetry from versors, as animated 3D scenes (glTF, USD, HTML)", "sgv"};
    app.set_version_flag("--version", std::string("sgv ") + SGV_VERSION);
    app.require_subcommand(1);
    const Streams io{&out, &err};
    add_list_command(app, io, execute);
    add_info_command(app, io, execute);
    add_export_command(app, io, execute);
    add_batch_command(app, io, execute);
    try {
      app.parse(arguments_for_cli11(app, argc, argv));
    } catch (const CLI::CallForHelp& e) {
      return execute ? app.exit(e, out, err) : 0;
    } catch (const CLI::CallForAllHelp& e) {
      return execute ? app.exit(e, out, err) : 0;
    } catch (const CLI::CallForVersion& e) {
      return execute ? app.exit(e, out, err) : 0;
    } catch (const CLI::ParseError& e) {
      return fail(first_line(e.what()) + " (see sgv --help)", 2);
    }
  } catch (const ExitStatus& e) {
    out.flush();
    return e.status;
  } catch (const std::bad_alloc&) {
    err << "sgv: out of memory\n" << std::flush;  // no allocation on this path
    return 1;
  } catch (const std::exception& e) {
    return fail(first_line(e.what()), 1);
  } catch (...) {
    return fail("unexpected internal error", 1);
  }
  out.flush();
  return 0;
}

int run(int argc, const char* const* argv, bool execute) {
  return run(argc, argv, std::cout, std::cerr, execute);
}

}  // namespace sgv::cli
