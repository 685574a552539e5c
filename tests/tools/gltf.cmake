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

# Real scenes: `sgv export` of space groups (standard settings, default options).
set(SGV_EXPORT_GROUPS ${CMAKE_CURRENT_LIST_DIR}/export_groups.sh)
set(SGV_GLTF_GROUPS ${PROJECT_BINARY_DIR}/test-gltf-groups)
set(SGV_GLTF_SPREAD 1 2 4 14 15 19 62 70 88 141 148 166 167 176 194 205 227 230)  # every crystal system
add_test(NAME gltf_groups_write_default
         COMMAND bash ${SGV_EXPORT_GROUPS} $<TARGET_FILE:sgv> ${SGV_GLTF_GROUPS}/default glb -- all)
add_test(NAME gltf_groups_write_web
         COMMAND bash ${SGV_EXPORT_GROUPS} $<TARGET_FILE:sgv> ${SGV_GLTF_GROUPS}/web glb --profile web -- ${SGV_GLTF_SPREAD})
add_test(NAME gltf_groups_write_text
         COMMAND bash ${SGV_EXPORT_GROUPS} $<TARGET_FILE:sgv> ${SGV_GLTF_GROUPS}/text gltf -- 62 227)
set_tests_properties(gltf_groups_write_default gltf_groups_write_web gltf_groups_write_text PROPERTIES FIXTURES_SETUP gltf_groups
                     LABELS tools)

# All 230 groups in the default profile, 0 errors and 0 warnings (one Node process).
add_test(NAME gltf_groups_validator_all COMMAND ${SGV_NODE} ${SGV_JS}/validate.mjs --dir ${SGV_GLTF_GROUPS}/default
                                                 --dir ${SGV_GLTF_GROUPS}/text)
# The web-profile sample: validator, Draco decoded and compared with the default export's meshes.
set(_web)
set(_default)
foreach(n ${SGV_GLTF_SPREAD})
  list(APPEND _web ${SGV_GLTF_GROUPS}/web/${n}.glb)
  list(APPEND _default ${SGV_GLTF_GROUPS}/default/${n}.glb)
endforeach()
add_test(NAME gltf_groups_validator_web
         COMMAND ${SGV_NODE} ${SGV_JS}/validate.mjs --source ${SGV_GLTF_GROUPS}/default ${_web})
# three.js: every clip by name, each clip's moving nodes end at G * start; web files draw what the default ones do.
add_test(NAME gltf_groups_three_default COMMAND ${SGV_NODE} ${SGV_JS}/three_check.mjs ${_default}
                                                 ${SGV_GLTF_GROUPS}/text/227.gltf)
add_test(NAME gltf_groups_three_web
         COMMAND ${SGV_NODE} ${SGV_JS}/three_check.mjs --same-as ${SGV_GLTF_GROUPS}/default ${_web})
# Debian's Blender 3.4: imports, one action per animated node of each animation, contract at the last frame.
add_test(NAME gltf_groups_blender
         COMMAND ${SGV_BLENDER} -b --factory-startup -noaudio
                 --python ${PROJECT_SOURCE_DIR}/tests/tools/blender_import.py -- --max-checks 6
                 ${SGV_GLTF_GROUPS}/default/14.glb ${SGV_GLTF_GROUPS}/default/166.glb
                 ${SGV_GLTF_GROUPS}/default/227.glb)
set_tests_properties(gltf_groups_validator_all gltf_groups_validator_web gltf_groups_three_default
                     gltf_groups_three_web gltf_groups_blender PROPERTIES
                     FIXTURES_REQUIRED gltf_groups LABELS tools TIMEOUT 600)

# The web profile against `gltf-transform draco` of the default file, for Fd-3m and a large CIF structure
# (docs/performance.md compares their sizes): both decoded by three.js (Draco through draco3d) draw the same
# copies of the same meshes, world-space bounding boxes within 1e-3 (the quantisation error); the web files
# also against the default ones, and through the Khronos validator.
set(SGV_GLTF_VS_GT ${PROJECT_BINARY_DIR}/test-gltf-vs-gltf-transform)
add_test(NAME gltf_web_vs_gltf_transform_write
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/web_vs_gltf_transform.sh $<TARGET_FILE:sgv> ${SGV_NODE}
                 ${SGV_NODE_MODULES}/@gltf-transform/cli/bin/cli.js ${SGV_GLTF_VS_GT}
                 ${PROJECT_SOURCE_DIR}/tests/data/cifs-wild/dans_diffraction/Sr3LiRuO6.cif)
set_tests_properties(gltf_web_vs_gltf_transform_write PROPERTIES FIXTURES_SETUP gltf_vs_gt LABELS tools
                     TIMEOUT 600)
