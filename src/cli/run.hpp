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

// Called by main() only: from then on `sgv export` leaves its scene to the process's exit instead of freeing
// it (the kernel takes the memory back at once; freeing the scene's tens of thousands of allocations one by
// one was 5% of an export's instructions). In-process callers (tests, benchmarks) and builds with
// AddressSanitizer free it as usual, so leak checks stay clean; `sgv batch` frees each file's scene.
void leave_scene_to_exit();

}  // namespace sgv::cli
