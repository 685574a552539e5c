// The whole command line as a function: main() only calls run(); the fuzz harness calls it with execute = false.
#pragma once

namespace sgv::cli {

// Parses and checks argv and, when `execute`, runs the subcommand. Never throws: a bad command line or bad input
// prints one line "sgv: reason" on stderr and returns 1 (bad input) or 2 (bad command line); --help and
// --version print and return 0. With execute = false the subcommands' callbacks are not run (no work, no file).
int run(int argc, const char* const* argv, bool execute = true);

}  // namespace sgv::cli
