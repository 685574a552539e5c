# The project stands on its own: the committed viewer bundle is what tools/bundle_viewer.sh builds from the pinned
# npm packages (byte for byte), and a plain CMake build of a copy of the sources, on a PATH without node, builds
# sgv and writes every format.
set(_bundle_dir ${CMAKE_CURRENT_BINARY_DIR}/viewer_bundle)
add_test(NAME viewer_bundle_build
         COMMAND ${CMAKE_COMMAND} -E env PATH=$ENV{PATH} bash ${PROJECT_SOURCE_DIR}/tools/bundle_viewer.sh ${_bundle_dir})
set_tests_properties(viewer_bundle_build PROPERTIES FIXTURES_SETUP viewer_bundle LABELS tools)
foreach(_f viewer.js viewer.css draco_wasm_wrapper.js draco_decoder.wasm)
  add_test(NAME viewer_bundle_committed_${_f}
           COMMAND ${CMAKE_COMMAND} -E compare_files ${_bundle_dir}/${_f} ${PROJECT_SOURCE_DIR}/exporters/html/bundle/${_f})
  set_tests_properties(viewer_bundle_committed_${_f} PROPERTIES FIXTURES_REQUIRED viewer_bundle LABELS tools)
endforeach()

add_test(NAME plain_build_without_node
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/plain_build.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/plain_build)
set_tests_properties(plain_build_without_node PROPERTIES LABELS tools TIMEOUT 2400)
