// Magnetic space groups from versors with time-reversal signs (include/sgv/symmetry/magnetic_group.hpp): the
// committed table (tools/derive_magnetic_table.cpp), name lookup, the BNS cell, and the signed closure.
#include "sgv/symmetry/magnetic_group.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <utility>

#include "sgv/ga/euclidean.hpp"
#include "sgv/symmetry/point_group.hpp"
#include "tables.hpp"

namespace sgv {

namespace {

struct MagneticRow {
  int uni, litvin;
  const char *bns_number, *og_number;
  int number, type;
  const char *bns_symbol, *og_symbol, *uni_symbol;
  const char* generators;  // "x+1/2,-y+1/2,z';-x,-y,z+1/2'"
};

const MagneticRow kMagnetic[] = {
#include "magnetic_table.inc"
};
static_assert(std::size(kMagnetic) == 1651);

const MagneticRow& row_of(int uni) {
  if (uni < 1 || uni > 1651)
    throw std::invalid_argument("magnetic space group " + std::to_string(uni) +
                                " is not in 1-1651 (spglib's UNI numbers)");
  return kMagnetic[uni - 1];
}

std::string squash(std::string_view s) {
  std::string r;
  for (char c : s)
    if (!std::isspace(static_cast<unsigned char>(c))) r += c;
  return r;
}

struct NameMaps {
  std::map<std::string, int> bns, og, symbol;
};
const NameMaps& name_maps() {
  static const NameMaps m = [] {
    NameMaps n;
    for (const MagneticRow& r : kMagnetic) {
      n.bns.emplace(r.bns_number, r.uni);
      n.og.emplace(r.og_number, r.uni);
      n.symbol.emplace(r.bns_symbol, r.uni);
    }
    return n;
  }();
  return m;
}

// The parts of a dotted number ("62.448" -> 2), 0 if the text is not digits and dots.
int dotted_parts(const std::string& s) {
  if (s.empty() || s.front() == '.' || s.back() == '.') return 0;
  int parts = 1;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '.') {
      if (s[i - 1] == '.') return 0;
      ++parts;
    } else if (!std::isdigit(static_cast<unsigned char>(s[i]))) {
      return 0;
    }
  }
  return parts;
}

// A metric of the BNS lattice that every W keeps: the display cell of the crystal system averaged over the
// point group, G = 1/|P| sum W^T G0 W (unchanged where G0 is already invariant).
Cell bns_cell(CrystalSystem system, const std::set<IMat3>& rotations) {
  const ga::Mat3 b0 = cell_basis(reference_cell(system));
  const ga::Mat3 g0 = ga::mul(ga::transpose(b0), b0);
  ga::Mat3 g{};
  for (const IMat3& w : rotations) {
    const ga::Mat3 wd = detail::to_mat3(w);
    const ga::Mat3 t = ga::mul(ga::transpose(wd), ga::mul(g0, wd));
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) g[i][j] += t[i][j] / double(rotations.size());
  }
  Cell c;
  c.a = std::sqrt(g[0][0]), c.b = std::sqrt(g[1][1]), c.c = std::sqrt(g[2][2]);
  const double deg = 180 / M_PI;
  c.alpha = std::acos(g[1][2] / (c.b * c.c)) * deg;
  c.beta = std::acos(g[0][2] / (c.a * c.c)) * deg;
  c.gamma = std::acos(g[0][1] / (c.a * c.b)) * deg;
  return c;
}

std::string prime(int time_reversal) {
  return time_reversal < 0 ? "'" : "";
}

}  // namespace

const std::vector<MagneticSpaceGroupType>& all_magnetic_types() {
  static const std::vector<MagneticSpaceGroupType> types = [] {
    std::vector<MagneticSpaceGroupType> v;
    for (const MagneticRow& r : kMagnetic)
      v.push_back({r.uni, r.litvin, r.bns_number, r.og_number, r.bns_symbol, r.og_symbol, r.uni_symbol,
                   r.number, r.type});
    return v;
  }();
  return types;
}

