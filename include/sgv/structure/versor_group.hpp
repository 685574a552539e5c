// The versor group of a listed setting written in another setting of the same crystal (a file's own cell,
// origin and axes): every operation conjugated by the setting transformation, x_listed = P x_file + p.
#pragma once
#include "sgv/structure/structure.hpp"

namespace sgv {

// The cell of the listed setting for a file cell: the listed basis is (a b c)_file P^-1 (ITA 1.5.1.1).
Cell listed_cell(const Cell& file_cell, const SettingTransform& t);

// The Cartesian isometry from the file's frame (cell_basis(file_cell)) to the listed setting's frame
// (cell_basis(listed_cell)): y = R x + B_listed p, with R = B_listed P B_file^-1 a rotation.
ga::Mat4 listed_frame(const Cell& file_cell, const SettingTransform& t);

// One operation of the listed setting as the same isometry in the file's setting: the Op (P, p)^-1 (W, w) (P,
// p) (wrapped), the versor M^-1 V M (first M, then V, then M^-1; `vm` is listed_frame's M as a versor), the
// translator of the wrapping included.
Operation conjugate(const Operation& g, const SettingTransform& t, const ga::EuclideanVersor& vm,
                    const Cell& file_cell);

// make_space_group(hall_number, listed_cell) with every operation, generator and centring translation
// conjugated into the file's setting (duplicates modulo the file's lattice removed); `cell` and `basis` are
// the file's. For the identity transformation this is make_space_group(hall_number, file_cell) itself.
SpaceGroup versor_group(int hall_number, const Cell& file_cell, const SettingTransform& t);
// Any group `listed` (a layer group, ...) made in listed_cell(file_cell, t), conjugated the same way.
SpaceGroup conjugated_group(SpaceGroup listed, const Cell& file_cell, const SettingTransform& t);

}  // namespace sgv
