// The whole command line as a function: main() only calls run(); the tests call it in process with string
// streams, the fuzz harness with execute = false.
#pragma once
#include <ostream>

namespace sgv::cli {

// Parses and checks argv and, when `execute`, runs the subcommand, writing its result to `out` and warnings
// to `err`. Never throws: a bad command line or bad input writes one line "sgv: reason" to `err` and returns
// 1 (bad input) or 2 (bad command line); --help and --version write to `out` and return 0. With execute =
// false the subcommands' callbacks are not run (no work, no file).
int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err, bool execute = true);
// The same on std::cout and std::cerr (stdout and stderr).
int run(int argc, const char* const* argv, bool execute = true);

}  // namespace sgv::cli
