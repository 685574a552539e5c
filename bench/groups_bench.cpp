// Closure of the versor generators: one group, and all 530 settings.
#include <benchmark/benchmark.h>

#include "sgv/symmetry/point_group.hpp"
#include "sgv/symmetry/space_group.hpp"

static void BM_MakeSpaceGroupFd3m(benchmark::State& state) {
  const int h = sgv::find_hall_number("Fd-3m");
  for (auto _ : state) benchmark::DoNotOptimize(sgv::make_space_group(h));
}
BENCHMARK(BM_MakeSpaceGroupFd3m);

static void BM_MakeAll530SpaceGroups(benchmark::State& state) {
  for (auto _ : state)
    for (int h = 1; h <= 530; ++h) benchmark::DoNotOptimize(sgv::make_space_group(h));
}
BENCHMARK(BM_MakeAll530SpaceGroups)->Unit(benchmark::kMillisecond);

static void BM_MakePointGroupM3m(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(sgv::make_point_group("m-3m"));
}
BENCHMARK(BM_MakePointGroupM3m);
