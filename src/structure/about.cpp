// A structure's name and formula for titles (StructureAbout, structure.hpp).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <sstream>

#include "sgv/structure/structure.hpp"

namespace sgv {

std::string display_name(const Structure& s) {
  for (const std::string* n : {&s.about.mineral_name, &s.about.common_name, &s.about.systematic_name})
    if (!n->empty()) return *n;
  return s.block;
}

namespace {

std::string count_text(double n) {
  if (std::fabs(n - std::round(n)) < 1e-6) return n == 1 ? "" : std::to_string(std::lround(n));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", n);
  return buf;
}

}  // namespace

std::string hill_formula(const Structure& s, int z, int* z_found) {
  std::map<std::string, double> count;  // element -> occupancy sum in one cell
  for (const auto& a : s.atoms) count[a.element] += a.occupancy;
  if (z <= 0) {  // the greatest common divisor of the counts, when they are all whole numbers
    long g = 0;
    for (const auto& [el, n] : count) {
      if (std::fabs(n - std::round(n)) > 1e-6) {
        g = 1;
        break;
      }
      g = std::gcd(g, std::lround(n));
    }
    z = g > 0 ? int(g) : 1;
  }
  if (z_found) *z_found = z;
  std::vector<std::string> order;
  bool carbon = count.count("C") > 0;
  if (carbon) order.push_back("C");
  if (carbon && count.count("H")) order.push_back("H");
  for (const auto& [el, n] : count)  // std::map: alphabetical
    if (std::find(order.begin(), order.end(), el) == order.end()) order.push_back(el);
  std::string out;
  for (const auto& el : order) out += (out.empty() ? "" : " ") + el + count_text(count[el] / z);
  return out;
}

// Z from the file's formula when it does not state Z: the one whole number n with cell count = n x formula
// count for every element (0 when there is none, e.g. a formula that is not the cell's).
int z_from_formula(const Structure& s, const std::string& formula) {
  std::map<std::string, double> cell, unit;
  for (const auto& a : s.atoms) cell[a.element] += a.occupancy;
  std::istringstream in(formula);
  for (std::string tok; in >> tok;) {
    std::size_t k = 0;
    while (k < tok.size() && std::isalpha(static_cast<unsigned char>(tok[k]))) ++k;
    if (k == 0) return 0;
    char* end = nullptr;
    double n = k < tok.size() ? std::strtod(tok.c_str() + k, &end) : 1;
    if (k < tok.size() && (*end != '\0' || !(n > 0))) return 0;
    unit[tok.substr(0, k)] += n;
  }
  if (unit.empty() || unit.size() != cell.size()) return 0;
  double z = 0;
  for (const auto& [el, n] : unit) {
    auto it = cell.find(el);
    if (it == cell.end()) return 0;
    double r = it->second / n;
    if (z == 0) z = r;
    if (std::fabs(r - z) > 1e-3 * z) return 0;
  }
  return std::fabs(z - std::round(z)) < 1e-3 && z >= 1 ? int(std::lround(z)) : 0;
}

std::string formula_of(const Structure& s, int* z) {
  if (!s.about.formula_sum.empty()) {
    if (z) *z = s.about.z > 0 ? s.about.z : z_from_formula(s, s.about.formula_sum);
    return s.about.formula_sum;
  }
  return hill_formula(s, s.about.z, z);
}

}  // namespace sgv
