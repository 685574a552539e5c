// Space groups generated from versors (seed appendix A.4): the settings, name parsing, geometric symbols and
// the closure of the characteristic-vector generators with their translators.
#include "sgv/symmetry/space_group.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <mutex>
#include <numeric>
#include <stdexcept>

#include "sgv/ga/euclidean.hpp"
#include "sgv/symmetry/point_group.hpp"
#include "tables.hpp"

namespace sgv {

namespace {

const detail::SettingRow& row_of(int hall_number) {
  if (hall_number < 1 || hall_number > 530)
    throw std::invalid_argument("Hall number " + std::to_string(hall_number) + " is not in 1-530");
  return detail::setting_rows()[hall_number - 1];
}

// Lattice centring vectors (1/24) from the Hall symbol's lattice letter (ITA Table 1.2.2.1; R obverse).
std::vector<IVec3> centring_of(const char* hall) {
  const char* p = hall;
  if (*p == '-') ++p;
  switch (*p) {
    case 'A':
      return {{0, 0, 0}, {0, 12, 12}};
    case 'B':
      return {{0, 0, 0}, {12, 0, 12}};
    case 'C':
      return {{0, 0, 0}, {12, 12, 0}};
    case 'I':
      return {{0, 0, 0}, {12, 12, 12}};
    case 'F':
      return {{0, 0, 0}, {0, 12, 12}, {12, 0, 12}, {12, 12, 0}};
    case 'R':
      return {{0, 0, 0}, {16, 8, 8}, {8, 16, 16}};
    default:
      return {{0, 0, 0}};
  }
}

IVec3 mul(const IMat3& m, const int* v) {
  IVec3 r{};
  for (int i = 0; i < 3; ++i) r[i] = m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2];
  return r;
}
bool is_zero(const IVec3& v) {
  return v[0] == 0 && v[1] == 0 && v[2] == 0;
}
ga::Vec3 fractional(const IVec3& t24) {
  return {double(t24[0]) / kDen, double(t24[1]) / kDen, double(t24[2]) / kDen};
}

// Point classes whose two orientations in the lattice share the geometric symbol (P-42m / P-4m2, P321 /
// P312, P3m1 / P31m, P-3m1 / P-31m, P-6m2 / P-62m): their symbols carry the vector a.
bool orientation_matters(const std::string& pg) {
  return pg == "42~" || pg == "3~2~" || pg == "3" || pg == "62~" || pg == "32";
}

std::string squash(std::string_view s) {  // drop blanks and underscores: "P 1 2_1/c 1" -> "P121/c1"
  std::string r;
  for (char c : s)
    if (!std::isspace(static_cast<unsigned char>(c)) && c != '_') r += c;
  return r;
}
std::string collapse(std::string_view s) {  // one blank between words
  std::string r;
  for (char c : s) {
    if (std::isspace(static_cast<unsigned char>(c))) {
      if (!r.empty() && r.back() != ' ') r += ' ';
    } else {
      r += c;
    }
  }
  if (!r.empty() && r.back() == ' ') r.pop_back();
  return r;
}

struct NameMaps {
  std::map<std::string, int> hm, hall, geometric;
};

const NameMaps& name_maps() {
  static const NameMaps maps = [] {
    NameMaps m;
    auto add_hm = [&](int h) {
      const detail::SettingRow& s = row_of(h);
      for (std::string name : {std::string(s.hm), std::string(s.hm_full), std::string(s.short_name)}) {
        m.hm.emplace(squash(name), h);
        if (s.number >= 195)  // old cubic symbols: "F d 3 m" for "F d -3 m"
          if (auto p = name.find("-3"); p != std::string::npos) m.hm.emplace(squash(name.erase(p, 1)), h);
      }
    };
    for (int n = 1; n <= 230; ++n) add_hm(standard_hall_number(n));  // a bare name means the standard setting
    for (int h = 1; h <= 530; ++h) add_hm(h);
    for (int h = 1; h <= 530; ++h) {
      m.hall.emplace(collapse(row_of(h).hall), h);
      m.geometric.emplace(squash(geometric_symbol(h)), h);
    }
    return m;
  }();
  return maps;
}

[[noreturn]] void unknown(std::string_view spec, const std::string& why) {
  throw std::invalid_argument("unknown space group '" + std::string(spec) + "'" + why +
                              ": expected a number 1-230 with an optional setting (227:1, 146:R, 14:c1), a "
                              "Hermann-Mauguin symbol (Fd-3m, F 41/d -3 2/m, P 1 21/c 1), a Hall symbol "
                              "(-F 4vw 2vw 3) or a geometric symbol (see 'sgv list')");
}

int parse_number(std::string_view s) {
  if (s.empty() || s.size() > 3 ||
      !std::all_of(s.begin(), s.end(), [](char c) { return std::isdigit((unsigned char)c); }))
    return 0;
  int n = std::stoi(std::string(s));
  return n >= 1 && n <= 230 ? n : -1;
}

// Text and integer constants of a setting that do not depend on the cell: computed once per setting.
struct SettingConstants {
  std::string geometric_symbol;
  std::string point_group_hm;
  CrystalSystem crystal_system;
  Op cob;                                    // x_set = Q x_ref + q
  detail::GeneratorRule rule;                // words over {a, b, c}, p and q
  double want_ab, want_bc;                   // cos(pi/p), cos(pi/q): the characteristic vectors' angles
  detail::CharacteristicRows vectors;        // the row's characteristic vectors in the setting: Q^-T h, Q u
  std::string point_group_geometric;         // TypeRow::pg_geometric
  std::vector<ga::Vec3> translations;        // each word's translator, fractional in the setting
  std::vector<Op> centring_ops;              // the centring translations as ops (identity included)
  std::vector<ga::Vec3> centring_frac;       // the centring vectors other than 0, as fractions
  ga::Vec3 invariant_point;                  // fractional: the point the characteristic planes pass through
  std::vector<std::string> generator_names;  // the words', then the centring translators'
  Cell cell;                                 // default_cell()
  // the default cell's geometry, as make_space_group(h, cell) computes it for any cell
  ga::Mat3 basis, basis_inv;                       // cell_basis(cell) and its inverse
  std::array<ga::Vec3, 3> characteristic_vectors;  // Cartesian unit vectors of `vectors` in that basis
};

std::string compute_geometric_symbol(int hall_number) {
  const detail::SettingRow& s = row_of(hall_number);
  const detail::TypeRow& t = detail::type_row(s.number);
  const Op cob = detail::change_of_basis(s);
  const std::string pg = t.pg_geometric;
  std::string sym = std::string(1, s.hm[0]) + pg;
  if (orientation_matters(pg)) sym += " a" + detail::vector_text(t.vec[0], cob.rot);
  const detail::GeneratorRule rule = detail::generator_rule(pg);
  std::string gens;
  bool translated = false;
  for (std::size_t g = 0; g < rule.words.size(); ++g) {
    IVec3 tr = mul(cob.rot, t.trans[g]);
    gens += (g ? "," : "") + rule.words[g];
    if (!is_zero(tr)) gens += "T" + detail::fraction_vector(tr), translated = true;
  }
  if (translated) sym += " {" + gens + "}";
  IVec3 o = mul(cob.rot, t.point);
  for (int i = 0; i < 3; ++i) o[i] = modulo24(o[i] + cob.tran[i]);
  if (!is_zero(o)) sym += " @" + detail::fraction_vector(o);
  if (*s.choice) sym += std::string(" :") + s.choice;
  return sym;
}

SettingConstants make_constants(int h) {
  const detail::SettingRow& s = row_of(h);
  const detail::TypeRow& t = detail::type_row(s.number);
  SettingConstants c;
  c.geometric_symbol = compute_geometric_symbol(h);
  c.point_group_hm = point_group_hm_of_geometric(t.pg_geometric);
  c.crystal_system = crystal_system_of(s.number);
  c.cob = detail::change_of_basis(s);
  c.rule = detail::generator_rule(t.pg_geometric);
  const ga::Mat3 q = detail::to_mat3(c.cob.rot), q_inv_t = ga::transpose(ga::inverse(q));
  for (int n = 0; n < 3; ++n) {  // (hkl) transforms with Q^-T, [uvw] with Q
    const detail::VecRow& r = t.vec[n];
    const ga::Vec3 x{double(r.i), double(r.j), double(r.k)};
    c.vectors.kind[n] = r.kind;
    c.vectors.vec[n] = ga::mul(r.kind == 'h' ? q_inv_t : q, x);
  }
  c.want_ab = std::cos(M_PI / c.rule.p);
  c.want_bc = std::cos(M_PI / c.rule.q);
  for (std::size_t k = 0; k < c.rule.words.size(); ++k) {
    const IVec3 tr = mul(c.cob.rot, t.trans[k]);
    c.translations.push_back(fractional(tr));
    c.generator_names.push_back(c.rule.words[k] + (is_zero(tr) ? "" : " T" + detail::fraction_vector(tr)));
  }
  for (const IVec3& cv : centring_of(s.hall)) {
    c.centring_ops.push_back(Op::translation(cv));
    if (is_zero(cv)) continue;
    c.centring_frac.push_back(fractional(cv));
    c.generator_names.push_back("T" + detail::fraction_vector(cv));
  }
  c.point_group_geometric = t.pg_geometric;
  const IVec3 o = mul(c.cob.rot, t.point);
  c.invariant_point = fractional(
      {modulo24(o[0] + c.cob.tran[0]), modulo24(o[1] + c.cob.tran[1]), modulo24(o[2] + c.cob.tran[2])});
  c.cell = default_cell(h);
  c.basis = cell_basis(c.cell);
  c.basis_inv = ga::inverse(c.basis);
  c.characteristic_vectors = detail::characteristic_vectors(c.vectors, c.basis, c.basis_inv);
  return c;
}

// Each setting's constants are made when first asked for (one export needs one setting's) and kept for the
// process's life.
const SettingConstants& constants_of(int hall_number) {
  row_of(hall_number);  // range check
  static std::once_flag once[530];
  static const SettingConstants* table[530] = {};
  std::call_once(once[hall_number - 1], [hall_number] {
    table[hall_number - 1] = new SettingConstants(make_constants(hall_number));
  });
  return *table[hall_number - 1];
}

}  // namespace

