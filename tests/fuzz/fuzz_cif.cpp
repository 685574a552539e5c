// libFuzzer harness: the CIF path (gemmi's parser, then the structure stage: cell, symmetry, atom sites, cell
// expansion), from memory. Any input must give a structure or throw std::invalid_argument /
// std::runtime_error (the CLI prints those as one line); anything else - another exception, a crash, a
// sanitizer report - is a bug.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "sgv/structure/structure.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  try {
    sgv::Structure s = sgv::read_structure(text, "fuzz.cif");
    if (s.hall_number < 1 || s.hall_number > 530) std::abort();
    for (const auto& a : s.atoms)
      for (double x : a.fract)
        if (!(x >= 0 && x < 1)) std::abort();  // the full cell is wrapped into [0, 1)
  } catch (const std::invalid_argument&) {
  } catch (const std::runtime_error&) {
  }
  return 0;
}
