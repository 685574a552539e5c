// `sgv batch INPUT... -o OUTDIR`: many CIFs to scene files in one run (docs/batch.md). The inputs are listed
// and sorted first; forked worker processes convert them one at a time in process, through the export path
// `sgv export` uses (export_path.hpp); this process hands out the inputs, writes OUTDIR/manifest.jsonl (one
// complete line per input, written by this process only), reports a worker that dies on the input it was on,
// starts another one, and draws the progress.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "commands.hpp"
#include "common/output_file.hpp"
#include "export_path.hpp"
#include "sgv/structure/structure_json.hpp"

namespace sgv::cli {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;  // the manifest's fields in the documented order
using Clock = std::chrono::steady_clock;

struct Opts {
  std::vector<std::string> inputs;
  std::string outdir, formats = "glb", shard;
  int jobs = 1;
  double timeout = 0;
  bool resume = false;
  SceneArgs scene;
};

// --- the inputs -------------------------------------------------------------------------------------------

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool is_cif_name(const fs::path& p) {
  return lower(p.extension().string()) == ".cif";
}

void add_directory(const fs::path& dir, std::vector<std::string>& out) {
  std::error_code ec;
  fs::recursive_directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec), end;
  for (; !ec && it != end; it.increment(ec))
    if (is_cif_name(it->path()) && it->is_regular_file(ec))
      out.push_back(it->path().lexically_normal().string());
  if (ec) throw UserError("cannot list '" + dir.string() + "': " + ec.message());
}

// A list of paths, one a line; blank lines and lines starting with '#' are skipped. Entries are taken as
// given (relative to the working directory); a directory among them is searched like one on the command line,
// anything else is an input (a missing file is refused in the manifest, not here).
void add_list(const fs::path& list, std::vector<std::string>& out) {
  std::ifstream in(list);
  if (!in) throw UserError("cannot read the list '" + list.string() + "'");
  std::string line;
  while (std::getline(in, line)) {
    while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();
    size_t b = 0;
    while (b < line.size() && std::isspace(static_cast<unsigned char>(line[b]))) ++b;
    line.erase(0, b);
    if (line.empty() || line[0] == '#') continue;
    std::error_code ec;
    if (fs::is_directory(line, ec))
      add_directory(line, out);
    else
      out.push_back(fs::path(line).lexically_normal().string());
  }
}

// Every input once, sorted by the path string (byte order), so that every machine given the same arguments
// and files sees the same list.
std::vector<std::string> collect_inputs(const std::vector<std::string>& args) {
  std::vector<std::string> out;
  for (const auto& a : args) {
    std::error_code ec;
    if (a.size() > 1 && a[0] == '@') {
      add_list(a.substr(1), out);
    } else if (fs::is_directory(a, ec)) {
      add_directory(a, out);
    } else if (fs::is_regular_file(a, ec)) {
      if (is_cif_name(a) || is_poscar_name(a))  // a POSCAR is named (directories give CIFs only)
        out.push_back(fs::path(a).lexically_normal().string());
      else
        add_list(a, out);  // a text file of paths
    } else {
      throw UserError("input '" + a + "': no such file or directory");
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// "I/N" with 1 <= I <= N.
std::pair<int, int> parse_shard(const std::string& text) {
  int i = 0, n = 0;
  char slash = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &i, &slash, &n, &rest) != 3 || slash != '/' || n < 1 || i < 1 ||
      i > n)
    throw UserError("--shard '" + text + "': expected I/N with 1 <= I <= N (e.g. 3/8)");
  return {i, n};
}

// The output extensions, in the order given: glb, html, usda, usdz (scene files) and json (the structure as
// `sgv info --cif FILE --json` prints it).
std::vector<std::string> parse_formats(const std::string& text) {
  static const std::set<std::string> known{"glb", "html", "usda", "usdz", "json"};
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string f;
  while (std::getline(in, f, ',')) {
    f = lower(f);
    if (!known.count(f))
      throw UserError("--format '" + text + "': unknown format '" + f +
                      "' (known: glb, html, usda, usdz, json)");
    if (std::find(out.begin(), out.end(), "." + f) == out.end()) out.push_back("." + f);
  }
  if (out.empty()) throw UserError("--format '" + text + "': no format");
  return out;
}

// 64-bit FNV-1a (the same on every machine), for names that must tell apart inputs with the same file name.
std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

// The stem every output of an input starts with: its file name without the extension, followed by
// "-" and 8 hex digits of its path's hash when another input has the same file name.
std::vector<std::string> output_stems(const std::vector<std::string>& inputs) {
  std::map<std::string, int> count;
  for (const auto& p : inputs) ++count[fs::path(p).stem().string()];
  std::vector<std::string> out;
  for (const auto& p : inputs) {
    std::string stem = fs::path(p).stem().string();
    if (count[stem] > 1) {
      char hex[17];
      std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a(p)));
      stem += "-" + std::string(hex, 8);
    }
    out.push_back(stem);
  }
  return out;
}

