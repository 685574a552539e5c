// Shared by the structure tests: hand-made CIFs, written as variations of the shipped ones (tests/data/cifs)
// into a temporary directory.
#pragma once
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace sgv_test {

inline std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::string shared_cif(const std::string& f) {
  return read(std::string(SGV_TEST_DATA) + "/cifs/" + f);
}

// `text` with the first `from` replaced by `to` (a test failure when `from` is not there).
inline std::string replace(std::string text, const std::string& from, const std::string& to) {
  auto p = text.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  if (p != std::string::npos) text.replace(p, from.size(), to);
  return text;
}

// The 1-based line where `what` starts, 0 when absent.
inline int line_of(const std::string& text, const std::string& what) {
  auto p = text.find(what);
  return p == std::string::npos ? 0 : 1 + static_cast<int>(std::count(text.begin(), text.begin() + p, '\n'));
}

// A temporary directory per test for the CIFs it writes.
class CifDir : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/sgv-cif-XXXXXX";
    ASSERT_NE(mkdtemp(tmpl), nullptr);
    dir = tmpl;
  }
  void TearDown() override { std::filesystem::remove_all(dir); }
  std::string write(const std::string& name, const std::string& text) {
    std::string p = dir + "/" + name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  std::string dir;
};

}  // namespace sgv_test
