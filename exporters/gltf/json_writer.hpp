// Streaming JSON text for the glTF document: written straight into one string, no DOM. Numbers in the
// shortest form that reads back to the same double (std::to_chars), so the same scene gives the same bytes.
// Internal to exporters/gltf.
#pragma once
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

namespace sgv::exporters::detail {

struct JsonWriter {
  std::string out;
  bool pretty = false;  // one member per line, indented (the .gltf text)
  int depth = 0;
  bool first = true;  // nothing written yet at this level (no comma needed)

  void newline() {
    out += '\n';
    out.append(static_cast<std::size_t>(depth), ' ');
  }
  // Before a value or a key: the comma, and in pretty mode the line break before keys.
  void separate(bool is_key) {
    if (!first) out += ',';
    first = false;
    if (pretty && is_key) newline();
  }
  JsonWriter& key(std::string_view k) {
    if (!pretty && quoted_plain(k, ':')) {
      first = true;
      return *this;
    }
    separate(true);
    string_text(k);
    out += ':';
    first = true;  // the value follows the colon directly
    return *this;
  }
  JsonWriter& begin_object() {
    separate(false);
    out += '{';
    ++depth;
    first = true;
    return *this;
  }
  JsonWriter& end_object() {
    --depth;
    if (pretty && !first) newline();
    out += '}';
    first = false;
    return *this;
  }
  JsonWriter& begin_array() {
    separate(false);
    out += '[';
    ++depth;
    first = true;
    return *this;
  }
  JsonWriter& end_array() {
    --depth;
    out += ']';
    first = false;
    return *this;
  }
  JsonWriter& value(std::string_view s) {
    if (quoted_plain(s, 0)) return *this;
    separate(false);
    string_text(s);
    return *this;
  }
  JsonWriter& value(const char* s) { return value(std::string_view(s)); }
  JsonWriter& value(bool b) {
    separate(false);
    out += b ? "true" : "false";
    return *this;
  }
  JsonWriter& value(std::int64_t v) {
    char buf[24];
    buf[0] = ',';
    char* end = std::to_chars(buf + 1, buf + sizeof buf, v).ptr;
    out.append(first ? buf + 1 : buf, end);
    first = false;
    return *this;
  }
  JsonWriter& value(int v) { return value(static_cast<std::int64_t>(v)); }
  JsonWriter& value(std::size_t v) { return value(static_cast<std::int64_t>(v)); }
  JsonWriter& value(double d) {
    if (!std::isfinite(d)) throw std::invalid_argument("bad scene: a number is not finite");
    return number(std::bit_cast<std::uint64_t>(d), d);
  }
  // d rounded to float32, in the shortest form that reads back to that float.
  JsonWriter& value_as_float(double d) {
    if (!std::isfinite(d) || !std::isfinite(static_cast<float>(d)))
      throw std::invalid_argument("bad scene: a number is not finite");
    const auto f = static_cast<float>(d);
    return number(kFloatTag | std::bit_cast<std::uint32_t>(f), f);
  }
  // The text to append one already serialised JSON value to, after its separator.
  std::string& raw() {
    separate(false);
    return out;
  }
  template <typename Range>
  JsonWriter& numbers(const Range& r) {
    begin_array();
    for (const auto& x : r) value(x);
    return end_array();
  }
  template <typename Range>
  JsonWriter& numbers_as_float(const Range& r) {
    begin_array();
    for (const auto& x : r) value_as_float(x);
    return end_array();
  }

 private:
  // The shortest decimals already written, by bit pattern: a scene repeats few distinct numbers (transforms
  // on the cell's grid, the same rotations), and std::to_chars of a double costs ~600 instructions.
  struct NumberText {
    std::uint64_t bits = kNoBits;
    std::uint8_t size = 0;
    char text[23];
  };
  static constexpr int kNumberTextsLog2 = 10;
  static constexpr std::uint64_t kNoBits = ~std::uint64_t(0);                  // a NaN: never written
  static constexpr std::uint64_t kFloatTag = std::uint64_t(0x7FF00001) << 32;  // float bits in a NaN's
  std::unique_ptr<NumberText[]> number_texts;

  template <typename Number>
  JsonWriter& number(std::uint64_t bits, Number x) {
    if (!number_texts) number_texts = std::make_unique<NumberText[]>(std::size_t(1) << kNumberTextsLog2);
    NumberText& e = number_texts[(bits * 0x9E3779B97F4A7C15u) >> (64 - kNumberTextsLog2)];
    char buf[32];
    buf[0] = ',';
    char* end;
    if (e.bits == bits) {
      std::memcpy(buf + 1, e.text, e.size);
      end = buf + 1 + e.size;
    } else {
      end = std::to_chars(buf + 1, buf + sizeof buf, x).ptr;
      const auto size = static_cast<std::size_t>(end - buf - 1);
      if (size <= sizeof e.text) {
        e.bits = bits;
        e.size = static_cast<std::uint8_t>(size);
        std::memcpy(e.text, buf + 1, size);
      }
    }
    out.append(first ? buf + 1 : buf, end);
    first = false;
    return *this;
  }

  // A string of up to 64 characters that needs no escapes, with its separator and `suffix` (0: none), in
  // one append; false (nothing written) for any other.
  bool quoted_plain(std::string_view s, char suffix) {
    if (s.size() > 64) return false;
    for (char ch : s) {
      auto c = static_cast<unsigned char>(ch);
      if (c < 0x20 || c >= 0x80 || c == '"' || c == '\\') return false;
    }
    char buf[72];
    std::size_t n = 0;
    if (!first) buf[n++] = ',';
    buf[n++] = '"';
    std::memcpy(buf + n, s.data(), s.size());
    n += s.size();
    buf[n++] = '"';
    if (suffix) buf[n++] = suffix;
    out.append(buf, n);
    first = false;
    return true;
  }

  // JSON string with the escapes RFC 8259 requires; UTF-8 must be valid (glTF JSON is UTF-8).
  void string_text(std::string_view s) {
    static const char* hex = "0123456789abcdef";
    out += '"';
    std::size_t plain = 0;  // start of the run of characters copied as they are
    auto flush = [&](std::size_t i) { out.append(s.data() + plain, i - plain); };
    for (std::size_t i = 0; i < s.size(); ++i) {
      auto c = static_cast<unsigned char>(s[i]);
      if (c >= 0x20 && c < 0x80 && c != '"' && c != '\\') continue;  // most names: one append at the end
      flush(i);
      plain = i + 1;
      if (c == '"' || c == '\\') {
        out += '\\';
        out += static_cast<char>(c);
      } else if (c < 0x20) {
        out += "\\u00";
        out += hex[c >> 4];
        out += hex[c & 15];
      } else {
        std::size_t len = c >= 0xF5 ? 0 : c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : c >= 0xC2 ? 2 : 0;
        bool ok = len > 0 && i + len <= s.size();
        for (std::size_t k = 1; ok && k < len; ++k)
          ok = (static_cast<unsigned char>(s[i + k]) & 0xC0) == 0x80;
        if (!ok)
          throw std::invalid_argument("bad scene: the name '" + std::string(s) + "' is not valid UTF-8");
        out.append(s.data() + i, len);
        i += len - 1;
        plain = i + 1;
      }
    }
    flush(s.size());
    out += '"';
  }
};

}  // namespace sgv::exporters::detail
