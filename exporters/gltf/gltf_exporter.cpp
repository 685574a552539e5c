#include "gltf/gltf_exporter.hpp"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "common/output_file.hpp"
#include "gltf/draco_mesh.hpp"

namespace sgv::exporters {

namespace {

using scene::Scene;
using scene::Transform;
using ojson = nlohmann::ordered_json;

constexpr const char* kDraco = "KHR_draco_mesh_compression";
constexpr const char* kInstancing = "EXT_mesh_gpu_instancing";
constexpr const char* kQuantization = "KHR_mesh_quantization";
constexpr std::size_t kMaxNameBytes = 63;  // Blender cuts names there

[[noreturn]] void bad_scene(const std::string& what) { throw std::invalid_argument("bad scene: " + what); }

// Cuts a UTF-8 name to at most `limit` bytes without splitting a character.
std::string cut_name(const std::string& name, std::size_t limit) {
  if (name.size() <= limit) return name;
  std::size_t n = limit;
  while (n > 0 && (static_cast<unsigned char>(name[n]) & 0xC0) == 0x80) --n;
  return name.substr(0, n);
}

std::string suffixed_name(const std::string& base, const std::string& suffix) {
  return cut_name(base, kMaxNameBytes > suffix.size() ? kMaxNameBytes - suffix.size() : 0) + suffix;
}

bool is_mirror(const Transform& t) { return t.scale[0] * t.scale[1] * t.scale[2] < 0; }

// M^-1 * t for the mirror M = diag(-1, 1, 1): T(Mt) (M R M) S(-sx, sy, sz), a transform of positive determinant
// when t is mirrored. M R M is the rotation about the reflected axis by the opposite angle: (x, -y, -z, w).
Transform unmirrored(const Transform& t) {
  Transform u = t;
  u.translation[0] = -t.translation[0];
  u.rotation = {t.rotation[0], -t.rotation[1], -t.rotation[2], t.rotation[3]};
  u.scale[0] = -t.scale[0];
  return u;
}

void set_trs(tinygltf::Node& n, const Transform& t) {
  if (t.translation != scene::Vec3d{0, 0, 0}) n.translation.assign(t.translation.begin(), t.translation.end());
  if (t.rotation != scene::Quat{0, 0, 0, 1}) n.rotation.assign(t.rotation.begin(), t.rotation.end());
  if (t.scale != scene::Vec3d{1, 1, 1}) n.scale.assign(t.scale.begin(), t.scale.end());
}

// Percent-encodes a file name for a glTF `uri` (RFC 3986 unreserved characters pass).
std::string uri_encode(const std::string& s) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : s) {
    if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~') {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

// Builds the tinygltf model and its one binary buffer.
struct Builder {
  const Scene& scene;
  const GltfOptions& opt;
  tinygltf::Model model;
  std::vector<std::uint8_t> bin;
  std::map<std::vector<float>, int> time_accessors;  // animation inputs shared between channels
  std::set<std::string> used, required;

  int add_view(const void* data, std::size_t size, int target, int stride = 0) {
    while (bin.size() % 4) bin.push_back(0);
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = bin.size();
    v.byteLength = size;
    v.byteStride = static_cast<std::size_t>(stride);
    v.target = target;
    const auto* p = static_cast<const std::uint8_t*>(data);
    bin.insert(bin.end(), p, p + size);
    model.bufferViews.push_back(v);
    return static_cast<int>(model.bufferViews.size()) - 1;
  }

  int add_accessor(int view, int component, int type, std::size_t count, bool normalized = false,
                   std::vector<double> min = {}, std::vector<double> max = {}) {
    tinygltf::Accessor a;
    a.bufferView = view;
    a.componentType = component;
    a.type = type;
    a.count = count;
    a.normalized = normalized;
    a.minValues = std::move(min);
    a.maxValues = std::move(max);
    model.accessors.push_back(a);
    return static_cast<int>(model.accessors.size()) - 1;
  }

  static void bounds(const std::vector<scene::Vec3f>& p, std::vector<double>& lo, std::vector<double>& hi) {
    lo.assign(3, std::numeric_limits<double>::infinity());
    hi.assign(3, -std::numeric_limits<double>::infinity());
    for (const auto& v : p)
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], double(v[k]));
        hi[k] = std::max(hi[k], double(v[k]));
      }
  }

  int float_vec3(const std::vector<scene::Vec3f>& v, int target, bool with_bounds) {
    int view = add_view(v.data(), v.size() * sizeof(scene::Vec3f), target);
    std::vector<double> lo, hi;
    if (with_bounds) bounds(v, lo, hi);
    return add_accessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, v.size(), false, lo, hi);
  }

  // Normals as normalized int8, padded to 4 bytes per vertex (vertex attributes are 4-byte aligned).
  int int8_normals(const std::vector<scene::Vec3f>& n) {
    std::vector<std::int8_t> q(n.size() * 4, 0);
    for (std::size_t i = 0; i < n.size(); ++i)
      for (int k = 0; k < 3; ++k)
        q[4 * i + k] = static_cast<std::int8_t>(std::lround(std::clamp(n[i][k], -1.0f, 1.0f) * 127.0f));
    int view = add_view(q.data(), q.size(), TINYGLTF_TARGET_ARRAY_BUFFER, 4);
    used.insert(kQuantization);
    required.insert(kQuantization);
    return add_accessor(view, TINYGLTF_COMPONENT_TYPE_BYTE, TINYGLTF_TYPE_VEC3, n.size(), true);
  }

  int indices(const std::vector<std::uint32_t>& idx, std::size_t vertex_count) {
    if (vertex_count <= 65536) {
      std::vector<std::uint16_t> s(idx.begin(), idx.end());
      int view = add_view(s.data(), s.size() * 2, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
      return add_accessor(view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR, s.size());
    }
    int view = add_view(idx.data(), idx.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    return add_accessor(view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, idx.size());
  }

  void check_mesh(const scene::Mesh& m, std::size_t i) {
    std::string what = "mesh " + std::to_string(i) + " '" + m.name + "'";
    if (m.positions.empty()) bad_scene(what + " has no vertices");
    if (!m.normals.empty() && m.normals.size() != m.positions.size())
      bad_scene(what + " has " + std::to_string(m.normals.size()) + " normals for " +
                std::to_string(m.positions.size()) + " positions");
    std::size_t per = m.mode == scene::PrimitiveMode::Triangles ? 3 : 2;
    if (m.indices.empty() || m.indices.size() % per) bad_scene(what + " has an index count not a multiple of " +
                                                               std::to_string(per));
    for (auto k : m.indices)
      if (k >= m.positions.size()) bad_scene(what + " has index " + std::to_string(k) + " out of range");
    if (m.material < -1 || m.material >= static_cast<int>(scene.materials.size()))
      bad_scene(what + " has material " + std::to_string(m.material) + " out of range");
  }

  void add_materials() {
    for (const auto& s : scene.materials) {
      tinygltf::Material m;
      m.name = s.name;
      m.pbrMetallicRoughness.baseColorFactor = {s.base_color.r, s.base_color.g, s.base_color.b, s.base_color.a};
      m.pbrMetallicRoughness.metallicFactor = s.metallic;
      m.pbrMetallicRoughness.roughnessFactor = s.roughness;
      m.emissiveFactor = {s.emissive.r, s.emissive.g, s.emissive.b};
      m.doubleSided = s.double_sided;
      m.alphaMode = s.blend ? "BLEND" : "OPAQUE";
      model.materials.push_back(m);
    }
  }

  void add_meshes() {
    for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
      const auto& s = scene.meshes[i];
      check_mesh(s, i);
      tinygltf::Primitive p;
      p.material = s.material;
      p.mode = s.mode == scene::PrimitiveMode::Triangles ? TINYGLTF_MODE_TRIANGLES : TINYGLTF_MODE_LINE;
      if (opt.draco && s.mode == scene::PrimitiveMode::Triangles) {
        add_draco_primitive(s, p);
      } else {
        p.attributes["POSITION"] = float_vec3(s.positions, TINYGLTF_TARGET_ARRAY_BUFFER, true);
        if (!s.normals.empty())
          p.attributes["NORMAL"] = opt.quantize ? int8_normals(s.normals)
                                                : float_vec3(s.normals, TINYGLTF_TARGET_ARRAY_BUFFER, false);
        p.indices = indices(s.indices, s.positions.size());
      }
      tinygltf::Mesh m;
      m.name = s.name;
      m.primitives.push_back(p);
      model.meshes.push_back(m);
    }
  }

  // KHR_draco_mesh_compression: the accessors have no bufferView and describe the decoded data, whose vertex
  // count and order Draco may change; so the encoded mesh is decoded here to read them.
  void add_draco_primitive(const scene::Mesh& s, tinygltf::Primitive& p) {
    DracoMesh d = draco_encode(s, opt.draco_position_bits, opt.draco_normal_bits, opt.draco_speed);
    int view = add_view(d.bytes.data(), d.bytes.size(), 0);
    p.attributes["POSITION"] = add_accessor(-1, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, d.vertex_count,
                                            false, {d.min.begin(), d.min.end()}, {d.max.begin(), d.max.end()});
    tinygltf::Value::Object attrs;
    attrs["POSITION"] = tinygltf::Value(d.position_id);
    if (d.normal_id >= 0) {
      p.attributes["NORMAL"] =
          add_accessor(-1, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, d.vertex_count);
      attrs["NORMAL"] = tinygltf::Value(d.normal_id);
    }
    p.indices = add_accessor(-1,
                             d.vertex_count <= 65536 ? TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT
                                                     : TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                             TINYGLTF_TYPE_SCALAR, d.index_count);
    tinygltf::Value::Object ext;
    ext["bufferView"] = tinygltf::Value(view);
    ext["attributes"] = tinygltf::Value(std::move(attrs));
    p.extensions[kDraco] = tinygltf::Value(std::move(ext));
    used.insert(kDraco);
    required.insert(kDraco);
  }

  int new_node(const std::string& name, int mesh, const Transform& t) {
    tinygltf::Node n;
    n.name = name;
    n.mesh = mesh;
    set_trs(n, t);
    model.nodes.push_back(n);
    return static_cast<int>(model.nodes.size()) - 1;
  }

  // EXT_mesh_gpu_instancing on node `n`: per-instance TRANSLATION, ROTATION, SCALE (float).
  void instance_attributes(int n, const std::vector<Transform>& ts) {
    std::vector<float> t, r, s;
    for (const auto& x : ts) {
      for (int k = 0; k < 3; ++k) t.push_back(static_cast<float>(x.translation[k]));
      for (int k = 0; k < 4; ++k) r.push_back(static_cast<float>(x.rotation[k]));
      for (int k = 0; k < 3; ++k) s.push_back(static_cast<float>(x.scale[k]));
    }
    tinygltf::Value::Object attrs;
    auto acc = [&](const std::vector<float>& v, int type) {
      int view = add_view(v.data(), v.size() * sizeof(float), 0);
      return tinygltf::Value(add_accessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, type, ts.size()));
    };
    attrs["TRANSLATION"] = acc(t, TINYGLTF_TYPE_VEC3);
    attrs["ROTATION"] = acc(r, TINYGLTF_TYPE_VEC4);
    attrs["SCALE"] = acc(s, TINYGLTF_TYPE_VEC3);
    tinygltf::Value::Object ext;
    ext["attributes"] = tinygltf::Value(std::move(attrs));
    model.nodes[n].extensions[kInstancing] = tinygltf::Value(std::move(ext));
    used.insert(kInstancing);
    required.insert(kInstancing);
  }

  void add_nodes() {
    const int count = static_cast<int>(scene.nodes.size());
    std::vector<int> parents(scene.nodes.size(), 0);
    for (int i = 0; i < count; ++i) {
      const auto& s = scene.nodes[i];
      if (s.mesh < -1 || s.mesh >= static_cast<int>(scene.meshes.size()))
        bad_scene("node '" + s.name + "' has mesh " + std::to_string(s.mesh) + " out of range");
      if (!s.instances.empty() && s.mesh < 0) bad_scene("node '" + s.name + "' has instances but no mesh");
      if (!s.instance_names.empty() && s.instance_names.size() != s.instances.size())
        bad_scene("node '" + s.name + "' has " + std::to_string(s.instance_names.size()) + " instance names for " +
                  std::to_string(s.instances.size()) + " instances");
      for (int c : s.children) {
        if (c < 0 || c >= count || c == i)
          bad_scene("node '" + s.name + "' has child " + std::to_string(c) + " out of range");
        if (++parents[c] > 1) bad_scene("node '" + scene.nodes[c].name + "' has two parents");
      }
      tinygltf::Node n;
      n.name = s.name;
      set_trs(n, s.transform);
      n.children = s.children;
      if (s.instances.empty()) n.mesh = s.mesh;
      model.nodes.push_back(n);
    }
    for (int r : scene.roots) {
      if (r < 0 || r >= count) bad_scene("root " + std::to_string(r) + " out of range");
      if (parents[r]) bad_scene("root node '" + scene.nodes[r].name + "' is also a child");
    }
    // Instances: appended after the scene's own nodes so that node indices stay the scene's.
    for (int i = 0; i < count; ++i) {
      const auto& s = scene.nodes[i];
      if (s.instances.empty()) continue;
      if (!opt.instancing) {
        for (std::size_t k = 0; k < s.instances.size(); ++k) {
          std::string name = s.instance_names.empty() ? suffixed_name(s.name, " #" + std::to_string(k))
                                                      : cut_name(s.instance_names[k], kMaxNameBytes);
          int c = new_node(name, s.mesh, s.instances[k]);
          model.nodes[i].children.push_back(c);
        }
        continue;
      }
      // Proper and mirrored copies never share an InstancedMesh (three.js): the mirrored ones go to a child
      // with scale (-1, 1, 1) and their instance transforms made proper, so every instance matrix has det > 0.
      std::vector<Transform> proper, mirrored;
      for (const auto& t : s.instances) (is_mirror(t) ? mirrored : proper).push_back(t);
      if (!proper.empty()) {
        model.nodes[i].mesh = s.mesh;
        instance_attributes(i, proper);
      }
      if (!mirrored.empty()) {
        for (auto& t : mirrored) t = unmirrored(t);
        Transform m;
        m.scale = {-1, 1, 1};
        int c = new_node(suffixed_name(s.name, " mirrored"), s.mesh, m);
        model.nodes[i].children.push_back(c);
        instance_attributes(c, mirrored);
      }
    }
  }

  int time_accessor(const std::vector<float>& times) {
    auto it = time_accessors.find(times);
    if (it != time_accessors.end()) return it->second;
    int view = add_view(times.data(), times.size() * sizeof(float), 0);
    int a = add_accessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, times.size(), false,
                         {times.front()}, {times.back()});
    time_accessors.emplace(times, a);
    return a;
  }

  void add_animations() {
    std::set<std::string> names;
    for (const auto& s : scene.animations) {
      if (!names.insert(s.name).second) bad_scene("two animations named '" + s.name + "'");
      if (s.channels.empty()) bad_scene("animation '" + s.name + "' has no channels");
      tinygltf::Animation a;
      a.name = s.name;
      std::set<std::pair<int, int>> targets;
      for (const auto& c : s.channels) {
        std::string what = "animation '" + s.name + "'";
        if (c.node < 0 || c.node >= static_cast<int>(scene.nodes.size()))
          bad_scene(what + " targets node " + std::to_string(c.node) + " out of range");
        if (!targets.insert({c.node, static_cast<int>(c.path)}).second)
          bad_scene(what + " targets node " + std::to_string(c.node) + " and one path twice");
        if (c.times.empty()) bad_scene(what + " has a channel without keys");
        for (std::size_t k = 1; k < c.times.size(); ++k)
          if (!(c.times[k] > c.times[k - 1])) bad_scene(what + " has key times that do not increase");
        int width = c.path == scene::Path::Rotation ? 4 : 3;
        if (c.values.size() != c.times.size() * width)
          bad_scene(what + " has " + std::to_string(c.values.size()) + " values for " +
                    std::to_string(c.times.size()) + " keys");
        std::vector<float> values(c.values.begin(), c.values.end());  // glTF animation outputs are float
        int view = add_view(values.data(), values.size() * sizeof(float), 0);
        tinygltf::AnimationSampler sm;
        sm.input = time_accessor(c.times);
        sm.output = add_accessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, width == 4 ? TINYGLTF_TYPE_VEC4 : TINYGLTF_TYPE_VEC3,
                                 c.times.size());
        sm.interpolation = c.interpolation == scene::Interpolation::Step ? "STEP" : "LINEAR";
        a.samplers.push_back(sm);
        tinygltf::AnimationChannel ch;
        ch.sampler = static_cast<int>(a.samplers.size()) - 1;
        ch.target_node = c.node;
        ch.target_path = c.path == scene::Path::Translation ? "translation"
                         : c.path == scene::Path::Rotation  ? "rotation"
                                                            : "scale";
        a.channels.push_back(ch);
      }
      model.animations.push_back(a);
    }
  }

  void build() {
    model.asset.version = "2.0";
    model.asset.generator = "sgv";
    add_materials();
    add_meshes();
    add_nodes();
    add_animations();
    tinygltf::Scene s;
    s.name = scene.name;
    s.nodes = scene.roots;
    model.scenes.push_back(s);
    model.defaultScene = 0;
    model.extensionsUsed.assign(used.begin(), used.end());
    model.extensionsRequired.assign(required.begin(), required.end());
    if (!bin.empty()) {
      while (bin.size() % 4) bin.push_back(0);
      model.buffers.emplace_back();  // its data stays out of the JSON: the caller places `bin`
    }
  }
};