// A block name as part of a file name: letters, digits and . _ + - kept, anything else '_'.
std::string file_name_part(const std::string& block) {
  std::string out = block.empty() ? "_" : block;
  for (char& c : out)
    if (!std::isalnum(static_cast<unsigned char>(c)) && std::string("._+-").find(c) == std::string::npos)
      c = '_';
  return out;
}

// --- one input, in a worker -------------------------------------------------------------------------------

// Writes all of `text` to `fd` (a pipe or the manifest); false on an error.
bool write_all(int fd, const std::string& text) {
  size_t done = 0;
  while (done < text.size()) {
    ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += size_t(n);
  }
  return true;
}

Json manifest_line(const std::string& path) {
  Json line;
  line["path"] = path;
  line["block"] = nullptr;
  line["status"] = nullptr;
  line["group"] = nullptr;
  line["hm"] = nullptr;
  line["atoms"] = nullptr;
  line["warnings"] = Json::array();
  line["error"] = nullptr;
  line["seconds"] = 0.0;
  line["outputs"] = Json::array();
  return line;
}

double seconds_since(Clock::time_point t0) {
  return std::round(std::chrono::duration<double>(Clock::now() - t0).count() * 1e4) / 1e4;
}

struct Work {
  const std::vector<std::string>& inputs;
  const std::vector<std::string>& stems;
  const std::vector<std::string>& extensions;
  fs::path outdir;
  scene::SceneOptions scene_options;
  SceneArgs scene;
};

// Converts input `i`: reads the first block with atoms, names the outputs (sent to the batch process through
// `announce` before any is written, so that it can remove them if this process dies), writes each atomically,
// and returns the manifest line. A refusal removes the outputs already written for this input.
Json convert(const Work& w, size_t i, int result_fd) {
  const Clock::time_point t0 = Clock::now();
  Json line = manifest_line(w.inputs[i]);
  std::vector<std::string> written;
  try {
    Structure st = load_input(w.inputs[i], "", false);
    line["block"] = st.block;
    line["group"] = st.number;
    if (st.hall_number >= 1 && st.hall_number <= int(all_settings().size()))
      line["hm"] = all_settings()[st.hall_number - 1].hm;
    line["atoms"] = st.atoms.size();
    line["warnings"] = st.warnings;
    std::vector<std::string> names;
    for (const auto& ext : w.extensions) names.push_back(w.stems[i] + "." + file_name_part(st.block) + ext);
    Json announce{{"kind", "outputs"}, {"index", i}, {"outputs", names}};
    write_all(result_fd, announce.dump() + "\n");
    std::string json_text;
    bool any_scene = false;
    for (const auto& ext : w.extensions)
      if (ext == ".json")
        json_text = structure_json(st).dump(2) + "\n";
      else
        any_scene = true;
    scene::Scene s;
    if (any_scene) s = structure_scene(std::move(st), w.scene_options, w.scene);
    for (size_t k = 0; k < names.size(); ++k) {
      const std::string path = (w.outdir / names[k]).string();
      if (w.extensions[k] == ".json")
        exporters::write_file_atomically(path, json_text);
      else
        writer_for(path)(s, path, w.scene);
      written.push_back(path);
    }
    line["status"] = line["warnings"].empty() ? "ok" : "warning";
    line["outputs"] = names;
  } catch (const std::bad_alloc&) {
    line["status"] = "crashed";
    line["error"] = "out of memory";
  } catch (const std::exception& e) {
    line["status"] = "refused";
    line["error"] = first_line(e.what());
  }
  if (line["status"] != "ok" && line["status"] != "warning")
    for (const auto& p : written) ::unlink(p.c_str());
  line["seconds"] = seconds_since(t0);
  return line;
}

