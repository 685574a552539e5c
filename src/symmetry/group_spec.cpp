// The group specification: parse once, make the group (include/sgv/symmetry/group_spec.hpp).
#include "sgv/symmetry/group_spec.hpp"

#include <stdexcept>

#include "sgv/symmetry/magnetic_group.hpp"

namespace sgv {

std::string_view to_string(GroupKind kind) {
  switch (kind) {
    case GroupKind::Plane:
      return "plane group";
    case GroupKind::Point:
      return "point group";
    case GroupKind::Magnetic:
      return "magnetic space group";
    case GroupKind::Layer:
    case GroupKind::Rod:
    case GroupKind::Frieze:
      return to_string(subperiodic_kind(kind));
    case GroupKind::Space:
      break;
  }
  return "space group";
}

bool is_subperiodic(GroupKind kind) {
  return kind == GroupKind::Layer || kind == GroupKind::Rod || kind == GroupKind::Frieze;
}

SubperiodicKind subperiodic_kind(GroupKind kind) {
  if (kind == GroupKind::Layer) return SubperiodicKind::Layer;
  if (kind == GroupKind::Rod) return SubperiodicKind::Rod;
  if (kind == GroupKind::Frieze) return SubperiodicKind::Frieze;
  throw std::invalid_argument(std::string(to_string(kind)) + " is not a subperiodic group");
}

GroupSpec space_group_spec(int hall_number) {
  if (hall_number < 1 || hall_number > 530)
    throw std::invalid_argument("Hall number " + std::to_string(hall_number) +
                                " is not in 1-530 (spglib's numbering of the ITA settings)");
  return {GroupKind::Space, hall_number, all_settings()[hall_number - 1].hm};
}

GroupSpec parse_group_spec(std::string_view text, GroupKind kind) {
  switch (kind) {
    case GroupKind::Plane: {
      const int n = find_plane_group(std::string(text));
      return {kind, n, make_plane_group(n).hm};
    }
    case GroupKind::Point: {
      PointGroup pg = make_point_group(text);
      return {kind, pg.number, pg.hm};
    }
    case GroupKind::Magnetic: {
      const int uni = find_magnetic_group(text);
      return {kind, uni, all_magnetic_types()[uni - 1].bns_symbol};
    }
    case GroupKind::Layer:
    case GroupKind::Rod:
    case GroupKind::Frieze: {
      const SubperiodicKind k = subperiodic_kind(kind);
      const int n = find_subperiodic_group(k, text);
      return {kind, n, make_subperiodic_group(k, n).hm};
    }
    case GroupKind::Space:
      break;
  }
  return space_group_spec(find_hall_number(text));
}

SpaceGroup make_group(const GroupSpec& spec) {
  switch (spec.kind) {
    case GroupKind::Plane:
      return plane_group_as_space_group(make_plane_group(spec.number));
    case GroupKind::Point:
      return point_group_as_space_group(make_point_group(spec.symbol));
    case GroupKind::Magnetic:
      return magnetic_as_space_group(make_magnetic_space_group(spec.number));
    case GroupKind::Layer:
    case GroupKind::Rod:
    case GroupKind::Frieze:
      return subperiodic_group_as_space_group(
          make_subperiodic_group(subperiodic_kind(spec.kind), spec.number));
    case GroupKind::Space:
      break;
  }
  return make_space_group(spec.number);
}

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
    Op op = Op::translation({kDen / 2, kDen / 2, kDen / 2}) * o.op *
            Op::translation({-kDen / 2, -kDen / 2, -kDen / 2});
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

}  // namespace sgv
