// ITA's Wyckoff positions as spglib ships them (tests/data/wyckoff/Wyckoff.csv, BSD-3-Clause, all 530
// settings), read independently of src/symmetry: the test reference of the Wyckoff data and of the scene's
// wyckoff layer.
#pragma once
#include <gtest/gtest.h>

#include <cctype>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "sgv/symmetry/op.hpp"

namespace sgv::test {

struct TablePosition {
  int multiplicity = 0;
  std::string letter, site_symmetry;
  std::vector<std::string> coordinates;  // as listed: one centring class ("(0,0,0)+" block)
};

// hall -> positions in the file's order (general position first).
inline std::map<int, std::vector<TablePosition>> read_table() {
  std::ifstream in(SGV_SOURCE_DIR "/tests/data/wyckoff/Wyckoff.csv");
  std::map<int, std::vector<TablePosition>> table;
  std::string line;
  int hall = 0;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string part; std::getline(ss, part, ':');) f.push_back(part);
    if (f.empty()) continue;
    if (f[0] == "end of data") break;
    if (!f[0].empty()) {
      hall = std::stoi(f[0]);
      continue;
    }
    if (f.size() > 3 && !f[3].empty()) table[hall].push_back({std::stoi(f[2]), f[3], f[4], {}});
    for (std::size_t i = 5; i < f.size(); ++i)
      if (!f[i].empty()) table[hall].back().coordinates.push_back(f[i].substr(1, f[i].size() - 2));
  }
  return table;
}

// "-x+1/2,3/4,2x+z": an affine map of x, y, z (test-local parser; W may be singular).
inline Op parse_map(const std::string& text) {
  Op m;
  m.rot = IMat3{};
  int row = 0;
  std::size_t i = 0;
  while (i <= text.size()) {
    if (i == text.size() || text[i] == ',') {
      ++row, ++i;
      continue;
    }
    int sign = 1;
    if (text[i] == '+' || text[i] == '-') sign = text[i++] == '-' ? -1 : 1;
    int num = 0, den = 1;
    bool has_num = false;
    while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])))
      num = num * 10 + (text[i++] - '0'), has_num = true;
    if (i < text.size() && text[i] == '/') {
      ++i;
      den = 0;
      while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])))
        den = den * 10 + (text[i++] - '0');
    }
    if (i < text.size() && (text[i] == 'x' || text[i] == 'y' || text[i] == 'z')) {
      m.rot[row][text[i] - 'x'] += sign * (has_num ? num : 1);
      ++i;
    } else {
      EXPECT_EQ(kDen % den, 0) << text;
      m.tran[row] += sign * num * (kDen / den);
    }
  }
  EXPECT_EQ(row, 3) << text;
  return m;
}

}  // namespace sgv::test
