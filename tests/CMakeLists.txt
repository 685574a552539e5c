find_package(GTest REQUIRED)
find_package(TinyGLTF REQUIRED)  # TinyGLTF::TinyGLTF (shared; no TINYGLTF_IMPLEMENTATION): the exporters' tests only
include(GoogleTest)
pkg_check_modules(LIBXML2 REQUIRED IMPORTED_TARGET libxml-2.0)  # an independent XML parser: the SVG tests

# One GoogleTest binary per stage folder: tests/<stage>/*.cpp -> sgv_test_<stage>, linked to its stage's library
# (which brings the stages before it). Adding a test file needs no edit here.
# Test data ship with the project (tests/data/, sources and licences beside each set).
set(SGV_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(_lib_ga sgv_ga)
set(_lib_symmetry sgv_symmetry)
set(_lib_structure sgv_structure)
set(_lib_scene sgv_scene)
set(_lib_exporters sgv_exporters)
set(_lib_cli sgv_cli)  # sgv::cli::run in process; the process tests run SGV_BINARY
foreach(stage ga symmetry structure scene exporters cli)
  file(GLOB _t CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/*.cpp)
  if(_t)
    add_executable(sgv_test_${stage} ${_t})
    target_link_libraries(sgv_test_${stage} PRIVATE ${_lib_${stage}} GTest::gtest GTest::gtest_main
                          nlohmann_json::nlohmann_json)
    if(stage MATCHES "^(symmetry|structure|scene|exporters|cli)$")
      target_link_libraries(sgv_test_${stage} PRIVATE PkgConfig::SPGLIB)  # the independent reference data
    endif()
    if(stage STREQUAL exporters)
      target_link_libraries(sgv_test_${stage} PRIVATE TinyGLTF::TinyGLTF  # an independent glTF reader
                            PkgConfig::LIBXML2)
    endif()
    target_compile_definitions(sgv_test_${stage} PRIVATE
      SGV_TEST_DATA="${SGV_TEST_DATA}" SGV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      SGV_BINARY="$<TARGET_FILE:sgv>")
    gtest_discover_tests(sgv_test_${stage} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${stage})
  endif()
endforeach()

# node and the npm packages (scripts/install-deps.sh) drive the validator, three.js and Chromium tests. sgv itself
# builds without them; without node those tests are registered all the same and fail, naming the missing program.
find_program(SGV_NODE node)
if(NOT SGV_NODE)
  message(WARNING "sgv: node not found: the tool tests will fail (run: bash scripts/install-deps.sh)")
  set(SGV_NODE node-not-found)
endif()
set(SGV_NODE_MODULES ${PROJECT_SOURCE_DIR}/node_modules)

# Tests that drive real external tools (validator, Blender, Chromium, tinyusdz) register themselves in
# tests/tools/*.cmake; each is a plain CTest test that fails if its tool is missing.
file(GLOB _tool_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/*.cmake)
foreach(f ${_tool_tests})
  include(${f})
endforeach()
