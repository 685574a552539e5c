// A structure's name and formula for titles (StructureAbout, structure.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>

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

std::string formula_of(const Structure& s, int* z) {
  if (!s.about.formula_sum.empty()) {
    if (z) *z = s.about.z;
    return s.about.formula_sum;
  }
  return hill_formula(s, s.about.z, z);
}

}  // namespace sgv
