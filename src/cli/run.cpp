// sgv::cli::run: the app (one subcommand per cmd_*.cpp) and the one place errors become a line on stderr.
#include "run.hpp"

#include <cstdio>
#include <exception>
#include <functional>
#include <new>
#include <string>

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
      app.parse(argc, argv);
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