// A worker: reads input indices, one a line, from `job_fd` until it is closed, and answers each with a line
// {"kind":"done","index":i,"line":{...}} on `result_fd`. SGV_BATCH_CRASH_ON=NAME makes it abort on the input
// whose file name is NAME (the tests' way to kill a worker; docs/batch.md).
[[noreturn]] void worker_main(const Work& w, int job_fd, int result_fd) {
  ::signal(SIGINT, SIG_IGN);  // the batch process decides when to stop (after the input being converted)
  ::signal(SIGTERM, SIG_IGN);
  ::signal(SIGPIPE, SIG_DFL);
  exporters::set_fsync_each_file(false);  // the batch process syncs the file system once, at the end
  const char* crash_on = std::getenv("SGV_BATCH_CRASH_ON");
  std::string buf;
  char chunk[256];
  while (true) {
    size_t nl;
    while ((nl = buf.find('\n')) == std::string::npos) {
      ssize_t n = ::read(job_fd, chunk, sizeof chunk);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) ::_exit(0);
      buf.append(chunk, size_t(n));
    }
    const size_t i = std::stoul(buf.substr(0, nl));
    buf.erase(0, nl + 1);
    if (crash_on && fs::path(w.inputs[i]).filename() == crash_on) std::abort();
    Json done{{"kind", "done"}, {"index", i}, {"line", convert(w, i, result_fd)}};
    if (!write_all(result_fd, done.dump() + "\n")) ::_exit(1);
  }
}

// --- the batch process ------------------------------------------------------------------------------------

volatile sig_atomic_t g_stop_signal = 0, g_stop_count = 0;

extern "C" void on_stop_signal(int sig) {
  g_stop_signal = sig;
  g_stop_count = g_stop_count + 1;
}

// SIGINT and SIGTERM ask the batch to stop, SIGPIPE is ignored (a dead worker's pipe), while the batch runs;
// the previous handlers come back after it.
struct SignalScope {
  struct sigaction old_int {
  }, old_term{}, old_pipe{};
  SignalScope() {
    g_stop_signal = 0;
    g_stop_count = 0;
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    ::sigaction(SIGINT, &sa, &old_int);
    ::sigaction(SIGTERM, &sa, &old_term);
    struct sigaction ign {};
    ign.sa_handler = SIG_IGN;
    sigemptyset(&ign.sa_mask);
    ::sigaction(SIGPIPE, &ign, &old_pipe);
  }
  ~SignalScope() {
    ::sigaction(SIGINT, &old_int, nullptr);
    ::sigaction(SIGTERM, &old_term, nullptr);
    ::sigaction(SIGPIPE, &old_pipe, nullptr);
  }
};

struct Worker {
  pid_t pid = -1;
  int job_fd = -1, result_fd = -1;  // this process's ends
  std::string buf;
  long item = -1;                    // the index being converted, or -1
  std::vector<std::string> outputs;  // its announced output names
  Clock::time_point started;
  bool timed_out = false, killed_by_us = false;
};

std::string signal_name(int sig) {
  const char* d = ::strsignal(sig);
  const char* abbrev = sigabbrev_np(sig);
  return "signal " + std::to_string(sig) + (abbrev ? " (SIG" + std::string(abbrev) + ")" : "") +
         (d ? ", " + std::string(d) : "");
}

