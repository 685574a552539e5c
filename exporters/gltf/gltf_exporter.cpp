#include "gltf/gltf_exporter.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <span>
#include <stdexcept>

#include "common/output_file.hpp"
#include "gltf/draco_mesh.hpp"
#include "gltf/json_writer.hpp"
#include "sgv/memory.hpp"

// The JSON is written directly (gltf/json_writer.hpp), not through a tinygltf::Model: measured on Fd-3m (3835
// nodes, 1 MB of JSON), building the model and serialising it with tinygltf 2.7.0 (which goes through an
// nlohmann DOM, and then had to be parsed again to add the extras it mangles) took 4/5 of the export
// (docs/performance.md). The tests read the files back with tinygltf and the Khronos validator.

namespace sgv::exporters {

namespace {

using detail::JsonWriter;
using scene::Scene;
using scene::Transform;

constexpr const char* kDraco = "KHR_draco_mesh_compression";
constexpr const char* kInstancing = "EXT_mesh_gpu_instancing";
constexpr const char* kQuantization = "KHR_mesh_quantization";
constexpr std::size_t kMaxNameBytes = 63;  // Blender cuts names there

// glTF 2.0 enums (section 5)
constexpr int kByte = 5120, kUnsignedShort = 5123, kUnsignedInt = 5125, kFloat = 5126;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;
constexpr int kModeLines = 1, kModeTriangles = 4;

[[noreturn]] void bad_scene(const std::string& what) {
  throw std::invalid_argument("bad scene: " + what);
}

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

bool is_mirror(const Transform& t) {
  return t.scale[0] * t.scale[1] * t.scale[2] < 0;
}

// M^-1 * t for the mirror M = diag(-1, 1, 1): T(Mt) (M R M) S(-sx, sy, sz), a transform of positive
// determinant when t is mirrored. M R M is the rotation about the reflected axis by the opposite angle: (x,
// -y, -z, w).
Transform unmirrored(const Transform& t) {
  Transform u = t;
  u.translation[0] = -t.translation[0];
  u.rotation = {t.rotation[0], -t.rotation[1], -t.rotation[2], t.rotation[3]};
  u.scale[0] = -t.scale[0];
  return u;
}

// Appends `j` as nlohmann's j.dump() writes it (compact, members in the object's order), without a string of
// its own: containers, integers, booleans and strings of printable ASCII here, any other value through
// dump().
void dump_json(std::string& out, const nlohmann::json& j) {
  auto plain = [](const std::string& s) {
    for (char ch : s) {
      auto c = static_cast<unsigned char>(ch);
      if (c < 0x20 || c >= 0x80 || c == '"' || c == '\\') return false;
    }
    return true;
  };
  auto string = [&](const std::string& s) {
    if (!plain(s)) {
      out += nlohmann::json(s).dump();
      return;
    }
    out += '"';
    out += s;
    out += '"';
  };
  char buf[24];
  switch (j.type()) {
    case nlohmann::json::value_t::object: {
      out += '{';
      bool first = true;
      for (const auto& [k, v] : j.get_ref<const nlohmann::json::object_t&>()) {
        if (!first) out += ',';
        first = false;
        string(k);
        out += ':';
        dump_json(out, v);
      }
      out += '}';
      return;
    }
    case nlohmann::json::value_t::array: {
      out += '[';
      bool first = true;
      for (const auto& v : j.get_ref<const nlohmann::json::array_t&>()) {
        if (!first) out += ',';
        first = false;
        dump_json(out, v);
      }
      out += ']';
      return;
    }
    case nlohmann::json::value_t::string:
      return string(j.get_ref<const std::string&>());
    case nlohmann::json::value_t::boolean:
      out += j.get<bool>() ? "true" : "false";
      return;
    case nlohmann::json::value_t::number_integer:
      out.append(buf, std::to_chars(buf, buf + sizeof buf, j.get<std::int64_t>()).ptr);
      return;
    case nlohmann::json::value_t::number_unsigned:
      out.append(buf, std::to_chars(buf, buf + sizeof buf, j.get<std::uint64_t>()).ptr);
      return;
    default:
      out += j.dump();  // null, floating point (nlohmann's own shortest form), binary
  }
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

template <typename T>
std::span<const std::uint8_t> bytes_of(const std::vector<T>& v) {
  return {reinterpret_cast<const std::uint8_t*>(v.data()), v.size() * sizeof(T)};
}

// The one binary buffer, as pieces written where they lie: the scene's own arrays (borrowed) and the arrays
// made here (owned), each at a 4-byte aligned offset.
struct Bin {
  std::vector<std::span<const std::uint8_t>> pieces;
  std::vector<std::shared_ptr<const void>> owned;
  std::size_t size = 0;

  static constexpr std::uint8_t kZeros[4] = {0, 0, 0, 0};
  void pad() {
    if (size % 4) {
      std::size_t n = 4 - size % 4;
      pieces.push_back({kZeros, n});
      size += n;
    }
  }
  std::size_t add(std::span<const std::uint8_t> bytes) {
    pad();
    std::size_t at = size;
    pieces.push_back(bytes);
    size += bytes.size();
    return at;
  }
  // `count` copies of `block`'s bytes back to back, all pieces of the one owned block (a constant array
  // costs its block, not its length); `block` is a whole number of 4-byte elements.
  template <typename T>
  std::size_t add_repeated(std::vector<T>&& block, std::size_t count) {
    auto p = std::make_shared<const std::vector<T>>(std::move(block));
    owned.push_back(p);
    pad();
    const std::size_t at = size;
    for (std::size_t done = 0; done < count; done += p->size()) {
      const std::size_t n = std::min(p->size(), count - done);
      pieces.push_back({reinterpret_cast<const std::uint8_t*>(p->data()), n * sizeof(T)});
      size += n * sizeof(T);
    }
    return at;
  }
  template <typename T>
  std::size_t add_owned(std::vector<T>&& v) {
    auto p = std::make_shared<const std::vector<T>>(std::move(v));
    owned.push_back(p);
    return add(bytes_of(*p));
  }
};

struct View {
  std::size_t offset = 0, length = 0;
  int stride = 0, target = 0;
};

struct Accessor {
  int view = -1;           // -1: none (Draco)
  std::size_t offset = 0;  // byteOffset within the view
  int component = kFloat;
  const char* type = "SCALAR";
  std::size_t count = 0;
  bool normalized = false;
  int bounds = 0;  // number of min/max components written
  std::array<double, 4> min{}, max{};
};

struct Primitive {
  int position = -1, normal = -1, indices = -1;
  int draco_view = -1, draco_position = -1, draco_normal = -1;  // KHR_draco_mesh_compression
};

// Instance attributes of EXT_mesh_gpu_instancing (-1: attribute left out, all instances have the identity).
struct Instancing {
  int translation = -1, rotation = -1, scale = -1;
};

// A node the exporter adds after the scene's own (an expanded instance, a mirrored instance group).
struct AddedNode {
  std::string name;
  Transform transform;
  int mesh = -1;
  Instancing instancing;
};

// Collects the buffer, the accessors and what the exporter adds to the scene's nodes; then writes the JSON.
struct Builder {
  const Scene& scene;
  const GltfOptions& opt;
  Bin bin;
  std::vector<View> views;
  std::vector<Accessor> accessors;
  std::vector<Primitive> primitives;  // one per mesh
  std::vector<int> node_mesh;         // the scene nodes' meshes as written (instanced nodes may lose theirs)
  std::vector<std::vector<int>> added_children;  // per scene node: children the exporter added
  std::map<int, Instancing> node_instancing;     // scene node -> its instance attributes
  std::vector<AddedNode> added;
  std::vector<std::vector<std::array<int, 2>>> samplers;  // per animation, per channel: input, output
  std::map<std::vector<float>, int> time_accessors;       // animation inputs shared between channels
  std::map<std::pair<std::string, std::vector<float>>, int> value_accessors;  // outputs, with compact_json
  std::vector<float> animation_data;  // every animation input and output, in one buffer view
  int animation_view = -1;
  std::set<std::string> used, required;

  Builder(const Scene& s, const GltfOptions& o) : scene(s), opt(o) {}

  int add_view(std::size_t offset, std::size_t length, int target, int stride = 0) {
    views.push_back({offset, length, stride, target});
    return static_cast<int>(views.size()) - 1;
  }
  int add_accessor(const Accessor& a) {
    accessors.push_back(a);
    return static_cast<int>(accessors.size()) - 1;
  }

  int float_vec3(const std::vector<scene::Vec3f>& v, int target, bool with_bounds) {
    Accessor a;
    a.view = add_view(bin.add(bytes_of(v)), v.size() * sizeof(scene::Vec3f), target);
    a.type = "VEC3";
    a.count = v.size();
    if (with_bounds) {
      a.bounds = 3;
      for (int k = 0; k < 3; ++k) {
        a.min[k] = std::numeric_limits<double>::infinity();
        a.max[k] = -std::numeric_limits<double>::infinity();
      }
      for (const auto& p : v)
        for (int k = 0; k < 3; ++k) {
          a.min[k] = std::min(a.min[k], double(p[k]));
          a.max[k] = std::max(a.max[k], double(p[k]));
        }
    }
    return add_accessor(a);
  }

  // Normals as normalized int8, padded to 4 bytes per vertex (vertex attributes are 4-byte aligned).
  int int8_normals(const std::vector<scene::Vec3f>& n) {
    std::vector<std::int8_t> q(n.size() * 4, 0);
    for (std::size_t i = 0; i < n.size(); ++i)
      for (int k = 0; k < 3; ++k)
        q[4 * i + k] = static_cast<std::int8_t>(std::lround(std::clamp(n[i][k], -1.0f, 1.0f) * 127.0f));
    std::size_t length = q.size();
    Accessor a;
    a.view = add_view(bin.add_owned(std::move(q)), length, kArrayBuffer, 4);
    a.component = kByte;
    a.type = "VEC3";
    a.count = n.size();
    a.normalized = true;
    used.insert(kQuantization);
    required.insert(kQuantization);
    return add_accessor(a);
  }

  int indices(const std::vector<std::uint32_t>& idx, std::size_t vertex_count) {
    Accessor a;
    a.count = idx.size();
    if (vertex_count <= 65536) {
      std::vector<std::uint16_t> s(idx.begin(), idx.end());
      a.view = add_view(bin.add_owned(std::move(s)), idx.size() * 2, kElementArrayBuffer);
      a.component = kUnsignedShort;
    } else {
      a.view = add_view(bin.add(bytes_of(idx)), idx.size() * 4, kElementArrayBuffer);
      a.component = kUnsignedInt;
    }
    return add_accessor(a);
  }

  void check_mesh(const scene::Mesh& m, std::size_t i) {
    std::string what = "mesh " + std::to_string(i) + " '" + m.name + "'";
    if (m.positions.empty()) bad_scene(what + " has no vertices");
    if (!m.normals.empty() && m.normals.size() != m.positions.size())
      bad_scene(what + " has " + std::to_string(m.normals.size()) + " normals for " +
                std::to_string(m.positions.size()) + " positions");
    std::size_t per = m.mode == scene::PrimitiveMode::Triangles ? 3 : 2;
    if (m.indices.empty() || m.indices.size() % per)
      bad_scene(what + " has an index count not a multiple of " + std::to_string(per));
    for (auto k : m.indices)
      if (k >= m.positions.size()) bad_scene(what + " has index " + std::to_string(k) + " out of range");
    if (m.material < -1 || m.material >= static_cast<int>(scene.materials.size()))
      bad_scene(what + " has material " + std::to_string(m.material) + " out of range");
  }

  void add_meshes() {
    for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
      const auto& s = scene.meshes[i];
      check_mesh(s, i);
      Primitive p;
      if (opt.draco && s.mode == scene::PrimitiveMode::Triangles) {
        add_draco_primitive(s, p);
      } else {
        p.position = float_vec3(s.positions, kArrayBuffer, true);
        if (!s.normals.empty())
          p.normal = opt.quantize ? int8_normals(s.normals) : float_vec3(s.normals, kArrayBuffer, false);
        p.indices = indices(s.indices, s.positions.size());
      }
      primitives.push_back(p);
    }
  }

  // KHR_draco_mesh_compression: the accessors have no bufferView and describe the decoded data, whose vertex
  // count and order Draco may change; so the encoded mesh is decoded here to read them.
  void add_draco_primitive(const scene::Mesh& s, Primitive& p) {
    DracoMesh d = draco_encode(s, opt.draco_position_bits, opt.draco_normal_bits, opt.draco_speed);
    std::size_t length = d.bytes.size();
    p.draco_view = add_view(bin.add_owned(std::move(d.bytes)), length, 0);
    Accessor pos;
    pos.type = "VEC3";
    pos.count = d.vertex_count;
    pos.bounds = 3;
    std::copy(d.min.begin(), d.min.end(), pos.min.begin());
    std::copy(d.max.begin(), d.max.end(), pos.max.begin());
    p.position = add_accessor(pos);
    p.draco_position = d.position_id;
    if (d.normal_id >= 0) {
      Accessor nor;
      nor.type = "VEC3";
      nor.count = d.vertex_count;
      p.normal = add_accessor(nor);
      p.draco_normal = d.normal_id;
    }
    Accessor idx;
    idx.component = d.vertex_count <= 65536 ? kUnsignedShort : kUnsignedInt;
    idx.count = d.index_count;
    p.indices = add_accessor(idx);
    used.insert(kDraco);
    required.insert(kDraco);
  }

  int new_node(std::string name, int mesh, const Transform& t) {
    added.push_back({std::move(name), t, mesh, {}});
    return static_cast<int>(scene.nodes.size() + added.size()) - 1;
  }

  // EXT_mesh_gpu_instancing: per-instance TRANSLATION, ROTATION, SCALE (float); ROTATION and SCALE are left
  // out when every instance has the identity there. `mirrored` instances are written made proper
  // (unmirrored).
  Instancing instance_attributes(const std::vector<Transform>& ts, bool mirrored, std::size_t count) {
    bool any_rotation = false, any_scale = false;
    for (const auto& x : ts) {
      if (is_mirror(x) != mirrored) continue;
      any_rotation = any_rotation || x.rotation != scene::Quat{0, 0, 0, 1};
      any_scale = any_scale || x.scale != scene::Vec3d{mirrored ? -1.0 : 1.0, 1, 1};
    }
    std::vector<float> t, r, s;
    t.reserve(3 * count);
    if (any_rotation) r.reserve(4 * count);
    if (any_scale) s.reserve(3 * count);
    for (const auto* v : {&t, &r, &s}) advise_huge_pages(*v);
    for (const auto& x0 : ts) {
      if (is_mirror(x0) != mirrored) continue;
      const Transform x = mirrored ? unmirrored(x0) : x0;
      for (int k = 0; k < 3; ++k) t.push_back(static_cast<float>(x.translation[k]));
      if (any_rotation)
        for (int k = 0; k < 4; ++k) r.push_back(static_cast<float>(x.rotation[k]));
      if (any_scale)
        for (int k = 0; k < 3; ++k) s.push_back(static_cast<float>(x.scale[k]));
    }
    auto acc = [&](std::vector<float>&& v, const char* type) {
      std::size_t length = v.size() * sizeof(float);
      Accessor a;
      a.view = add_view(bin.add_owned(std::move(v)), length, 0);
      a.type = type;
      a.count = count;
      return add_accessor(a);
    };
    Instancing in;
    in.translation = acc(std::move(t), "VEC3");
    if (any_rotation) in.rotation = acc(std::move(r), "VEC4");
    if (any_scale) in.scale = acc(std::move(s), "VEC3");
    used.insert(kInstancing);
    required.insert(kInstancing);
    return in;
  }

  // The same for Node::instance_offsets: TRANSLATION straight from the scene's floats, SCALE the node's one
  // offset_scale repeated (left out when 1).
  Instancing offset_attributes(const scene::Node& n) {
    const std::size_t count = n.instance_offsets.size();
    auto acc = [&](std::size_t offset) {
      Accessor a;
      a.view = add_view(offset, count * sizeof(scene::Vec3f), 0);
      a.type = "VEC3";
      a.count = count;
      return add_accessor(a);
    };
    Instancing in;
    in.translation = acc(bin.add(bytes_of(n.instance_offsets)));
    if (n.offset_scale != scene::Vec3f{1, 1, 1})  // written from a 1 MB block, not held per instance
      in.scale = acc(bin.add_repeated(
          std::vector<scene::Vec3f>(std::min<std::size_t>(count, 87381), n.offset_scale), count));
    used.insert(kInstancing);
    required.insert(kInstancing);
    return in;
  }

  void add_nodes() {
    const int count = static_cast<int>(scene.nodes.size());
    std::vector<int> parents(scene.nodes.size(), 0);
    node_mesh.resize(scene.nodes.size());
    added_children.resize(scene.nodes.size());
    for (int i = 0; i < count; ++i) {
      const auto& s = scene.nodes[i];
      if (s.mesh < -1 || s.mesh >= static_cast<int>(scene.meshes.size()))
        bad_scene("node '" + s.name + "' has mesh " + std::to_string(s.mesh) + " out of range");
      if (!s.instances.empty() && s.mesh < 0) bad_scene("node '" + s.name + "' has instances but no mesh");
      if (!s.instance_offsets.empty() && s.mesh < 0)
        bad_scene("node '" + s.name + "' has instances but no mesh");
      if (!s.instances.empty() && !s.instance_offsets.empty())
        bad_scene("node '" + s.name + "' has both instances and instance offsets");
      if (!s.instance_offsets.empty() && !(s.offset_scale[0] * s.offset_scale[1] * s.offset_scale[2] > 0))
        bad_scene("node '" + s.name + "' has a mirroring or flat offset_scale");
      if (!s.instance_names.empty() && s.instance_names.size() != scene::instance_count(s))
        bad_scene("node '" + s.name + "' has " + std::to_string(s.instance_names.size()) +
                  " instance names for " + std::to_string(scene::instance_count(s)) + " instances");
      for (int c : s.children) {
        if (c < 0 || c >= count || c == i)
          bad_scene("node '" + s.name + "' has child " + std::to_string(c) + " out of range");
        if (++parents[c] > 1) bad_scene("node '" + scene.nodes[c].name + "' has two parents");
      }
      node_mesh[i] = scene::instance_count(s) == 0 ? s.mesh : -1;
    }
    for (int r : scene.roots) {
      if (r < 0 || r >= count) bad_scene("root " + std::to_string(r) + " out of range");
      if (parents[r]) bad_scene("root node '" + scene.nodes[r].name + "' is also a child");
    }
    // Instances: appended after the scene's own nodes so that node indices stay the scene's.
    for (int i = 0; i < count; ++i) {
      const auto& s = scene.nodes[i];
      const std::size_t n = scene::instance_count(s);
      if (n == 0) continue;
      if (!opt.instancing) {
        added.reserve(added.size() + n);
        for (std::size_t k = 0; k < n; ++k) {
          std::string name = s.instance_names.empty() ? suffixed_name(s.name, " #" + std::to_string(k))
                                                      : cut_name(s.instance_names[k], kMaxNameBytes);
          added_children[i].push_back(new_node(std::move(name), s.mesh, scene::instance_transform(s, k)));
        }
        continue;
      }
      if (s.instances.empty()) {  // offsets: one proper scale for all
        node_mesh[i] = s.mesh;
        node_instancing[i] = offset_attributes(s);
        continue;
      }
      // Proper and mirrored copies never share an InstancedMesh (three.js): the mirrored ones go to a child
      // with scale (-1, 1, 1) and their instance transforms made proper, so every instance matrix has det >
      // 0.
      std::size_t mirrored = 0;
      for (const auto& t : s.instances) mirrored += is_mirror(t);
      std::size_t proper = s.instances.size() - mirrored;
      if (proper > 0) {
        node_mesh[i] = s.mesh;
        node_instancing[i] = instance_attributes(s.instances, false, proper);
      }
      if (mirrored > 0) {
        Transform m;
        m.scale = {-1, 1, 1};
        int c = new_node(suffixed_name(s.name, " mirrored"), s.mesh, m);
        added_children[i].push_back(c);
        added.back().instancing = instance_attributes(s.instances, true, mirrored);
      }
    }
  }

  // An accessor of float data in the animations' one buffer view (animation accessors have no byteStride, so
  // they can share it; one view instead of one per channel keeps about 60 bytes of JSON per channel).
  template <typename Values>
  int animation_accessor(const Values& values, const char* type, std::size_t count) {
    if (opt.compact_json) {  // the same keys (a visibility step, a rotation by the same angle) written once
      auto key = std::make_pair(std::string(type), std::vector<float>(values.begin(), values.end()));
      if (auto it = value_accessors.find(key); it != value_accessors.end()) return it->second;
      int index = new_animation_accessor(values, type, count);
      value_accessors.emplace(std::move(key), index);
      return index;
    }
    return new_animation_accessor(values, type, count);
  }
  template <typename Values>
  int new_animation_accessor(const Values& values, const char* type, std::size_t count) {
    Accessor a;
    a.view = animation_view;
    a.offset = animation_data.size() * sizeof(float);
    for (auto v : values) animation_data.push_back(static_cast<float>(v));  // glTF animation data are float
    a.type = type;
    a.count = count;
    return add_accessor(a);
  }

  int time_accessor(const std::vector<float>& times) {
    auto it = time_accessors.find(times);
    if (it != time_accessors.end()) return it->second;
    int index = new_animation_accessor(times, "SCALAR", times.size());
    accessors[index].bounds = 1;
    accessors[index].min[0] = times.front();
    accessors[index].max[0] = times.back();
    time_accessors.emplace(times, index);
    return index;
  }

  void add_animations() {
    if (scene.animations.empty()) return;
    animation_view = add_view(0, 0, 0);  // offset and length once the data are known
    std::set<std::string> names;
    for (const auto& s : scene.animations) {
      if (!names.insert(s.name).second) bad_scene("two animations named '" + s.name + "'");
      if (s.channels.empty()) bad_scene("animation '" + s.name + "' has no channels");
      std::set<std::pair<int, int>> targets;
      auto& out = samplers.emplace_back();
      for (const auto& c : s.channels) {
        auto fail = [&](const std::string& why) { bad_scene("animation '" + s.name + "' " + why); };
        if (c.node < 0 || c.node >= static_cast<int>(scene.nodes.size()))
          fail("targets node " + std::to_string(c.node) + " out of range");
        if (!targets.insert({c.node, static_cast<int>(c.path)}).second)
          fail("targets node " + std::to_string(c.node) + " and one path twice");
        if (c.times.empty()) fail("has a channel without keys");
        for (std::size_t k = 1; k < c.times.size(); ++k)
          if (!(c.times[k] > c.times[k - 1])) fail("has key times that do not increase");
        int width = c.path == scene::Path::Rotation ? 4 : 3;
        if (c.values.size() != c.times.size() * width)
          fail("has " + std::to_string(c.values.size()) + " values for " + std::to_string(c.times.size()) +
               " keys");
        int input = time_accessor(c.times);
        out.push_back({input, animation_accessor(c.values, width == 4 ? "VEC4" : "VEC3", c.times.size())});
      }
    }
    std::size_t length = animation_data.size() * sizeof(float);
    views[animation_view].offset = bin.add_owned(std::move(animation_data));
    views[animation_view].length = length;
  }

  void build() {
    add_meshes();
    add_nodes();
    add_animations();
    bin.pad();
  }

  // ---- the JSON ----

  static bool has_extras(const nlohmann::json& j) { return !j.is_null() && !(j.is_object() && j.empty()); }

  void write_trs(JsonWriter& w, const Transform& t) const {
    auto numbers = [&](const char* key, const auto& v) {
      w.key(key);
      if (opt.compact_json)
        w.numbers_as_float(v);
      else
        w.numbers(v);
    };
    if (t.translation != scene::Vec3d{0, 0, 0}) numbers("translation", t.translation);
    if (t.rotation != scene::Quat{0, 0, 0, 1}) numbers("rotation", t.rotation);
    if (t.scale != scene::Vec3d{1, 1, 1}) numbers("scale", t.scale);
  }

  static void write_instancing(JsonWriter& w, const Instancing& in) {
    if (in.translation < 0) return;
    w.key("extensions").begin_object().key(kInstancing).begin_object().key("attributes").begin_object();
    w.key("TRANSLATION").value(in.translation);
    if (in.rotation >= 0) w.key("ROTATION").value(in.rotation);
    if (in.scale >= 0) w.key("SCALE").value(in.scale);
    w.end_object().end_object().end_object();
  }

  void write_nodes(JsonWriter& w) const {
    w.key("nodes").begin_array();
    for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
      const auto& s = scene.nodes[i];
      w.begin_object();
      w.key("name").value(s.name);
      if (node_mesh[i] >= 0) w.key("mesh").value(node_mesh[i]);
      write_trs(w, s.transform);
      if (!s.children.empty() || !added_children[i].empty()) {
        w.key("children").begin_array();
        for (int c : s.children) w.value(c);
        for (int c : added_children[i]) w.value(c);
        w.end_array();
      }
      if (auto it = node_instancing.find(static_cast<int>(i)); it != node_instancing.end())
        write_instancing(w, it->second);
      if (has_extras(s.extras)) dump_json(w.key("extras").raw(), s.extras);
      w.end_object();
    }
    for (const auto& a : added) {
      w.begin_object();
      w.key("name").value(a.name);
      w.key("mesh").value(a.mesh);
      write_trs(w, a.transform);
      write_instancing(w, a.instancing);
      w.end_object();
    }
    w.end_array();
  }

