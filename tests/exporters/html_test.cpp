// to_html: the page carries the GLB byte for byte, the viewer and (only for Draco models) the decoder, takes
// its header from scenes[0].extras.sgv or the options, escapes text, refers to nothing outside itself, and
// refuses input that is not a GLB. The page's behaviour in a browser is tested by tests/tools/html.cmake.
#include "html/html.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <nlohmann/json.hpp>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using sgv::exporters::HtmlOptions;
using sgv::exporters::to_html;

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(std::uint8_t(v >> (8 * i)));
}

// A GLB with the given JSON and a binary chunk of `bin` bytes (glTF 2.0 spec 4.4).
std::vector<std::uint8_t> make_glb(const nlohmann::json& json, std::size_t bin = 0) {
  std::string text = json.dump();
  while (text.size() % 4) text += ' ';
  std::size_t bin_padded = (bin + 3) / 4 * 4;
  std::vector<std::uint8_t> out;
  put_u32(out, 0x46546C67);
  put_u32(out, 2);
  put_u32(out, std::uint32_t(12 + 8 + text.size() + (bin ? 8 + bin_padded : 0)));
  put_u32(out, std::uint32_t(text.size()));
  put_u32(out, 0x4E4F534A);
  out.insert(out.end(), text.begin(), text.end());
  if (bin) {
    put_u32(out, std::uint32_t(bin_padded));
    put_u32(out, 0x004E4942);
    for (std::size_t i = 0; i < bin_padded; ++i) out.push_back(std::uint8_t(i * 37 + 11));
  }
  return out;
}

nlohmann::json group_json() {
  return {{"asset", {{"version", "2.0"}}},
          {"scene", 0},
          {"scenes",
           {{{"name", "diamond"},
             {"nodes", nlohmann::json::array()},
             {"extras",
              {{"sgv",
                {{"number", 227},
                 {"hall_number", 525},
                 {"hm", "Fd-3m"},
                 {"geometric_symbol", "4\u03043\u0304"}}}}}}}}};
}

std::vector<std::uint8_t> decode_base64(const std::string& s) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  std::vector<std::uint8_t> out;
  std::uint32_t acc = 0;
  int bits = 0;
  for (char c : s) {
    if (c == '=') break;
    int v = value(c);
    if (v < 0) throw std::runtime_error("bad base64 character");
    acc = acc << 6 | std::uint32_t(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(std::uint8_t(acc >> bits));
    }
  }
  return out;
}

std::string model_of(const std::string& page) {
  const std::string open = "<script type=\"application/octet-stream\" id=\"sgv-model\">";
  auto a = page.find(open);
  EXPECT_NE(a, std::string::npos);
  a += open.size();
  return page.substr(a, page.find("</script>", a) - a);
}

TEST(Html, CarriesTheGlbByteForByte) {
  // Binary chunk sizes that give every remainder of the total length modulo 3 (base64 padding).
  for (std::size_t bin : {0u, 4u, 8u, 12u, 100u}) {
    const auto glb = make_glb(group_json(), bin);
    const std::string page = to_html(glb);
    const std::string b64 = model_of(page);
    EXPECT_EQ(b64.size() % 4, 0u);
    EXPECT_EQ(decode_base64(b64), glb) << "bin " << bin;
  }
}

TEST(Html, HeaderFromTheSceneMetadata) {
  const std::string page = to_html(make_glb(group_json()));
  EXPECT_NE(page.find("<title>Fd-3m (No. 227)</title>"), std::string::npos);
  EXPECT_NE(page.find("<span class=\"sgv-number\">No. 227</span>"), std::string::npos);
  EXPECT_NE(page.find("<h1 class=\"sgv-sym\">Fd-3m</h1>"), std::string::npos);
  EXPECT_NE(page.find("geometric symbol <b>4\u03043\u0304</b>"), std::string::npos);
}

