// CIF reading with gemmi's CIF parser (gemmi/cif.hpp): cell, atom sites and symmetry of one data block. The
// operation loop is read here (gemmi 0.5.7's small-structure reader ignores it and knows only the name).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <gemmi/cif.hpp>
#include <gemmi/numb.hpp>
#include <map>
#include <sstream>
#include <stdexcept>

#include "sgv/ga/linalg.hpp"
#include "sgv/structure/identify.hpp"
#include "sgv/structure/periodic_table.hpp"
#include "sgv/structure/structure.hpp"
#include "sgv/structure/versor_group.hpp"

namespace sgv {

void expand_structure(Structure& s);  // expand.cpp

namespace {

namespace cif = gemmi::cif;

// Where a value came from, for messages "FILE:LINE: ...".
struct Source {
  std::string name;
  std::vector<std::string> lines;
  std::string at(int line) const { return line > 0 ? name + ":" + std::to_string(line) + ": " : name + ": "; }
};

int number_of(int hall_number) {
  return all_settings().at(hall_number - 1).number;
}

std::string first_line(const std::string& s) {
  auto nl = s.find('\n');
  return nl == std::string::npos ? s : s.substr(0, nl);
}

std::string shorten(const std::string& s) {
  return s.size() > 40 ? s.substr(0, 37) + "..." : s;
}

const cif::Item* find_pair_item(const cif::Block& b, std::initializer_list<const char*> tags,
                                std::string* tag_used) {
  for (const char* t : tags)
    if (const cif::Item* it = b.find_pair_item(t)) {
      if (tag_used) *tag_used = t;
      return it;
    }
  return nullptr;
}

// Tags given more than once in a block (CIF forbids it; AMCSD files repeat _chemical_formula_sum): all but
// the last occurrence are removed, with one warning per tag naming its lines.
void drop_duplicate_tags(cif::Block& b, const Source& src, std::vector<std::string>& warnings) {
  std::vector<std::string> order;                 // duplicated tags, as first written
  std::map<std::string, std::vector<int>> lines;  // lower-case tag -> lines of the removed occurrences
  std::map<std::string, int> last_line;
  for (bool removed = true; removed;) {
    removed = false;
    std::map<std::string, std::pair<size_t, int>> seen;  // tag -> (item, column or -1 for a pair)
    for (size_t i = 0; i < b.items.size() && !removed; ++i) {
      cif::Item& item = b.items[i];
      std::vector<std::string> tags;
      if (item.type == cif::ItemType::Pair) tags.push_back(item.pair[0]);
      if (item.type == cif::ItemType::Loop) tags = item.loop.tags;
      for (size_t k = 0; k < tags.size() && !removed; ++k) {
        std::string lc = gemmi::to_lower(tags[k]);
        auto [it, fresh] =
            seen.emplace(lc, std::make_pair(i, item.type == cif::ItemType::Pair ? -1 : int(k)));
        if (fresh) continue;
        cif::Item& earlier = b.items[it->second.first];
        if (!lines.count(lc)) order.push_back(tags[k]);
        lines[lc].push_back(earlier.line_number);
        last_line[lc] = item.line_number;
        int col = it->second.second;
        if (col < 0 || earlier.loop.tags.size() == 1) {
          earlier.erase();
        } else {
          cif::Loop& loop = earlier.loop;
          size_t w = loop.width();
          std::vector<std::string> kept;
          for (size_t v = 0; v < loop.values.size(); ++v)
            if (v % w != size_t(col)) kept.push_back(std::move(loop.values[v]));
          loop.values = std::move(kept);
          loop.tags.erase(loop.tags.begin() + col);
        }
        removed = true;
      }
    }
  }
  for (const std::string& tag : order) {
    std::string lc = gemmi::to_lower(tag), at;
    for (int l : lines[lc]) at += (at.empty() ? "" : ", ") + std::to_string(l);
    const std::string* v = b.find_value(tag);
    warnings.push_back(src.at(last_line[lc]) + "duplicate tag " + tag + " (also at line" +
                       (lines[lc].size() > 1 ? "s " : " ") + at + "); the last value" +
                       (v ? " '" + shorten(cif::as_string(*v)) + "'" : "") + " is taken");
  }
}

// The value of one of `tags`, written as a pair or as a loop of one row ("loop_ _cell_angle_beta 91.0");
// nullptr when absent. A loop of several rows is refused: the tag has one value per block.
const std::string* find_single_value(cif::Block& b, const Source& src,
                                     std::initializer_list<const char*> tags, std::string* tag_used,
                                     int* line) {
  for (const char* t : tags) {
    cif::Column col = b.find_values(t);
    if (!col.item()) continue;
    *tag_used = t;
    *line = col.item()->line_number;
    if (col.length() != 1)
      throw std::invalid_argument(src.at(*line) + t + " has " + std::to_string(col.length()) +
                                  " values in a loop; one is expected");
    return &col[0];
  }
  return nullptr;
}

// A numeric value with an optional standard uncertainty, "5.431(2)".
double number(const Source& src, int line, const std::string& tag, const std::string& raw) {
  std::string v = cif::as_string(raw);
  double d = v.empty() ? NAN : cif::as_number(v);
  if (!std::isfinite(d))
    throw std::invalid_argument(src.at(line) + tag + " '" + shorten(v) + "' is not a number");
  return d;
}

// Line of the row of a loop that starts with `first_value`, searched from the loop's first line.
int row_line(const Source& src, int loop_line, int after_line, const std::string& first_value) {
  int start = std::max(loop_line, after_line + 1);
  for (int l = start; l >= 1 && l <= static_cast<int>(src.lines.size()); ++l) {
    std::istringstream in(src.lines[l - 1]);
    std::string tok;
    if (in >> tok && cif::as_string(tok) == first_value) return l;
  }
  return loop_line;
}

constexpr double kMinCellLength = 0.1, kMaxCellLength = 1e5;  // angstrom

Cell read_cell(cif::Block& b, const Source& src, std::vector<std::string>& warnings) {
  Cell c;
  double* fields[6] = {&c.a, &c.b, &c.c, &c.alpha, &c.beta, &c.gamma};
  const char* names[6][2] = {
      {"_cell_length_a", "_cell.length_a"},     {"_cell_length_b", "_cell.length_b"},
      {"_cell_length_c", "_cell.length_c"},     {"_cell_angle_alpha", "_cell.angle_alpha"},
      {"_cell_angle_beta", "_cell.angle_beta"}, {"_cell_angle_gamma", "_cell.angle_gamma"}};
  for (int k = 0; k < 6; ++k) {
    std::string tag;
    int line = 0;
    const std::string* raw = find_single_value(b, src, {names[k][0], names[k][1]}, &tag, &line);
    if (!raw || cif::is_null(*raw)) {
      if (k < 3)
        throw std::invalid_argument(src.at(0) + "no cell: " + names[k][0] + " is missing in data_" + b.name);
      warnings.push_back(std::string(names[k][0]) + " is missing; taken as 90 degrees");
      *fields[k] = 90;
      continue;
    }
    double v = number(src, line, tag, *raw);
    if (k < 3 && !(v > 0))
      throw std::invalid_argument(src.at(line) + tag + " " + cif::as_string(*raw) + " is not positive");
    // Beyond any crystal (and where the metric's products overflow): refuse rather than draw nonsense.
    if (k < 3 && !(v >= kMinCellLength && v <= kMaxCellLength))
      throw std::invalid_argument(src.at(line) + tag + " " + cif::as_string(*raw) +
                                  " angstrom is outside 0.1..100000 angstrom");
    if (k >= 3 && !(v > 0 && v < 180))
      throw std::invalid_argument(src.at(line) + tag + " " + cif::as_string(*raw) +
                                  " is not an angle between 0 and 180 degrees");
    *fields[k] = v;
  }
  const double d2r = M_PI / 180;
  double ca = std::cos(c.alpha * d2r), cb = std::cos(c.beta * d2r), cg = std::cos(c.gamma * d2r);
  double v2 = 1 - ca * ca - cb * cb - cg * cg + 2 * ca * cb * cg;
  if (!(v2 > 1e-6))
    throw std::invalid_argument(src.at(0) + "the cell angles " + std::to_string(c.alpha) + ", " +
                                std::to_string(c.beta) + ", " + std::to_string(c.gamma) + " give no cell");
  return c;
}

// Fractional coordinates within 1e-4 of a multiple of 1/24 are that fraction: 0.3333 -> 1/3, 0.1667 -> 1/6
// (four-decimal CIFs), so that special positions are exact.
double snap24(double x) {
  double k = std::round(x * kDen);
  return std::abs(x * kDen - k) < kDen * 1e-4 ? k / kDen : x;
}

// The largest fraction of a mixed site, the first written of equals.
const MixtureComponent& majority(const std::vector<MixtureComponent>& m) {
  size_t best = 0;
  for (size_t i = 1; i < m.size(); ++i)
    if (m[i].fraction > m[best].fraction + 1e-9) best = i;
  return m[best];
}

std::vector<AtomSite> read_sites(cif::Block& b, const Source& src, std::vector<std::string>& skipped) {
  cif::Table t =
      b.find("_atom_site_", {"fract_x", "fract_y", "fract_z", "?label", "?type_symbol", "?occupancy"});
  if (!t.ok() || t.length() == 0)
    throw std::invalid_argument(src.at(0) + "no atoms: data_" + b.name + " has no _atom_site_fract_x/y/z");
  int loop_line = t.loop_item ? t.loop_item->line_number : 0;
  std::vector<AtomSite> sites;
  std::string first_skipped;
  int last = 0;
  for (size_t r = 0; r < t.length(); ++r) {
    auto row = t[static_cast<int>(r)];
    AtomSite a;
    a.label = row.has2(3) ? row.str(3) : "";
    std::string first = cif::as_string(row.at(0));
    if (t.loop_item) {
      const auto& loop = t.loop_item->loop;
      first = cif::as_string(loop.values[r * loop.width()]);
    }
    a.line = t.loop_item ? row_line(src, loop_line, last, first) : 0;
    if (a.line > 0 && a.line != loop_line) last = a.line;
    if (!t.loop_item) {
      if (const cif::Item* it = b.find_pair_item("_atom_site_fract_x")) a.line = it->line_number;
    }
    const char* axes[3] = {"_atom_site_fract_x", "_atom_site_fract_y", "_atom_site_fract_z"};
    // A coordinate written '?' (unknown) or '.' (inapplicable): the site has no position and is left out,
    // with a warning naming it (hydrogens not located, dummy atoms); the others are drawn.
    int unknown = -1;
    for (int i = 2; i >= 0; --i)
      if (!row.has2(i)) unknown = i;
    if (unknown >= 0) {
      skipped.push_back(
          src.at(a.line) + "atom '" + (a.label.empty() ? "#" + std::to_string(r + 1) : shorten(a.label)) +
          "': " + axes[unknown] + " is '" + row[unknown] + "' (no value); the site is left out");
      if (first_skipped.empty()) first_skipped = skipped.back();
      continue;
    }
    for (int i = 0; i < 3; ++i)
      a.fract[i] = snap24(number(src, a.line, std::string(axes[i]) + " of " + a.label, row[i]));
    a.occupancy = 1;
    if (row.has2(5)) {
      a.occupancy = number(src, a.line, "_atom_site_occupancy of " + a.label, row[5]);
      if (!(a.occupancy > 0 && a.occupancy <= 1 + 1e-3))
        throw std::invalid_argument(src.at(a.line) + "atom " + a.label + ": occupancy " + row.str(5) +
                                    " is not in (0, 1]");
    }
    // Without a type symbol the label must be an element symbol and a non-letter ("Si1", "O2a"): "Wat",
    // "T1(o)", "M2" are names, not elements. A type symbol is an element symbol with an optional charge, or
    // a mixture ("0.75Si + 0.25Al", drawn as its majority element); else the label must say the element.
    a.type_symbol = row.has2(4) ? row.str(4) : a.label;
    if (row.has2(4)) {
      a.mixture = parse_mixture(a.type_symbol);
      a.z = a.mixture.empty() ? element_of_type_symbol(a.type_symbol) : majority(a.mixture).z;
      if (a.z == 0) a.z = element_of_label(a.label);  // e.g. type "X", label "O1"
      if (a.z == 0)
        throw std::invalid_argument(src.at(a.line) + "atom '" + shorten(a.label) + "': unknown element '" +
                                    shorten(a.type_symbol) +
                                    "': the type symbol is not an element symbol (O2-, Fe3+) nor a mixture "
                                    "(0.75Si + 0.25Al), and the label is not an element symbol either");
    } else {
      a.z = element_of_label(a.label);
      if (a.z == 0)
        throw std::invalid_argument(src.at(a.line) + "atom '" + shorten(a.label) +
                                    "': unknown element: the label is not an element symbol followed by a "
                                    "non-letter (Si1, O2a) and the site has no _atom_site_type_symbol");
    }
    a.element = element(a.z).symbol;
    if (a.label.empty()) a.label = a.element + std::to_string(r + 1);
    sites.push_back(std::move(a));
  }
  if (sites.empty())
    throw std::invalid_argument(first_skipped + "; no site of data_" + b.name + " has a position");
  return sites;
}

// The tags a title names the structure with (StructureAbout).
StructureAbout read_about(const cif::Block& b) {
  auto value = [&](std::initializer_list<const char*> tags) {
    for (const char* t : tags)
      if (const std::string* v = b.find_value(t); v && !cif::is_null(*v)) return cif::as_string(*v);
    return std::string();
  };
  StructureAbout a;
  a.mineral_name = value({"_chemical_name_mineral", "_chemical_name.mineral"});
  a.common_name = value({"_chemical_name_common", "_chemical_name.common"});
  a.systematic_name = value({"_chemical_name_systematic", "_chemical_name.systematic"});
  a.formula_sum = value({"_chemical_formula_sum", "_chemical_formula.sum"});
  const std::string z = value({"_cell_formula_units_Z", "_cell.formula_units_Z"});
  if (!z.empty() && std::all_of(z.begin(), z.end(), [](char c) { return c >= '0' && c <= '9'; }) &&
      z.size() < 6)
    a.z = std::stoi(z);
  a.doi = value({"_journal_paper_doi", "_journal.paper_doi", "_citation_doi", "_citation.doi"});
  // "_cod_database_code 1526860" -> "COD 1526860"; "_database_code_ICSD 56291" -> "ICSD 56291".
  for (const cif::Item& item : b.items) {
    if (item.type != cif::ItemType::Pair || cif::is_null(item.pair[1])) continue;
    std::string tag = gemmi::to_lower(item.pair[0]), db;
    if (tag == "_cod_database_code")
      db = "COD";
    else if (gemmi::starts_with(tag, "_database_code_"))
      db = gemmi::to_upper(tag.substr(15));
    else
      continue;
    a.database += (a.database.empty() ? "" : ", ") + db + " " + cif::as_string(item.pair[1]);
  }
  return a;
}

// The listed setting of a name as CIFs write it (find_hall_number: H-M with ":1"/":2"/":H"/":R", old
// spellings such as "F d 3 m", Hall symbols); 0 when unknown.
int hall_of_name(const std::string& name) {
  try {
    return find_hall_number(name);
  } catch (const std::invalid_argument&) {
    return 0;
  }
}

// The two listed settings of the type of `h` with `choice` "1" and "2" (or "H" and "R"); 0 when absent.
int setting_with_choice(int h, const std::string& choice) {
  for (const auto& x : all_settings())
    if (x.number == number_of(h) && x.choice == choice) return x.hall_number;
  return 0;
}

// An H-M symbol without ":choice" for a type with two settings of the same axes: rhombohedral types follow
// the cell (hexagonal axes: gamma = 120; rhombohedral: a = b = c, alpha = beta = gamma). Two origin choices
// are decided later from the atoms (choose_origin); origin choice 2 until then.
int unspecified_choice(int h, const Cell& c, const std::string& what, std::vector<std::string>& warnings) {
  auto near = [](double a, double b) { return std::abs(a - b) < 1e-3 * std::max(1.0, std::abs(a)); };
  if (int hex = setting_with_choice(h, "H"), rho = setting_with_choice(h, "R"); hex && rho) {
    if (near(c.gamma, 120) && near(c.alpha, 90) && near(c.beta, 90)) return hex;
    if (near(c.a, c.b) && near(c.b, c.c) && near(c.alpha, c.beta) && near(c.beta, c.gamma)) return rho;
    warnings.push_back(what +
                       ": the cell fits neither hexagonal nor rhombohedral axes; hexagonal axes assumed");
    return hex;
  }
  if (int o2 = setting_with_choice(h, "2")) return o2;
  return h;
}

// An H-M symbol as files write it, with the setting as a suffix: "R -3 c R", "R -3 H", "R -3 m HR" (axes:
// the cell decides, see unspecified_choice), "F d -3 m (origin choice 2)", "F d -3 m Z" / "S" (ICSD:
// origin choice 2 / 1), ":1", ":2", ":H", ":R". The symbol without the suffix, and the origin choice when
// the suffix gives one ("" otherwise).
std::string hm_without_suffix(std::string hm, std::string* choice) {
  choice->clear();
  std::string lc = gemmi::to_lower(hm);
  for (const char* oc : {"(origin choice 1)", "(origin choice 2)", "origin choice 1", "origin choice 2"})
    if (auto p = lc.find(oc); p != std::string::npos) {
      *choice = std::string(1, oc[std::strlen(oc) - (oc[0] == '(' ? 2 : 1)]);
      hm = hm.substr(0, p);
      lc = lc.substr(0, p);
      break;
    }
  auto trim = [](std::string& t) {
    while (!t.empty() &&
           (std::isspace(static_cast<unsigned char>(t.back())) || t.back() == ':' || t.back() == ','))
      t.pop_back();
  };
  trim(hm);
  if (auto colon = hm.rfind(':'); colon != std::string::npos) {
    std::string c = hm.substr(colon + 1);
    while (!c.empty() && std::isspace(static_cast<unsigned char>(c.front()))) c.erase(0, 1);
    if (c == "1" || c == "2") *choice = c;
    hm = hm.substr(0, colon);
    trim(hm);
    return hm;
  }
  // a last word of setting letters after a space: "R -3 c R", "R -3 m HR", "F d -3 m Z"
  if (auto sp = hm.rfind(' '); sp != std::string::npos) {
    std::string w = hm.substr(sp + 1);
    if (w == "H" || w == "R" || w == "HR" || w == "RH" || w == "Z" || w == "S") {
      if (w == "Z") *choice = "2";
      if (w == "S") *choice = "1";
      hm = hm.substr(0, sp);
      trim(hm);
    }
  }
  return hm;
}

// The shortest contact of the expanded cell relative to the sum of the covalent radii (Cordero 2008), over
// pairs of atoms at distinct positions that can be present together (occupancies summing above 1).
struct Contact {
  double ratio = 1e9;  // distance / (r1 + r2)
  double distance = 0;
  std::string pair;  // "C-C"
};

Contact shortest_contact(const Structure& s) {
  Contact best;
  const ga::Mat3 B = cell_basis(s.cell);
  for (size_t i = 0; i < s.atoms.size(); ++i)
    for (size_t j = i + 1; j < s.atoms.size(); ++j) {
      const Atom &a = s.atoms[i], &b = s.atoms[j];
      if (a.position == b.position || a.occupancy + b.occupancy <= 1 + 1e-6) continue;
      ga::Vec3 d{};
      for (int k = 0; k < 3; ++k) d[k] = b.fract[k] - a.fract[k] - std::round(b.fract[k] - a.fract[k]);
      double r = element(a.z).covalent_radius + element(b.z).covalent_radius;
      for (int x = -1; x <= 1; ++x)
        for (int y = -1; y <= 1; ++y)
          for (int z = -1; z <= 1; ++z) {
            ga::Vec3 c = ga::mul(B, ga::Vec3{d[0] + x, d[1] + y, d[2] + z});
            double dist = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
            if (dist / r < best.ratio) {
              best.ratio = dist / r;
              best.distance = dist;
              best.pair = a.element + "-" + b.element;
            }
          }
    }
  return best;
}

// Atoms per element in the cell (occupancies summed) against Z x _chemical_formula_sum ("Al Si2 O6 H"):
// true when every element matches within 2%; false when the formula cannot be read.
bool cell_matches_formula(const Structure& s, double z_units) {
  std::map<std::string, double> want, have;
  std::istringstream in(s.formula);
  for (std::string tok; in >> tok;) {
    size_t k = 0;
    while (k < tok.size() && std::isalpha(static_cast<unsigned char>(tok[k]))) ++k;
    std::string el = tok.substr(0, k);
    if (!element_number(el)) return false;
    double n = 1;
    if (k < tok.size()) {
      char* end = nullptr;
      n = std::strtod(tok.c_str() + k, &end);
      if (*end != '\0' || !(n > 0)) return false;
    }
    want[el] += n * z_units;
  }
  if (want.empty()) return false;
  for (const Atom& a : s.atoms) have[a.element] += a.occupancy;
  if (have.size() != want.size()) return false;
  for (const auto& [el, n] : want)
    if (!(std::abs(have[el] - n) <= 0.02 * n + 0.05)) return false;
  return true;
}

// The group in the file's cell; a cell that misses the symmetry within CIF precision is replaced for the
// versors by the average metric over the point group (G = sum W^T G W / n), with a warning.
SpaceGroup group_in_cell(Structure& s) {
  try {
    return versor_group(s.hall_number, s.cell, s.transform);
  } catch (const std::invalid_argument& e) {
    const Cell c = symmetrised_cell(s.ops, s.cell);
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "the versor group is built in the symmetrised cell %.6g %.6g %.6g %.6g %.6g %.6g", c.a, c.b,
                  c.c, c.alpha, c.beta, c.gamma);
    // one line per problem: extend the metric warning when there is one
    if (!s.warnings.empty() && s.warnings.back().find("does not have the symmetry") != std::string::npos)
      s.warnings.back() += std::string("; ") + buf;
    else
      s.warnings.push_back(s.path + ": " + buf + " (" + first_line(e.what()) + ")");
    return versor_group(s.hall_number, c, s.transform);
  }
}

// The operations of the first of `tags` present: "x,y,z" or, when `magnetic`, "x,y,z,+1" (the time
// reversal, +1 or -1, into `time_reversal`). False when no tag is present.
bool read_operations(cif::Block& b, const Source& src, std::initializer_list<const char*> tags, bool magnetic,
                     std::vector<Op>& ops, std::vector<int>& time_reversal, int* loop_line) {
  for (const char* tag : tags) {
    cif::Column col = b.find_values(tag);
    if (!col.item()) continue;
    *loop_line = col.item()->line_number;
    const int last = 0;
    for (const std::string& raw : col) {
      std::string v = cif::as_string(raw);
      auto where = [&] {
        int line = *loop_line;
        for (int l = std::max(*loop_line, last + 1); l <= static_cast<int>(src.lines.size()); ++l)
          if (src.lines[l - 1].find(v) != std::string::npos) return l;
        return line;
      };
      std::string xyz = v;
      int theta = 1;
      if (magnetic) {
        auto comma = v.rfind(',');
        std::string t = comma == std::string::npos ? "" : v.substr(comma + 1);
        t.erase(std::remove_if(t.begin(), t.end(), [](unsigned char c) { return std::isspace(c); }), t.end());
        if (t != "1" && t != "+1" && t != "-1")
          throw std::invalid_argument(src.at(where()) + tag + " '" + shorten(v) +
                                      "' does not end in the time reversal ,+1 or ,-1");
        theta = t == "-1" ? -1 : 1;
        xyz = v.substr(0, comma);
      }
      try {
        ops.push_back(parse_triplet(xyz));
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(src.at(where()) + first_line(e.what()));
      }
      time_reversal.push_back(theta);
    }
    return true;
  }
  return false;
}

// Magnetic moments (_atom_site_moment.label with .crystalaxis_x/y/z, or the same with "_" for "."), in
// Bohr magnetons along the unit vectors of a, b, c, onto the sites of the same label; the number read.
int read_moments(cif::Block& b, const Source& src, std::vector<AtomSite>& sites,
                 std::vector<std::string>& warnings) {
  int n = 0;
  for (const char* prefix : {"_atom_site_moment.", "_atom_site_moment_"}) {
    cif::Table t = b.find(prefix, {"label", "crystalaxis_x", "crystalaxis_y", "crystalaxis_z"});
    if (!t.ok()) continue;
    for (size_t r = 0; r < t.length(); ++r) {
      auto row = t[static_cast<int>(r)];
      std::string label = row.str(0);
      auto site =
          std::find_if(sites.begin(), sites.end(), [&](const AtomSite& a) { return a.label == label; });
      if (site == sites.end()) {  // a moment of a site left out, or of none
        const int line = row_line(src, t.loop_item ? t.loop_item->line_number : 0, 0, label);
        warnings.push_back(src.at(line) + "a moment for '" + shorten(label) +
                           "', which is not in the atom-site loop; ignored");
        continue;
      }
      for (int i = 0; i < 3; ++i)
        site->moment[i] =
            row.has2(i + 1)
                ? number(src, site->line, std::string(prefix) + "crystalaxis of " + label, row[i + 1])
                : 0;
      site->has_moment = true;
      ++n;
    }
    break;
  }
  return n;
}

// What a magnetic CIF declares about its group: _space_group_magn.number_BNS (magCIF), the older
// _space_group.magn_number_BNS (MAGNDATA before 2016), and the names and OG number alike.
void read_declared_magnetic_group(const cif::Block& b, MagneticGroupId& id) {
  auto value = [&](std::initializer_list<const char*> tags) {
    for (const char* t : tags)
      if (const std::string* v = b.find_value(t); v && !cif::is_null(*v)) {
        std::string text = cif::as_string(*v);
        while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
        while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) text.erase(0, 1);
        return text;
      }
    return std::string();
  };
  id.declared_bns_number =
      value({"_space_group_magn.number_BNS", "_space_group.magn_number_BNS", "_space_group_magn_number_BNS"});
  id.declared_bns_symbol =
      value({"_space_group_magn.name_BNS", "_space_group.magn_name_BNS", "_space_group_magn_name_BNS"});
  id.declared_og_number =
      value({"_space_group_magn.number_OG", "_space_group.magn_number_OG", "_space_group_magn_number_OG"});
}

