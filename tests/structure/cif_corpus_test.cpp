// The real-CIF corpus (tests/data/cifs-wild, files from other projects' test suites, SOURCES.md): every
// file is read by sgv and checked against data sgv does not produce:
//   - group: the number the file declares (_space_group_IT_number, else gemmi's reading of its H-M or Hall
//     symbol; the BNS type for a magnetic file without anti-translations) equals sgv's, and spglib finds
//     every one of sgv's operations in sgv's expanded cell (it may find more: pseudo-symmetric atoms);
//   - atoms: gemmi's own expansion (gemmi::SmallStructure, the file's operations through gemmi's triplet
//     parser, else gemmi's table for the symbol) gives as many atoms, or, for a symbol without an origin
//     choice, Z x _chemical_formula_sum agrees;
//   - elements: each site's element is gemmi's element of the type symbol (else of the label), or the
//     majority of a mixture ("0.75Si + 0.25Al", parsed here).
// Files gemmi cannot read (no cell, no atoms, no symmetry) are not counted; sgv must refuse them with one
// line. The goal: 97% of the counted files pass, and never a wrong element without an error.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gemmi/cif.hpp>
// Debian's gemmi headers lack the bundled stb_sprintf.h that smcif.hpp's to_str would use (not called here).
#define USE_STD_SNPRINTF
#include <gemmi/smcif.hpp>
#include <gemmi/symmetry.hpp>
#include <map>
#include <regex>
#include <sstream>

extern "C" {
#include <spglib.h>
}

#include "sgv/structure/structure.hpp"