int find_magnetic_group(std::string_view text) {
  const std::string t = squash(text);
  auto unknown = [&](const std::string& why) {
    return std::invalid_argument("unknown magnetic space group '" + std::string(text) + "'" + why +
                                 ": expected a UNI number 1-1651, a BNS number (62.448), an OG number "
                                 "(62.8.509) or a BNS symbol (Pn'ma', P_anma; see 'sgv list --magnetic')");
  };
  const NameMaps& m = name_maps();
  switch (dotted_parts(t)) {
    case 1: {
      const long n = t.size() > 5 ? 0 : std::stol(t);
      if (n < 1 || n > 1651) throw unknown(" (UNI numbers run from 1 to 1651)");
      return static_cast<int>(n);
    }
    case 2:
      if (auto it = m.bns.find(t); it != m.bns.end()) return it->second;
      throw unknown(" (no such BNS number)");
    case 3:
      if (auto it = m.og.find(t); it != m.og.end()) return it->second;
      throw unknown(" (no such OG number)");
    default:
      break;
  }
  if (auto it = m.symbol.find(t); it != m.symbol.end()) return it->second;
  throw unknown(t.empty() ? " (empty)" : "");
}

ga::EuclideanVersor versor_of_op(const Op& op, const ga::Mat3& basis) {
  // R = B W B^-1; reflect the columns back one by one: H_k ... H_1 R = I, so R = H_1 ... H_k (H_k first)
  const ga::Mat3 r = ga::mul(basis, ga::mul(detail::to_mat3(op.rot), ga::inverse(basis)));
  ga::Mat3 a = r;
  ga::Vec3 normals[3];
  int k = 0;
  for (int col = 0; col < 3; ++col) {
    ga::Vec3 d{a[0][col], a[1][col], a[2][col]};
    d[col] -= 1;
    const double len = std::sqrt(ga::dot(d, d));
    if (len < 1e-9) continue;
    const ga::Vec3 n{d[0] / len, d[1] / len, d[2] / len};
    for (int j = 0; j < 3; ++j) {  // a = (I - 2 n n^T) a
      const double p = n[0] * a[0][j] + n[1] * a[1][j] + n[2] * a[2][j];
      for (int i = 0; i < 3; ++i) a[i][j] -= 2 * n[i] * p;
    }
    normals[k++] = n;
  }
  ga::EuclideanVersor v;  // the identity
  for (int i = k - 1; i >= 0; --i) v = ga::reflected(v, normals[i], 0);
  const ga::Vec3 t = ga::mul(
      basis, ga::Vec3{double(op.tran[0]) / kDen, double(op.tran[1]) / kDen, double(op.tran[2]) / kDen});
  ga::translate(v, t, v);
  return v;
}

std::vector<MagneticOperation> close_magnetic_versors(const std::vector<MagneticGenerator>& generators,
                                                      const ga::Mat3& basis, std::size_t max_order) {
  const ga::Mat3 binv = ga::inverse(basis);
  std::vector<MagneticOperation> group{{{Op{}, ga::EuclideanVersor{}}, 1}};
  std::set<std::pair<Op, int>> seen{{Op{}, 1}};
  std::vector<MagneticOperation> gens;
  for (const MagneticGenerator& g : generators)  // each generator's op rounded from its versor
    gens.push_back(
        {{detail::op_of_versor(g.versor, basis, binv), ga::normalized(g.versor)}, g.time_reversal});
  for (std::size_t i = 0; i < group.size(); ++i) {
    for (const MagneticOperation& g : gens) {
      MagneticOperation p{g.operation * group[i].operation, g.time_reversal * group[i].time_reversal};
      const Op w = p.operation.op.wrapped();
      ga::Vec3 shift{};
      for (int c = 0; c < 3; ++c) shift[c] = double(w.tran[c] - p.operation.op.tran[c]) / kDen;
      p.operation.op = w;
      ga::translate(p.operation.versor, ga::mul(basis, shift), p.operation.versor);
      p.operation.versor = ga::normalized(p.operation.versor);
      if (!seen.insert({w, p.time_reversal}).second) continue;
      if (group.size() == max_order)
        throw std::runtime_error("magnetic closure exceeds " + std::to_string(max_order) + " operations");
      group.push_back(p);
    }
  }
  std::stable_partition(group.begin(), group.end(),
                        [](const MagneticOperation& o) { return o.time_reversal > 0; });
  return group;
}

