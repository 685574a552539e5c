// Structure stage: CIF loading (parse, identify, expand with versors) and bonds in big blocks of cells.
#include <benchmark/benchmark.h>

#include <string>

#include "sgv/structure/bonds.hpp"
#include "sgv/structure/structure.hpp"

namespace {

std::string spinel_path() {
  return std::string(SGV_TEST_DATA) + "/cifs/spinel_MgAl2O4_origin2_COD9002741.cif";
}

void BM_LoadSpinel(benchmark::State& st) {
  for (auto _ : st) benchmark::DoNotOptimize(sgv::load_structure(spinel_path()).atoms.size());
}
BENCHMARK(BM_LoadSpinel)->Unit(benchmark::kMillisecond);

// n x n x n cells of spinel (80 atom entries per cell): the cell list keeps this linear in the atoms.
void BM_SpinelBonds(benchmark::State& st) {
  const sgv::Structure s = sgv::load_structure(spinel_path());
  const int n = static_cast<int>(st.range(0));
  const auto atoms = sgv::display_atoms(s, {n, n, n});
  size_t bonds = 0;
  for (auto _ : st) bonds = sgv::find_bonds(s, atoms).size();
  st.counters["atoms"] = static_cast<double>(atoms.size());
  st.counters["bonds"] = static_cast<double>(bonds);
  st.SetComplexityN(static_cast<long>(atoms.size()));
}
BENCHMARK(BM_SpinelBonds)->Arg(2)->Arg(4)->Arg(8)->Arg(12)->Unit(benchmark::kMillisecond)->Complexity();

}  // namespace
