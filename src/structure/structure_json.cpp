#include "sgv/structure/structure_json.hpp"

extern "C" {
#include <spglib.h>
}

namespace sgv {

nlohmann::json structure_json(const Structure& s) {
  using nlohmann::json;
  SpglibSpacegroupType t = spg_get_spacegroup_type(s.hall_number);
  json j;
  j["cif"] = s.path;
  j["block"] = s.block;
  j["name"] = s.name;
  j["formula"] = s.formula;
  j["cell"] = {{"a", s.cell.a}, {"b", s.cell.b}, {"c", s.cell.c},
               {"alpha", s.cell.alpha}, {"beta", s.cell.beta}, {"gamma", s.cell.gamma}};
  j["number"] = s.number;
  j["hall_number"] = s.hall_number;
  j["hm"] = t.international;
  j["hm_full"] = t.international_full;
  j["hall"] = t.hall_symbol;
  j["choice"] = t.choice;
  j["symmetry_from"] = s.symmetry_from;
  // x_listed = P x_file + p; identity when the file is exactly in the listed setting
  json P = json::array();
  for (const auto& row : s.transform.P) P.push_back({row[0], row[1], row[2]});
  j["setting_transform"] = {{"P", P},
                            {"p", {s.transform.p[0], s.transform.p[1], s.transform.p[2]}},
                            {"identity", s.transform.is_identity()}};
  json ops = json::array();
  for (const auto& op : s.ops) ops.push_back(op.triplet());
  j["file_operations"] = ops;
  json sites = json::array();
  for (const auto& a : s.sites)
    sites.push_back({{"label", a.label},
                     {"type_symbol", a.type_symbol},
                     {"element", a.element},
                     {"fract", {a.fract[0], a.fract[1], a.fract[2]}},
                     {"occupancy", a.occupancy}});
  j["sites"] = sites;
  json atoms = json::array();
  for (const auto& a : s.atoms)
    atoms.push_back({{"label", a.label},
                     {"element", a.element},
                     {"fract", {a.fract[0], a.fract[1], a.fract[2]}},
                     {"occupancy", a.occupancy},
                     {"site", a.site},
                     {"position", a.position}});
  j["atoms"] = atoms;
  j["warnings"] = s.warnings;
  return j;
}

}  // namespace sgv
