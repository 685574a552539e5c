// The format-neutral scene: plain structs that every exporter (glTF, USD, HTML) reads and that the scene
// builder (crystallography -> scene) fills. Nothing here knows crystallography or a file format.
//
// Conventions: right-handed, Y up (the crystal's c axis is drawn up), 1 unit = 1 angstrom for real
// structures; rotations are unit quaternions stored (x, y, z, w) as in glTF; colours are linear RGBA in [0,
// 1].
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace sgv::scene {

struct Diagram;  // diagram.hpp: ITA's 2D diagrams, a format-neutral picture

using Vec3f = std::array<float, 3>;
using Quat = std::array<double, 4>;  // x, y, z, w
using Vec3d = std::array<double, 3>;

struct Color {
  float r = 1, g = 1, b = 1, a = 1;
};

struct Material {
  std::string name;
  Color base_color;
  float metallic = 0.0f;
  float roughness = 0.5f;
  Color emissive{0, 0, 0, 1};
  bool double_sided = false;
  bool blend = false;  // alpha blending (translucent planes); otherwise opaque
};

enum class PrimitiveMode { Triangles, Lines };

// One indexed primitive with its material. Meshes are shared by every node that shows the same geometry.
struct Mesh {
  std::string name;
  std::vector<Vec3f> positions;
  std::vector<Vec3f> normals;          // one per position (empty for lines)
  std::vector<std::uint32_t> indices;  // triangles (3 per face) or line segments (2 per segment)
  PrimitiveMode mode = PrimitiveMode::Triangles;
  int material = -1;
};

// Translation, rotation, scale applied as T * R * S (glTF). Negative scale mirrors.
struct Transform {
  Vec3d translation{0, 0, 0};
  Quat rotation{0, 0, 0, 1};
  Vec3d scale{1, 1, 1};
};

struct Node {
  std::string name;  // readable in Blender's outliner, unique in the scene, at most 63 characters
  Transform transform;
  int mesh = -1;
  std::vector<int> children;
  // When non-empty, the node draws `mesh` once per instance (each relative to the node). Exporters write
  // GPU instancing where the profile allows, and otherwise plain child nodes.
  std::vector<Transform> instances;
  // Optional readable names of the instances (same length as `instances` or empty), for exporters that write
  // them as child nodes (e.g. "motif -y+1/4,x+1/4,z+1/4").
  std::vector<std::string> instance_names;
  // Instances that differ only in where they stand (a supercell's atoms, up to 10^7): float32 translations
  // relative to the node, each scaled by `offset_scale`, no rotation: 12 bytes each instead of a Transform's
  // 80. Used instead of `instances` (a node has one or the other) and without instance names; the glTF
  // exporter writes them as they are (EXT_mesh_gpu_instancing TRANSLATION).
  std::vector<Vec3f> instance_offsets;
  Vec3f offset_scale{1, 1, 1};
  nlohmann::json extras = nlohmann::json::object();
};

enum class Path { Translation, Rotation, Scale };
enum class Interpolation { Linear, Step };

// Keyframes of one node property: times in seconds, values 3 (translation, scale) or 4 (rotation) per key.
struct Channel {
  int node = -1;
  Path path = Path::Translation;
  Interpolation interpolation = Interpolation::Linear;
  std::vector<float> times;
  std::vector<double> values;
};

struct Animation {
  std::string name;  // unique within the scene
  std::vector<Channel> channels;
  nlohmann::json extras = nlohmann::json::object();
};

// How many copies a node draws: its instances of either kind, 0 for none.
inline std::size_t instance_count(const Node& n) {
  return n.instances.empty() ? n.instance_offsets.size() : n.instances.size();
}
// Instance k as a Transform (either kind).
inline Transform instance_transform(const Node& n, std::size_t k) {
  if (!n.instances.empty()) return n.instances[k];
  Transform t;
  for (int i = 0; i < 3; ++i) {
    t.translation[i] = n.instance_offsets[k][i];
    t.scale[i] = n.offset_scale[i];
  }
  return t;
}

struct Scene {
  std::string name;
  std::vector<Material> materials;
  std::vector<Mesh> meshes;
  std::vector<Node> nodes;
  std::vector<int> roots;  // top-level nodes (one per layer)
  std::vector<Animation> animations;
  nlohmann::json extras = nlohmann::json::object();  // goes to scenes[0].extras (glTF), customLayerData (USD)
  // ITA's diagrams of the group for a page beside the 3D view (the HTML writer draws them as SVG), or null
  std::shared_ptr<const Diagram> diagram;
};

}  // namespace sgv::scene
