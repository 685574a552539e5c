// Symmetry-element enumeration speed (the exporter enumerates for every scene): Fd-3m, one and 2x2x2 cells.
#include <benchmark/benchmark.h>

extern "C" {
#include <spglib.h>
}

#include <cmath>
#include <string>
#include <vector>

#include "sgv/symmetry/elements.hpp"
#include "sgv/symmetry/space_group.hpp"

namespace {

std::vector<sgv::Op> ops_of(int hall) {
  int rot[192][3][3];
  double tr[192][3];
  int n = spg_get_symmetry_from_database(rot, tr, hall);
  std::vector<sgv::Op> ops;
  for (int k = 0; k < n; ++k) {
    sgv::Op op;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) op.rot[i][j] = rot[k][i][j];
      op.tran[i] = static_cast<int>(std::lround(tr[k][i] * sgv::kDen));
    }
    ops.push_back(op.wrapped());
  }
  return ops;
}

void BM_ElementsFd3m(benchmark::State& state) {
  auto ops = ops_of(526);
  int n = static_cast<int>(state.range(0));
  for (auto _ : state) {
    auto els = sgv::enumerate_elements(ops, sgv::Box{{0, 0, 0}, {n, n, n}});
    benchmark::DoNotOptimize(els);
    state.counters["elements"] = static_cast<double>(els.size());
  }
}
BENCHMARK(BM_ElementsFd3m)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

// Element enumeration for one cell of every group (standard settings), as the scene of each group needs it.
void BM_Elements230OneCell(benchmark::State& state) {
  std::vector<std::vector<sgv::Op>> groups;
  for (int n = 1; n <= 230; ++n) groups.push_back(ops_of(sgv::find_hall_number(std::to_string(n))));
  std::size_t total = 0;
  for (auto _ : state) {
    total = 0;
    for (const auto& ops : groups)
      total += sgv::enumerate_elements(ops, sgv::Box{{0, 0, 0}, {1, 1, 1}}).size();
  }
  state.counters["elements"] = static_cast<double>(total);
}
BENCHMARK(BM_Elements230OneCell)->Unit(benchmark::kMillisecond);

void BM_AnalyzeOp(benchmark::State& state) {
  auto ops = ops_of(526);
  for (auto _ : state)
    for (const auto& op : ops) benchmark::DoNotOptimize(sgv::analyze_op(op));
}
BENCHMARK(BM_AnalyzeOp)->Unit(benchmark::kMicrosecond);

}  // namespace
