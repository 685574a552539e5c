// The atoms of one cell handed to spglib (spg_get_dataset): the Cartesian basis (columns a, b, c), the
// fractional positions with `origin` moved to 0, the atomic numbers as types.
#pragma once
#include <array>
#include <vector>

#include "sgv/structure/structure.hpp"

extern "C" {
#include <spglib.h>
}

namespace sgv {

// nullptr when spglib finds no symmetry; the caller frees the dataset (spg_free_dataset).
inline SpglibDataset* atoms_dataset(const Structure& s, const ga::Vec3& origin, double symprec) {
  double lattice[3][3];
  const ga::Mat3 basis = cell_basis(s.cell);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) lattice[i][j] = basis[i][j];
  std::vector<std::array<double, 3>> pos;
  std::vector<int> types;
  for (const Atom& a : s.atoms) {
    pos.push_back({a.fract[0] - origin[0], a.fract[1] - origin[1], a.fract[2] - origin[2]});
    types.push_back(a.z);
  }
  return spg_get_dataset(lattice, reinterpret_cast<double(*)[3]>(pos.data()), types.data(),
                         static_cast<int>(pos.size()), symprec);
}

}  // namespace sgv
