// Output is deterministic (same input, same bytes, for every format the CLI writes) and atomic (an export
// killed part-way leaves either no file or a complete valid one at the destination, never a partial one).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "cli_support.hpp"

namespace {

namespace fs = std::filesystem;

using sgv::cli_test::Scratch;
using sgv::cli_test::slurp;

// Starts build/sgv with `args` (stdout/stderr to /dev/null); returns the child's pid.
pid_t spawn(const std::vector<std::string>& args) {
  pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<char*> argv;
    std::string bin = SGV_BINARY;
    argv.push_back(bin.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::freopen("/dev/null", "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    ::execv(bin.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

int run(const std::vector<std::string>& args) {
  pid_t pid = spawn(args);
  int st = 0;
  ::waitpid(pid, &st, 0);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

std::uint32_t u32(const std::string& s, size_t at) {
  std::uint32_t v;
  std::memcpy(&v, s.data() + at, 4);
  return v;  // GLB is little-endian, as is every machine this runs on
}

// A complete GLB (glTF 2.0 binary, section 4.4): magic, version 2, the header's length equal to the file's, a
// JSON chunk that parses, chunks that add up exactly.
::testing::AssertionResult is_complete_glb(const std::string& b) {
  if (b.size() < 20) return ::testing::AssertionFailure() << "only " << b.size() << " bytes";
  if (b.compare(0, 4, "glTF") != 0) return ::testing::AssertionFailure() << "no glTF magic";
  if (u32(b, 4) != 2) return ::testing::AssertionFailure() << "version " << u32(b, 4);
  if (u32(b, 8) != b.size())
    return ::testing::AssertionFailure() << "header length " << u32(b, 8) << " != " << b.size();
  size_t at = 12;
  int chunks = 0;
  while (at < b.size()) {
    if (at + 8 > b.size()) return ::testing::AssertionFailure() << "cut chunk header at " << at;
    std::uint32_t len = u32(b, at), type = u32(b, at + 4);
    if (at + 8 + len > b.size()) return ::testing::AssertionFailure() << "chunk past the end at " << at;
    if (chunks == 0) {
      if (type != 0x4E4F534Au) return ::testing::AssertionFailure() << "first chunk is not JSON";
      if (!nlohmann::json::accept(b.substr(at + 8, len)))
        return ::testing::AssertionFailure() << "JSON does not parse";
    }
    at += 8 + len;
    ++chunks;
  }
  return ::testing::AssertionSuccess();
}

// Every format the CLI writes, exported twice from the same input: the same bytes, in every file written.
TEST(ExportDeterminism, SameInputSameBytes) {
  Scratch s("sgv-atomic");
  struct Format {
    std::string ext;
    std::vector<std::string> files;  // what an export to out<ext> writes
  };
  const std::vector<Format> formats = {{".glb", {"out.glb"}},
                                       {".gltf", {"out.gltf", "out.bin"}},
                                       {".usda", {"out.usda"}},
                                       {".usdz", {"out.usdz"}},
                                       {".html", {"out.html"}}};
  const std::vector<std::vector<std::string>> inputs = {
      {"Fd-3m"},
      {"--plane-group", "17"},
      {"--cif", std::string(SGV_TEST_DATA) + "/cifs/corundum_COD9000779.cif", "--animate", "structure"},
  };
  for (const auto& f : formats)
    for (const auto& in : inputs) {
      std::vector<std::string> bytes[2];
      for (int k = 0; k < 2; ++k) {
        fs::path d = s.dir / (std::to_string(k));
        fs::remove_all(d);
        fs::create_directories(d);
        std::vector<std::string> args{"export"};
        args.insert(args.end(), in.begin(), in.end());
        args.insert(args.end(), {"-o", (d / ("out" + f.ext)).string(), "--profile", "web"});
        ASSERT_EQ(run(args), 0) << in[0] << " " << f.ext;
        for (const auto& name : f.files) {
          ASSERT_TRUE(fs::exists(d / name)) << name;
          bytes[k].push_back(slurp(d / name));
        }
        args.erase(args.end() - 2, args.end());  // the default profile too
        args.back() = (d / ("default" + f.ext)).string();
        ASSERT_EQ(run(args), 0) << in[0] << " " << f.ext;
        bytes[k].push_back(slurp(d / ("default" + f.ext)));
      }
      ASSERT_EQ(bytes[0].size(), bytes[1].size());
      for (size_t i = 0; i < bytes[0].size(); ++i) {
        EXPECT_FALSE(bytes[0][i].empty());
        EXPECT_TRUE(bytes[0][i] == bytes[1][i]) << in[0] << " " << f.ext << ": file " << i << " differs";
      }
    }
}

// SIGKILL an export of a large supercell after a range of delays: the destination is either absent or a
// complete GLB, and nothing but a stale ".out.glb.sgv-tmp-*" may be left in the directory.
TEST(ExportAtomic, KilledExportLeavesNoFileOrACompleteOne) {
  Scratch s("sgv-atomic");
  const std::vector<std::string> args_base{"export", "Fd-3m", "--cells", "2"};  // ~5 MB, about a second
  int absent = 0, complete = 0;
  for (int delay_ms : {0, 5, 20, 50, 100, 200, 400, 800, 1600, 3200}) {
    fs::path d = s.dir / ("kill" + std::to_string(delay_ms));
    fs::create_directories(d);
    fs::path out = d / "out.glb";
    std::vector<std::string> args = args_base;
    args.insert(args.end(), {"-o", out.string()});
    pid_t pid = spawn(args);
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    ::kill(pid, SIGKILL);
    int st = 0;
    ::waitpid(pid, &st, 0);
    if (fs::exists(out)) {
      EXPECT_TRUE(is_complete_glb(slurp(out))) << "after " << delay_ms << " ms";
      ++complete;
    } else {
      ++absent;
    }
    for (const auto& e : fs::directory_iterator(d)) {
      std::string name = e.path().filename().string();
      if (name == "out.glb") continue;
      EXPECT_EQ(name.rfind(".out.glb.sgv-tmp-", 0), 0u) << "left behind: " << name;
    }
  }
  EXPECT_GT(absent, 0) << "no run was killed before the rename: the supercell is too small to test anything";
  // The same export, not killed, is complete: the kills above interrupted real work.
  fs::path out = s.dir / "whole.glb";
  std::vector<std::string> args = args_base;
  args.insert(args.end(), {"-o", out.string()});
  ASSERT_EQ(run(args), 0);
  EXPECT_TRUE(is_complete_glb(slurp(out)));
  EXPECT_GE(complete + absent, 10);
}

}  // namespace
