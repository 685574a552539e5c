// The .usda text layer. USD text syntax: Pixar's "USD file format" docs (usda grammar), UsdGeom (Mesh,
// BasisCurves, PointInstancer, Xformable ops), UsdShade (Material, UsdPreviewSurface, MaterialBindingAPI).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <string_view>

#include "usd/usd.hpp"

namespace sgv::exporters {

namespace {

using scene::Path;
using scene::Scene;

// ---------------------------------------------------------------- text output

struct Out {
  std::string s;
  int depth = 0;

  void indent() { s.append(static_cast<size_t>(depth) * 4, ' '); }
  void line(std::string_view text) {
    indent();
    s += text;
    s += '\n';
  }
  void open(const std::string& head) {
    line(head);
    line("{");
    ++depth;
  }
  void close() {
    --depth;
    line("}");
  }
};

// Shortest text that reads back to the same value (std::to_chars round trip), deterministic.
template <class T>
void put_number(std::string& s, T v) {
  if (!std::isfinite(v)) throw std::invalid_argument("USD export: non-finite number");
  if (v == 0) v = 0;  // no "-0"
  char buf[40];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  s.append(buf, r.ptr);
}
template <class T>
std::string num(T v) {
  std::string s;
  put_number(s, v);
  return s;
}

std::string usd_string(const std::string& text) {
  std::string s = "\"";
  for (char c : text) {
    switch (c) {
      case '"':
        s += "\\\"";
        break;
      case '\\':
        s += "\\\\";
        break;
      case '\n':
        s += "\\n";
        break;
      case '\t':
        s += "\\t";
        break;
      case '\r':
        s += "\\r";
        break;
      default:
        s += c;
    }
  }
  return s + "\"";
}

template <class V>
void put_tuple(std::string& s, const V& v, size_t n) {
  s += '(';
  for (size_t i = 0; i < n; ++i) {
    if (i) s += ", ";
    put_number(s, v[i]);
  }
  s += ')';
}

// One line "head[(x, y, z), ...]tail" of the first n components of each item mapped by f, appended in place
// (the big arrays of a scene are written once, never copied).
template <class C, class F>
void mapped_tuple_array(Out& o, std::string_view head, const C& items, size_t n, F f,
                        std::string_view tail = "") {
  o.indent();
  o.s += head;
  o.s += '[';
  for (size_t i = 0; i < items.size(); ++i) {
    if (i) o.s += ", ";
    put_tuple(o.s, f(items[i]), n);
  }
  o.s += ']';
  o.s += tail;
  o.s += '\n';
}
template <class C>
void tuple_array(Out& o, std::string_view head, const C& items, size_t n, std::string_view tail = "") {
  mapped_tuple_array(
      o, head, items, n, [](const auto& x) -> const auto& { return x; }, tail);
}
// One line "head[v(0), v(1), ...]" of count integers.
template <class F>
void int_array(Out& o, std::string_view head, size_t count, F v) {
  o.indent();
  o.s += head;
  o.s += '[';
  char buf[24];
  for (size_t i = 0; i < count; ++i) {
    if (i) o.s += ", ";
    auto r = std::to_chars(buf, buf + sizeof buf, v(i));
    o.s.append(buf, r.ptr);
  }
  o.s += "]\n";
}

bool is_identifier(const std::string& k) {
  if (k.empty() || std::isdigit(static_cast<unsigned char>(k[0]))) return false;
  return std::all_of(k.begin(), k.end(),
                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}
std::string dict_key(const std::string& k) {
  return is_identifier(k) ? k : usd_string(k);
}

// ---------------------------------------------------------------- JSON -> USD dictionary (generic)

void write_dict_entries(Out& o, const nlohmann::json& obj);

// `type key = value` for one JSON value; null is left out. Arrays of numbers, strings or bools become typed
// arrays, arrays of equal-length (2..4) number arrays become doubleN[], anything else a dictionary "0", "1",
// ...
void write_dict_entry(Out& o, const std::string& key, const nlohmann::json& v) {
  const std::string k = dict_key(key);
  auto all = [&](auto pred) { return std::all_of(v.begin(), v.end(), pred); };
  if (v.is_null()) return;
  if (v.is_object()) {
    o.line("dictionary " + k + " = {");
    ++o.depth;
    write_dict_entries(o, v);
    --o.depth;
    o.line("}");
  } else if (v.is_string()) {
    o.line("string " + k + " = " + usd_string(v.get<std::string>()));
  } else if (v.is_boolean()) {
    o.line("bool " + k + " = " + (v.get<bool>() ? "1" : "0"));
  } else if (v.is_number_integer()) {
    bool fits = v.is_number_unsigned()
                    ? v.get<std::uint64_t>() <= 2147483647u
                    : (v.get<std::int64_t>() >= -2147483648LL && v.get<std::int64_t>() <= 2147483647LL);
    o.line((fits ? "int " : "int64 ") + k + " = " + v.dump());
  } else if (v.is_number()) {
    o.line("double " + k + " = " + num(v.get<double>()));
  } else if (v.is_array()) {
    std::string s;
    if (v.empty()) {
      o.line("int[] " + k + " = []");
    } else if (all([](const auto& e) { return e.is_number_integer(); }) && all([](const auto& e) {
                 return e.is_number_unsigned() ? e.template get<std::uint64_t>() <= 2147483647u
                                               : std::llabs(e.template get<std::int64_t>()) <= 2147483647LL;
               })) {
      for (const auto& e : v) s += (s.empty() ? "" : ", ") + e.dump();
      o.line("int[] " + k + " = [" + s + "]");
    } else if (all([](const auto& e) { return e.is_number(); })) {
      for (const auto& e : v) {
        if (!s.empty()) s += ", ";
        put_number(s, e.template get<double>());
      }
      o.line("double[] " + k + " = [" + s + "]");
    } else if (all([](const auto& e) { return e.is_string(); })) {
      for (const auto& e : v) s += (s.empty() ? "" : ", ") + usd_string(e.template get<std::string>());
      o.line("string[] " + k + " = [" + s + "]");
    } else if (all([](const auto& e) { return e.is_boolean(); })) {
      for (const auto& e : v) s += (s.empty() ? "" : ", ") + std::string(e.template get<bool>() ? "1" : "0");
      o.line("bool[] " + k + " = [" + s + "]");
    } else if (size_t n = v[0].is_array() ? v[0].size() : 0;
               n >= 2 && n <= 4 && all([n](const auto& e) {
                 return e.is_array() && e.size() == n &&
                        std::all_of(e.begin(), e.end(), [](const auto& x) { return x.is_number(); });
               })) {
      for (const auto& e : v) {
        if (!s.empty()) s += ", ";
        std::vector<double> t;
        for (const auto& x : e) t.push_back(x.template get<double>());
        put_tuple(s, t, n);
      }
      o.line("double" + std::to_string(n) + "[] " + k + " = [" + s + "]");
    } else {
      o.line("dictionary " + k + " = {");
      ++o.depth;
      for (size_t i = 0; i < v.size(); ++i) write_dict_entry(o, std::to_string(i), v[i]);
      --o.depth;
      o.line("}");
    }
  }
}

void write_dict_entries(Out& o, const nlohmann::json& obj) {
  for (auto it = obj.begin(); it != obj.end(); ++it) write_dict_entry(o, it.key(), it.value());
}

// ---------------------------------------------------------------- validation

void check_scene(const Scene& sc) {
  auto bad = [](const std::string& what) { throw std::invalid_argument("USD export: " + what); };
  const int nn = static_cast<int>(sc.nodes.size());
  for (size_t m = 0; m < sc.meshes.size(); ++m) {
    const auto& mesh = sc.meshes[m];
    const std::string id = "mesh " + std::to_string(m) + " '" + mesh.name + "'";
    const size_t per = mesh.mode == scene::PrimitiveMode::Triangles ? 3 : 2;
    if (mesh.indices.size() % per != 0)
      bad(id + " has " + std::to_string(mesh.indices.size()) + " indices, not a multiple of " +
          std::to_string(per));
    for (auto i : mesh.indices)
      if (i >= mesh.positions.size())
        bad(id + " has index " + std::to_string(i) + " past its " + std::to_string(mesh.positions.size()) +
            " positions");
    if (!mesh.normals.empty() && mesh.normals.size() != mesh.positions.size())
      bad(id + " has " + std::to_string(mesh.normals.size()) + " normals for " +
          std::to_string(mesh.positions.size()) + " positions");
    if (mesh.material >= static_cast<int>(sc.materials.size()))
      bad(id + " names material " + std::to_string(mesh.material) + " of " +
          std::to_string(sc.materials.size()));
    for (const auto& p : mesh.positions)
      for (float x : p)
        if (!std::isfinite(x)) bad(id + " has a non-finite position");
  }
  for (int n = 0; n < nn; ++n) {
    const auto& node = sc.nodes[static_cast<size_t>(n)];
    if (node.mesh >= static_cast<int>(sc.meshes.size()))
      bad("node " + std::to_string(n) + " '" + node.name + "' names mesh " + std::to_string(node.mesh) +
          " of " + std::to_string(sc.meshes.size()));
    for (int c : node.children)
      if (c < 0 || c >= nn)
        bad("node " + std::to_string(n) + " '" + node.name + "' has child " + std::to_string(c) + " of " +
            std::to_string(nn) + " nodes");
  }
  for (int r : sc.roots)
    if (r < 0 || r >= nn)
      bad("root " + std::to_string(r) + " is not one of the " + std::to_string(nn) + " nodes");
  for (const auto& a : sc.animations) {
    for (const auto& ch : a.channels) {
      const std::string id = "animation '" + a.name + "'";
      if (ch.node < 0 || ch.node >= nn)
        bad(id + " targets node " + std::to_string(ch.node) + " of " + std::to_string(nn));
      const size_t w = ch.path == Path::Rotation ? 4 : 3;
      if (ch.times.empty()) bad(id + " has a channel without keys");
      if (ch.values.size() != ch.times.size() * w)
        bad(id + " has " + std::to_string(ch.values.size()) + " values for " +
            std::to_string(ch.times.size()) + " keys");
      for (size_t i = 0; i < ch.times.size(); ++i) {
        if (!std::isfinite(ch.times[i]) || ch.times[i] < 0)
          bad(id + " has key time " + std::to_string(ch.times[i]));
        if (i && ch.times[i] <= ch.times[i - 1]) bad(id + " has key times that do not increase");
      }
      for (double v : ch.values)
        if (!std::isfinite(v)) bad(id + " has a non-finite key value");
    }
  }
}

// ---------------------------------------------------------------- prim names

struct Names {
  std::set<std::string> used;
  std::string take(const std::string& wanted) {
    std::string base = usd_identifier(wanted), name = base;
    for (int i = 2; used.count(name); ++i) name = base + "_" + std::to_string(i);
    used.insert(name);
    return name;
  }
};

// ---------------------------------------------------------------- animation samples

// One time-sampled xform op of one node: (time code, value) with value 3 or 4 numbers (quaternions x,y,z,w).
struct Sample {
  double time;
  std::array<double, 4> v;
};

std::array<double, 4> rest_value(const scene::Transform& t, Path p) {
  switch (p) {
    case Path::Translation:
      return {t.translation[0], t.translation[1], t.translation[2], 0};
    case Path::Scale:
      return {t.scale[0], t.scale[1], t.scale[2], 0};
    case Path::Rotation:
      return t.rotation;
  }
  return {};
}

// glTF's value of a channel at t seconds: clamped outside its keys, STEP the earlier key, LINEAR lerp or, for
// rotations, slerp along the shorter arc. Used where a range boundary cuts a segment, so that the USD samples
// stay on the glTF motion exactly.
std::array<double, 4> channel_value(const scene::Channel& ch, double t) {
  const size_t w = ch.path == Path::Rotation ? 4 : 3, n = ch.times.size();
  auto key = [&](size_t i) {
    std::array<double, 4> v{0, 0, 0, 0};
    for (size_t j = 0; j < w; ++j) v[j] = ch.values[i * w + j];
    return v;
  };
  if (t <= ch.times[0]) return key(0);
  if (t >= ch.times[n - 1]) return key(n - 1);
  size_t i = 0;
  while (ch.times[i + 1] < t) ++i;
  auto a = key(i), b = key(i + 1);
  if (ch.interpolation == scene::Interpolation::Step) return a;
  const double u = (t - ch.times[i]) / (ch.times[i + 1] - ch.times[i]);
  std::array<double, 4> r{0, 0, 0, 0};
  if (w == 3) {
    for (size_t j = 0; j < 3; ++j) r[j] = a[j] + u * (b[j] - a[j]);
    return r;
  }
  double d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  if (d < 0) {
    d = -d;
    for (auto& x : b) x = -x;
  }
  double wa = 1 - u, wb = u;
  if (d < 1 - 1e-12) {
    const double th = std::acos(d);
    wa = std::sin((1 - u) * th) / std::sin(th);
    wb = std::sin(u * th) / std::sin(th);
  }
  double norm = 0;
  for (size_t j = 0; j < 4; ++j) {
    r[j] = wa * a[j] + wb * b[j];
    norm += r[j] * r[j];
  }
  for (auto& x : r) x /= std::sqrt(norm);
  return r;
}

// Samples of (node, path) over the whole timeline (see UsdTimeline in usd.hpp): each animation's keys mapped
// into its range, the first key held from the range start and the last to its end (glTF clamps), STEP keys
// held until just before the next key, and the rest pose at range boundaries where no animation moves it.
std::vector<Sample> samples_for(const Scene& sc, const std::vector<UsdRange>& ranges, const UsdOptions& opt,
                                int node, Path path) {
  const auto rest = rest_value(sc.nodes[static_cast<size_t>(node)].transform, path);
  const size_t w = path == Path::Rotation ? 4 : 3;
  std::vector<const scene::Channel*> by_anim(sc.animations.size(), nullptr);
  for (size_t k = 0; k < sc.animations.size(); ++k)
    for (const auto& ch : sc.animations[k].channels)
      if (ch.node == node && ch.path == path) {
        if (by_anim[k])
          throw std::invalid_argument("USD export: animation '" + sc.animations[k].name + "' targets node " +
                                      std::to_string(node) + " twice on the same path");
        by_anim[k] = &ch;
      }
  std::vector<Sample> out;
  auto add = [&](double t, const std::array<double, 4>& v) {
    if (!out.empty() && t <= out.back().time) return;  // keep times strictly increasing
    out.push_back({t, v});
  };
  const size_t na = sc.animations.size();
  for (size_t k = 0; k < na; ++k) {
    const scene::Channel* ch = by_anim[k];
    if (!ch) continue;
    const UsdRange r = ranges[k];
    const double first = k == 0 ? r.start : r.start + kUsdHoldGap;  // the previous range ends at r.start
    if (k > 0 && !by_anim[k - 1]) add(r.start, rest);               // at rest through the previous operation
    auto key = [&](size_t i) {
      std::array<double, 4> v{0, 0, 0, 0};
      for (size_t j = 0; j < w; ++j) v[j] = ch->values[i * w + j];
      return v;
    };
    const size_t n = ch->times.size();
    add(first,
        channel_value(*ch, (first - r.start) / opt.time_codes_per_second));  // glTF clamps before key 0
    for (size_t i = 0; i < n; ++i) {
      const double t = std::max(first, r.start + ch->times[i] * opt.time_codes_per_second);
      if (ch->interpolation == scene::Interpolation::Step && i > 0) add(t - kUsdHoldGap, key(i - 1));
      add(t, key(i));
    }
    add(r.end, key(n - 1));  // held to the range end
    if (k + 1 < na && !by_anim[k + 1]) add(r.end + kUsdHoldGap, rest);
  }
  return out;
}

// ---------------------------------------------------------------- writer

struct Writer {
  const Scene& sc;
  const UsdOptions& opt;
  Out o;
  std::vector<UsdRange> ranges;
  std::vector<std::string> material_paths;
  std::vector<std::string> node_paths;  // filled while writing
  std::vector<bool> visited;
  std::vector<std::string>
      prototype_paths;  // per scene mesh: its prototype prim, "" if shown by one node only

  void write_value_tuple(std::string& s, const std::array<double, 4>& v, Path p) {
    if (p == Path::Rotation) {
      const std::array<double, 4> wxyz{v[3], v[0], v[1], v[2]};  // USD quaternions are (w, x, y, z)
      put_tuple(s, wxyz, 4);
    } else {
      put_tuple(s, v, 3);
    }
  }

  void write_xform_ops(int n) {
    const auto& t = sc.nodes[static_cast<size_t>(n)].transform;
    std::vector<std::string> order;
    static constexpr struct {
      Path path;
      const char* type;
      const char* op;
    } kOps[] = {{Path::Translation, "double3", "xformOp:translate"},
                {Path::Rotation, "quatd", "xformOp:orient"},
                {Path::Scale, "double3", "xformOp:scale"}};
    for (const auto& op : kOps) {
      const auto rest = rest_value(t, op.path);
      const auto samples = samples_for(sc, ranges, opt, n, op.path);
      const std::array<double, 4> identity = op.path == Path::Rotation ? std::array<double, 4>{0, 0, 0, 1}
                                             : op.path == Path::Scale  ? std::array<double, 4>{1, 1, 1, 0}
                                                                       : std::array<double, 4>{0, 0, 0, 0};
      if (samples.empty() && rest == identity) continue;
      order.push_back(op.op);
      std::string s = std::string(op.type) + " " + op.op + " = ";
      write_value_tuple(s, rest, op.path);
      o.line(s);
      if (!samples.empty()) {
        o.line(std::string(op.type) + " " + op.op + ".timeSamples = {");
        ++o.depth;
        for (const auto& smp : samples) {
          std::string l = num(smp.time) + ": ";
          write_value_tuple(l, smp.v, op.path);
          o.line(l + ",");
        }
        --o.depth;
        o.line("}");
      }
    }
    if (!order.empty()) {
      std::string s = "uniform token[] xformOpOrder = [";
      for (size_t i = 0; i < order.size(); ++i) s += (i ? ", \"" : "\"") + order[i] + "\"";
      o.line(s + "]");
    }
  }

  void write_material_binding(const scene::Mesh& mesh) {
    if (mesh.material >= 0)
      o.line("rel material:binding = <" + material_paths[static_cast<size_t>(mesh.material)] + ">");
    const scene::Color c = mesh.material >= 0 ? sc.materials[static_cast<size_t>(mesh.material)].base_color
                                              : scene::Color{0.8f, 0.8f, 0.8f, 1};
    std::string s = "color3f[] primvars:displayColor = [";
    put_tuple(s, std::array<float, 3>{c.r, c.g, c.b}, 3);
    o.line(s + "] (");
    o.line("    interpolation = \"constant\"");
    o.line(")");
    if (mesh.material >= 0 && sc.materials[static_cast<size_t>(mesh.material)].blend) {
      o.line("float[] primvars:displayOpacity = [" + num(c.a) + "] (");
      o.line("    interpolation = \"constant\"");
      o.line(")");
    }
  }

  static void put_extent(std::string& s, const std::vector<scene::Vec3f>& pts, float pad) {
    std::array<float, 3> lo{0, 0, 0}, hi{0, 0, 0};
    for (size_t i = 0; i < pts.size(); ++i)
      for (int j = 0; j < 3; ++j) {
        lo[j] = i ? std::min(lo[j], pts[i][j] - pad) : pts[i][j] - pad;
        hi[j] = i ? std::max(hi[j], pts[i][j] + pad) : pts[i][j] + pad;
      }
    s += "float3[] extent = [";
    put_tuple(s, lo, 3);
    s += ", ";
    put_tuple(s, hi, 3);
    s += "]";
  }

  // A mesh shown by several nodes: the prim keeps its name and type, its content comes from the one prototype
  // (an internal reference; Pcp keeps paths outside the referenced prim, so the prototype's material binding
  // holds for every prim that references it).
  void write_mesh_reference(const scene::Mesh& mesh, const std::string& name, const std::string& prototype) {
    const bool lines = mesh.mode == scene::PrimitiveMode::Lines;
    o.line(std::string("def ") + (lines ? "BasisCurves " : "Mesh ") + usd_string(name) + " (");
    o.line("    prepend references = <" + prototype + ">");
    o.line(")");
    o.line("{");
    o.line("}");
  }

  void write_scene_mesh(int m, const std::string& name) {
    const auto& mesh = sc.meshes[static_cast<size_t>(m)];
    const std::string& proto = prototype_paths[static_cast<size_t>(m)];
    if (proto.empty())
      write_mesh(mesh, name);
    else
      write_mesh_reference(mesh, name, proto);
  }

  void write_mesh(const scene::Mesh& mesh, const std::string& name) {
    const bool lines = mesh.mode == scene::PrimitiveMode::Lines;
    const bool has_material = mesh.material >= 0;
    const std::string head = std::string("def ") + (lines ? "BasisCurves " : "Mesh ") + usd_string(name);
    if (has_material) {
      o.line(head + " (");
      o.line("    prepend apiSchemas = [\"MaterialBindingAPI\"]");
      o.line(")");
      o.line("{");
      ++o.depth;
    } else {
      o.open(head);
    }
    std::string s;
    if (lines) {
      const float width = 0.02f;
      const size_t nseg = mesh.indices.size() / 2;
      o.line("uniform token type = \"linear\"");
      int_array(o, "int[] curveVertexCounts = ", nseg, [](size_t) { return 2; });
      std::vector<scene::Vec3f> pts;
      for (auto i : mesh.indices) pts.push_back(mesh.positions[i]);
      s.clear();
      put_extent(s, pts, width / 2);
      o.line(s);
      tuple_array(o, "point3f[] points = ", pts, 3);
      o.line("float[] widths = [" + num(width) + "] (");
      o.line("    interpolation = \"constant\"");
      o.line(")");
    } else {
      const auto& mat = has_material ? sc.materials[static_cast<size_t>(mesh.material)] : scene::Material{};
      o.line(std::string("uniform bool doubleSided = ") + (mat.double_sided ? "1" : "0"));
      put_extent(s, mesh.positions, 0);
      o.line(s);
      int_array(o, "int[] faceVertexCounts = ", mesh.indices.size() / 3, [](size_t) { return 3; });
      int_array(o, "int[] faceVertexIndices = ", mesh.indices.size(),
                [&](size_t i) { return mesh.indices[i]; });
      if (!mesh.normals.empty()) {
        tuple_array(o, "normal3f[] normals = ", mesh.normals, 3, " (");
        o.line("    interpolation = \"vertex\"");
        o.line(")");
      }
      tuple_array(o, "point3f[] points = ", mesh.positions, 3);
      o.line("uniform token subdivisionScheme = \"none\"");
    }
    write_material_binding(mesh);
    o.close();
  }

  void write_instancer(const scene::Node& node, const std::string& name, const std::string& path) {
    const auto& mesh = sc.meshes[static_cast<size_t>(node.mesh)];
    const std::string proto = usd_identifier(mesh.name.empty() ? "mesh" : mesh.name);
    o.open("def PointInstancer " + usd_string(name));
    std::vector<scene::Transform> from_offsets;  // Node::instance_offsets, written as any instances
    for (size_t k = 0; node.instances.empty() && k < node.instance_offsets.size(); ++k)
      from_offsets.push_back(scene::instance_transform(node, k));
    const auto& inst = node.instances.empty() ? from_offsets : node.instances;
    mapped_tuple_array(o, "point3f[] positions = ", inst, 3,
                       [](const scene::Transform& t) -> const scene::Vec3d& { return t.translation; });
    mapped_tuple_array(o, "quath[] orientations = ", inst, 4, [](const scene::Transform& t) {
      const auto& q = t.rotation;
      return std::array<double, 4>{q[3], q[0], q[1], q[2]};  // (w, x, y, z)
    });
    mapped_tuple_array(o, "float3[] scales = ", inst, 3,
                       [](const scene::Transform& t) -> const scene::Vec3d& { return t.scale; });
    std::string s;
    int_array(o, "int[] protoIndices = ", inst.size(), [](size_t) { return 0; });
    o.line("rel prototypes = [<" + path + "/Prototypes/" + proto + ">]");
    o.open("def Scope \"Prototypes\"");
    write_scene_mesh(node.mesh, proto);
    o.close();
    o.close();
  }

  void write_node(int n, const std::string& name, const std::string& path) {
    if (visited[static_cast<size_t>(n)])
      throw std::invalid_argument("USD export: node " + std::to_string(n) + " '" +
                                  sc.nodes[static_cast<size_t>(n)].name + "' has two parents");
    visited[static_cast<size_t>(n)] = true;
    node_paths[static_cast<size_t>(n)] = path;
    const auto& node = sc.nodes[static_cast<size_t>(n)];
    o.line("def Xform " + usd_string(name) + " (");
    ++o.depth;
    o.line("displayName = " + usd_string(node.name));
    if (node.extras.is_object() && !node.extras.empty()) {
      o.line("customData = {");
      ++o.depth;
      write_dict_entries(o, node.extras);
      --o.depth;
      o.line("}");
    }
    --o.depth;
    o.line(")");
    o.line("{");
    ++o.depth;
    write_xform_ops(n);
    Names names;
    std::string geom;
    if (node.mesh >= 0) {
      const auto& mesh = sc.meshes[static_cast<size_t>(node.mesh)];
      geom = names.take(scene::instance_count(node) == 0
                            ? (mesh.name.empty() ? "mesh" : mesh.name)
                            : (mesh.name.empty() ? "instances" : mesh.name + "_instances"));
    }
    std::vector<std::string> child_names;
    for (int c : node.children) child_names.push_back(names.take(sc.nodes[static_cast<size_t>(c)].name));
    if (node.mesh >= 0) {
      if (scene::instance_count(node) == 0)
        write_scene_mesh(node.mesh, geom);
      else
        write_instancer(node, geom, path + "/" + geom);
    }
    for (size_t i = 0; i < node.children.size(); ++i)
      write_node(node.children[i], child_names[i], path + "/" + child_names[i]);
    o.close();
  }

  void write_materials(const std::string& root) {
    if (sc.materials.empty()) return;
    o.open("def Scope \"Materials\"");
    Names names;
    for (const auto& m : sc.materials) {
      const std::string name = names.take(m.name.empty() ? "material" : m.name);
      const std::string path = root + "/Materials/" + name;
      material_paths.push_back(path);
      o.open("def Material " + usd_string(name));
      o.line("token outputs:surface.connect = <" + path + "/PreviewSurface.outputs:surface>");
      o.open("def Shader \"PreviewSurface\"");
      o.line("uniform token info:id = \"UsdPreviewSurface\"");
      std::string s = "color3f inputs:diffuseColor = ";
      put_tuple(s, std::array<float, 3>{m.base_color.r, m.base_color.g, m.base_color.b}, 3);
      o.line(s);
      s = "color3f inputs:emissiveColor = ";
      put_tuple(s, std::array<float, 3>{m.emissive.r, m.emissive.g, m.emissive.b}, 3);
      o.line(s);
      o.line("float inputs:metallic = " + num(m.metallic));
      o.line("float inputs:opacity = " + num(m.blend ? m.base_color.a : 1.0f));
      o.line("float inputs:roughness = " + num(m.roughness));
      o.line("token outputs:surface");
      o.close();
      o.close();
    }
    o.close();
  }

  // Every mesh that more than one node shows (directly or as a PointInstancer's prototype) is written once,
  // under a `class` scope: abstract, so USD neither draws nor traverses it (UsdPrimDefaultPredicate), while
  // the prims that show the mesh reference it (write_mesh_reference).
  void write_prototypes(const std::string& path) {
    std::vector<int> uses(sc.meshes.size(), 0);
    for (const auto& n : sc.nodes)
      if (n.mesh >= 0) ++uses[static_cast<size_t>(n.mesh)];
    prototype_paths.assign(sc.meshes.size(), "");
    if (std::none_of(uses.begin(), uses.end(), [](int u) { return u > 1; })) return;
    o.open("class Scope " + usd_string(path.substr(path.rfind('/') + 1)));
    Names names;
    for (size_t m = 0; m < sc.meshes.size(); ++m) {
      if (uses[m] < 2) continue;
      const std::string name = names.take(sc.meshes[m].name.empty() ? "mesh" : sc.meshes[m].name);
      write_mesh(sc.meshes[m], name);
      prototype_paths[m] = path + "/" + name;
    }
    o.close();
  }

  // customLayerData: the scene extras as they are, then what USD readers need in one place.
  void write_layer_data(const std::string& root) {
    o.line("customLayerData = {");
    ++o.depth;
    static const std::set<std::string> kOwn = {"units", "group", "operations", "timeline"};
    for (auto it = sc.extras.begin(); it != sc.extras.end(); ++it)
      if (!kOwn.count(it.key())) write_dict_entry(o, it.key(), it.value());
    o.line("string units = " +
           usd_string("1 unit = 1 angstrom (metersPerUnit " + num(opt.meters_per_unit) + ")"));
    const nlohmann::json* g = nullptr;
    if (sc.extras.is_object() && sc.extras.contains("sgv") && sc.extras["sgv"].is_object())
      g = &sc.extras["sgv"];
    if (g) {
      nlohmann::json group = nlohmann::json::object();
      auto pick = [&](const char* to, std::initializer_list<const char*> from) {
        for (const char* f : from)
          if (g->contains(f) && !(*g)[f].is_null()) {
            group[to] = (*g)[f];
            return;
          }
      };
      pick("number", {"number"});
      pick("HM", {"hm", "HM", "hermann_mauguin"});
      pick("Hall", {"hall", "Hall", "hall_symbol"});
      pick("hall_number", {"hall_number"});
      pick("geometric_symbol", {"geometric_symbol"});
      if (!group.empty()) write_dict_entry(o, "group", group);
    }
    o.line("dictionary timeline = {");
    ++o.depth;
    o.line("string order = " + usd_string("operation k plays on time codes [start, end] of its entry in "
                                          "'operations', one after another; outside its range a node rests"));
    o.line("double holdGap = " + num(kUsdHoldGap));
    --o.depth;
    o.line("}");
    if (!sc.animations.empty()) {
      o.line("dictionary operations = {");
      ++o.depth;
      const int width = static_cast<int>(std::to_string(sc.animations.size()).size());
      for (size_t k = 0; k < sc.animations.size(); ++k) {
        const auto& a = sc.animations[k];
        std::string key = std::to_string(k + 1);
        key = "op" + std::string(static_cast<size_t>(width) - key.size(), '0') + key;
        const nlohmann::json* ex =
            a.extras.is_object() && a.extras.contains("sgv") && a.extras["sgv"].is_object() ? &a.extras["sgv"]
                                                                                            : nullptr;
        auto text = [&](const char* f) {
          return ex && ex->contains(f) && (*ex)[f].is_string() ? (*ex)[f].get<std::string>() : a.name;
        };
        o.line("dictionary " + key + " = {");
        ++o.depth;
        o.line("int index = " + std::to_string(k));
        o.line("string name = " + usd_string(a.name));
        o.line("string xyz = " + usd_string("\"" + text("xyz") + "\""));
        o.line("string ita = " + usd_string(text("ita")));
        o.line("double startTimeCode = " + num(ranges[k].start));
        o.line("double endTimeCode = " + num(ranges[k].end));
        o.line("double startSeconds = " + num(ranges[k].start / opt.time_codes_per_second));
        o.line("double endSeconds = " + num(ranges[k].end / opt.time_codes_per_second));
        if (ex && ex->contains("moving_nodes") && (*ex)["moving_nodes"].is_array()) {
          std::string s;
          for (const auto& m : (*ex)["moving_nodes"]) {
            if (!m.is_number_integer()) continue;
            const auto i = m.get<std::int64_t>();
            if (i < 0 || i >= static_cast<std::int64_t>(node_paths.size()) ||
                node_paths[static_cast<size_t>(i)].empty())
              continue;
            s += (s.empty() ? "" : ", ") + usd_string(node_paths[static_cast<size_t>(i)]);
          }
          o.line("string[] moving_prims = [" + s + "]");
        }
        if (a.extras.is_object() && !a.extras.empty()) write_dict_entry(o, "extras", a.extras);
        --o.depth;
        o.line("}");
      }
      --o.depth;
      o.line("}");
    }
    --o.depth;
    o.line("}");
    (void)root;
  }

  std::string run() {
    check_scene(sc);
    ranges = usd_timeline(sc, opt);
    node_paths.assign(sc.nodes.size(), "");
    visited.assign(sc.nodes.size(), false);
    const std::string root_name = usd_identifier(sc.name.empty() ? "Scene" : sc.name);
    const std::string root = "/" + root_name;

    // Prims first (node paths are needed by the layer metadata), then the header in front. Reserve roughly
    // what the big arrays take, so that the text is not copied while it grows.
    size_t estimate = 4096;
    for (const auto& n : sc.nodes) {
      estimate += 400 + scene::instance_count(n) * 100;
      if (n.mesh >= 0)
        estimate += sc.meshes[static_cast<size_t>(n.mesh)].positions.size() * 70 +
                    sc.meshes[static_cast<size_t>(n.mesh)].indices.size() * 8;
    }
    for (const auto& a : sc.animations)
      for (const auto& ch : a.channels) estimate += ch.times.size() * 160;
    o.s.reserve(estimate);
    o.depth = 0;
    o.line("def Xform " + usd_string(root_name) + " (");
    o.line("    kind = \"assembly\"");
    o.line(")");
    o.line("{");
    ++o.depth;
    write_materials(root);
    Names names;
    names.take("Materials");
    std::vector<std::string> root_names;
    for (int r : sc.roots) root_names.push_back(names.take(sc.nodes[static_cast<size_t>(r)].name));
    write_prototypes(root + "/" + names.take("Prototypes"));
    for (size_t i = 0; i < sc.roots.size(); ++i)
      write_node(sc.roots[i], root_names[i], root + "/" + root_names[i]);
    o.close();
    std::string body = std::move(o.s);

    o = Out{};
    o.line("#usda 1.0");
    o.line("(");
    ++o.depth;
    write_layer_data(root);
    o.line("defaultPrim = " + usd_string(root_name));
    o.line("doc = " + usd_string("sgv scene '" + sc.name + "'"));
    const double end = ranges.empty() ? 0 : ranges.back().end;
    o.line("endTimeCode = " + num(end));
    o.line("framesPerSecond = " + num(opt.time_codes_per_second));
    o.line("metersPerUnit = " + num(opt.meters_per_unit));
    o.line("startTimeCode = 0");
    o.line("timeCodesPerSecond = " + num(opt.time_codes_per_second));
    o.line("upAxis = \"Y\"");
    --o.depth;
    o.line(")");
    o.line("");
    o.s += body;
    return std::move(o.s);
  }
};

}  // namespace

std::string usd_identifier(const std::string& name) {
  std::string s;
  for (char c : name) {
    if (std::isalnum(static_cast<unsigned char>(c)) && static_cast<unsigned char>(c) < 128)
      s += c;
    else if (c == '_' || s.empty() || s.back() != '_')
      s += '_';
  }
  while (s.size() > 1 && s.back() == '_') s.pop_back();
  if (s.empty()) return "_";
  if (std::isdigit(static_cast<unsigned char>(s[0]))) s = "_" + s;
  return s;
}

std::vector<UsdRange> usd_timeline(const Scene& sc, const UsdOptions& opt) {
  if (!(opt.time_codes_per_second > 0) || !std::isfinite(opt.time_codes_per_second))
    throw std::invalid_argument("USD export: time codes per second must be positive, not " +
                                std::to_string(opt.time_codes_per_second));
  std::vector<UsdRange> out;
  double t = 0;
  for (const auto& a : sc.animations) {
    double dur = 0;
    for (const auto& ch : a.channels)
      if (!ch.times.empty()) dur = std::max(dur, static_cast<double>(ch.times.back()));
    // At least one frame, so that a range always has room for its first key after the hold gap.
    const double codes = std::max(dur * opt.time_codes_per_second, 1.0);
    out.push_back({t, t + codes});
    t += codes;
  }
  return out;
}

std::string to_usda(const Scene& scene, const UsdOptions& options) {
  if (!(options.meters_per_unit > 0) || !std::isfinite(options.meters_per_unit))
    throw std::invalid_argument("USD export: metersPerUnit must be positive, not " +
                                std::to_string(options.meters_per_unit));
  Writer w{scene, options, {}, {}, {}, {}, {}, {}};
  return w.run();
}

}  // namespace sgv::exporters
