// Magnetic space groups (sgv/symmetry/magnetic_group.hpp) against spglib's magnetic database
// (spg_get_magnetic_symmetry_from_database, spg_get_magnetic_spacegroup_type, libsymspg 2.0) for all 1651
// types, and their symbols against the ISO-MAG table (tests/data/magnetic/) and spglib's space-group symbols.
#include "sgv/symmetry/magnetic_group.hpp"

#include <gtest/gtest.h>
#include <spglib.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "sgv/ga/euclidean.hpp"
#include "sgv/symmetry/group_spec.hpp"
#include "sgv/symmetry/magnetic_json.hpp"
#include "spglib_support.hpp"

namespace {

using namespace sgv;
using Signed = std::pair<Op, int>;

std::set<Signed> spglib_magnetic_ops(int uni, int* count) {
  static int rot[384][3][3];
  static double tr[384][3];
  static int trev[384];
  *count = spg_get_magnetic_symmetry_from_database(rot, tr, trev, uni, 0);
  std::set<Signed> s;
  for (int i = 0; i < *count; ++i) {
    Op o;
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) o.rot[a][b] = rot[i][a][b];
      o.tran[a] = static_cast<int>(std::lround(tr[i][a] * kDen));
    }
    s.insert({o.wrapped(), trev[i] ? -1 : 1});
  }
  return s;
}

std::vector<std::vector<std::string>> isomag_rows() {
  std::ifstream in(std::string(SGV_TEST_DATA) + "/magnetic/isomag_symbols.tsv");
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream f(line);
    std::vector<std::string> r;
    for (std::string w; std::getline(f, w, '\t');) r.push_back(w);
    rows.push_back(r);
  }
  return rows;
}

std::string without(std::string s, const std::string& chars) {
  std::string r;
  for (char c : s)
    if (chars.find(c) == std::string::npos) r += c;
  return r;
}

// The exact op a versor is, in the fractional basis (W = B^-1 R B, w = B^-1 t), or nothing if it is not
// within 1e-9 of an integer matrix with a translation in 1/24.
bool versor_is(const ga::EuclideanVersor& v, const ga::Mat3& basis, const Op& op) {
  ga::Mat3 r;
  ga::Vec3 t;
  ga::affine_parts(v, r, t);
  const ga::Mat3 bi = ga::inverse(basis);
  const ga::Mat3 w = ga::mul(bi, ga::mul(r, basis));
  const ga::Vec3 f = ga::mul(bi, t);
  for (int i = 0; i < 3; ++i) {
    if (std::abs(f[i] * kDen - op.tran[i]) > 1e-9) return false;
    for (int j = 0; j < 3; ++j)
      if (std::abs(w[i][j] - op.rot[i][j]) > 1e-9) return false;
  }
  return v.is_motor() == (op.det() > 0);
}

TEST(MagneticGroups, All1651EqualSpglibsDatabase) {
  std::size_t total = 0, spglib_total = 0;
  for (int u = 1; u <= 1651; ++u) {
    const MagneticSpaceGroup g = make_magnetic_space_group(u);
    int n = 0;
    const std::set<Signed> want = spglib_magnetic_ops(u, &n);
    std::set<Signed> have;
    for (const MagneticOperation& o : g.operations) have.insert({o.operation.op, o.time_reversal});
    EXPECT_EQ(have.size(), g.operations.size()) << "UNI " << u << ": duplicated operations";
    EXPECT_EQ(g.operations.size(), std::size_t(n)) << "UNI " << u;
    EXPECT_TRUE(have == want) << "UNI " << u << " " << g.info.bns_symbol;
    total += g.operations.size();
    spglib_total += std::size_t(n);

    const SpglibMagneticSpacegroupType t = spg_get_magnetic_spacegroup_type(u);
    EXPECT_EQ(g.info.uni_number, t.uni_number);
    EXPECT_EQ(g.info.litvin_number, t.litvin_number);
    EXPECT_EQ(g.info.bns_number, t.bns_number);
    EXPECT_EQ(g.info.og_number, t.og_number);
    EXPECT_EQ(g.info.number, t.number);
    EXPECT_EQ(g.info.type, t.type);
  }
  EXPECT_EQ(total, spglib_total);
}

