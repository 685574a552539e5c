// The continuous motion of an isometry G = (L, t) of scene space, read off G (Chasles for proper G; for
// improper G the plane, point or rotoinversion axis it passes through). Internal to src/scene.
#pragma once
#include "geom.hpp"
#include "sgv/symmetry/space_group.hpp"

namespace sgv::scene::detail {
using namespace geom;  // vector operators on std::array

struct Motion {
  ga::ElementKind kind = ga::ElementKind::Rotation;  // Screw for |shift| > 1e-6, Glide for |glide| > 1e-6
  geom::V3 point{0, 0, 0};                           // on the axis / plane, or the inversion point
  geom::V3 axis{0, 0, 1};   // rotation axis (sense carries the rotation sense) or plane normal
  double angle = 0;         // radians in [0, pi]
  double shift = 0;         // screw translation along `axis`
  geom::V3 glide{0, 0, 0};  // glide vector (reflections), perpendicular to `axis`
};

// The motion of an operation in scene coordinates, from its versor: the log of its motor, or the
// decomposition of its flector (sgv/ga/euclidean.hpp). `crystal_to_scene`: the proper rotation from the
// group's Cartesian frame to the scene's, `origin` the scene position of the Cartesian origin. Throws
// std::invalid_argument if the versor's kind is not the op's (a motor for a proper op, a flector for an
// improper one).
Motion motion_of(const Operation& operation, const geom::M3& crystal_to_scene, const geom::V3& origin);

// Clipping against the box [lo1, hi1] x [lo2, hi2] x [lo3, hi3] in fractional coordinates (M: fractional ->
// scene). A line through `point` along `dir` (scene): returns false if it misses the box.
bool clip_line(const geom::M3& Minv, const geom::V3& origin, const std::array<int, 3>& lo,
               const std::array<int, 3>& hi, const geom::V3& point, const geom::V3& dir, geom::V3& p0,
               geom::V3& p1);
// The plane through `point` with normal `normal` (scene): the convex polygon in which it cuts the box (scene
// coordinates, in order), empty if it misses.
std::vector<geom::V3> clip_plane(const geom::M3& M, const geom::V3& origin, const std::array<int, 3>& lo,
                                 const std::array<int, 3>& hi, const geom::V3& point, const geom::V3& normal);

// A rod group's cylinder of radius `r` about the line through `centre` along `axis` (unit, scene): the part
// of the segment p0-p1 inside it (false if none), and of a convex plane polygon: a plane across the axis
// becomes the disc (a 48-gon), a plane along the axis the strip within the cylinder (others are kept).
bool clip_to_cylinder(const geom::V3& centre, const geom::V3& axis, double r, geom::V3& p0, geom::V3& p1);
std::vector<geom::V3> clip_to_cylinder(const geom::V3& centre, const geom::V3& axis, double r,
                                       const std::vector<geom::V3>& polygon);

}  // namespace sgv::scene::detail
