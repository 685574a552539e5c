// The CLI tests run the command line as a user would: files in and out, a scratch directory, one run with its
// exit status and its captured stdout and stderr. run_sgv calls sgv::cli::run in this process
// (src/cli/run.hpp, the function main() calls) with string streams; run_sgv_process runs the real binary
// (SGV_BINARY) through the shell, for what only a process shows: exit statuses, signals, what reaches the
// file descriptors.
#pragma once
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "run.hpp"

namespace sgv::cli_test {

namespace fs = std::filesystem;

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

inline void spit(const fs::path& p, const std::string& s) {
  std::ofstream(p, std::ios::binary) << s;
}

// One shell word: 'text' with every ' written as '\''.
inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// The words of shell text as sh would split them (POSIX 2.2 quoting: '...' literal, "..." with \" \\ \$ \`,
// a backslash outside quotes escapes the next character); no expansions. Throws on an unterminated quote.
inline std::vector<std::string> shell_words(const std::string& text) {
  std::vector<std::string> words;
  std::string w;
  bool in_word = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == ' ' || c == '\t' || c == '\n') {
      if (in_word) words.push_back(w), w.clear(), in_word = false;
      continue;
    }
    in_word = true;
    if (c == '\'') {
      const size_t end = text.find('\'', i + 1);
      if (end == std::string::npos) throw std::invalid_argument("unterminated ' in " + text);
      w += text.substr(i + 1, end - i - 1);
      i = end;
    } else if (c == '"') {
      for (++i;; ++i) {
        if (i >= text.size()) throw std::invalid_argument("unterminated \" in " + text);
        if (text[i] == '"') break;
        if (text[i] == '\\' && i + 1 < text.size() &&
            std::string("\"\\$`").find(text[i + 1]) != std::string::npos)
          ++i;
        w += text[i];
      }
    } else if (c == '\\' && i + 1 < text.size()) {
      w += text[++i];
    } else {
      w += c;
    }
  }
  if (in_word) words.push_back(w);
  return words;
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
  bool exited = false;  // false: killed by a signal (a crash); always true in process
  int status = -1;      // the exit status when exited (run's return value in process)
  std::string out, err;
};

// sgv ARGS in this process: sgv::cli::run on argv {"sgv", ARGS...}, stdout and stderr captured.
inline SgvRun run_sgv_argv(const std::vector<std::string>& args) {
  std::vector<const char*> argv{"sgv"};
  for (const auto& a : args) argv.push_back(a.c_str());
  argv.push_back(nullptr);
  std::ostringstream out, err;
  SgvRun r;
  r.status = sgv::cli::run(int(argv.size()) - 1, argv.data(), out, err);
  r.exited = true;
  r.out = out.str();
  r.err = err.str();
  return r;
}

// sgv ARGS in this process, ARGS as shell text (split by shell_words).
inline SgvRun run_sgv(const std::string& args) {
  return run_sgv_argv(shell_words(args));
}

// The JSON that `sgv ARGS` prints (in process); the run must succeed.
inline nlohmann::json json_of(const std::string& args) {
  SgvRun r = run_sgv(args);
  EXPECT_EQ(r.status, 0) << args << ": " << r.err;
  return nlohmann::json::parse(r.out);
}

// SGV_BINARY ARGS through the shell (ARGS is shell text), stdin from /dev/null; stdout and stderr go through
// files in a scratch directory of their own, so that nothing appears in the directories a test lists.
inline SgvRun run_sgv_process(const std::string& args) {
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
