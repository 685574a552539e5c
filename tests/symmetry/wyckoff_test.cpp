// Wyckoff positions derived from sgv's exact groups against two independent sources: ITA's tables as spglib
// ships them (tests/data/wyckoff/Wyckoff.csv, BSD-3-Clause, all 530 settings) and spglib's own Wyckoff
// assignment (spg_get_dataset) of structures with one atom type on each position.
#include "sgv/symmetry/wyckoff.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "sgv/symmetry/symmetry_json.hpp"
#include "spglib_support.hpp"
#include "wyckoff_table_support.hpp"

namespace sgv {
namespace {

using test::parse_map;
using test::read_table;
using test::TablePosition;

// The table gives the site-symmetry symbols of an orthorhombic setting in the directions of the standard
// setting; sgv orients them to the setting's own axes a, b, c. The setting symbol ("cab", "ba-c", "1bca")
// says which standard axis each of them is: component i of the setting's symbol is the standard's component
// for axis letter i (ITA Table 4.3.2.1: P 2 2 21 in "cab" is P 21 2 2).
std::string oriented_to_setting(const std::string& symbol, int hall) {
  const Setting& st = all_settings().at(hall - 1);
  if (crystal_system_of(st.number) != CrystalSystem::Orthorhombic || symbol == "1" || symbol == "-1")
    return symbol;
  std::string axes;
  for (char c : st.choice)
    if (c >= 'a' && c <= 'c') axes += c;
  if (axes.empty()) return symbol;
  std::vector<std::string> part;
  for (std::size_t i = 0; i < symbol.size();) {
    std::size_t n = symbol.compare(i, 3, "2/m") == 0 ? 3 : 1;
    part.push_back(symbol.substr(i, n));
    i += n;
  }
  EXPECT_EQ(part.size(), 3u) << symbol;
  if (part.size() != 3 || axes.size() != 3) return symbol;
  return part[axes[0] - 'a'] + part[axes[1] - 'a'] + part[axes[2] - 'a'];
}

std::vector<Op> sgv_ops(int hall) {
  std::vector<Op> ops;
  for (const Operation& o : make_space_group(hall).operations) ops.push_back(o.op);
  return ops;
}

TEST(Wyckoff, CoordinateText) {
  for (const char* t : {"x,2x,z", "-x+1/2,3/4,z+1/2", "1/8,1/8,1/8", "0,0,0", "-2x,-x,1/2", "x,y,z"})
    EXPECT_EQ(coordinate_text(parse_map(t)), t);
}

// Every setting: the same letters in the same order, and per letter the same multiplicity, oriented
// site-symmetry symbol (orthorhombic settings: the table's, re-oriented to the setting's axes) and set of
// points in the cell (exact affine maps of x, y, z modulo the lattice; the table's "(0,0,0)+" block times the
// centring translations of spglib's database).
TEST(Wyckoff, AllSettingsMatchItaTable) {
  auto table = read_table();
  ASSERT_EQ(table.size(), 530u);
  int positions = 0;
  for (int hall = 1; hall <= 530; ++hall) {
    SCOPED_TRACE("Hall " + std::to_string(hall));
    std::vector<Op> centring;
    for (const Op& o : test::spglib_ops(hall))
      if (o.rot == Op{}.rot) centring.push_back(o);
    const std::size_t order = test::spglib_ops(hall).size();
    std::vector<WyckoffPosition> wp;
    try {
      wp = wyckoff_positions(hall, sgv_ops(hall));
    } catch (const std::exception& e) {
      ADD_FAILURE() << e.what();
      continue;
    }
    const auto& expected = table.at(hall);
    ASSERT_EQ(wp.size(), expected.size());
    for (std::size_t k = 0; k < wp.size(); ++k) {
      const TablePosition& t =
          expected[expected.size() - 1 - k];  // the file lists the general position first
      const WyckoffPosition& w = wp[k];
      SCOPED_TRACE("letter " + t.letter);
      EXPECT_EQ(w.letter, t.letter);
      EXPECT_EQ(w.multiplicity, t.multiplicity);
      EXPECT_EQ(w.site_symmetry, oriented_to_setting(t.site_symmetry, hall));
      EXPECT_EQ(w.coordinates.front(), parse_map(t.coordinates.front()).wrapped());
      std::set<Op> mine, theirs;
      for (const Op& m : w.coordinates) mine.insert(m.wrapped());
      for (const std::string& s : t.coordinates)
        for (const Op& c : centring) theirs.insert((c * parse_map(s)).wrapped());
      EXPECT_EQ(mine.size(), w.coordinates.size()) << "repeated points";
      EXPECT_EQ(mine, theirs);
      EXPECT_EQ(w.site_ops.size() * w.multiplicity, order);
      ++positions;
    }
  }
  EXPECT_EQ(positions, 3467);
}

// The site-symmetry operations fix the representative's every point, and the general position's are the
// identity alone.
TEST(Wyckoff, SiteGroupsFixTheirPoints) {
  for (int hall : {1, 2, 72, 108, 226, 400, 485, 525, 526, 530}) {
    SCOPED_TRACE("Hall " + std::to_string(hall));
    for (const WyckoffPosition& w : wyckoff_positions(hall, sgv_ops(hall))) {
      const Op& rep = w.coordinates.front();
      for (const Op& s : w.site_ops) EXPECT_EQ(s * rep, rep) << w.letter << " " << s.triplet();
      EXPECT_EQ(w.site_ops.front(), Op{});
    }
    EXPECT_EQ(wyckoff_positions(hall, sgv_ops(hall)).back().site_ops.size(), 1u);
  }
}

// spglib's Wyckoff assignment of a structure with one atom type per Wyckoff position, all points of the
// position in the cell, free parameters at generic values: the letters and site-symmetry symbols of
// spg_get_dataset for every atom, in the 230 standard settings. (In other settings spglib's dataset gives the
// letters of its standardised cell, which differ from its own table's for e.g. P 1 1 2.)
TEST(Wyckoff, SpglibAssignsTheSameLetters) {
  for (int number = 1; number <= 230; ++number) {
    int hall = standard_hall_number(number);
    SCOPED_TRACE("No. " + std::to_string(number) + ", Hall " + std::to_string(hall));
    std::vector<WyckoffPosition> wp = wyckoff_positions(hall, sgv_ops(hall));
    std::vector<std::array<double, 3>> pos;
    std::vector<int> types;
    std::vector<std::size_t> which;
    // One atom type per position, and a second general orbit so that no structure (P1 with one atom) is
    // more symmetric than its group.
    for (std::size_t k = 0; k <= wp.size(); ++k) {
      std::size_t which_k = std::min(k, wp.size() - 1);
      // generic, different for every position: no accidental extra symmetry
      double u[3] = {0.0617 + 0.0113 * k, 0.1379 + 0.0071 * k, 0.2203 + 0.0057 * k};
      for (const Op& m : wp[which_k].coordinates) {
        std::array<double, 3> x{};
        for (int i = 0; i < 3; ++i) {
          x[i] = m.tran[i] / double(kDen);
          for (int j = 0; j < 3; ++j) x[i] += m.rot[i][j] * u[j];
          x[i] -= std::floor(x[i]);
        }
        pos.push_back(x);
        types.push_back(static_cast<int>(k) + 1);
        which.push_back(which_k);
      }
    }
    ga::Mat3 b = cell_basis(default_cell(hall));
    double lattice[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) lattice[i][j] = b[i][j];
    SpglibDataset* ds =
        spg_get_dataset_with_hall_number(lattice, reinterpret_cast<double(*)[3]>(pos.data()), types.data(),
                                         static_cast<int>(pos.size()), hall, 1e-5);
    ASSERT_NE(ds, nullptr) << spg_get_error_message(spg_get_error_code());
    EXPECT_EQ(ds->hall_number, hall);
    bool shifted = false;
    for (int i = 0; i < 3; ++i)
      shifted = shifted || std::abs(ds->origin_shift[i] - std::round(ds->origin_shift[i])) > 1e-6;
    EXPECT_FALSE(shifted) << "origin shift " << ds->origin_shift[0] << " " << ds->origin_shift[1] << " "
                          << ds->origin_shift[2];
    if (!shifted)
      for (std::size_t a = 0; a < pos.size(); ++a) {
        const WyckoffPosition& w = wp[which[a]];
        EXPECT_EQ(std::string(1, static_cast<char>('a' + ds->wyckoffs[a])),
                  w.letter == "A" ? std::string(1, 'a' + 26) : w.letter)
            << "atom " << a;
        EXPECT_EQ(std::string(ds->site_symmetry_symbols[a]), w.site_symmetry)
            << "atom " << a << " " << w.letter;
      }
    spg_free_dataset(ds);
  }
}

TEST(Wyckoff, PositionOfDecimalPoint) {
  int hall = 526;  // Fd-3m origin choice 2
  std::vector<Op> ops = sgv_ops(hall);
  auto wp = wyckoff_positions(hall, ops);
  EXPECT_EQ(wyckoff_position_of(wp, ops, {0.125, 0.125, 0.125}, 1e-3).letter, "a");
  EXPECT_EQ(wyckoff_position_of(wp, ops, {0.8750, 0.375, 0.375}, 1e-3).letter, "a");
  EXPECT_EQ(wyckoff_position_of(wp, ops, {0.5, 0.5, 0.5}, 1e-3).letter, "d");
  EXPECT_EQ(wyckoff_position_of(wp, ops, {0.2624, 0.2624, 0.2624}, 1e-3).letter, "e");
  EXPECT_EQ(wyckoff_position_of(wp, ops, {0.3, 0.125, 0.125}, 1e-3).letter, "f");
  EXPECT_EQ(wyckoff_position_of(wp, ops, {0.31, 0.12, 0.05}, 1e-3).letter, "i");
}

// `sgv info GROUP --json`: the `wyckoff` field, ITA's values for Fd-3m origin choice 1 (8a -43m at 0,0,0 and
// 3/4,1/4,3/4 plus the F centring; the general position 192i last).
TEST(Wyckoff, JsonField) {
  nlohmann::json j = space_group_json(make_space_group(525));
  ASSERT_TRUE(j.contains("operations"));
  const auto& w = j.at("wyckoff");
  ASSERT_EQ(w.size(), 9u);
  EXPECT_EQ(w[0].at("letter"), "a");
  EXPECT_EQ(w[0].at("multiplicity"), 8);
  EXPECT_EQ(w[0].at("site_symmetry"), "-43m");
  std::set<std::string> a(w[0].at("coordinates").begin(), w[0].at("coordinates").end());
  EXPECT_EQ(a, (std::set<std::string>{"0,0,0", "3/4,1/4,3/4", "0,1/2,1/2", "3/4,3/4,1/4", "1/2,0,1/2",
                                      "1/4,1/4,1/4", "1/2,1/2,0", "1/4,3/4,3/4"}));
  EXPECT_EQ(w[0].at("coordinates")[0], "0,0,0");
  EXPECT_EQ(w[8].at("letter"), "i");
  EXPECT_EQ(w[8].at("multiplicity"), 192);
  EXPECT_EQ(w[8].at("site_symmetry"), "1");
  EXPECT_EQ(w[8].at("coordinates")[0], "x,y,z");
  EXPECT_NE(wyckoff_text(make_space_group(525)).find("   8 a  -43m     (0,0,0)"), std::string::npos);
}

// PyXtal's layer.csv / rod.csv (tests/data/subperiodic/pyxtal/, MIT): per group
// N,"[['x,y,z',...],['1/2,1/2,z'],
// ...]", the general position first, then the special positions from the last letter to a, each with all its
// coordinate triplets (not reduced).
std::map<int, std::vector<std::vector<std::string>>> read_pyxtal(const std::string& kind) {
  std::ifstream in(SGV_SOURCE_DIR "/tests/data/subperiodic/pyxtal/" + kind + ".csv");
  EXPECT_TRUE(in) << kind;
  std::map<int, std::vector<std::vector<std::string>>> out;
  for (std::string line; std::getline(in, line);) {
    const auto open = line.find("[[");
    if (open == std::string::npos) continue;
    auto& positions = out[std::stoi(line.substr(0, line.find(',')))];
    int depth = 0;
    for (std::size_t i = open; i < line.size(); ++i) {
      if (line[i] == '[' && ++depth == 2) positions.emplace_back();
      if (line[i] == ']') --depth;
      if (line[i] == '\'') {
        const auto e = line.find('\'', i + 1);
        positions.back().push_back(line.substr(i + 1, e - i - 1));
        i = e;
      }
    }
  }
  return out;
}

// Every layer and rod group's Wyckoff positions against PyXtal's table: the same number of positions, per
// letter the same multiplicity and first coordinate (ITE's representative), and the same set of points as
// exact affine maps of x, y, z, modulo the lattice along the periodic directions and exactly along the
// others; the site group has |G| / multiplicity operations, each fixing the representative's every point.
TEST(SubperiodicWyckoff, LayerAndRodGroupsEqualPyXtal) {
  struct Kind {
    SubperiodicKind kind;
    const char* name;
    int positions;
  };
  int total = 0;
  for (const Kind& k : {Kind{SubperiodicKind::Layer, "layer", 0}, Kind{SubperiodicKind::Rod, "rod", 0}}) {
    const auto table = read_pyxtal(k.name);
    ASSERT_EQ(static_cast<int>(table.size()), subperiodic_count(k.kind));
    int positions = 0, points = 0;
    for (const auto& [number, expected] : table) {
      const SubperiodicGroup g = make_subperiodic_group(k.kind, number);
      SCOPED_TRACE(std::string(k.name) + " group " + std::to_string(number));
      auto lattice_class = [&](Op m) {  // wrapped along the periodic directions only
        for (int i = 0; i < 3; ++i)
          if (g.periodic[i]) m.tran[i] = modulo24(m.tran[i]);
        return m;
      };
      std::vector<WyckoffPosition> wp;
      try {
        wp = wyckoff_positions(g);
      } catch (const std::exception& e) {
        ADD_FAILURE() << e.what();
        continue;
      }
      ASSERT_EQ(wp.size(), expected.size());
      for (std::size_t n = 0; n < wp.size(); ++n) {
        const auto& theirs_list = expected[expected.size() - 1 - n];  // a is listed last
        const WyckoffPosition& w = wp[n];
        SCOPED_TRACE("letter " + w.letter);
        EXPECT_EQ(w.letter, std::string(1, static_cast<char>('a' + n)));
        EXPECT_EQ(w.multiplicity, static_cast<int>(theirs_list.size()));
        EXPECT_EQ(w.coordinates.front(), lattice_class(parse_map(theirs_list.front())));
        std::set<Op> mine, theirs;
        for (const Op& m : w.coordinates) mine.insert(m);
        for (const std::string& t : theirs_list) theirs.insert(lattice_class(parse_map(t)));
        EXPECT_EQ(mine.size(), w.coordinates.size()) << "repeated points";
        EXPECT_EQ(theirs.size(), theirs_list.size()) << "repeated points in the table";
        EXPECT_EQ(mine, theirs);
        EXPECT_EQ(w.site_ops.size() * w.multiplicity, g.operations.size());
        for (const Op& s : w.site_ops)
          EXPECT_EQ(s * w.coordinates.front(), w.coordinates.front()) << s.triplet();
        ++positions;
        points += static_cast<int>(theirs_list.size());
      }
    }
    std::cout << k.name << " groups: " << positions << " Wyckoff positions, " << points
              << " points equal PyXtal's\n";
    total += positions;
  }
  EXPECT_EQ(total, 808);  // the rows of PyXtal's two tables
}

// The frieze groups, which no open table lists, through the layer groups (PyXtal's table above): a frieze
// group with the lattice completed by (0,1) is the layer group `layer` (x and y exchanged where `swap`),
// which is checked on the operations first; the frieze's positions are then the layer group's that have a
// point at y = 0 or with y free, in the layer group's letter order relettered from a, every point equal (z =
// 0, exact along y, modulo the x lattice), the site group of order |G| / multiplicity.
TEST(SubperiodicWyckoff, FriezeGroupsEqualTheirLayerGroups) {
  struct Correspondence {
    int layer;
    bool swap;
  };
  const Correspondence layer_of[8] = {{},         {1, false}, {3, false},  {11, false},
                                      {11, true}, {12, true}, {23, false}, {24, false}};
  auto swap_xy = [](const Op& m) {
    const int p[3] = {1, 0, 2};
    Op r;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) r.rot[i][j] = m.rot[p[i]][p[j]];
      r.tran[i] = m.tran[p[i]];
    }
    return r;
  };
  auto in_plane = [](Op m) {  // z = 0, x modulo the lattice
    m.rot[2] = {0, 0, 0};
    m.tran[0] = modulo24(m.tran[0]);
    return m;
  };
  const auto table = read_pyxtal("layer");
  int positions = 0, points = 0;
  for (int n = 1; n <= 7; ++n) {
    const SubperiodicGroup g = make_subperiodic_group(SubperiodicKind::Frieze, n);
    const Correspondence c = layer_of[n];
    SCOPED_TRACE("frieze group " + std::to_string(n) + " " + g.hm);
    std::set<Op> frieze_ops, layer_ops;
    for (const Operation& o : g.operations) frieze_ops.insert((c.swap ? swap_xy(o.op) : o.op).wrapped());
    for (const Operation& o : make_subperiodic_group(SubperiodicKind::Layer, c.layer).operations)
      layer_ops.insert(o.op.wrapped());
    ASSERT_EQ(frieze_ops, layer_ops);
    std::vector<std::set<Op>> expected;
    const auto& layer_positions = table.at(c.layer);
    for (auto it = layer_positions.rbegin(); it != layer_positions.rend(); ++it) {  // a first
      std::set<Op> on_line;
      for (const std::string& t : *it) {
        const Op m = c.swap ? swap_xy(parse_map(t)) : parse_map(t);
        if (m.rot[1] != IVec3{0, 0, 0} || m.tran[1] == 0) on_line.insert(in_plane(m));
      }
      if (on_line.empty()) continue;
      EXPECT_EQ(on_line.size(), it->size()) << "a layer position partly on the frieze's line";
      expected.push_back(on_line);
    }
    const auto wp = wyckoff_positions(g);
    ASSERT_EQ(wp.size(), expected.size());
    for (std::size_t k = 0; k < wp.size(); ++k) {
      const WyckoffPosition& w = wp[k];
      SCOPED_TRACE("letter " + w.letter);
      EXPECT_EQ(w.letter, std::string(1, static_cast<char>('a' + k)));
      EXPECT_EQ(w.multiplicity, static_cast<int>(expected[k].size()));
      const std::set<Op> mine(w.coordinates.begin(), w.coordinates.end());
      EXPECT_EQ(mine.size(), w.coordinates.size());
      EXPECT_EQ(mine, expected[k]);
      EXPECT_EQ(w.site_ops.size() * w.multiplicity, g.operations.size());
      for (const Op& m : w.coordinates) EXPECT_EQ(m.rot[2], (IVec3{0, 0, 0})) << "z is not a parameter";
      ++positions;
      points += w.multiplicity;
    }
  }
  std::cout << "frieze groups: " << positions << " Wyckoff positions, " << points
            << " points equal their layer groups' in PyXtal's table\n";
  EXPECT_EQ(positions, 19);
}

