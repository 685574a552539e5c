# glTF files checked with the real tools: the Khronos validator, three.js's GLTFLoader (both in Node) and
# Debian's Blender. Each test fails, never skips, when its tool is missing.
find_program(SGV_NODE node)
find_program(SGV_BLENDER blender)
set(SGV_NODE_MODULES ${PROJECT_SOURCE_DIR}/node_modules)
set(SGV_JS ${PROJECT_SOURCE_DIR}/tests/js)
if(NOT SGV_NODE)
  set(SGV_NODE node)  # the test then fails with "command not found"
endif()
if(NOT SGV_BLENDER)
  set(SGV_BLENDER blender)
endif()

# Synthetic scene in every profile (until and besides `sgv export`).
add_executable(sgv_gltf_samples ${CMAKE_CURRENT_LIST_DIR}/gltf_samples.cpp)
target_link_libraries(sgv_gltf_samples PRIVATE sgv_exporters sgv_scene)
set(SGV_GLTF_SAMPLES ${PROJECT_BINARY_DIR}/test-gltf-samples)
add_test(NAME gltf_samples_write
         COMMAND $<TARGET_FILE:sgv_gltf_samples> ${SGV_GLTF_SAMPLES})
set_tests_properties(gltf_samples_write PROPERTIES FIXTURES_SETUP gltf_samples LABELS tools)

add_test(NAME gltf_samples_validator
         COMMAND ${SGV_NODE} ${SGV_JS}/validate.mjs
                 ${SGV_GLTF_SAMPLES}/synthetic.glb ${SGV_GLTF_SAMPLES}/synthetic.gltf
                 ${SGV_GLTF_SAMPLES}/synthetic_quantize.glb
                 ${SGV_GLTF_SAMPLES}/synthetic_draco.glb ${SGV_GLTF_SAMPLES}/synthetic_instancing.glb
                 ${SGV_GLTF_SAMPLES}/synthetic_web.glb
                 --source ${SGV_GLTF_SAMPLES}/synthetic.glb)
add_test(NAME gltf_samples_three
         COMMAND ${SGV_NODE} ${SGV_JS}/three_check.mjs --same-as ${SGV_GLTF_SAMPLES}/synthetic.glb
                 ${SGV_GLTF_SAMPLES}/synthetic.glb ${SGV_GLTF_SAMPLES}/synthetic.gltf
                 ${SGV_GLTF_SAMPLES}/synthetic_quantize.glb ${SGV_GLTF_SAMPLES}/synthetic_draco.glb
                 ${SGV_GLTF_SAMPLES}/synthetic_instancing.glb ${SGV_GLTF_SAMPLES}/synthetic_web.glb)
add_test(NAME gltf_samples_blender
         COMMAND ${SGV_BLENDER} -b --factory-startup -noaudio
                 --python ${PROJECT_SOURCE_DIR}/tests/tools/blender_import.py --
                 ${SGV_GLTF_SAMPLES}/synthetic.glb ${SGV_GLTF_SAMPLES}/synthetic.gltf
                 ${SGV_GLTF_SAMPLES}/synthetic_quantize.glb)
set_tests_properties(gltf_samples_validator gltf_samples_three gltf_samples_blender PROPERTIES
                     FIXTURES_REQUIRED gltf_samples LABELS tools
                     ENVIRONMENT "NODE_PATH=${SGV_NODE_MODULES}")
