// Expansion of the asymmetric unit to the full cell (special positions once, coordinates in [0, 1)).
#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "sgv/ga/linalg.hpp"
#include "sgv/structure/structure.hpp"

namespace sgv {
namespace {

using Vec3 = ga::Vec3;

double wrap01(double x) {
  x -= std::floor(x);
  x = std::round(x * 1e12) / 1e12;  // 1 - 0.85228 prints as 0.14772
  if (x >= 1) x = 0;
  return x;
}

// Fractional affine maps of the operations the cell is expanded with.
struct FractMap {
  double W[3][3];
  double w[3];
};

// The versors as fractional maps in the cell they are expressed in: W = B^-1 R B, w = B^-1 t (R, t
// Cartesian).
std::vector<FractMap> maps_of(const SpaceGroup& g) {
  const ga::Mat3 Bi = ga::inverse(g.basis);
  std::vector<FractMap> maps(g.operations.size());
  for (size_t k = 0; k < g.operations.size(); ++k) {
    const ga::Mat4 M = ga::to_matrix(g.operations[k].versor);
    const ga::Mat3 W = ga::mul(ga::mul(Bi, ga::linear_part(M)), g.basis);
    const Vec3 w = ga::mul(Bi, ga::translation_part(M));
    for (int i = 0; i < 3; ++i) {
      maps[k].w[i] = w[i];
      for (int j = 0; j < 3; ++j) maps[k].W[i][j] = W[i][j];
    }
  }
  return maps;
}

std::string fmt(const Vec3& x) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.4f, %.4f, %.4f)", x[0], x[1], x[2]);
  return buf;
}

}  // namespace

double fract_distance(const Vec3& a, const Vec3& b) {
  double m = 0;
  for (int i = 0; i < 3; ++i) {
    double d = a[i] - b[i];
    d -= std::round(d);
    m = std::max(m, std::abs(d));
  }
  return m;
}

Vec3 cartesian(const Cell& c, const Vec3& f) {
  return ga::mul(cell_basis(c), f);
}

double occupancy_sum(const Structure& s) {
  double n = 0;
  for (const auto& a : s.atoms) n += a.occupancy;
  return n;
}

int position_count(const Structure& s) {
  int n = 0;
  for (const auto& a : s.atoms) n = std::max(n, a.position + 1);
  return n;
}

void expand_structure(Structure& s) {
  const std::vector<FractMap> maps = maps_of(s.group);
  const int order = static_cast<int>(maps.size());
  const double length[3] = {s.cell.a, s.cell.b, s.cell.c};
  s.atoms.clear();
  for (size_t si = 0; si < s.sites.size(); ++si) {
    const AtomSite& site = s.sites[si];
    std::vector<Vec3> images{
        {wrap01(site.fract[0]), wrap01(site.fract[1]), wrap01(site.fract[2])}};  // listed first
    // A moment is an axial vector, reversed by time reversal: m' = theta det(W) D W D^-1 m, D = diag(a, b,
    // c): magCIF's components are along the unit vectors of the axes.
    std::vector<Vec3> moments{site.moment};
    for (size_t k = 0; k < maps.size(); ++k) {
      const FractMap& m = maps[k];
      Vec3 x{};
      for (int i = 0; i < 3; ++i) {
        x[i] = m.w[i];
        for (int j = 0; j < 3; ++j) x[i] += m.W[i][j] * site.fract[j];
        x[i] = wrap01(x[i]);
      }
      bool dup = false;
      for (const auto& y : images)
        if (fract_distance(x, y) < kPositionTolerance) {
          dup = true;
          break;
        }
      if (!dup) {
        images.push_back(x);
        const Op& op = s.group.operations[k].op;
        auto it = std::find(s.ops.begin(), s.ops.end(), op);
        int theta = it != s.ops.end() && size_t(it - s.ops.begin()) < s.time_reversal.size()
                        ? s.time_reversal[it - s.ops.begin()]
                        : 1;
        Vec3 mm{};
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j)
            if (op.rot[i][j])
              mm[i] += theta * op.det() * op.rot[i][j] * length[i] / length[j] * site.moment[j];
        moments.push_back(mm);
      }
    }
    // orbit-stabiliser: the multiplicity divides the group order (modulo lattice translations)
    if (order % static_cast<int>(images.size()) != 0)
      s.warnings.push_back("site " + site.label + " at " + fmt(site.fract) + " gives " +
                           std::to_string(images.size()) + " atoms, not a divisor of " +
                           std::to_string(order) + ": coordinates near, but not on, a special position?");
    for (size_t n = 0; n < images.size(); ++n) {
      const Vec3& x = images[n];
      Atom a;
      a.label = site.label;
      a.element = site.element;
      a.z = site.z;
      a.fract = x;
      a.occupancy = site.occupancy;
      a.site = static_cast<int>(si);
      a.moment = moments[n];
      s.atoms.push_back(std::move(a));
    }
  }
  // Distinct positions: atoms of different sites at one place (mixed occupancy) share an index. Bucketed by
  // rounded coordinates so that big cells stay fast.
  const int nb = 50;  // buckets per axis: 0.02 > tolerance
  std::map<std::array<int, 3>, std::vector<int>> buckets;
  int next = 0;
  for (size_t k = 0; k < s.atoms.size(); ++k) {
    Atom& a = s.atoms[k];
    std::array<int, 3> key;
    for (int i = 0; i < 3; ++i) key[i] = std::min(nb - 1, static_cast<int>(a.fract[i] * nb));
    int found = -1;
    for (int dx = -1; dx <= 1 && found < 0; ++dx)
      for (int dy = -1; dy <= 1 && found < 0; ++dy)
        for (int dz = -1; dz <= 1 && found < 0; ++dz) {
          std::array<int, 3> k2{(key[0] + dx + nb) % nb, (key[1] + dy + nb) % nb, (key[2] + dz + nb) % nb};
          auto it = buckets.find(k2);
          if (it == buckets.end()) continue;
          for (int j : it->second)
            if (fract_distance(s.atoms[j].fract, a.fract) < kPositionTolerance) {
              found = s.atoms[j].position;
              break;
            }
        }
    a.position = found >= 0 ? found : next++;
    buckets[key].push_back(static_cast<int>(k));
  }
  // Sites that share a position with more than full occupancy in total are listed twice, or wrong.
  std::vector<double> occ(next, 0.0);
  std::vector<int> first(next, -1);
  for (size_t k = 0; k < s.atoms.size(); ++k) {
    occ[s.atoms[k].position] += s.atoms[k].occupancy;
    if (first[s.atoms[k].position] < 0) first[s.atoms[k].position] = static_cast<int>(k);
  }
  std::vector<bool> warned(s.sites.size(), false);
  for (size_t k = 0; k < s.atoms.size(); ++k) {
    const Atom& a = s.atoms[k];
    const Atom& f = s.atoms[first[a.position]];
    if (occ[a.position] > 1.01 && f.site != a.site && !warned[a.site]) {
      warned[a.site] = true;
      s.warnings.push_back("sites " + f.label + " and " + a.label + " overlap at " + fmt(a.fract) +
                           " with a total occupancy of " + std::to_string(occ[a.position]));
    }
  }
}

}  // namespace sgv
