// The .usdz package checked by the tests' own zip reader (PKWARE APPNOTE 6.3 layout), and atomic writing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "usd/usd.hpp"
#include "usd_reader.hpp"
#include "usd_synthetic.hpp"

namespace fs = std::filesystem;
using namespace sgv::exporters;

namespace {

std::uint32_t rd16(const std::vector<std::uint8_t>& b, size_t o) {
  if (o + 2 > b.size()) throw std::runtime_error("zip: read past the end");
  return b[o] | (b[o + 1] << 8);
}
std::uint32_t rd32(const std::vector<std::uint8_t>& b, size_t o) {
  return rd16(b, o) | (rd16(b, o + 2) << 16);
}

// Bit-by-bit CRC-32 (no table), independent of the exporter's.
std::uint32_t slow_crc(const std::uint8_t* p, size_t n) {
  std::uint32_t c = 0xFFFFFFFF;
  for (size_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1)));
  }
  return ~c;
}

struct ZipEntry {
  std::string name;
  size_t data_offset;
  std::string data;
  std::uint32_t method, flags, crc;
};

// Reads the archive through its central directory and checks each local header against it.
std::vector<ZipEntry> read_zip(const std::vector<std::uint8_t>& z) {
  if (z.size() < 22) throw std::runtime_error("zip: too short");
  const size_t eocd = z.size() - 22;  // no archive comment
  if (rd32(z, eocd) != 0x06054b50) throw std::runtime_error("zip: no end of central directory record");
  const size_t count = rd16(z, eocd + 10), cd_size = rd32(z, eocd + 12), cd = rd32(z, eocd + 16);
  if (cd + cd_size != eocd) throw std::runtime_error("zip: central directory does not end at the EOCD");
  std::vector<ZipEntry> out;
  size_t p = cd;
  for (size_t i = 0; i < count; ++i) {
    if (rd32(z, p) != 0x02014b50) throw std::runtime_error("zip: bad central header");
    ZipEntry e;
    e.flags = rd16(z, p + 8);
    e.method = rd16(z, p + 10);
    e.crc = rd32(z, p + 16);
    const size_t csize = rd32(z, p + 20), usize = rd32(z, p + 24);
    const size_t nlen = rd16(z, p + 28), xlen = rd16(z, p + 30), clen = rd16(z, p + 32);
    const size_t local = rd32(z, p + 42);
    e.name.assign(reinterpret_cast<const char*>(&z[p + 46]), nlen);
    p += 46 + nlen + xlen + clen;
    if (csize != usize) throw std::runtime_error("zip: compressed size differs from size");
    // Local header.
    if (rd32(z, local) != 0x04034b50) throw std::runtime_error("zip: bad local header");
    if (rd16(z, local + 6) != e.flags || rd16(z, local + 8) != e.method || rd32(z, local + 14) != e.crc ||
        rd32(z, local + 18) != csize || rd32(z, local + 22) != usize)
      throw std::runtime_error("zip: local header disagrees with the central directory");
    const size_t lnlen = rd16(z, local + 26), lxlen = rd16(z, local + 28);
    if (std::string(reinterpret_cast<const char*>(&z[local + 30]), lnlen) != e.name)
      throw std::runtime_error("zip: name differs");
    // Extra-field records must tile the extra field exactly.
    for (size_t x = local + 30 + lnlen; x < local + 30 + lnlen + lxlen;) {
      const size_t len = rd16(z, x + 2);
      x += 4 + len;
      if (x > local + 30 + lnlen + lxlen) throw std::runtime_error("zip: extra field overruns");
    }
    e.data_offset = local + 30 + lnlen + lxlen;
    if (e.data_offset + usize > cd) throw std::runtime_error("zip: data overruns");
    e.data.assign(reinterpret_cast<const char*>(&z[e.data_offset]), usize);
    out.push_back(e);
  }
  if (p != eocd) throw std::runtime_error("zip: central directory size mismatch");
  return out;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("sgv_usd_test_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  size_t count() const {
    return static_cast<size_t>(std::distance(fs::directory_iterator(path), fs::directory_iterator()));
  }
};

}  // namespace

TEST(Usdz, Crc32KnownValues) {
  const std::string check = "123456789";
  EXPECT_EQ(crc32(reinterpret_cast<const std::uint8_t*>(check.data()), check.size()), 0xCBF43926u);
  EXPECT_EQ(crc32(nullptr, 0), 0u);
}

