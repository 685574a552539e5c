// Point groups and plane groups as SpaceGroup values, so that one builder draws all three (issue 4, "Point groups
// and plane groups").
#include "sgv/scene/build.hpp"

namespace sgv::scene {

// A point group as a lattice-free "space group" about the centre of its reference cell.
SpaceGroup point_group_as_space_group(const PointGroup& pg) {
  SpaceGroup g;
  g.setting.number = pg.number;  // the class 1..32; no Hall number (hall_number stays 0)
  g.setting.hm = pg.hm;
  g.geometric_symbol = pg.geometric_symbol;
  g.point_group_hm = pg.hm;
  g.point_group_geometric = pg.geometric_symbol;
  g.crystal_system = pg.crystal_system;
  g.cell = pg.cell;
  g.basis = pg.basis;
  g.characteristic_vectors = pg.characteristic_vectors;
  g.invariant_point = {0.5, 0.5, 0.5};
  g.centring = {Op::identity()};
  ga::Vec3 h{}, mh{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) h[i] += pg.basis[i][j] * 0.5;
  for (int i = 0; i < 3; ++i) mh[i] = -h[i];
  for (const auto& o : pg.operations) {
    // Conjugate by the translation to the cell centre: x -> W (x - c) + c.
    Op op = Op::translation({kDen / 2, kDen / 2, kDen / 2}) * o.op * Op::translation({-kDen / 2, -kDen / 2, -kDen / 2});
    g.operations.push_back({op, ga::euclidean_translator(h) * o.versor * ga::euclidean_translator(mh)});
  }
  return g;
}

SpaceGroup plane_group_as_space_group(const PlaneGroup& p) {
  SpaceGroup g;
  g.setting.number = p.number;
  g.setting.hall_number = p.space_group_hall;
  g.setting.hm = p.hm;
  g.geometric_symbol = p.geometric_symbol;
  g.point_group_hm = p.point_group;
  g.cell = p.cell;
  g.basis = p.basis;
  g.characteristic_vectors = {p.characteristic_vectors[0], p.characteristic_vectors[1], ga::Vec3{0, 0, 1}};
  g.invariant_point = p.invariant_point;
  g.generators = p.generators;
  g.centring = p.centring;
  g.operations = p.operations;
  return g;
}

}  // namespace sgv::scene
