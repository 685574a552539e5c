find_package(GTest REQUIRED)
include(GoogleTest)

# One GoogleTest binary per stage folder: tests/<stage>/*.cpp -> sgv_test_<stage>.
# Adding a test file needs no edit here.
set(SGV_SHARED_DIR ${PROJECT_SOURCE_DIR}/../shared CACHE PATH "the project's read-only reference material")
foreach(stage ga symmetry structure scene exporters cli)
  file(GLOB _t CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/*.cpp)
  if(_t)
    add_executable(sgv_test_${stage} ${_t})
    target_link_libraries(sgv_test_${stage} PRIVATE sgv_scene sgv_exporters GTest::gtest GTest::gtest_main
                          PkgConfig::SPGLIB nlohmann_json::nlohmann_json)
    target_include_directories(sgv_test_${stage} PRIVATE ${GEMMI_INCLUDE_DIR} ${PEGTL_INCLUDE_DIR})
    if(stage STREQUAL exporters)
      target_link_libraries(sgv_test_${stage} PRIVATE TinyGLTF::TinyGLTF)  # an independent glTF reader
    endif()
    target_compile_definitions(sgv_test_${stage} PRIVATE
      SGV_SHARED_DIR="${SGV_SHARED_DIR}" SGV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      SGV_BINARY="$<TARGET_FILE:sgv>")
    gtest_discover_tests(sgv_test_${stage} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${stage})
  endif()
endforeach()

# Tests that drive real external tools (validator, Blender, Chromium, tinyusdz) register themselves in
# tests/tools/*.cmake; each is a plain CTest test that fails if its tool is missing.
file(GLOB _tool_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/*.cmake)
foreach(f ${_tool_tests})
  include(${f})
endforeach()
