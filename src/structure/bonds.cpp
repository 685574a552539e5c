#include "sgv/structure/bonds.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

#include "sgv/ga/linalg.hpp"
#include "sgv/memory.hpp"
#include "sgv/structure/periodic_table.hpp"

namespace sgv {

namespace {

// Calls f(atom index, offset) for every displayed atom, atom by atom; returns an upper bound of their number
// first through `reserve`.
template <typename F>
void for_each_display_atom(const Structure& s, const IVec3& cells, const std::array<bool, 3>& repeats,
                           double tol, const std::function<void(size_t)>& reserve, F f) {
  for (int n : cells)
    if (n < 1 || n > 1000)
      throw std::invalid_argument("number of cells " + std::to_string(n) + " is not in 1..1000");
  reserve(s.atoms.size() * static_cast<size_t>(cells[0] + 1) * static_cast<size_t>(cells[1] + 1) *
          static_cast<size_t>(cells[2] + 1));
  for (size_t k = 0; k < s.atoms.size(); ++k) {
    const Atom& a = s.atoms[k];
    // Offsets per axis: the cells of the block, plus the far boundary for atoms on a near boundary (x ~ 0),
    // plus the near boundary for atoms just below 1 (x ~ 1).
    std::vector<int> offs[3];
    for (int i = 0; i < 3; ++i) {
      for (int c = 0; c < cells[i]; ++c) offs[i].push_back(c);
      if (repeats[i] && a.fract[i] < tol) offs[i].push_back(cells[i]);
      if (repeats[i] && a.fract[i] > 1 - tol) offs[i].push_back(-1);
    }
    for (int i : offs[0])
      for (int j : offs[1])
        for (int l : offs[2]) f(static_cast<int>(k), IVec3{i, j, l});
  }
}

}  // namespace

std::vector<DisplayAtom> display_atoms(const Structure& s, const IVec3& cells, bool boundary_repeats,
                                       double tol) {
  return display_atoms(s, cells, {boundary_repeats, boundary_repeats, boundary_repeats}, tol);
}

std::vector<DisplayAtom> display_atoms(const Structure& s, const IVec3& cells,
                                       const std::array<bool, 3>& repeats, double tol) {
  const ga::Mat3 B = cell_basis(s.cell);  // once, not per atom (cos/sin of the cell angles)
  std::vector<DisplayAtom> out;
  for_each_display_atom(
      s, cells, repeats, tol,
      [&](size_t n) {
        out.reserve(n);
        advise_huge_pages(out);  // above malloc's mmap threshold (32 MiB) nothing else advises them
      },
      [&](int k, const IVec3& o) {
        const Atom& a = s.atoms[k];
        DisplayAtom d;
        d.atom = k;
        d.offset = o;
        d.fract = {a.fract[0] + o[0], a.fract[1] + o[1], a.fract[2] + o[2]};
        d.cart = ga::mul(B, d.fract);  // = cartesian(s.cell, d.fract)
        out.push_back(d);
      });
  return out;
}

std::vector<AtomOffset> display_offsets(const Structure& s, const IVec3& cells, bool boundary_repeats,
                                        double tol) {
  return display_offsets(s, cells, {boundary_repeats, boundary_repeats, boundary_repeats}, tol);
}

std::vector<AtomOffset> display_offsets(const Structure& s, const IVec3& cells,
                                        const std::array<bool, 3>& repeats, double tol) {
  std::vector<AtomOffset> out;
  for_each_display_atom(
      s, cells, repeats, tol,
      [&](size_t n) {
        out.reserve(n);
        advise_huge_pages(out);
      },
      [&](int k, const IVec3& o) {
        out.push_back({k, o});
      });
  return out;
}

std::vector<Bond> find_bonds(const Structure& s, const std::vector<DisplayAtom>& atoms,
                             const BondOptions& opt) {
  std::vector<Bond> bonds;
  if (atoms.empty()) return bonds;
  if (!(opt.factor > 0) || !(opt.min_factor >= 0) || opt.min_factor >= opt.factor)
    throw std::invalid_argument("bond cut-off factor must be positive and above the minimum factor");
  std::vector<double> r(atoms.size());
  double rmax = 0;
  for (size_t k = 0; k < atoms.size(); ++k) {
    r[k] = element(s.atoms.at(atoms[k].atom).z).covalent_radius;
    rmax = std::max(rmax, r[k]);
  }
  // Uniform grid with cells as large as the longest possible bond: neighbours are in the 27 cells around.
  const double h = std::max(1e-3, 2 * rmax * opt.factor);
  ga::Vec3 lo = atoms[0].cart, hi = atoms[0].cart;
  for (const auto& a : atoms)
    for (int i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], a.cart[i]);
      hi[i] = std::max(hi[i], a.cart[i]);
    }
  long dim[3];
  for (int i = 0; i < 3; ++i) dim[i] = std::max<long>(1, static_cast<long>((hi[i] - lo[i]) / h) + 1);
  auto cell_of = [&](const ga::Vec3& p, int i) {
    return std::min<long>(dim[i] - 1, static_cast<long>((p[i] - lo[i]) / h));
  };
  // counting sort of the atoms into grid cells (a cell list: start index per cell)
  const long ncell = dim[0] * dim[1] * dim[2];
  std::vector<long> key(atoms.size());
  std::vector<int> start(ncell + 1, 0), order(atoms.size());
  for (size_t k = 0; k < atoms.size(); ++k) {
    key[k] =
        (cell_of(atoms[k].cart, 0) * dim[1] + cell_of(atoms[k].cart, 1)) * dim[2] + cell_of(atoms[k].cart, 2);
    ++start[key[k] + 1];
  }
  for (long c = 0; c < ncell; ++c) start[c + 1] += start[c];
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (size_t k = 0; k < atoms.size(); ++k) order[fill[key[k]]++] = static_cast<int>(k);
  }
  for (size_t k = 0; k < atoms.size(); ++k) {
    long c0 = cell_of(atoms[k].cart, 0), c1 = cell_of(atoms[k].cart, 1), c2 = cell_of(atoms[k].cart, 2);
    for (long x = std::max(0L, c0 - 1); x <= std::min(dim[0] - 1, c0 + 1); ++x)
      for (long y = std::max(0L, c1 - 1); y <= std::min(dim[1] - 1, c1 + 1); ++y)
        for (long z = std::max(0L, c2 - 1); z <= std::min(dim[2] - 1, c2 + 1); ++z) {
          long c = (x * dim[1] + y) * dim[2] + z;
          for (int q = start[c]; q < start[c + 1]; ++q) {
            int j = order[q];
            if (j <= static_cast<int>(k)) continue;
            double d2 = 0;
            for (int i = 0; i < 3; ++i) {
              double d = atoms[j].cart[i] - atoms[k].cart[i];
              d2 += d * d;
            }
            double sum = r[k] + r[j];
            double d = std::sqrt(d2);
            if (d <= opt.factor * sum && d > opt.min_factor * sum)
              bonds.push_back({static_cast<int>(k), j, d});
          }
        }
  }
  std::sort(bonds.begin(), bonds.end(),
            [](const Bond& a, const Bond& b) { return a.a != b.a ? a.a < b.a : a.b < b.b; });
  return bonds;
}

}  // namespace sgv
