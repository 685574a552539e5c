// A small, independent reader of USDA text for the tests: it tokenizes and parses the layer (metadata, prims,
// properties, time samples) without using the exporter, and evaluates xform ops over time the way USD does
// (linear interpolation between samples, quaternions by shortest-path slerp as GfSlerp, values held before
// the first and after the last sample, ops composed in xformOpOrder).
#pragma once
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace usd_test {

struct Value {
  enum Kind { Atom, String, Path, Tuple, List, Dict } kind = Atom;
  std::string text;                                    // Atom, String (unescaped), Path
  std::vector<Value> items;                            // Tuple, List
  std::vector<std::pair<std::string, Value>> entries;  // Dict: key -> value
  std::vector<std::string> types;                      // Dict: declared type of each entry ("" if none)

  const Value* find(const std::string& key) const {
    for (const auto& [k, v] : entries)
      if (k == key) return &v;
    return nullptr;
  }
  Value* find(const std::string& key) {
    for (auto& [k, v] : entries)
      if (k == key) return &v;
    return nullptr;
  }
  const Value& at(const std::string& key) const {
    if (auto* v = find(key)) return *v;
    throw std::runtime_error("no entry '" + key + "'");
  }
  double number() const { return std::stod(text); }
  std::vector<double> numbers() const {
    std::vector<double> out;
    for (const auto& i : items) out.push_back(i.number());
    return out;
  }
};

struct Attr {
  std::string type, name;
  bool has_default = false;
  Value value;
  std::vector<std::pair<double, Value>> samples;
  Value meta;
};

struct Prim {
  std::string specifier, type, name, path;
  Value meta;
  std::map<std::string, Attr> attrs;
  std::vector<std::string> children;  // paths
  std::string parent;
};

struct Layer {
  Value meta;
  std::map<std::string, Prim> prims;  // by path
  std::vector<std::string> roots;
};

// ---------------------------------------------------------------- tokenizer

struct Token {
  enum Kind { Word, Str, PathTok, Punct, End } kind;
  std::string text;
  int line;
};

inline std::vector<Token> tokenize(const std::string& s) {
  std::vector<Token> out;
  int line = 1;
  size_t i = 0;
  auto err = [&](const std::string& m) {
    throw std::runtime_error("usda line " + std::to_string(line) + ": " + m);
  };
  if (s.rfind("#usda 1.0", 0) != 0) err("missing '#usda 1.0' header");
  while (i < s.size() && s[i] != '\n') ++i;
  while (i < s.size()) {
    char c = s[i];
    if (c == '\n') {
      ++line;
      ++i;
      continue;
    }
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
      continue;
    }
    if (c == '#') {
      while (i < s.size() && s[i] != '\n') ++i;
      continue;
    }
    if (c == '"' || c == '\'') {
      const char q = c;
      std::string v;
      ++i;
      while (true) {
        if (i >= s.size() || s[i] == '\n') err("unterminated string");
        if (s[i] == q) break;
        if (s[i] == '\\') {
          ++i;
          if (i >= s.size()) err("unterminated string");
          char e = s[i];
          v += e == 'n' ? '\n' : e == 't' ? '\t' : e == 'r' ? '\r' : e;
        } else {
          v += s[i];
        }
        ++i;
      }
      ++i;
      out.push_back({Token::Str, v, line});
      continue;
    }
    if (c == '<') {
      size_t j = s.find('>', i);
      if (j == std::string::npos) err("unterminated path");
      out.push_back({Token::PathTok, s.substr(i + 1, j - i - 1), line});
      i = j + 1;
      continue;
    }
    if (std::string("()[]{}=,;").find(c) != std::string::npos) {
      out.push_back({Token::Punct, std::string(1, c), line});
      ++i;
      continue;
    }
    if (c == ':') {
      out.push_back({Token::Punct, ":", line});
      ++i;
      continue;
    }
    auto word_char = [](char ch) {
      return std::isalnum(static_cast<unsigned char>(ch)) ||
             std::string("_.:+-").find(ch) != std::string::npos;
    };
    if (!word_char(c)) err(std::string("unexpected character '") + c + "'");
    size_t j = i;
    while (j < s.size() && word_char(s[j])) ++j;
    std::string w = s.substr(i, j - i);
    i = j;
    if (w.size() > 1 && w.back() == ':') {  // "48:" in time samples
      w.pop_back();
      out.push_back({Token::Word, w, line});
      out.push_back({Token::Punct, ":", line});
    } else {
      out.push_back({Token::Word, w, line});
    }
  }
  out.push_back({Token::End, "", line});
  return out;
}

// ---------------------------------------------------------------- parser

struct Parser {
  std::vector<Token> t;
  size_t p = 0;
  Layer layer;

