// sgv-bench: sgv's hot paths side by side with the peers, in one process, on one machine, in one run.
//
//   build/sgv-bench            Google Benchmark's table (all its --benchmark_* flags work)
//   build/sgv-bench --json     one JSON object of named figures in milliseconds (bench/compare.sh reads it)
//
// Figures: sgv_generate_530_ms (versor generation of all 530 settings; sgv_generate_530_in_cell_ms the same
// with the cells passed in), gemmi_generate_530_ms (gemmi generating the same 530 settings from their Hall
// symbols), spglib_decode_530_ms (spglib's database decode of them).
#include <benchmark/benchmark.h>
#include <spglib.h>

#include <cstdio>
#include <cstring>
#include <gemmi/symmetry.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sgv/symmetry/space_group.hpp"

namespace {

void BM_sgv_generate_530(benchmark::State& state) {
  size_t total = 0;
  for (auto _ : state) {
    for (int h = 1; h <= 530; ++h) {
      sgv::SpaceGroup g = sgv::make_space_group(h);
      total += g.operations.size();
      benchmark::DoNotOptimize(g.operations.data());
    }
  }
  state.counters["ops"] = static_cast<double>(total) / static_cast<double>(state.iterations());
}

// The same from a cell given by the caller (the default cells, built before timing): make_space_group(h)
// reuses its default cell's basis, inverse and characteristic vectors, computed once per setting; a given
// cell has them computed per call.
void BM_sgv_generate_530_in_cell(benchmark::State& state) {
  std::vector<sgv::Cell> cells;
  for (int h = 1; h <= 530; ++h) cells.push_back(sgv::default_cell(h));
  size_t total = 0;
  for (auto _ : state) {
    for (int h = 1; h <= 530; ++h) {
      sgv::SpaceGroup g = sgv::make_space_group(h, cells[h - 1]);
      total += g.operations.size();
      benchmark::DoNotOptimize(g.operations.data());
    }
  }
  state.counters["ops"] = static_cast<double>(total) / static_cast<double>(state.iterations());
}

const std::vector<std::string>& hall_symbols() {
  static const std::vector<std::string> halls = [] {
    std::vector<std::string> v;
    for (int h = 1; h <= 530; ++h) v.push_back(spg_get_spacegroup_type(h).hall_symbol);
    return v;
  }();
  return halls;
}

void BM_gemmi_generate_530(benchmark::State& state) {
  const auto& halls = hall_symbols();
  size_t total = 0;
  for (auto _ : state) {
    for (const std::string& hall : halls) {
      // the full general position of the conventional cell, centring included, as sgv produces it
      std::vector<gemmi::Op> ops = gemmi::symops_from_hall(hall.c_str()).all_ops_sorted();
      total += ops.size();
      benchmark::DoNotOptimize(ops.data());
    }
  }
  state.counters["ops"] = static_cast<double>(total) / static_cast<double>(state.iterations());
}

void BM_spglib_decode_530(benchmark::State& state) {
  int rot[192][3][3];
  double tr[192][3];
  size_t total = 0;
  for (auto _ : state) {
    for (int h = 1; h <= 530; ++h) {
      int n = spg_get_symmetry_from_database(rot, tr, h);
      total += static_cast<size_t>(n);
      benchmark::DoNotOptimize(rot);
    }
  }
  state.counters["ops"] = static_cast<double>(total) / static_cast<double>(state.iterations());
}

BENCHMARK(BM_sgv_generate_530)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_sgv_generate_530_in_cell)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_gemmi_generate_530)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_spglib_decode_530)->Unit(benchmark::kMillisecond)->MinTime(1.0);

// Collects each benchmark's real time per iteration, in ms, under its figure name (the median of the
// repetitions if there are any).
struct NamedFigures : benchmark::BenchmarkReporter {
  std::map<std::string, double> ms;
  std::map<std::string, double> extra;
  bool ReportContext(const Context&) override { return true; }
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      // with --benchmark_repetitions the median stands for the figure (it is reported after the repetitions)
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name != "median") continue;
      std::string name = r.benchmark_name();
      if (name.rfind("BM_", 0) == 0) name = name.substr(3);
      // "SupercellNaCl/50" -> "SupercellNaCl_50"; settings like "/min_time:1.000" are dropped
      std::string base = name.substr(0, name.find('/'));
      for (std::size_t at = name.find('/'); at != std::string::npos;) {
        std::size_t next = name.find('/', at + 1);
        std::string part = name.substr(at + 1, next == std::string::npos ? std::string::npos : next - at - 1);
        if (!part.empty() && part.find_first_not_of("0123456789") == std::string::npos) base += "_" + part;
        at = next;
      }
      name = base;
      double t = r.GetAdjustedRealTime();  // in the benchmark's unit (ms)
      ms[name + "_ms"] = t;
      for (const auto& [k, c] : r.counters) extra[name + "_" + k] = c.value;
    }
  }
};

}  // namespace

int main(int argc, char** argv) {
  bool json = false;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--json") == 0)
      json = true;
    else
      args.push_back(argv[i]);
  }
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  if (!json) {
    benchmark::RunSpecifiedBenchmarks();
    return 0;
  }
  NamedFigures figures;
  benchmark::RunSpecifiedBenchmarks(&figures);
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [k, v] : figures.ms) out[k] = v;
  for (const auto& [k, v] : figures.extra) out[k] = v;
  std::printf("%s\n", out.dump(2).c_str());
  return 0;
}
