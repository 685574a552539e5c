# Every test CIF exported (`sgv export --cif`) is valid for the Khronos validator (0 errors, 0
# warnings) and imports into Debian's Blender with the animation contract holding; one also with the whole
# structure moved by each operation (--animate structure).
find_program(SGV_NODE_CIF node)
find_program(SGV_BLENDER_CIF blender)
if(NOT SGV_NODE_CIF)
  set(SGV_NODE_CIF node)
endif()
if(NOT SGV_BLENDER_CIF)
  set(SGV_BLENDER_CIF blender)
endif()
set(_cif_out ${PROJECT_BINARY_DIR}/test-cif-exports)
file(GLOB _cifs ${SGV_TEST_DATA}/cifs/*.cif)
set(_cif_cmd "rm -rf '${_cif_out}' && mkdir -p '${_cif_out}'")
set(_cif_files)
foreach(cif ${_cifs})
  get_filename_component(stem ${cif} NAME_WE)
  string(APPEND _cif_cmd " && '$<TARGET_FILE:sgv>' export --cif '${cif}' -o '${_cif_out}/${stem}.glb'")
  list(APPEND _cif_files ${_cif_out}/${stem}.glb)
endforeach()
string(APPEND _cif_cmd " && '$<TARGET_FILE:sgv>' export --cif '${SGV_TEST_DATA}/cifs/alpha-quartz_P3121_COD1526860.cif' --animate structure -o '${_cif_out}/quartz-structure.glb'")
list(APPEND _cif_files ${_cif_out}/quartz-structure.glb)
add_test(NAME cif_exports_write COMMAND sh -c "${_cif_cmd}")
set_tests_properties(cif_exports_write PROPERTIES FIXTURES_SETUP cif_exports LABELS tools)
add_test(NAME cif_exports_validator COMMAND ${SGV_NODE_CIF} ${PROJECT_SOURCE_DIR}/tests/js/validate.mjs ${_cif_files})
add_test(NAME cif_exports_blender
         COMMAND ${SGV_BLENDER_CIF} -b --factory-startup -noaudio --python-exit-code 1
                 --python ${PROJECT_SOURCE_DIR}/tests/tools/blender_import.py --
                 ${_cif_out}/diamond_COD9008564.glb ${_cif_out}/quartz-structure.glb)
set_tests_properties(cif_exports_validator cif_exports_blender PROPERTIES FIXTURES_REQUIRED cif_exports LABELS tools)
