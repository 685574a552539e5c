// SVG writer for scene::Diagram (SVG 1.1, CSS classes for the paints, see svg.hpp).
#include "svg/svg.hpp"

#include <cmath>
#include <cstdio>

#include "common/markup.hpp"
#include "common/output_file.hpp"

namespace sgv::exporters {

namespace {

using scene::Paint;
using scene::Primitive;
using scene::Shape;

using common::escape;

std::string num(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", std::abs(x) < 0.005 ? 0.0 : x);
  std::string s = b;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s;
}

const char* css_class(Paint p) {
  switch (p) {
    case Paint::CellEdge:
      return "sgv-cell";
    case Paint::Mirror:
      return "sgv-m";
    case Paint::GlideDashed:
      return "sgv-glide-dashed";
    case Paint::GlideDotted:
      return "sgv-glide-dotted";
    case Paint::GlideDashDot:
      return "sgv-glide-dashdot";
    case Paint::GlideDashDotDot:
      return "sgv-glide-e";
    case Paint::GlideD:
      return "sgv-glide-d";
    case Paint::Filled:
      return "sgv-filled";
    case Paint::Open:
      return "sgv-open";
    case Paint::Thin:
      return "sgv-thin";
    case Paint::Blade:
      return "sgv-blade";
    case Paint::Label:
      return "sgv-label";
    case Paint::Title:
      return "sgv-title";
    case Paint::Atom:
      return "sgv-atom";
  }
  return "sgv-thin";
}

// Light ink on paper; the dark variant swaps ink and paper. Line styles after ITA 2016 Table 2.1.2.2.
const char* kStyle = R"(
.sgv-diagram{--ink:#000;--paper:#fff;--faint:#888}
.sgv-diagram.sgv-dark{--ink:#e8e8e8;--paper:#1b1b1b;--faint:#777}
@media (prefers-color-scheme:dark){.sgv-diagram:not(.sgv-light){--ink:#e8e8e8;--paper:#1b1b1b;--faint:#777}}
.sgv-diagram .sgv-background{fill:var(--paper)}
.sgv-diagram polyline,.sgv-diagram polygon,.sgv-diagram circle{stroke-linejoin:round}
.sgv-cell{fill:none;stroke:var(--ink);stroke-width:1}
.sgv-m{fill:none;stroke:var(--ink);stroke-width:3.2}
.sgv-glide-dashed{fill:none;stroke:var(--ink);stroke-width:1.6;stroke-dasharray:9 5}
.sgv-glide-dotted{fill:none;stroke:var(--ink);stroke-width:2;stroke-dasharray:1.5 4;stroke-linecap:round}
.sgv-glide-dashdot{fill:none;stroke:var(--ink);stroke-width:1.6;stroke-dasharray:10 4 2 4}
.sgv-glide-e{fill:none;stroke:var(--ink);stroke-width:1.6;stroke-dasharray:10 3 2 3 2 3}
.sgv-glide-d{fill:none;stroke:var(--ink);stroke-width:1.6;stroke-dasharray:10 4 2 4}
.sgv-filled{fill:var(--ink);stroke:var(--ink);stroke-width:0.8}
.sgv-open{fill:var(--paper);stroke:var(--ink);stroke-width:1.2}
.sgv-thin{fill:none;stroke:var(--ink);stroke-width:1.1}
polygon.sgv-thin{fill:var(--paper)}
circle.sgv-thin{fill:var(--paper)}
.sgv-blade{fill:none;stroke:var(--ink);stroke-width:2.2;stroke-linecap:round}
.sgv-label{fill:var(--ink);font:12px serif}
.sgv-title{fill:var(--ink);font:bold 16px sans-serif}
.sgv-heading{fill:var(--ink);font:18px serif}
.sgv-atom{stroke:var(--ink);stroke-width:0.8}
.sgv-head{fill:var(--ink);stroke:none}
.sgv-diagram .sgv-primed{--ink:#c00000}
.sgv-diagram.sgv-dark .sgv-primed{--ink:#ff6b6b}
)";

void arrow_head(std::string& out, const Primitive& p) {
  if (p.points.size() < 2) return;
  const auto& a = p.points[p.points.size() - 2];
  const auto& b = p.points.back();
  double dx = b[0] - a[0], dy = b[1] - a[1], n = std::hypot(dx, dy);
  if (n == 0) return;
  dx /= n, dy /= n;
  const double len = 9, w = 4.5;
  double bx = b[0] - dx * len, by = b[1] - dy * len;
  out += "<polygon class=\"sgv-head\" points=\"" + num(b[0]) + "," + num(b[1]) + " " + num(bx - dy * w) +
         "," + num(by + dx * w) + " ";
  out += p.half_arrow ? num(bx) + "," + num(by) : num(bx + dy * w) + "," + num(by - dx * w);
  out += "\"/>";
}

void primitive(std::string& out, const Primitive& p) {
  const std::string cls = css_class(p.paint);
  auto pts = [&] {
    std::string s;
    for (const auto& q : p.points) s += (s.empty() ? "" : " ") + num(q[0]) + "," + num(q[1]);
    return s;
  };
  switch (p.shape) {
    case Shape::Polygon:
      out += "<polygon class=\"" + cls + "\" points=\"" + pts() + "\"/>";
      break;
    case Shape::Polyline:
      out += "<polyline class=\"" + cls + "\" points=\"" + pts() + "\"/>";
      if (p.arrow_end) arrow_head(out, p);
      break;
    case Shape::Circle:
      out += "<circle class=\"" + cls + "\" cx=\"" + num(p.points[0][0]) + "\" cy=\"" + num(p.points[0][1]) +
             "\" r=\"" + num(p.radius) + "\"";
      if (!p.colour.empty()) out += " fill=\"" + escape(p.colour) + "\"";
      out += "/>";
      break;
    case Shape::Text:
      out += "<text class=\"" + cls + "\" x=\"" + num(p.points[0][0]) + "\" y=\"" + num(p.points[0][1]) +
             "\">" + escape(p.text) + "</text>";
      break;
  }
}

}  // namespace

std::string to_svg(const scene::Diagram& d, const SvgOptions& options) {
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  std::string theme = options.theme.empty() ? "" : " sgv-" + options.theme;
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"sgv-diagram" + theme + "\" viewBox=\"0 0 " +
         num(d.width) + " " + num(d.height) + "\" width=\"" + num(d.width) + "\" height=\"" + num(d.height) +
         "\"";
  for (const auto& [k, v] : d.data) out += " data-sgv-" + k + "=\"" + escape(v) + "\"";
  out += ">\n<title>" + escape(d.title) + "</title>\n<style>" + kStyle + "</style>\n";
  out += "<rect class=\"sgv-background\" x=\"0\" y=\"0\" width=\"" + num(d.width) + "\" height=\"" +
         num(d.height) + "\"/>\n";
  out += "<text class=\"sgv-heading\" x=\"20\" y=\"26\">" + escape(d.title) + "</text>\n";
  for (const auto& panel : d.panels) {
    out += "<g class=\"sgv-panel\" data-sgv-panel=\"" + escape(panel.name) + "\">\n";
    for (const auto& item : panel.items) {
      out += "<g";
      // a magnetic group's primed element: drawn in the primed ink (red)
      for (const auto& [k, v] : item.data)
        if (k == "primed" && v == "true") out += " class=\"sgv-primed\"";
      for (const auto& [k, v] : item.data) out += " data-sgv-" + k + "=\"" + escape(v) + "\"";
      out += ">";
      for (const auto& p : item.shapes) primitive(out, p);
      out += "</g>\n";
    }
    out += "</g>\n";
  }
  out += "</svg>\n";
  return out;
}

void write_svg(const scene::Diagram& d, const std::string& path, const SvgOptions& options) {
  write_file_atomically(path, to_svg(d, options));
}

}  // namespace sgv::exporters