TEST(Html, HeaderNamesTheSettingChoice) {
  auto j = group_json();
  j["scenes"][0]["extras"]["sgv"]["hm"] = "F d -3 m";
  j["scenes"][0]["extras"]["sgv"]["choice"] = "2";
  const std::string page = to_html(make_glb(j));
  EXPECT_NE(page.find("<title>Fd-3m (No. 227), origin choice 2</title>"), std::string::npos);
  EXPECT_NE(page.find("<span class=\"sgv-choice\">origin choice 2</span>"), std::string::npos);
  j["scenes"][0]["extras"]["sgv"]["choice"] = "H";
  EXPECT_NE(to_html(make_glb(j)).find("<title>Fd-3m (No. 227), hexagonal axes</title>"), std::string::npos);
}

TEST(Html, HeaderNamesTheStructure) {
  auto j = group_json();
  j["scenes"][0]["extras"]["sgv"]["number"] = 152;
  j["scenes"][0]["extras"]["sgv"]["hm"] = "P 3_1 2 1";
  j["scenes"][0]["extras"]["sgv"]["structure"] = {
      {"name", "Quartz"}, {"formula", "O2 Si"}, {"z", 3}, {"source", "COD 1526860"}};
  const std::string page = to_html(make_glb(j));
  EXPECT_NE(page.find("<title>Quartz (O2Si, Z = 3) - P3_121 (No. 152) - COD 1526860</title>"),
            std::string::npos);
  EXPECT_NE(page.find("<h1>Quartz</h1>"), std::string::npos);
  EXPECT_NE(page.find("<span class=\"sgv-formula\">O<sub>2</sub>Si</span>"), std::string::npos);
  EXPECT_NE(page.find("<i>Z</i> = 3"), std::string::npos);
  EXPECT_NE(page.find("<span class=\"sgv-source\">COD 1526860</span>"), std::string::npos);
}

TEST(Html, OptionsOverrideTheTitle) {
  const std::string page = to_html(make_glb(group_json()), HtmlOptions{"Diamond", "C, a = 3.567 \u00c5"});
  EXPECT_NE(page.find("<title>Diamond (No. 227) - C, a = 3.567 \u00c5</title>"), std::string::npos);
  EXPECT_NE(page.find("<h1>Diamond</h1>"), std::string::npos);
  EXPECT_NE(page.find("<span class=\"sgv-hm sgv-sym\">Fd-3m</span>"), std::string::npos);
  EXPECT_NE(page.find("<span class=\"sgv-subtitle\">C, a = 3.567 \u00c5</span>"), std::string::npos);
}

TEST(Html, WithoutMetadataTheSceneNameOrAPlainTitle) {
  nlohmann::json j = {{"asset", {{"version", "2.0"}}}, {"scenes", {{{"name", "my scene"}}}}};
  EXPECT_NE(to_html(make_glb(j)).find("<title>my scene</title>"), std::string::npos);
  nlohmann::json bare = {{"asset", {{"version", "2.0"}}}};
  EXPECT_NE(to_html(make_glb(bare)).find("<title>sgv scene</title>"), std::string::npos);
}

TEST(Html, EscapesText) {
  auto j = group_json();
  j["scenes"][0]["extras"]["sgv"]["hm"] = "P<script>&\"'";
  const std::string page = to_html(make_glb(j));
  EXPECT_EQ(page.find("P<script>"), std::string::npos);
  EXPECT_NE(page.find("P&lt;script&gt;&amp;&quot;&#39;"), std::string::npos);
}

