#include "html/html.hpp"

#include <algorithm>
#include <cctype>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string_view>

#include "common/markup.hpp"
#include "html/assets.hpp"

namespace sgv::exporters {
namespace {

std::uint32_t read_u32(std::span<const std::uint8_t> b, std::size_t at) {
  return std::uint32_t(b[at]) | std::uint32_t(b[at + 1]) << 8 | std::uint32_t(b[at + 2]) << 16 |
         std::uint32_t(b[at + 3]) << 24;
}

// The JSON chunk of a GLB (glTF 2.0 spec, section 4.4 "Binary glTF layout").
nlohmann::json glb_json(std::span<const std::uint8_t> glb) {
  if (glb.size() < 20 || read_u32(glb, 0) != 0x46546C67u)  // "glTF"
    throw std::invalid_argument("not a binary glTF (.glb) file: no 'glTF' magic");
  if (std::uint32_t version = read_u32(glb, 4); version != 2)
    throw std::invalid_argument("binary glTF version " + std::to_string(version) + " is not 2");
  if (read_u32(glb, 8) != glb.size())
    throw std::invalid_argument("binary glTF length field " + std::to_string(read_u32(glb, 8)) +
                                " does not match the " + std::to_string(glb.size()) + " bytes given");
  const std::uint32_t json_length = read_u32(glb, 12);
  if (read_u32(glb, 16) != 0x4E4F534Au)  // "JSON"
    throw std::invalid_argument("binary glTF: the first chunk is not JSON");
  if (json_length > glb.size() - 20) throw std::invalid_argument("binary glTF: the JSON chunk is truncated");
  auto first = reinterpret_cast<const char*>(glb.data() + 20);
  nlohmann::json json = nlohmann::json::parse(first, first + json_length, nullptr, false);
  if (json.is_discarded() || !json.is_object())
    throw std::invalid_argument("binary glTF: the JSON chunk is not a JSON object");
  return json;
}

std::string base64(std::span<const std::uint8_t> bytes) {  // RFC 4648, with padding
  static constexpr char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    std::uint32_t v = std::uint32_t(bytes[i]) << 16 | std::uint32_t(bytes[i + 1]) << 8 | bytes[i + 2];
    for (int s = 18; s >= 0; s -= 6) out += digits[(v >> s) & 63];
  }
  if (std::size_t rest = bytes.size() - i; rest > 0) {
    std::uint32_t v = std::uint32_t(bytes[i]) << 16 | (rest > 1 ? std::uint32_t(bytes[i + 1]) << 8 : 0);
    out += digits[(v >> 18) & 63];
    out += digits[(v >> 12) & 63];
    out += rest > 1 ? digits[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

using common::escape;

// A string or number field of an object as text; empty if absent.
std::string text_of(const nlohmann::json& obj, const char* key) {
  if (!obj.is_object() || !obj.contains(key)) return {};
  const auto& v = obj[key];
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  return {};
}

struct Header {
  std::string title;  // plain text for <title>
  std::string html;   // the page's heading block
};

// "F d -3 m" -> "Fd-3m": the short symbol as the International Tables print it.
std::string compact(std::string_view hm) {
  std::string out;
  for (char c : hm)
    if (c != ' ') out += c;
  return out;
}

// The setting choice in words (ITA 2016 1.5.4): "origin choice 2", "hexagonal axes", "unique axis b, cell
// choice 1"; empty for the only setting.
std::string choice_text(const std::string& choice) {
  if (choice.empty()) return {};
  if (choice == "1" || choice == "2") return "origin choice " + choice;
  if (choice == "H") return "hexagonal axes";
  if (choice == "R") return "rhombohedral axes";
  if (choice.size() <= 3 && (choice[0] == 'a' || choice[0] == 'b' || choice[0] == 'c') &&
      choice.find_first_not_of("abc123", 1) == std::string::npos &&
      choice.find_first_of("abc", 1) == std::string::npos)
    return "unique axis " + choice.substr(0, 1) +
           (choice.size() > 1 ? ", cell choice " + choice.substr(1) : "");
  return "setting " + choice;
}

// "O2 Si" -> "O<sub>2</sub>Si" (escaped).
std::string formula_html(const std::string& formula) {
  std::string out;
  bool in_sub = false;
  for (char c : formula) {
    bool digit = (c >= '0' && c <= '9') || (c == '.' && in_sub);
    if (c == ' ') continue;
    if (digit && !in_sub) out += "<sub>", in_sub = true;
    if (!digit && in_sub) out += "</sub>", in_sub = false;
    out += escape(std::string_view(&c, 1));
  }
  if (in_sub) out += "</sub>";
  return out;
}

Header header(const nlohmann::json& json, const HtmlOptions& options) {
  nlohmann::json scene0 = nlohmann::json::object();
  if (json.contains("scenes") && json["scenes"].is_array() && !json["scenes"].empty())
    scene0 = json["scenes"][0];
  nlohmann::json meta = nlohmann::json::object();
  if (scene0.contains("extras") && scene0["extras"].is_object() && scene0["extras"].contains("sgv"))
    meta = scene0["extras"]["sgv"];
  const std::string number = text_of(meta, "number");
  const std::string hm = compact(text_of(meta, "hm"));
  const std::string geometric = text_of(meta, "geometric_symbol");
  const std::string choice = choice_text(text_of(meta, "choice"));
  nlohmann::json structure = nlohmann::json::object();
  if (meta.contains("structure") && meta["structure"].is_object()) structure = meta["structure"];
  const std::string formula = text_of(structure, "formula");
  const std::string z = text_of(structure, "z");
  const std::string source = text_of(structure, "source");
  std::string title = options.title;
  bool title_is_hm = false;
  if (title.empty()) title = text_of(structure, "name");
  if (title.empty() && !hm.empty()) title = hm, title_is_hm = true;
  if (title.empty()) title = text_of(scene0, "name");
  if (title.empty()) title = "sgv scene";

  // <title>: "Si O2 (O2Si, Z = 3) - P3_121 (No. 152) - COD 1526860", or "Fd-3m (No. 227), origin choice 2".
  Header h;
  h.title = title;
  if (!formula.empty())
    h.title += " (" + compact(formula) + (z.empty() || z == "0" ? "" : ", Z = " + z) + ")";
  if (!title_is_hm && !hm.empty() && !structure.empty()) h.title += " - " + hm;
  if (!number.empty()) h.title += " (No. " + number + ")";
  if (!choice.empty()) h.title += ", " + choice;
  if (!source.empty()) h.title += " - " + source;
  if (!options.subtitle.empty()) h.title += " - " + options.subtitle;

  if (!number.empty()) h.html += "<span class=\"sgv-number\">No. " + escape(number) + "</span>";
  h.html += std::string("<h1") + (title_is_hm ? " class=\"sgv-sym\"" : "") + ">" + escape(title) + "</h1>";
  if (!formula.empty()) {
    h.html += "<span class=\"sgv-formula\">" + formula_html(formula) + "</span>";
    if (!z.empty() && z != "0") h.html += "<span class=\"sgv-z\"><i>Z</i> = " + escape(z) + "</span>";
  }
  if (!title_is_hm && !hm.empty()) h.html += "<span class=\"sgv-hm sgv-sym\">" + escape(hm) + "</span>";
  if (!choice.empty()) h.html += "<span class=\"sgv-choice\">" + escape(choice) + "</span>";
  if (!geometric.empty())
    h.html += "<span class=\"sgv-geo\">geometric symbol <b>" + escape(geometric) + "</b></span>";
  if (!source.empty()) h.html += "<span class=\"sgv-source\">" + escape(source) + "</span>";
  if (!options.subtitle.empty())
    h.html += "<span class=\"sgv-subtitle\">" + escape(options.subtitle) + "</span>";
  return h;
}

bool uses_extension(const nlohmann::json& json, std::string_view name) {
  if (!json.contains("extensionsUsed") || !json["extensionsUsed"].is_array()) return false;
  const auto& used = json["extensionsUsed"];
  return std::any_of(used.begin(), used.end(), [&](const auto& e) { return e.is_string() && e == name; });
}

}  // namespace

std::string to_html(std::span<const std::uint8_t> glb, const HtmlOptions& options) {
  const nlohmann::json json = glb_json(glb);
  const Header head = header(json, options);
  std::string draco;
  if (uses_extension(json, "KHR_draco_mesh_compression")) {
    draco = "<script type=\"application/octet-stream\" id=\"sgv-draco-wrapper\">" +
            std::string(html_assets::draco_wrapper_b64) + "</script>\n" +
            "<script type=\"application/octet-stream\" id=\"sgv-draco-wasm\">" +
            std::string(html_assets::draco_wasm_b64) + "</script>\n";
  }
  const std::string model = base64(glb);
  std::string diagram;
  if (!options.diagram_svg.empty()) {
    // Raw text inside <script type="image/svg+xml"> (HTML: a script's content ends at "</script"): the page
    // parses it as XML. Refuse rather than alter markup that would end the block early.
    std::string lower = options.diagram_svg;
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    if (lower.find("</script") != std::string::npos || lower.find("<!--") != std::string::npos)
      throw std::invalid_argument(
          "the diagram's SVG contains '</script' or '<!--'; it cannot go into the page");
    diagram = "<script type=\"image/svg+xml\" id=\"sgv-diagram\">" + options.diagram_svg + "</script>\n";
  }

  // Fill the template's @SGV_NAME@ placeholders in one pass, so that inserted text is never scanned again.
  const std::string_view page = html_assets::page_html;
  std::string out;
  out.reserve(page.size() + model.size() + html_assets::viewer_js.size() + draco.size() + 4096);
  std::size_t at = 0;
  while (true) {
    std::size_t open = page.find("@SGV_", at);
    if (open == std::string_view::npos) break;
    std::size_t close = page.find('@', open + 1);
    if (close == std::string_view::npos) break;
    out.append(page.substr(at, open - at));
    const std::string_view key = page.substr(open + 1, close - open - 1);
    if (key == "SGV_TITLE")
      out += escape(head.title);
    else if (key == "SGV_HEADER")
      out += head.html;
    else if (key == "SGV_CSS")
      out += html_assets::viewer_css;
    else if (key == "SGV_JS")
      out += html_assets::viewer_js;
    else if (key == "SGV_MODEL")
      out += model;
    else if (key == "SGV_DRACO")
      out += draco;
    else if (key == "SGV_DIAGRAM")
      out += diagram;
    else
      throw std::logic_error("page template: unknown placeholder " + std::string(key));
    at = close + 1;
  }
  out.append(page.substr(at));
  return out;
}

}  // namespace sgv::exporters
