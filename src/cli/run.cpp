// sgv::cli::run: the app (one subcommand per cmd_*.cpp) and the one place errors become a line on stderr.
#include "run.hpp"

#include <cstdio>
#include <exception>
#include <functional>
#include <new>
#include <string>
#include <vector>

#include "commands.hpp"

#ifndef SGV_VERSION
#define SGV_VERSION "0.0.0"
#endif

namespace sgv::cli {

namespace {

// The first line of a message, so that no multi-line text (CLI11's help) reaches stderr.
std::string first_line(const char* what) {
  std::string msg = what ? what : "";
  if (auto nl = msg.find('\n'); nl != std::string::npos) msg.resize(nl);
  if (msg.size() > 400) msg = msg.substr(0, 400) + "...";
  return msg;
}

// A Hall symbol of a centrosymmetric group starts with '-' ("-F 4vw 2vw 3"), which CLI11 reads as the short option
// -F. An argument "-X ..." with a space, where -X is no option of sgv or its subcommands, is therefore a group: it goes behind "--", where CLI11 reads positionals.
// Returns the arguments in CLI11's order for parse(std::vector) (reversed).
std::vector<std::string> arguments_for_cli11(CLI::App& app, int argc, const char* const* argv) {
  std::vector<std::string> front, groups;
  bool positional_only = false;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i] ? argv[i] : "";
    auto space = a.find(' ');
    bool group = !positional_only && a.size() > 1 && a[0] == '-' && a[1] != '-' && space != std::string::npos;
    if (group) {  // "-o/tmp/my file.glb" is -o with its value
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

int run(int argc, const char* const* argv, bool execute) {
  try {
    CLI::App app{"sgv - crystal symmetry from versors, as animated 3D scenes (glTF, USD, HTML)", "sgv"};
    app.set_version_flag("--version", std::string("sgv ") + SGV_VERSION);
    app.require_subcommand(1);
    add_list_command(app, execute);
    add_info_command(app, execute);
    add_export_command(app, execute);
    try {
      app.parse(arguments_for_cli11(app, argc, argv));
    } catch (const CLI::CallForHelp& e) {
      return execute ? app.exit(e) : 0;
    } catch (const CLI::CallForAllHelp& e) {
      return execute ? app.exit(e) : 0;
    } catch (const CLI::CallForVersion& e) {
      return execute ? app.exit(e) : 0;
    } catch (const CLI::ParseError& e) {
      std::fprintf(stderr, "sgv: %s (see sgv --help)\n", first_line(e.what()).c_str());
      return 2;
    }
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "sgv: out of memory\n");
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sgv: %s\n", first_line(e.what()).c_str());
    return 1;
  } catch (...) {
    std::fprintf(stderr, "sgv: unexpected internal error\n");
    return 1;
  }
  return 0;
}

}  // namespace sgv::cli
