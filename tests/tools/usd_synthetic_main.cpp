// Writes the USD tests' synthetic scene (tests/exporters/usd_synthetic.hpp) as DIR/synthetic.usda and
// DIR/synthetic.usdz, for the tinyusdz parse check in tests/tools/usd.cmake.
#include <exception>
#include <iostream>

#include "../exporters/usd_synthetic.hpp"
#include "usd/usd.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: sgv_usd_synthetic DIR\n";
    return 2;
  }
  try {
    const auto scene = usd_test::synthetic_scene();
    sgv::exporters::write_usd(scene, std::string(argv[1]) + "/synthetic.usda");
    sgv::exporters::write_usd(scene, std::string(argv[1]) + "/synthetic.usdz");
  } catch (const std::exception& e) {
    std::cerr << "sgv_usd_synthetic: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