// The site-symmetry symbols of a few groups as ITE prints them (it.iucr.org, Vol. E, ch. 4.1 layer groups
// sgtable4o1o014, 015, 017, 018, 073, 074 and ch. 3.1 rod group sgtable3o1o011; transcribed by hand, as no
// open machine-readable table has them): the monoclinic groups with the single symbol of the unique axis,
// the hexagonal ones with the positions of the space groups' symbols.
TEST(SubperiodicWyckoff, SiteSymbolsAsITEPrintsThem) {
  struct Case {
    SubperiodicKind kind;
    int number;
    std::vector<std::string> symbols;  // letter a first
  };
  const Case cases[] = {
      {SubperiodicKind::Layer, 14, {"2/m", "2/m", "2/m", "2/m", "2", "2", "m", "m", "1"}},      // p 2/m 1 1
      {SubperiodicKind::Layer, 15, {"-1", "-1", "m", "1"}},                                     // p 2_1/m 1 1
      {SubperiodicKind::Layer, 17, {"-1", "-1", "1"}},                                          // p 2_1/b 1 1
      {SubperiodicKind::Layer, 18, {"2/m", "2/m", "-1", "2", "m", "1"}},                        // c 2/m 1 1
      {SubperiodicKind::Layer, 73, {"6..", "3..", "2..", "1"}},                                 // p 6
      {SubperiodicKind::Layer, 74, {"-6..", "-6..", "-6..", "3..", "3..", "3..", "m..", "1"}},  // p -6
      {SubperiodicKind::Rod, 11, {"2/m", "2/m", "2", "m", "m", "1"}},                           // p 1 1 2/m
  };
  for (const Case& c : cases) {
    const SubperiodicGroup g = make_subperiodic_group(c.kind, c.number);
    SCOPED_TRACE(std::string(to_string(c.kind)) + " " + std::to_string(c.number) + " " + g.hm);
    const auto wp = wyckoff_positions(g);
    std::vector<std::string> mine;
    for (const auto& w : wp) mine.push_back(w.site_symmetry);
    EXPECT_EQ(mine, c.symbols);
  }
}

TEST(SubperiodicWyckoff, JsonAndText) {
  const SubperiodicGroup g = make_subperiodic_group(SubperiodicKind::Layer, 61);  // p 4/m m m
  const auto positions = wyckoff_positions(g);
  EXPECT_EQ(positions.front().site_symmetry, "4/mmm");
  EXPECT_EQ(positions.back().multiplicity, 16);
  const auto j = wyckoff_json(positions);
  EXPECT_EQ(j.front()["coordinates"].front(), "0,0,0");
  // p 1 as a frieze group: the general position alone, in the plane z = 0
  const auto p1 = wyckoff_positions(make_subperiodic_group(SubperiodicKind::Frieze, 1));
  ASSERT_EQ(p1.size(), 1u);
  EXPECT_EQ(coordinate_text(p1.front().coordinates.front()), "x,y,0");
  EXPECT_EQ(p1.front().dimension, 2);
}

}  // namespace
}  // namespace sgv
