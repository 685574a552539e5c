# USD files parsed by tinyusdz (npm `tinyusdz`, WebAssembly, run in Node by tests/js/usd_parse.mjs).
# No node: the tests still run and fail (CTest cannot find the program) — they never skip.
find_program(SGV_NODE_EXECUTABLE node)
if(NOT SGV_NODE_EXECUTABLE)
  set(SGV_NODE_EXECUTABLE node)
endif()
set(_usd_dir ${CMAKE_CURRENT_BINARY_DIR}/usd)
file(MAKE_DIRECTORY ${_usd_dir})

add_executable(sgv_usd_synthetic ${CMAKE_CURRENT_SOURCE_DIR}/tools/usd_synthetic_main.cpp)
target_link_libraries(sgv_usd_synthetic PRIVATE sgv_exporters nlohmann_json::nlohmann_json)

add_test(NAME usd_synthetic_write COMMAND sgv_usd_synthetic ${_usd_dir})
set_tests_properties(usd_synthetic_write PROPERTIES FIXTURES_SETUP usd_synthetic LABELS tools)
add_test(NAME usd_tinyusdz_synthetic
         COMMAND ${SGV_NODE_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/js/usd_parse.mjs --min-meshes 5 --verbose
                 ${_usd_dir}/synthetic.usda ${_usd_dir}/synthetic.usdz)
set_tests_properties(usd_tinyusdz_synthetic PROPERTIES FIXTURES_REQUIRED usd_synthetic LABELS tools)
# The check itself must be able to fail: a layer with a broken time sample is rejected.
file(WRITE ${_usd_dir}/broken.usda "#usda 1.0\ndef Xform \"W\"\n{\n    double3 xformOp:translate.timeSamples = {\n        0: (0, 0, 0),\n        1: (1, 2\n    }\n}\n")
add_test(NAME usd_tinyusdz_rejects_broken
         COMMAND ${SGV_NODE_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/js/usd_parse.mjs ${_usd_dir}/broken.usda)
set_tests_properties(usd_tinyusdz_rejects_broken PROPERTIES PASS_REGULAR_EXPRESSION "broken.usda: tinyusdz parse error" LABELS tools)


# Issue 6: all 230 groups through `sgv export` to .usda and .usdz, each parsed by tinyusdz (one Node process).
add_test(NAME usd_tinyusdz_all_groups
         COMMAND ${SGV_NODE_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/js/usd_all_groups.mjs $<TARGET_FILE:sgv>
                 ${_usd_dir}/groups)
set_tests_properties(usd_tinyusdz_all_groups PROPERTIES TIMEOUT 3600 LABELS tools)
