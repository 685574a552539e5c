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

// `t` without the loop that starts with `tag` (up to the next loop_).
inline std::string without_op_loop(const std::string& t, const std::string& tag) {
  auto a = t.find("loop_\n" + tag);
  auto b = t.find("loop_", a + 5);
  return t.substr(0, a) + t.substr(b);
}

// COD 9000779's corundum (R -3 c, hexagonal axes) rewritten in its rhombohedral cell (a = 5.128 A, alpha =
// 55.28 deg): 2 Al2O3, 4 Al (4c) + 6 O (6e).
inline std::string corundum_rhombohedral() {
  std::string t = shared_cif("corundum_COD9000779.cif");
  t = replace(replace(replace(t, "_cell_angle_alpha                90", "_cell_angle_alpha 55.28"),
                      "_cell_angle_beta                 90", "_cell_angle_beta 55.28"),
              "_cell_angle_gamma                120", "_cell_angle_gamma 55.28");
  t = replace(replace(t, "_cell_length_a                   4.7602", "_cell_length_a 5.128"),
              "_cell_length_b                   4.7602", "_cell_length_b 5.128");
  t = replace(t, "_cell_length_c                   12.9933", "_cell_length_c 5.128");
  // hexagonal (0,0,z) -> rhombohedral (z,z,z); (x,0,1/4) -> (x+1/4, -x+1/4, 1/4) (ITA 1.5.1.3, obverse)
  t = replace(t, "Al1 Al 0 0 0.35228 1", "Al1 Al 0.35228 0.35228 0.35228 1");
  return replace(t, "O1 O 0.30624 0 0.25 1", "O1 O 0.55624 -0.05624 0.25 1");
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
