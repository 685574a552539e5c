# Subperiodic groups through `sgv export` (docs/subperiodic.md): a spread of layer groups (graphene's
# p 6/m m m No. 80, MoS2's p -6 m 2 No. 78), rod groups (a 4_1 rod, No. 24) and all seven friezes, as .glb
# for the Khronos validator and Blender 3.4, as .usda/.usdz for tinyusdz, and three pages in Chromium.
set(SGV_SUBPERIODIC ${PROJECT_BINARY_DIR}/test-subperiodic)
set(_sub_export bash ${SGV_EXPORT_GROUPS} $<TARGET_FILE:sgv>)
set(_sub_groups L1 L11 L48 L64 L72 L78 L80 R1 R10 R24 R42 R75 F1 F2 F3 F4 F5 F6 F7)
add_test(NAME subperiodic_write_glb COMMAND ${_sub_export} ${SGV_SUBPERIODIC}/glb glb -- ${_sub_groups})
add_test(NAME subperiodic_write_usda COMMAND ${_sub_export} ${SGV_SUBPERIODIC}/usda usda -- ${_sub_groups})
add_test(NAME subperiodic_write_usdz COMMAND ${_sub_export} ${SGV_SUBPERIODIC}/usdz usdz -- L80 R24 F7)
add_test(NAME subperiodic_write_html COMMAND ${_sub_export} ${SGV_SUBPERIODIC}/html html -- L80 R24 F7)
set_tests_properties(subperiodic_write_glb PROPERTIES FIXTURES_SETUP subperiodic_glb LABELS tools)
set_tests_properties(subperiodic_write_usda subperiodic_write_usdz PROPERTIES FIXTURES_SETUP subperiodic_usd LABELS tools)
set_tests_properties(subperiodic_write_html PROPERTIES FIXTURES_SETUP subperiodic_html LABELS html)

add_test(NAME subperiodic_validator COMMAND ${SGV_NODE} ${SGV_JS}/validate.mjs --dir ${SGV_SUBPERIODIC}/glb)
add_test(NAME subperiodic_blender
         COMMAND ${SGV_BLENDER} -b --factory-startup -noaudio
                 --python ${PROJECT_SOURCE_DIR}/tests/tools/blender_import.py -- --max-checks 12
                 ${SGV_SUBPERIODIC}/glb/L78.glb ${SGV_SUBPERIODIC}/glb/L80.glb ${SGV_SUBPERIODIC}/glb/R24.glb
                 ${SGV_SUBPERIODIC}/glb/R75.glb ${SGV_SUBPERIODIC}/glb/F7.glb)
set_tests_properties(subperiodic_validator subperiodic_blender PROPERTIES FIXTURES_REQUIRED subperiodic_glb
                     LABELS tools TIMEOUT 900 ENVIRONMENT "NODE_PATH=${SGV_NODE_MODULES}")
add_test(NAME subperiodic_tinyusdz
         COMMAND ${SGV_NODE} ${PROJECT_SOURCE_DIR}/tests/js/usd_parse.mjs --min-meshes 5 ${SGV_SUBPERIODIC}/usda
                 ${SGV_SUBPERIODIC}/usdz)
set_tests_properties(subperiodic_tinyusdz PROPERTIES FIXTURES_REQUIRED subperiodic_usd LABELS tools TIMEOUT 600)

# p 6/m m m has 24 operations, p 4_1 and p 2 m g 4 each.
foreach(page L80:24 R24:4 F7:4)
  string(REPLACE ":" ";" _p ${page})
  list(GET _p 0 _g)
  list(GET _p 1 _ops)
  add_test(NAME html_browser_subperiodic_${_g}
           COMMAND ${SGV_NODE} ${_html_check} --artifacts ${SGV_HTML_ARTIFACTS} --expect-ops ${_ops}
                   ${SGV_SUBPERIODIC}/html/${_g}.html)
  set_tests_properties(html_browser_subperiodic_${_g} PROPERTIES FIXTURES_REQUIRED subperiodic_html LABELS html
                       TIMEOUT 900 RUN_SERIAL ON)
