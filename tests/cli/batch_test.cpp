// `sgv batch` (docs/batch.md): the manifest's fields against the CIFs' own group numbers, a refused file
// among good ones, --resume, --shard (the shards' union is every input, once), a worker that dies (aborted
// through SGV_BATCH_CRASH_ON, the worker's test hook), Ctrl-C on the real binary (the manifest holds whole
// lines and nothing is written without its line) and the input forms (directories, lists). Most runs are in
// process (sgv::cli::run forks the workers from the test); the signal test runs SGV_BINARY.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "cli_support.hpp"
#include "sgv/structure/structure.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using sgv::cli_test::run_sgv_argv;
using sgv::cli_test::Scratch;
using sgv::cli_test::SgvRun;
using sgv::cli_test::slurp;
using sgv::cli_test::spit;

const fs::path kCifs = fs::path(SGV_TEST_DATA) / "cifs";

std::vector<fs::path> cod_cifs() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(kCifs))
    if (e.path().extension() == ".cif") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// `copies` copies of every COD CIF under dir/copyK/, so that file names repeat across folders.
std::vector<std::string> copy_cifs(const fs::path& dir, int copies) {
  std::vector<std::string> paths;
  for (int k = 0; k < copies; ++k) {
    fs::create_directories(dir / ("copy" + std::to_string(k)));
    for (const auto& f : cod_cifs()) {
      fs::path to = dir / ("copy" + std::to_string(k)) / f.filename();
      fs::copy_file(f, to);
      paths.push_back(to.lexically_normal().string());
    }
  }
  std::sort(paths.begin(), paths.end());
  return paths;
}

std::vector<json> manifest(const fs::path& p) {
  std::vector<json> lines;
  const std::string text = slurp(p);
  EXPECT_TRUE(text.empty() || text.back() == '\n') << "the last line is incomplete";
  size_t pos = 0;
  while (pos < text.size()) {
    size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) nl = text.size();
    lines.push_back(json::parse(text.substr(pos, nl - pos)));  // throws on a partial line
    pos = nl + 1;
  }
  return lines;
}

std::map<std::string, json> by_path(const std::vector<json>& lines) {
  std::map<std::string, json> m;
  for (const auto& l : lines) {
    EXPECT_FALSE(m.count(l["path"])) << "two lines for " << l["path"];
    m[l["path"]] = l;
  }
  return m;
}

// The space-group number a CIF states itself (_space_group_IT_number or _symmetry_Int_Tables_number), 0 if
// none: independent of sgv's reading.
int stated_number(const fs::path& cif) {
  std::smatch m;
  const std::string text = slurp(cif);
  static const std::regex tag(R"((_space_group_IT_number|_symmetry_Int_Tables_number)\s+(\d+))");
  return std::regex_search(text, m, tag) ? std::stoi(m[2]) : 0;
}

// Files in dir (not recursive) whose name contains `part`.
int count_files(const fs::path& dir, const std::string& part) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(part) != std::string::npos) ++n;
  return n;
}

// A count of the summary table on stdout ("  skipped   12"), -1 if the row is missing.
int summary_count(const std::string& out, const std::string& row) {
  std::smatch m;
  return std::regex_search(out, m, std::regex("\\n  " + row + " +(\\d+)")) ? std::stoi(m[1]) : -1;
}