  void write_meshes(JsonWriter& w) const {
    w.key("meshes").begin_array();
    for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
      const auto& s = scene.meshes[i];
      const auto& p = primitives[i];
      w.begin_object().key("name").value(s.name).key("primitives").begin_array().begin_object();
      w.key("attributes").begin_object().key("POSITION").value(p.position);
      if (p.normal >= 0) w.key("NORMAL").value(p.normal);
      w.end_object();
      w.key("indices").value(p.indices);
      if (s.material >= 0) w.key("material").value(s.material);
      w.key("mode").value(s.mode == scene::PrimitiveMode::Triangles ? kModeTriangles : kModeLines);
      if (p.draco_view >= 0) {
        w.key("extensions").begin_object().key(kDraco).begin_object();
        w.key("bufferView").value(p.draco_view);
        w.key("attributes").begin_object().key("POSITION").value(p.draco_position);
        if (p.draco_normal >= 0) w.key("NORMAL").value(p.draco_normal);
        w.end_object().end_object().end_object();
      }
      w.end_object().end_array().end_object();
    }
    w.end_array();
  }

  void write_materials(JsonWriter& w) const {
    w.key("materials").begin_array();
    for (const auto& m : scene.materials) {
      w.begin_object().key("name").value(m.name);
      w.key("pbrMetallicRoughness").begin_object();  // glTF defaults left out: colour 1, factors 1
      const auto& c = m.base_color;
      if (c.r != 1 || c.g != 1 || c.b != 1 || c.a != 1) {
        w.key("baseColorFactor").begin_array();
        for (float x : {c.r, c.g, c.b, c.a}) w.value(double(x));
        w.end_array();
      }
      if (m.metallic != 1) w.key("metallicFactor").value(double(m.metallic));
      if (m.roughness != 1) w.key("roughnessFactor").value(double(m.roughness));
      w.end_object();
      if (m.emissive.r != 0 || m.emissive.g != 0 || m.emissive.b != 0) {
        w.key("emissiveFactor").begin_array();
        for (float c : {m.emissive.r, m.emissive.g, m.emissive.b}) w.value(double(c));
        w.end_array();
      }
      if (m.double_sided) w.key("doubleSided").value(true);
      if (m.blend) w.key("alphaMode").value("BLEND");
      w.end_object();
    }
    w.end_array();
  }