const std::vector<Setting>& all_settings() {
  static const std::vector<Setting> settings = [] {
    std::vector<Setting> v;
    for (const detail::SettingRow& r : detail::setting_rows())
      v.push_back({r.number, r.hall_number, r.hm, r.hm_full, r.hall, r.choice});
    return v;
  }();
  return settings;
}

int standard_hall_number(int number) {
  return detail::type_row(number).ref_hall;
}

int find_hall_number(std::string_view spec) {
  const std::string text = collapse(spec);
  if (text.empty()) unknown(spec, " (empty)");
  if (int n = parse_number(text); n != 0) {
    if (n < 0) unknown(spec, " (numbers run from 1 to 230)");
    return standard_hall_number(n);
  }
  const NameMaps& m = name_maps();
  // A Hall symbol first: squashing blanks would read the Hall symbol "P 4 2" (P 4 2 2) as the H-M symbol
  // P4_2.
  if (auto it = m.hall.find(text); it != m.hall.end()) return it->second;
  const std::string sq = squash(text);
  if (auto it = m.hm.find(sq); it != m.hm.end()) return it->second;
  if (!sq.empty() &&
      std::islower(static_cast<unsigned char>(sq[0]))) {  // "pnma", "fd-3m": the lattice letter
    std::string up = sq;
    up[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(up[0])));
    if (auto it = m.hm.find(up); it != m.hm.end()) return it->second;
  }
  std::string geo = sq.rfind("geo:", 0) == 0 ? sq.substr(4) : sq;  // "geo:" forces the geometric reading
  if (auto it = m.geometric.find(geo); it != m.geometric.end()) return it->second;
  if (auto colon = text.rfind(':'); colon != std::string::npos) {  // "227:1", "Fd-3m:1", "R 3:R", "14:b2"
    std::string left = text.substr(0, colon), choice = squash(text.substr(colon + 1));
    int n = parse_number(collapse(left));
    if (n < 0) unknown(spec, " (numbers run from 1 to 230)");
    if (n == 0) {
      auto it = m.hm.find(squash(left));
      if (it == m.hm.end()) unknown(spec, "");
      n = row_of(it->second).number;
    }
    std::string have;
    for (const detail::SettingRow& r : detail::setting_rows()) {
      if (r.number != n) continue;
      if (squash(r.choice) == choice && *r.choice) return r.hall_number;
      if (*r.choice) have += std::string(have.empty() ? "" : ", ") + r.choice;
    }
    unknown(spec, have.empty() ? " (type " + std::to_string(n) + " has one setting only)"
                               : " (settings of type " + std::to_string(n) + ": " + have + ")");
  }
  unknown(spec, "");
}