TEST(Batch, ManifestFieldsAndOutputs) {
  Scratch s("sgv-batch");
  const auto inputs = copy_cifs(s.dir / "in", 1);
  const fs::path out = s.dir / "out";
  SgvRun r =
      run_sgv_argv({"batch", (s.dir / "in").string(), "-o", out.string(), "--format", "glb,json", "-j2"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(summary_count(r.out, "ok") + summary_count(r.out, "warning"), int(inputs.size())) << r.out;
  const auto lines = manifest(out / "manifest.jsonl");
  ASSERT_EQ(lines.size(), inputs.size());
  auto m = by_path(lines);
  for (const auto& p : inputs) {
    SCOPED_TRACE(p);
    ASSERT_TRUE(m.count(p));
    const json& l = m[p];
    for (const char* key :
         {"path", "block", "status", "group", "hm", "atoms", "warnings", "error", "seconds", "outputs"})
      EXPECT_TRUE(l.contains(key)) << key;
    EXPECT_TRUE(l["status"] == "ok" || l["status"] == "warning");
    EXPECT_EQ(l["status"] == "warning", !l["warnings"].empty());
    EXPECT_TRUE(l["error"].is_null());
    if (int n = stated_number(p)) {
      EXPECT_EQ(l["group"], n);
    }
    EXPECT_TRUE(l["hm"].is_string() && !l["hm"].get<std::string>().empty());
    EXPECT_EQ(l["atoms"], sgv::load_structure(p).atoms.size());
    EXPECT_GE(l["seconds"].get<double>(), 0.0);
    ASSERT_EQ(l["outputs"].size(), 2u);
    const std::string stem = fs::path(p).stem().string() + "." + l["block"].get<std::string>();
    EXPECT_EQ(l["outputs"][0], stem + ".glb");
    EXPECT_EQ(l["outputs"][1], stem + ".json");
    EXPECT_EQ(slurp(out / l["outputs"][0].get<std::string>()).substr(0, 4), "glTF");
    json j = json::parse(slurp(out / l["outputs"][1].get<std::string>()));
    EXPECT_TRUE(j.is_object());
  }
}

TEST(Batch, ARefusedFileAmongGoodOnesLeavesNoOutput) {
  Scratch s("sgv-batch");
  copy_cifs(s.dir / "in", 1);
  spit(s.dir / "in" / "broken.cif", "data_broken\n_cell_length_a 5.0\nloop_\n_atom_site_label\n");
  spit(s.dir / "in" / "empty.cif", "");
  const fs::path out = s.dir / "out";
  SgvRun r = run_sgv_argv({"batch", (s.dir / "in").string(), "-o", out.string(), "--format", "glb,html"});
  EXPECT_EQ(r.status, 3) << r.err;  // some refused (docs/batch.md)
  auto m = by_path(manifest(out / "manifest.jsonl"));
  ASSERT_EQ(m.size(), cod_cifs().size() + 2);
  int ok = 0;
  for (const auto& [path, l] : m) {
    if (fs::path(path).filename() == "broken.cif" || fs::path(path).filename() == "empty.cif") {
      EXPECT_EQ(l["status"], "refused") << path;
      ASSERT_TRUE(l["error"].is_string());
      const std::string e = l["error"];
      EXPECT_FALSE(e.empty());
      EXPECT_EQ(e.find('\n'), std::string::npos);
      EXPECT_TRUE(l["outputs"].empty());
      EXPECT_NE(r.err.find("refused " + path), std::string::npos) << r.err;
    } else {
      ok += l["status"] == "ok" || l["status"] == "warning";
    }
  }
  EXPECT_EQ(ok, int(cod_cifs().size()));
  EXPECT_EQ(count_files(out, "broken"), 0);
  EXPECT_EQ(count_files(out, "empty"), 0);
  EXPECT_EQ(count_files(out, "sgv-tmp"), 0);
  EXPECT_EQ(count_files(out, ".glb"), int(cod_cifs().size()));
}

TEST(Batch, ResumeSkipsWhatIsDoneAndRedoesTheRest) {
  Scratch s("sgv-batch");
  const auto inputs = copy_cifs(s.dir / "in", 2);
  spit(s.dir / "in" / "broken.cif", "data_broken\n");
  const fs::path out = s.dir / "out";
  const std::vector<std::string> args{"batch", (s.dir / "in").string(), "-o", out.string(), "--resume"};
  SgvRun first = run_sgv_argv(args);
  EXPECT_EQ(first.status, 3);
  auto m1 = by_path(manifest(out / "manifest.jsonl"));
  ASSERT_EQ(m1.size(), inputs.size() + 1);

  // One output lost: only that input and the refused one are converted again.
  const json& victim = m1[inputs[3]];
  fs::remove(out / victim["outputs"][0].get<std::string>());
  SgvRun second = run_sgv_argv(args);
  EXPECT_EQ(second.status, 3);
  EXPECT_EQ(summary_count(second.out, "skipped"), int(inputs.size()) - 1) << second.out;
  EXPECT_EQ(summary_count(second.out, "ok") + summary_count(second.out, "warning"), 1) << second.out;
  auto m2 = by_path(manifest(out / "manifest.jsonl"));  // still one line per input
  ASSERT_EQ(m2.size(), inputs.size() + 1);
  EXPECT_TRUE(fs::exists(out / victim["outputs"][0].get<std::string>()));
  for (const auto& p : inputs)
    if (p != inputs[3]) {
      EXPECT_EQ(m2[p], m1[p]) << p;  // the lines of skipped inputs are kept as they were
    }

  // Another format asked for: every input is converted again.
  auto more = args;
  more.insert(more.end(), {"--format", "glb,json"});
  SgvRun third = run_sgv_argv(more);
  EXPECT_EQ(summary_count(third.out, "skipped"), 0) << third.out;
  EXPECT_EQ(by_path(manifest(out / "manifest.jsonl")).size(), inputs.size() + 1);
}

TEST(Batch, ShardsAreDisjointAndTogetherEveryInput) {
  Scratch s("sgv-batch");
  const auto inputs = copy_cifs(s.dir / "in", 3);  // 27, sorted by path string
  const fs::path out = s.dir / "out";
  std::set<std::string> seen;
  const int n = 4;
  for (int i = 1; i <= n; ++i) {
    SgvRun r = run_sgv_argv({"batch", (s.dir / "in").string(), "-o", out.string(), "--format", "json",
                             "--shard", std::to_string(i) + "/" + std::to_string(n)});
    ASSERT_EQ(r.status, 0) << r.err;
    const fs::path mf = out / ("manifest-" + std::to_string(i) + "-of-" + std::to_string(n) + ".jsonl");
    for (const auto& l : manifest(mf)) {
      const std::string p = l["path"];
      EXPECT_TRUE(seen.insert(p).second) << p << " in two shards";
      // the documented rule: index in the sorted list modulo N
      const size_t index = size_t(std::find(inputs.begin(), inputs.end(), p) - inputs.begin());
      ASSERT_LT(index, inputs.size()) << p;
      EXPECT_EQ(int(index % n), i - 1) << p;
    }
  }
  EXPECT_EQ(seen, std::set<std::string>(inputs.begin(), inputs.end()));
  // same file names in different folders: distinct outputs
  EXPECT_EQ(count_files(out, ".json") - n, int(inputs.size()));
  EXPECT_FALSE(fs::exists(out / "manifest.jsonl"));
}

TEST(Batch, AWorkerThatDiesIsReportedAndTheBatchGoesOn) {
  Scratch s("sgv-batch");
  const auto inputs = copy_cifs(s.dir / "in", 2);
  fs::copy_file(kCifs / "barite_COD1000037.cif", s.dir / "in" / "dies-here.cif");
  const fs::path out = s.dir / "out";
  ::setenv("SGV_BATCH_CRASH_ON", "dies-here.cif", 1);
  SgvRun r = run_sgv_argv({"batch", (s.dir / "in").string(), "-o", out.string(), "-j2", "--format", "glb"});
  ::unsetenv("SGV_BATCH_CRASH_ON");
  EXPECT_EQ(r.status, 3) << r.err;
  auto m = by_path(manifest(out / "manifest.jsonl"));
  ASSERT_EQ(m.size(), inputs.size() + 1);
  const json& dead = m[(s.dir / "in" / "dies-here.cif").lexically_normal().string()];
  EXPECT_EQ(dead["status"], "crashed");
  EXPECT_NE(dead["error"].get<std::string>().find("SIGABRT"), std::string::npos) << dead["error"];
  EXPECT_TRUE(dead["outputs"].empty());
  for (const auto& p : inputs) EXPECT_TRUE(m[p]["status"] == "ok" || m[p]["status"] == "warning") << p;
  EXPECT_EQ(count_files(out, "dies-here"), 0);
  EXPECT_EQ(count_files(out, ".glb"), int(inputs.size()));
}

TEST(Batch, InputFormsAndBadArguments) {
  Scratch s("sgv-batch");
  fs::create_directories(s.dir / "a" / "deep");
  fs::copy_file(kCifs / "barite_COD1000037.cif", s.dir / "a" / "deep" / "BARITE.CIF");
  fs::copy_file(kCifs / "corundum_COD9000779.cif", s.dir / "a" / "corundum.cif");
  spit(s.dir / "a" / "notes.txt", "not a cif\n");
  fs::copy_file(kCifs / "diamond_COD9008564.cif", s.dir / "diamond.cif");
  spit(s.dir / "list.txt", "# a list\n" + (s.dir / "diamond.cif").string() + "\n\n" +
                               (s.dir / "a" / "corundum.cif").string() + "\n" +
                               (s.dir / "missing.cif").string() + "\n");
  const fs::path out = s.dir / "out";
  SgvRun r = run_sgv_argv({"batch", (s.dir / "a").string(), "@" + (s.dir / "list.txt").string(), "-o",
                           out.string(), "--format", "json"});
  EXPECT_EQ(r.status, 3) << r.err;  // missing.cif is refused in the manifest
  auto m = by_path(manifest(out / "manifest.jsonl"));
  EXPECT_EQ(m.size(), 4u);  // corundum once although named twice; notes.txt is no CIF
  EXPECT_EQ(m[(s.dir / "missing.cif").string()]["status"], "refused");
  EXPECT_EQ(m[(s.dir / "a" / "deep" / "BARITE.CIF").string()]["status"], "ok");

  for (const std::vector<std::string>& bad : {std::vector<std::string>{"--shard", "0/3"},
                                              {"--shard", "4/3"},
                                              {"--shard", "1-3"},
                                              {"--format", "obj"},
                                              {"-j", "-1"},
                                              {"--cells", "0"}}) {
    std::vector<std::string> args{"batch", (s.dir / "a").string(), "-o", (s.dir / "bad").string()};
    args.insert(args.end(), bad.begin(), bad.end());
    SgvRun b = run_sgv_argv(args);
    EXPECT_EQ(b.status, 1) << bad[0] << " " << bad[1];
    EXPECT_EQ(std::count(b.err.begin(), b.err.end(), '\n'), 1) << b.err;
    EXPECT_FALSE(fs::exists(s.dir / "bad")) << bad[0] << " " << bad[1];
  }
  EXPECT_EQ(run_sgv_argv({"batch", (s.dir / "nothing").string(), "-o", out.string()}).status, 1);
  fs::create_directories(s.dir / "no-cifs");
  EXPECT_EQ(run_sgv_argv({"batch", (s.dir / "no-cifs").string(), "-o", out.string()}).status, 1);
}

// The real binary, stopped with SIGINT while it runs: exit status 130, a manifest of whole lines, one per
// input at most, every output listed by an ok line and no other file in OUTDIR; --resume then does the rest.
TEST(Batch, CtrlCLeavesAConsistentManifest) {
  Scratch s("sgv-batch");
  const auto inputs = copy_cifs(s.dir / "in", 8);  // 72 inputs
  const fs::path out = s.dir / "out";
  const std::string log = (s.dir / "log").string();
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::freopen(log.c_str(), "w", stdout);
    ::freopen(log.c_str(), "a", stderr);
    const std::string in = (s.dir / "in").string(), o = out.string();
    ::execl(SGV_BINARY, "sgv", "batch", in.c_str(), "-o", o.c_str(), "-j2", "--format", "glb,html",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Wait until a few lines are written, then Ctrl-C.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  size_t lines = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    const std::string text = slurp(out / "manifest.jsonl");
    lines = size_t(std::count(text.begin(), text.end(), '\n'));
    if (lines >= 3) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_GE(lines, 3u);
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  int st = 0;
  ASSERT_EQ(::waitpid(pid, &st, 0), pid);
  ASSERT_TRUE(WIFEXITED(st)) << slurp(log);
  ASSERT_EQ(WEXITSTATUS(st), 130) << slurp(log);
  EXPECT_NE(slurp(log).find("interrupted"), std::string::npos);

  auto m = by_path(manifest(out / "manifest.jsonl"));
  ASSERT_LT(m.size(), inputs.size()) << "the batch ended before the signal: no interruption tested";
  std::set<std::string> listed{"manifest.jsonl"};
  for (const auto& [path, l] : m) {
    EXPECT_TRUE(l["status"] == "ok" || l["status"] == "warning") << path;
    for (const auto& name : l["outputs"]) listed.insert(name.get<std::string>());
  }
  std::set<std::string> present;
  for (const auto& e : fs::directory_iterator(out)) present.insert(e.path().filename().string());
  EXPECT_EQ(present, listed);  // nothing without its line, no temporary

  SgvRun rest = sgv::cli_test::run_sgv_process(
      "batch " + sgv::cli_test::shell_quote((s.dir / "in").string()) + " -o " +
      sgv::cli_test::shell_quote(out.string()) + " -j2 --format glb,html --resume");
  EXPECT_EQ(rest.status, 0) << rest.err;
  EXPECT_EQ(by_path(manifest(out / "manifest.jsonl")).size(), inputs.size());
}

}  // namespace
