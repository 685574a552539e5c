#include "sgv/structure/structure_json.hpp"

#include "sgv/symmetry/rational.hpp"
#include "sgv/symmetry/wyckoff.hpp"

namespace sgv {

namespace {

// Each atom's Wyckoff position in the listed setting (x_listed = P x_file + p), to the dedup tolerance.
std::vector<const WyckoffPosition*> atom_wyckoff(const Structure& s,
                                                 std::vector<WyckoffPosition>& positions) {
  std::vector<Op> ops;
  for (const Operation& o : make_space_group(s.hall_number).operations) ops.push_back(o.op);
  positions = wyckoff_positions(s.hall_number, ops);
  std::vector<const WyckoffPosition*> out;
  const ga::Mat3 P = s.transform.P();
  const ga::Vec3 p = s.transform.p();
  for (const Atom& a : s.atoms) {
    std::array<double, 3> x{};
    for (int i = 0; i < 3; ++i)
      x[i] = P[i][0] * a.fract[0] + P[i][1] * a.fract[1] + P[i][2] * a.fract[2] + p[i];
    out.push_back(&wyckoff_position_of(positions, ops, x, kPositionTolerance));
  }
  return out;
}

// A mixed site's components, [{"element": "Si", "fraction": 0.75}, ...]; null for a site of one element.
nlohmann::json mixture_json(const AtomSite& site) {
  if (site.mixture.empty()) return nullptr;
  nlohmann::json m = nlohmann::json::array();
  for (const MixtureComponent& c : site.mixture)
    m.push_back({{"element", c.element}, {"fraction", c.fraction}});
  return m;
}

// A moment given along the unit vectors of a, b, c (magCIF's crystal-axis components) in the Cartesian frame
// of cell_basis (a along x, b in the xy plane), in Bohr magnetons.
ga::Vec3 cartesian_moment(const Cell& cell, const ga::Vec3& m) {
  const double length[3] = {cell.a, cell.b, cell.c};
  ga::Vec3 scaled{};
  for (int i = 0; i < 3; ++i) scaled[i] = m[i] / length[i];
  return cartesian(cell, scaled);
}

}  // namespace

std::vector<AtomWyckoff> atom_wyckoff_positions(const Structure& s) {
  std::vector<WyckoffPosition> positions;
  std::vector<AtomWyckoff> out;
  for (const WyckoffPosition* wp : atom_wyckoff(s, positions))
    out.push_back({wp->letter, wp->multiplicity, wp->site_symmetry});
  return out;
}

nlohmann::json structure_json(const Structure& s) {
  using nlohmann::json;
  const Setting& t = all_settings().at(s.hall_number - 1);
  json j;
  j["cif"] = s.path;
  j["block"] = s.block;
  j["name"] = s.name;
  j["formula"] = s.formula;
  j["cell"] = {{"a", s.cell.a},         {"b", s.cell.b},       {"c", s.cell.c},
               {"alpha", s.cell.alpha}, {"beta", s.cell.beta}, {"gamma", s.cell.gamma}};
  j["number"] = s.number;
  j["hall_number"] = s.hall_number;
  j["hm"] = t.hm;
  j["hm_full"] = t.hm_full;
  j["hall"] = t.hall;
  j["choice"] = t.choice;
  j["geometric_symbol"] = s.group.geometric_symbol;
  j["crystal_system"] = to_string(s.group.crystal_system);
  j["point_group"] = s.group.point_group_hm;
  j["symmetry_from"] = s.symmetry_from;
  // x_listed = P x_file + p; identity when the file is exactly in the listed setting
  json P = json::array();
  for (const auto& row : s.transform.P()) P.push_back({row[0], row[1], row[2]});
  const ga::Vec3 p = s.transform.p();
  j["setting_transform"] = {{"P", P}, {"p", {p[0], p[1], p[2]}}, {"identity", s.transform.is_identity()}};
  json ops = json::array();
  for (const auto& op : s.ops) ops.push_back(op.triplet());
  j["file_operations"] = ops;
  if (s.is_magnetic()) {
    // the magnetic group the operations form with their time reversal (magnetic_group.hpp)
    const MagneticGroupId& m = s.magnetic;
    j["time_reversal"] = s.time_reversal;  // of each of file_operations
    j["magnetic_type"] = m.type;
    j["uni_number"] = m.uni_number ? json(m.uni_number) : json(nullptr);
    j["bns_number"] = m.uni_number ? json(m.bns_number) : json(nullptr);
    j["bns_symbol"] = m.uni_number ? json(m.bns_symbol) : json(nullptr);
    j["og_number"] = m.uni_number ? json(m.og_number) : json(nullptr);
    j["og_symbol"] = m.uni_number ? json(m.og_symbol) : json(nullptr);
    json P = json::array();
    for (const auto& row : m.to_bns.P()) P.push_back({row[0], row[1], row[2]});
    const ga::Vec3 p = m.to_bns.p();
    j["bns_transform"] = {{"P", P}, {"p", {p[0], p[1], p[2]}}};  // x_BNS = P x_file + p
    j["declared_bns_number"] = m.declared_bns_number;
    j["declared_bns_symbol"] = m.declared_bns_symbol;
    j["declared_og_number"] = m.declared_og_number;
  }
  json group_ops = json::array();  // the versor group's, in the file's setting
  for (const auto& o : s.group.operations) group_ops.push_back(o.op.triplet());
  j["operations"] = group_ops;
  json sites = json::array();
  for (const auto& a : s.sites) {
    sites.push_back({{"label", a.label},
                     {"type_symbol", a.type_symbol},
                     {"element", a.element},
                     {"fract", {a.fract[0], a.fract[1], a.fract[2]}},
                     {"occupancy", a.occupancy}});
    if (!a.mixture.empty()) sites.back()["mixture"] = mixture_json(a);
    if (a.has_moment) sites.back()["moment"] = {a.moment[0], a.moment[1], a.moment[2]};
  }
  j["sites"] = sites;
  json atoms = json::array();
  std::vector<WyckoffPosition> positions;
  std::vector<const WyckoffPosition*> wyckoff = atom_wyckoff(s, positions);
  for (std::size_t i = 0; i < s.atoms.size(); ++i) {
    const Atom& a = s.atoms[i];
    atoms.push_back({{"label", a.label},
                     {"element", a.element},
                     {"fract", {a.fract[0], a.fract[1], a.fract[2]}},
                     {"occupancy", a.occupancy},
                     {"site", a.site},
                     {"position", a.position},
                     {"wyckoff", wyckoff[i]->letter},
                     {"multiplicity", wyckoff[i]->multiplicity},
                     {"site_symmetry", wyckoff[i]->site_symmetry}});
    const AtomSite& site = s.sites.at(a.site);
    if (!site.mixture.empty()) atoms.back()["mixture"] = mixture_json(site);
    if (site.has_moment) {
      atoms.back()["moment"] = {a.moment[0], a.moment[1], a.moment[2]};  // crystal axes
      const ga::Vec3 mc = cartesian_moment(s.cell, a.moment);
      atoms.back()["moment_cartesian"] = {mc[0], mc[1], mc[2]};  // Bohr magnetons, cell_basis frame
    }
  }
  j["atoms"] = atoms;
  j["warnings"] = s.warnings;
  return j;
}

std::string structure_text(const Structure& s) {
  const Setting& t = all_settings().at(s.hall_number - 1);
  std::string out;
  char buf[256];
  out += s.name + " (" + s.path + (s.block.empty() ? "" : ", data_" + s.block) + ")\n";
  std::snprintf(buf, sizeof buf, "cell: a %g b %g c %g alpha %g beta %g gamma %g\n", s.cell.a, s.cell.b,
                s.cell.c, s.cell.alpha, s.cell.beta, s.cell.gamma);
  out += buf;
  std::snprintf(buf, sizeof buf, "space group: %d %s (Hall %d '%s'%s%s), from the %s\n", s.number,
                t.hm.c_str(), s.hall_number, t.hall.c_str(), t.choice.empty() ? "" : ", choice ",
                t.choice.c_str(), s.symmetry_from.c_str());
  out += buf;
  if (!s.transform.is_identity()) {  // exact: "P = [0 1/2 1/2; 1/2 0 1/2; 1/2 1/2 0], p = (-1/8, 0, 0)"
    const SettingTransform& t = s.transform;
    auto q = [&](int num) { return Rational(num, t.den).str(); };
    out += "setting: x_listed = P x + p, P = [";
    for (int i = 0; i < 3; ++i)
      out += q(t.P_num[i][0]) + " " + q(t.P_num[i][1]) + " " + q(t.P_num[i][2]) + (i < 2 ? "; " : "], p = (");
    out += q(t.p_num[0]) + ", " + q(t.p_num[1]) + ", " + q(t.p_num[2]) + ")\n";
  }
  if (s.is_magnetic()) {
    const MagneticGroupId& m = s.magnetic;
    if (m.uni_number)
      out += "magnetic group: BNS " + m.bns_number + " " + m.bns_symbol + " (OG " + m.og_number + " " +
             m.og_symbol + ", UNI " + std::to_string(m.uni_number) + ", type " + std::to_string(m.type) + ")";
    else
      out += "magnetic group: type " + std::to_string(m.type) + ", none of the 1651 BNS types";
    if (!m.declared_bns_number.empty()) out += "; the file declares BNS " + m.declared_bns_number;
    out += "\n";
  }
  std::snprintf(buf, sizeof buf,
                "%zu operations, %zu sites, %zu atoms in the cell (%d positions, occupancy sum %g)\n",
                s.ops.size(), s.sites.size(), s.atoms.size(), position_count(s), occupancy_sum(s));
  out += buf;
  std::vector<WyckoffPosition> positions;
  std::vector<const WyckoffPosition*> wyckoff = atom_wyckoff(s, positions);
  for (std::size_t i = 0; i < s.atoms.size(); ++i) {
    const Atom& a = s.atoms[i];
    std::snprintf(buf, sizeof buf, "  %-6s %-2s %8.5f %8.5f %8.5f  occ %-5g %3d%s %s\n", a.label.c_str(),
                  a.element.c_str(), a.fract[0], a.fract[1], a.fract[2], a.occupancy,
                  wyckoff[i]->multiplicity, wyckoff[i]->letter.c_str(), wyckoff[i]->site_symmetry.c_str());
    out += buf;
    if (s.sites.at(a.site).has_moment) {
      std::snprintf(buf, sizeof buf, "         moment %8.4f %8.4f %8.4f mu_B (crystal axes)\n", a.moment[0],
                    a.moment[1], a.moment[2]);
      out += buf;
    }
  }
  return out;
}

nlohmann::json found_space_group_json(const FoundSpaceGroup& f) {
  nlohmann::json j{{"number", f.number}, {"hall_number", f.hall_number}, {"symprec", f.symprec}};
  if (f.hall_number >= 1) j["hm"] = all_settings().at(f.hall_number - 1).hm;
  return j;
}

std::string found_space_group_text(const FoundSpaceGroup& f) {
  if (!f.number) return "spglib finds no space group in the atoms\n";
  const Setting& t = all_settings().at(f.hall_number - 1);
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "spglib finds in the atoms: space group %d %s (Hall %d '%s'), symprec %g A\n", f.number,
                t.hm.c_str(), f.hall_number, t.hall.c_str(), f.symprec);
  return buf;
}

}  // namespace sgv