MagneticSpaceGroup make_magnetic_space_group(int uni_number) {
  const MagneticRow& r = row_of(uni_number);
  MagneticSpaceGroup g;
  g.info = all_magnetic_types()[uni_number - 1];
  g.crystal_system = crystal_system_of(r.number);
  std::vector<std::pair<Op, int>> gens;
  std::set<IMat3> rotations{Op{}.rot};
  for (std::string_view rest = r.generators; !rest.empty();) {
    const std::size_t semi = rest.find(';');
    std::string_view item = rest.substr(0, semi);
    rest = semi == std::string_view::npos ? std::string_view{} : rest.substr(semi + 1);
    const bool primed = !item.empty() && item.back() == '\'';
    if (primed) item.remove_suffix(1);
    gens.emplace_back(parse_triplet(item), primed ? -1 : 1);
    rotations.insert(gens.back().first.rot);
  }
  // the point group's rotations (the generators' closure) fix the metric
  for (bool grew = true; grew;) {
    grew = false;
    for (const IMat3& a : std::set<IMat3>(rotations))
      for (const auto& [op, s] : gens) grew |= rotations.insert((op * Op{a, {0, 0, 0}}).rot).second;
  }
  g.cell = bns_cell(g.crystal_system, rotations);
  g.basis = cell_basis(g.cell);
  for (const auto& [op, s] : gens) {
    MagneticGenerator mg;
    mg.name = op.triplet() + prime(s);
    mg.versor = versor_of_op(op, g.basis);
    mg.op = detail::op_of_versor(mg.versor, g.basis, ga::inverse(g.basis));
    mg.time_reversal = s;
    g.generators.push_back(std::move(mg));
  }
  g.operations = close_magnetic_versors(g.generators, g.basis);
  for (const MagneticOperation& o : g.operations)
    if (o.time_reversal > 0 && o.operation.op.rot == Op{}.rot) g.centring.push_back(o.operation.op);
  return g;
}

SpaceGroup magnetic_as_space_group(const MagneticSpaceGroup& g) {
  SpaceGroup s;
  s.setting.number = g.info.number;
  s.setting.hm = g.info.bns_symbol;
  s.setting.hm_full = g.info.bns_symbol;
  s.geometric_symbol = "";
  s.crystal_system = g.crystal_system;
  s.lattice = g.info.bns_symbol[0];
  s.point_group_geometric = detail::type_row(g.info.number).pg_geometric;
  s.point_group_hm = point_group_hm_of_geometric(s.point_group_geometric);
  s.cell = g.cell;
  s.basis = g.basis;
  for (const MagneticGenerator& mg : g.generators) s.generators.push_back({mg.name, mg.op, mg.versor});
  std::set<Op> seen;
  for (const MagneticOperation& o : g.operations) {
    if (!seen.insert(o.operation.op).second) continue;
    s.operations.push_back(o.operation);
    if (o.operation.op.rot == Op{}.rot) s.centring.push_back(o.operation.op);
  }
  return s;
}

std::string primed_seitz(const std::string& seitz, int time_reversal) {
  return seitz + prime(time_reversal);
}

std::string primed_ita(const std::string& ita, int time_reversal) {
  if (time_reversal > 0) return ita;
  const std::size_t blank = ita.find(' ');
  return blank == std::string::npos ? ita + "'" : ita.substr(0, blank) + "'" + ita.substr(blank);
}

}  // namespace sgv
