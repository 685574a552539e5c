# Benchmarks (Google Benchmark): bench/*.cpp -> one binary, sgv_bench. Performance is measured here, not in tests.
find_package(benchmark REQUIRED)
file(GLOB _bench CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(_bench)
  add_executable(sgv_bench ${_bench})
  target_link_libraries(sgv_bench PRIVATE sgv_scene sgv_exporters benchmark::benchmark benchmark::benchmark_main
                        PkgConfig::SPGLIB)
endif()