add_test(NAME gltf_web_vs_gltf_transform_three
         COMMAND ${SGV_NODE} ${SGV_JS}/three_check.mjs --same-as ${SGV_GLTF_VS_GT}/gltf-transform
                 ${SGV_GLTF_VS_GT}/web/fd3m.glb ${SGV_GLTF_VS_GT}/web/structure.glb)
add_test(NAME gltf_web_vs_default_three
         COMMAND ${SGV_NODE} ${SGV_JS}/three_check.mjs --same-as ${SGV_GLTF_VS_GT}/default
                 ${SGV_GLTF_VS_GT}/web/fd3m.glb ${SGV_GLTF_VS_GT}/web/structure.glb)
add_test(NAME gltf_web_vs_gltf_transform_validator
         COMMAND ${SGV_NODE} ${SGV_JS}/validate.mjs --source ${SGV_GLTF_VS_GT}/default
                 ${SGV_GLTF_VS_GT}/web/fd3m.glb ${SGV_GLTF_VS_GT}/web/structure.glb)
set_tests_properties(gltf_web_vs_gltf_transform_three gltf_web_vs_default_three
                     gltf_web_vs_gltf_transform_validator PROPERTIES
                     FIXTURES_REQUIRED gltf_vs_gt LABELS tools TIMEOUT 600
                     ENVIRONMENT "NODE_PATH=${SGV_NODE_MODULES}")

# The wyckoff layer (docs/wyckoff.md): Fd-3m (8 special positions, 192 copies collapsing) and P2_1/c (4) with
# their loci and collapse animations; the validator, three.js and Blender (the collapses at the last frame).
set(SGV_GLTF_WYCKOFF ${PROJECT_BINARY_DIR}/test-gltf-wyckoff)
add_test(NAME gltf_wyckoff_write
         COMMAND bash ${SGV_EXPORT_GROUPS} $<TARGET_FILE:sgv> ${SGV_GLTF_WYCKOFF} glb --layers +wyckoff -- 14 227)
set_tests_properties(gltf_wyckoff_write PROPERTIES FIXTURES_SETUP gltf_wyckoff LABELS tools)
add_test(NAME gltf_wyckoff_validator COMMAND ${SGV_NODE} ${SGV_JS}/validate.mjs --dir ${SGV_GLTF_WYCKOFF})
add_test(NAME gltf_wyckoff_three COMMAND ${SGV_NODE} ${SGV_JS}/three_check.mjs ${SGV_GLTF_WYCKOFF}/14.glb
                                          ${SGV_GLTF_WYCKOFF}/227.glb)
add_test(NAME gltf_wyckoff_blender
         COMMAND ${SGV_BLENDER} -b --factory-startup -noaudio
                 --python ${PROJECT_SOURCE_DIR}/tests/tools/blender_import.py -- --max-checks 12
                 ${SGV_GLTF_WYCKOFF}/14.glb ${SGV_GLTF_WYCKOFF}/227.glb)
set_tests_properties(gltf_wyckoff_validator gltf_wyckoff_three gltf_wyckoff_blender PROPERTIES
                     FIXTURES_REQUIRED gltf_wyckoff LABELS tools TIMEOUT 600
                     ENVIRONMENT "NODE_PATH=${SGV_NODE_MODULES}")

# A supercell of rock salt in the web profile (atoms as compact float offsets, EXT_mesh_gpu_instancing): the
# validator, and three.js's GLTFLoader with Draco (the drawn copies).
set(SGV_GLTF_SUPERCELL ${PROJECT_BINARY_DIR}/test-gltf-supercell)
add_test(NAME gltf_supercell_write
         COMMAND sh -c "mkdir -p '${SGV_GLTF_SUPERCELL}' && '$<TARGET_FILE:sgv>' export --cif '${SGV_TEST_DATA}/cifs/NaCl_halite_COD1000041.cif' --cells 12,10,8 --layers atoms --profile web -o '${SGV_GLTF_SUPERCELL}/nacl-12x10x8-web.glb'")
set_tests_properties(gltf_supercell_write PROPERTIES FIXTURES_SETUP gltf_supercell LABELS tools)
add_test(NAME gltf_supercell_validator COMMAND ${SGV_NODE} ${SGV_JS}/validate.mjs --dir ${SGV_GLTF_SUPERCELL})
add_test(NAME gltf_supercell_three
         COMMAND ${SGV_NODE} ${SGV_JS}/three_check.mjs ${SGV_GLTF_SUPERCELL}/nacl-12x10x8-web.glb)
set_tests_properties(gltf_supercell_validator gltf_supercell_three PROPERTIES
                     FIXTURES_REQUIRED gltf_supercell LABELS tools TIMEOUT 600
                     ENVIRONMENT "NODE_PATH=${SGV_NODE_MODULES}")
