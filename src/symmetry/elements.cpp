// Enumeration of the symmetry elements that meet a box of cells (ITA 2016 1.2.3).
// For each operation (W, w) of the general position and each lattice translation t that can move its element
// into the box, the element of (W, w + t): its location is linear in t, so four analyses per operation give
// it for every t; the t worth trying follow exactly from the box (no search radius to guess).
#include "sgv/symmetry/elements.hpp"

#include <algorithm>
#include <cstdint>
#include <map>
#include <set>
#include <stdexcept>

#include "element_internal.hpp"

namespace sgv {

using namespace detail;

namespace {

enum Category { kPlane, kRotationLine, kScrewLine, kInversionPoint, kRotoinversion };

using Key = std::vector<std::int64_t>;

void push(Key& k, const Rational& r) {
  k.push_back(r.num), k.push_back(r.den);
}
void push(Key& k, const RVec3& v) {
  for (const auto& r : v) push(k, r);
}
void push(Key& k, const IVec3& v) {
  for (int c : v) k.push_back(c);
}

RVec3 add_scaled(RVec3 a, const RVec3& b, Rational s) {
  if (!s.is_zero())
    for (int i = 0; i < 3; ++i) a[i] += b[i] * s;
  return a;
}

std::array<RVec3, 8> box_corners(const Box& b) {
  std::array<RVec3, 8> c;
  for (int n = 0; n < 8; ++n)
    for (int i = 0; i < 3; ++i) c[n][i] = Rational((n >> i) & 1 ? b.hi[i] : b.lo[i]);
  return c;
}

bool in_box(const RVec3& x, const Box& b) {
  for (int i = 0; i < 3; ++i)
    if (x[i] < Rational(b.lo[i]) || x[i] > Rational(b.hi[i])) return false;
  return true;
}

// The line p + s u clipped to the box (slab method). Positive length required unless allow_point.
bool clip_line(const RVec3& p, const IVec3& u, const Box& b, bool allow_point, RVec3& e0, RVec3& e1) {
  bool bounded = false;
  Rational smin, smax;
  for (int i = 0; i < 3; ++i) {
    if (u[i] == 0) {
      if (p[i] < Rational(b.lo[i]) || p[i] > Rational(b.hi[i])) return false;
      continue;
    }
    Rational s0 = (Rational(b.lo[i]) - p[i]) / Rational(u[i]),
             s1 = (Rational(b.hi[i]) - p[i]) / Rational(u[i]);
    if (s1 < s0) std::swap(s0, s1);
    if (!bounded || s0 > smin) smin = s0;
    if (!bounded || s1 < smax) smax = s1;
    bounded = true;
  }
  if (smax < smin || (smax == smin && !allow_point)) return false;
  for (int i = 0; i < 3; ++i) {
    e0[i] = p[i] + smin * Rational(u[i]);
    e1[i] = p[i] + smax * Rational(u[i]);
  }
  return true;
}

// The plane row . x = d clipped to the box: a convex polygon, vertices in order; empty unless its area > 0.
std::vector<RVec3> clip_plane(const IVec3& row, Rational d, const Box& b) {
  auto c = box_corners(b);
  std::vector<RVec3> pts;
  auto add = [&](const RVec3& x) {
    if (std::find(pts.begin(), pts.end(), x) == pts.end()) pts.push_back(x);
  };
  for (int n = 0; n < 8; ++n)
    for (int i = 0; i < 3; ++i) {
      if ((n >> i) & 1) continue;
      const RVec3& a = c[n];
      const RVec3& e = c[n | (1 << i)];
      Rational fa = dot(row, a) - d, fb = dot(row, e) - d;
      if (fa.is_zero()) add(a);
      if (fb.is_zero()) add(e);
      if (fa.sign() * fb.sign() < 0) {
        RVec3 x = a;
        x[i] = a[i] + (e[i] - a[i]) * (fa / (fa - fb));
        add(x);
      }
    }
  if (pts.size() < 3) return {};
  int drop = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(row[i]) > std::abs(row[drop])) drop = i;
  int ix = (drop + 1) % 3, iy = (drop + 2) % 3;
  Rational cx, cy;
  for (const auto& p : pts) cx += p[ix], cy += p[iy];
  cx = cx / Rational(static_cast<std::int64_t>(pts.size()));
  cy = cy / Rational(static_cast<std::int64_t>(pts.size()));
  auto before = [&](const RVec3& p, const RVec3& q) {  // exact angular order around the centroid
    Rational px = p[ix] - cx, py = p[iy] - cy, qx = q[ix] - cx, qy = q[iy] - cy;
    int hp = (py.sign() > 0 || (py.is_zero() && px.sign() > 0)) ? 0 : 1;
    int hq = (qy.sign() > 0 || (qy.is_zero() && qx.sign() > 0)) ? 0 : 1;
    if (hp != hq) return hp < hq;
    return (px * qy - py * qx).sign() > 0;
  };
  std::sort(pts.begin(), pts.end(), before);
  return pts;
}

// Integer range [ceil(min), floor(max)] of component i over a set of rational vectors.
std::pair<std::int64_t, std::int64_t> int_range(const std::vector<RVec3>& v, int i) {
  Rational lo = v[0][i], hi = v[0][i];
  for (const auto& x : v) lo = std::min(lo, x[i]), hi = std::max(hi, x[i]);
  return {-((-lo).floor()), hi.floor()};
}

// Smallest lambda > 0 with lambda * u a lattice vector (centring included): u / m for the largest m.
Rational lattice_period(const IVec3& u, const std::vector<Op>& centring) {
  for (int m = 12; m > 1; --m)
    for (const Op& c : centring) {
      bool ok = true;
      for (int i = 0; i < 3 && ok; ++i) ok = (Rational(u[i], m) - Rational::from24(c.tran[i])).is_integer();
      if (ok) return Rational(1, m);
    }
  return Rational(1);
}

// Rotation angle in units of 1/12 turn for ordering 6+, 3+, 4+ ... 2 ... 4-, 3-, 6- as ITA lists them.
int angle_key(const OpInfo& o) {
  int n = o.order;
  if (o.type == OpType::Reflection || o.type == OpType::BarOne || o.type == OpType::Two || n <= 1) return 6;
  int a = 12 / n;
  return o.sense == Sense::Minus ? 12 - a : a;
}

struct Accumulator {
  Category cat{};
  std::set<Op> ops;
  std::vector<RVec3> clip;
};

}  // namespace

