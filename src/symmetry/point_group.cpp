// The 32 point groups and the 10 plane point groups from characteristic vectors (seed Tables 1 and 2).
#include "sgv/symmetry/point_group.hpp"

#include <cctype>
#include <stdexcept>

#include "tables.hpp"

namespace sgv {

namespace {

// The 32 classes: spglib's spelling, geometric symbol (reference/geometric-symbols.md) and the space-group
// type whose lattice orientation a, b, c are taken from.
struct ClassRow {
  const char* hm;
  const char* geometric;
  int number;
};
const ClassRow kClasses[32] = {
    {"1", "1~", 1},       {"-1", "(22)~", 2},   {"2", "2~", 3},       {"m", "1", 6},
    {"2/m", "2~2", 10},   {"222", "2~2~", 16},  {"mm2", "2", 25},     {"mmm", "22", 47},
    {"4", "4~", 75},      {"-4", "(42)~", 81},  {"4/m", "4~2", 83},   {"422", "4~2~", 89},
    {"4mm", "4", 99},     {"-42m", "42~", 111}, {"4/mmm", "42", 123}, {"3", "3~", 143},
    {"-3", "(62)~", 147}, {"32", "3~2~", 150},  {"3m", "3", 156},     {"-3m", "62~", 164},
    {"6", "6~", 168},     {"-6", "3~2", 174},   {"6/m", "6~2", 175},  {"622", "6~2~", 177},
    {"6mm", "6", 183},    {"-6m2", "32", 187},  {"6/mmm", "62", 191}, {"23", "3~3~", 195},
    {"m-3", "43~", 200},  {"432", "4~3~", 207}, {"-43m", "33", 215},  {"m-3m", "43", 221},
};

// Other spellings: orientation variants (their own representative) and full / old symbols.
struct Alias {
  const char* name;
  const char* hm;  // the name kept in PointGroup::hm
  int number;
};
const Alias kAliases[] = {
    {"-4m2", "-4m2", 115},    {"321", "321", 150},         {"312", "312", 149},   {"3m1", "3m1", 156},
    {"31m", "31m", 157},      {"-3m1", "-3m1", 164},       {"-31m", "-31m", 162}, {"-62m", "-62m", 189},
    {"2/m2/m2/m", "mmm", 47}, {"4/m2/m2/m", "4/mmm", 123}, {"-32/m", "-3m", 164}, {"-32/m1", "-3m1", 164},
    {"-312/m", "-31m", 162},  {"6/m2/m2/m", "6/mmm", 191}, {"2/m-3", "m-3", 200}, {"4/m-32/m", "m-3m", 221},
    {"m3", "m-3", 200},       {"m3m", "m-3m", 221},        {"2mm", "mm2", 25},    {"m2m", "mm2", 25},
    {"112", "2", 3},
};

std::string squash(std::string_view s) {
  std::string r;
  for (char c : s)
    if (!std::isspace(static_cast<unsigned char>(c))) r += c;
  return r;
}

// The generator rule's versors through the origin, closed in `basis` (at most 3 words).
std::vector<Operation> close_rule(const std::string& geometric, const std::array<ga::Vec3, 3>& v,
                                  const ga::Mat3& basis, std::size_t max_order) {
  ga::EuclideanVersor gens[3];
  std::size_t n = 0;
  for (const std::string& w : detail::generator_rule(geometric).words)
    gens[n++] = ga::normalized(detail::word_versor(w, v, {0, 0, 0}, {0, 0, 0}));
  return detail::close_group(std::span<const ga::EuclideanVersor>(gens, n), basis, ga::inverse(basis),
                             max_order);
}

}  // namespace

const std::vector<std::string>& point_group_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const ClassRow& c : kClasses) v.push_back(c.hm);
    return v;
  }();
  return names;
}

std::string point_group_hm_of_geometric(std::string_view g) {
  for (const ClassRow& c : kClasses)
    if (g == c.geometric) return c.hm;
  throw std::invalid_argument("unknown geometric point-group symbol '" + std::string(g) +
                              "': expected one of the 32, e.g. 43, 4~3~, (42)~, 1~");
}

