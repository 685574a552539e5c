# The HTML exporter's viewer: the committed bundle in exporters/html/bundle/ (main.js and three.js bundled and
# minified by esbuild, the style sheet, three's Draco decoder; rebuilt by tools/bundle_viewer.sh and checked byte
# for byte by the test viewer_bundle_committed) and the page template, embedded into sgv_exporters as a generated
# .cpp by a small host tool. A plain CMake build needs no node and no npm packages.
# Included from the top CMakeLists.txt (a custom command's output must be added in the target's directory).
add_executable(sgv_embed_files ${PROJECT_SOURCE_DIR}/tools/embed_files.cpp)
set_target_properties(sgv_embed_files PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tools)

set(_sgv_bundle ${PROJECT_SOURCE_DIR}/exporters/html/bundle)
set(_sgv_page ${PROJECT_SOURCE_DIR}/exporters/html/viewer/page.html)
set(_sgv_gen ${PROJECT_BINARY_DIR}/generated/html)
add_custom_command(
  OUTPUT ${_sgv_gen}/html_assets.cpp
  COMMAND sgv_embed_files ${_sgv_gen}/html_assets.cpp
          page_html=${_sgv_page}:text
          viewer_css=${_sgv_bundle}/viewer.css:inline
          viewer_js=${_sgv_bundle}/viewer.js:inline
          draco_wrapper_b64=${_sgv_bundle}/draco_wasm_wrapper.js:base64
          draco_wasm_b64=${_sgv_bundle}/draco_decoder.wasm:base64
  DEPENDS sgv_embed_files ${_sgv_page} ${_sgv_bundle}/viewer.css ${_sgv_bundle}/viewer.js
          ${_sgv_bundle}/draco_wasm_wrapper.js ${_sgv_bundle}/draco_decoder.wasm
  COMMENT "Embedding the HTML viewer into sgv_exporters"
  VERBATIM)
target_sources(sgv_exporters PRIVATE ${_sgv_gen}/html_assets.cpp)
