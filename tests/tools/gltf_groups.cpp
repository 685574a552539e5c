// Exports space groups (standard settings, default scene options) as glTF through the scene builder and the
// exporter, for the CTest tests that check real scenes with the validator, three.js and Blender:
//   gltf_groups OUTDIR [--profile default|web] [--gltf] all | N...   ->  OUTDIR/N.glb (or N.gltf + N.bin)
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "gltf/gltf_exporter.hpp"
#include "sgv/scene/build.hpp"
#include "sgv/symmetry/space_group.hpp"

int main(int argc, char** argv) {
  try {
    if (argc < 3) throw std::invalid_argument("usage: gltf_groups OUTDIR [--profile P] [--gltf] all | N...");
    const std::string dir = argv[1];
    sgv::exporters::GltfOptions options;
    std::string ext = ".glb";
    std::vector<int> numbers;
    for (int i = 2; i < argc; ++i) {
      std::string a = argv[i];
      if (a == "--profile" && i + 1 < argc) options = sgv::exporters::gltf_profile(argv[++i]);
      else if (a == "--gltf") ext = ".gltf";
      else if (a == "all") for (int n = 1; n <= 230; ++n) numbers.push_back(n);
      else numbers.push_back(std::stoi(a));
    }
    std::filesystem::create_directories(dir);
    for (int n : numbers) {
      auto group = sgv::make_space_group(sgv::standard_hall_number(n));
      auto scene = sgv::scene::build_group_scene(group, sgv::scene::SceneOptions{});
      sgv::exporters::write_gltf(scene, dir + "/" + std::to_string(n) + ext, options);
    }
  } catch (const std::exception& e) {
    std::cerr << "gltf_groups: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