bool non_empty_object(const nlohmann::json& j) { return !(j.is_object() && j.empty()) && !j.is_null(); }

// tinygltf serialises the model. 2.7.0 turns empty arrays and objects inside `extras` into null and drops nulls,
// so extras are written here, with nlohmann, and so is the buffer's reference.
ojson serialise(const Scene& scene, const GltfOptions& options, std::vector<std::uint8_t>& bin) {
  Builder b{scene, options, {}, {}, {}, {}, {}};
  b.build();
  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&b.model, out, false, false))
    throw std::runtime_error("tinygltf could not serialise the scene");
  ojson j = ojson::parse(out.str());
  if (non_empty_object(scene.extras)) j["scenes"][0]["extras"] = scene.extras;
  for (std::size_t i = 0; i < scene.animations.size(); ++i)
    if (non_empty_object(scene.animations[i].extras)) j["animations"][i]["extras"] = scene.animations[i].extras;
  for (std::size_t i = 0; i < scene.nodes.size(); ++i)
    if (non_empty_object(scene.nodes[i].extras)) j["nodes"][i]["extras"] = scene.nodes[i].extras;
  if (!b.bin.empty()) {
    j["buffers"][0].erase("uri");
    j["buffers"][0]["byteLength"] = b.bin.size();
  }
  bin = std::move(b.bin);
  return j;
}

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) out.push_back(static_cast<std::uint8_t>(v >> (8 * k)));
}

}  // namespace

