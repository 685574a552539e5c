// sgv: crystallographic groups from versors, exported as animated 3D scenes.
#include "run.hpp"

int main(int argc, char** argv) {
  return sgv::cli::run(argc, argv);
}