  const Token& peek(size_t k = 0) const { return t[std::min(p + k, t.size() - 1)]; }
  [[noreturn]] void err(const std::string& m) const {
    throw std::runtime_error("usda line " + std::to_string(peek().line) + ": " + m + " (at '" + peek().text +
                             "')");
  }
  bool is(const char* punct) const { return peek().kind == Token::Punct && peek().text == punct; }
  void expect(const char* punct) {
    if (!is(punct)) err(std::string("expected '") + punct + "'");
    ++p;
  }
  std::string word() {
    if (peek().kind != Token::Word) err("expected a word");
    return t[p++].text;
  }

  Value value() {
    const Token& k = peek();
    Value v;
    if (k.kind == Token::Str) {
      v.kind = Value::String;
      v.text = k.text;
      ++p;
      return v;
    }
    if (k.kind == Token::PathTok) {
      v.kind = Value::Path;
      v.text = k.text;
      ++p;
      return v;
    }
    if (k.kind == Token::Word) {
      v.kind = Value::Atom;
      v.text = k.text;
      ++p;
      return v;
    }
    if (is("(") || is("[")) {
      const bool tuple = is("(");
      v.kind = tuple ? Value::Tuple : Value::List;
      const char* close = tuple ? ")" : "]";
      ++p;
      while (!is(close)) {
        v.items.push_back(value());
        if (is(","))
          ++p;
        else if (!is(close))
          err("expected ',' or a closing bracket");
      }
      ++p;
      return v;
    }
    if (is("{")) return dict();
    err("expected a value");
  }

  // `type key = value` entries (dictionaries) or `time: value` entries (time samples).
  Value dict() {
    expect("{");
    Value v;
    v.kind = Value::Dict;
    while (!is("}")) {
      std::vector<std::string> words;
      while (!is("=") && !is(":")) {
        if (peek().kind == Token::Word || peek().kind == Token::Str)
          words.push_back(t[p++].text);
        else if (is("[") && peek(1).kind == Token::Punct && peek(1).text == "]") {
          words.back() += "[]";
          p += 2;
        } else
          err("bad dictionary entry");
      }
      ++p;
      if (words.empty()) err("dictionary entry without key");
      std::string type;
      for (size_t i = 0; i + 1 < words.size(); ++i) type += (i ? " " : "") + words[i];
      v.types.push_back(type);
      v.entries.push_back({words.back(), value()});
      if (is(",") || is(";")) ++p;
    }
    ++p;
    return v;
  }

  // ( key = value  prepend key = value  "doc" ... )
  Value metadata() {
    expect("(");
    Value v;
    v.kind = Value::Dict;
    while (!is(")")) {
      if (peek().kind == Token::Str) {
        v.types.push_back("");
        v.entries.push_back({"doc", value()});
        continue;
      }
      std::string key = word();
      if (key == "prepend" || key == "append" || key == "delete" || key == "add" || key == "reorder")
        key = word();
      expect("=");
      v.types.push_back("");
      v.entries.push_back({key, value()});
      if (is(";")) ++p;
    }
    ++p;
    return v;
  }

  void prim(const std::string& parent) {
    Prim pr;
    pr.specifier = word();
    if (peek().kind == Token::Word) pr.type = word();
    if (peek().kind != Token::Str) err("expected a prim name");
    pr.name = t[p++].text;
    pr.parent = parent;
    pr.path = parent.empty() ? "/" + pr.name : parent + "/" + pr.name;
    if (is("(")) pr.meta = metadata();
    expect("{");
    const std::string path = pr.path;
    if (layer.prims.count(path)) err("duplicate prim " + path);
    layer.prims[path] = pr;
    if (parent.empty())
      layer.roots.push_back(path);
    else
      layer.prims[parent].children.push_back(path);
    while (!is("}")) {
      const std::string& w = peek().text;
      if (peek().kind == Token::Word && (w == "def" || w == "class" || w == "over")) {
        prim(path);
        continue;
      }
      property(path);
    }
    ++p;
  }

