// The layer group of a slab with vacuum along c (sgv/structure/layer.hpp).
#include "sgv/structure/layer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>

#include "sgv/ga/linalg.hpp"
#include "sgv/structure/identify.hpp"
#include "sgv/structure/versor_group.hpp"
#include "sgv/symmetry/rational.hpp"
#include "sgv/symmetry/subperiodic_group.hpp"
#include "spglib_atoms.hpp"

namespace sgv {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string angstrom(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

// The slab along c: the largest gap between the atoms' z (fractional, periodic) is the vacuum.
struct Slab {
  double z_centre = 0, thickness = 0, vacuum = 0;
};

Slab find_slab(const Structure& s, double min_vacuum) {
  if (s.atoms.empty()) throw std::invalid_argument("not a slab: the cell has no atoms");
  std::vector<double> z;
  for (const Atom& a : s.atoms) z.push_back(a.fract[2] - std::floor(a.fract[2]));
  std::sort(z.begin(), z.end());
  std::vector<double> gaps;  // gaps[i]: from z[i] up to the next atom (periodic)
  for (std::size_t i = 0; i < z.size(); ++i) gaps.push_back((i + 1 < z.size() ? z[i + 1] : z[0] + 1) - z[i]);
  const std::size_t top = std::max_element(gaps.begin(), gaps.end()) - gaps.begin();
  Slab slab;
  slab.vacuum = gaps[top] * s.cell.c;
  slab.thickness = s.cell.c - slab.vacuum;
  if (slab.vacuum < min_vacuum)
    throw std::invalid_argument("not a slab: the largest gap between atoms along c is " +
                                angstrom(slab.vacuum) + " A (a layer needs a vacuum of at least " +
                                angstrom(min_vacuum) + " A along c)");
  for (std::size_t i = 0; i < gaps.size(); ++i)
    if (i != top && gaps[i] * s.cell.c >= min_vacuum)
      throw std::invalid_argument("not one slab: two gaps of " + angstrom(min_vacuum) +
                                  " A or more along c (more than one layer in the cell)");
  const double bottom = top + 1 < z.size() ? z[top + 1] : z[0];  // the atom just above the vacuum
  slab.z_centre = bottom + (1 - gaps[top]) / 2;
  slab.z_centre -= std::floor(slab.z_centre);
  return slab;
}

int round24(double v, double tol, const std::string& what) {
  const double r = std::round(v * kDen);
  if (std::abs(v * kDen - r) > tol * kDen)
    throw std::invalid_argument("layer group: " + what + " is not a multiple of 1/24");
  return static_cast<int>(r);
}

// The cell's space-group operations (spglib on the atoms) with the origin at o: w + (W - I) o, in-plane
// translations exact on the 1/24 grid, and along c exactly 0 (the operations keep the slab).
std::vector<Op> slab_operations(const Structure& s, const Slab& slab, double symprec, int& number,
                                ga::Vec3& origin) {
  SpglibDataset* ds = atoms_dataset(s, {0, 0, slab.z_centre}, symprec);
  if (!ds) throw std::invalid_argument("layer group: spglib finds no symmetry for the atoms");
  number = ds->spacegroup_number;
  // The standard setting's origin (x_std = P x + p: x = -P^-1 p) in the plane: there the translations are
  // ITA's, rational; along c the origin stays at the slab's centre.
  double P[3][3], inv[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) P[i][j] = ds->transformation_matrix[i][j];
  const double det = P[0][0] * (P[1][1] * P[2][2] - P[1][2] * P[2][1]) -
                     P[0][1] * (P[1][0] * P[2][2] - P[1][2] * P[2][0]) +
                     P[0][2] * (P[1][0] * P[2][1] - P[1][1] * P[2][0]);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      inv[j][i] = (P[(i + 1) % 3][(j + 1) % 3] * P[(i + 2) % 3][(j + 2) % 3] -
                   P[(i + 1) % 3][(j + 2) % 3] * P[(i + 2) % 3][(j + 1) % 3]) /
                  det;
  double o[3] = {0, 0, 0};
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 3; ++j) o[i] -= inv[i][j] * ds->origin_shift[j];
    o[i] = std::abs(o[i] - std::round(o[i])) < 1e-9 ? 0.0 : o[i] - std::floor(o[i]);
  }
  origin = {o[0], o[1], slab.z_centre};
  // spglib lists the operations whose matrices are integral in the file's basis: a cell whose axes hide
  // some (graphene's orthohexagonal cell, where the 3-fold rotations are not integral) gives a subgroup.
  std::set<IMat3> point_ops, file_point_ops;
  for (const Op& o : setting_ops(ds->hall_number)) point_ops.insert(o.rot);
  for (int k = 0; k < ds->n_operations; ++k) {
    IMat3 r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r[i][j] = ds->rotations[k][i][j];
    file_point_ops.insert(r);
  }
  if (file_point_ops.size() < point_ops.size()) {
    const std::string msg =
        "layer group: the cell's axes show only " + std::to_string(file_point_ops.size()) + " of the " +
        std::to_string(point_ops.size()) + " point operations of space group " +
        std::to_string(ds->spacegroup_number) +
        " as integer matrices (give a cell whose a, b are lattice vectors along its symmetry " +
        "directions, e.g. hexagonal axes rather than an orthohexagonal cell)";
    spg_free_dataset(ds);
    throw std::invalid_argument(msg);
  }
  std::vector<Op> ops;
  const double tol = symprec / std::min({s.cell.a, s.cell.b, s.cell.c}) + 1e-6;
  for (int k = 0; k < ds->n_operations; ++k) {
    Op op;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) op.rot[i][j] = ds->rotations[k][i][j];
    if (op.rot[2][0] || op.rot[2][1] || op.rot[0][2] || op.rot[1][2])
      throw std::invalid_argument("not a slab: an operation of the cell (" + op.triplet() +
                                  ") does not keep the plane of a and b");
    for (int i = 0; i < 3; ++i) {
      double w = ds->translations[k][i];
      for (int j = 0; j < 3; ++j) w += (op.rot[i][j] - (i == j)) * o[j];
      if (i == 2) {
        if (std::abs(w - std::round(w)) > tol)
          throw std::invalid_argument("not a slab: an operation moves the slab along c");
        op.tran[i] = 0;
      } else {
        op.tran[i] = round24(w - std::floor(w), tol, "a translation of " + op.triplet());
      }
    }
    ops.push_back(op.wrapped());
  }
  spg_free_dataset(ds);
  return op_set(ops);
}

