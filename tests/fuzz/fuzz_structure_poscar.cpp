// libFuzzer harness: the POSCAR reader (sgv/structure/poscar.hpp) and the P 1 cell expansion, from memory.
// Any input must give a structure or throw std::invalid_argument (the CLI prints it as one line); anything
// else - another exception, a crash, a sanitizer report - is a bug.
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "sgv/structure/poscar.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  try {
    sgv::Structure s = sgv::read_poscar(text, "fuzz.poscar");
    if (s.hall_number != 1 || s.atoms.size() != s.sites.size()) std::abort();
    for (const auto& a : s.atoms)
      for (double x : a.fract)
        if (!(x >= 0 && x < 1)) std::abort();  // the cell is wrapped into [0, 1)
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
