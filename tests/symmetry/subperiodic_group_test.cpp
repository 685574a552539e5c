// The 162 subperiodic groups (ITE) against independent tables: Bilbao's general positions as Crystalline.jl
// holds them, PyXtal's general positions, Crystalline.jl's space-group type of each group, and spglib, which
// identifies the space group the operations generate with the lattice completed along the non-periodic
// directions and must find exactly these operations (tests/data/subperiodic/).
#include "sgv/symmetry/subperiodic_group.hpp"

#include <gtest/gtest.h>
#include <spglib.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "sgv/symmetry/elements.hpp"
#include "sgv/symmetry/group_spec.hpp"
#include "spglib_support.hpp"

namespace sgv {
namespace {

const std::string kData = std::string(SGV_TEST_DATA) + "/subperiodic/";

// The one entry of Crystalline.jl's ROD2SPACE_NUMS that its own operations contradict: rod group 22 p m c m
// (-x,y,z; x,-y,z+1/2; x,y,-z+1/2) with a primitive lattice completed is P m c m, a setting of No. 51 (Pmma),
// not 63 (Cmcm) as listed; spglib identifies 51 (docs/subperiodic.md).
int space_group_type(const std::string& kind, int number, int listed) {
  return kind == "rod" && number == 22 ? 51 : listed;
}

struct Kind {
  SubperiodicKind kind;
  const char* name;
};
const Kind kKinds[] = {
    {SubperiodicKind::Layer, "layer"}, {SubperiodicKind::Rod, "rod"}, {SubperiodicKind::Frieze, "frieze"}};

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// An operation of the table, wrapped along the periodic directions; the others must carry no translation.
Op table_op(std::string text, const SubperiodicGroup& g) {
  if (g.kind == SubperiodicKind::Frieze) text += ",z";  // the frieze's x,y embedded with z fixed
  Op o = parse_triplet(text);
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(g.periodic[i] || o.tran[i] == 0) << text << " moves along a non-periodic direction";
    if (g.periodic[i]) o.tran[i] = modulo24(o.tran[i]);
  }
  return o;
}

std::set<Op> ops_of(const SubperiodicGroup& g) {
  std::set<Op> s;
  for (const Operation& o : g.operations) s.insert(o.op);
  return s;
}

std::set<Op> crystalline_ops(const char* kind, int n, const SubperiodicGroup& g) {
  std::istringstream in(slurp(kData + "crystalline/" + kind + "/" + std::to_string(n) + ".csv"));
  std::set<Op> s;
  for (std::string line; std::getline(in, line);) {
    while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();
    if (!line.empty()) s.insert(table_op(line, g));
  }
  return s;
}

// PyXtal's layer.csv / rod.csv: per group N,"[['x,y,z','-x,-y,z'],['1/2,1/2,z'],...]", the general position
// first.
std::map<int, std::vector<std::string>> pyxtal_general_positions(const char* kind) {
  std::istringstream in(slurp(kData + "pyxtal/" + kind + ".csv"));
  std::map<int, std::vector<std::string>> out;
  for (std::string line; std::getline(in, line);) {
    const auto open = line.find("[['");
    if (open == std::string::npos) continue;
    const int n = std::stoi(line.substr(0, line.find(',')));
    const auto close = line.find(']', open);
    std::vector<std::string> ops;  // the quoted triplets of the first list ('x,y,z','-x,-y,z' or ', ')
    for (auto q = line.find('\'', open); q < close;) {
      const auto e = line.find('\'', q + 1);
      ops.push_back(line.substr(q + 1, e - q - 1));
      q = line.find('\'', e + 1);
    }
    out[n] = ops;
  }
  return out;
}

TEST(SubperiodicGroups, OperationsEqualBilbaosGeneralPositionsForAll162) {
  int groups = 0, ops = 0;
  for (const Kind& k : kKinds)
    for (int n = 1; n <= subperiodic_count(k.kind); ++n) {
      const SubperiodicGroup g = make_subperiodic_group(k.kind, n);
      const std::set<Op> mine = ops_of(g);
      EXPECT_EQ(mine.size(), g.operations.size()) << k.name << " " << n << ": duplicated operations";
      EXPECT_EQ(mine, crystalline_ops(k.name, n, g)) << k.name << " group " << n << " " << g.hm;
      // exact along the non-periodic directions: no translation, no mixing with the lattice directions
      for (const Op& o : mine)
        for (int i = 0; i < 3; ++i) {
          if (!g.periodic[i]) {
            EXPECT_EQ(o.tran[i], 0) << k.name << " " << n << " " << o.triplet();
          }
          for (int j = 0; j < 3; ++j)
            if (g.periodic[i] != g.periodic[j]) {
              EXPECT_EQ(o.rot[i][j], 0) << k.name << " " << n;
            }
        }
      ++groups, ops += static_cast<int>(mine.size());
    }
  EXPECT_EQ(groups, 162);
  EXPECT_EQ(ops, 1157);  // the sum of the tables' general positions (centring included)
}

TEST(SubperiodicGroups, OperationsEqualPyXtalsGeneralPositions) {
  for (const Kind& k : kKinds) {
    if (k.kind == SubperiodicKind::Frieze) continue;  // PyXtal has no frieze groups
    const auto table = pyxtal_general_positions(k.name);
    ASSERT_EQ(static_cast<int>(table.size()), subperiodic_count(k.kind)) << k.name;
    for (const auto& [n, triplets] : table) {
      const SubperiodicGroup g = make_subperiodic_group(k.kind, n);
      std::set<Op> theirs;
      for (const std::string& t : triplets) theirs.insert(table_op(t, g));
      EXPECT_EQ(ops_of(g), theirs) << k.name << " group " << n << " " << g.hm;
    }
  }
}

TEST(SubperiodicGroups, SymbolsAndSpaceGroupTypesEqualCrystallineJl) {
  std::istringstream in(slurp(kData + "crystalline/symbols.csv"));
  int rows = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
    ASSERT_EQ(f.size(), 4u) << line;
    const Kind* k = nullptr;
    for (const Kind& c : kKinds)
      if (f[0] == c.name) k = &c;
    ASSERT_NE(k, nullptr) << line;
    const SubperiodicGroup g = make_subperiodic_group(k->kind, std::stoi(f[1]));
    EXPECT_EQ(g.space_group_number, space_group_type(f[0], std::stoi(f[1]), std::stoi(f[3]))) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 162);
}