// Candidate in-plane basis changes: entries in {-2..2} / d (d = 1, 2), |det| 1/2, 1 or 2 (a primitive cell
// against a c-centred layer group, a centred cell against a primitive one); c kept, or reversed with a
// reflection of the plane so that det P > 0. Identity first, then the smallest entries.
std::vector<SettingTransform> candidate_bases() {
  struct C {
    int sum;
    SettingTransform t;
  };
  std::vector<C> out;
  for (int d : {1, 2})
    for (int a = -2; a <= 2; ++a)
      for (int b = -2; b <= 2; ++b)
        for (int c = -2; c <= 2; ++c)
          for (int e = -2; e <= 2; ++e) {
            const int det = a * e - b * c;
            const int n = std::abs(det), dd = d * d;  // |det P| = n / d^2
            if (!(n == dd || 2 * n == dd || n == 2 * dd)) continue;
            if (d == 2 && a % 2 == 0 && b % 2 == 0 && c % 2 == 0 && e % 2 == 0) continue;
            const int s = det > 0 ? 1 : -1;
            IMat3 P{{{a * kDen / d, b * kDen / d, 0}, {c * kDen / d, e * kDen / d, 0}, {0, 0, s * kDen}}};
            out.push_back({std::abs(a - 1) + std::abs(b) + std::abs(c) + std::abs(e - 1) + 10 * (d - 1),
                           setting_transform(P, {0, 0, 0}, kDen)});
          }
  std::stable_sort(out.begin(), out.end(), [](const C& x, const C& y) { return x.sum < y.sum; });
  std::vector<SettingTransform> t;
  for (const C& c : out) t.push_back(c.t);
  return t;
}

std::set<IMat3> rotations(const std::vector<Op>& ops) {
  std::set<IMat3> r;
  for (const Op& o : ops) r.insert(o.rot);
  return r;
}

}  // namespace

LayerIdentification identify_layer_group(const Structure& s, double min_vacuum, double symprec) {
  const double ca = std::cos(s.cell.alpha * kPi / 180), cb = std::cos(s.cell.beta * kPi / 180);
  if (std::abs(ca) > 1e-4 || std::abs(cb) > 1e-4)
    throw std::invalid_argument("not a slab: c is not perpendicular to a and b (alpha, beta must be 90)");
  const Slab slab = find_slab(s, min_vacuum);
  LayerIdentification l;
  l.z_centre = slab.z_centre;
  l.thickness = slab.thickness;
  l.vacuum = slab.vacuum;
  l.operations = slab_operations(s, slab, symprec, l.space_group_number, l.origin);
  const std::set<IMat3> file_rots = rotations(l.operations);
  static const std::vector<SettingTransform> bases = candidate_bases();
  for (int n = 1; n <= subperiodic_count(SubperiodicKind::Layer); ++n) {
    const SubperiodicGroup g = make_subperiodic_group(SubperiodicKind::Layer, n);
    if (g.space_group_number != l.space_group_number) continue;
    std::vector<Op> listed;
    for (const Operation& o : g.operations) listed.push_back(o.op.wrapped());
    for (const SettingTransform& b : bases) {
      std::set<IMat3> rots;
      try {
        for (const Op& o : listed) rots.insert(transform_op(o, b).rot);
      } catch (const std::invalid_argument&) {
        continue;
      }
      if (rots != file_rots) continue;
      for (int px = 0; px < kDen; ++px)
        for (int py = 0; py < kDen; ++py) {
          // p in 1/24 with P over b.den: both over one denominator
          IMat3 P = b.P_num;
          for (auto& row : P)
            for (int& v : row) v *= kDen;
          const SettingTransform t = setting_transform(P, {px * b.den, py * b.den, 0}, b.den * kDen);
          try {
            if (transform_ops(listed, t) != l.operations) continue;
          } catch (const std::invalid_argument&) {
            continue;
          }
          l.number = n;
          l.hm = g.hm;
          l.transform = t;
          return l;
        }
    }
  }
  throw std::invalid_argument("layer group: the slab's " + std::to_string(l.operations.size()) +
                              " operations (space group " + std::to_string(l.space_group_number) +
                              ") match none of the 80 layer groups");
}

