// VASP's POSCAR format (sgv/structure/poscar.hpp), as the VASP wiki's POSCAR page describes it: comment,
// scale, three lattice vectors (rows), element names (VASP 5), counts, optional "Selective dynamics",
// "Direct" or "Cartesian", one line of three coordinates per atom.
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "sgv/ga/linalg.hpp"
#include "sgv/structure/identify.hpp"
#include "sgv/structure/periodic_table.hpp"
#include "sgv/structure/poscar.hpp"
#include "sgv/structure/versor_group.hpp"
#include "spglib_atoms.hpp"

namespace sgv {

void expand_structure(Structure& s);  // expand.cpp

namespace {

constexpr double kDegree = 180 / 3.14159265358979323846;

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> w;
  for (std::string t; in >> t;) {
    if (t[0] == '#' || t[0] == '!') break;  // a trailing comment
    w.push_back(t);
  }
  return w;
}

bool parse_double(const std::string& t, double& v) {
  char* end = nullptr;
  errno = 0;
  v = std::strtod(t.c_str(), &end);
  return end != t.c_str() && *end == '\0' && errno == 0 && std::isfinite(v);
}

bool parse_count(const std::string& t, int& n) {
  double v = 0;
  if (!parse_double(t, v) || v < 1 || v > 1e7 || v != std::floor(v)) return false;
  n = static_cast<int>(v);
  return true;
}

// "Mo", "Mo_pv", "Fe/abc123" (VASP 6 writes the POTCAR's name and hash) -> the element; 0 when none.
int element_of_name(std::string t) {
  t = t.substr(0, t.find_first_of("_/.:"));
  return element_number(t);
}

struct Reader {
  std::string name;
  std::vector<std::string> lines;
  std::string at(int line) const { return name + ":" + std::to_string(line) + ": "; }
  [[noreturn]] void fail(int line, const std::string& why) const {
    throw std::invalid_argument(line > 0 ? at(line) + why : name + ": " + why);
  }
  // Line `k` (1-based) as words; past the end: a one-line reason naming what was expected.
  std::vector<std::string> need(int k, const std::string& what) const {
    if (k > static_cast<int>(lines.size()))
      fail(0, "not a POSCAR: the file ends before line " + std::to_string(k) + " (" + what + ")");
    return words(lines[k - 1]);
  }
  std::vector<double> numbers(int k, std::size_t n, const std::string& what) const {
    const std::vector<std::string> w = need(k, what);
    if (w.size() < n)
      fail(k, what + ": " + std::to_string(n) + " numbers expected, found " + std::to_string(w.size()));
    std::vector<double> v(n);
    for (std::size_t i = 0; i < n; ++i)
      if (!parse_double(w[i], v[i])) fail(k, what + ": '" + w[i] + "' is not a number");
    return v;
  }
};

std::string trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

}  // namespace