// Removes what a worker that died may have left of input `w.item`: its finished outputs and the atomic
// writer's temporaries (".NAME.sgv-tmp-XXXXXX", exporters/common/output_file.cpp) beside them.
void remove_leftovers(const fs::path& outdir, const Worker& w) {
  if (w.outputs.empty()) return;
  std::error_code ec;
  for (const auto& name : w.outputs) fs::remove(outdir / name, ec);
  for (fs::directory_iterator it(outdir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string f = it->path().filename().string();
    for (const auto& name : w.outputs)
      if (f.rfind("." + name + ".sgv-tmp-", 0) == 0) fs::remove(it->path(), ec);
  }
}

struct Tally {
  std::map<std::string, int> status;  // ok, warning, refused, crashed
  int done = 0, skipped = 0, not_run = 0;
  std::vector<std::pair<double, std::string>> slowest;  // seconds, path
};

std::string clock_text(double seconds) {
  long s = std::lround(seconds);
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
  return buf;
}

class Batch {
 public:
  Batch(const Opts& o, Streams io) : o_(o), io_(io) {}
  int run();

 private:
  const Opts& o_;
  Streams io_;
  std::vector<std::string> inputs_, stems_, extensions_;
  std::unique_ptr<Work> work_;
  fs::path manifest_path_;
  int manifest_fd_ = -1;
  std::vector<size_t> todo_;
  size_t next_ = 0;
  std::vector<Worker> workers_;
  Tally tally_;
  bool tty_ = false, stopping_ = false;
  size_t jobs_ = 1;
  Clock::time_point t0_ = Clock::now(), last_progress_ = Clock::now();

  void prepare();
  void spawn(Worker& w);
  void dispatch(Worker& w);
  void finish(Worker& w, const Json& line);
  void reap(Worker& w);
  void read_from(Worker& w);
  void progress(bool force);
  void print_summary();
};

// The manifest lines of an earlier run, the last per path; lines that do not parse (a run killed while
// writing one) are dropped.
std::map<std::string, Json> read_manifest(const fs::path& p) {
  std::map<std::string, Json> lines;
  std::ifstream in(p);
  std::string text;
  while (std::getline(in, text)) {
    Json j = Json::parse(text, nullptr, false);
    if (j.is_object() && j.contains("path") && j["path"].is_string()) lines[j["path"].get<std::string>()] = j;
  }
  return lines;
}

void Batch::prepare() {
  extensions_ = parse_formats(o_.formats);
  if (o_.jobs < 0) throw UserError("-j must be 0 (one worker per core) or more");
  if (!(o_.timeout >= 0)) throw UserError("--timeout must be 0 (none) or a number of seconds");
  scene::SceneOptions so = checked_scene_options(o_.scene, true);
  fit_to_outputs(so, extensions_);
  std::vector<std::string> all = collect_inputs(o_.inputs);
  if (all.empty()) throw UserError("no CIF files in the inputs (directories are searched for *.cif)");
  std::vector<std::string> stems = output_stems(all);
  std::string manifest_name = "manifest.jsonl";
  if (!o_.shard.empty()) {
    auto [i, n] = parse_shard(o_.shard);
    for (size_t k = 0; k < all.size(); ++k)
      if (int(k % size_t(n)) == i - 1) inputs_.push_back(all[k]), stems_.push_back(stems[k]);
    manifest_name = "manifest-" + std::to_string(i) + "-of-" + std::to_string(n) + ".jsonl";
  } else {
    inputs_ = std::move(all);
    stems_ = std::move(stems);
  }
  std::error_code ec;
  const fs::path outdir = o_.outdir;
  fs::create_directories(outdir, ec);
  if (!fs::is_directory(outdir, ec))
    throw UserError("cannot create the output directory '" + o_.outdir + "'");
  if (::access(outdir.c_str(), W_OK) != 0)
    throw UserError("cannot write in the output directory '" + o_.outdir + "'");
  manifest_path_ = outdir / manifest_name;

  // --resume: an input is done when its last line says ok or warning and every requested output it lists
  // exists. The manifest is rewritten with the last line of each path but those to be converted again.
  std::map<std::string, Json> earlier;
  if (o_.resume) earlier = read_manifest(manifest_path_);
  std::set<std::string> redo;
  for (size_t k = 0; k < inputs_.size(); ++k) {
    auto it = earlier.find(inputs_[k]);
    bool done = false;
    if (it != earlier.end() && (it->second["status"] == "ok" || it->second["status"] == "warning") &&
        it->second["outputs"].is_array()) {
      done = true;
      for (const auto& ext : extensions_) {
        bool found = false;
        for (const auto& name : it->second["outputs"])
          if (name.is_string() && exporters::extension_of(name.get<std::string>()) == ext &&
              fs::exists(outdir / name.get<std::string>(), ec))
            found = true;
        done = done && found;
      }
    }
    if (done)
      ++tally_.skipped;
    else
      todo_.push_back(k), redo.insert(inputs_[k]);
  }
  std::string kept;
  for (const auto& [path, line] : earlier)
    if (!redo.count(path)) kept += line.dump() + "\n";
  if (o_.resume) exporters::write_file_atomically(manifest_path_.string(), kept);
  manifest_fd_ = ::open(manifest_path_.c_str(),
                        O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | (o_.resume ? 0 : O_TRUNC), 0644);
  if (manifest_fd_ < 0)
    throw UserError("cannot write '" + manifest_path_.string() + "': " + std::strerror(errno));
  SceneArgs args = o_.scene;
  // the page's diagram is drawn only for pages
  if (std::find(extensions_.begin(), extensions_.end(), ".html") == extensions_.end()) args.no_diagram = true;
  work_ = std::make_unique<Work>(Work{inputs_, stems_, extensions_, outdir, so, args});
  tty_ = io_.err == &std::cerr && ::isatty(STDERR_FILENO);
}

void Batch::spawn(Worker& w) {
  int job[2], result[2];
  if (::pipe(job) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  if (::pipe(result) != 0) {
    ::close(job[0]), ::close(job[1]);
    throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  }
  io_.err->flush();
  io_.out->flush();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    // The worker keeps only its own two ends: another worker's pipe held open here would hide that one's
    // death from the batch process.
    for (const auto& other : workers_) {
      if (other.job_fd >= 0) ::close(other.job_fd);
      if (other.result_fd >= 0) ::close(other.result_fd);
    }
    ::close(manifest_fd_);
    ::close(job[1]);
    ::close(result[0]);
    worker_main(*work_, job[0], result[1]);
  }
  ::close(job[0]);
  ::close(result[1]);
  ::fcntl(job[1], F_SETFD, FD_CLOEXEC);
  ::fcntl(result[0], F_SETFD, FD_CLOEXEC);
  w = Worker{};
  w.pid = pid;
  w.job_fd = job[1];
  w.result_fd = result[0];
}

// Hands the next input to an idle worker, or closes its job pipe (it exits) when there is none or the batch
// stops.
void Batch::dispatch(Worker& w) {
  if (w.job_fd < 0) return;
  if (stopping_ || next_ >= todo_.size()) {
    ::close(w.job_fd);
    w.job_fd = -1;
    return;
  }
  w.item = long(todo_[next_++]);
  w.outputs.clear();
  w.started = Clock::now();
  if (!write_all(w.job_fd, std::to_string(w.item) + "\n")) {
    // It died between two inputs: the input goes back to the queue, reap() starts another worker.
    --next_;
    w.item = -1;
    ::close(w.job_fd);
    w.job_fd = -1;
  }
}

void Batch::finish(Worker& w, const Json& line) {
  write_all(manifest_fd_, line.dump() + "\n");  // one write per line: the manifest holds whole lines
  const std::string status = line["status"].get<std::string>();
  ++tally_.status[status];
  ++tally_.done;
  tally_.slowest.push_back({line["seconds"].get<double>(), line["path"].get<std::string>()});
  std::sort(tally_.slowest.rbegin(), tally_.slowest.rend());
  if (tally_.slowest.size() > 5) tally_.slowest.resize(5);
  if (status == "refused" || status == "crashed") {
    if (tty_) *io_.err << "\r\x1b[K";
    *io_.err << "sgv: " + status + " " + line["path"].get<std::string>() + ": " +
                    (line["error"].is_string() ? line["error"].get<std::string>() : "") + "\n";
  }
  w.item = -1;
  w.outputs.clear();
}

// The worker's result pipe closed: it exited or died. A death while converting an input is that input's
// "crashed" line (unless the batch killed it to stop), and another worker takes its place.
void Batch::reap(Worker& w) {
  int st = 0;
  while (::waitpid(w.pid, &st, 0) < 0 && errno == EINTR) {
  }
  ::close(w.result_fd);
  if (w.job_fd >= 0) ::close(w.job_fd);
  const long item = w.item;
  if (item >= 0) {
    remove_leftovers(work_->outdir, w);
    if (w.killed_by_us && !w.timed_out) {
      ++tally_.not_run;
    } else {
      Json line = manifest_line(inputs_[size_t(item)]);
      line["status"] = "crashed";
      std::string why = w.timed_out
                            ? "timed out after " + std::to_string(int(o_.timeout)) + " s, worker killed"
                        : WIFSIGNALED(st) ? "worker killed by " + signal_name(WTERMSIG(st))
                                          : "worker exited with status " + std::to_string(WEXITSTATUS(st));
      line["error"] = why;
      line["seconds"] = seconds_since(w.started);
      finish(w, line);
    }
  }
  w = Worker{};
  if (!stopping_ && next_ < todo_.size()) {
    spawn(w);
    dispatch(w);
  }
}

void Batch::read_from(Worker& w) {
  char chunk[65536];
  ssize_t n = ::read(w.result_fd, chunk, sizeof chunk);
  if (n < 0 && errno == EINTR) return;
  if (n <= 0) return reap(w);
  w.buf.append(chunk, size_t(n));
  size_t nl;
  while ((nl = w.buf.find('\n')) != std::string::npos) {
    Json msg = Json::parse(w.buf.substr(0, nl), nullptr, false);
    w.buf.erase(0, nl + 1);
    if (!msg.is_object()) continue;
    if (msg["kind"] == "outputs") {
      w.outputs = msg["outputs"].get<std::vector<std::string>>();
    } else if (msg["kind"] == "done") {
      finish(w, msg["line"]);
      dispatch(w);
    }
  }
}

void Batch::progress(bool force) {
  const Clock::time_point now = Clock::now();
  const double since = std::chrono::duration<double>(now - last_progress_).count();
  if (!force && since < (tty_ ? 0.2 : 10.0)) return;
  last_progress_ = now;
  const double elapsed = std::chrono::duration<double>(now - t0_).count();
  const double rate = elapsed > 0 ? tally_.done / elapsed : 0;
  const size_t total = todo_.size();
  const int failed = tally_.status["refused"] + tally_.status["crashed"];
  char buf[256];
  std::snprintf(buf, sizeof buf, "sgv batch: %d/%zu (%.0f%%)  %.1f files/s  ETA %s  %d failed", tally_.done,
                total, total ? 100.0 * tally_.done / double(total) : 100.0, rate,
                rate > 0 ? clock_text(double(total - size_t(tally_.done)) / rate).c_str() : "-", failed);
  *io_.err << (tty_ ? "\r\x1b[K" + std::string(buf) : std::string(buf) + "\n") << std::flush;
}

void Batch::print_summary() {
  const double elapsed = std::chrono::duration<double>(Clock::now() - t0_).count();
  std::ostringstream s;
  char buf[256];
  std::snprintf(buf, sizeof buf, "sgv batch: %d converted in %.2f s (%.1f files/s, -j %zu)%s\n", tally_.done,
                elapsed, elapsed > 0 ? tally_.done / elapsed : 0.0, jobs_, stopping_ ? ", interrupted" : "");
  s << buf;
  for (const char* st : {"ok", "warning", "refused", "crashed"}) {
    std::snprintf(buf, sizeof buf, "  %-10s %8d\n", st, tally_.status[st]);
    s << buf;
  }
  std::snprintf(buf, sizeof buf, "  %-10s %8d  (done before: --resume)\n", "skipped", tally_.skipped);
  s << buf;
  if (stopping_) {
    std::snprintf(buf, sizeof buf, "  %-10s %8zu  (interrupted)\n", "not run",
                  todo_.size() - size_t(tally_.done));
    s << buf;
  }
  std::snprintf(buf, sizeof buf, "  %-10s %8zu\n", "inputs", inputs_.size());
  s << buf;
  if (!tally_.slowest.empty()) s << "slowest:\n";
  for (const auto& [sec, path] : tally_.slowest) {
    std::snprintf(buf, sizeof buf, "  %8.3f s  ", sec);
    s << buf << path << "\n";
  }
  s << "manifest: " << manifest_path_.string() << "\n";
  *io_.out << s.str() << std::flush;
}

int Batch::run() {
  prepare();
  SignalScope signals;
  jobs_ = o_.jobs == 0 ? std::max(1u, std::thread::hardware_concurrency()) : size_t(o_.jobs);
  workers_.resize(std::min(jobs_, todo_.size()));
  for (auto& w : workers_) spawn(w), dispatch(w);
  std::vector<pollfd> fds;
  std::vector<Worker*> by_fd;
  while (true) {
    if (g_stop_count > 0 && !stopping_) {
      stopping_ = true;  // no new input; the workers finish the one they are on
      for (auto& w : workers_)
        if (w.item < 0) dispatch(w);
    }
    if (g_stop_count > 1 || o_.timeout > 0) {
      for (auto& w : workers_) {
        if (w.pid < 0 || w.item < 0 || w.killed_by_us) continue;
        const bool late =
            o_.timeout > 0 && std::chrono::duration<double>(Clock::now() - w.started).count() > o_.timeout;
        if (g_stop_count > 1 || late) {
          w.timed_out = late && g_stop_count <= 1;
          w.killed_by_us = true;
          ::kill(w.pid, SIGKILL);
        }
      }
    }
    fds.clear();
    by_fd.clear();
    for (auto& w : workers_)
      if (w.pid > 0) fds.push_back({w.result_fd, POLLIN, 0}), by_fd.push_back(&w);
    if (fds.empty()) break;
    const int r = ::poll(fds.data(), fds.size(), 100);
    if (r < 0 && errno != EINTR) throw std::runtime_error(std::string("poll: ") + std::strerror(errno));
    for (size_t k = 0; r > 0 && k < fds.size(); ++k)
      if (fds[k].revents) read_from(*by_fd[k]);
    progress(false);
  }
  ::syncfs(manifest_fd_);  // the workers' outputs (written without fsync each) and the manifest
  ::close(manifest_fd_);
  if (tty_)
    *io_.err << "\r\x1b[K" << std::flush;
  else
    progress(true);
  print_summary();
  if (stopping_) return 128 + (g_stop_signal ? int(g_stop_signal) : SIGINT);
  return tally_.status["refused"] + tally_.status["crashed"] > 0 ? 3 : 0;
}

}  // namespace

