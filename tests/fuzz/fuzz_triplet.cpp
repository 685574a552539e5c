// libFuzzer harness: the coordinate-triplet parser (CIF operation loops, `sgv info` xyz). Any input must
// either parse into a unimodular operation that prints and re-parses to itself, or throw
// std::invalid_argument.
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

#include "sgv/symmetry/op.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    sgv::Op op = sgv::parse_triplet(text);
    if (op.det() != 1 && op.det() != -1) std::abort();
    if (sgv::parse_triplet(op.triplet()) != op) std::abort();  // round trip
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
