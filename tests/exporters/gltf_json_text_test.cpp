// The glTF JSON's text: extras are written as nlohmann's own dump() of the same value would write them, and
// every number as the shortest text std::to_chars gives (of the double, or of its float with compact JSON),
// however many numbers repeat or share a slot of the writer's memo of number texts.
#include <gtest/gtest.h>

#include <charconv>
#include <cstdint>
#include <string>
#include <vector>

#include "gltf/gltf_exporter.hpp"

using nlohmann::json;

namespace {

std::string json_chunk(const std::vector<std::uint8_t>& glb) {
  EXPECT_GE(glb.size(), 20u);
  const std::uint32_t n = glb[12] | (glb[13] << 8) | (glb[14] << 16) | (std::uint32_t(glb[15]) << 24);
  return {glb.begin() + 20, glb.begin() + 20 + n};
}

template <typename Number>
std::string shortest(Number x) {
  char buf[32];
  return {buf, std::to_chars(buf, buf + sizeof buf, x).ptr};
}

// Extras of every JSON kind: escapes, UTF-8, control characters, integers at both ends, floating point
// (nlohmann prints 2.0 as "2.0"), empty and nested containers, null.
json varied_extras() {
  json j;
  j["plain"] = "4+(0,0,1/4) 1/4,0,z";
  j["escapes"] = "tab\tquote\"back\\slash\nend\r\b\f";
  j["control"] = std::string("\x01\x1f", 2);
  j["delete"] = "\x7f";
  j["utf8"] = "\xc3\xbc \xe2\x88\x92 \xf0\x9f\x98\x80";
  j["\xc3\xa9 key \"q\""] = 1;
  j["negative"] = -42;
  j["min"] = std::int64_t(-9223372036854775807 - 1);
  j["max"] = std::uint64_t(18446744073709551615u);
  j["floats"] = {0.1, 1e-7, 2.0, -3.5e300, 1.0 / 3};
  j["empty_list"] = json::array();
  j["empty_object"] = json::object();
  j["nothing"] = nullptr;
  j["flags"] = {true, false};
  j["nested"] = {1, {2, {{"x", false}, {"y", {json::object(), json::array()}}}}};
  return j;
}

}  // namespace

TEST(GltfJsonText, ExtrasAreNlohmannsDump) {
  sgv::scene::Scene s;
  s.name = "extras";
  s.extras["sgv"] = varied_extras();
  sgv::scene::Node n;
  n.name = "node";
  n.extras["sgv"] = varied_extras();
  n.extras["layer"] = "cell";
  s.nodes.push_back(n);
  s.roots = {0};
  sgv::scene::Animation a;
  a.name = "a";
  a.channels.push_back(
      {0, sgv::scene::Path::Translation, sgv::scene::Interpolation::Linear, {0, 1}, {0, 0, 0, 1, 0, 0}});
  a.extras["sgv"] = varied_extras();
  s.animations.push_back(a);
  for (bool compact : {false, true}) {
    sgv::exporters::GltfOptions o;
    o.compact_json = compact;
    const std::string text = json_chunk(sgv::exporters::to_glb(s, o));
    EXPECT_NE(text.find("\"nodes\":[0],\"extras\":" + s.extras.dump() + "}"), std::string::npos) << text;
    EXPECT_NE(text.find("\"name\":\"node\",\"extras\":" + n.extras.dump() + "}"), std::string::npos) << text;
    EXPECT_NE(text.find("],\"extras\":" + a.extras.dump() + "}"), std::string::npos) << text;
  }
}

TEST(GltfJsonText, InvalidUtf8InExtrasIsRefusedAsNlohmannRefusesIt) {
  sgv::scene::Scene s;
  s.name = "bad";
  sgv::scene::Node n;
  n.name = "node";
  n.extras["sgv"] = {{"text", "\xff\xfe"}};
  s.nodes.push_back(n);
  s.roots = {0};
  EXPECT_THROW((void)n.extras.dump(), json::type_error);
  EXPECT_THROW((void)sgv::exporters::to_glb(s), json::type_error);
}

TEST(GltfJsonText, NumbersAreTheShortestTextOfEachValue) {
  // 4000 nodes: distinct values (a fixed sequence of bit patterns), values that repeat, and small fractions
  // of a cell; more distinct numbers than the writer's memo has slots, so slots are shared and replaced.
  sgv::scene::Scene s;
  s.name = "numbers";
  std::uint64_t x = 0x9E3779B97F4A7C15u;
  auto next = [&x] {
    x ^= x << 13, x ^= x >> 7, x ^= x << 17;
    return double(x >> 11) / double(1ull << 53) * 200.0 - 100.0;
  };
  for (int i = 0; i < 4000; ++i) {
    sgv::scene::Node n;
    n.name = "n" + std::to_string(i);
    const double repeat = 0.125 * (i % 7 + 1);
    n.transform.translation = {next(), repeat, i % 3 == 0 ? next() : repeat / 3};
    n.transform.scale = {1, i % 5 == 0 ? next() : 2.0, 1};
    s.nodes.push_back(n);
    s.roots.push_back(i);
  }
  for (bool compact : {false, true}) {
    sgv::exporters::GltfOptions o;
    o.compact_json = compact;
    const std::string text = json_chunk(sgv::exporters::to_glb(s, o));
    auto number = [&](double d) { return compact ? shortest(static_cast<float>(d)) : shortest(d); };
    std::size_t at = 0;
    for (const auto& n : s.nodes) {
      const auto& t = n.transform.translation;
      const auto& sc = n.transform.scale;
      const std::string expected = "{\"name\":\"" + n.name + "\",\"translation\":[" + number(t[0]) + "," +
                                   number(t[1]) + "," + number(t[2]) + "],\"scale\":[" + number(sc[0]) + "," +
                                   number(sc[1]) + "," + number(sc[2]) + "]}";
      at = text.find(expected, at);
      ASSERT_NE(at, std::string::npos) << (compact ? "compact " : "") << expected;
    }
  }
}
