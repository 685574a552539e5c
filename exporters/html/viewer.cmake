# The HTML exporter's viewer (exporters/html/viewer/): main.js and three.js bundled by esbuild into one
# minified file, embedded with the page template, the style sheet and three's Draco decoder into
# sgv_exporters as a generated .cpp. build/sgv then writes pages with no run-time dependency on node_modules.
# Included from the top CMakeLists.txt (a custom command's output must be added in the target's directory).
find_program(SGV_NODE node)
set(SGV_NODE_MODULES ${PROJECT_SOURCE_DIR}/node_modules)
set(SGV_ESBUILD ${SGV_NODE_MODULES}/esbuild/bin/esbuild)
set(_sgv_draco ${SGV_NODE_MODULES}/three/examples/jsm/libs/draco/gltf)
if(NOT SGV_NODE OR NOT EXISTS ${SGV_ESBUILD} OR NOT EXISTS ${SGV_NODE_MODULES}/three/package.json
   OR NOT EXISTS ${_sgv_draco}/draco_decoder.wasm)
  message(FATAL_ERROR
    "sgv: the HTML viewer is bundled at build time with node and the npm packages esbuild and three "
    "(pinned in package.json), and they are missing (node: '${SGV_NODE}', esbuild: ${SGV_ESBUILD}, "
    "three: ${SGV_NODE_MODULES}/three). Run: bash scripts/install-deps.sh")
endif()

set(_sgv_viewer ${PROJECT_SOURCE_DIR}/exporters/html/viewer)
set(_sgv_gen ${PROJECT_BINARY_DIR}/generated/html)
file(GLOB _sgv_viewer_src CONFIGURE_DEPENDS ${_sgv_viewer}/*.js)
add_custom_command(
  OUTPUT ${_sgv_gen}/viewer.js ${_sgv_gen}/viewer.css
  COMMAND ${SGV_ESBUILD} ${_sgv_viewer}/main.js --bundle --minify --format=iife --target=es2020
          --log-level=warning --outfile=${_sgv_gen}/viewer.js
  COMMAND ${SGV_ESBUILD} ${_sgv_viewer}/style.css --minify --log-level=warning --outfile=${_sgv_gen}/viewer.css
  DEPENDS ${_sgv_viewer_src} ${_sgv_viewer}/style.css ${SGV_NODE_MODULES}/three/package.json
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "Bundling the HTML viewer (three.js) with esbuild"
  VERBATIM)
add_custom_command(
  OUTPUT ${_sgv_gen}/html_assets.cpp
  COMMAND ${SGV_NODE} ${PROJECT_SOURCE_DIR}/exporters/html/embed_assets.mjs ${_sgv_gen}/html_assets.cpp
          page_html=${_sgv_viewer}/page.html:text
          viewer_css=${_sgv_gen}/viewer.css:inline
          viewer_js=${_sgv_gen}/viewer.js:inline
          draco_wrapper_b64=${_sgv_draco}/draco_wasm_wrapper.js:base64
          draco_wasm_b64=${_sgv_draco}/draco_decoder.wasm:base64
  DEPENDS ${PROJECT_SOURCE_DIR}/exporters/html/embed_assets.mjs ${_sgv_viewer}/page.html
          ${_sgv_gen}/viewer.js ${_sgv_gen}/viewer.css
          ${_sgv_draco}/draco_wasm_wrapper.js ${_sgv_draco}/draco_decoder.wasm
  COMMENT "Embedding the HTML viewer into sgv_exporters"
  VERBATIM)
target_sources(sgv_exporters PRIVATE ${_sgv_gen}/html_assets.cpp)
