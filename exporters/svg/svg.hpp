// A scene::Diagram as one SVG document: pure vector output with a viewBox, text as <text>, every item a <g>
// carrying its data attributes (data-sgv-NAME), paints as CSS classes with a light and a dark variant
// (class "sgv-dark" on the root, or the reader's prefers-color-scheme when the root has neither "sgv-light"
// nor "sgv-dark"). Knows no crystallography: what is drawn and what the attributes say come from the diagram.
#pragma once
#include <string>

#include "sgv/scene/diagram.hpp"

namespace sgv::exporters {

struct SvgOptions {
  std::string theme;  // "", "light" or "dark": the root's class ("" follows prefers-color-scheme)
};

std::string to_svg(const scene::Diagram& diagram, const SvgOptions& options = {});
void write_svg(const scene::Diagram& diagram, const std::string& path, const SvgOptions& options = {});

}  // namespace sgv::exporters
