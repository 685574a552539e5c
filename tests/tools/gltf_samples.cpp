// Writes the synthetic scene (tests/exporters/synthetic_scene.hpp) in every glTF profile, for the CTest tests
// that check files with the real viewers before `sgv export` exists:
//   gltf_samples OUTDIR  ->  synthetic.glb, synthetic.gltf + synthetic.bin, synthetic_draco.glb,
//                            synthetic_instancing.glb, synthetic_quantize.glb, synthetic_web.glb
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "../exporters/synthetic_scene.hpp"
#include "gltf/gltf_exporter.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: gltf_samples OUTDIR\n";
    return 2;
  }
  try {
    const std::string dir = argv[1];
    std::filesystem::create_directories(dir);
    auto s = sgv::test::synthetic_scene();
    using sgv::exporters::GltfOptions;
    GltfOptions draco, inst, quant;
    draco.draco = true;
    inst.instancing = true;
    quant.quantize = true;
    sgv::exporters::write_gltf(s, dir + "/synthetic.glb", {});
    sgv::exporters::write_gltf(s, dir + "/synthetic.gltf", {});
    sgv::exporters::write_gltf(s, dir + "/synthetic_draco.glb", draco);
    sgv::exporters::write_gltf(s, dir + "/synthetic_instancing.glb", inst);
    sgv::exporters::write_gltf(s, dir + "/synthetic_quantize.glb", quant);
    sgv::exporters::write_gltf(s, dir + "/synthetic_web.glb", sgv::exporters::gltf_profile("web"));
  } catch (const std::exception& e) {
    std::cerr << "gltf_samples: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