  void write_accessors(JsonWriter& w) const {
    w.key("accessors").begin_array();
    for (const auto& a : accessors) {
      w.begin_object();
      if (a.view >= 0) w.key("bufferView").value(a.view);
      if (a.offset) w.key("byteOffset").value(a.offset);
      w.key("componentType").value(a.component);
      if (a.normalized) w.key("normalized").value(true);
      w.key("count").value(a.count);
      w.key("type").value(a.type);
      if (a.bounds > 0) {
        w.key("min").numbers(std::span<const double>(a.min.data(), a.bounds));
        w.key("max").numbers(std::span<const double>(a.max.data(), a.bounds));
      }
      w.end_object();
    }
    w.end_array();
  }

  void write_views(JsonWriter& w) const {
    w.key("bufferViews").begin_array();
    for (const auto& v : views) {
      w.begin_object().key("buffer").value(0);
      if (v.offset) w.key("byteOffset").value(v.offset);
      w.key("byteLength").value(v.length);
      if (v.stride) w.key("byteStride").value(v.stride);
      if (v.target) w.key("target").value(v.target);
      w.end_object();
    }
    w.end_array();
  }

  void write_animations(JsonWriter& w) const {
    w.key("animations").begin_array();
    for (std::size_t i = 0; i < scene.animations.size(); ++i) {
      const auto& s = scene.animations[i];
      w.begin_object().key("name").value(s.name);
      w.key("samplers").begin_array();
      for (std::size_t k = 0; k < s.channels.size(); ++k) {
        w.begin_object().key("input").value(samplers[i][k][0]).key("output").value(samplers[i][k][1]);
        w.key("interpolation")
            .value(s.channels[k].interpolation == scene::Interpolation::Step ? "STEP" : "LINEAR");
        w.end_object();
      }
      w.end_array();
      w.key("channels").begin_array();
      for (std::size_t k = 0; k < s.channels.size(); ++k) {
        const auto& c = s.channels[k];
        w.begin_object().key("sampler").value(k).key("target").begin_object().key("node").value(c.node);
        w.key("path").value(c.path == scene::Path::Translation ? "translation"
                            : c.path == scene::Path::Rotation  ? "rotation"
                                                               : "scale");
        w.end_object().end_object();
      }
      w.end_array();
      if (has_extras(s.extras)) dump_json(w.key("extras").raw(), s.extras);
      w.end_object();
    }
    w.end_array();
  }

