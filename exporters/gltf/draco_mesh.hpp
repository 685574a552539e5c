// One triangle mesh compressed with libdraco (KHR_draco_mesh_compression), and what the glTF accessors must
// say about it: Draco may reorder and re-count vertices, so the counts and bounds are read back from a
// decode.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "sgv/scene/scene.hpp"

namespace sgv::exporters {

struct DracoMesh {
  std::vector<std::uint8_t> bytes;     // the Draco bitstream (edgebreaker)
  int position_id = -1;                // Draco unique attribute ids, for the extension's `attributes`
  int normal_id = -1;                  // -1 when the mesh has no normals
  std::size_t vertex_count = 0;        // decoded
  std::size_t index_count = 0;         // decoded, 3 per triangle
  std::array<double, 3> min{}, max{};  // decoded positions
};

// Throws std::runtime_error if libdraco fails.
DracoMesh draco_encode(const scene::Mesh& mesh, int position_bits, int normal_bits, int speed);

}  // namespace sgv::exporters
