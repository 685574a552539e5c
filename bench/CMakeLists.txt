# Benchmarks (Google Benchmark): bench/*.cpp -> one binary, build/sgv-bench (its main is in sgv_bench.cpp:
# `--json` prints named figures). Performance is measured here, never in pass/fail tests.
find_package(benchmark REQUIRED)
file(GLOB _bench_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(sgv-bench ${_bench_src})
target_link_libraries(sgv-bench PRIVATE sgv_cli sgv_scene sgv_exporters benchmark::benchmark PkgConfig::SPGLIB
                      nlohmann_json::nlohmann_json)
target_include_directories(sgv-bench PRIVATE ${GEMMI_INCLUDE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(sgv-bench PRIVATE SGV_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
set_target_properties(sgv-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# bench/batch.sh's peer: gemmi's own read of the CIFs `sgv batch` converts (one process for all files).
add_executable(sgv-gemmi-read gemmi_read/gemmi_read.cpp)
target_include_directories(sgv-gemmi-read PRIVATE ${GEMMI_INCLUDE_DIR} ${PEGTL_INCLUDE_DIR})
set_target_properties(sgv-gemmi-read PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# Debian's gemmi-dev ships without the bundled stb_sprintf.h: gemmi's number formatting through snprintf.
target_compile_definitions(sgv-gemmi-read PRIVATE USE_STD_SNPRINTF)
