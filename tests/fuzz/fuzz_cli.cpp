// libFuzzer harness: the command line. The input is split at newlines into argv (argv[0] = "sgv") and parsed
// and checked by sgv::cli::run without running the subcommand (no work, no file). run must return, never
// throw or crash, whatever the arguments. The --help text and the one-line reasons are silenced by running
// with -close_fd_mask=3 (libFuzzer and the sanitizers keep reporting on a duplicate of stderr).
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "run.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args{"sgv"};
  std::string cur;
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == '\n') {
      args.push_back(cur);
      cur.clear();
    } else {
      cur += char(data[i]);
    }
  }
  if (!cur.empty()) args.push_back(cur);
  if (args.size() > 64) return 0;
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  argv.push_back(nullptr);
  int rc = sgv::cli::run(int(args.size()), argv.data(), /*execute=*/false);
  if (rc < 0 || rc > 2) std::abort();
  return 0;
}