  // The whole document; the buffer is the GLB's BIN chunk (no uri) or the file `bin_uri` beside a .gltf.
  std::string json(bool pretty, const std::string* bin_uri) const {
    JsonWriter w;
    w.pretty = pretty;
    w.out.reserve(65536 + 256 * (scene.nodes.size() + added.size()) + 160 * accessors.size() +
                  80 * views.size());
    w.begin_object();
    w.key("asset").begin_object().key("generator").value("sgv").key("version").value("2.0").end_object();
    auto names = [&](const char* key, const std::set<std::string>& set) {
      if (set.empty()) return;
      w.key(key).begin_array();
      for (const auto& e : set) w.value(e);
      w.end_array();
    };
    names("extensionsUsed", used);
    names("extensionsRequired", required);
    w.key("scene").value(0);
    w.key("scenes").begin_array().begin_object().key("name").value(scene.name);
    w.key("nodes").numbers(scene.roots);
    if (has_extras(scene.extras)) dump_json(w.key("extras").raw(), scene.extras);
    w.end_object().end_array();
    if (!scene.nodes.empty()) write_nodes(w);
    if (!scene.meshes.empty()) write_meshes(w);
    if (!scene.materials.empty()) write_materials(w);
    if (!accessors.empty()) write_accessors(w);
    if (!views.empty()) write_views(w);
    if (bin.size > 0) {
      w.key("buffers").begin_array().begin_object();
      if (bin_uri) w.key("uri").value(uri_encode(*bin_uri));
      w.key("byteLength").value(bin.size);
      w.end_object().end_array();
    }
    if (!scene.animations.empty()) write_animations(w);
    w.end_object();
    return std::move(w.out);
  }
};

