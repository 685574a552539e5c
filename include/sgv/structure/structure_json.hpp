// `sgv info --cif FILE --json`: the structure as JSON (the setting, the file's operations, the sites and
// `atoms`, the full contents of one cell, each {"label", "element", "fract"}).
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "sgv/structure/structure.hpp"

namespace sgv {

nlohmann::json structure_json(const Structure& s);
// The same as readable text for `sgv info --cif FILE` (one atom per line).
std::string structure_text(const Structure& s);

}  // namespace sgv
