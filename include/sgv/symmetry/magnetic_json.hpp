// JSON and text for `sgv info --magnetic U` and `sgv list --magnetic` (stable field names).
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "sgv/symmetry/elements.hpp"
#include "sgv/symmetry/magnetic_group.hpp"

namespace sgv {

// {uni_number, litvin_number, bns_number, bns_symbol, og_number, og_symbol, uni_symbol, number, type, grey,
//  crystal_system, lattice, point_group {hm, order}, generators [{xyz, time_reversal, multivector}],
//  operations [operation_json + {time_reversal, xyzt ("x,y,z,-1", the mCIF form)}, seitz and ita primed],
//  elements [element_json + {time_reversal [per operation], magnetic_symbol ("m'", "4'")}, operations
//  primed]}.
// A grey group (type II) lists each operation twice (both signs) and each element once, unprimed.
nlohmann::json magnetic_group_json(const MagneticSpaceGroup& g, const Box& box = {});
std::string magnetic_group_text(const MagneticSpaceGroup& g, const Box& box = {});
// `sgv list --magnetic`: [{uni_number, bns_number, bns_symbol, og_number, og_symbol, number, type}] or a
// table.
std::string magnetic_list(bool json);

}  // namespace sgv
