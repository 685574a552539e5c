// One self-contained HTML page for a GLB: the model (base64), the three.js viewer and, when the model uses
// KHR_draco_mesh_compression, the Draco decoder, all inside the page. It works offline from file:// and from
// any static server; no request leaves the page (its Content-Security-Policy forbids it). Knows no
// crystallography: the header and the lists come from the GLB's JSON (scenes[0].extras.sgv, animations,
// top-level nodes) or from the options. What the page reads is described in docs/embedding.md.
#pragma once
#include <cstdint>
#include <span>
#include <string>

namespace sgv::exporters {

struct HtmlOptions {
  std::string title;  // the page's heading and <title>; empty: scenes[0].extras.sgv.hm, else the scene's name
  std::string subtitle;  // a line under the heading (e.g. the structure's name or formula); may be empty
  // An SVG document shown beside the 3D view (viewer/diagram.js links its data-sgv-* symbols to the scene's
  // elements and animations); empty: none.
  std::string diagram_svg;
};

// Throws std::invalid_argument when `glb` is not a binary glTF 2.0 file with a JSON chunk, or when
// `diagram_svg` could end the <script> block that carries it.
std::string to_html(std::span<const std::uint8_t> glb, const HtmlOptions& options = {});

}  // namespace sgv::exporters
