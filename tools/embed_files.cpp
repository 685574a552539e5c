// Writes a C++ source that holds files as std::string_view constants (exporters/html/assets.hpp), so that
// build/sgv carries the page viewer and needs neither node nor node_modules, at build time or at run time.
// Run by exporters/html/viewer.cmake:
//   sgv_embed_files OUT.cpp NAME=FILE[:KIND] ...
// KIND: text (as is), inline (as is, and refused if it could end the <script>/<style> element that holds it),
// base64 (the file's bytes in base64, for <script type="application/octet-stream">).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <string_view>

namespace {

constexpr std::string_view kDelimiter = "sgvA7q";  // raw-string delimiter; checked to be absent
constexpr std::size_t kChunk = 30000;              // bytes per literal: small lines and diagnostics

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string base64(std::string_view bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16 |
                       static_cast<unsigned char>(bytes[i + 1]) << 8 |
                       static_cast<unsigned char>(bytes[i + 2]);
    for (int s = 18; s >= 0; s -= 6) out += kAlphabet[(v >> s) & 63];
  }
  if (const std::size_t rest = bytes.size() - i; rest > 0) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (rest == 2) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += rest == 2 ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

// True if text is well-formed UTF-8 (no overlong forms, surrogates or code points above U+10FFFF).
bool valid_utf8(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    std::size_t n = c < 0x80 ? 0 : (c >> 5) == 6 ? 1 : (c >> 4) == 14 ? 2 : (c >> 3) == 30 ? 3 : 4;
    if (n == 4 || i + n >= text.size() + (n == 0)) return false;  // bad lead byte, or truncated
    unsigned cp = n == 0 ? c : c & (0x3f >> n);
    for (std::size_t k = 1; k <= n; ++k) {
      const auto d = static_cast<unsigned char>(text[i + k]);
      if ((d >> 6) != 2) return false;
      cp = cp << 6 | (d & 0x3f);
    }
    static constexpr unsigned kMin[] = {0, 0x80, 0x800, 0x10000};
    if (cp < kMin[n] || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff)) return false;
    i += n + 1;
  }
  return true;
}

// Raw-string literals of at most about kChunk bytes each, split only between two ASCII bytes so that every
// literal is valid UTF-8 on its own.
std::string literal(std::string_view text) {
  const std::string close = ")" + std::string(kDelimiter) + "\"";
  if (text.find(close) != std::string_view::npos)
    throw std::runtime_error("contains the raw-string delimiter");
  if (text.empty()) return "\"\"";
  std::string out;
  for (std::size_t at = 0; at < text.size();) {
    std::size_t end = std::min(at + kChunk, text.size());
    while (end < text.size() &&
           (static_cast<unsigned char>(text[end]) > 0x7f || static_cast<unsigned char>(text[end - 1]) > 0x7f))
      ++end;
    if (!out.empty()) out += '\n';
    out += "R\"" + std::string(kDelimiter) + "(" + std::string(text.substr(at, end - at)) + close;
    at = end;
  }
  return out;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return s;
}

std::string constant(const std::string& spec) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0) throw std::runtime_error(spec + ": expected NAME=FILE[:KIND]");
  const std::string name = spec.substr(0, eq);
  std::string file = spec.substr(eq + 1), kind = "text";
  for (const char* k : {"text", "inline", "base64"}) {
    const std::string suffix = std::string(":") + k;
    if (file.size() > suffix.size() &&
        file.compare(file.size() - suffix.size(), suffix.size(), suffix) == 0) {
      kind = k;
      file.resize(file.size() - suffix.size());
    }
  }
  const std::string bytes = read_file(file);
  std::string text;
  if (kind == "base64") {
    text = base64(bytes);
  } else {
    if (!valid_utf8(bytes)) throw std::runtime_error(file + ": not valid UTF-8");
    if (bytes.find('\0') != std::string::npos) throw std::runtime_error(file + ": contains a NUL byte");
    if (kind == "inline")
      for (const char* bad : {"</script", "</style", "<!--"})
        if (lower(bytes).find(bad) != std::string::npos)
          throw std::runtime_error(file + ": contains \"" + bad + "\", which would break the page");
    text = bytes;
  }
  try {
    return "\n// " + std::filesystem::path(file).filename().string() + " (" + kind + ", " +
           std::to_string(text.size()) + " bytes)\nconst std::string_view " + name + "{\n" + literal(text) +
           ",\n" + std::to_string(text.size()) + "};\n";
  } catch (const std::exception& e) {
    throw std::runtime_error(file + ": " + e.what());
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: sgv_embed_files OUT.cpp NAME=FILE[:text|inline|base64] ...\n");
    return 2;
  }
  try {
    std::string cpp =
        "// Generated by tools/embed_files.cpp at build time. Do not edit.\n#include \"html/assets.hpp\"\n\n"
        "namespace sgv::exporters::html_assets {\n";
    for (int i = 2; i < argc; ++i) cpp += constant(argv[i]);
    cpp += "\n}  // namespace sgv::exporters::html_assets\n";
    const std::filesystem::path out = argv[1], tmp = out.string() + ".tmp";
    if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
    {
      std::ofstream o(tmp, std::ios::binary);
      o << cpp;
      if (!o.flush()) throw std::runtime_error(tmp.string() + ": cannot write");
    }
    std::filesystem::rename(tmp, out);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sgv_embed_files: %s\n", e.what());
    return 1;
  }
  return 0;
}
