// `sgv info --layer-group N | --rod-group N | --frieze-group N [--json]` and `sgv list
// --layer|--rod|--frieze` (stable field names, as for space groups: symmetry_json.hpp).
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "sgv/symmetry/elements.hpp"
#include "sgv/symmetry/subperiodic_group.hpp"

namespace sgv {

// The box the elements are listed in: one cell along the periodic directions, [-1, 1] along the others (the
// layer's slab, the rod's cylinder about its axis, the frieze's band), z in [0, 1] for a frieze; the
// periodic flags set.
Box subperiodic_box(const SubperiodicGroup& g);
// {number, hm, kind, geometric_symbol, periodic [a, b, c], space_group_number, lattice, cell, point_group
// {hm, geometric_symbol, order}, generators [{versor, xyz, multivector}], operations [as space_group_json],
// elements (subperiodic_box)}
nlohmann::json subperiodic_group_json(const SubperiodicGroup& g);
std::string subperiodic_group_text(const SubperiodicGroup& g);
// `sgv list --layer` etc.: [{number, hm, geometric_symbol, point_group, space_group_number}]
nlohmann::json subperiodic_list_json(SubperiodicKind kind);
std::string subperiodic_list_text(SubperiodicKind kind);

}  // namespace sgv
