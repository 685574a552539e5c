// The 924 ITA symbol test vectors (tests/data/ita-symop-strings/): analyze_op must print each operation's
// symbol exactly as the International Tables do.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "sgv/symmetry/element.hpp"

namespace sgv {
namespace {

struct Vector {
  int number = 0;
  int idx = 0;
  std::string xyz, ita;
};

std::vector<Vector> read_vectors() {
  std::ifstream in(std::string(SGV_TEST_DATA) + "/ita-symop-strings/ita_symop_testvectors.tsv");
  std::vector<Vector> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, '\t')) f.push_back(cell);
    if (f.size() != 4) continue;
    out.push_back({std::stoi(f[0]), std::stoi(f[1]), f[2], f[3]});
  }
  return out;
}

// Vectors that we believe are wrong -> the symbol we print instead, with the reason (docs/symmetry-elements.md).
const std::map<std::string, std::string>& known_wrong() {
  static const std::map<std::string, std::string> m = {
      // I4_1/amd origin 2: the plane x,x,z (normal [1-10], lattice basis [110], [001]) with glide vector
      // (3/4,3/4,1/4) = (-1/4,-1/4,1/4) + [110]: a quarter of the diagonal -(a+b)+c, and 2g = (3/2,3/2,1/2) is
      // an I-centring vector - a d glide by ITA's definition (Table 2.1.2.2). The same file calls the
      // congruent cases d: 141 "y+1/4,x+1/4,z+3/4" -> d (1/4,1/4,3/4) (the other glide of this very plane,
      // differing by the centring), 142 "y+3/4,x+3/4,z+3/4" -> d (3/4,3/4,3/4). The vector's 'g' is a slip.
      {"141 y+3/4,x+3/4,z+1/4", "d (3/4,3/4,1/4) x,x,z"},
  };
  return m;
}

TEST(ElementsItaVectors, AllAgreeExceptDocumented) {
  auto vectors = read_vectors();
  ASSERT_EQ(vectors.size(), 924u);
  int agree = 0, documented = 0;
  for (const auto& v : vectors) {
    OpInfo info = analyze_op(parse_triplet(v.xyz));
    std::string key = std::to_string(v.number) + " " + v.xyz;
    if (info.ita == v.ita) {
      ++agree;
      EXPECT_EQ(known_wrong().count(key), 0u) << "listed as wrong but agrees: " << key;
    } else if (known_wrong().count(key)) {
      ++documented;
      EXPECT_EQ(info.ita, known_wrong().at(key)) << key;
    } else {
      ADD_FAILURE() << v.number << " " << v.xyz << ": expected '" << v.ita << "', got '" << info.ita << "'";
    }
  }
  std::printf("ITA vectors: %d of %zu agree, %d documented disagreements\n", agree, vectors.size(), documented);
}

}  // namespace
}  // namespace sgv