  void property(const std::string& prim_path) {
    Attr a;
    std::string w = word();
    while (w == "custom" || w == "uniform" || w == "varying" || w == "config") w = word();
    if (w == "rel") {
      a.type = "rel";
    } else {
      a.type = w;
      if (is("[")) {
        expect("[");
        expect("]");
        a.type += "[]";
      }
    }
    std::string name = word();
    bool samples = false;
    const std::string ts = ".timeSamples";
    if (name.size() > ts.size() && name.compare(name.size() - ts.size(), ts.size(), ts) == 0) {
      samples = true;
      name.resize(name.size() - ts.size());
    }
    Attr& dst = layer.prims[prim_path].attrs[name];
    if (dst.type.empty()) dst.type = a.type;
    dst.name = name;
    if (dst.type != a.type) err("attribute " + name + " declared with two types");
    if (is("=")) {
      ++p;
      Value v = value();
      if (samples) {
        if (v.kind != Value::Dict) err("time samples must be a dictionary");
        for (const auto& [k, x] : v.entries) dst.samples.push_back({std::stod(k), x});
        for (size_t i = 1; i < dst.samples.size(); ++i)
          if (dst.samples[i].first <= dst.samples[i - 1].first)
            err("time samples of " + name + " do not increase");
      } else {
        dst.has_default = true;
        dst.value = v;
      }
    }
    if (is("(")) dst.meta = metadata();
  }

  Layer run() {
    if (is("(")) layer.meta = metadata();
    while (peek().kind != Token::End) prim("");
    return layer;
  }
};

// The layer as written (references not composed).
inline Layer parse_usda_layer(const std::string& text) {
  Parser ps;
  ps.t = tokenize(text);
  return ps.run();
}

// ---------------------------------------------------------------- internal references

// Maps a path inside the referenced prim `from` to the referencing prim `to`; other paths stay (an internal
// reference keeps the identity mapping of the root: Pcp, "internal references maintain full namespace
// visibility outside the source & target").
inline std::string map_path(const std::string& p, const std::string& from, const std::string& to) {
  if (p == from) return to;
  if (p.size() > from.size() && p.compare(0, from.size(), from) == 0 &&
      (p[from.size()] == '/' || p[from.size()] == '.'))
    return to + p.substr(from.size());
  return p;
}
inline Value map_paths(Value v, const std::string& from, const std::string& to) {
  if (v.kind == Value::Path) v.text = map_path(v.text, from, to);
  for (auto& i : v.items) i = map_paths(i, from, to);
  return v;
}

// Adds the opinions of prim `src` that `dst` lacks (type, metadata, attributes, child prims, recursively):
// the referencing prim's own opinions are stronger.
inline void graft(Layer& l, const std::string& src, const std::string& dst, const std::string& from,
                  const std::string& to) {
  const Prim s = l.prims.at(src);  // a copy: l.prims grows below
  Prim& d = l.prims.at(dst);
  if (d.type.empty()) d.type = s.type;
  for (size_t i = 0; i < s.meta.entries.size(); ++i)
    if (s.meta.entries[i].first != "references" && !d.meta.find(s.meta.entries[i].first)) {
      d.meta.kind = Value::Dict;
      d.meta.types.push_back(s.meta.types[i]);
      d.meta.entries.push_back({s.meta.entries[i].first, map_paths(s.meta.entries[i].second, from, to)});
    }
  for (const auto& [name, a] : s.attrs)
    if (!d.attrs.count(name)) {
      Attr m = a;
      m.value = map_paths(a.value, from, to);
      d.attrs[name] = m;
    }
  for (const auto& c : s.children) {
    const Prim& sc = l.prims.at(c);
    const std::string cp = dst + "/" + sc.name;
    if (!l.prims.count(cp)) {
      Prim n;
      n.specifier = sc.specifier, n.name = sc.name, n.path = cp, n.parent = dst;
      l.prims[cp] = n;
      l.prims.at(dst).children.push_back(cp);
    }
    graft(l, c, cp, from, to);
  }
}

// Composes every prim's internal references (`references = </path>` or a list of them, the first strongest).
// Throws for a reference to a prim the layer does not have, to another layer, or in a cycle.
inline void compose_references(Layer& l) {
  std::vector<std::string> paths;
  for (const auto& [path, p] : l.prims) paths.push_back(path);
  std::map<std::string, int> state;  // 1 composing, 2 done
  auto compose = [&](auto& self, const std::string& path) -> void {
    if (state[path] == 2) return;
    if (state[path] == 1) throw std::runtime_error("reference cycle at " + path);
    state[path] = 1;
    const Value* refs = l.prims.at(path).meta.find("references");
    std::vector<std::string> targets;
    if (refs) {
      if (refs->kind == Value::Path) targets.push_back(refs->text);
      for (const auto& r : refs->items) {
        if (r.kind != Value::Path) throw std::runtime_error(path + ": only internal references are read");
        targets.push_back(r.text);
      }
      if (refs->kind != Value::Path && refs->kind != Value::List)
        throw std::runtime_error(path + ": only internal references are read");
    }
    for (const auto& t : targets) {
      if (!l.prims.count(t))
        throw std::runtime_error(path + " references " + t + ", which the layer does not have");
      self(self, t);
      graft(l, t, path, t, path);
    }
    state[path] = 2;
  };
  for (const auto& p : paths) compose(compose, p);
}

