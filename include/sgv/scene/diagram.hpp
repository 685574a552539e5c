// Crystallography -> a format-neutral 2D picture: ITA's two diagrams of one conventional cell, the symmetry
// elements in ITA's graphical symbols (ITA 2016 Tables 2.1.2.2-2.1.2.7) and the general position (circles,
// heights, commas), projected along a cell axis (docs/diagrams.md). The picture is a list of items, each a
// few primitives (polygons, lines, circles, text) with named styles and the data attributes that say what the
// item stands for; an exporter (exporters/svg) writes them without knowing any crystallography.
#pragma once
#include <array>
#include <set>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "sgv/symmetry/elements.hpp"
#include "sgv/symmetry/op.hpp"
#include "sgv/symmetry/space_group.hpp"

namespace sgv::scene {

// Drawing coordinates: x to the right, y down, one cell edge about kDiagramCell units.
constexpr double kDiagramCell = 360;
using Point2 = std::array<double, 2>;
// The strokes of a plane inclined to the drawing lie this far (drawing units) from its trace on h = 0, on the
// side where the plane rises (ITA's inserts).
constexpr double kInclinedPlaneOffset = 0.042 * kDiagramCell;

// How a primitive is painted; the exporter maps each to a CSS class (light and dark variants).
enum class Paint {
  CellEdge,         // thin cell outline
  Mirror,           // thick full line (m)
  GlideDashed,      // glide vector in the drawing plane
  GlideDotted,      // glide vector normal to the drawing plane
  GlideDashDot,     // n, and a glide with components in and normal to the plane
  GlideDashDotDot,  // e (double glide plane)
  GlideD,           // d: dash-dot with arrow heads
  Filled,           // filled symbol (rotation axes, screw axes)
  Open,             // open symbol: background fill, outline (rotoinversion, centre)
  Thin,             // thin outline or stroke (arrows, circles of the general position)
  Blade,            // the blades of a screw axis seen end-on
  Label,            // text: heights, +/-, commas
  Title,            // panel titles
  Atom              // an atom: filled with `colour`
};

enum class Shape { Polygon, Polyline, Circle, Text };

struct Primitive {
  Shape shape = Shape::Polyline;
  Paint paint = Paint::Thin;
  std::vector<Point2> points;  // polygon/polyline vertices; circle centre or text anchor: points[0]
  double radius = 0;           // circles
  std::string text;            // text
  std::string colour;          // Paint::Atom: "#RRGGBB"
  bool arrow_end = false;      // polyline: an arrow head at the last point (half head if half_arrow)
  bool half_arrow = false;
};

// One symbol (or one general-position circle): its primitives and its data attributes, in order, e.g.
// {"kind", "screw"}, {"symbol", "2_1"}, {"ops", "2(0,0,1/2) 1/4,0,z"}, {"at", "1/4,0"} (written
// data-sgv-NAME).
struct DiagramItem {
  std::vector<std::pair<std::string, std::string>> data;
  std::vector<Primitive> shapes;
};

struct DiagramPanel {
  std::string name;  // "symmetry-elements", "general-position"
  std::string title;
  std::vector<DiagramItem> items;  // the cell outline first
};

struct Diagram {
  std::string title;  // "P 1 21/c 1 (No. 14) along c"
  double width = 0, height = 0;
  std::vector<std::pair<std::string, std::string>> data;  // on the root: along, hall-number, general-point
  std::vector<DiagramPanel> panels;
};

// An atom to mark on the general-position side (a structure's cell contents).
struct DiagramAtom {
  std::string label, element;
  std::string colour;  // "#RRGGBB"
  std::array<double, 3> fract{};
};

struct DiagramInput {
  std::string title;
  std::vector<Op> ops;  // the general position, centring included
  Cell cell;            // the drawing's metric (angles and length ratios of the projected cell)
  int hall_number = 0;
  std::vector<DiagramAtom> atoms;
  // A magnetic group's operations that occur only with time reversal (MagneticMarks::primed): their elements
  // are drawn primed.
  std::set<Op> primed;
  // The elements listed (one cell); a layer group's box spans z in [-1, 1] and is periodic along a and b
  // only, and the general position is reduced into the cell only along the periodic directions.
  Box box;
};

// The generic point of the general-position diagram: near the origin, z > 0, its images apart in every
// group (x, y, z differ by at least 0.12; y and x - y too, for the hexagonal mirrors).
constexpr std::array<double, 3> kGeneralPoint{0.18, 0.06, 0.3};

// 'a', 'b' or 'c': the projection direction; the drawing plane's downward axis is the next one cyclically
// (along c: a down, b right, as ITA draws it; along a: b down, c right; along b: c down, a right).
// Throws std::invalid_argument for another letter.
Diagram build_diagram(const DiagramInput& input, char along = 'c');

// The input for a group: its operations, display cell, setting title.
DiagramInput diagram_input(const SpaceGroup& g);

}  // namespace sgv::scene