void put_u32(std::uint8_t* out, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) out[k] = static_cast<std::uint8_t>(v >> (8 * k));
}

// The GLB as pieces (header, JSON chunk, BIN chunk header, the buffer's pieces); `json` and `header` are
// filled here and must outlive the pieces.
std::vector<std::span<const std::uint8_t>> glb_pieces(const Builder& b, std::string& json,
                                                      std::array<std::uint8_t, 28>& header) {
  json = b.json(false, nullptr);
  while (json.size() % 4) json += ' ';  // GLB 2.0: JSON chunk padded with spaces, BIN chunk with zeros
  std::size_t total = 12 + 8 + json.size() + (b.bin.size == 0 ? 0 : 8 + b.bin.size);
  if (total > std::numeric_limits<std::uint32_t>::max())
    throw std::runtime_error("scene too large for a .glb (" + std::to_string(total) + " bytes, limit 4 GiB)");
  put_u32(&header[0], 0x46546C67);  // "glTF"
  put_u32(&header[4], 2);
  put_u32(&header[8], static_cast<std::uint32_t>(total));
  put_u32(&header[12], static_cast<std::uint32_t>(json.size()));
  put_u32(&header[16], 0x4E4F534A);  // "JSON"
  put_u32(&header[20], static_cast<std::uint32_t>(b.bin.size));
  put_u32(&header[24], 0x004E4942);  // "BIN\0"
  std::vector<std::span<const std::uint8_t>> pieces;
  pieces.reserve(b.bin.pieces.size() + 3);
  pieces.push_back({header.data(), 20});
  pieces.push_back({reinterpret_cast<const std::uint8_t*>(json.data()), json.size()});
  if (b.bin.size > 0) {
    pieces.push_back({header.data() + 20, 8});
    pieces.insert(pieces.end(), b.bin.pieces.begin(), b.bin.pieces.end());
  }
  return pieces;
}

}  // namespace

