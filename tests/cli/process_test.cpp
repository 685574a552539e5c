// End to end through the real binary (SGV_BINARY): what only a process shows. The exit statuses main()
// returns, stdout and stderr as file descriptors (a refusal is one line on stderr, nothing on stdout), a Hall
// symbol with a leading '-' passed through a real argv, and the in-process runs the other CLI tests use
// agreeing byte for byte with the binary's.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "cli_support.hpp"

namespace {

namespace fs = std::filesystem;
using sgv::cli_test::run_sgv;
using sgv::cli_test::run_sgv_process;
using sgv::cli_test::Scratch;
using sgv::cli_test::SgvRun;
using sgv::cli_test::shell_quote;
using sgv::cli_test::slurp;

TEST(Process, ExitStatusesAndOneLineOnStderr) {
  struct Row {
    std::string args;
    int status;
  };
  for (const Row& r : std::vector<Row>{{"info 227", 0},
                                       {"list", 0},
                                       {"--help", 0},
                                       {"--version", 0},
                                       {"info 231", 1},  // bad input
                                       {"info --point-group m-5m", 1},
                                       {"info '-Q 1'", 1},
                                       {"info", 1},
                                       {"info --frobnicate", 2},  // bad command line
                                       {"frobnicate", 2},
                                       {"", 2},
                                       {"info --hall abc", 2}}) {
    SCOPED_TRACE(r.args);
    SgvRun p = run_sgv_process(r.args);
    ASSERT_TRUE(p.exited) << "killed by a signal: " << p.err;
    EXPECT_EQ(p.status, r.status) << p.err;
    if (r.status == 0) {
      EXPECT_FALSE(p.out.empty());
      EXPECT_EQ(p.err, "");
    } else {
      EXPECT_EQ(p.out, "");
      EXPECT_EQ(p.err.rfind("sgv: ", 0), 0u) << p.err;
      EXPECT_EQ(p.err.find('\n'), p.err.size() - 1) << "not one line: " << p.err;
    }
  }
  EXPECT_NE(run_sgv_process("--version").out.find("sgv "), std::string::npos);
  EXPECT_NE(run_sgv_process("--help").out.find("export"), std::string::npos);
}

// The in-process run (sgv::cli::run with string streams) is what main() does: the same status and the same
// bytes.
TEST(Process, InProcessRunsAgreeWithTheBinary) {
  for (const char* args :
       {"info 14", "info --json '-P 2ac 2n'", "info --plane-group p4gm --json", "info --point-group -4m2",
        "list --json", "info 231", "info --frobnicate", "--version", "info 227 --hall 1"}) {
    SCOPED_TRACE(args);
    SgvRun p = run_sgv_process(args), q = run_sgv(args);
    EXPECT_EQ(q.status, p.status);
    EXPECT_TRUE(q.out == p.out) << "stdout differs";
    EXPECT_EQ(q.err, p.err);
  }
}

TEST(Process, ExportsAHallSymbolWithALeadingMinusAndRefusesWithoutAFile) {
  Scratch s("sgv-process");
  const fs::path out = s.dir / "x.glb";
  SgvRun good =
      run_sgv_process("export '-F 4vw 2vw 3' --layers cell,mirrors -o " + shell_quote(out.string()));
  EXPECT_EQ(good.status, 0) << good.err;
  EXPECT_EQ(good.out + good.err, "");
  EXPECT_EQ(slurp(out).substr(0, 4), "glTF");
  fs::remove(out);
  for (const char* bad : {"'-P 2ac 2ab 9x'", "227 --cells 0", "--plane-group 18"}) {
    SgvRun r = run_sgv_process(std::string("export ") + bad + " -o " + shell_quote(out.string()));
    EXPECT_EQ(r.status, 1) << bad << ": " << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << bad << ": " << r.err;
    EXPECT_TRUE(fs::is_empty(s.dir)) << bad;
  }
}

}  // namespace
