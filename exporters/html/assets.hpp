// The page viewer's files, embedded into the binary at build time: tools/embed_files.cpp writes
// build/generated/html/html_assets.cpp from the committed bundle (exporters/html/viewer.cmake). to_html
// (html.hpp) puts them in pages.
#pragma once
#include <string_view>

namespace sgv::exporters::html_assets {

extern const std::string_view page_html;   // viewer/page.html, with @SGV_...@ placeholders
extern const std::string_view viewer_css;  // bundle/viewer.css (viewer/style.css, minified)
extern const std::string_view viewer_js;   // bundle/viewer.js (viewer/main.js + three.js, bundled, minified)
extern const std::string_view
    draco_wrapper_b64;  // bundle/: three/examples/jsm/libs/draco/gltf/draco_wasm_wrapper.js
extern const std::string_view
    draco_wasm_b64;  // bundle/: three/examples/jsm/libs/draco/gltf/draco_decoder.wasm

}  // namespace sgv::exporters::html_assets
