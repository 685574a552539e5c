// The 17 plane groups from versors (seed Table 1 point groups, translators for glides, c-centring).
#include "sgv/symmetry/plane_group.hpp"

#include <cctype>
#include <stdexcept>

#include "tables.hpp"

namespace sgv {

namespace {
const char* const kNames[17] = {"p1", "p2",   "pm",   "pg", "cm",   "p2mm", "p2mg", "p2gg", "c2mm",
                                "p4", "p4mm", "p4gm", "p3", "p3m1", "p31m", "p6",   "p6mm"};
const char* const kPointGroups[17] = {"1", "2",   "m",   "m", "m",  "2mm", "2mm", "2mm", "2mm",
                                      "4", "4mm", "4mm", "3", "3m", "3m",  "6",   "6mm"};
// Short / older spellings (ITA 1983 full and short symbols).
struct Alias {
  const char* name;
  int number;
};
const Alias kAliases[] = {{"pmm", 6},  {"pmg", 7},  {"pgg", 8}, {"cmm", 9},
                          {"p4m", 11}, {"p4g", 12}, {"p6m", 17}};
}  // namespace

// Display cell of the plane (c = 1, perpendicular): oblique gamma != 90, rectangular a != b.
Cell plane_cell(int space_group_number) {
  if (space_group_number <= 3) return {5.0, 5.8, 1, 90, 90, 76};
  if (space_group_number <= 74) return {4.6, 5.4, 1, 90, 90, 90};
  if (space_group_number <= 142) return {5.0, 5.0, 1, 90, 90, 90};
  return {5.0, 5.0, 1, 90, 90, 120};
}

int find_plane_group(const std::string& name) {
  std::string key;
  for (char c : name)
    if (!std::isspace(static_cast<unsigned char>(c)))
      key += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (int i = 0; i < 17; ++i)
    if (key == kNames[i] || key == std::to_string(i + 1)) return i + 1;
  for (const Alias& a : kAliases)
    if (key == a.name) return a.number;
  throw std::invalid_argument("unknown plane group '" + name +
                              "': expected 1-17 or p1, p2, pm, pg, cm, p2mm, p2mg, "
                              "p2gg, c2mm, p4, p4mm, p4gm, p3, p3m1, p31m, p6, p6mm");
}

PlaneGroup make_plane_group(int number) {
  if (number < 1 || number > 17)
    throw std::invalid_argument("plane group " + std::to_string(number) + " is not in 1-17");
  const detail::TypeRow& t = detail::plane_rows()[number - 1];
  PlaneGroup g;
  g.number = number;
  g.hm = kNames[number - 1];
  g.point_group = kPointGroups[number - 1];
  g.space_group_hall = t.ref_hall;
  g.cell = plane_cell(t.number);
  g.basis = cell_basis(g.cell);
  const auto v = detail::characteristic_vectors(t, g.basis);
  g.characteristic_vectors = {v[0], v[1]};
  for (int i = 0; i < 3; ++i) g.invariant_point[i] = double(t.point[i]) / kDen;
  const ga::Vec3 through = ga::mul(g.basis, g.invariant_point);
  const detail::GeneratorRule rule = detail::generator_rule(t.pg_geometric);
  const bool centred = g.hm[0] == 'c';
  g.geometric_symbol = std::string(1, g.hm[0]) + t.pg_geometric;
  if (std::string(t.pg_geometric) == "3")  // p3m1 and p31m: the same class in two orientations
    g.geometric_symbol += " a" + detail::vector_text(t.vec[0], Op::identity().rot);
  std::string gens;
  bool translated = false;
  ga::EuclideanVersor versors[3];  // the words' (at most two), then the centring translator
  std::size_t n = 0;
  const ga::Mat3 binv = ga::inverse(g.basis);
  for (std::size_t k = 0; k < rule.words.size(); ++k) {
    const IVec3 tr{t.trans[k][0], t.trans[k][1], t.trans[k][2]};
    const bool zero = tr == IVec3{0, 0, 0};
    ga::Vec3 tf{double(tr[0]) / kDen, double(tr[1]) / kDen, double(tr[2]) / kDen};
    const ga::EuclideanVersor ver =
        ga::normalized(detail::word_versor(rule.words[k], v, through, ga::mul(g.basis, tf)));
    std::string name = rule.words[k] + (zero ? "" : " T" + detail::fraction_vector(tr));
    gens += (k ? "," : "") + rule.words[k] + (zero ? "" : "T" + detail::fraction_vector(tr));
    translated = translated || !zero;
    g.generators.push_back({name, detail::op_of_versor(ver, g.basis, binv), ver});
    versors[n++] = ver;
  }
  if (translated) g.geometric_symbol += " {" + gens + "}";
  if (t.point[0] || t.point[1])
    g.geometric_symbol += " @" + detail::fraction_vector({t.point[0], t.point[1], 0});
  g.centring.push_back(Op::identity());
  if (centred) {
    const IVec3 c{12, 12, 0};
    g.centring.push_back(Op::translation(c));
    const ga::Motor ver = ga::euclidean_translator(ga::mul(g.basis, ga::Vec3{0.5, 0.5, 0}));
    g.generators.push_back({"T" + detail::fraction_vector(c), Op::translation(c), ver});
    versors[n++] = ver;
  }
  g.operations = detail::close_group(std::span<const ga::EuclideanVersor>(versors, n), g.basis, binv, 24);
  return g;
}

}  // namespace sgv
