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
# ... and so is a layer whose reference names a prim it does not have.
file(WRITE ${_usd_dir}/dangling.usda "#usda 1.0\ndef Xform \"W\"\n{\n    class Scope \"Prototypes\"\n    {\n        def Mesh \"m\"\n        {\n        }\n    }\n    def Mesh \"a\" (\n        prepend references = </W/Prototypes/missing>\n    )\n    {\n    }\n}\n")
add_test(NAME usd_tinyusdz_rejects_dangling_reference
         COMMAND ${SGV_NODE_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/js/usd_parse.mjs ${_usd_dir}/dangling.usda)
set_tests_properties(usd_tinyusdz_rejects_dangling_reference PROPERTIES PASS_REGULAR_EXPRESSION "dangling.usda: tinyusdz composition error" LABELS tools)


# All 230 groups through `sgv export` with every layer to .usda and .usdz, each parsed by tinyusdz and
# its references composed (one Node process; a few MB per file at most since each shared mesh is written once,
# see docs/usd.md). A spread of groups from every crystal system, the largest cubic ones included, also goes
# through tinyusdz's render scene, which must hold a mesh for every Mesh prim of the layer.
add_test(NAME usd_tinyusdz_all_groups
         COMMAND ${SGV_NODE_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/js/usd_all_groups.mjs $<TARGET_FILE:sgv>
                 ${_usd_dir}/groups)
set_tests_properties(usd_tinyusdz_all_groups PROPERTIES TIMEOUT 900 LABELS tools)
add_test(NAME usd_tinyusdz_render_spread
         COMMAND ${SGV_NODE_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/js/usd_all_groups.mjs $<TARGET_FILE:sgv>
                 ${_usd_dir}/spread --render --groups 1,2,4,14,19,62,76,92,136,146,152,167,176,186,191,198,212,227,230)
set_tests_properties(usd_tinyusdz_render_spread PROPERTIES TIMEOUT 900 LABELS tools)
