// find_hall_number: numbers with settings, Hermann-Mauguin symbols in their common spellings, Hall symbols
// and geometric symbols; expected Hall numbers come from spglib (number, choice).
#include <gtest/gtest.h>

#include "sgv/symmetry/space_group.hpp"
#include "spglib_support.hpp"

namespace sgv {
namespace {

using test::spglib_hall;

TEST(Names, GoodInputs) {
  const std::vector<std::pair<std::string, int>> cases = {
      {"227", spglib_hall(227, "2")},
      {"227:1", spglib_hall(227, "1")},
      {"227:2", spglib_hall(227, "2")},
      {" 227 ", spglib_hall(227, "2")},
      {"146", spglib_hall(146, "H")},
      {"146:R", spglib_hall(146, "R")},
      {"146:H", spglib_hall(146, "H")},
      {"R 3:R", spglib_hall(146, "R")},
      {"R3", spglib_hall(146, "H")},
      {"14", spglib_hall(14, "b1")},
      {"14:b1", spglib_hall(14, "b1")},
      {"14:c2", spglib_hall(14, "c2")},
      {"3", spglib_hall(3, "b")},
      {"3:c", spglib_hall(3, "c")},
      {"62:cab", spglib_hall(62, "cab")},
      {"Fd-3m", spglib_hall(227, "2")},
      {"F d -3 m", spglib_hall(227, "2")},
      {"F 41/d -3 2/m", spglib_hall(227, "2")},
      {"F 4_1/d -3 2/m", spglib_hall(227, "2")},
      {"F d 3 m", spglib_hall(227, "2")},
      {"Fd3m", spglib_hall(227, "2")},
      {"Fd-3m:1", spglib_hall(227, "1")},
      {"P21/c", spglib_hall(14, "b1")},
      {"P 21/c", spglib_hall(14, "b1")},
      {"P2_1/c", spglib_hall(14, "b1")},
      {"P 1 21/c 1", spglib_hall(14, "b1")},
      {"P 1 1 21/a", spglib_hall(14, "c1")},
      {"P 1 21/n 1", spglib_hall(14, "b2")},
      {"Pnma", spglib_hall(62, "")},
      {"P b n m", spglib_hall(62, "cab")},
      {"Pm-3m", spglib_hall(221, "")},
      {"Pm3m", spglib_hall(221, "")},
      {"Ia3d", spglib_hall(230, "")},
      {"P63/mmc", spglib_hall(194, "")},
      {"P 6_3/m m c", spglib_hall(194, "")},
      {"P 4/m 2/m 2/m", spglib_hall(123, "")},
      {"R-3m", spglib_hall(166, "H")},
      {"R -3 m:R", spglib_hall(166, "R")},
      {"C2/c", spglib_hall(15, "b1")},
      {"-F 4vw 2vw 3", spglib_hall(227, "2")},
      {"F 4d 2 3 -1d", spglib_hall(227, "1")},
      {"-P 2ybc", spglib_hall(14, "b1")},
      {"P 3*", spglib_hall(146, "R")},
      {"pnma", spglib_hall(62, "")},
      {"fd-3m", spglib_hall(227, "2")},
      {"-P  2ybc", spglib_hall(14, "b1")},
      {"F43 {aT(0,1/4,1/4),b,c} @(0,1/4,0) :2", spglib_hall(227, "2")},
      {"F43{aT(0,1/4,1/4),b,c}@(0,1/4,0):2", spglib_hall(227, "2")},
      {"P42~ a(100)", spglib_hall(115, "")},
      {"P42~ a(110)", spglib_hall(111, "")},
      {"I43", spglib_hall(229, "")},
      {"P4", spglib_hall(75, "")},
      {"geo:P4", spglib_hall(99, "")},  // HM first; geo: forces
  };
  for (const auto& [text, hall] : cases) {
    ASSERT_NE(hall, 0) << text;
    EXPECT_EQ(find_hall_number(text), hall) << "'" << text << "'";
  }
}

TEST(Names, EveryTableNameResolvesToItsSetting) {
  for (const Setting& s : all_settings()) {
    int h = find_hall_number(s.hm);
    // HM symbols shared by several settings (e.g. origin choices) resolve to one of them
    EXPECT_EQ(all_settings()[h - 1].number, s.number) << s.hm;
    EXPECT_EQ(find_hall_number(std::to_string(s.number) + (s.choice.empty() ? "" : ":" + s.choice)),
              s.hall_number);
    EXPECT_EQ(find_hall_number(geometric_symbol(s.hall_number)) > 0, true);
  }
}

TEST(Names, BadInputs) {
  for (std::string bad : {"", "   ", "0", "231", "999", "Xyz", "227:3", "14:b4", "1:1", "F d -3 x", "P 2~~",
                          "geo:P5", "-Q 1", ":", "227:", "P21/q"}) {
    try {
      int h = find_hall_number(bad);
      ADD_FAILURE() << "'" << bad << "' gave " << h;
    } catch (const std::invalid_argument& e) {
      std::string m = e.what();
      EXPECT_NE(m.find("'" + bad + "'"), std::string::npos) << m;
      EXPECT_NE(m.find("expected"), std::string::npos) << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
  }
}

TEST(Cells, BasisConvention) {
  Cell c{4, 5, 6, 80, 100, 110};
  ga::Mat3 b = cell_basis(c);
  EXPECT_DOUBLE_EQ(b[1][0], 0);  // a along x
  EXPECT_DOUBLE_EQ(b[2][0], 0);
  EXPECT_DOUBLE_EQ(b[2][1], 0);  // b in the xy plane
  Cell back = cell_of_basis(b);
  EXPECT_NEAR(back.a, 4, 1e-9);
  EXPECT_NEAR(back.b, 5, 1e-9);
  EXPECT_NEAR(back.c, 6, 1e-9);
  EXPECT_NEAR(back.alpha, 80, 1e-9);
  EXPECT_NEAR(back.beta, 100, 1e-9);
  EXPECT_NEAR(back.gamma, 110, 1e-9);
}

TEST(Cells, BadCells) {
  for (Cell c : {Cell{0, 1, 1, 90, 90, 90}, Cell{1, -2, 1, 90, 90, 90}, Cell{1, 1, 1, 0, 90, 90},
                 Cell{1, 1, 1, 90, 180, 90}, Cell{1, 1, 1, 60, 60, 150}, Cell{1, 1, 1, 120, 120, 120}})
    EXPECT_THROW(cell_basis(c), std::invalid_argument);
  // a cell without the group's symmetry
  EXPECT_THROW(make_space_group(find_hall_number("Pm-3m"), Cell{5, 5, 6, 90, 90, 90}), std::invalid_argument);
  EXPECT_THROW(make_space_group(find_hall_number("P6/mmm"), Cell{5, 5, 6, 90, 90, 90}),
               std::invalid_argument);
  EXPECT_NO_THROW(make_space_group(find_hall_number("P4/mmm"), Cell{3, 3, 7, 90, 90, 90}));
  EXPECT_THROW(default_cell(0), std::invalid_argument);
  EXPECT_THROW(make_space_group(531), std::invalid_argument);
}

// Display defaults: nothing looks more symmetric than it is.
TEST(Cells, DefaultsPerSystem) {
  auto ne = [](double x, double y) { return std::abs(x - y) > 0.05; };
  for (const Setting& s : all_settings()) {
    Cell c = default_cell(s.hall_number);
    CrystalSystem sys = crystal_system_of(s.number);
    int right =
        (std::abs(c.alpha - 90) < 1e-6) + (std::abs(c.beta - 90) < 1e-6) + (std::abs(c.gamma - 90) < 1e-6);
    switch (sys) {
      case CrystalSystem::Triclinic:
        EXPECT_EQ(right, 0);
        EXPECT_TRUE(ne(c.a, c.b) && ne(c.b, c.c));
        break;
      case CrystalSystem::Monoclinic:
        EXPECT_EQ(right, 2) << s.hm;
        EXPECT_TRUE(ne(c.a, c.b) && ne(c.b, c.c) && ne(c.a, c.c));
        break;
      case CrystalSystem::Orthorhombic:
        EXPECT_EQ(right, 3);
        EXPECT_TRUE(ne(c.a, c.b) && ne(c.b, c.c) && ne(c.a, c.c));
        break;
      case CrystalSystem::Tetragonal:
        EXPECT_EQ(right, 3);
        EXPECT_NEAR(c.a, c.b, 1e-9);
        EXPECT_TRUE(ne(c.a, c.c));
        break;
      case CrystalSystem::Trigonal:
      case CrystalSystem::Hexagonal:
        if (s.choice == "R") {  // rhombohedral axes
          EXPECT_NEAR(c.a, c.b, 1e-9);
          EXPECT_NEAR(c.b, c.c, 1e-9);
          EXPECT_NEAR(c.alpha, c.beta, 1e-9);
          EXPECT_TRUE(ne(c.alpha, 90) && ne(c.alpha, 60) && ne(c.alpha, 109.47));
        } else {
          EXPECT_NEAR(c.gamma, 120, 1e-9) << s.hm;
          EXPECT_NEAR(c.a, c.b, 1e-9);
          EXPECT_TRUE(ne(c.a, c.c));
        }
        break;
      case CrystalSystem::Cubic:
        EXPECT_EQ(right, 3);
        EXPECT_NEAR(c.a, c.c, 1e-9);
        break;
    }
  }
  // unique axis c: gamma is the monoclinic angle
  Cell c = default_cell(find_hall_number("3:c"));
  EXPECT_TRUE(ne(c.gamma, 90));
}

}  // namespace
}  // namespace sgv
