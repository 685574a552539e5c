// sgv: crystallographic groups from versors, exported as animated 3D scenes.
#include <cstdio>
#include <exception>
#include <string>

#include "commands.hpp"

#ifndef SGV_VERSION
#define SGV_VERSION "0.0.0"
#endif

int main(int argc, char** argv) {
  CLI::App app{"sgv - crystal symmetry from versors, as animated 3D scenes (glTF, USD, HTML)", "sgv"};
  app.set_version_flag("--version", std::string("sgv ") + SGV_VERSION);
  app.require_subcommand(1);
  sgv::cli::add_list_command(app);
  sgv::cli::add_info_command(app);
  sgv::cli::add_export_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::string msg = e.what();
    if (auto nl = msg.find('\n'); nl != std::string::npos) msg.resize(nl);
    std::fprintf(stderr, "sgv: %s (see sgv --help)\n", msg.c_str());
    return 2;
  } catch (const std::exception& e) {
    std::string msg = e.what();
    if (auto nl = msg.find('\n'); nl != std::string::npos) msg.resize(nl);
    std::fprintf(stderr, "sgv: %s\n", msg.c_str());
    return 1;
  } catch (...) {
    std::fprintf(stderr, "sgv: unexpected internal error\n");
    return 1;
  }
  return 0;
}