std::string geometric_symbol(int hall_number) {
  return constants_of(hall_number).geometric_symbol;
}

std::vector<Operation> close_versors(const std::vector<ga::Versor>& generators, const ga::Mat3& basis,
                                     std::size_t max_order) {
  if (generators.size() > 8) throw std::invalid_argument("closure: more than 8 generators");
  ga::EuclideanVersor gens[8];
  for (std::size_t k = 0; k < generators.size(); ++k)
    gens[k] = ga::normalized(ga::euclidean_versor(generators[k]));
  return detail::close_group(std::span<const ga::EuclideanVersor>(gens, generators.size()), basis,
                             ga::inverse(basis), max_order);
}

namespace {
// The group of the setting (its constants k) in a cell of basis B (B^-1 given) with the row's characteristic
// vectors in it.
SpaceGroup make_space_group(int hall_number, const SettingConstants& k, const Cell& cell,
                            const ga::Mat3& basis, const ga::Mat3& binv,
                            const std::array<ga::Vec3, 3>& characteristic_vectors) {
  const detail::SettingRow& s = row_of(hall_number);
  SpaceGroup g;  // (not an aggregate initialisation: GCC zero-fills the whole group before it)
  g.setting = all_settings()[hall_number - 1];
  g.geometric_symbol = k.geometric_symbol;
  g.crystal_system = k.crystal_system;
  g.lattice = s.hm[0];
  g.point_group_geometric = k.point_group_geometric;
  g.point_group_hm = k.point_group_hm;
  g.cell = cell;
  g.basis = basis;
  g.characteristic_vectors = characteristic_vectors;
  g.invariant_point = k.invariant_point;
  g.centring = k.centring_ops;

  // The row is expressed in the reference setting; x_set = Q x_ref + q. Its characteristic vectors, written
  // in the setting once (SettingConstants::vectors), and its invariant point give the versors in the
  // setting's Cartesian frame directly.
  // (read from the arguments and constants, not back from g's fields just stored)
  const ga::Vec3 through = ga::mul(basis, k.invariant_point);

  detail::Uninitialized<ga::EuclideanVersor, 8>
      versors;  // the words' versors, then the centring translators (<= 3 + 3)
  std::size_t n = 0;
  try {
    // the cell must have the metric the characteristic vectors need: angle(a,b) = pi/p, angle(b,c) = pi/q,
    // angle(a,c) = pi/2 (for one-digit symbols c is only kept perpendicular to a and b)
    const auto& v = characteristic_vectors;
    const double want[3] = {k.want_ab, k.rule.p == 1 ? -ga::dot(v[0], v[2]) : k.want_bc, 0};
    const double have[3] = {ga::dot(v[0], v[1]), ga::dot(v[1], v[2]), ga::dot(v[0], v[2])};
    for (int i = 0; i < 3; ++i)
      if (std::abs(want[i] - have[i]) > 1e-7)
        throw std::runtime_error("the characteristic vectors' angles differ");
    for (std::size_t w = 0; w < k.rule.words.size(); ++w)
      detail::word_versor(k.rule.words[w], v, through, ga::mul(basis, k.translations[w]), versors[n++]);
    for (const ga::Vec3& c : k.centring_frac) versors[n++] = ga::euclidean_translator(ga::mul(basis, c));
    detail::Uninitialized<Op, 8> ops;
    detail::close_group(std::span<const ga::EuclideanVersor>(versors.data(), n), basis, binv, 192, ops.data(),
                        g.operations);
    g.generators.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
      g.generators.push_back(
          {k.generator_names[i], ops[i], versors[i]});  // (no emplace: clang 14 lacks P0960)
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument("cell '" + std::to_string(cell.a) + " " + std::to_string(cell.b) + " " +
                                std::to_string(cell.c) + " " + std::to_string(cell.alpha) + " " +
                                std::to_string(cell.beta) + " " + std::to_string(cell.gamma) +
                                "' does not have the symmetry of " + s.hm + " (" + e.what() + ")");
  }
  return g;
}
}  // namespace

SpaceGroup make_space_group(int hall_number) {
  const SettingConstants& k = constants_of(hall_number);
  return make_space_group(hall_number, k, k.cell, k.basis, k.basis_inv, k.characteristic_vectors);
}

SpaceGroup make_space_group(int hall_number, const Cell& cell) {
  const SettingConstants& k = constants_of(hall_number);
  const ga::Mat3 basis = cell_basis(cell), binv = ga::inverse(basis);
  return make_space_group(hall_number, k, cell, basis, binv,
                          detail::characteristic_vectors(k.vectors, basis, binv));
}

}  // namespace sgv
