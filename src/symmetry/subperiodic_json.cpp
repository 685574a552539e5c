// JSON and text for the subperiodic groups (include/sgv/symmetry/subperiodic_json.hpp).
#include "sgv/symmetry/subperiodic_json.hpp"

#include <cstdio>
#include <map>
#include <set>

#include "sgv/ga/euclidean.hpp"
#include "sgv/symmetry/element.hpp"
#include "sgv/symmetry/symmetry_json.hpp"
#include "sgv/symmetry/wyckoff.hpp"

namespace sgv {

using nlohmann::json;

Box subperiodic_box(const SubperiodicGroup& g) {
  Box b;
  b.periodic = g.periodic;
  for (int i = 0; i < 3; ++i)
    if (!g.periodic[i] && !(g.kind == SubperiodicKind::Frieze && i == 2)) b.lo[i] = -1;
  return b;
}

namespace {
std::vector<Op> ops_of(const SubperiodicGroup& g) {
  std::vector<Op> ops;
  for (const Operation& o : g.operations) ops.push_back(o.op);
  return ops;
}
int point_group_order(const SubperiodicGroup& g) {
  std::set<IMat3> r;
  for (const Operation& o : g.operations) r.insert(o.op.rot);
  return static_cast<int>(r.size());
}
}  // namespace

nlohmann::json subperiodic_group_json(const SubperiodicGroup& g) {
  json j;
  j["number"] = g.number;
  j["hm"] = g.hm;
  j["kind"] = std::string(to_string(g.kind));
  j["geometric_symbol"] = g.geometric_symbol;
  j["periodic"] = {g.periodic[0], g.periodic[1], g.periodic[2]};
  j["space_group_number"] = g.space_group_number;
  j["lattice"] = std::string(1, g.hm[0]);
  j["cell"] = {g.cell.a, g.cell.b, g.cell.c, g.cell.alpha, g.cell.beta, g.cell.gamma};
  j["point_group"] = {{"hm", g.point_group_hm},
                      {"geometric_symbol", g.point_group_geometric},
                      {"order", point_group_order(g)}};
  json gens = json::array();
  for (const Generator& gen : g.generators)
    gens.push_back({{"versor", gen.name},
                    {"xyz", gen.op.triplet()},
                    {"multivector", ga::to_string(ga::to_versor(gen.versor).mv)}});
  j["generators"] = gens;
  json ops = json::array();
  for (const Operation& o : g.operations) ops.push_back(operation_json(analyze_op(o.op, g.centring)));
  j["operations"] = ops;
  json els = json::array();
  for (const SymmetryElement& e : enumerate_elements(ops_of(g), subperiodic_box(g)))
    els.push_back(element_json(e));
  j["elements"] = els;
  j["wyckoff"] = wyckoff_json(wyckoff_positions(g));
  return j;
}

std::string subperiodic_group_text(const SubperiodicGroup& g) {
  std::string s = std::string(to_string(g.kind)) + " " + std::to_string(g.number) + " " + g.hm + "\n";
  s += "geometric symbol: " + g.geometric_symbol + "\n";
  s += "point group:      " + g.point_group_hm + " (geometric " + g.point_group_geometric + "), order " +
       std::to_string(point_group_order(g)) + "\n";
  s += "space group:      No. " + std::to_string(g.space_group_number) +
       " (its operations with the lattice completed)\n";
  s += "generators:\n";
  for (const Generator& gen : g.generators) s += "  " + gen.name + "    " + gen.op.triplet() + "\n";
  s += "general position (" + std::to_string(g.operations.size()) + " operations):\n";
  int n = 0;
  for (const Operation& o : g.operations) {
    std::string line = "  (" + std::to_string(++n) + ") " + o.op.triplet();
    if (line.size() < 34) line.resize(34, ' ');
    s += line + " " + analyze_op(o.op, g.centring).ita + "\n";
  }
  const auto els = enumerate_elements(ops_of(g), subperiodic_box(g));
  std::map<std::string, int> count;
  for (const auto& e : els) count[to_string(e.kind) + " " + e.symbol]++;
  s += "symmetry elements meeting one cell: " + std::to_string(els.size()) + "\n";
  for (const auto& [k, c] : count) s += "  " + k + ": " + std::to_string(c) + "\n";
  return s;
}

nlohmann::json subperiodic_list_json(SubperiodicKind kind) {
  json a = json::array();
  for (int n = 1; n <= subperiodic_count(kind); ++n) {
    const SubperiodicGroup g = make_subperiodic_group(kind, n);
    a.push_back({{"number", n},
                 {"hm", g.hm},
                 {"geometric_symbol", g.geometric_symbol},
                 {"point_group", g.point_group_hm},
                 {"space_group_number", g.space_group_number}});
  }
  return a;
}

std::string subperiodic_list_text(SubperiodicKind kind) {
  std::string out;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%6s  %-14s  %-6s  %s\n", "number", "hm", "sg", "geometric_symbol");
  out += buf;
  for (int n = 1; n <= subperiodic_count(kind); ++n) {
    const SubperiodicGroup g = make_subperiodic_group(kind, n);
    std::snprintf(buf, sizeof buf, "%6d  %-14s  %-6d  %s\n", n, g.hm.c_str(), g.space_group_number,
                  g.geometric_symbol.c_str());
    out += buf;
  }
  return out;
}

}  // namespace sgv
