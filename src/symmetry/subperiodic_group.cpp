// The 162 subperiodic groups from versors (include/sgv/symmetry/subperiodic_group.hpp): the committed table
// src/symmetry/subperiodic_table.inc (tools/derive_tables.cpp --subperiodic) closed like the plane groups.
#include "sgv/symmetry/subperiodic_group.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "sgv/symmetry/point_group.hpp"
#include "tables.hpp"

namespace sgv {

namespace {

struct SubperiodicRow {
  char kind;  // 'L', 'R', 'F'
  int number;
  const char* hm;
  double cell[6];
  detail::TypeRow type;
};
const SubperiodicRow kRows[] = {
#include "subperiodic_table.inc"
};
static_assert(std::size(kRows) == 162);

char key_of(SubperiodicKind k) {
  return k == SubperiodicKind::Layer ? 'L' : k == SubperiodicKind::Rod ? 'R' : 'F';
}

const SubperiodicRow& row_of(SubperiodicKind kind, int number) {
  if (number < 1 || number > subperiodic_count(kind))
    throw std::invalid_argument(std::string(to_string(kind)) + " " + std::to_string(number) +
                                " is not in 1-" + std::to_string(subperiodic_count(kind)));
  for (const SubperiodicRow& r : kRows)
    if (r.kind == key_of(kind) && r.number == number) return r;
  throw std::logic_error("subperiodic table lacks a group");
}

// The lattice letter and the point group's geometric symbol with the first `vectors` characteristic vectors
// ("p2 a(100) b(001)").
std::string symbol_with(const SubperiodicRow& r, int vectors) {
  std::string s = std::string(1, r.hm[0]) + r.type.pg_geometric;
  for (int i = 0; i < vectors; ++i)
    s += std::string(" ") + "ab"[i] + detail::vector_text(r.type.vec[i], Op::identity().rot);
  return s;
}
// Where groups of one kind share a point group in different orientations (p 1 m 1 and p 1 1 m, p m m 2 and
// p m 2 m), as few characteristic vectors as tell them apart (the space groups' classes with two orientations
// carry a, docs/geometric-symbols.md).
std::string oriented_symbol(const SubperiodicRow& r) {
  for (int v = 0; v < 2; ++v) {
    bool shared = false;
    for (const SubperiodicRow& o : kRows)
      shared = shared || (o.kind == r.kind && o.number != r.number && symbol_with(o, v) == symbol_with(r, v));
    if (!shared) return symbol_with(r, v);
  }
  return symbol_with(r, 2);
}

std::string squash(std::string_view s) {  // "p 6_3 m c" -> "p63mc"
  std::string r;
  for (char c : s)
    if (!std::isspace(static_cast<unsigned char>(c)) && c != '_')
      r += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return r;
}

}  // namespace

std::string_view to_string(SubperiodicKind k) {
  return k == SubperiodicKind::Layer ? "layer group"
         : k == SubperiodicKind::Rod ? "rod group"
                                     : "frieze group";
}

int subperiodic_count(SubperiodicKind k) {
  return k == SubperiodicKind::Layer ? 80 : k == SubperiodicKind::Rod ? 75 : 7;
}

int find_subperiodic_group(SubperiodicKind kind, std::string_view text) {
  const std::string key = squash(text);
  const int count = subperiodic_count(kind);
  if (!key.empty() &&
      std::all_of(key.begin(), key.end(), [](char c) { return std::isdigit((unsigned char)c); })) {
    const int n = key.size() <= 3 ? std::stoi(key) : 0;
    if (n >= 1 && n <= count) return n;
  }
  for (const SubperiodicRow& r : kRows)
    if (r.kind == key_of(kind) && squash(r.hm) == key) return r.number;
  throw std::invalid_argument("unknown " + std::string(to_string(kind)) + " '" + std::string(text) +
                              "': expected 1-" + std::to_string(count) +
                              " or an ITE symbol such as p 4/m m m (see 'sgv list')");
}

SubperiodicGroup make_subperiodic_group(SubperiodicKind kind, int number) {
  const SubperiodicRow& r = row_of(kind, number);
  return make_subperiodic_group(kind, number,
                                {r.cell[0], r.cell[1], r.cell[2], r.cell[3], r.cell[4], r.cell[5]});
}

SubperiodicGroup make_subperiodic_group(SubperiodicKind kind, int number, const Cell& cell) {
  const SubperiodicRow& r = row_of(kind, number);
  const detail::TypeRow& t = r.type;
  SubperiodicGroup g;
  g.kind = kind;
  g.number = number;
  g.hm = r.hm;
  g.periodic = kind == SubperiodicKind::Layer ? std::array<bool, 3>{true, true, false}
               : kind == SubperiodicKind::Rod ? std::array<bool, 3>{false, false, true}
                                              : std::array<bool, 3>{true, false, false};
  g.space_group_number = t.number;
  g.point_group_geometric = t.pg_geometric;
  g.point_group_hm = point_group_hm_of_geometric(t.pg_geometric);
  g.cell = cell;
  g.basis = cell_basis(g.cell);
  const ga::Mat3 binv = ga::inverse(g.basis);
  g.characteristic_vectors = detail::characteristic_vectors(t, g.basis);
  for (int i = 0; i < 3; ++i) g.invariant_point[i] = double(t.point[i]) / kDen;
  const ga::Vec3 through = ga::mul(g.basis, g.invariant_point);
  const detail::GeneratorRule rule = detail::generator_rule(t.pg_geometric);
  // the geometric symbol as for the plane and space groups: lattice letter, point group, the orientation
  // vector a where the class has two orientations, translators, invariant point
  g.geometric_symbol = oriented_symbol(r);
  std::string words;
  bool translated = false;  // (the translators and the invariant point are appended below)
  ga::EuclideanVersor versors[4];
  std::size_t n = 0;
  for (std::size_t k = 0; k < rule.words.size(); ++k) {
    const IVec3 tr{t.trans[k][0], t.trans[k][1], t.trans[k][2]};
    const bool zero = tr == IVec3{0, 0, 0};
    for (int i = 0; i < 3; ++i)
      if (!g.periodic[i] && tr[i] != 0)
        throw std::logic_error("subperiodic table: translator off the lattice");
    const ga::Vec3 tf{double(tr[0]) / kDen, double(tr[1]) / kDen, double(tr[2]) / kDen};
    const ga::EuclideanVersor ver = ga::normalized(
        detail::word_versor(rule.words[k], g.characteristic_vectors, through, ga::mul(g.basis, tf)));
    words += (k ? "," : "") + rule.words[k] + (zero ? "" : "T" + detail::fraction_vector(tr));
    translated = translated || !zero;
    g.generators.push_back({rule.words[k] + (zero ? "" : " T" + detail::fraction_vector(tr)),
                            detail::op_of_versor(ver, g.basis, binv), ver});
    versors[n++] = ver;
  }
  if (translated) g.geometric_symbol += " {" + words + "}";
  if (t.point[0] || t.point[1] || t.point[2])
    g.geometric_symbol += " @" + detail::fraction_vector({t.point[0], t.point[1], t.point[2]});
  g.centring.push_back(Op::identity());
  if (g.hm[0] == 'c') {  // ITE's c-centred rectangular layer groups
    const IVec3 c{kDen / 2, kDen / 2, 0};
    g.centring.push_back(Op::translation(c));
    const ga::Motor ver = ga::euclidean_translator(ga::mul(g.basis, ga::Vec3{0.5, 0.5, 0}));
    g.generators.push_back({"T" + detail::fraction_vector(c), Op::translation(c), ver});
    versors[n++] = ver;
  }
  // Every generator keeps the periodic directions among themselves and has no translation along the others,
  // so no product has one either: closing modulo Z^3 wraps only along the lattice (checked here, and for
  // every operation in tests/symmetry/subperiodic_group_test.cpp).
  for (const Generator& gen : g.generators)
    for (int i = 0; i < 3; ++i) {
      if (!g.periodic[i] && gen.op.tran[i] != 0)
        throw std::logic_error("subperiodic generator moves off the lattice");
      for (int j = 0; j < 3; ++j)
        if (g.periodic[i] != g.periodic[j] && gen.op.rot[i][j] != 0)
          throw std::logic_error("subperiodic generator mixes periodic and non-periodic directions");
    }
  g.operations = detail::close_group(std::span<const ga::EuclideanVersor>(versors, n), g.basis, binv, 48);
  return g;
}

SpaceGroup subperiodic_group_as_space_group(const SubperiodicGroup& s) {
  SpaceGroup g;
  g.setting.number = s.number;
  g.setting.hm = s.hm;
  g.setting.hm_full = s.hm;
  g.geometric_symbol = s.geometric_symbol;
  g.crystal_system = crystal_system_of(s.space_group_number);
  g.lattice = s.hm[0];
  g.point_group_hm = s.point_group_hm;
  g.point_group_geometric = s.point_group_geometric;
  g.cell = s.cell;
  g.basis = s.basis;
  g.characteristic_vectors = s.characteristic_vectors;
  g.invariant_point = s.invariant_point;
  g.generators = s.generators;
  g.centring = s.centring;
  g.operations = s.operations;
  return g;
}

}  // namespace sgv
