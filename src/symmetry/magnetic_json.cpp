// JSON and text of magnetic space groups (include/sgv/symmetry/magnetic_json.hpp).
#include "sgv/symmetry/magnetic_json.hpp"

#include <cstdio>
#include <map>
#include <set>

#include "sgv/symmetry/symmetry_json.hpp"

namespace sgv {

using nlohmann::json;

namespace {

const char* type_name(int type) {
  switch (type) {
    case 1:
      return "type I (colourless)";
    case 2:
      return "type II (grey)";
    case 3:
      return "type III (black-white)";
    default:
      return "type IV (black-white lattice)";
  }
}

// "x,y,z,-1": the mCIF triplet with the time-reversal sign.
std::string xyzt(const Op& op, int time_reversal) {
  return op.wrapped().triplet() + (time_reversal < 0 ? ",-1" : ",+1");
}

// The time reversal of each operation (wrapped): +1 where the group has it unprimed (every operation of a
// grey group), else -1.
std::map<Op, int> signs_of(const MagneticSpaceGroup& g) {
  std::map<Op, int> s;
  for (const MagneticOperation& o : g.operations) {
    auto [it, fresh] = s.emplace(o.operation.op, o.time_reversal);
    if (!fresh && o.time_reversal > 0) it->second = 1;
  }
  return s;
}

struct Analysed {
  std::vector<Op> family_ops;  // each operation once, without its sign
  std::vector<OpInfo> infos;   // per operation of g.operations
};

Analysed analyse(const MagneticSpaceGroup& g) {
  Analysed a;
  const SpaceGroup f = magnetic_as_space_group(g);
  for (const Operation& o : f.operations) a.family_ops.push_back(o.op);
  for (const MagneticOperation& o : g.operations) a.infos.push_back(analyze_op(o.operation.op, f.centring));
  return a;
}

}  // namespace

json magnetic_group_json(const MagneticSpaceGroup& g, const Box& box) {
  json j;
  const MagneticSpaceGroupType& t = g.info;
  j["uni_number"] = t.uni_number;
  j["litvin_number"] = t.litvin_number;
  j["bns_number"] = t.bns_number;
  j["bns_symbol"] = t.bns_symbol;
  j["og_number"] = t.og_number;
  j["og_symbol"] = t.og_symbol;
  j["uni_symbol"] = t.uni_symbol;
  j["number"] = t.number;
  j["type"] = t.type;
  j["grey"] = g.grey();
  j["crystal_system"] = to_string(g.crystal_system);
  j["lattice"] = std::string(1, t.bns_symbol[0]);
  j["cell"] = {{"a", g.cell.a},         {"b", g.cell.b},       {"c", g.cell.c},
               {"alpha", g.cell.alpha}, {"beta", g.cell.beta}, {"gamma", g.cell.gamma}};
  std::set<IMat3> rotations;
  for (const MagneticOperation& o : g.operations) rotations.insert(o.operation.op.rot);
  j["point_group"] = {{"hm", point_group_hm_of_geometric(magnetic_as_space_group(g).point_group_geometric)},
                      {"order", static_cast<int>(rotations.size())}};
  json gens = json::array();
  for (const MagneticGenerator& gen : g.generators)
    gens.push_back({{"xyz", gen.op.triplet()},
                    {"time_reversal", gen.time_reversal},
                    {"multivector", ga::to_string(ga::to_versor(gen.versor).mv)}});
  j["generators"] = gens;
  const Analysed a = analyse(g);
  json ops = json::array();
  for (std::size_t i = 0; i < g.operations.size(); ++i) {
    const int tr = g.operations[i].time_reversal;
    json o = operation_json(a.infos[i]);
    o["time_reversal"] = tr;
    o["xyzt"] = xyzt(g.operations[i].operation.op, tr);
    o["seitz"] = primed_seitz(a.infos[i].seitz, tr);
    o["ita"] = primed_ita(a.infos[i].ita, tr);
    ops.push_back(o);
  }
  j["operations"] = ops;
  const std::map<Op, int> sign = signs_of(g);
  json els = json::array();
  for (const SymmetryElement& e : enumerate_elements(a.family_ops, box)) {
    json ej = element_json(e);
    json trs = json::array(), ita = json::array();
    for (const OpInfo& o : e.operations) {
      const int tr = sign.at(o.op.wrapped());
      trs.push_back(tr);
      ita.push_back(primed_ita(o.ita, tr));
    }
    ej["operations"] = ita;
    ej["time_reversal"] = trs;
    ej["magnetic_symbol"] = e.symbol + (!e.operations.empty() && trs[0] == -1 ? "'" : "");
    els.push_back(ej);
  }
  j["elements"] = els;
  return j;
}

std::string magnetic_group_text(const MagneticSpaceGroup& g, const Box& box) {
  const MagneticSpaceGroupType& t = g.info;
  std::string s = t.bns_symbol + "  (BNS " + t.bns_number + ", OG " + t.og_number + " " + t.og_symbol +
                  ", UNI " + std::to_string(t.uni_number) + " " + t.uni_symbol + ")\n";
  s += std::string(type_name(t.type)) + ", space-group type " + std::to_string(t.number) + ", " +
       to_string(g.crystal_system) + "\n";
  if (g.grey()) s += "grey group: every operation occurs also combined with time reversal 1'\n";
  s += "generators:\n";
  for (const MagneticGenerator& gen : g.generators) s += "  " + gen.name + "\n";
  const Analysed a = analyse(g);
  s += "general position (" + std::to_string(g.operations.size()) +
       " operations, primed = with time reversal):\n";
  for (std::size_t i = 0; i < g.operations.size(); ++i) {
    const int tr = g.operations[i].time_reversal;
    std::string line = "  (" + std::to_string(i + 1) + ") " + xyzt(g.operations[i].operation.op, tr);
    if (line.size() < 37) line.resize(37, ' ');
    s += line + " " + primed_ita(a.infos[i].ita, tr) + "\n";
  }
  const std::map<Op, int> sign = signs_of(g);
  std::map<std::string, int> count;
  const auto els = enumerate_elements(a.family_ops, box);
  for (const SymmetryElement& e : els) {
    const bool primed = !e.operations.empty() && sign.at(e.operations[0].op.wrapped()) < 0;
    count[to_string(e.kind) + " " + e.symbol + (primed ? "'" : "")]++;
  }
  s += "symmetry elements meeting one cell: " + std::to_string(els.size()) + "\n";
  for (const auto& [k, c] : count) s += "  " + k + ": " + std::to_string(c) + "\n";
  return s;
}

std::string magnetic_list(bool json_out) {
  if (json_out) {
    nlohmann::ordered_json a = nlohmann::ordered_json::array();
    for (const MagneticSpaceGroupType& t : all_magnetic_types())
      a.push_back({{"uni_number", t.uni_number},
                   {"bns_number", t.bns_number},
                   {"bns_symbol", t.bns_symbol},
                   {"og_number", t.og_number},
                   {"og_symbol", t.og_symbol},
                   {"number", t.number},
                   {"type", t.type}});
    return a.dump(2) + "\n";
  }
  std::string out;
  char buf[160];
  std::snprintf(buf, sizeof buf, "%4s %-8s %-16s %-11s %-16s %s\n", "uni", "bns", "bns_symbol", "og",
                "og_symbol", "type");
  out += buf;
  for (const MagneticSpaceGroupType& t : all_magnetic_types()) {
    std::snprintf(buf, sizeof buf, "%4d %-8s %-16s %-11s %-16s %d\n", t.uni_number, t.bns_number.c_str(),
                  t.bns_symbol.c_str(), t.og_number.c_str(), t.og_symbol.c_str(), t.type);
    out += buf;
  }
  return out;
}

}  // namespace sgv
