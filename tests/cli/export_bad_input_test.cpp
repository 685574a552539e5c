// `sgv export` refuses bad input before any work: one-line reason on stderr, non-zero exit, no file left
// behind, an existing file untouched.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <tuple>

#include "cli_support.hpp"

namespace {

namespace fs = std::filesystem;

using sgv::cli_test::SgvRun;

SgvRun run(const std::string& args) {
  return sgv::cli_test::run_sgv("export " + args);
}

fs::path fresh_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("sgv_export_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void expect_one_line_refusal(const SgvRun& r, const std::string& needle) {
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "not one line: " << r.err;
}

TEST(ExportBadInput, UnknownExtensionLeavesNoFile) {
  fs::path d = fresh_dir("ext");
  auto r = run("227 -o " + (d / "out.xyz").string());
  expect_one_line_refusal(r, "'.xyz'");
  EXPECT_TRUE(fs::is_empty(d));
  fs::remove_all(d);
}

TEST(ExportBadInput, ExistingFileWithUnknownExtensionUntouched) {
  fs::path d = fresh_dir("keep");
  fs::path f = d / "keep.obj";
  std::ofstream(f) << "precious";
  auto r = run("227 -o " + f.string());
  expect_one_line_refusal(r, "extension");
  std::ifstream in(f);
  std::string content((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(content, "precious");
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1);
  fs::remove_all(d);
}

}  // namespace

namespace {

TEST(ExportBadInput, CellsZeroNegativeTooLargeAndUnknownLayer) {
  fs::path d = fresh_dir("cells");
  std::string out = (d / "out.glb").string();
  expect_one_line_refusal(run("227 -o " + out + " --cells 0"), "--cells");
  expect_one_line_refusal(run("227 -o " + out + " --cells -2"), "--cells");
  expect_one_line_refusal(run("227 -o " + out + " --cells 1,x,1"), "--cells");
  auto big = run("227 -o " + out + " --cells 1000");
  expect_one_line_refusal(big, "at most");
  auto huge = run("227 -o " + out + " --cells 80,80,80");
  expect_one_line_refusal(huge, "limit");
  expect_one_line_refusal(run("227 -o " + out + " --layers cell,mirrorz"), "mirrorz");
  expect_one_line_refusal(run("227 -o " + out + " --animate everything"), "--animate");
  EXPECT_TRUE(fs::is_empty(d));
  fs::remove_all(d);
}

TEST(ExportBadInput, MissingOrUnwritableDirectory) {
  fs::path d = fresh_dir("dir");
  expect_one_line_refusal(run("227 -o " + (d / "no" / "such" / "out.glb").string()), "does not exist");
  // A parent that is a file, not a directory (permission bits cannot be tested here: the tests may run as
  // root).
  fs::path file = d / "plain";
  std::ofstream(file) << "x";
  expect_one_line_refusal(run("227 -o " + (file / "out.glb").string()), "does not exist");
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1);
  fs::remove_all(d);
}

TEST(ExportBadInput, ExistingGlbUntouchedOnBadGroup) {
  fs::path d = fresh_dir("keepglb");
  fs::path f = d / "scene.glb";
  std::ofstream(f) << "precious";
  expect_one_line_refusal(run("NoSuchGroup -o " + f.string()), "NoSuchGroup");
  expect_one_line_refusal(run("227 -o " + f.string() + " --cells 0"), "--cells");
  std::ifstream in(f);
  std::string content((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(content, "precious");
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1);
  fs::remove_all(d);
}

// The good path writes a GLB whose JSON chunk carries the contract (magic "glTF", 192 animations for Fd-3m).
TEST(Export, GroupPointGroupPlaneGroupWriteFiles) {
  fs::path d = fresh_dir("good");
  for (const std::string& args :
       {std::string("227"), std::string("--point-group m-3m"), std::string("--plane-group 11"),
        std::string("--hall 1 --cells 2,1,1 --layers cell,motif")}) {
    fs::path f = d / "out.glb";
    auto r = run(args + " -o " + f.string());
    EXPECT_EQ(r.status, 0) << args << ": " << r.err;
    std::ifstream in(f, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    ASSERT_GT(bytes.size(), 20u) << args;
    EXPECT_EQ(bytes.substr(0, 4), "glTF");
    EXPECT_NE(bytes.find("\"moving_nodes\""), std::string::npos);
    EXPECT_NE(bytes.find("\"basis\""), std::string::npos);
    fs::remove(f);
  }
  fs::remove_all(d);
}

// scenes[0].extras.sgv says what kind of group the file shows, and `number` counts within that kind
// (ITA: point-group classes 1..32 in Table 3.2.1.2 order, -42m/-4m2 = 14, m-3m = 32; plane groups 1..17).
TEST(Export, KindAndNumberInTheMetadata) {
  fs::path d = fresh_dir("kind");
  for (auto [args, kind, number] :
       {std::tuple{"227", "space group", 227}, std::tuple{"--point-group m-3m", "point group", 32},
        std::tuple{"--point-group -4m2", "point group", 14},
        std::tuple{"--point-group 312", "point group", 18},
        std::tuple{"--plane-group 11", "plane group", 11}}) {
    fs::path f = d / "out.gltf";
    auto r = run(std::string(args) + " --layers cell -o " + f.string());
    ASSERT_EQ(r.status, 0) << args << ": " << r.err;
    std::ifstream in(f);
    nlohmann::json g = nlohmann::json::parse(in);
    const auto& sgv = g["scenes"][0]["extras"]["sgv"];
    EXPECT_EQ(sgv["kind"], kind) << args;
    EXPECT_EQ(sgv["number"], number) << args;
    fs::remove_all(d);
    fs::create_directories(d);
  }
  fs::remove_all(d);
}

}  // namespace
