// Scene building and export of whole groups (Fd-3m with all layers and 192 animations
// well under 0.2 s process start to file; all 230 groups in a few seconds).
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <string>

#include "cli/run.hpp"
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

// All 230 groups (standard settings, default options) in one process: total, and the slowest group.
void BM_AllGroupsGlb(benchmark::State& state) {
  for (auto _ : state) {
    std::size_t bytes = 0;
    double slowest = 0;
    int slowest_group = 0;
    for (int n = 1; n <= 230; ++n) {
      auto t0 = std::chrono::steady_clock::now();
      sgv::SpaceGroup g = sgv::make_space_group(sgv::find_hall_number(std::to_string(n)));
      bytes += sgv::exporters::to_glb(sgv::scene::build_group_scene(g, {})).size();
      double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      if (ms > slowest) {
        slowest = ms;
        slowest_group = n;
      }
    }
    state.counters["bytes"] = double(bytes);
    state.counters["slowest_ms"] = slowest;
    state.counters["slowest_group"] = slowest_group;
  }
}
BENCHMARK(BM_AllGroupsGlb)->Unit(benchmark::kMillisecond)->Iterations(1);

// Rock-salt supercells n x n x n, atoms only, web profile, through the CLI's own code path (sgv::cli::run:
// CIF, structure stage, scene, file on disk): n = 5, 11, 23, 50 give about 10^3, 10^4, 10^5, 10^6 atoms.
// Peak memory per process is measured by bench/compare.sh (one process each).
void BM_SupercellNaCl(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::string cif = std::string(SGV_TEST_DATA) + "/cifs/NaCl_halite_COD1000041.cif";
  std::string out =
      (std::filesystem::temp_directory_path() / ("sgv-bench-nacl-" + std::to_string(n) + ".glb")).string();
  std::string cells = std::to_string(n) + "," + std::to_string(n) + "," + std::to_string(n);
  const char* argv[] = {"sgv",      "export", "--cif",     cif.c_str(), "--cells", cells.c_str(),
                        "--layers", "atoms",  "--profile", "web",       "-o",      out.c_str()};
  for (auto _ : state)
    if (sgv::cli::run(12, argv) != 0) state.SkipWithError("sgv export failed");
  std::error_code ec;
  state.counters["bytes"] = double(std::filesystem::file_size(out, ec));
  state.counters["atoms"] = 8.0 * n * n * n;
  std::filesystem::remove(out, ec);
}
BENCHMARK(BM_SupercellNaCl)->Arg(5)->Arg(11)->Arg(23)->Arg(50)->Unit(benchmark::kMillisecond);

}  // namespace
