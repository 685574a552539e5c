// `sgv export` refuses bad input before any work: one-line reason on stderr, non-zero exit, no file left behind,
// an existing file untouched.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;

struct Result {
  int status = 0;
  std::string err;
};

Result run(const std::string& args) {
  fs::path errfile = fs::temp_directory_path() / ("sgv_export_err_" + std::to_string(::getpid()));
  std::string cmd = std::string(SGV_BINARY) + " export " + args + " 2>" + errfile.string() + " >/dev/null";
  Result r;
  r.status = std::system(cmd.c_str());
  std::ifstream in(errfile);
  r.err.assign(std::istreambuf_iterator<char>(in), {});
  fs::remove(errfile);
  return r;
}

fs::path fresh_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("sgv_export_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void expect_one_line_refusal(const Result& r, const std::string& needle) {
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
