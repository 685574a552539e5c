#include "sgv/structure/versor_group.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "mat3.hpp"
#include "sgv/structure/identify.hpp"

namespace sgv {
namespace {

using ga::Mat3;
using ga::Mat4;
using ga::Vec3;

using mat3::inverse;
using mat3::mul;

double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

}  // namespace

Cell listed_cell(const Cell& file_cell, const SettingTransform& t) {
  if (t.linear_is_identity()) return file_cell;
  Mat3 L = mul(cell_basis(file_cell), inverse(t.P()));  // columns: the listed basis vectors, Cartesian
  Vec3 v[3];
  for (int j = 0; j < 3; ++j) v[j] = {L[0][j], L[1][j], L[2][j]};
  auto len = [](const Vec3& x) { return std::sqrt(dot(x, x)); };
  auto ang = [&](const Vec3& x, const Vec3& y) { return std::acos(dot(x, y) / (len(x) * len(y))) * 180 / M_PI; };
  return {len(v[0]), len(v[1]), len(v[2]), ang(v[1], v[2]), ang(v[0], v[2]), ang(v[0], v[1])};
}

Mat4 listed_frame(const Cell& file_cell, const SettingTransform& t) {
  const Mat3 Bf = cell_basis(file_cell);
  const Mat3 Bl = cell_basis(listed_cell(file_cell, t));
  return ga::affine(mul(mul(Bl, t.P()), inverse(Bf)), mul(Bl, t.p()));
}

Operation conjugate(const Operation& g, const SettingTransform& t, const Cell& file_cell) {
  const Mat4 M = listed_frame(file_cell, t);
  const ga::Versor vm = ga::from_matrix(M);
  Operation r;
  Op unwrapped = transform_op(g.op, t);
  r.op = unwrapped.wrapped();
  ga::Versor v = ga::compose(ga::compose(vm, ga::to_versor(g.versor)), ga::inverse(vm));
  Vec3 shift{};
  for (int i = 0; i < 3; ++i) shift[i] = (r.op.tran[i] - unwrapped.tran[i]) / double(kDen);
  if (shift != Vec3{0, 0, 0}) v = ga::compose(v, ga::versor_of_translation(mul(cell_basis(file_cell), shift)));
  r.versor = ga::normalized(ga::euclidean_versor(v));
  return r;
}

SpaceGroup versor_group(int hall_number, const Cell& file_cell, const SettingTransform& t) {
  if (t.is_identity()) return make_space_group(hall_number, file_cell);
  SpaceGroup g = make_space_group(hall_number, listed_cell(file_cell, t));
  const Mat4 M = listed_frame(file_cell, t);
  const Mat3 Rt = [&] {  // R^-1 = R^T takes listed Cartesian directions to the file's
    Mat3 R = ga::linear_part(M), r{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r[i][j] = R[j][i];
    return r;
  }();
  std::set<Op> seen;
  std::vector<Operation> ops;
  for (const auto& o : g.operations) {
    Operation c = conjugate(o, t, file_cell);
    if (seen.insert(c.op).second) ops.push_back(c);
  }
  g.operations = std::move(ops);
  for (auto& gen : g.generators) {
    Operation c = conjugate({gen.op, gen.versor}, t, file_cell);
    gen.op = c.op;
    gen.versor = c.versor;
  }
  std::set<Op> centring;
  for (const auto& c : g.centring) centring.insert(transform_op(c, t).wrapped());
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
