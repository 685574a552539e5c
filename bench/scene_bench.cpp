// Scene building and export of whole groups (issue 4, "Performance": Fd-3m with all layers and 192 animations
// well under 0.2 s process start to file; all 230 groups in a few seconds).
#include <benchmark/benchmark.h>

#include "gltf/gltf_exporter.hpp"
#include "sgv/scene/build.hpp"

namespace {

void BM_BuildScene_Fd3m(benchmark::State& state) {
  sgv::SpaceGroup g = sgv::make_space_group(525);
  for (auto _ : state) benchmark::DoNotOptimize(sgv::scene::build_group_scene(g, {}));
}
BENCHMARK(BM_BuildScene_Fd3m)->Unit(benchmark::kMillisecond);

// The exporter alone (scene built once).
void BM_ToGlb_Fd3m(benchmark::State& state) {
  sgv::SpaceGroup g = sgv::make_space_group(sgv::find_hall_number("227"));
  const sgv::scene::Scene s = sgv::scene::build_group_scene(g, {});
  for (auto _ : state) benchmark::DoNotOptimize(sgv::exporters::to_glb(s).data());
}
BENCHMARK(BM_ToGlb_Fd3m)->Unit(benchmark::kMillisecond);

void BM_GroupSceneGlb_Fd3m(benchmark::State& state) {
  for (auto _ : state) {
    sgv::SpaceGroup g = sgv::make_space_group(sgv::find_hall_number("227"));
    auto glb = sgv::exporters::to_glb(sgv::scene::build_group_scene(g, {}));
    benchmark::DoNotOptimize(glb.data());
    state.counters["bytes"] = double(glb.size());
  }
}
BENCHMARK(BM_GroupSceneGlb_Fd3m)->Unit(benchmark::kMillisecond);

void BM_AllGroupsGlb(benchmark::State& state) {
  for (auto _ : state) {
    std::size_t bytes = 0;
    for (int n = 1; n <= 230; ++n) {
      sgv::SpaceGroup g = sgv::make_space_group(sgv::find_hall_number(std::to_string(n)));
      bytes += sgv::exporters::to_glb(sgv::scene::build_group_scene(g, {})).size();
    }
    state.counters["bytes"] = double(bytes);
  }
}
BENCHMARK(BM_AllGroupsGlb)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