endforeach()

# A monolayer CIF drawn with its layer group (`sgv export --cif F --layer`): graphene, p 6/m m m, structure
# animated, for the Khronos validator.
set(_layer_cif_glb ${SGV_SUBPERIODIC}/graphene-layer.glb)
add_test(NAME subperiodic_layer_cif_write
         COMMAND sh -c "mkdir -p '${SGV_SUBPERIODIC}' && rm -f '${_layer_cif_glb}' && '$<TARGET_FILE:sgv>' export \
--cif '${SGV_TEST_DATA}/layers/standata/graphene-2dm-3993.cif' --layer --animate structure -o '${_layer_cif_glb}'")
set_tests_properties(subperiodic_layer_cif_write PROPERTIES FIXTURES_SETUP subperiodic_layer_cif LABELS tools)
add_test(NAME subperiodic_layer_cif_validator COMMAND ${SGV_NODE} ${SGV_JS}/validate.mjs ${_layer_cif_glb})
set_tests_properties(subperiodic_layer_cif_validator PROPERTIES FIXTURES_REQUIRED subperiodic_layer_cif
                     LABELS tools TIMEOUT 600 ENVIRONMENT "NODE_PATH=${SGV_NODE_MODULES}")

# Monolayers drawn with their layer groups from files, for Blender 3.4 and Chromium: MoS2 (p -6 m 2) from its CIF
# and graphene (p 6/m m m) from its POSCAR as .glb, graphene from its CIF as a page (24 operations).
set(_layer_mos2_glb ${SGV_SUBPERIODIC}/mos2-layer.glb)
set(_layer_poscar_glb ${SGV_SUBPERIODIC}/graphene-poscar-layer.glb)
set(_layer_cif_html ${SGV_SUBPERIODIC}/graphene-layer.html)
add_test(NAME subperiodic_layer_file_write
         COMMAND sh -c "mkdir -p '${SGV_SUBPERIODIC}' && rm -f '${_layer_mos2_glb}' '${_layer_poscar_glb}' \
'${_layer_cif_html}' && '$<TARGET_FILE:sgv>' export --cif '${SGV_TEST_DATA}/layers/standata/MoS2-2dm-3150.cif' \
--layer -o '${_layer_mos2_glb}' && '$<TARGET_FILE:sgv>' export --poscar \
'${SGV_TEST_DATA}/poscar/standata/graphene-2dm-3993.poscar' --layer -o '${_layer_poscar_glb}' && \
'$<TARGET_FILE:sgv>' export --cif '${SGV_TEST_DATA}/layers/standata/graphene-2dm-3993.cif' --layer \
-o '${_layer_cif_html}'")
set_tests_properties(subperiodic_layer_file_write PROPERTIES FIXTURES_SETUP subperiodic_layer_file LABELS tools)
add_test(NAME subperiodic_layer_file_validator
         COMMAND ${SGV_NODE} ${SGV_JS}/validate.mjs ${_layer_mos2_glb} ${_layer_poscar_glb})
add_test(NAME subperiodic_layer_file_blender
         COMMAND ${SGV_BLENDER} -b --factory-startup -noaudio --python-exit-code 1
                 --python ${PROJECT_SOURCE_DIR}/tests/tools/blender_import.py -- ${_layer_mos2_glb}
                 ${_layer_poscar_glb})
set_tests_properties(subperiodic_layer_file_validator subperiodic_layer_file_blender PROPERTIES
                     FIXTURES_REQUIRED subperiodic_layer_file LABELS tools TIMEOUT 900
                     ENVIRONMENT "NODE_PATH=${SGV_NODE_MODULES}")
add_test(NAME html_browser_subperiodic_layer_cif
         COMMAND ${SGV_NODE} ${_html_check} --artifacts ${SGV_HTML_ARTIFACTS} --expect-ops 24 ${_layer_cif_html})
set_tests_properties(html_browser_subperiodic_layer_cif PROPERTIES FIXTURES_REQUIRED subperiodic_layer_file
                     LABELS html TIMEOUT 900 RUN_SERIAL ON)