// A type of two origin choices named without the choice and without an operation loop: both are expanded,
// and the one that fits is taken, with a warning saying which and why: the one whose cell holds Z x
// _chemical_formula_sum atoms when only one does, else the one without impossibly short contacts (the
// larger shortest contact relative to the covalent radii: diamond's C-C 1.54 A in origin choice 1 against
// 1.26 A in choice 2 for C at 0, 0, 0); origin choice 2 when both give the same contacts.
void choose_origin(Structure& s, int o1, int o2, const std::string& what, double z_units) {
  Structure c[2] = {s, s};
  for (int k = 0; k < 2; ++k) {
    c[k].hall_number = k == 0 ? o1 : o2;
    c[k].ops = setting_ops(c[k].hall_number);
    c[k].group = group_in_cell(c[k]);
    expand_structure(c[k]);
  }
  bool fits[2] = {z_units > 0 && cell_matches_formula(c[0], z_units),
                  z_units > 0 && cell_matches_formula(c[1], z_units)};
  Contact contact[2] = {shortest_contact(c[0]), shortest_contact(c[1])};
  int k = 1;
  std::string why;
  char buf[160];
  if (fits[0] != fits[1]) {
    k = fits[0] ? 0 : 1;
    std::snprintf(buf, sizeof buf, "its %zu atoms are Z = %g times the formula '%s' (origin choice %d: %zu)",
                  c[k].atoms.size(), z_units, shorten(s.formula).c_str(), 2 - k, c[1 - k].atoms.size());
    why = buf;
  } else if (std::abs(contact[0].ratio - contact[1].ratio) > 1e-3 * contact[1].ratio) {
    k = contact[0].ratio > contact[1].ratio ? 0 : 1;
    std::snprintf(buf, sizeof buf, "its shortest contact is %s %.3f A (origin choice %d: %s %.3f A)",
                  contact[k].pair.c_str(), contact[k].distance, 2 - k, contact[1 - k].pair.c_str(),
                  contact[1 - k].distance);
    why = buf;
  } else {
    why = "both give the same contacts";
  }
  s = std::move(c[k]);
  s.warnings.push_back(what + " gives no origin choice and there is no operation loop; origin choice " +
                       std::to_string(k + 1) + " taken: " + why);
}

}  // namespace