PointGroup make_point_group(std::string_view name) {
  const std::string key = squash(name);
  PointGroup pg;
  int number = 0;
  // HM first: the geometric symbols 1, 2, 3, 4, 6 (of m, mm2, 3m, 4mm, 6mm) are also HM symbols; "geo:"
  // forces the geometric reading
  const bool geo = key.rfind("geo:", 0) == 0;
  for (const ClassRow& c : kClasses)
    if (!geo && key == c.hm) number = c.number, pg.hm = c.hm;
  for (const Alias& a : kAliases)
    if (!geo && key == a.name) number = a.number, pg.hm = a.hm;
  for (const ClassRow& c : kClasses)
    if (!number && key.substr(geo ? 4 : 0) == c.geometric) number = c.number, pg.hm = c.hm;
  if (!number)
    throw std::invalid_argument(
        "unknown point group '" + std::string(name) +
        "': expected one of the 32 classes (1, -1, 2, m, 2/m, ..., -42m, -4m2, ..., m-3m) or "
        "a geometric symbol (43, 4~3~, (42)~, 1~)");
  const detail::TypeRow& t = detail::type_row(number);
  pg.geometric_symbol = t.pg_geometric;
  for (int i = 0; i < 32; ++i)
    if (t.pg_geometric == std::string_view(kClasses[i].geometric)) pg.number = i + 1;
  pg.crystal_system = crystal_system_of(number);
  pg.representative_number = number;
  pg.cell = reference_cell(pg.crystal_system);
  pg.basis = cell_basis(pg.cell);
  pg.characteristic_vectors = detail::characteristic_vectors(t, pg.basis);
  pg.generators = detail::generator_rule(t.pg_geometric).words;
  pg.operations = close_rule(t.pg_geometric, pg.characteristic_vectors, pg.basis, 48);
  pg.order = static_cast<int>(pg.operations.size());
  return pg;
}

namespace {
// Seed Table 1 with the plane group whose row supplies a, b (plane_group_table.inc, 1-based).
struct PlaneClassRow {
  const char* hm;
  const char* alias;
  const char* geometric;
  int plane_group;
};
const PlaneClassRow kPlaneClasses[10] = {
    {"1", "1", "1~", 1},  {"2", "2", "2~", 2},    {"m", "m", "1", 3},   {"2mm", "mm", "2", 6},
    {"3", "3", "3~", 13}, {"3m", "3m1", "3", 14}, {"4", "4", "4~", 10}, {"4mm", "4m", "4", 11},
    {"6", "6", "6~", 16}, {"6mm", "6m", "6", 17},
};
}  // namespace

const std::vector<std::string>& plane_point_group_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const PlaneClassRow& c : kPlaneClasses) v.push_back(c.hm);
    return v;
  }();
  return names;
}

Cell plane_cell(int space_group_number);  // plane_group.cpp

PlanePointGroup make_plane_point_group(std::string_view name) {
  const std::string key = squash(name);
  const PlaneClassRow* row = nullptr;
  // HM first: "3" and "4" and "6" are also geometric symbols (of 3m, 4mm, 6mm); a trailing "~" is geometric
  for (const PlaneClassRow& c : kPlaneClasses)
    if (key == c.hm || key == c.alias) row = &c;
  if (!row)
    for (const PlaneClassRow& c : kPlaneClasses)
      if (key == c.geometric) row = &c;
  if (!row)
    throw std::invalid_argument(
        "unknown plane point group '" + std::string(name) +
        "': expected 1, 2, m, mm, 3, 3m, 4, 4m, 6, 6m or a geometric symbol (1~ ... 6~)");
  const detail::TypeRow& t = detail::plane_rows()[row->plane_group - 1];
  PlanePointGroup pg;
  pg.hm = row->hm;
  pg.geometric_symbol = row->geometric;
  pg.cell = plane_cell(t.number);
  pg.basis = cell_basis(pg.cell);
  auto v = detail::characteristic_vectors(t, pg.basis);
  pg.characteristic_vectors = {v[0], v[1]};
  pg.operations = close_rule(t.pg_geometric, v, pg.basis, 12);
  pg.order = static_cast<int>(pg.operations.size());
  return pg;
}

}  // namespace sgv