// The layer with its internal references composed, as a USD stage would show it.
inline Layer parse_usda(const std::string& text) {
  Layer l = parse_usda_layer(text);
  compose_references(l);
  return l;
}

// ---------------------------------------------------------------- evaluation

using Vec4 = std::array<double, 4>;
using Mat4 = std::array<double, 16>;  // column-major, like glTF

inline Vec4 to_vec(const Value& v) {
  Vec4 r{0, 0, 0, 0};
  for (size_t i = 0; i < v.items.size() && i < 4; ++i) r[i] = v.items[i].number();
  return r;
}

// Value of an attribute at time code t (USD: held before the first and after the last sample, linear in
// between; quaternions (w,x,y,z) by slerp along the shorter arc).
// kDefault asks for the default (rest) values, UsdTimeCode::Default().
constexpr double kDefault = std::numeric_limits<double>::quiet_NaN();
inline Vec4 eval(const Attr& a, double t) {
  if (a.samples.empty() || std::isnan(t)) {
    if (!a.has_default) throw std::runtime_error("attribute " + a.name + " has no value");
    return to_vec(a.value);
  }
  const auto& s = a.samples;
  if (t <= s.front().first) return to_vec(s.front().second);
  if (t >= s.back().first) return to_vec(s.back().second);
  size_t i = 1;
  while (s[i].first < t) ++i;
  const double u = (t - s[i - 1].first) / (s[i].first - s[i - 1].first);
  Vec4 a0 = to_vec(s[i - 1].second), a1 = to_vec(s[i].second), r{};
  if (a.type.rfind("quat", 0) == 0) {
    double d = a0[0] * a1[0] + a0[1] * a1[1] + a0[2] * a1[2] + a0[3] * a1[3];
    if (d < 0) {
      d = -d;
      for (auto& x : a1) x = -x;
    }
    double w0 = 1 - u, w1 = u;
    if (d < 0.9999999) {
      const double th = std::acos(std::min(1.0, d));
      w0 = std::sin((1 - u) * th) / std::sin(th);
      w1 = std::sin(u * th) / std::sin(th);
    }
    double n = 0;
    for (int j = 0; j < 4; ++j) {
      r[j] = w0 * a0[j] + w1 * a1[j];
      n += r[j] * r[j];
    }
    for (auto& x : r) x /= std::sqrt(n);
  } else {
    for (int j = 0; j < 4; ++j) r[j] = a0[j] + u * (a1[j] - a0[j]);
  }
  return r;
}

inline Mat4 mul(const Mat4& a, const Mat4& b) {
  Mat4 r{};
  for (int c = 0; c < 4; ++c)
    for (int rr = 0; rr < 4; ++rr) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += a[k * 4 + rr] * b[c * 4 + k];
      r[c * 4 + rr] = s;
    }
  return r;
}
inline Mat4 identity() {
  return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
}

// Local transform of a prim at time t: the product of its xformOpOrder ops (translate, orient (w,x,y,z),
// scale).
inline Mat4 local_matrix(const Prim& pr, double t) {
  Mat4 m = identity();
  auto it = pr.attrs.find("xformOpOrder");
  if (it == pr.attrs.end()) return m;
  for (const auto& op : it->second.value.items) {
    auto a = pr.attrs.find(op.text);
    if (a == pr.attrs.end()) throw std::runtime_error(pr.path + ": xformOpOrder names missing " + op.text);
    const Vec4 v = eval(a->second, t);
    Mat4 o = identity();
    if (op.text == "xformOp:translate") {
      o[12] = v[0], o[13] = v[1], o[14] = v[2];
    } else if (op.text == "xformOp:scale") {
      o[0] = v[0], o[5] = v[1], o[10] = v[2];
    } else if (op.text == "xformOp:orient") {
      const double w = v[0], x = v[1], y = v[2], z = v[3];
      o = {1 - 2 * (y * y + z * z),
           2 * (x * y + z * w),
           2 * (x * z - y * w),
           0,
           2 * (x * y - z * w),
           1 - 2 * (x * x + z * z),
           2 * (y * z + x * w),
           0,
           2 * (x * z + y * w),
           2 * (y * z - x * w),
           1 - 2 * (x * x + y * y),
           0,
           0,
           0,
           0,
           1};
    } else {
      throw std::runtime_error(pr.path + ": unexpected op " + op.text);
    }
    m = mul(m, o);
  }
  return m;
}

inline Mat4 world_matrix(const Layer& l, const std::string& path, double t) {
  const Prim& pr = l.prims.at(path);
  const Mat4 local = local_matrix(pr, t);
  return pr.parent.empty() ? local : mul(world_matrix(l, pr.parent, t), local);
}

}  // namespace usd_test