Structure read_structure(const std::string& text, const std::string& name, const std::string& block_name) {
  Source src;
  src.name = name;
  {
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) src.lines.push_back(l);
  }
  if (text.find('\0') != std::string::npos) throw std::runtime_error(name + ": not a CIF (binary data)");
  cif::Document doc;
  std::vector<std::string> duplicate_warnings;
  try {
    // cif::read_memory without its duplicate check, which refuses files such as AMCSD's with
    // "_chemical_formula_sum ''" twice: the later value is kept (as pymatgen's CifBlock.from_str does).
    cif::pegtl::memory_input<> in(text.data(), text.size(), name);
    doc.source = name;
    cif::parse_input(doc, in);
    cif::check_for_missing_values(doc);
    for (cif::Block& blk : doc.blocks) drop_duplicate_tags(blk, src, duplicate_warnings);
    cif::check_for_duplicates(doc);
  } catch (const std::exception& e) {
    throw std::runtime_error(first_line(e.what()));
  }
  if (doc.blocks.empty()) throw std::invalid_argument(name + ": no data block (empty file or not a CIF)");

  cif::Block* b = nullptr;
  if (!block_name.empty()) {
    // Block names are case-insensitive (CIF 1.1 syntax, as data names); gemmi::iequal wants its second
    // argument in lower case.
    std::string asked = gemmi::istarts_with(block_name, "data_") ? block_name.substr(5) : block_name;
    std::string want = gemmi::to_lower(asked);
    for (auto& blk : doc.blocks)
      if (gemmi::iequal(blk.name, want)) b = &blk;
    if (!b) {
      std::string names;
      for (auto& blk : doc.blocks) names += (names.empty() ? "" : ", ") + blk.name;
      throw std::invalid_argument(name + ": no data block '" + block_name + "' (the file has: " + names +
                                  ")");
    }
  } else {
    for (auto& blk : doc.blocks)
      if (blk.has_tag("_atom_site_fract_x")) {
        b = &blk;
        break;
      }
    if (!b) throw std::invalid_argument(name + ": no atoms: no data block has _atom_site_fract_x/y/z");
  }

  Structure s;
  s.path = name;
  s.block = b->name;
  s.warnings = duplicate_warnings;
  s.cell = read_cell(*b, src, s.warnings);
  s.sites = read_sites(*b, src, s.warnings);
  const int moments = read_moments(*b, src, s.sites, s.warnings);
  for (const char* tag : {"_chemical_formula_sum", "_chemical_formula.sum"})
    if (const std::string* v = b->find_value(tag); v && !cif::is_null(*v)) s.formula = cif::as_string(*v);
  for (const char* tag : {"_chemical_name_mineral", "_chemical_name_systematic", "_chemical_name_common"})
    if (const std::string* v = b->find_value(tag); v && !cif::is_null(*v) && s.name.empty())
      s.name = cif::as_string(*v);
  if (s.name.empty()) s.name = s.formula.empty() ? s.block : s.formula;
  s.about = read_about(*b);

  // Symmetry: the operation loop wins; names are checked against it.
  // Without a loop: what names a type of two origin choices without saying which, and its line.
  std::string origin_unknown;
  int origin_line = 0;
  int ops_line = 0;
  std::vector<int> time_reversal;
  bool magnetic = false;
  // Incommensurate magnetic structures (superspace groups, magCIF's _ssg_ tags): no cell repeats them.
  for (const char* tag :
       {"_space_group_symop_magn_ssg_operation.algebraic", "_space_group_symop.magn_ssg_operation_algebraic"})
    if (cif::Column col = b->find_values(tag); col.item())
      throw std::invalid_argument(src.at(col.item()->line_number) +
                                  "an incommensurate magnetic structure (superspace operations " + tag +
                                  "): not supported, no cell repeats it");
  if (!read_operations(*b, src,
                       {"_space_group_symop_operation_xyz", "_symmetry_equiv_pos_as_xyz",
                        "_space_group_symop.operation_xyz"},
                       false, s.ops, time_reversal, &ops_line)) {
    // Magnetic CIFs (magCIF): "x,y,z,+1", the spatial part and the time reversal; the operations are the
    // products of the centring loop and the operation loop.
    std::vector<Op> ops, centring;
    std::vector<int> t_ops, t_centring;
    int centring_line = 0;
    magnetic =
        read_operations(*b, src,
                        {"_space_group_symop_magn_operation.xyz", "_space_group_symop.magn_operation_xyz",
                         "_space_group_symop_magn_operation_xyz"},
                        true, ops, t_ops, &ops_line);
    if (magnetic) {
      if (!read_operations(*b, src,
                           {"_space_group_symop_magn_centering.xyz", "_space_group_symop.magn_centering_xyz",
                            "_space_group_symop_magn_centering_xyz"},
                           true, centring, t_centring, &centring_line)) {
        centring = {Op{}};
        t_centring = {1};
      }
      for (size_t c = 0; c < centring.size(); ++c)
        for (size_t o = 0; o < ops.size(); ++o) {
          s.ops.push_back(centring[c] * ops[o]);
          time_reversal.push_back(t_centring[c] * t_ops[o]);
        }
    }
  }
  std::string hm, hall_symbol;
  int hm_line = 0, hall_line = 0, number = 0, number_line = 0;
  std::string tag_used;
  if (auto* it = find_pair_item(
          *b,
          {"_space_group_name_H-M_alt", "_symmetry_space_group_name_H-M", "_space_group.name_H-M_alt",
           "_space_group_name_H-M_ref", "_space_group.name_H-M_ref"},
          &tag_used);
      it && !cif::is_null(it->pair[1])) {
    hm = cif::as_string(it->pair[1]);
    hm_line = it->line_number;
  }
  if (auto* it = find_pair_item(
          *b, {"_space_group_name_Hall", "_symmetry_space_group_name_Hall", "_space_group.name_Hall"},
          &tag_used);
      it && !cif::is_null(it->pair[1])) {
    hall_symbol = cif::as_string(it->pair[1]);
    hall_line = it->line_number;
  }
  if (auto* it = find_pair_item(
          *b, {"_space_group_IT_number", "_symmetry_Int_Tables_number", "_space_group.IT_number"}, &tag_used);
      it && !cif::is_null(it->pair[1])) {
    double d = cif::as_number(cif::as_string(it->pair[1]));
    if (d >= 1 && d <= 230 && d == std::floor(d)) number = static_cast<int>(d);
    number_line = it->line_number;
  }
  int hm_hall = hm.empty() ? 0 : hall_of_name(hm);
  bool hm_explicit = hm.find(':') != std::string::npos;  // the symbol names the origin or axes
  if (!hm.empty() && !hm_hall) {
    std::string choice, base = hm_without_suffix(hm, &choice);
    if (!choice.empty()) hm_hall = hall_of_name(base + ":" + choice);
    hm_explicit = hm_hall != 0;
    if (!hm_hall) hm_hall = hall_of_name(base);
  }
  int hall_hall = hall_symbol.empty() ? 0 : hall_of_name(hall_symbol);

  if (!s.ops.empty()) {
    check_group(s.ops, src.at(ops_line));
    // Some files list the operations without the centring translations that the lattice letter of the name
    // implies (48 operations for F m -3 m): the name's setting is the loop times its centring.
    for (int h : {hall_hall, hm_hall}) {
      if (!h || magnetic) continue;
      const std::vector<Op> named = setting_ops(h), listed = op_set(s.ops);
      if (named.size() <= listed.size() ||
          !std::includes(named.begin(), named.end(), listed.begin(), listed.end()))
        continue;
      std::vector<Op> with_centring;
      for (const Op& c : named)
        if (c.rot == Op{}.rot)
          for (const Op& o : listed) with_centring.push_back(c * o);
      if (op_set(with_centring) != named) continue;
      s.warnings.push_back(src.at(ops_line) + "the operation loop lacks the centring translations of '" +
                           (h == hall_hall ? hall_symbol : hm) + "'; added");
      s.ops = named;
      break;
    }
    SettingMatch m;
    try {
      m = identify_setting(s.ops, s.cell);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(src.at(ops_line) + e.what());
    }
    s.number = m.number;
    s.hall_number = m.hall_number;
    s.transform = m.transform;
    s.symmetry_from = "operation loop";
    if (magnetic) {
      try {
        s.magnetic = identify_magnetic_group(s.ops, time_reversal, s.cell);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(src.at(ops_line) + e.what());
      }
      read_declared_magnetic_group(*b, s.magnetic);
      const MagneticGroupId& id = s.magnetic;
      if (!id.uni_number)
        s.warnings.push_back(src.at(ops_line) + "the magnetic operations (type " + std::to_string(id.type) +
                             ") match none of the 1651 BNS types");
      else if (!id.declared_bns_number.empty() && id.declared_bns_number != id.bns_number)
        s.warnings.push_back(src.at(ops_line) + "BNS number " + id.declared_bns_number +
                             " contradicts the operations (BNS " + id.bns_number + " " + id.bns_symbol +
                             "); the operations win");
      // the time reversal of each operation, modulo lattice translations (the first where a grey group
      // lists both)
      std::map<Op, int> reversal;
      for (size_t k = 0; k < time_reversal.size(); ++k)
        reversal.emplace(s.ops[k].wrapped(), time_reversal[k]);
      s.ops = op_set(s.ops);
      for (const Op& op : s.ops) s.time_reversal.push_back(reversal.count(op) ? reversal[op] : 1);
    }
    s.ops = op_set(s.ops);
    auto contradicts = [&](int h, const std::string& what, const std::string& text, int line) {
      if (!h) return;
      int n = number_of(h);
      if (n != m.number || (h != m.hall_number && m.transform.is_identity()))
        s.warnings.push_back(src.at(line) + what + " '" + text + "' contradicts the operation loop (" +
                             std::to_string(s.ops.size()) + " operations of " + std::to_string(m.number) +
                             ", Hall number " + std::to_string(m.hall_number) + "); the loop wins");
    };
    // A Hall symbol names one setting; an H-M symbol without ":choice" only the type and axes.
    contradicts(hall_hall, "Hall symbol", hall_symbol, hall_line);
    if (hm_hall && !hm_explicit && number_of(hm_hall) == m.number) {
      // e.g. "F d 3 m" for origin choice 1: the name does not say which origin
    } else {
      contradicts(hm_hall, "H-M symbol", hm, hm_line);
    }
    if (number && number != m.number)
      s.warnings.push_back(src.at(number_line) + "space-group number " + std::to_string(number) +
                           " contradicts the operation loop (" + std::to_string(m.number) +
                           "); the loop wins");
  } else {
    int h = 0;
    int line = 0;
    if (hall_hall) {
      h = hall_hall;
      s.symmetry_from = "Hall symbol";
      line = hall_line;
      if (hm_hall && number_of(hm_hall) != number_of(h))
        s.warnings.push_back(src.at(hm_line) + "H-M symbol '" + hm + "' contradicts the Hall symbol '" +
                             hall_symbol + "'; the Hall symbol wins");
    } else if (hm_hall) {
      h = hm_hall;
      s.symmetry_from = "H-M symbol";
      line = hm_line;
      if (!hm_explicit) {
        h = unspecified_choice(h, s.cell, src.at(hm_line) + "H-M symbol '" + hm + "'", s.warnings);
        origin_unknown = "H-M symbol '" + hm + "'";
      }
    } else if (number) {
      h = hall_of_name(std::to_string(number));
      s.symmetry_from = "number";
      line = number_line;
      s.warnings.push_back(src.at(number_line) +
                           "no operation loop and no usable symbol: standard setting of " +
                           std::to_string(number) + " assumed");
      origin_unknown = "space-group number " + std::to_string(number);
    }
    if (!h) {
      if (!hm.empty() || !hall_symbol.empty())
        throw std::invalid_argument(src.at(hall_symbol.empty() ? hm_line : hall_line) +
                                    "unknown space group '" + (hall_symbol.empty() ? hm : hall_symbol) +
                                    "' and no operation loop");
      throw std::invalid_argument(src.at(0) + "no symmetry: no operation loop (" +
                                  "_space_group_symop_operation_xyz), no space-group name or number");
    }
    origin_line = line;
    s.hall_number = h;
    s.number = number_of(h);
    s.ops = setting_ops(h);
    if (number && number != s.number)
      s.warnings.push_back(src.at(number_line) + "space-group number " + std::to_string(number) +
                           " contradicts the symbol (" + std::to_string(s.number) + ")");
  }
  if (magnetic)
    s.warnings.push_back(src.at(ops_line) + "magnetic data read (" + std::to_string(s.ops.size()) +
                         " operations with time reversal, " + std::to_string(moments) +
                         " moments), moments drawn in the layer 'moments'");
  // The metric must be invariant under the operations' linear parts (W^T G W = G), within CIF precision.
  {
    ga::Vec3 e[3];
    for (int j = 0; j < 3; ++j) {
      ga::Vec3 u{};
      u[j] = 1;
      e[j] = cartesian(s.cell, u);
    }
    auto g = [&](const ga::Vec3& x, const ga::Vec3& y) {
      ga::Vec3 a{}, b{};
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) {
          a[i] += e[j][i] * x[j];
          b[i] += e[j][i] * y[j];
        }
      return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    };
    // Within CIF precision (relative 2e-3 of the metric) it fits; up to 2e-2 (about 1% in the lengths) the
    // cell is symmetrised with a warning (group_in_cell); beyond that the cell and the operations contradict
    // each other.
    const double scale = std::max({s.cell.a, s.cell.b, s.cell.c});
    for (const auto& op : s.ops) {
      double deviation = 0;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          ga::Vec3 wi{double(op.rot[0][i]), double(op.rot[1][i]), double(op.rot[2][i])};
          ga::Vec3 wj{double(op.rot[0][j]), double(op.rot[1][j]), double(op.rot[2][j])};
          ga::Vec3 ui{}, uj{};
          ui[i] = 1;
          uj[j] = 1;
          deviation = std::max(deviation, std::abs(g(wi, wj) - g(ui, uj)) / (scale * scale));
        }
      if (deviation >= 2e-3) {
        char buf[200];
        std::snprintf(buf, sizeof buf, "the cell %g %g %g %g %g %g does not have the symmetry of %s",
                      s.cell.a, s.cell.b, s.cell.c, s.cell.alpha, s.cell.beta, s.cell.gamma,
                      op.triplet().c_str());
        if (deviation >= 2e-2)
          throw std::invalid_argument(src.at(0) + buf +
                                      ": the cell and the symmetry operations contradict each other");
        s.warnings.push_back(src.at(0) + buf);
        break;
      }
    }
  }
  int o1 = setting_with_choice(s.hall_number, "1"), o2 = setting_with_choice(s.hall_number, "2");
  if (!origin_unknown.empty() && o1 && o2) {
    double z_units = 0;
    if (const std::string* v = b->find_value("_cell_formula_units_Z"); v && !cif::is_null(*v))
      z_units = cif::as_number(*v, 0.0);
    choose_origin(s, o1, o2, src.at(origin_line) + origin_unknown, z_units);
    return s;
  }
  s.group = group_in_cell(s);
  expand_structure(s);
  return s;
}

Structure load_structure(const std::string& path, const std::string& block) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw std::runtime_error(path + ": is a directory, not a CIF file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open (" + std::string(std::strerror(errno)) + ")");
  std::ostringstream buf;
  buf << in.rdbuf();
  if (in.bad()) throw std::runtime_error(path + ": read error");
  return read_structure(buf.str(), path, block);
}

}  // namespace sgv