namespace {

namespace cif = gemmi::cif;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string* value(const cif::Block& b, std::initializer_list<const char*> tags) {
  for (const char* t : tags)
    if (const std::string* v = b.find_value(t); v && !cif::is_null(*v)) return v;
  return nullptr;
}

// The reference reading of one file.
struct Reference {
  bool readable = false;  // gemmi reads a cell, sites and a symmetry
  std::string why_not;
  bool magnetic = false;
  bool anti_translation = false;      // a magnetic centring with time reversal (BNS type IV)
  bool from_loop = false;             // symmetry from an operation loop
  bool origin_unknown = false;        // a symbol of a type with two origin choices, no choice, no loop
  int declared = 0;                   // the declared type number
  std::vector<std::string> elements;  // per site with a position, "" for none
  size_t atoms = 0;
  double z_units = 0;
  std::string formula;
};

// "0.75Si + 0.25Al" -> "Si" (the largest fraction, the first of equals); "" when not a mixture.
std::string mixture_majority(const std::string& t) {
  static const std::regex term(R"(\s*([0-9.]+)\s*([A-Z][a-z]?)[0-9]*[+-]?\s*)");
  std::string best;
  double f = -1;
  int n = 0;
  std::stringstream ss(t);
  std::string part;
  // split on " + " (the charge '+' is glued to its element)
  std::vector<std::string> parts;
  size_t start = 0;
  for (size_t p; (p = t.find(" + ", start)) != std::string::npos; start = p + 3)
    parts.push_back(t.substr(start, p - start));
  parts.push_back(t.substr(start));
  for (const std::string& s : parts) {
    std::smatch m;
    if (!std::regex_match(s, m, term)) return "";
    if (gemmi::find_element(m[2].str().c_str()) == gemmi::El::X) return "";
    double x = std::stod(m[1].str());
    if (x > f + 1e-9) {
      f = x;
      best = m[2].str();
    }
    ++n;
  }
  return n >= 2 ? best : "";
}

Reference reference_of(const std::string& path);

Reference reference(const std::string& path) {
  try {
    return reference_of(path);
  } catch (const std::exception& e) {
    Reference r;
    r.why_not = std::string("gemmi: ") + e.what();
    return r;
  }
}

Reference reference_of(const std::string& path) {
  Reference r;
  std::string text = slurp(path);
  cif::Document doc;
  try {
    cif::pegtl::memory_input<> in(text.data(), text.size(), path);
    cif::parse_input(doc, in);
  } catch (const std::exception& e) {
    r.why_not = std::string("gemmi: ") + e.what();
    return r;
  }
  const cif::Block* bp = nullptr;
  for (const cif::Block& b : doc.blocks)
    if (b.has_tag("_atom_site_fract_x")) {
      bp = &b;
      break;
    }
  if (!bp) {
    r.why_not = "no atom sites";
    return r;
  }
  const cif::Block& b = *bp;
  gemmi::SmallStructure st = gemmi::make_small_structure_from_block(b);
  if (st.cell.a <= 0 || st.sites.empty()) {
    r.why_not = "no cell or no sites for gemmi";
    return r;
  }
  // symmetry: the loop through gemmi's triplet parser, else gemmi's table
  std::vector<gemmi::Op> ops;
  for (const char* tag :
       {"_space_group_symop_operation_xyz", "_symmetry_equiv_pos_as_xyz", "_space_group_symop.operation_xyz",
        "_space_group_symop_magn_operation.xyz", "_space_group_symop.magn_operation_xyz"}) {
    cif::Column col = const_cast<cif::Block&>(b).find_values(tag);
    if (!col.item()) continue;
    r.magnetic = std::string(tag).find("magn") != std::string::npos;
    try {
      std::vector<gemmi::Op> listed;
      for (const std::string& raw : col) {
        std::string v = cif::as_string(raw);
        if (r.magnetic) v = v.substr(0, v.rfind(','));
        listed.push_back(gemmi::parse_triplet(v));
      }
      std::vector<gemmi::Op> centring{gemmi::Op::identity()};
      for (const char* ctag :
           {"_space_group_symop_magn_centering.xyz", "_space_group_symop.magn_centering_xyz"}) {
        cif::Column c = const_cast<cif::Block&>(b).find_values(ctag);
        if (!c.item() || !r.magnetic) continue;
        centring.clear();
        for (const std::string& raw : c) {
          std::string v = cif::as_string(raw);
          centring.push_back(gemmi::parse_triplet(v.substr(0, v.rfind(','))));
          if (v.substr(v.rfind(',') + 1).find('-') != std::string::npos) r.anti_translation = true;
        }
      }
      for (const gemmi::Op& c : centring)
        for (const gemmi::Op& o : listed) ops.push_back((c * o).wrap());
    } catch (const std::exception& e) {
      r.why_not = std::string("gemmi: ") + e.what();
      return r;
    }
    r.from_loop = true;
    break;
  }
  const std::string* hm =
      value(b, {"_space_group_name_H-M_alt", "_symmetry_space_group_name_H-M", "_space_group.name_H-M_alt",
                "_space_group_name_H-M_ref", "_space_group.name_H-M_ref"});
  const std::string* hall = value(b, {"_space_group_name_Hall", "_symmetry_space_group_name_Hall"});
  const std::string* num = value(b, {"_space_group_IT_number", "_symmetry_Int_Tables_number"});
  const gemmi::SpaceGroup* sg = nullptr;
  if (hall) try {
      sg = gemmi::find_spacegroup_by_ops(gemmi::symops_from_hall(cif::as_string(*hall).c_str()));
    } catch (const std::exception&) {
      sg = nullptr;  // a Hall symbol gemmi does not read
    }
  if (!sg && hm) sg = gemmi::find_spacegroup_by_name(cif::as_string(*hm), st.cell.alpha, st.cell.gamma);
  if (!sg && num) sg = gemmi::find_spacegroup_by_number(cif::as_int(*num));
  if (num)
    r.declared = cif::as_int(*num);
  else if (sg)
    r.declared = sg->number;
  if (const std::string* bns = value(b, {"_space_group_magn.number_BNS", "_space_group.magn_number_BNS"})) {
    // "15.89" -> 15, the type of the spatial parts; with an anti-translation (type IV, "C_c 2/c") the
    // spatial parts have a smaller lattice than the BNS type's, and no number is compared
    r.declared = r.anti_translation ? 0 : std::atoi(cif::as_string(*bns).c_str());
    r.magnetic = true;
  }
  if (ops.empty()) {
    if (!sg) {
      r.why_not = "no operation loop and no symbol gemmi knows";
      return r;
    }
    for (const gemmi::Op& op : sg->operations()) ops.push_back(op);
    // a symbol without an origin choice for a type that has two
    std::string ext_free = sg->xhm();
    r.origin_unknown = sg->ext == '1' || sg->ext == '2';
    if (hm && cif::as_string(*hm).find(':') != std::string::npos) r.origin_unknown = false;
    if (hall) r.origin_unknown = false;
  } else if (sg && !r.magnetic) {
    // a loop without the centring of its symbol: the symbol's operations when they contain the loop
    gemmi::GroupOps named = sg->operations();
    if (named.order() > static_cast<int>(ops.size())) {
      bool all = true;
      for (const gemmi::Op& o : ops) all = all && named.find_by_rotation(o.rot) != nullptr;
      if (all) {
        ops.clear();
        for (const gemmi::Op& op : named) ops.push_back(op);
      }
    }
  }
  st.cell.images.clear();  // make_small_structure_from_block set them from the H-M symbol alone
  for (gemmi::Op op : ops) {
    if (op.wrap() == gemmi::Op::identity()) continue;
    st.cell.images.push_back(
        gemmi::FTransform(gemmi::Transform{gemmi::rot_as_mat33(op), gemmi::tran_as_vec3(op)}));
  }
  // sites with a position; elements
  std::vector<gemmi::SmallStructure::Site> kept;
  for (const auto& site : st.sites) {
    if (std::isnan(site.fract.x) || std::isnan(site.fract.y) || std::isnan(site.fract.z)) continue;
    kept.push_back(site);
    std::string el;
    if (site.element != gemmi::El::X) el = site.element.name();
    if (el.empty()) el = mixture_majority(site.type_symbol);
    if (el.empty()) {
      gemmi::SmallStructure::Site by_label;
      gemmi::split_element_and_charge(site.label, &by_label);
      if (by_label.element != gemmi::El::X) el = by_label.element.name();
    }
    r.elements.push_back(el);
  }
  // gemmi's expansion (its loop over cell.images), merging images closer than 0.1 A
  for (const auto& site : kept) {
    std::vector<gemmi::Fractional> images{site.fract.wrap_to_unit()};
    for (const gemmi::FTransform& im : st.cell.images) {
      gemmi::Fractional f = im.apply(site.fract).wrap_to_unit();
      if (std::none_of(images.begin(), images.end(),
                       [&](const gemmi::Fractional& o) { return st.cell.distance_sq(f, o) < 0.01; }))
        images.push_back(f);
    }
    r.atoms += images.size();
  }
  if (const std::string* z = value(b, {"_cell_formula_units_Z"})) r.z_units = cif::as_number(*z, 0.0);
  if (const std::string* f = value(b, {"_chemical_formula_sum"})) r.formula = cif::as_string(*f);
  r.readable = true;
  return r;
}

// Z x formula against sgv's occupancies per element, within 2%.
bool matches_formula(const sgv::Structure& s, const Reference& r) {
  if (r.z_units <= 0 || r.formula.empty()) return false;
  std::map<std::string, double> want, have;
  static const std::regex tok(R"(([A-Z][a-z]?)([0-9.]*))");
  for (std::sregex_iterator it(r.formula.begin(), r.formula.end(), tok), end; it != end; ++it)
    want[(*it)[1]] += ((*it)[2].length() ? std::stod((*it)[2]) : 1.0) * r.z_units;
  for (const auto& a : s.atoms) have[a.element] += a.occupancy;
  if (want.size() != have.size()) return false;
  for (const auto& [el, n] : want)
    if (std::abs(have[el] - n) > 0.02 * n + 0.05) return false;
  return true;
}

// spglib on sgv's expanded cell: one type per distinct position content (elements and occupancies).
std::string check_with_spglib(const sgv::Structure& s) {
  const sgv::Cell& c = s.cell;
  const double d2r = M_PI / 180;
  double lattice[3][3];
  // columns a, b, c (spglib), a along x, b in the xy plane
  double ca = std::cos(c.alpha * d2r), cb = std::cos(c.beta * d2r), cg = std::cos(c.gamma * d2r),
         sg = std::sin(c.gamma * d2r);
  double ax[3] = {c.a, 0, 0}, bx[3] = {c.b * cg, c.b * sg, 0};
  double cx0 = c.c * cb, cx1 = c.c * (ca - cb * cg) / sg;
  double cxv[3] = {cx0, cx1, std::sqrt(std::max(0.0, c.c * c.c - cx0 * cx0 - cx1 * cx1))};
  for (int i = 0; i < 3; ++i) {
    lattice[i][0] = ax[i];
    lattice[i][1] = bx[i];
    lattice[i][2] = cxv[i];
  }
  std::map<int, std::vector<std::pair<int, int>>> content;  // position -> (z, occupancy in 1/1000)
  for (const auto& a : s.atoms) content[a.position].push_back({a.z, int(std::lround(a.occupancy * 1000))});
  std::map<std::vector<std::pair<int, int>>, int> type_of;
  std::vector<std::array<double, 3>> pos;
  std::vector<int> types;
  for (auto& [p, v] : content) {
    std::sort(v.begin(), v.end());
    auto it = type_of.emplace(v, int(type_of.size()) + 1).first;
    for (const auto& a : s.atoms)
      if (a.position == p) {
        pos.push_back({a.fract[0], a.fract[1], a.fract[2]});
        break;
      }
    types.push_back(it->second);
  }
  const int n = static_cast<int>(pos.size());
  std::vector<int> rot(9 * 192 * 64);
  std::vector<double> tr(3 * 192 * 64);
  const double symprec = 0.02;  // angstrom: CIF coordinates to 3-4 decimals
  int nops = spg_get_symmetry(reinterpret_cast<int(*)[3][3]>(rot.data()),
                              reinterpret_cast<double(*)[3]>(tr.data()), 192 * 64, lattice,
                              reinterpret_cast<double(*)[3]>(pos.data()), types.data(), n, symprec);
  if (nops <= 0) return "spglib finds no symmetry";
  for (const sgv::Op& op : s.ops) {
    bool found = false;
    for (int k = 0; k < nops && !found; ++k) {
      bool same = true;
      for (int i = 0; i < 3 && same; ++i) {
        for (int j = 0; j < 3; ++j) same = same && rot[9 * k + 3 * i + j] == op.rot[i][j];
        double d = tr[3 * k + i] - op.tran[i] / double(sgv::kDen);
        same = same && std::abs(d - std::round(d)) < 1e-3;
      }
      found = same;
    }
    if (!found) return "spglib does not find sgv's operation " + op.triplet() + " in the expanded cell";
  }
  // spglib may find more symmetry than the file declares (one atom in P 1, graphite's P 63 m c): that is the
  // atoms', not a wrong reading; fewer would be.
  return "";
}

std::vector<std::string> corpus_files() {
  std::vector<std::string> files;
  for (const auto& e :
       std::filesystem::recursive_directory_iterator(std::string(SGV_TEST_DATA) + "/cifs-wild")) {
    std::string ext = e.path().extension().string();
    if (e.is_regular_file() && (ext == ".cif" || ext == ".mcif")) files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(CifCorpus, RealFilesAgreeWithIndependentReaders) {
  const std::vector<std::string> files = corpus_files();
  ASSERT_GE(files.size(), 100u);
  int counted = 0, passed = 0, wrong_elements = 0;
  std::vector<std::string> failures, not_counted;
  const std::string root = std::string(SGV_TEST_DATA) + "/cifs-wild/";
  for (const std::string& f : files) {
    const std::string name = f.substr(root.size());
    Reference r = reference(f);
    std::string why;
    sgv::Structure s;
    bool read = false;
    try {
      s = sgv::load_structure(f);
      read = true;
    } catch (const std::exception& e) {
      std::string msg = e.what();
      why = "refused: " + msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << name << ": a refusal is one line: " << msg;
      EXPECT_EQ(msg.rfind(f, 0), 0u) << name << ": a refusal names the file: " << msg;
    }
    if (!r.readable) {
      not_counted.push_back(name + ": " + r.why_not + (read ? " (sgv reads it)" : "; sgv " + why));
      continue;
    }
    ++counted;
    if (read) {
      // elements, site by site
      if (s.sites.size() != r.elements.size()) {
        why = "sgv keeps " + std::to_string(s.sites.size()) + " sites, gemmi " +
              std::to_string(r.elements.size());
      } else {
        for (size_t i = 0; i < s.sites.size() && why.empty(); ++i)
          if (s.sites[i].element != r.elements[i]) {
            why = "WRONG ELEMENT: site " + s.sites[i].label + " '" + s.sites[i].type_symbol + "' read as " +
                  s.sites[i].element + ", reference " + (r.elements[i].empty() ? "none" : r.elements[i]);
            ++wrong_elements;
          }
      }
      if (why.empty() && r.declared && s.number != r.declared)
        why = "sgv's group " + std::to_string(s.number) + ", the file declares " + std::to_string(r.declared);
      if (why.empty()) why = check_with_spglib(s);
      if (why.empty() && s.atoms.size() != r.atoms && !(r.origin_unknown && matches_formula(s, r)))
        why = "sgv gives " + std::to_string(s.atoms.size()) + " atoms, gemmi's expansion " +
              std::to_string(r.atoms);
    } else {
      bool has_element =
          std::all_of(r.elements.begin(), r.elements.end(), [](const std::string& e) { return !e.empty(); });
      if (!has_element && why.find("unknown element") != std::string::npos) {
        // the reference has no element either: a correct refusal
        ++passed;
        continue;
      }
    }
    if (why.empty())
      ++passed;
    else
      failures.push_back(name + ": " + why);
  }
  std::ostringstream report;
  char rate[64];
  std::snprintf(rate, sizeof rate, "%.1f%%", counted ? 100.0 * passed / counted : 0.0);
  report << "cif_corpus: " << passed << " of " << counted << " files pass (" << rate << "); "
         << not_counted.size() << " not counted (gemmi cannot read them); " << wrong_elements
         << " wrong elements\n";
  for (const auto& l : failures) report << "  FAIL " << l << "\n";
  for (const auto& l : not_counted) report << "  not counted: " << l << "\n";
  std::cout << report.str();
  EXPECT_EQ(wrong_elements, 0) << report.str();
  EXPECT_GE(passed, 0.97 * counted) << report.str();
}

}  // namespace
