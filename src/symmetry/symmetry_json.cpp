#include "sgv/symmetry/symmetry_json.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

#include "sgv/symmetry/wyckoff.hpp"

namespace sgv {

using nlohmann::json;

json fraction_json(const Rational& r) {
  if (r.is_integer()) return r.num;
  return r.str();
}

namespace {

json rvec_json(const RVec3& v) {
  return json::array({fraction_json(v[0]), fraction_json(v[1]), fraction_json(v[2])});
}
json ivec_json(const IVec3& v) {
  return json::array({v[0], v[1], v[2]});
}

}  // namespace

json location_json(const Location& loc) {
  if (loc.kind == LocationKind::None) return json{{"kind", to_string(loc.kind)}};
  json j{{"kind", to_string(loc.kind)}, {"point", rvec_json(loc.point)}, {"text", loc.text}};
  if (loc.kind == LocationKind::Line) j["direction"] = ivec_json(loc.direction);
  if (loc.kind == LocationKind::Plane) {
    j["normal"] = ivec_json(loc.normal);
    j["equation"] = {{"row", ivec_json(loc.plane_row)}, {"d", fraction_json(loc.plane_d)}};
  }
  return j;
}

json operation_json(const OpInfo& info) {
  json j;
  j["xyz"] = info.op.wrapped().triplet();
  j["seitz"] = info.seitz;
  j["ita"] = info.ita;
  j["type"] = to_string(info.type);
  j["order"] = info.order;
  j["sense"] = to_string(info.sense);
  j["axis"] = info.has_axis ? ivec_json(info.axis) : json(nullptr);
  j["intrinsic"] = rvec_json(info.intrinsic);
  j["glide"] = info.glide && info.glide != 'm' ? json(std::string(1, info.glide)) : json(nullptr);
  j["double_glide"] = info.double_glide;
  j["location"] = location_json(info.location);
  return j;
}

json element_json(const SymmetryElement& el) {
  json j;
  j["kind"] = to_string(el.kind);
  j["symbol"] = el.symbol;
  j["label"] = el.label;
  j["order"] = el.order;
  j["location"] = location_json(el.location);
  json ita = json::array(), xyz = json::array();
  for (const auto& o : el.operations) {
    ita.push_back(o.ita);
    xyz.push_back(o.op.triplet());
  }
  j["operations"] = ita;
  j["xyz"] = xyz;
  json v = json::array();
  for (const auto& p : el.clip) v.push_back(rvec_json(p));
  const LocationKind lk = el.location.kind;
  const char* kind = lk == LocationKind::Plane ? "polygon" : (lk == LocationKind::Line ? "segment" : "point");
  j["clip"] = {{"kind", kind}, {"vertices", v}};
  return j;
}

json space_group_json(const SpaceGroup& g, const Box& box) {
  json j;
  j["number"] = g.setting.number;
  j["hall_number"] = g.setting.hall_number;
  j["hm"] = g.setting.hm;
  j["hall"] = g.setting.hall;
  j["setting"] = g.setting.choice;
  j["geometric_symbol"] = g.geometric_symbol;
  j["crystal_system"] = to_string(g.crystal_system);
  j["lattice"] = std::string(1, g.lattice);
  std::set<IMat3> rotations;
  std::vector<Op> ops;
  for (const auto& o : g.operations) {
    rotations.insert(o.op.rot);
    ops.push_back(o.op);
  }
  j["point_group"] = {{"hm", g.point_group_hm},
                      {"geometric_symbol", g.point_group_geometric},
                      {"order", static_cast<int>(rotations.size())}};
  json gens = json::array();
  for (const auto& gen : g.generators)
    gens.push_back({{"versor", gen.name},
                    {"xyz", gen.op.triplet()},
                    {"multivector", ga::to_string(ga::to_versor(gen.versor).mv)}});
  j["generators"] = gens;
  std::vector<Op> centring = g.centring;
  if (centring.empty())
    for (const Op& o : ops)
      if (o.rot == Op{}.rot) centring.push_back(o);
  json opj = json::array();
  for (const Op& o : ops) opj.push_back(operation_json(analyze_op(o.wrapped(), centring)));
  j["operations"] = opj;
  json els = json::array();
  for (const auto& e : enumerate_elements(ops, box)) els.push_back(element_json(e));
  j["elements"] = els;
  j["wyckoff"] = wyckoff_json(wyckoff_positions(g));
  return j;
}

json wyckoff_json(const std::vector<WyckoffPosition>& positions) {
  json a = json::array();
  for (const WyckoffPosition& w : positions) {
    json c = json::array();
    for (const Op& m : w.coordinates) c.push_back(coordinate_text(m));
    a.push_back({{"letter", w.letter},
                 {"multiplicity", w.multiplicity},
                 {"site_symmetry", w.site_symmetry},
                 {"coordinates", c}});
  }
  return a;
}

std::string wyckoff_text(const SpaceGroup& g) {
  return wyckoff_text(wyckoff_positions(g), g.centring);
}

std::string wyckoff_text(const std::vector<WyckoffPosition>& positions, const std::vector<Op>& centring) {
  std::size_t blocks = centring.empty() ? 1 : centring.size();
  std::string s = "Wyckoff positions (multiplicity, letter, site symmetry, coordinates):\n";
  if (blocks > 1) {
    std::string line = "                    ";
    std::vector<Op> vectors;  // the translations alone, in the order of the coordinate blocks
    for (const Op& c : centring) vectors.push_back(Op{IMat3{}, c.wrapped().tran});
    std::sort(vectors.begin(), vectors.end());
    for (const Op& c : vectors) line += " (" + coordinate_text(c) + ")+";
    s += line + "\n";
  }
  // ITA's layout: the general position first, one centring block of coordinates, four to a line
  for (auto w = positions.rbegin(); w != positions.rend(); ++w) {
    char head[64];
    std::snprintf(head, sizeof head, "  %4d %s  %-8s", w->multiplicity, w->letter.c_str(),
                  w->site_symmetry.c_str());
    std::vector<std::string> cells;
    std::size_t width = 0;
    for (std::size_t i = 0; i < w->coordinates.size() / blocks; ++i) {
      cells.push_back("(" + coordinate_text(w->coordinates[i]) + ")");
      width = std::max(width, cells.back().size());
    }
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (i % 4 == 0) s += i == 0 ? std::string(head) : "\n" + std::string(std::string(head).size(), ' ');
      s += " " + cells[i];
      if (i % 4 != 3 && i + 1 < cells.size()) s += std::string(width - cells[i].size(), ' ');
    }
    s += "\n";
  }
  return s;
}