TEST(Usdz, PackageRules) {
  const auto scene = usd_test::synthetic_scene();
  const auto z = to_usdz(scene);
  const auto entries = read_zip(z);
  ASSERT_EQ(entries.size(), 1u);
  const auto& e = entries[0];
  EXPECT_EQ(e.name, "scene.usda");    // the default layer comes first
  EXPECT_EQ(e.method, 0u);            // stored
  EXPECT_EQ(e.flags & 1u, 0u);        // not encrypted
  EXPECT_EQ(e.data_offset % 64, 0u);  // 64-byte aligned
  EXPECT_EQ(e.crc, slow_crc(reinterpret_cast<const std::uint8_t*>(e.data.data()), e.data.size()));
  EXPECT_EQ(e.data, to_usda(scene));
  EXPECT_NO_THROW(usd_test::parse_usda(e.data));
  EXPECT_EQ(z, to_usdz(scene));  // deterministic (fixed timestamps)
}

TEST(Usdz, EveryFileAlignedWhateverTheNameLengths) {
  for (size_t pad = 0; pad < 70; ++pad) {
    const std::string first = "a" + std::string(pad, 'x') + ".usda";
    const auto z = usdz_package(
        {{first, "#usda 1.0\n"}, {"tex/b.png", std::string(pad * 3 + 1, '\x89')}, {"c.usda", ""}});
    const auto entries = read_zip(z);
    ASSERT_EQ(entries.size(), 3u);
    EXPECT_EQ(entries[0].name, first);
    for (const auto& e : entries) {
      EXPECT_EQ(e.data_offset % 64, 0u) << e.name << " pad " << pad;
      EXPECT_EQ(e.crc, slow_crc(reinterpret_cast<const std::uint8_t*>(e.data.data()), e.data.size()));
    }
    EXPECT_EQ(entries[1].data, std::string(pad * 3 + 1, '\x89'));
  }
}

TEST(Usdz, LayerNameOption) {
  UsdOptions o;
  o.layer_name = "Fd-3m.usda";
  EXPECT_EQ(read_zip(to_usdz(usd_test::synthetic_scene(), o))[0].name, "Fd-3m.usda");
  o.layer_name = "x.usdc";
  EXPECT_THROW(to_usdz(usd_test::synthetic_scene(), o), std::invalid_argument);
}

TEST(UsdWrite, ByExtensionAndAtomic) {
  TempDir d;
  const auto scene = usd_test::synthetic_scene();
  write_usd(scene, (d.path / "a.usda").string());
  write_usd(scene, (d.path / "b.USDZ").string());
  EXPECT_EQ(slurp(d.path / "a.usda"), to_usda(scene));
  const auto z = to_usdz(scene);
  EXPECT_EQ(slurp(d.path / "b.USDZ"), std::string(z.begin(), z.end()));
  EXPECT_EQ(d.count(), 2u);  // no temporaries left behind
}

TEST(UsdWrite, BadPathsLeaveNoFile) {
  TempDir d;
  const auto scene = usd_test::synthetic_scene();
  try {
    write_usd(scene, (d.path / "a.usdc").string());
    ADD_FAILURE() << "accepted .usdc";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(".usdc"), std::string::npos) << e.what();
  }
  EXPECT_THROW(write_usd(scene, (d.path / "noext").string()), std::invalid_argument);
  EXPECT_THROW(write_usd(scene, (d.path / "missing" / "a.usda").string()), std::runtime_error);
  EXPECT_THROW(write_usd(scene, d.path.string() + "/"), std::invalid_argument);  // a directory, no extension
  EXPECT_EQ(d.count(), 0u);
}

TEST(UsdWrite, FailedExportLeavesExistingFileUntouched) {
  TempDir d;
  const fs::path out = d.path / "keep.usdz";
  { std::ofstream(out) << "old contents"; }
  auto bad = usd_test::synthetic_scene();
  bad.nodes[0].children.push_back(99);
  EXPECT_THROW(write_usd(bad, out.string()), std::invalid_argument);
  EXPECT_EQ(slurp(out), "old contents");
  EXPECT_EQ(d.count(), 1u);
}
