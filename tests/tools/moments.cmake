# Magnetic structures with their moments (docs/magnetic.md): four MAGNDATA structures as Dans_Diffraction ships
# them (tests/data/cifs-wild/dans_diffraction/), exported with the `moments` layer; the Khronos validator (0
# errors, 0 warnings), three.js (the flip contract: every moment arrow ends as theta det(W) W m of its start)
# and Blender (the same after import, primed operations included).
set(_mom_out ${PROJECT_BINARY_DIR}/test-moments)
set(_mom_dir ${SGV_TEST_DATA}/cifs-wild/dans_diffraction)
add_test(NAME moments_write
         COMMAND sh -c "rm -rf '${_mom_out}' && mkdir -p '${_mom_out}' && \
'$<TARGET_FILE:sgv>' export --cif '${_mom_dir}/LaMnO3.mcif' -o '${_mom_out}/LaMnO3.glb' && \
'$<TARGET_FILE:sgv>' export --cif \"${_mom_dir}/Sr3LiRuO6_C2'c'.mcif\" -o '${_mom_out}/Sr3LiRuO6.glb' && \
'$<TARGET_FILE:sgv>' export --cif '${_mom_dir}/Ca3CoMnO6.mcif' -o '${_mom_out}/Ca3CoMnO6.glb' && \
'$<TARGET_FILE:sgv>' export --cif '${_mom_dir}/LaMnO3.mcif' --animate structure -o '${_mom_out}/LaMnO3-structure.glb'")
set_tests_properties(moments_write PROPERTIES FIXTURES_SETUP moments LABELS tools)
set(_mom_files ${_mom_out}/LaMnO3.glb ${_mom_out}/Sr3LiRuO6.glb ${_mom_out}/Ca3CoMnO6.glb
               ${_mom_out}/LaMnO3-structure.glb)
add_test(NAME moments_validator COMMAND ${SGV_NODE} ${PROJECT_SOURCE_DIR}/tests/js/validate.mjs ${_mom_files})
add_test(NAME moments_three COMMAND ${SGV_NODE} ${PROJECT_SOURCE_DIR}/tests/js/three_check.mjs ${_mom_files})
add_test(NAME moments_blender
         COMMAND ${SGV_BLENDER} -b --factory-startup -noaudio --python-exit-code 1
                 --python ${PROJECT_SOURCE_DIR}/tests/tools/blender_import.py -- ${_mom_out}/LaMnO3.glb
                 ${_mom_out}/Sr3LiRuO6.glb)
set_tests_properties(moments_validator moments_three moments_blender PROPERTIES
                     FIXTURES_REQUIRED moments LABELS tools TIMEOUT 600
                     ENVIRONMENT "NODE_PATH=${SGV_NODE_MODULES}")
