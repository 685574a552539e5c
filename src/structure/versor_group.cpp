#include "sgv/structure/versor_group.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "sgv/ga/euclidean.hpp"
#include "sgv/ga/linalg.hpp"
#include "sgv/structure/identify.hpp"

namespace sgv {
namespace {

using ga::Mat3;
using ga::Mat4;
using ga::Vec3;

using ga::dot;
using ga::inverse;
using ga::mul;

}  // namespace

Cell listed_cell(const Cell& file_cell, const SettingTransform& t) {
  if (t.linear_is_identity()) return file_cell;
  Mat3 L = mul(cell_basis(file_cell), inverse(t.P()));  // columns: the listed basis vectors, Cartesian
  Vec3 v[3];
  for (int j = 0; j < 3; ++j) v[j] = {L[0][j], L[1][j], L[2][j]};
  auto len = [](const Vec3& x) { return ga::norm(x); };
  auto ang = [&](const Vec3& x, const Vec3& y) {
    return std::acos(dot(x, y) / (len(x) * len(y))) * 180 / M_PI;
  };
  return {len(v[0]), len(v[1]), len(v[2]), ang(v[1], v[2]), ang(v[0], v[2]), ang(v[0], v[1])};
}

Mat4 listed_frame(const Cell& file_cell, const SettingTransform& t) {
  const Mat3 Bf = cell_basis(file_cell);
  const Mat3 Bl = cell_basis(listed_cell(file_cell, t));
  return ga::affine(mul(mul(Bl, t.P()), inverse(Bf)), mul(Bl, t.p()));
}

Operation conjugate(const Operation& g, const SettingTransform& t, const ga::EuclideanVersor& vm,
                    const Cell& file_cell) {
  Operation r;
  const Op unwrapped = transform_op(g.op, t);
  r.op = unwrapped.wrapped();
  Vec3 shift{};
  for (int i = 0; i < 3; ++i) shift[i] = (r.op.tran[i] - unwrapped.tran[i]) / double(kDen);
  r.versor =
      ga::normalized(ga::translated(ga::inverse(vm) * g.versor * vm, mul(cell_basis(file_cell), shift)));
  return r;
}

SpaceGroup versor_group(int hall_number, const Cell& file_cell, const SettingTransform& t) {
  if (t.is_identity()) return make_space_group(hall_number, file_cell);
  return conjugated_group(make_space_group(hall_number, listed_cell(file_cell, t)), file_cell, t);
}

SpaceGroup conjugated_group(SpaceGroup g, const Cell& file_cell, const SettingTransform& t) {
  const Mat4 M = listed_frame(file_cell, t);
  const ga::EuclideanVersor vm = ga::normalized(ga::euclidean_versor(ga::from_matrix(M)));
  const Mat3 Rt = ga::transpose(ga::linear_part(M));  // R^-1 = R^T: listed Cartesian directions to the file's
  std::set<Op> seen;
  std::vector<Operation> ops;
  // A file cell larger than the listed one (C -1 for P -1): the listed lattice translations are centrings
  // of the file's cell, composed with every operation.
  const std::vector<Op> lattice = lattice_translations(t);
  const Mat3 Bf = cell_basis(file_cell);
  for (const Op& l : lattice)
    for (const auto& o : g.operations) {
      Operation c = conjugate(o, t, vm, file_cell);
      const Op moved = (l * c.op).wrapped();
      Vec3 shift{};
      for (int i = 0; i < 3; ++i) shift[i] = (moved.tran[i] - c.op.tran[i]) / double(kDen);
      c.versor = ga::normalized(ga::translated(c.versor, mul(Bf, shift)));
      c.op = moved;
      if (seen.insert(c.op).second) ops.push_back(c);
    }
  g.operations = std::move(ops);
  for (auto& gen : g.generators) {
    Operation c = conjugate({gen.op, gen.versor}, t, vm, file_cell);
    gen.op = c.op;
    gen.versor = c.versor;
  }
  std::set<Op> centring;
  for (const auto& c : g.centring)
    for (const Op& l : lattice) centring.insert((l * transform_op(c, t)).wrapped());
  g.centring.assign(centring.begin(), centring.end());
  for (auto& v : g.characteristic_vectors) v = mul(Rt, v);
  const Vec3 p = t.p();
  g.invariant_point = mul(inverse(t.P()), Vec3{g.invariant_point[0] - p[0], g.invariant_point[1] - p[1],
                                               g.invariant_point[2] - p[2]});
  g.cell = file_cell;
  g.basis = cell_basis(file_cell);
  return g;
}

}  // namespace sgv
