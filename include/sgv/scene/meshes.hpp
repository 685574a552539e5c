// Mesh builders for the scene (OpenMesh: connectivity and normals). Every builder returns one indexed
// triangle mesh in its own local frame; nodes place, orient and scale it, so one mesh serves every copy.
// Conventions: "unit" meshes run along local +Y from y = 0 to y = 1 (rods, cones) or lie in the local XZ
// plane with their normal +Y (end symbols, polygons seen along an axis), so a node rotating +Y onto an axis
// shows them.
#pragma once
#include <string>
#include <vector>

#include "sgv/scene/scene.hpp"

namespace sgv::scene {

Mesh sphere_mesh(const std::string& name, int material, double radius, int segments = 16);
// Radius 1, from y = 0 to y = 1, capped.
Mesh cylinder_mesh(const std::string& name, int material, int segments = 12);
// An arrow of total length `length` along +Y from the origin: shaft radius r, head 4r wide and 8r long.
Mesh arrow_mesh(const std::string& name, int material, double length, double r);
// A double-headed arrow centred on the origin (glide vector marks, Jmol style).
Mesh double_arrow_mesh(const std::string& name, int material, double length, double r);
// A tube of radius r along a polyline (closed: the last point joins the first).
Mesh tube_mesh(const std::string& name, int material, const std::vector<Vec3d>& path, double r,
               bool closed = false, int sides = 8);
// Arc of `angle` radians at `radius` about +Y in the XZ plane, starting on +X, as a tube (seed: "angles
// indicated by colours and arc segments").
Mesh arc_mesh(const std::string& name, int material, double radius, double angle, double r);
// Helix about +Y from y = 0 to y = length: radius, pitch (advance per turn) and hand (+1 right, -1 left).
Mesh helix_mesh(const std::string& name, int material, double radius, double pitch, double length, int hand,
                double r);
// A flat convex polygon (3D points in order), single-sided geometry for a double-sided material.
Mesh polygon_mesh(const std::string& name, int material, const std::vector<Vec3d>& points);
// The prism over a convex polygon (points in order) extruded by `height`: a layer group's slab.
Mesh prism_mesh(const std::string& name, int material, const std::vector<Vec3d>& base, const Vec3d& height);

// ITA end symbols (ITA 2016 tables 2.1.2.2-2.1.2.7) as thin plates in the XZ plane, centred, normal +Y:
// order 2 lens, 3 triangle, 4 square, 6 hexagon. `wings` != 0 adds screw hooks whose sense (+1/-1) follows
// the screw's rotation sense; radius is the plate's circumradius.
enum class SymbolShape { Lens, Triangle, Square, Hexagon, Circle };
Mesh symbol_plate_mesh(const std::string& name, int material, SymbolShape shape, double radius,
                       double thickness, int wings = 0);
SymbolShape symbol_shape_for_order(int order);  // 2, 3, 4, 6 -> lens, triangle, square, hexagon

// The general element: a small asymmetric, chiral motif (a bent three-segment "flag" with a ball at its foot;
// no mirror symmetry), about `size` long, its foot at the origin.
Mesh motif_mesh(const std::string& name, int material, double size);

}  // namespace sgv::scene
