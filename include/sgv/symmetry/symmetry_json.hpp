// JSON for `sgv info`: operations with their analysis, symmetry elements, and a whole space group
// (stable field names: other tools read them).
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "sgv/symmetry/elements.hpp"
#include "sgv/symmetry/plane_group.hpp"
#include "sgv/symmetry/point_group.hpp"
#include "sgv/symmetry/space_group.hpp"
#include "sgv/symmetry/wyckoff.hpp"

namespace sgv {

nlohmann::json fraction_json(const Rational& r);  // 0 -> 0, 2 -> 2, 1/4 -> "1/4"
nlohmann::json location_json(const Location& loc);
// {xyz (translation in [0,1)), seitz, ita, type, order, sense, axis ([u,v,w] or null), intrinsic, glide,
//  double_glide, location {kind, point, direction | normal, text}}
nlohmann::json operation_json(const OpInfo& info);
// {kind, symbol, label, order, location, operations [ITA symbols], xyz [...], clip {kind, vertices}}
nlohmann::json element_json(const SymmetryElement& el);
// The whole `sgv info --json` object: number, hall_number, hm, hall, setting, geometric_symbol,
// crystal_system, lattice, point_group {hm, geometric_symbol, order}, generators [{versor, xyz}], operations,
// elements (box), wyckoff.
nlohmann::json space_group_json(const SpaceGroup& g, const Box& box = {});
// [{letter, multiplicity, site_symmetry, coordinates ["x,1/4,z", ...: all points of the cell]}], a first.
nlohmann::json wyckoff_json(const std::vector<WyckoffPosition>& positions);
// `sgv info GROUP --wyckoff`: ITA's table (general position first, the centring vectors once, one block).
std::string wyckoff_text(const SpaceGroup& g);
// The same for positions and the centring translations of their coordinate blocks (a layer group's).
std::string wyckoff_text(const std::vector<WyckoffPosition>& positions, const std::vector<Op>& centring);
// A readable summary for `sgv info GROUP` without --json.
std::string space_group_text(const SpaceGroup& g, const Box& box = {});

// `sgv info --point-group HM --json`: {hm, geometric_symbol, order, operations [{xyz}]}
nlohmann::json point_group_json(const PointGroup& g);
std::string point_group_text(const PointGroup& g);
// `sgv info --plane-group N --json`: {number, hm, geometric_symbol, point_group, order, operations [{xyz}]}
// with xyz in the plane's "x,y" form.
nlohmann::json plane_group_json(const PlaneGroup& g);
std::string plane_group_text(const PlaneGroup& g);

}  // namespace sgv
