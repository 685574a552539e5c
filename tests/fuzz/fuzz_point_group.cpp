// libFuzzer harness: the point-group name parser (Hermann-Mauguin and geometric symbols) and the --layers
// list parser. Any input must give a group of a crystallographic order (1..48) / a list of known layers, or
// throw std::invalid_argument.
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

#include "sgv/scene/build.hpp"
#include "sgv/symmetry/point_group.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    sgv::PointGroup pg = sgv::make_point_group(text);
    if (pg.order < 1 || pg.order > 48 || 48 % pg.order != 0) std::abort();
  } catch (const std::invalid_argument&) {
  }
  try {
    for (sgv::scene::Layer l : sgv::scene::parse_layers(text))
      if (int(l) < 0 || int(l) >= sgv::scene::kLayerCount) std::abort();
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