std::string space_group_text(const SpaceGroup& g, const Box& box) {
  std::string s = g.setting.hm + "  (No. " + std::to_string(g.setting.number) + ", Hall " +
                  std::to_string(g.setting.hall_number) + " '" + g.setting.hall + "'";
  if (!g.setting.choice.empty()) s += ", setting " + g.setting.choice;
  s += ")\n";
  s += "full symbol:      " + g.setting.hm_full + "\n";
  s += "geometric symbol: " + g.geometric_symbol + "\n";
  std::set<IMat3> rotations;
  std::vector<Op> ops, centring = g.centring;
  for (const auto& o : g.operations) rotations.insert(o.op.rot), ops.push_back(o.op);
  if (centring.empty())
    for (const Op& o : ops)
      if (o.rot == Op{}.rot) centring.push_back(o);
  s += "crystal system:   " + to_string(g.crystal_system) + ", lattice " + std::string(1, g.lattice) + "\n";
  s += "point group:      " + g.point_group_hm + " (geometric " + g.point_group_geometric + "), order " +
       std::to_string(rotations.size()) + "\n";
  s += "generators:\n";
  for (const auto& gen : g.generators) s += "  " + gen.name + "    " + gen.op.triplet() + "\n";
  s += "general position (" + std::to_string(ops.size()) + " operations):\n";
  int n = 0;
  for (const Op& op : ops) {
    OpInfo a = analyze_op(op.wrapped(), centring);
    std::string line = "  (" + std::to_string(++n) + ") " + op.wrapped().triplet();
    if (line.size() < 34) line.resize(34, ' ');
    s += line + " " + a.ita + "\n";
  }
  auto els = enumerate_elements(ops, box);
  std::map<std::string, int> count;
  for (const auto& e : els) count[to_string(e.kind) + " " + e.symbol]++;
  s += "symmetry elements meeting one cell: " + std::to_string(els.size()) + "\n";
  for (const auto& [k, c] : count) s += "  " + k + ": " + std::to_string(c) + "\n";
  return s;
}

namespace {

json xyz_list(const std::vector<Operation>& ops, bool plane) {
  json a = json::array();
  for (const auto& o : ops) {
    std::string t = o.op.wrapped().triplet();
    if (plane) t = t.substr(0, t.rfind(','));  // "x,y,z" -> "x,y": the operations keep z
    a.push_back({{"xyz", t}});
  }
  return a;
}

}  // namespace

json point_group_json(const PointGroup& g) {
  return {{"number", g.number},
          {"hm", g.hm},
          {"geometric_symbol", g.geometric_symbol},
          {"crystal_system", to_string(g.crystal_system)},
          {"order", g.order},
          {"operations", xyz_list(g.operations, false)}};
}

std::string point_group_text(const PointGroup& g) {
  std::string s = "point group " + std::to_string(g.number) + " " + g.hm + " (geometric " +
                  g.geometric_symbol + "), " + to_string(g.crystal_system) + ", order " +
                  std::to_string(g.order) + "\n";
  for (const auto& o : g.operations) s += "  " + o.op.triplet() + "    " + analyze_op(o.op).ita + "\n";
  return s;
}

json plane_group_json(const PlaneGroup& g) {
  return {{"number", g.number},
          {"hm", g.hm},
          {"geometric_symbol", g.geometric_symbol},
          {"point_group", g.point_group},
          {"order", static_cast<int>(g.operations.size())},
          {"operations", xyz_list(g.operations, true)}};
}

std::string plane_group_text(const PlaneGroup& g) {
  std::string s = "plane group " + std::to_string(g.number) + " " + g.hm + " (geometric " +
                  g.geometric_symbol + "), point group " + g.point_group + ", " +
                  std::to_string(g.operations.size()) + " operations\n";
  for (const auto& o : g.operations) {
    std::string t = o.op.wrapped().triplet();
    s += "  " + t.substr(0, t.rfind(',')) + "\n";
  }
  return s;
}

}  // namespace sgv