// Every operation is its versor (rounded nowhere but in the generators), and the type follows from the
// operations: I none primed, II 1' in the group, IV a primed translation (1|t)', III the others.
TEST(MagneticGroups, VersorsCarryTheOperationsAndTheTypeFollowsFromThem) {
  for (int u = 1; u <= 1651; ++u) {
    const MagneticSpaceGroup g = make_magnetic_space_group(u);
    bool primed = false, grey = false, anti = false;
    for (const MagneticOperation& o : g.operations) {
      ASSERT_TRUE(versor_is(o.operation.versor, g.basis, o.operation.op))
          << "UNI " << u << " " << o.operation.op.triplet();
      if (o.time_reversal > 0) continue;
      primed = true;
      if (o.operation.op.rot == Op{}.rot) (o.operation.op == Op{} ? grey : anti) = true;
    }
    const int type = !primed ? 1 : grey ? 2 : anti ? 4 : 3;
    EXPECT_EQ(type, g.info.type) << "UNI " << u;
    EXPECT_EQ(g.grey(), type == 2);
    for (const MagneticGenerator& gen : g.generators) EXPECT_TRUE(versor_is(gen.versor, g.basis, gen.op));
    // the cell keeps every W: W^T G W = G
    const ga::Mat3 gm = ga::mul(ga::transpose(g.basis), g.basis);
    for (const MagneticOperation& o : g.operations) {
      ga::Mat3 w{};
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) w[i][j] = o.operation.op.rot[i][j];
      const ga::Mat3 k = ga::mul(ga::transpose(w), ga::mul(gm, w));
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) ASSERT_NEAR(k[i][j], gm[i][j], 1e-9) << "UNI " << u;
    }
  }
}

// ISO-MAG (2010) writes the five symbols with an e-glide as before ITA 2002 (ITA 2016 1.5.4, Table 4.3.2.1).
std::string older_e_symbol(const std::string& hm) {
  for (auto [now, before] : {std::pair<const char*, const char*>{"Aem2", "Abm2"},
                             {"Aea2", "Aba2"},
                             {"Cmce", "Cmca"},
                             {"Cmme", "Cmma"},
                             {"Ccce", "Ccca"}})
    if (hm == now) return before;
  return hm;
}

// The committed symbols are ISO-MAG's (whose numbers equal spglib's), and they agree with spglib's own
// space-group symbols: a type-I symbol is the HM symbol of its type, a type-II symbol that symbol with 1', a
// type-III symbol it with primes, a type-IV symbol that of the BNS number's type with a lattice subscript.
TEST(MagneticGroups, SymbolsAgreeWithIsoMagAndSpglib) {
  const auto rows = isomag_rows();
  ASSERT_EQ(rows.size(), 1651u);
  int type4_checked = 0;
  for (int u = 1; u <= 1651; ++u) {
    const MagneticSpaceGroupType& t = all_magnetic_types()[u - 1];
    const std::vector<std::string>& r = rows[u - 1];
    ASSERT_EQ(r.size(), 6u);
    EXPECT_EQ(r[1], t.bns_number);
    EXPECT_EQ(r[2], t.bns_symbol);
    EXPECT_EQ(r[3], t.og_number);
    EXPECT_EQ(r[4], t.og_symbol);
    EXPECT_EQ(r[5], t.uni_symbol);
    const std::string hm = older_e_symbol(
        without(spg_get_spacegroup_type(standard_hall_number(t.number)).international_short, " "));
    switch (t.type) {
      case 1:
        EXPECT_EQ(t.bns_symbol, hm) << "UNI " << u;
        break;
      case 2:
        EXPECT_EQ(t.bns_symbol, hm + "1'") << "UNI " << u;
        break;
      case 3:
        EXPECT_EQ(without(t.bns_symbol, "'"), hm) << "UNI " << u;
        break;
      default:
        ASSERT_GE(t.bns_symbol.size(), 3u);
        EXPECT_EQ(t.bns_symbol[1], '_') << "UNI " << u;
        EXPECT_EQ(t.bns_symbol.substr(0, 1) + t.bns_symbol.substr(3), hm) << "UNI " << u;
        ++type4_checked;
    }
  }
  EXPECT_EQ(type4_checked, 517);
}

