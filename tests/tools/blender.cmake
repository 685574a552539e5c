# Blender workflow: the add-on and the figure script, run in Debian's Blender headless.
# A missing Blender makes these tests fail (scripts/install-deps.sh installs it); they never skip.
find_program(SGV_BLENDER blender)
if(NOT SGV_BLENDER)
  set(SGV_BLENDER blender-not-found)
endif()
set(_bl_dir ${CMAKE_BINARY_DIR}/test-artifacts/blender)
set(_bl ${SGV_BLENDER} -b --factory-startup -noaudio --python-exit-code 1 --python)

add_test(NAME blender.export_fixtures
         COMMAND sh -c "mkdir -p '${_bl_dir}' && '$<TARGET_FILE:sgv>' export 227 -o '${_bl_dir}/diamond.glb' && '$<TARGET_FILE:sgv>' export 14 -o '${_bl_dir}/p21c.glb' && '$<TARGET_FILE:sgv>' export 152 -o '${_bl_dir}/p3121.glb' && '$<TARGET_FILE:sgv>' export 227 --layers +wyckoff -o '${_bl_dir}/diamond-wyckoff.glb' && '$<TARGET_FILE:sgv>' export 14 --layers +wyckoff -o '${_bl_dir}/p21c-wyckoff.glb' && '$<TARGET_FILE:sgv>' export --cif '${SGV_TEST_DATA}/cifs-wild/dans_diffraction/LaMnO3.mcif' -o '${_bl_dir}/lamno3.glb'")
set_tests_properties(blender.export_fixtures PROPERTIES FIXTURES_SETUP sgv_blender_files LABELS blender)

# diamond-wyckoff: 3500 animated objects (192 copies per collapse), 2 operations and 2 collapses (6 take 20 min)
# lamno3: a magnetic CIF (Pn'ma'): the primes in the list and the moment flip when played (docs/magnetic.md)
foreach(f diamond:6 p21c:6 p3121:6 diamond-wyckoff:2 p21c-wyckoff:6 lamno3:8)
  string(REPLACE ":" ";" _fn ${f})
  list(GET _fn 0 f)
  list(GET _fn 1 _n)
  add_test(NAME blender.addon_play_${f}
           COMMAND ${_bl} ${PROJECT_SOURCE_DIR}/tests/tools/blender_addon_check.py --
                   ${PROJECT_SOURCE_DIR}/tools/blender/sgv_blender.py ${_bl_dir}/${f}.glb ${_n})
  set_tests_properties(blender.addon_play_${f} PROPERTIES FIXTURES_REQUIRED sgv_blender_files LABELS blender
                       PASS_REGULAR_EXPRESSION "blender_addon_check: OK" FAIL_REGULAR_EXPRESSION "FAIL|Traceback")
endforeach()

# The same magnetic check expecting no reversal must find a wrong moment arrow.
add_test(NAME blender.addon_lamno3_no_reversal_fails
         COMMAND ${_bl} ${PROJECT_SOURCE_DIR}/tests/tools/blender_addon_check.py --
                 ${PROJECT_SOURCE_DIR}/tools/blender/sgv_blender.py ${_bl_dir}/lamno3.glb 8 no-reversal)
set_tests_properties(blender.addon_lamno3_no_reversal_fails PROPERTIES FIXTURES_REQUIRED sgv_blender_files
                     LABELS blender PASS_REGULAR_EXPRESSION "FAIL: .*time reversal 1.*: moment arrow .* ends as")

add_test(NAME blender.figures_render
         COMMAND ${_bl} ${PROJECT_SOURCE_DIR}/tools/blender/sgv_figures.py -- ${_bl_dir}/diamond.glb
                 ${_bl_dir}/figures --size 400)
set_tests_properties(blender.figures_render PROPERTIES FIXTURES_REQUIRED sgv_blender_files
                     FIXTURES_SETUP sgv_blender_figures LABELS blender FAIL_REGULAR_EXPRESSION "error:|Traceback")
add_test(NAME blender.figures_not_blank
         COMMAND ${_bl} ${PROJECT_SOURCE_DIR}/tests/tools/blender_figures_check.py -- ${_bl_dir}/figures)
set_tests_properties(blender.figures_not_blank PROPERTIES FIXTURES_REQUIRED sgv_blender_figures LABELS blender
                     FAIL_REGULAR_EXPRESSION "FAIL|Traceback")