std::vector<SymmetryElement> enumerate_elements(std::span<const Op> input, const Box& box) {
  for (int i = 0; i < 3; ++i)
    if (box.hi[i] <= box.lo[i]) throw std::invalid_argument("enumerate_elements: empty box");
  const IMat3 I{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  std::set<Op> unique;
  for (const Op& op : input) unique.insert(op.wrapped());
  std::vector<Op> centring;
  for (const Op& op : unique)
    if (op.rot == I) centring.push_back(op);
  const auto corners = box_corners(box);
  std::map<Key, Accumulator> found;
  // the lattice translations worth trying along direction i: none but 0 off the lattice
  auto lattice_range = [&](const std::vector<RVec3>& ts, int i) {
    return box.periodic[i] ? int_range(ts, i) : std::pair<std::int64_t, std::int64_t>{0, 0};
  };

  // responses to unit translations, per rotation part W (shared by the ops that differ by a centring or
  // lattice translation): location and intrinsic part are linear in w
  std::map<IMat3, std::array<OpInfo, 3>> units;
  for (const Op& op : unique) {
    if (op.rot == I) continue;
    const IMat3& W = op.rot;
    const OpInfo a0 = analyze_op(op);
    auto [at, is_new] = units.try_emplace(W);
    const std::array<OpInfo, 3>& unit = at->second;
    if (is_new)
      for (int i = 0; i < 3; ++i) {
        Op e;
        e.rot = W;
        e.tran = IVec3{};
        e.tran[i] = kDen;
        at->second[i] = analyze_op(e);
      }
    const RVec3 w = to_rvec(op.tran);
    IMat3 WmI = W;
    for (int i = 0; i < 3; ++i) WmI[i][i] -= 1;
    auto minus_WmI = [&](const RVec3& x) {
      RVec3 y = mat_vec(WmI, x);
      for (auto& c : y) c = -c;
      return y;
    };
    auto with_t = [&](const IVec3& t, const IVec3& extra24) {
      Op o = op;
      for (int i = 0; i < 3; ++i) o.tran[i] += kDen * t[i] + extra24[i];
      return o;
    };

    if (a0.type == OpType::BarOne || (op.det() < 0 && a0.type != OpType::Reflection)) {
      // inversion centre or rotoinversion: the inversion point x(t) = x0 + N t; t = -(W - I) x - w over the
      // box
      bool inversion = a0.type == OpType::BarOne;
      std::vector<RVec3> ts;
      for (const auto& c : corners) {
        RVec3 y = minus_WmI(c);
        for (int i = 0; i < 3; ++i) y[i] -= w[i];
        ts.push_back(y);
      }
      auto r0 = lattice_range(ts, 0), r1 = lattice_range(ts, 1), r2 = lattice_range(ts, 2);
      for (auto t0 = r0.first; t0 <= r0.second; ++t0)
        for (auto t1 = r1.first; t1 <= r1.second; ++t1)
          for (auto t2 = r2.first; t2 <= r2.second; ++t2) {
            IVec3 t{static_cast<int>(t0), static_cast<int>(t1), static_cast<int>(t2)};
            RVec3 x = a0.location.point;
            for (int i = 0; i < 3; ++i) x = add_scaled(x, unit[i].location.point, Rational(t[i]));
            if (!in_box(x, box)) continue;
            Key k{inversion ? kInversionPoint : kRotoinversion};
            if (!inversion) push(k, a0.axis);
            push(k, x);
            auto& acc = found[k];
            if (acc.ops.empty()) {
              acc.cat = inversion ? kInversionPoint : kRotoinversion;
              if (inversion) {
                acc.clip = {x};
              } else {
                RVec3 e0, e1;
                clip_line(x, a0.axis, box, true, e0, e1);
                acc.clip = {e0, e1};
              }
            }
            acc.ops.insert(with_t(t, {0, 0, 0}));
          }
    } else if (a0.type == OpType::Reflection) {
      // plane row . x = d0 + (row . t) / 2 for t = m e_i with row_i = +-1; glide g(t) = g0 + m P e_i
      const IVec3 row = a0.location.plane_row;
      const Rational d0 = a0.location.plane_d;
      int ui = -1;
      for (int i = 0; i < 3 && ui < 0; ++i)
        if (std::abs(row[i]) == 1) ui = i;
      if (ui < 0) throw std::runtime_error("enumerate_elements: unsupported plane orientation " + a0.ita);
      const PlaneGeometry geo = plane_geometry(row, d0);
      Rational dmin = dot(row, corners[0]), dmax = dmin;
      for (const auto& c : corners) dmin = std::min(dmin, dot(row, c)), dmax = std::max(dmax, dot(row, c));
      // m . row_i / 2 in [dmin - d0, dmax - d0]
      Rational m0 = (dmin - d0) * Rational(2 * row[ui]), m1 = (dmax - d0) * Rational(2 * row[ui]);
      if (m1 < m0) std::swap(m0, m1);
      const auto m_lo = box.periodic[ui] ? -((-m0).floor()) : 0, m_hi = box.periodic[ui] ? m1.floor() : 0;
      for (auto m = m_lo; m <= m_hi; ++m) {
        Rational d = d0 + Rational(m * row[ui], 2);
        auto poly = clip_plane(row, d, box);
        if (poly.empty()) continue;
        IVec3 t{};
        t[ui] = static_cast<int>(m);
        RVec3 g = add_scaled(a0.intrinsic, unit[ui].intrinsic, Rational(m));
        // reduce the glide modulo the plane's integer lattice: g = alpha b0 + beta b1, alpha, beta in [0, 1)
        const IVec3& b0 = geo.basis[0];
        const IVec3& b1 = geo.basis[1];
        int i0 = 0, i1 = 0;
        for (int i = 0; i < 3; ++i) {
          if (b0[i] != 0 && b1[i] == 0) i0 = i;
          if (b1[i] != 0) i1 = i;
        }
        Rational alpha = g[i0] / Rational(b0[i0]);
        Rational beta = (g[i1] - alpha * Rational(b0[i1])) / Rational(b1[i1]);
        IVec3 shift24{};
        for (int i = 0; i < 3; ++i)
          shift24[i] = static_cast<int>(-kDen * (alpha.floor() * b0[i] + beta.floor() * b1[i]));
        Key k{kPlane};
        push(k, row);
        push(k, d);
        auto& acc = found[k];
        if (acc.ops.empty()) acc.cat = kPlane, acc.clip = poly;
        acc.ops.insert(with_t(t, shift24));
      }
    } else {
      // rotation or screw rotation: canonical point p(t) = p0 + L t, screw g(t) = g0 + P t, t_k = 0 with
      // |u_k| = 1 (t along u leaves the line); t = A(-(W - I) x - w_l) for x on the line in the box.
      const IVec3 u = a0.axis;
      int k = -1;
      for (int i = 0; i < 3 && k < 0; ++i)
        if (std::abs(u[i]) == 1) k = i;
      if (k < 0) throw std::runtime_error("enumerate_elements: unsupported axis direction " + a0.ita);
      RVec3 wl;
      for (int i = 0; i < 3; ++i) wl[i] = w[i] - a0.intrinsic[i];
      std::vector<RVec3> ts;
      for (const auto& c : corners) {
        RVec3 y = minus_WmI(c);
        for (int i = 0; i < 3; ++i) y[i] -= wl[i];
        Rational sk = y[k] / Rational(u[k]);
        for (int i = 0; i < 3; ++i) y[i] -= sk * Rational(u[i]);
        ts.push_back(y);
      }
      int ia = (k + 1) % 3, ib = (k + 2) % 3;
      auto ra = lattice_range(ts, ia), rb = lattice_range(ts, ib);
      const Rational lambda = lattice_period(u, centring);
      int um = u[0] != 0 ? 0 : (u[1] != 0 ? 1 : 2);
      for (auto ta = ra.first; ta <= ra.second; ++ta)
        for (auto tb = rb.first; tb <= rb.second; ++tb) {
          IVec3 t{};
          t[ia] = static_cast<int>(ta);
          t[ib] = static_cast<int>(tb);
          RVec3 p = a0.location.point;
          for (int i = 0; i < 3; ++i) p = add_scaled(p, unit[i].location.point, Rational(t[i]));
          RVec3 e0, e1;
          if (!clip_line(p, u, box, false, e0, e1)) continue;
          RVec3 g = a0.intrinsic;
          for (int i = 0; i < 3; ++i) g = add_scaled(g, unit[i].intrinsic, Rational(t[i]));
          Rational s = g[um] / Rational(u[um]);
          IVec3 shift24{};
          for (int i = 0; i < 3; ++i) shift24[i] = static_cast<int>(-kDen * s.floor() * u[i]);
          bool rotation = (s.frac() / lambda).is_integer();
          Key key{rotation ? kRotationLine : kScrewLine};
          push(key, u);
          push(key, p);
          auto& acc = found[key];
          if (acc.ops.empty()) acc.cat = rotation ? kRotationLine : kScrewLine, acc.clip = {e0, e1};
          acc.ops.insert(with_t(t, shift24));
        }
    }
  }

  std::vector<SymmetryElement> out;
  out.reserve(found.size());
  for (auto& [key, acc] : found) {
    SymmetryElement el;
    for (const Op& o : acc.ops) el.operations.push_back(analyze_op(o, centring));
    std::stable_sort(el.operations.begin(), el.operations.end(), [](const OpInfo& a, const OpInfo& b) {
      if (a.glide || b.glide) return (a.glide == 'm' ? ' ' : a.glide) < (b.glide == 'm' ? ' ' : b.glide);
      return angle_key(a) < angle_key(b);
    });
    const OpInfo& first = el.operations.front();
    el.location = first.location;
    el.clip = acc.clip;
    for (const auto& o : el.operations) el.order = std::max(el.order, o.order);
    const std::string& text = first.location.text;
    switch (acc.cat) {
      case kPlane: {
        bool mirror = first.glide == 'm';
        el.kind = mirror ? ElementKind::Mirror : ElementKind::Glide;
        el.symbol = std::string(1, mirror ? 'm' : first.glide_letter());
        el.order = 2;
        el.label = mirror ? "mirror " + text : "glide " + el.symbol + " " + text;
        break;
      }
      case kRotationLine:
        el.kind = ElementKind::Rotation;
        el.symbol = std::to_string(el.order);
        el.label = el.symbol + "-fold " + text;
        break;
      case kScrewLine: {
        el.kind = ElementKind::Screw;
        const IVec3 u = first.axis;
        Rational lambda = lattice_period(u, centring);
        int um = u[0] != 0 ? 0 : (u[1] != 0 ? 1 : 2);
        int j = 0;
        for (const auto& o : el.operations)
          if (o.order == el.order && o.sense != Sense::Minus) {
            Rational s = (o.intrinsic[um] / Rational(u[um])).frac();
            Rational f = s / lambda;
            f = f - Rational(f.floor());
            j = static_cast<int>((f * Rational(el.order)).floor());
            break;
          }
        el.symbol = std::to_string(el.order) + "_" + std::to_string(j);
        el.label = "screw " + el.symbol + " " + text;
        break;
      }
      case kInversionPoint:
        el.kind = ElementKind::Inversion;
        el.symbol = "-1";
        el.label = "inversion " + text;
        break;
      case kRotoinversion:
        el.kind = ElementKind::Rotoinversion;
        el.symbol = to_string(first.type);
        el.label = "rotoinversion " + el.symbol + " " + text;
        break;
    }
    if (el.label.size() > 63) el.label.resize(63);
    out.push_back(std::move(el));
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const SymmetryElement& a, const SymmetryElement& b) { return a.kind < b.kind; });
  return out;
}

}  // namespace sgv