// spglib, from a structure of two generic orbits in a cell whose non-periodic lengths are 20 angstrom: the
// space group of the operations with the lattice completed is of Crystalline.jl's type, spglib finds exactly
// these operations, and they lie in spglib's own table of that type after its transformation (P, p).
TEST(SubperiodicGroups, EachIsASpaceGroupRestrictedToItsLatticeAsSpglibFindsIt) {
  std::map<std::pair<std::string, int>, int> expected;
  {
    std::istringstream in(slurp(kData + "crystalline/symbols.csv"));
    for (std::string line; std::getline(in, line);) {
      if (line.empty() || line[0] == '#') continue;
      std::vector<std::string> f;
      std::stringstream ls(line);
      for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
      expected[{f[0], std::stoi(f[1])}] = space_group_type(f[0], std::stoi(f[1]), std::stoi(f[3]));
    }
  }
  for (const Kind& k : kKinds)
    for (int n = 1; n <= subperiodic_count(k.kind); ++n) {
      const SubperiodicGroup g = make_subperiodic_group(k.kind, n);
      Cell c = g.cell;
      if (k.kind == SubperiodicKind::Layer) c.c = 20;
      if (k.kind == SubperiodicKind::Rod) c.a = c.b = 20;
      if (k.kind == SubperiodicKind::Frieze) c.b = 20, c.c = 3;
      const ga::Mat3 b = cell_basis(c);
      double lattice[3][3];
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) lattice[i][j] = b[i][j];
      // two generic points near the layer (rod axis, frieze line), of two kinds of atom
      std::array<double, 3> p[2] = {{0.1234, 0.2109, 0.0371}, {0.3312, 0.0871, 0.0913}};
      if (k.kind == SubperiodicKind::Rod) p[0] = {0.0371, 0.0213, 0.3456}, p[1] = {0.0127, 0.0419, 0.7123};
      if (k.kind == SubperiodicKind::Frieze) p[0] = {0.1234, 0.0371, 0.2}, p[1] = {0.3312, 0.0213, 0.5};
      std::vector<std::array<double, 3>> pos;
      std::vector<int> types;
      for (int a = 0; a < 2; ++a) {
        std::set<std::array<long, 3>> seen;
        for (const Operation& o : g.operations) {
          std::array<double, 3> x{};
          std::array<long, 3> key{};
          for (int i = 0; i < 3; ++i) {
            x[i] = o.op.tran[i] / double(kDen);
            for (int j = 0; j < 3; ++j) x[i] += o.op.rot[i][j] * p[a][j];
            x[i] -= std::floor(x[i]);
            key[i] = std::lround(x[i] * 1e6) % 1000000;
          }
          if (seen.insert(key).second) pos.push_back(x), types.push_back(a + 1);
        }
      }
      SpglibDataset* d = spg_get_dataset(lattice, reinterpret_cast<double(*)[3]>(pos.data()), types.data(),
                                         static_cast<int>(pos.size()), 1e-5);
      ASSERT_NE(d, nullptr) << k.name << " " << n;
      EXPECT_EQ(d->spacegroup_number, expected.at({k.name, n})) << k.name << " group " << n << " " << g.hm;
      std::set<Op> found;
      for (int i = 0; i < d->n_operations; ++i) {
        Op o;
        for (int a = 0; a < 3; ++a) {
          for (int bb = 0; bb < 3; ++bb) o.rot[a][bb] = d->rotations[i][a][bb];
          o.tran[a] = modulo24(static_cast<int>(std::lround(d->translations[i][a] * kDen)));
        }
        found.insert(o);
      }
      EXPECT_EQ(found, ops_of(g)) << k.name << " group " << n << " " << g.hm;
      // into spglib's table of the type: W_s = P W P^-1, w_s = P w + p - W_s p (mod 1)
      const std::set<Op> table = test::spglib_ops(d->hall_number);
      ga::Mat3 P{}, Pi{};
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) P[i][j] = d->transformation_matrix[i][j];
      Pi = ga::inverse(P);
      for (const Op& o : ops_of(g)) {
        Op s;
        for (int i = 0; i < 3; ++i) {
          double w = d->origin_shift[i];
          for (int j = 0; j < 3; ++j) {
            double r = 0;
            for (int m = 0; m < 3; ++m)
              for (int q = 0; q < 3; ++q) r += P[i][m] * o.rot[m][q] * Pi[q][j];
            s.rot[i][j] = static_cast<int>(std::lround(r));
            w += P[i][j] * o.tran[j] / double(kDen);
          }
          s.tran[i] = 0;
          for (int j = 0; j < 3; ++j) w -= s.rot[i][j] * d->origin_shift[j];
          s.tran[i] = modulo24(static_cast<int>(std::lround(w * kDen)));
        }
        EXPECT_TRUE(table.count(s)) << k.name << " group " << n << ": " << o.triplet() << " -> "
                                    << s.triplet() << " not in Hall " << d->hall_number;
      }
      spg_free_dataset(d);
    }
}

