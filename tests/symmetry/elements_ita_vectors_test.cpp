// The 924 ITA symbol test vectors (tests/data/ita-symop-strings/): analyze_op must print each operation's
// symbol exactly as the International Tables do; its type, sense and location kind must be ITA's, spelled as
// ITA spells them, for these and for every operation of the 530 settings as spglib lists them.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "sgv/symmetry/element.hpp"
#include "spglib_support.hpp"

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

// Vectors that we believe are wrong -> the symbol we print instead, with the reason
// (docs/symmetry-elements.md).
const std::map<std::string, std::string>& known_wrong() {
  static const std::map<std::string, std::string> m = {
      // I4_1/amd origin 2: the plane x,x,z (normal [1-10], lattice basis [110], [001]) with glide vector
      // (3/4,3/4,1/4) = (-1/4,-1/4,1/4) + [110]: a quarter of the diagonal -(a+b)+c, and 2g = (3/2,3/2,1/2)
      // is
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
  std::printf("ITA vectors: %d of %zu agree, %d documented disagreements\n", agree, vectors.size(),
              documented);
}

// ITA 2016 Table 1.2.2.1: the type of a rotation part as ITA spells it, with det W, tr W and the order.
struct TypeRow {
  const char* ita;
  OpType type;
  int det, trace, order;
  bool sense;  // a sense of rotation is part of the symbol
};
constexpr TypeRow kTypes[] = {
    {"1", OpType::One, 1, 3, 1, false},         {"2", OpType::Two, 1, -1, 2, false},
    {"3", OpType::Three, 1, 0, 3, true},        {"4", OpType::Four, 1, 1, 4, true},
    {"6", OpType::Six, 1, 2, 6, true},          {"-1", OpType::BarOne, -1, -3, 2, false},
    {"m", OpType::Reflection, -1, 1, 2, false}, {"-3", OpType::BarThree, -1, 0, 6, true},
    {"-4", OpType::BarFour, -1, -1, 4, true},   {"-6", OpType::BarSix, -1, -2, 6, true},
};
const TypeRow* row_of(OpType t) {
  for (const auto& r : kTypes)
    if (r.type == t) return &r;
  return nullptr;
}
const TypeRow* row_of(const std::string& ita) {
  for (const auto& r : kTypes)
    if (ita == r.ita) return &r;
  return nullptr;
}

TEST(ElementsItaVectors, VocabularySpelledAsIta) {
  for (const auto& r : kTypes) {
    EXPECT_EQ(to_string(r.type), r.ita);
    EXPECT_EQ(row_of(to_string(r.type)), &r);  // to_string is one-to-one: the spelling round-trips
  }
  EXPECT_EQ(to_string(Sense::None), "");
  EXPECT_EQ(to_string(Sense::Plus), "+");
  EXPECT_EQ(to_string(Sense::Minus), "-");
  // The JSON location kinds (docs/symmetry-elements.md).
  EXPECT_EQ(to_string(LocationKind::None), "none");
  EXPECT_EQ(to_string(LocationKind::Point), "point");
  EXPECT_EQ(to_string(LocationKind::Line), "line");
  EXPECT_EQ(to_string(LocationKind::Plane), "plane");
}

// The head of ITA's symbol: "4+(0,0,1/4) 0,0,z" -> type "4", sense "+"; "t (1/2,1/2,0)" and glides a, b, c,
// n, d, g, e -> types 1 and m.
TEST(ElementsItaVectors, TypeAndSenseAsInTheSymbols) {
  int checked = 0;
  for (const auto& v : read_vectors()) {
    std::string head = v.ita.substr(0, v.ita.find_first_of(" ("));
    std::string type = head, sense;
    if (head == "t")
      type = "1";
    else if (head.size() == 1 && std::string("abcndgem").find(head) != std::string::npos)
      type = "m";
    else if (head.back() == '+' || head.back() == '-')
      type = head.substr(0, head.size() - 1), sense = head.back();
    const TypeRow* row = row_of(type);
    ASSERT_NE(row, nullptr) << v.ita;
    OpInfo info = analyze_op(parse_triplet(v.xyz));
    EXPECT_EQ(info.type, row->type) << v.number << " " << v.xyz;
    EXPECT_EQ(to_string(info.sense), sense) << v.number << " " << v.xyz;
    ++checked;
  }
  EXPECT_EQ(checked, 924);
}

// Every operation of the 530 settings (spglib's general positions, not ours): the type's spelling is one of
// ITA's and agrees with det, trace and order of W; a sense exactly for 3, 4, 6, -3, -4, -6, and the inverse
// of such an operation has the other sense; the location kind follows the type.
TEST(ElementsItaVectors, EveryOperationOfThe530Settings) {
  int ops = 0;
  std::map<std::string, int> per_type;
  for (int h = 1; h <= 530; ++h)
    for (const Op& op : test::spglib_op_list(h)) {
      const OpInfo info = analyze_op(op);
      const TypeRow* row = row_of(to_string(info.type));
      ASSERT_NE(row, nullptr) << h << " " << op.triplet();
      EXPECT_EQ(row, row_of(info.type));
      EXPECT_EQ(op.det(), row->det) << h << " " << op.triplet();
      EXPECT_EQ(op.trace(), row->trace) << h << " " << op.triplet();
      EXPECT_EQ(info.order, row->order) << h << " " << op.triplet();
      EXPECT_EQ(info.sense != Sense::None, row->sense) << h << " " << op.triplet();
      if (row->sense) {
        const OpInfo inv = analyze_op(op.inverse());
        EXPECT_EQ(inv.type, info.type);
        EXPECT_NE(inv.sense, info.sense) << h << " " << op.triplet();
      }
      const OpType t = row->type;
      const LocationKind want = t == OpType::One          ? LocationKind::None
                                : t == OpType::BarOne     ? LocationKind::Point
                                : t == OpType::Reflection ? LocationKind::Plane
                                                          : LocationKind::Line;
      EXPECT_EQ(info.location.kind, want) << h << " " << op.triplet();
      ++per_type[row->ita];
      ++ops;
    }
  EXPECT_EQ(ops, 7388);
  EXPECT_EQ(per_type.size(), 10u);  // every type occurs
  std::printf("%d operations of the 530 settings\n", ops);
}

}  // namespace
}  // namespace sgv
