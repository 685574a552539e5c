// Versor generators and their closure modulo the lattice with exact keys (seed appendix A.4).
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <unordered_map>

#include "tables.hpp"

namespace sgv::detail {

ga::Mat3 mat_mul(const ga::Mat3& a, const ga::Mat3& b) {
  ga::Mat3 c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[i][j] += a[i][k] * b[k][j];
  return c;
}
ga::Mat3 mat_transpose(const ga::Mat3& a) {
  ga::Mat3 t{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t[i][j] = a[j][i];
  return t;
}
ga::Mat3 mat_inverse(const ga::Mat3& a) {
  double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
               a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  if (std::abs(det) < 1e-12) throw std::invalid_argument("singular matrix (a degenerate cell)");
  ga::Mat3 inv{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      int i1 = (j + 1) % 3, i2 = (j + 2) % 3, j1 = (i + 1) % 3, j2 = (i + 2) % 3;
      inv[i][j] = (a[i1][j1] * a[i2][j2] - a[i1][j2] * a[i2][j1]) / det;
    }
  return inv;
}
ga::Vec3 mat_vec(const ga::Mat3& a, const ga::Vec3& v) {
  return {a[0][0] * v[0] + a[0][1] * v[1] + a[0][2] * v[2], a[1][0] * v[0] + a[1][1] * v[1] + a[1][2] * v[2],
          a[2][0] * v[0] + a[2][1] * v[1] + a[2][2] * v[2]};
}
ga::Mat3 to_mat3(const IMat3& m) {
  ga::Mat3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = m[i][j];
  return r;
}
double dot(const ga::Vec3& a, const ga::Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
ga::Vec3 unit(const ga::Vec3& v) {
  double n = std::sqrt(dot(v, v));
  return {v[0] / n, v[1] / n, v[2] / n};
}
ga::Vec3 cross(const ga::Vec3& a, const ga::Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

std::array<ga::Vec3, 3> characteristic_vectors(const TypeRow& row, const ga::Mat3& b_ref) {
  // normal of (hkl) = B^-T h; direction [uvw] = B u
  const ga::Mat3 bit = mat_transpose(mat_inverse(b_ref));
  std::array<ga::Vec3, 3> v{};
  for (int n = 0; n < 3; ++n) {
    const VecRow& r = row.vec[n];
    ga::Vec3 x{double(r.i), double(r.j), double(r.k)};
    if (r.kind == 'h') v[n] = unit(mat_vec(bit, x));
    else if (r.kind == 'u') v[n] = unit(mat_vec(b_ref, x));
    else v[n] = unit(cross(v[0], v[1]));
  }
  return v;
}

ga::Versor word_versor(const std::string& word, const std::array<ga::Vec3, 3>& vectors, const ga::Vec3& through,
                       const ga::Vec3& t) {
  ga::Versor v;  // identity
  for (char ch : word) {
    const ga::Vec3& n = vectors[ch - 'a'];
    v = ga::compose(v, ga::versor_of_plane(n, dot(n, through)));  // reflect in the plane n.x = n.o, then ...
  }
  if (dot(t, t) > 0) v = ga::compose(v, ga::versor_of_translation(t));
  return ga::normalized(v);
}

Op op_of_versor(const ga::Versor& v, const ga::Mat3& basis, const ga::Mat3& basis_inv) {
  const ga::Mat4 m = ga::to_matrix(v);
  ga::Mat3 w{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) w[i][j] = m[i][j];
  const ga::Mat3 f = mat_mul(basis_inv, mat_mul(w, basis));
  const ga::Vec3 t = mat_vec(basis_inv, {m[0][3], m[1][3], m[2][3]});
  Op op;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      double r = std::round(f[i][j]);
      if (std::abs(r - f[i][j]) > 1e-6)
        throw std::runtime_error("versor product is not a lattice symmetry (matrix entry " + std::to_string(f[i][j]) +
                                 "): the cell lacks the group's symmetry");
      op.rot[i][j] = static_cast<int>(r);
    }
    double r = std::round(t[i] * kDen);
    if (std::abs(r - t[i] * kDen) > 1e-6)
      throw std::runtime_error("versor translation " + std::to_string(t[i]) + " is not a multiple of 1/24");
    op.tran[i] = static_cast<int>(r);
  }
  return op;
}

std::vector<Operation> close_group(const std::vector<ga::Versor>& generators, const ga::Mat3& basis,
                                   std::size_t max_order) {
  const ga::Mat3 binv = mat_inverse(basis);
  std::vector<Operation> ops{{Op::identity(), ga::Versor{}}};
  std::unordered_map<Op, std::size_t, OpHash> index{{Op::identity(), 0}};
  for (std::size_t i = 0; i < ops.size(); ++i) {  // BFS: ops grows while we walk it
    for (const ga::Versor& g : generators) {
      ga::Versor v = ga::normalized(ga::compose(ops[i].versor, g));  // ops[i], then g
      Op op = op_of_versor(v, basis, binv);
      Op w = op.wrapped();
      if (index.count(w)) continue;
      if (w.tran != op.tran) {  // bring the versor back into the cell: translate by -(lattice vector)
        ga::Vec3 n{};
        for (int k = 0; k < 3; ++k) n[k] = double(w.tran[k] - op.tran[k]) / kDen;
        v = ga::normalized(ga::compose(v, ga::versor_of_translation(mat_vec(basis, n))));
      }
      index.emplace(w, ops.size());
      ops.push_back({w, v});
      if (ops.size() > max_order)
        throw std::runtime_error("closure exceeds " + std::to_string(max_order) + " operations");
    }
  }
  return ops;
}

namespace {
IVec3 mul(const IMat3& m, const int* v) {
  IVec3 r{};
  for (int i = 0; i < 3; ++i) r[i] = m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2];
  return r;
}
}  // namespace

// A characteristic vector written in the setting's coordinates: (hkl) transforms with Q^-T (~ adj(Q)^T), [uvw]
// with Q.
std::string vector_text(const detail::VecRow& v, const IMat3& q) {
  const int x[3] = {v.i, v.j, v.k};
  IVec3 r{};
  if (v.kind == 'u') {
    r = mul(q, x);
  } else {
    Op o;
    o.rot = q;
    int d = o.det();
    // adj(Q) = det * Q^-1; Op::inverse needs det +-1, so form the adjugate directly
    IMat3 adj{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        int i1 = (j + 1) % 3, i2 = (j + 2) % 3, j1 = (i + 1) % 3, j2 = (i + 2) % 3;
        adj[i][j] = q[i1][j1] * q[i2][j2] - q[i1][j2] * q[i2][j1];
      }
    for (int i = 0; i < 3; ++i) r[i] = (adj[0][i] * x[0] + adj[1][i] * x[1] + adj[2][i] * x[2]) * (d < 0 ? -1 : 1);
    int g = std::gcd(std::gcd(std::abs(r[0]), std::abs(r[1])), std::abs(r[2]));
    if (g > 1)
      for (int& c : r) c /= g;
  }
  std::string s = v.kind == 'u' ? "[" : "(";
  for (int c : r) s += c < 0 ? "-" + std::to_string(-c) : std::to_string(c);  // -1 as "-1" (no overbar)
  return s + (v.kind == 'u' ? "]" : ")");
}

std::string fraction_vector(const IVec3& t) {
  return "(" + fraction24(t[0]) + "," + fraction24(t[1]) + "," + fraction24(t[2]) + ")";
}

}  // namespace sgv::detail