TEST(SubperiodicGroups, FoundByNumberAndIteSymbol) {
  EXPECT_EQ(find_subperiodic_group(SubperiodicKind::Layer, "p 4/m m m"), 61);
  EXPECT_EQ(find_subperiodic_group(SubperiodicKind::Layer, "p6/mmm"), 80);
  EXPECT_EQ(find_subperiodic_group(SubperiodicKind::Layer, "p-6m2"), 78);
  EXPECT_EQ(find_subperiodic_group(SubperiodicKind::Rod, "p 6_3 m c"), 70);
  EXPECT_EQ(find_subperiodic_group(SubperiodicKind::Rod, "p41"), 24);
  EXPECT_EQ(find_subperiodic_group(SubperiodicKind::Frieze, "p 1 m 1"), 3);
  EXPECT_EQ(find_subperiodic_group(SubperiodicKind::Frieze, "7"), 7);
  EXPECT_THROW(find_subperiodic_group(SubperiodicKind::Layer, "81"), std::invalid_argument);
  EXPECT_THROW(find_subperiodic_group(SubperiodicKind::Frieze, "p4"), std::invalid_argument);
  const GroupSpec s = parse_group_spec("p 4/m m m", GroupKind::Layer);
  EXPECT_EQ(s.number, 61);
  EXPECT_EQ(to_string(s.kind), "layer group");
  EXPECT_EQ(make_group(s).operations.size(), 16u);
}

TEST(SubperiodicGroups, GeometricSymbolsAreDistinctWithinAKind) {
  for (const Kind& k : kKinds) {
    std::map<std::string, int> seen;
    for (int n = 1; n <= subperiodic_count(k.kind); ++n) {
      const SubperiodicGroup g = make_subperiodic_group(k.kind, n);
      const auto [it, fresh] = seen.emplace(g.geometric_symbol, n);
      EXPECT_TRUE(fresh) << k.name << " " << n << " and " << it->second << ": " << g.geometric_symbol;
    }
  }
}

TEST(SubperiodicGroups, VersorsReproduceTheirOperations) {
  for (const Kind& k : kKinds)
    for (int n = 1; n <= subperiodic_count(k.kind); ++n) {
      const SubperiodicGroup g = make_subperiodic_group(k.kind, n);
      const ga::Mat3 binv = ga::inverse(g.basis);
      for (const Operation& o : g.operations) {
        ga::Mat3 w;
        ga::Vec3 t;
        ga::affine_parts(o.versor, w, t);
        const ga::Vec3 tf = ga::mul(binv, t);
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(tf[i] * kDen, o.op.tran[i], 1e-6) << k.name << " " << n;
      }
    }
}

// No element is repeated along a non-periodic direction: p-1 as a layer group has its 4 inversion centres of
// one cell in the plane z = 0 only (as a space group 8, at z = 0 and 1/2).
TEST(SubperiodicGroups, ElementsOnlyAlongTheLattice) {
  const SubperiodicGroup g = make_subperiodic_group(SubperiodicKind::Layer, 2);
  std::vector<Op> ops;
  for (const Operation& o : g.operations) ops.push_back(o.op);
  Box box;
  box.lo = {0, 0, -1};
  box.periodic = g.periodic;
  std::set<RVec3> centres;
  for (const SymmetryElement& e : enumerate_elements(ops, box)) {
    ASSERT_EQ(e.kind, ElementKind::Inversion);
    EXPECT_TRUE(e.location.point[2].is_zero()) << e.label;
    centres.insert(e.location.point);
  }
  EXPECT_EQ(centres.size(), 9u);  // x, y in {0, 1/2, 1}: the closed cell
}

}  // namespace
}  // namespace sgv
