// glTF 2.0 exporter of the format-neutral scene (include/sgv/scene/scene.hpp). Knows no crystallography.
//
// Node i of the scene is node i of the file (the contract's `moving_nodes` stay valid); nodes the exporter
// adds (expanded instances, mirrored instance groups) come after them. Rules followed
// (shared/reference/viewers.md): TRS on every node (never `matrix`), min/max on positions and animation
// inputs, no byteStride on animation accessors, 4-byte aligned buffer views, one buffer (the GLB BIN chunk,
// or the .bin beside a .gltf). The same scene and options give the same bytes.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "sgv/scene/scene.hpp"

namespace sgv::exporters {

// Everything that changes what the file looks like; handed down unchanged. The default is the profile that
// opens everywhere (Debian's Blender 3.4 included): no extension at all.
struct GltfOptions {
  bool draco = false;            // KHR_draco_mesh_compression for triangle meshes (required: no fallback)
  bool instancing = false;       // EXT_mesh_gpu_instancing for Node::instances (required: no fallback)
  bool quantize = false;         // KHR_mesh_quantization: int8 normals on uncompressed meshes (required)
  int draco_position_bits = 14;  // Draco quantisation of positions over the mesh's bounding box
  int draco_normal_bits = 10;
  int draco_speed = 5;  // libdraco's speed option, 0 (smallest) .. 10 (fastest)
  // Smaller JSON: node transforms written at float precision (the shortest decimal that reads back to the
  // same float32, what viewers compute with) and animation samplers with the same key values share one
  // accessor.
  bool compact_json = false;
};

// "default" (no extensions) or "web" (draco + instancing + quantize + compact_json). Throws
// std::invalid_argument otherwise.
GltfOptions gltf_profile(const std::string& name);

// The binary glTF (.glb) file: header, JSON chunk, BIN chunk.
std::vector<std::uint8_t> to_glb(const scene::Scene& scene, const GltfOptions& options = {});

// The text glTF: JSON referring to its buffer by `bin_uri` (a file name beside it) and that buffer's bytes
// (empty, and no buffer in the JSON, when the scene has no data).
struct GltfFiles {
  std::string json;
  std::vector<std::uint8_t> bin;
};
GltfFiles to_gltf(const scene::Scene& scene, const std::string& bin_uri, const GltfOptions& options = {});

// Writes `path` atomically: .glb, or .gltf with a .bin of the same stem beside it (both appear or neither).
// Throws std::invalid_argument for another extension or a malformed scene, std::runtime_error if writing
// fails.
void write_gltf(const scene::Scene& scene, const std::string& path, const GltfOptions& options = {});

}  // namespace sgv::exporters
