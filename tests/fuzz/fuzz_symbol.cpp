// libFuzzer harness: the group-name parser (numbers with setting suffixes, Hermann-Mauguin, Hall and
// geometric symbols). Any input must give a Hall number in 1..530 or throw std::invalid_argument.
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

#include "sgv/symmetry/space_group.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    int hall = sgv::find_hall_number(text);
    if (hall < 1 || hall > 530) std::abort();
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
