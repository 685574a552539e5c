cmake_minimum_required(VERSION 3.20)
project(sgv VERSION 0.1.0 LANGUAGES CXX)

# sgv: crystallographic groups from versors, exported as animated 3D scenes.
# One-way flow, one library per stage (see docs/ARCHITECTURE.md):
#   sgv_ga -> sgv_symmetry -> sgv_structure -> sgv_scene -> sgv_exporters -> sgv (CLI)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(SGV_BUILD_TESTS "Build the test suite" ON)
option(SGV_BUILD_BENCH "Build the benchmarks" ON)
option(SGV_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(SGV_FUZZ "Build the libFuzzer harnesses (clang)" OFF)

add_compile_options(-Wall -Wextra)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports false -Wrestrict positives inside libstdc++'s std::string (GCC bug 105329).
  add_compile_options(-Wno-restrict)
endif()
if(SGV_FUZZ)
  set(SGV_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(SGV_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# --- dependencies: Debian 12 packages (scripts/install-deps.sh) ---
find_package(PkgConfig REQUIRED)
pkg_check_modules(SPGLIB REQUIRED IMPORTED_TARGET spglib)
find_package(draco REQUIRED)             # draco::draco
find_package(OpenMesh REQUIRED)          # OpenMeshCore
find_package(CLI11 REQUIRED)             # CLI11::CLI11
find_package(nlohmann_json 3 REQUIRED)   # nlohmann_json::nlohmann_json
find_path(GEMMI_INCLUDE_DIR gemmi/cif.hpp REQUIRED)   # gemmi-dev (header library) + tao-pegtl-dev
find_path(PEGTL_INCLUDE_DIR tao/pegtl.hpp REQUIRED)

# Each stage globs its own folder so that adding a file needs no edit here.
function(sgv_library name dir)
  file(GLOB_RECURSE _src CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(NOT _src)  # a stage with no sources yet still links
    file(WRITE ${PROJECT_BINARY_DIR}/${name}_empty.cpp "")
    set(_src ${PROJECT_BINARY_DIR}/${name}_empty.cpp)
  endif()
  add_library(${name} STATIC ${_src})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR})
  target_compile_features(${name} PUBLIC cxx_std_20)
endfunction()

sgv_library(sgv_ga src/ga)
sgv_library(sgv_symmetry src/symmetry)
# The symmetry stage reads its committed tables (src/symmetry/*.inc), not spglib or gemmi; symmetry_json.hpp
# hands out nlohmann::json.
target_link_libraries(sgv_symmetry PUBLIC sgv_ga nlohmann_json::nlohmann_json)
sgv_library(sgv_structure src/structure)
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  # gemmi 0.5.7's cifdoc.hpp uses std::vector<Item> while Item is incomplete, which clang 14 refuses in C++20
  # (constexpr destructors); the one file that reads CIF with gemmi is compiled as C++17 there (the fuzz build).
  set_source_files_properties(src/structure/cif_reader.cpp PROPERTIES COMPILE_OPTIONS -std=c++17)
endif()
target_link_libraries(sgv_structure PUBLIC sgv_symmetry PRIVATE PkgConfig::SPGLIB)
target_include_directories(sgv_structure PRIVATE ${GEMMI_INCLUDE_DIR} ${PEGTL_INCLUDE_DIR})
sgv_library(sgv_scene src/scene)
target_link_libraries(sgv_scene PUBLIC sgv_structure OpenMeshCore)
sgv_library(sgv_exporters exporters)
# The exporter writes glTF JSON itself (exporters/gltf/json_writer.hpp, docs/performance.md); tinygltf reads the
# files back in the tests (tests/exporters/gltf_tinygltf_read_test.cpp), so sgv itself does not load it.
# The sgv binary links Draco's static archive where the package ships it (Debian's libdraco-dev does): only
# the encoder's objects come in, and each process does not load and relocate the whole shared library
# (docs/performance.md). Everything else keeps the shared library: the archive also holds Draco's own copy of
# tinygltf, which would stand in for the tests' tinygltf.
if(TARGET draco::draco_static)
  set(_draco $<IF:$<BOOL:$<TARGET_PROPERTY:SGV_STATIC_DRACO>>,draco::draco_static,draco::draco>)
else()
  set(_draco draco::draco)
endif()
target_link_libraries(sgv_exporters PUBLIC sgv_scene PRIVATE ${_draco})  # no public header names draco
target_include_directories(sgv_exporters PUBLIC ${PROJECT_SOURCE_DIR}/exporters)
include(exporters/html/viewer.cmake)  # bundles the page viewer (node + esbuild) into sgv_exporters

# The CLI: src/cli/*.cpp but main.cpp is a library (sgv::cli::run, also driven by the fuzz harness).
file(GLOB _cli_src CONFIGURE_DEPENDS src/cli/*.cpp)
list(REMOVE_ITEM _cli_src ${PROJECT_SOURCE_DIR}/src/cli/main.cpp)
add_library(sgv_cli STATIC ${_cli_src})
target_link_libraries(sgv_cli PUBLIC sgv_scene sgv_exporters CLI11::CLI11)
target_include_directories(sgv_cli PUBLIC ${PROJECT_SOURCE_DIR}/src/cli)
target_compile_definitions(sgv_cli PRIVATE SGV_VERSION="${PROJECT_VERSION}")
add_executable(sgv src/cli/main.cpp)
target_link_libraries(sgv PRIVATE sgv_cli)
set_target_properties(sgv PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR} SGV_STATIC_DRACO ON)

if(SGV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SGV_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(SGV_BUILD_BENCH AND EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
if(EXISTS ${PROJECT_SOURCE_DIR}/tools/CMakeLists.txt)
  add_subdirectory(tools)
endif()