Structure layer_structure(const Structure& s, const LayerIdentification& l) {
  Structure out = s;
  out.cell.c = l.thickness / 2 + kSlabMargin;
  const double scale = s.cell.c / out.cell.c;
  auto to_slab = [&](ga::Vec3& f) {
    for (int i = 0; i < 2; ++i) {
      f[i] -= l.origin[i];
      f[i] -= std::floor(f[i]);
      if (f[i] >= 1 - 1e-12) f[i] = 0;
    }
    double z = f[2] - l.origin[2];
    z -= std::floor(z + 0.5);  // [-1/2, 1/2): the slab about its centre, the vacuum split above and below
    f[2] = z * scale;
  };
  for (Atom& a : out.atoms) to_slab(a.fract);
  for (AtomSite& a : out.sites) to_slab(a.fract);
  // The ITE cell with the metric of the group's lattice system (ITE 1.2.4: oblique, rectangular, square,
  // hexagonal) exactly, as the versors' exact keys need it; a file within spglib's tolerance differs
  // slightly. The drawn cell is that one in the file's axes (basis (a b c)_ITE P).
  Cell ite = listed_cell(out.cell, l.transform);
  if (l.number >= 8) ite.gamma = 90;
  if (l.number >= 49) ite.b = ite.a = (ite.a + ite.b) / 2;
  if (l.number >= 65) ite.gamma = 120;
  out.cell = cell_of_basis(ga::mul(cell_basis(ite), l.transform.P()));
  SpaceGroup g =
      subperiodic_group_as_space_group(make_subperiodic_group(SubperiodicKind::Layer, l.number, ite));
  out.group = l.transform.is_identity() ? g : conjugated_group(std::move(g), out.cell, l.transform);
  out.ops.clear();
  for (const Operation& o : out.group.operations) out.ops.push_back(o.op);
  out.time_reversal.clear();
  out.magnetic = {};
  return out;
}

nlohmann::json layer_json(const LayerIdentification& l) {
  const SettingTransform& t = l.transform;
  auto q = [&](int num) { return Rational(num, t.den).str(); };
  nlohmann::json P = nlohmann::json::array();
  for (int i = 0; i < 3; ++i) P.push_back({q(t.P_num[i][0]), q(t.P_num[i][1]), q(t.P_num[i][2])});
  nlohmann::json ops = nlohmann::json::array();
  for (const Op& o : l.operations) ops.push_back(o.triplet());
  return {{"kind", "layer group"},
          {"number", l.number},
          {"hm", l.hm},
          {"space_group_number", l.space_group_number},
          // x_ITE = P (x - origin) + p
          {"transform",
           {{"P", P},
            {"p", {q(t.p_num[0]), q(t.p_num[1]), q(t.p_num[2])}},
            {"origin", {l.origin[0], l.origin[1], l.origin[2]}}}},
          {"z_centre", l.z_centre},
          {"thickness", l.thickness},
          {"vacuum", l.vacuum},
          {"operations", ops}};
}

std::string layer_text(const LayerIdentification& l) {
  const SettingTransform& t = l.transform;
  auto q = [&](int num) { return Rational(num, t.den).str(); };
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "layer group: %d %s (ITE), %zu operations; slab thickness %.3f A, vacuum %.3f A, centre z = "
                "%.5f\n",
                l.number, l.hm.c_str(), l.operations.size(), l.thickness, l.vacuum, l.z_centre);
  std::string out = buf;
  std::snprintf(buf, sizeof buf, "layer setting: x_ITE = P (x - (%.5f, %.5f, %.5f)) + p, P = [", l.origin[0],
                l.origin[1], l.origin[2]);
  out += buf;
  for (int i = 0; i < 3; ++i)
    out += q(t.P_num[i][0]) + " " + q(t.P_num[i][1]) + " " + q(t.P_num[i][2]) + (i < 2 ? "; " : "], p = (");
  out += q(t.p_num[0]) + ", " + q(t.p_num[1]) + ", " + q(t.p_num[2]) + ")\n";
  return out;
}

}  // namespace sgv