GltfOptions gltf_profile(const std::string& name) {
  GltfOptions o;
  if (name == "default") return o;
  if (name == "web") {
    o.draco = o.instancing = o.quantize = o.compact_json = true;
    return o;
  }
  throw std::invalid_argument("unknown glTF profile '" + name + "' (use default or web)");
}

std::vector<std::uint8_t> to_glb(const Scene& scene, const GltfOptions& options) {
  Builder b(scene, options);
  b.build();
  std::string json;
  std::array<std::uint8_t, 28> header{};
  auto pieces = glb_pieces(b, json, header);
  std::vector<std::uint8_t> out;
  std::size_t total = 0;
  for (const auto& p : pieces) total += p.size();
  out.reserve(total);
  for (const auto& p : pieces) out.insert(out.end(), p.begin(), p.end());
  return out;
}

GltfFiles to_gltf(const Scene& scene, const std::string& bin_uri, const GltfOptions& options) {
  Builder b(scene, options);
  b.build();
  GltfFiles f;
  f.json = b.json(true, &bin_uri) + "\n";
  f.bin.reserve(b.bin.size);
  for (const auto& p : b.bin.pieces) f.bin.insert(f.bin.end(), p.begin(), p.end());
  return f;
}

void write_gltf(const Scene& scene, const std::string& path, const GltfOptions& options) {
  std::string ext = extension_of(path);
  if (ext != ".glb" && ext != ".gltf")
    throw std::invalid_argument("cannot write '" + path + "': unknown glTF extension '" + ext +
                                "' (use .glb or .gltf)");
  Builder b(scene, options);
  b.build();
  if (ext == ".glb") {  // written once, from where the bytes lie
    std::string json;
    std::array<std::uint8_t, 28> header{};
    write_files_atomically({OutputFile{path, glb_pieces(b, json, header)}});
    return;
  }
  std::filesystem::path bin_path = std::filesystem::path(path).replace_extension(".bin");
  std::string name = bin_path.filename().string();
  std::string json = b.json(true, &name) + "\n";
  std::vector<OutputFile> files{{path, {{reinterpret_cast<const std::uint8_t*>(json.data()), json.size()}}}};
  if (b.bin.size > 0) files.push_back({bin_path.string(), b.bin.pieces});
  write_files_atomically(files);
}

}  // namespace sgv::exporters