TEST(Html, DracoDecoderOnlyForDracoModels) {
  const std::string plain = to_html(make_glb(group_json()));
  EXPECT_EQ(plain.find("id=\"sgv-draco-wasm\""), std::string::npos);
  auto j = group_json();
  j["extensionsUsed"] = {"KHR_draco_mesh_compression"};
  j["extensionsRequired"] = {"KHR_draco_mesh_compression"};
  const std::string draco = to_html(make_glb(j));
  for (const char* id : {"sgv-draco-wasm", "sgv-draco-wrapper"}) {
    const std::string open = std::string("<script type=\"application/octet-stream\" id=\"") + id + "\">";
    auto a = draco.find(open);
    ASSERT_NE(a, std::string::npos) << id;
    a += open.size();
    const auto bytes = decode_base64(draco.substr(a, draco.find("</script>", a) - a));
    ASSERT_GT(bytes.size(), 10000u) << id;
    if (std::string(id) == "sgv-draco-wasm") {  // a WebAssembly module: "\0asm", version 1
      EXPECT_EQ(std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + 8),
                (std::vector<std::uint8_t>{0, 'a', 's', 'm', 1, 0, 0, 0}));
    }
  }
}

TEST(Html, SelfContained) {
  const std::string page = to_html(make_glb(group_json()));
  EXPECT_EQ(page.find("@SGV_"), std::string::npos);  // every placeholder filled
  // Nothing is loaded from elsewhere: no external scripts, style sheets, images or fonts ...
  EXPECT_FALSE(std::regex_search(
      page, std::regex(R"(<(script|img|link|iframe|source)[^>]*\s(src|href)\s*=)", std::regex::icase)));
  EXPECT_EQ(page.find("@import"), std::string::npos);
  // ... and the Content-Security-Policy forbids it: only inline code, data: and blob:.
  EXPECT_NE(page.find("http-equiv=\"Content-Security-Policy\" content=\"default-src 'none';"),
            std::string::npos);
  // The viewer is inlined: three.js is in there, and exactly one executable script.
  EXPECT_NE(page.find("Three.js Authors"), std::string::npos);
  std::size_t scripts = 0;
  for (auto at = page.find("<script>"); at != std::string::npos; at = page.find("<script>", at + 1))
    ++scripts;
  EXPECT_EQ(scripts, 1u);
  EXPECT_GT(page.size(), 200000u);
}

TEST(Html, CarriesTheDiagramOnlyWhenGiven) {
  const std::string svg =
      "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 10 10\"><g data-sgv-kind=\"mirror\"/></svg>";
  sgv::exporters::HtmlOptions o;
  o.diagram_svg = svg;
  const std::string page = to_html(make_glb(group_json()), o);
  EXPECT_NE(page.find("<script type=\"image/svg+xml\" id=\"sgv-diagram\">" + svg + "</script>"),
            std::string::npos);
  EXPECT_EQ(to_html(make_glb(group_json())).find("id=\"sgv-diagram\""), std::string::npos);
  // markup that would end its <script> block early is refused, not altered
  for (const std::string bad : {svg + "</SCRIPT>", svg + "<!-- x -->"}) {
    o.diagram_svg = bad;
    EXPECT_THROW(to_html(make_glb(group_json()), o), std::invalid_argument) << bad;
  }
}

TEST(Html, RefusesWhatIsNotAGlb) {
  const auto good = make_glb(group_json(), 8);
  auto expect_refused = [](std::vector<std::uint8_t> bytes, const std::string& reason) {
    try {
      to_html(bytes);
      ADD_FAILURE() << "accepted: " << reason;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
    }
  };
  expect_refused({}, "no 'glTF' magic");
  std::string text = "{\"asset\":{\"version\":\"2.0\"}}";
  expect_refused(std::vector<std::uint8_t>(text.begin(), text.end()), "no 'glTF' magic");
  auto v1 = good;
  v1[4] = 1;
  expect_refused(v1, "version 1 is not 2");
  auto longer = good;
  longer.push_back(0);
  expect_refused(longer, "does not match");
  auto bin_first = good;
  bin_first[16] = 'B';
  expect_refused(bin_first, "first chunk is not JSON");
  auto truncated = good;
  truncated[12] = 0xff;
  truncated[13] = 0xff;
  expect_refused(truncated, "truncated");
  auto not_json = make_glb(nlohmann::json::array({1, 2}));
  expect_refused(not_json, "not a JSON object");
}

}  // namespace