TEST(MagneticGroups, FoundByUniBnsOgAndSymbol) {
  for (const MagneticSpaceGroupType& t : all_magnetic_types()) {
    EXPECT_EQ(find_magnetic_group(std::to_string(t.uni_number)), t.uni_number);
    EXPECT_EQ(find_magnetic_group(t.bns_number), t.uni_number);
    EXPECT_EQ(find_magnetic_group(t.og_number), t.uni_number);
    EXPECT_EQ(find_magnetic_group(t.bns_symbol), t.uni_number);
  }
  EXPECT_EQ(find_magnetic_group(" 62.448 "), find_magnetic_group("Pn'ma'"));
  for (const char* bad : {"0", "1652", "-3", "99.999", "62.8.0", "1.2.3.4", "62..4", "", "Pxyz'", "123456"}) {
    try {
      find_magnetic_group(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(std::string("'") + bad + "'"), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos);
    }
  }
  EXPECT_THROW(make_magnetic_space_group(0), std::invalid_argument);
  EXPECT_THROW(make_magnetic_space_group(1652), std::invalid_argument);
  const GroupSpec s = parse_group_spec("62.450", GroupKind::Magnetic);
  EXPECT_EQ(s.kind, GroupKind::Magnetic);
  EXPECT_EQ(s.number, 548);
  EXPECT_EQ(s.symbol, "P_anma");
  EXPECT_EQ(to_string(GroupKind::Magnetic), "magnetic space group");
  // the family group: every operation once without its sign, spglib's Pnma operations in the doubled cell
  const SpaceGroup f = make_group(s);
  EXPECT_EQ(f.operations.size(), 16u);
  EXPECT_EQ(f.setting.number, 62);
  EXPECT_EQ(f.point_group_hm, "mmm");
}

TEST(MagneticGroups, PrimedSymbols) {
  EXPECT_EQ(primed_ita("2 (0,1/2,0) 0,y,0", -1), "2' (0,1/2,0) 0,y,0");
  EXPECT_EQ(primed_ita("-1  0,0,0", -1), "-1'  0,0,0");
  EXPECT_EQ(primed_ita("1", -1), "1'");
  EXPECT_EQ(primed_ita("m  x,1/4,z", 1), "m  x,1/4,z");
  EXPECT_EQ(primed_seitz("{m010|0 1/2 0}", -1), "{m010|0 1/2 0}'");
  EXPECT_EQ(primed_seitz("{1|0 0 0}", 1), "{1|0 0 0}");
}

// The JSON: documented fields; each operation's sign as spglib has it; each element's operations carry the
// signs of the group's operations; a grey group's elements unprimed.
TEST(MagneticGroups, Json) {
  for (int u : {1, 2, 3, 546, 548, 1651}) {
    const MagneticSpaceGroup g = make_magnetic_space_group(u);
    const nlohmann::json j = magnetic_group_json(g);
    EXPECT_EQ(j.at("uni_number"), u);
    for (const char* k : {"bns_number", "bns_symbol", "og_number", "og_symbol", "number", "type",
                          "operations", "elements", "generators", "grey"})
      EXPECT_TRUE(j.contains(k)) << k;
    int n = 0;
    const std::set<Signed> want = spglib_magnetic_ops(u, &n);
    ASSERT_EQ(j.at("operations").size(), std::size_t(n));
    std::set<Signed> have;
    for (const auto& o : j.at("operations")) {
      const int tr = o.at("time_reversal");
      have.insert({parse_triplet(o.at("xyz").get<std::string>()).wrapped(), tr});
      const std::string ita = o.at("ita"), seitz = o.at("seitz"), xyzt = o.at("xyzt");
      EXPECT_EQ(seitz.back() == '\'', tr < 0) << seitz;
      EXPECT_EQ(ita.find('\'') != std::string::npos, tr < 0) << ita;
      EXPECT_EQ(xyzt.substr(xyzt.rfind(',') + 1), tr < 0 ? "-1" : "+1");
    }
    EXPECT_TRUE(have == want) << u;
    std::set<Op> primed_ops, unprimed_ops;
    for (const Signed& s : want) (s.second < 0 ? primed_ops : unprimed_ops).insert(s.first);
    for (const auto& e : j.at("elements")) {
      ASSERT_EQ(e.at("time_reversal").size(), e.at("xyz").size());
      for (std::size_t i = 0; i < e.at("xyz").size(); ++i) {
        const Op op = parse_triplet(e.at("xyz")[i].get<std::string>()).wrapped();
        const int tr = e.at("time_reversal")[i];
        EXPECT_TRUE((tr > 0 ? unprimed_ops : primed_ops).count(op)) << u << " " << op.triplet();
        if (g.grey()) {
          EXPECT_EQ(tr, 1);
        }
      }
    }
  }
  const nlohmann::json p = magnetic_group_json(make_magnetic_space_group(546));
  EXPECT_EQ(p.at("bns_symbol"), "Pn'ma'");
  EXPECT_EQ(p.at("bns_number"), "62.448");
  EXPECT_EQ(p.at("og_number"), "62.8.509");
  EXPECT_EQ(p.at("type"), 3);
  EXPECT_EQ(p.at("number"), 62);
}

}  // namespace
