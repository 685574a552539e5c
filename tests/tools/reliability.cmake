# Reliability: the unit tests again under AddressSanitizer + UndefinedBehaviorSanitizer, and a bounded
# libFuzzer run of every harness (-close_fd_mask=3: the harness's own stdout/stderr are closed, libFuzzer's and
# the sanitizers' reports still print). scripts/test.sh builds build-asan/ and build-fuzz/ before running CTest; a
# missing build makes these tests fail, never skip.
set(_asan_dir ${PROJECT_SOURCE_DIR}/build-asan)
set(_fuzz_dir ${PROJECT_SOURCE_DIR}/build-fuzz)
add_test(NAME asan.unit_tests
         COMMAND ${CMAKE_CTEST_COMMAND} --test-dir ${_asan_dir} --output-on-failure --no-tests=error
                 -L "^(ga|symmetry|structure|scene|exporters|cli)$")
set_tests_properties(asan.unit_tests PROPERTIES LABELS sanitizer TIMEOUT 1800)

set(SGV_FUZZ_SECONDS 60 CACHE STRING "seconds each fuzz harness runs under CTest")
file(GLOB _fuzz_src CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_*.cpp)
foreach(src ${_fuzz_src})
  get_filename_component(t ${src} NAME_WE)
  string(REPLACE "fuzz_" "" name ${t})
  set(_corpus ${CMAKE_BINARY_DIR}/fuzz-corpus/${name})
  add_test(NAME fuzz.${name}
           COMMAND sh -c "mkdir -p '${_corpus}' '${CMAKE_BINARY_DIR}/fuzz-artifacts' && cp ${PROJECT_SOURCE_DIR}/tests/fuzz/${name}/corpus/* '${_corpus}/' && '${_fuzz_dir}/${t}' -max_total_time=${SGV_FUZZ_SECONDS} -max_len=100000 -timeout=20 -rss_limit_mb=4096 -close_fd_mask=3 -artifact_prefix='${CMAKE_BINARY_DIR}/fuzz-artifacts/${name}-' '${_corpus}'")
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 600)
endforeach()
