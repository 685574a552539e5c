// The layer group of a 2D material: a slab with vacuum along c (a monolayer cell as DFT codes and the 2D
// databases write it). The operations of the cell's space group (spglib, from the atoms) that keep the slab,
// that is all of them with the origin along c moved to the slab's centre, are matched against the 80 layer
// groups of ITE in their standard settings (docs/subperiodic.md).
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sgv/structure/structure.hpp"

namespace sgv {

struct LayerIdentification {
  int number = 0;              // ITE's layer group number, 1..80
  std::string hm;              // ITE's short symbol: "p 6/m m m"
  int space_group_number = 0;  // spglib's type of the cell with its vacuum (ITE 1.2.5: the layer group's)
  // x_ITE = P (x - origin) + p for fractional x of the file: P exact, block diagonal (c to +-c), p exact in
  // the plane and 0 along c; `origin` (fractional, not exact) is the slab's centre along c and in the plane a
  // point where the translations are ITA's (spglib's standard origin), which a P 1 file need not have at 0.
  SettingTransform transform;
  ga::Vec3 origin{};
  double z_centre = 0;         // the slab's centre, fractional along c in [0, 1)
  double thickness = 0;        // angstrom: from the lowest to the highest nucleus along the normal
  double vacuum = 0;           // angstrom: the empty gap along the normal, c - thickness
  std::vector<Op> operations;  // the layer group in the file's cell with the origin at `origin`
};

// The smallest gap along c that counts as vacuum: interlayer gaps of layered bulk crystals (graphite's
// 3.35 angstrom between atom planes, MoS2's 3.0) stay below it.
constexpr double kMinVacuum = 5.0;

// Throws std::invalid_argument, one line, for a structure that is not one slab: c not perpendicular to a and
// b, no gap of `min_vacuum` angstrom along c, two such gaps (two slabs in the cell), or symmetry that does
// not keep the slab's plane.
LayerIdentification identify_layer_group(const Structure& s, double min_vacuum = kMinVacuum,
                                         double symprec = 1e-2);

// The slab as drawn with its layer group (docs/subperiodic.md): the file's cell and setting with the origin
// moved to `origin` (x' = x - origin, a and b wrapped to [0, 1), z to the slab about z' = 0), c shortened to
// kSlabMargin beyond the half thickness (the scene's slab z' in [-1, 1], scene_box); `group` the layer group
// made in that cell's ITE setting and conjugated into it (conjugated_group), `ops` its operations. The
// atoms keep their Cartesian places relative to the elements; the cell's other fields are those of `s`.
constexpr double kSlabMargin = 1.5;  // angstrom
Structure layer_structure(const Structure& s, const LayerIdentification& l);

nlohmann::json layer_json(const LayerIdentification& l);
std::string layer_text(const LayerIdentification& l);

}  // namespace sgv