Structure read_poscar(const std::string& text, const std::string& name) {
  Reader r;
  r.name = name;
  if (text.find('\0') != std::string::npos) r.fail(0, "not a POSCAR (binary data)");
  {
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) r.lines.push_back(l);
  }
  Structure s;
  s.path = name;
  s.name = trimmed(r.lines.empty() ? "" : r.lines[0]);

  // Scale (line 2) and lattice vectors (lines 3-5, rows, angstrom before scaling).
  const std::vector<std::string> scale_words = r.need(2, "the scale factor");
  if (scale_words.empty()) r.fail(2, "no scale factor");
  std::size_t n_scale = 0;  // one number, or three (the Cartesian axes)
  for (double v = 0; n_scale < scale_words.size() && n_scale < 3 && parse_double(scale_words[n_scale], v);)
    ++n_scale;
  n_scale = n_scale == 3 ? 3 : 1;
  std::vector<double> scale = r.numbers(2, n_scale, "the scale factor");
  ga::Mat3 L{};
  for (int i = 0; i < 3; ++i) {
    const std::vector<double> v = r.numbers(3 + i, 3, "lattice vector " + std::to_string(i + 1));
    for (int j = 0; j < 3; ++j) L[i][j] = v[j];
  }
  if (n_scale == 3) {
    for (double f : scale)
      if (f <= 0) r.fail(2, "three scale factors must be positive");
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) L[i][j] *= scale[j];
  } else if (scale[0] == 0) {
    r.fail(2, "the scale factor is 0");
  }
  double volume = ga::det(L);
  if (!std::isfinite(volume)) r.fail(3, "the lattice vectors are too large");
  if (std::abs(volume) < 1e-8) r.fail(3, "the lattice vectors span no cell (volume 0)");
  if (n_scale == 1) {  // negative: the volume (VASP wiki, POSCAR)
    const double f = scale[0] > 0 ? scale[0] : std::cbrt(-scale[0] / std::abs(volume));
    scale = {f, f, f};
    for (auto& row : L)
      for (double& x : row) x *= f;
    volume = ga::det(L);
  }
  if (!std::isfinite(volume) || std::abs(volume) < 1e-8) r.fail(2, "the scale factor gives no usable cell");

  // Element names (VASP 5) or counts (VASP 4) on line 6.
  int k = 6;
  std::vector<std::string> w = r.need(k, "the element names or the counts");
  std::vector<int> z;
  int probe = 0;
  if (w.empty()) r.fail(k, "no element names or counts");
  if (!parse_count(w[0], probe)) {
    for (const std::string& t : w) {
      const int e = element_of_name(t);
      if (!e) r.fail(k, "'" + t + "' is not an element symbol (VASP 5 writes the element names on line 6)");
      z.push_back(e);
    }
    w = r.need(++k, "the counts");
  }
  std::vector<int> counts;
  for (const std::string& t : w) {
    int n = 0;
    if (!parse_count(t, n)) {
      if (counts.empty()) r.fail(k, "the atom counts: '" + t + "' is not a positive whole number");
      break;
    }
    counts.push_back(n);
  }
  if (counts.empty()) r.fail(k, "no atom counts");
  if (!z.empty() && z.size() != counts.size())
    r.fail(k, std::to_string(z.size()) + " element names (line " + std::to_string(k - 1) + ") but " +
                  std::to_string(counts.size()) + " counts");
  const int counts_line = k;
  long long sum = 0;
  for (int n : counts) sum += n;
  if (sum > 10000000) r.fail(counts_line, std::to_string(sum) + " atoms counted: more than 10^7");
  const int total = static_cast<int>(sum);

  // Selective dynamics (skipped), then the coordinate mode.
  w = r.need(++k, "Direct or Cartesian");
  if (!w.empty() && (w[0][0] == 'S' || w[0][0] == 's')) w = r.need(++k, "Direct or Cartesian");
  if (w.empty()) r.fail(k, "expected Direct or Cartesian");
  const char mode = static_cast<char>(std::tolower(static_cast<unsigned char>(w[0][0])));
  if (mode != 'd' && mode != 'c' && mode != 'k')
    r.fail(k, "expected Direct or Cartesian, found '" + w[0] + "'");
  const bool cartesian_mode = mode == 'c' || mode == 'k';

  // The coordinates: r = sum_i f_i L_i, so f = (L^T)^-1 r for Cartesian ones (scaled as the lattice).
  const ga::Mat3 to_fract = ga::inverse(ga::transpose(L));
  const int first = k + 1;
  if (first + total - 1 > static_cast<int>(r.lines.size()))
    r.fail(counts_line, std::to_string(total) + " atoms counted but only " +
                            std::to_string(std::max(0, static_cast<int>(r.lines.size()) - first + 1)) +
                            " coordinate lines follow");
  std::vector<ga::Vec3> fract(total);
  std::vector<std::string> trailing(total);
  for (int i = 0; i < total; ++i) {
    const int line = first + i;
    const std::vector<double> v = r.numbers(line, 3, "atom " + std::to_string(i + 1));
    ga::Vec3 p{v[0], v[1], v[2]};
    if (cartesian_mode) p = ga::mul(to_fract, ga::Vec3{v[0] * scale[0], v[1] * scale[1], v[2] * scale[2]});
    for (double x : p)
      if (!std::isfinite(x) || std::abs(x) > 1e9)
        r.fail(line, "atom " + std::to_string(i + 1) + ": coordinate out of range");
    fract[i] = p;
    const std::vector<std::string> ws = words(r.lines[line - 1]);
    for (std::size_t j = 3; j < ws.size(); ++j)  // selective-dynamics flags T/F, then perhaps the element
      if (ws[j] != "T" && ws[j] != "F" && ws[j] != "t" && ws[j] != "f") {
        trailing[i] = ws[j];
        break;
      }
  }
  if (z.empty()) {  // VASP 4: the element at the end of each coordinate line, the same within a count
    int i = 0;
    for (int n : counts) {
      const int e = trailing[i].empty() ? 0 : element_of_name(trailing[i]);
      for (int m = 0; m < n; ++m, ++i)
        if (!e || trailing[i].empty() || element_of_name(trailing[i]) != e)
          r.fail(6,
                 "no element names (a VASP 4 POSCAR): write the element symbols above the counts "
                 "(VASP 5), or at the end of every coordinate line");
      z.push_back(e);
    }
  }

  // A left-handed lattice (det < 0) describes the same atoms with c -> -c, z -> -z: the Cell's basis is
  // right-handed.
  if (volume < 0) {
    for (double& x : L[2]) x = -x;
    for (auto& f : fract) f[2] = -f[2];
    s.warnings.push_back(name + ":3: the lattice vectors are left-handed; read with c reversed (z -> -z)");
  }
  const ga::Vec3 a = L[0], b = L[1], c = L[2];
  auto angle = [](const ga::Vec3& u, const ga::Vec3& v) {
    return std::acos(std::clamp(ga::dot(u, v) / (ga::norm(u) * ga::norm(v)), -1.0, 1.0)) * kDegree;
  };
  s.cell = Cell{ga::norm(a), ga::norm(b), ga::norm(c), angle(b, c), angle(a, c), angle(a, b)};

  // One P 1 site per atom.
  int i = 0;
  std::vector<int> running(119, 0);
  for (std::size_t t = 0; t < counts.size(); ++t)
    for (int m = 0; m < counts[t]; ++m, ++i) {
      AtomSite site;
      site.element = element(z[t]).symbol;
      site.z = z[t];
      site.label = site.element + std::to_string(++running[z[t]]);
      site.type_symbol = site.element;
      site.fract = fract[i];
      site.line = first + i;
      s.sites.push_back(site);
    }
  s.number = 1;
  s.hall_number = 1;
  s.symmetry_from = "POSCAR (every atom listed: P 1)";
  s.ops = setting_ops(1);
  s.group = versor_group(1, s.cell, SettingTransform{});
  expand_structure(s);
  if (s.name.empty()) s.name = hill_formula(s);
  return s;
}

