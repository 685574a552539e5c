// `sgv export GROUP -o OUT.usda|.usdz` (in process, tests/cli/cli_support.hpp): for a spread of groups from
// every crystal system, each operation's pose at the end of its range is the operation (usd_group_check.hpp,
// read with the tests' own USDA reader), the .usdz holds the same layer; bad input leaves no file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "cli_support.hpp"
#include "usd_group_check.hpp"

namespace fs = std::filesystem;

namespace {

using sgv::cli_test::run_sgv;
using sgv::cli_test::slurp;

class UsdExport : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/sgv-usdcli-XXXXXX";
    ASSERT_NE(mkdtemp(tmpl), nullptr);
    dir = tmpl;
  }
  void TearDown() override { fs::remove_all(dir); }
  // Exit status; stderr in `err`.
  int run(const std::string& args) {
    const auto r = run_sgv("export " + args);
    err = r.err;
    return r.status;
  }
  size_t files() const {
    return static_cast<size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
  }
  std::string dir, err;
};

// The stored bytes of the first file of a zip (the tests' zip reader in usd_usdz_test.cpp checks the layout).
std::string first_zip_entry(const std::string& z) {
  auto u16 = [&](size_t o) {
    return static_cast<size_t>(static_cast<unsigned char>(z.at(o)) | static_cast<unsigned char>(z.at(o + 1))
                                                                         << 8);
  };
  auto u32 = [&](size_t o) { return u16(o) | u16(o + 2) << 16; };
  if (u32(0) != 0x04034b50 || u16(8) != 0) throw std::runtime_error("not a stored zip entry");
  const size_t data = 30 + u16(26) + u16(28);
  if (data % 64 != 0) throw std::runtime_error("data not 64-byte aligned");
  return z.substr(data, u32(22));
}

}  // namespace

TEST_F(UsdExport, EachOperationEndsOnTheOperation) {
  // Triclinic, monoclinic, orthorhombic, tetragonal, trigonal (hexagonal and rhombohedral axes), hexagonal,
  // cubic.
  for (const char* group :
       {"2", "14", "15", "62", "88", "142", "148", "166:R", "167", "176", "194", "206", "227", "230"}) {
    const std::string out = dir + "/g.usda";
    ASSERT_EQ(run(std::string(group) + " -o " + out), 0) << group << ": " << err;
    const auto layer = usd_test::parse_usda(slurp(out));
    const auto r = usd_test::check_group_layer(layer, 1e-6);
    EXPECT_GT(r.operations, 0u) << group;
    EXPECT_GE(r.poses, r.operations) << group;
    EXPECT_TRUE(r.failures.empty()) << group << ": " << r.failures.size()
                                    << " failures, first: " << r.failures.front();
    // Every mesh the stage shows has its geometry once the references are composed; most share a prototype.
    const auto m = usd_test::check_meshes(layer);
    EXPECT_GT(m.referencing, m.meshes / 2) << group;
    EXPECT_TRUE(m.empty.empty()) << group << ": " << m.empty.size()
                                 << " meshes without geometry, first: " << m.empty.front();
  }
}

TEST_F(UsdExport, TheCheckCatchesAWrongOperation) {
  const std::string out = dir + "/g.usda";
  ASSERT_EQ(run("14 -o " + out), 0) << err;
  auto layer = usd_test::parse_usda(slurp(out));
  ASSERT_TRUE(usd_test::check_group_layer(layer, 1e-6).failures.empty());
  auto& list = layer.meta.find("customLayerData")->find("operations")->entries;
  ASSERT_GE(list.size(), 2u);
  std::swap(list[0].second.find("xyz")->text, list[1].second.find("xyz")->text);
  EXPECT_FALSE(usd_test::check_group_layer(layer, 1e-6).failures.empty());
  // The geometry check fails on the layer as written, where the referencing meshes hold no copy.
  EXPECT_FALSE(usd_test::check_meshes(usd_test::parse_usda_layer(slurp(out))).empty.empty());
}

TEST_F(UsdExport, UsdzPackagesTheSameLayer) {
  ASSERT_EQ(run("227 -o " + dir + "/a.usda"), 0) << err;
  ASSERT_EQ(run("227 -o " + dir + "/a.usdz"), 0) << err;
  const std::string z = slurp(dir + "/a.usdz");
  EXPECT_EQ(first_zip_entry(z), slurp(dir + "/a.usda"));
  const auto layer = usd_test::parse_usda(first_zip_entry(z));
  EXPECT_EQ(layer.meta.at("customLayerData").at("group").at("number").text, "227");
  EXPECT_EQ(layer.meta.at("customLayerData").at("operations").entries.size(), 192u);
  EXPECT_EQ(layer.meta.at("upAxis").text, "Y");
}

TEST_F(UsdExport, BadInputLeavesNoFile) {
  EXPECT_NE(run("227 -o " + dir + "/missing/a.usdz"), 0);
  EXPECT_FALSE(err.empty());
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(run("227 -o " + dir + "/missing/a.usda"), 0);
  EXPECT_EQ(files(), 0u);  // (stdout and stderr are captured elsewhere)
  // An existing file stays untouched when the export fails.
  const std::string keep = dir + "/keep.usdz";
  std::ofstream(keep) << "old";
  EXPECT_NE(run("999 -o " + keep), 0);
  EXPECT_NE(err.find("999"), std::string::npos) << err;
  EXPECT_EQ(slurp(keep), "old");
  EXPECT_EQ(files(), 1u);  // only keep.usdz
}
