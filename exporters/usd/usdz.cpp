// The .usdz package (Pixar's "Usdz File Format Specification"): a zip archive (PKWARE APPNOTE 6.3) of stored,
// unencrypted files, the default layer first, every file's data 64-byte aligned.
#include <array>
#include <stdexcept>

#include "common/output_file.hpp"
#include "usd/usd.hpp"

namespace sgv::exporters {

namespace {

constexpr std::array<std::uint32_t, 256> make_crc_table() {
  std::array<std::uint32_t, 256> t{};
  for (std::uint32_t n = 0; n < 256; ++n) {
    std::uint32_t c = n;
    for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    t[n] = c;
  }
  return t;
}
constexpr std::array<std::uint32_t, 256> kCrcTable = make_crc_table();

void put16(std::vector<std::uint8_t>& b, std::uint32_t v) {
  b.push_back(static_cast<std::uint8_t>(v));
  b.push_back(static_cast<std::uint8_t>(v >> 8));
}
void put32(std::vector<std::uint8_t>& b, std::uint32_t v) {
  put16(b, v & 0xFFFF);
  put16(b, v >> 16);
}

constexpr std::uint32_t kDosTime = 0;       // 00:00:00
constexpr std::uint32_t kDosDate = 0x0021;  // 1980-01-01: fixed, so that equal input gives equal bytes

}  // namespace

std::uint32_t crc32(const std::uint8_t* data, std::size_t size) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < size; ++i) c = kCrcTable[(c ^ data[i]) & 0xFF] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

std::vector<std::uint8_t> usdz_package(const std::vector<std::pair<std::string, std::string>>& files) {
  std::vector<std::uint8_t> zip, central;
  size_t total = 22;
  for (const auto& f : files) total += 2 * (30 + 46 + 2 * f.first.size()) + 128 + f.second.size();
  zip.reserve(total);
  if (files.empty()) throw std::invalid_argument("USDZ: a package needs at least its default layer");
  for (const auto& [name, data] : files) {
    if (name.empty() || name.size() > 0xFFFF)
      throw std::invalid_argument("USDZ: bad file name '" + name + "'");
    if (data.size() >= 0xFFFFFFFFull || zip.size() + data.size() + 1024 >= 0xFFFFFFFFull)
      throw std::invalid_argument("USDZ: '" + name + "' is too large for a zip without ZIP64 (4 GiB)");
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(data.data());
    const std::uint32_t crc = crc32(bytes, data.size());
    const std::uint32_t size = static_cast<std::uint32_t>(data.size());
    const std::uint32_t offset = static_cast<std::uint32_t>(zip.size());
    // Data starts after the 30-byte local header, the name and the extra field; pad the extra field so that
    // it starts on a 64-byte boundary. An extra field is a 4-byte header (id, size) plus data, so pad is 0 or
    // >= 4.
    std::size_t pad = (64 - (offset + 30 + name.size()) % 64) % 64;
    if (pad > 0 && pad < 4) pad += 64;
    put32(zip, 0x04034b50);  // local file header
    put16(zip, 10);          // version needed: 1.0 (stored)
    put16(zip, 0);           // flags: no encryption, no data descriptor
    put16(zip, 0);           // method: stored
    put16(zip, kDosTime);
    put16(zip, kDosDate);
    put32(zip, crc);
    put32(zip, size);  // compressed size
    put32(zip, size);  // uncompressed size
    put16(zip, static_cast<std::uint32_t>(name.size()));
    put16(zip, static_cast<std::uint32_t>(pad));
    zip.insert(zip.end(), name.begin(), name.end());
    if (pad) {
      put16(zip, 0x1986);  // the id Pixar's own writer uses for this padding
      put16(zip, static_cast<std::uint32_t>(pad - 4));
      zip.insert(zip.end(), pad - 4, 0);
    }
    zip.insert(zip.end(), bytes, bytes + data.size());

    put32(central, 0x02014b50);  // central directory header
    put16(central, 10);          // made by: MS-DOS, 1.0
    put16(central, 10);
    put16(central, 0);
    put16(central, 0);
    put16(central, kDosTime);
    put16(central, kDosDate);
    put32(central, crc);
    put32(central, size);
    put32(central, size);
    put16(central, static_cast<std::uint32_t>(name.size()));
    put16(central, 0);  // extra
    put16(central, 0);  // comment
    put16(central, 0);  // disk
    put16(central, 0);  // internal attributes
    put32(central, 0);  // external attributes
    put32(central, offset);
    central.insert(central.end(), name.begin(), name.end());
  }
  const std::uint32_t cd_offset = static_cast<std::uint32_t>(zip.size());
  const std::uint32_t cd_size = static_cast<std::uint32_t>(central.size());
  zip.insert(zip.end(), central.begin(), central.end());
  put32(zip, 0x06054b50);  // end of central directory
  put16(zip, 0);
  put16(zip, 0);
  put16(zip, static_cast<std::uint32_t>(files.size()));
  put16(zip, static_cast<std::uint32_t>(files.size()));
  put32(zip, cd_size);
  put32(zip, cd_offset);
  put16(zip, 0);  // comment length
  return zip;
}

std::vector<std::uint8_t> to_usdz(const scene::Scene& scene, const UsdOptions& options) {
  if (extension_of(options.layer_name) != ".usda")
    throw std::invalid_argument("USDZ: the default layer's name must end in .usda, not '" +
                                options.layer_name + "'");
  return usdz_package({{options.layer_name, to_usda(scene, options)}});
}

void write_usd(const scene::Scene& scene, const std::string& path, const UsdOptions& options) {
  const std::string ext = extension_of(path);
  if (ext == ".usda") {
    write_file_atomically(path, to_usda(scene, options));
  } else if (ext == ".usdz") {
    const auto bytes = to_usdz(scene, options);
    write_file_atomically(path, std::span<const std::uint8_t>(bytes));
  } else {
    throw std::invalid_argument("unknown USD extension '" + ext + "' in '" + path + "' (use .usda or .usdz)");
  }
}

}  // namespace sgv::exporters