void add_batch_command(CLI::App& app, Streams io, bool execute) {
  auto* sub = app.add_subcommand(
      "batch", "convert many CIF files (files, directories, @lists) in worker processes, with a manifest");
  auto o = std::make_shared<Opts>();
  sub->add_option(
         "inputs", o->inputs,
         "CIF files, POSCARs (named POSCAR*, CONTCAR*, *.vasp, *.poscar), directories (searched for *.cif) "
         "or lists of paths (@FILE)")
      ->required();
  sub->add_option("-o,--output", o->outdir, "output directory (created if missing)")->required();
  sub->add_option("--format", o->formats, "comma list of glb, html, usda, usdz, json (default glb)");
  sub->add_option("-j,--jobs", o->jobs, "worker processes (default 1; 0: one per core)");
  sub->add_option("--shard", o->shard, "I/N: only the inputs whose index in the sorted list is I-1 modulo N");
  sub->add_flag("--resume", o->resume, "skip the inputs the manifest already lists as ok or warning");
  sub->add_option("--timeout", o->timeout,
                  "seconds one input may take before its worker is killed (0: none)");
  add_scene_options(*sub, o->scene, false);
  sub->callback([o, io, execute] {
    if (!execute) return;
    Batch batch(*o, io);
    const int status = batch.run();
    if (status != 0) throw ExitStatus{status};
  });
}

}  // namespace sgv::cli