GltfOptions gltf_profile(const std::string& name) {
  GltfOptions o;
  if (name == "default") return o;
  if (name == "web") {
    o.draco = o.instancing = o.quantize = true;
    return o;
  }
  throw std::invalid_argument("unknown glTF profile '" + name + "' (use default or web)");
}

std::vector<std::uint8_t> to_glb(const Scene& scene, const GltfOptions& options) {
  std::vector<std::uint8_t> bin;
  std::string json = serialise(scene, options, bin).dump();
  while (json.size() % 4) json += ' ';  // GLB 2.0: JSON chunk padded with spaces, BIN chunk with zeros
  std::size_t total = 12 + 8 + json.size() + (bin.empty() ? 0 : 8 + bin.size());
  if (total > std::numeric_limits<std::uint32_t>::max())
    throw std::runtime_error("scene too large for a .glb (" + std::to_string(total) + " bytes, limit 4 GiB)");
  std::vector<std::uint8_t> out;
  out.reserve(total);
  put_u32(out, 0x46546C67);  // "glTF"
  put_u32(out, 2);
  put_u32(out, static_cast<std::uint32_t>(total));
  put_u32(out, static_cast<std::uint32_t>(json.size()));
  put_u32(out, 0x4E4F534A);  // "JSON"
  out.insert(out.end(), json.begin(), json.end());
  if (!bin.empty()) {
    put_u32(out, static_cast<std::uint32_t>(bin.size()));
    put_u32(out, 0x004E4942);  // "BIN\0"
    out.insert(out.end(), bin.begin(), bin.end());
  }
  return out;
}

GltfFiles to_gltf(const Scene& scene, const std::string& bin_uri, const GltfOptions& options) {
  GltfFiles f;
  ojson j = serialise(scene, options, f.bin);
  if (!f.bin.empty()) j["buffers"][0]["uri"] = uri_encode(bin_uri);
  f.json = j.dump(1) + "\n";
  return f;
}

void write_gltf(const Scene& scene, const std::string& path, const GltfOptions& options) {
  std::string ext = extension_of(path);
  if (ext == ".glb") {
    write_file_atomically(path, to_glb(scene, options));
  } else if (ext == ".gltf") {
    std::filesystem::path bin_path = std::filesystem::path(path).replace_extension(".bin");
    GltfFiles f = to_gltf(scene, bin_path.filename().string(), options);
    std::vector<OutputFile> files{{path, std::vector<std::uint8_t>(f.json.begin(), f.json.end())}};
    if (!f.bin.empty()) files.push_back({bin_path.string(), std::move(f.bin)});
    write_files_atomically(files);
  } else {
    throw std::invalid_argument("cannot write '" + path + "': unknown glTF extension '" + ext +
                                "' (use .glb or .gltf)");
  }
}

}  // namespace sgv::exporters