Structure load_poscar(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw std::runtime_error(path + ": is a directory, not a POSCAR");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open (" + std::string(std::strerror(errno)) + ")");
  std::ostringstream buf;
  buf << in.rdbuf();
  if (in.bad()) throw std::runtime_error(path + ": read error");
  return read_poscar(buf.str(), path);
}

bool is_poscar_name(const std::string& path) {
  std::string f = std::filesystem::path(path).filename().string();
  for (char& ch : f) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  auto ends = [&](const std::string& e) {
    return f.size() >= e.size() && f.compare(f.size() - e.size(), e.size(), e) == 0;
  };
  if (ends(".VASP") || ends(".POSCAR")) return true;
  for (const char* stem : {"POSCAR", "CONTCAR"}) {  // alone, or joined by '_', '.', '-' to a name
    const std::string s = stem;
    const auto at = f.find(s);
    if (at == std::string::npos) continue;
    const bool left = at == 0 || f[at - 1] == '_' || f[at - 1] == '.' || f[at - 1] == '-';
    const std::size_t end = at + s.size();
    const bool right = end == f.size() || f[end] == '_' || f[end] == '.' || f[end] == '-';
    if (left && right && !ends(".CIF")) return true;
  }
  return false;
}

FoundSpaceGroup find_space_group(const Structure& s, double symprec) {
  FoundSpaceGroup f;
  f.symprec = symprec;
  SpglibDataset* ds = atoms_dataset(s, {0, 0, 0}, symprec);
  if (!ds) return f;
  f.number = ds->spacegroup_number;
  f.hall_number = ds->hall_number;
  spg_free_dataset(ds);
  return f;
}

}  // namespace sgv
