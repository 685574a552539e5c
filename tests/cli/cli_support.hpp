// The CLI tests run the real binary (SGV_BINARY) as a user would: files in and out, a scratch directory, one run
// with its exit and its captured stdout and stderr.
#pragma once
#include <stdlib.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

namespace sgv::cli_test {

namespace fs = std::filesystem;

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

inline void spit(const fs::path& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }

// One shell word: 'text' with every ' written as '\''.
inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// A fresh directory /tmp/PREFIX-XXXXXX, removed with its content at the end of the scope.
struct Scratch {
  fs::path dir;
  explicit Scratch(const std::string& prefix = "sgv-test") {
    std::string tmpl = "/tmp/" + prefix + "-XXXXXX";
    if (!::mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp " + tmpl);
    dir = tmpl;
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

struct SgvRun {
  bool exited = false;  // false: killed by a signal (a crash)
  int status = -1;      // the exit status when exited
  std::string out, err;
};

// SGV_BINARY ARGS (ARGS is shell text), stdin from /dev/null; stdout and stderr go through files in a scratch
// directory of their own, so that nothing appears in the directories a test lists.
inline SgvRun run_sgv(const std::string& args) {
  Scratch capture("sgv-run");
  const fs::path out = capture.dir / "stdout", err = capture.dir / "stderr";
  const std::string cmd = shell_quote(SGV_BINARY) + " " + args + " >" + shell_quote(out.string()) + " 2>" +
                          shell_quote(err.string()) + " </dev/null";
  const int st = std::system(cmd.c_str());
  SgvRun r;
  r.exited = WIFEXITED(st);
  r.status = r.exited ? WEXITSTATUS(st) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

}  // namespace sgv::cli_test
