#include "solver/section/vortex/wall_sheets.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "solver/common/error.hpp"

namespace ssfsrvm::section::vortex {

namespace {
// Length of the intersection of [a0, a1] and [b0, b1].
double overlap(double a0, double a1, double b0, double b1) { return std::max(0.0, std::min(a1, b1) - std::max(a0, b0)); }

// On a closed chain: f(panel, overlap) for every panel that [a, b] (within one period of [0, L)) covers,
// the parts beyond 0 and L taken round the chain.
template <class F>
void forEachCoveredPanel(const WallChain& w, double a, double b, F&& f) {
  const double L = w.arc.back();
  for (const double shift : {-L, 0.0, L}) {
    const double a1 = a + shift, b1 = b + shift;
    if (b1 <= 0 || a1 >= L) continue;
    for (std::size_t k = w.panelAt(std::max(a1, 0.0)); k < w.panels() && w.arc[k] < b1; ++k)
      f(k, overlap(a1, b1, w.arc[k], w.arc[k + 1]));
  }
}
}  // namespace

namespace {

// An open chain along the nodes: arclength and unit tangents (no flags).
WallChain alongNodes(std::vector<std::complex<double>> node) {
  WallChain w;
  w.node = std::move(node);
  const std::size_t n = w.node.size();
  w.arc.assign(n, 0.0);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const std::complex<double> dz = w.node[k + 1] - w.node[k];
    w.arc[k + 1] = w.arc[k] + std::abs(dz);
    w.tangent.push_back(dz / std::abs(dz));
  }
  return w;
}

}  // namespace

WallChain WallChain::of(const Domain& d, double band_depth, double corner_angle) {
  std::vector<cplx> nodes;
  for (int k : d.body) nodes.push_back(d.z[k]);
  WallChain w = alongNodes(std::move(nodes));
  const std::size_t n = w.node.size();
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const cplx mid = 0.5 * (w.node[k] + w.node[k + 1]);
    w.creates.push_back(mid.imag() <= -band_depth);
  }
  w.corner.assign(n, false);
  for (std::size_t k = 1; k + 1 < n; ++k) {
    // Left turn of the wall (the body on the left): positive at a convex corner. Anti-parallel panels
    // (a knife-edge tip) turn by pi either way.
    const cplx r = w.tangent[k] * std::conj(w.tangent[k - 1]);
    const double turn = std::atan2(r.imag(), r.real());
    w.corner[k] = turn > corner_angle || std::abs(turn) > std::numbers::pi - 1e-9;
  }
  return w;
}

WallChain WallChain::circle(double radius, int panels) {
  if (!(radius > 0) || panels < 3)
    throw InputError("wall sheets", fmt::format("circle of radius {} m and {} panels (need radius > 0, panels >= 3)", radius, panels));
  WallChain w;
  w.closed = true;
  const double dth = 2 * std::numbers::pi / panels;
  for (int k = 0; k <= panels; ++k) {
    w.node.push_back(k == panels ? w.node.front() : radius * std::exp(cplx(0, dth * k)));
    w.arc.push_back(radius * dth * k);
  }
  for (int k = 0; k < panels; ++k) w.tangent.push_back(cplx(0, 1) * std::exp(cplx(0, dth * (k + 0.5)))), w.creates.push_back(true);
  w.corner.assign(w.node.size(), false);
  return w;
}

void WallChain::save(CheckpointWriter& w) const {
  std::vector<double> c;
  for (cplx z : node) c.push_back(z.real()), c.push_back(z.imag());
  w.doubles(c);
  std::vector<double> flags;
  for (bool b : creates) flags.push_back(b ? 1 : 0);
  for (bool b : corner) flags.push_back(b ? 1 : 0);
  w.doubles(flags);
}

WallChain WallChain::restore(CheckpointReader& r) {
  const auto c = r.doubles(), flags = r.doubles();
  const std::size_t nodes = c.size() / 2;
  if (c.size() % 2 != 0 || (nodes > 0 && flags.size() != 2 * nodes - 1)) r.fail("a wall chain of inconsistent sizes");
  std::vector<cplx> z;
  for (std::size_t k = 0; k < nodes; ++k) z.emplace_back(c[2 * k], c[2 * k + 1]);
  WallChain w = alongNodes(std::move(z));
  for (std::size_t k = 0; k + 1 < nodes; ++k) w.creates.push_back(flags[k] != 0);
  for (std::size_t k = 0; k < nodes; ++k) w.corner.push_back(flags[nodes - 1 + k] != 0);
  return w;
}

double WallChain::wrap(double s) const {
  if (!closed) return s;
  const double L = arc.back();
  double r = std::fmod(s, L);
  if (r < 0) r += L;
  return r >= L ? 0.0 : r;  // r + L can round to L
}

std::size_t WallChain::panelAt(double s) const {
  if (closed) s = wrap(s);
  const auto it = std::upper_bound(arc.begin(), arc.end(), s);
  const std::ptrdiff_t k = (it - arc.begin()) - 1;
  return static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(k, 0, static_cast<std::ptrdiff_t>(panels()) - 1));
}

std::complex<double> WallChain::point(double s, double y) const {
  s = wrap(s);
  const std::size_t k = panelAt(s);
  return node[k] + (s - arc[k]) * tangent[k] + y * normal(k);
}

std::vector<double> WallSheets::wallDefect(const WallChain& w) const {
  std::vector<double> d(w.panels(), 0.0);
  if (w.closed) {
    for (std::size_t j = 0; j < s_.size(); ++j)
      forEachCoveredPanel(w, s_[j] - 0.5 * len_[j], s_[j] + 0.5 * len_[j],
                          [&](std::size_t k, double c) { d[k] += xi_[j] * c / w.length(k); });
    return d;
  }
  for (std::size_t j = 0; j < s_.size(); ++j) {
    const double a = s_[j] - 0.5 * len_[j], b = s_[j] + 0.5 * len_[j];
    for (std::size_t k = w.panelAt(a); k < w.panels() && w.arc[k] < b; ++k)
      d[k] += xi_[j] * overlap(a, b, w.arc[k], w.arc[k + 1]) / w.length(k);
  }
  return d;
}

double WallSheets::create(const WallChain& w, const std::vector<double>& outer_slip, double xi_max) {
  if (!(xi_max > 0)) throw InputError("wall sheets", fmt::format("largest sheet strength {} m/s (must be > 0)", xi_max));
  const auto defect = wallDefect(w);
  double created = 0;
  for (std::size_t k = 0; k < w.panels(); ++k) {
    if (!w.creates[k]) continue;
    const double xi = outer_slip[k] - defect[k];
    const double pieces = std::ceil(std::abs(xi) / xi_max);
    for (double p = 0; p < pieces; ++p) {
      s_.push_back(0.5 * (w.arc[k] + w.arc[k + 1])), y_.push_back(0.0), xi_.push_back(xi / pieces), len_.push_back(w.length(k));
      created += xi / pieces * w.length(k);
    }
  }
  return created;
}

void WallSheets::velocities(const WallChain& w, const std::vector<double>& U, std::vector<double>& u,
                            std::vector<double>& v) const {
  if (w.closed) {
    velocitiesClosed(w, U, u, v);
    return;
  }
  const std::size_t n = s_.size(), np = w.panels();
  std::vector<double> mid(np);
  for (std::size_t k = 0; k < np; ++k) mid[k] = 0.5 * (w.arc[k] + w.arc[k + 1]);
  auto outer = [&](double s) {  // U linear between the panel midpoints, constant beyond the end ones
    if (s <= mid.front()) return U.front();
    if (s >= mid.back()) return U.back();
    const std::size_t k = static_cast<std::size_t>(std::upper_bound(mid.begin(), mid.end(), s) - mid.begin()) - 1;
    const double a = (s - mid[k]) / (mid[k + 1] - mid[k]);
    return (1 - a) * U[k] + a * U[k + 1];
  };
  // The sheets in increasing s: sheet j meets a point p or an interval only if s_j is within half the
  // longest sheet of it (the sums below visit those, in increasing j for each i: the order is fixed).
  std::vector<std::size_t> order(n);
  for (std::size_t j = 0; j < n; ++j) order[j] = j;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s_[a] < s_[b]; });
  std::vector<double> sorted(n);
  for (std::size_t j = 0; j < n; ++j) sorted[j] = s_[order[j]];
  double half_max = 0;
  for (double l : len_) half_max = std::max(half_max, 0.5 * l);
  std::vector<std::size_t> near;
  auto neighbours = [&](double a, double b) {  // sheets whose centre is within half_max of [a, b]
    near.clear();
    const auto lo = std::lower_bound(sorted.begin(), sorted.end(), a - half_max) - sorted.begin();
    const auto hi = std::upper_bound(sorted.begin(), sorted.end(), b + half_max) - sorted.begin();
    for (auto m = lo; m < hi; ++m) near.push_back(order[static_cast<std::size_t>(m)]);
    std::sort(near.begin(), near.end());
  };
  // Q(p, y) = int_0^y u(p, y') dy' = U(p) y - sum_j xi_j [p in sheet j] min(y, y_j), over `near`.
  auto flux = [&](double p, double y) {
    double q = outer(p) * y;
    for (std::size_t j : near)
      if (std::abs(p - s_[j]) < 0.5 * len_[j]) q -= xi_[j] * std::min(y, y_[j]);
    return q;
  };
  u.assign(n, 0.0), v.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double a = s_[i] - 0.5 * len_[i], b = s_[i] + 0.5 * len_[i];
    neighbours(a, b);
    double du = 0.5 * xi_[i];
    for (std::size_t j : near)
      if (j != i && y_[j] > y_[i]) du += xi_[j] * overlap(a, b, s_[j] - 0.5 * len_[j], s_[j] + 0.5 * len_[j]) / len_[i];
    u[i] = outer(s_[i]) - du;
    v[i] = -(flux(b, y_[i]) - flux(a, y_[i])) / len_[i];
  }
}

void WallSheets::velocitiesClosed(const WallChain& w, const std::vector<double>& U, std::vector<double>& u,
                                  std::vector<double>& v) const {
  // As velocities() with every position taken round the chain: U periodic-linear between the panel
  // midpoints, and each neighbour at the image of its centre (s_j + m L) next to the point.
  const std::size_t n = s_.size(), np = w.panels();
  const double L = w.arc.back();
  std::vector<double> mid(np);
  for (std::size_t k = 0; k < np; ++k) mid[k] = 0.5 * (w.arc[k] + w.arc[k + 1]);
  auto outer = [&](double s) {
    s = w.wrap(s);
    if (s < mid.front() || s >= mid.back()) {
      const double a = (s < mid.front() ? s + L : s) - mid.back(), gap = mid.front() + L - mid.back();
      return (1 - a / gap) * U.back() + a / gap * U.front();
    }
    const std::size_t k = static_cast<std::size_t>(std::upper_bound(mid.begin(), mid.end(), s) - mid.begin()) - 1;
    const double a = (s - mid[k]) / (mid[k + 1] - mid[k]);
    return (1 - a) * U[k] + a * U[k + 1];
  };
  std::vector<std::size_t> order(n);
  for (std::size_t j = 0; j < n; ++j) order[j] = j;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s_[a] < s_[b]; });
  std::vector<double> sorted(n);
  for (std::size_t j = 0; j < n; ++j) sorted[j] = s_[order[j]];
  double half_max = 0;
  for (double l : len_) half_max = std::max(half_max, 0.5 * l);
  struct Near {
    std::size_t j;
    double centre;  // s_j + m L, the image next to the interval
  };
  std::vector<Near> near;
  auto neighbours = [&](double a, double b) {
    near.clear();
    for (const double shift : {-L, 0.0, L}) {
      const auto lo = std::lower_bound(sorted.begin(), sorted.end(), a - half_max - shift) - sorted.begin();
      const auto hi = std::upper_bound(sorted.begin(), sorted.end(), b + half_max - shift) - sorted.begin();
      for (auto m = lo; m < hi; ++m) near.push_back({order[static_cast<std::size_t>(m)], sorted[static_cast<std::size_t>(m)] + shift});
    }
    std::sort(near.begin(), near.end(), [](const Near& x, const Near& y) { return x.j < y.j || (x.j == y.j && x.centre < y.centre); });
  };
  auto flux = [&](double p, double y) {
    double q = outer(p) * y;
    for (const Near& m : near)
      if (std::abs(p - m.centre) < 0.5 * len_[m.j]) q -= xi_[m.j] * std::min(y, y_[m.j]);
    return q;
  };
  u.assign(n, 0.0), v.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double a = s_[i] - 0.5 * len_[i], b = s_[i] + 0.5 * len_[i];
    neighbours(a, b);
    double du = 0.5 * xi_[i];
    for (const Near& m : near)
      if (m.j != i && y_[m.j] > y_[i]) du += xi_[m.j] * overlap(a, b, m.centre - 0.5 * len_[m.j], m.centre + 0.5 * len_[m.j]) / len_[i];
    u[i] = outer(s_[i]) - du;
    v[i] = -(flux(b, y_[i]) - flux(a, y_[i])) / len_[i];
  }
}

double WallSheets::move(const WallChain& w, const std::vector<double>& u, const std::vector<double>& v, double dt,
                        RandomWalk& walk, std::vector<SheetRelease>& out) {
  const double sig = std::sqrt(2 * nu_ * dt);
  const std::size_t n = s_.size();
  std::vector<double> dy(n);
  for (std::size_t i = 0; i < n; i += 2) {
    double a, b;
    walk.normal2(a, b);
    dy[i] = sig * a;
    if (i + 1 < n) dy[i + 1] = sig * b;
  }
  double removed = 0;
  std::size_t kept = 0;
  if (w.closed) {
    // Round the chain: no ends and no corners; release above the layer.
    for (std::size_t i = 0; i < n; ++i) {
      const double s0 = s_[i], s1 = w.wrap(s0 + dt * u[i]);
      const double y1 = std::abs(y_[i] + dt * v[i] + dy[i]);
      const double gamma = xi_[i] * len_[i];
      const cplx vel = u[i] * w.tangent[w.panelAt(s0)] + v[i] * w.normal(w.panelAt(s0));
      if (!w.creates[w.panelAt(s1)]) {
        removed += gamma;
        continue;
      }
      if (y1 > thickness_) {
        out.push_back({w.point(s1, y1), gamma, vel, s1, y1});
        continue;
      }
      s_[kept] = s1, y_[kept] = y1, xi_[kept] = xi_[i], len_[kept] = len_[i], ++kept;
    }
    s_.resize(kept), y_.resize(kept), xi_.resize(kept), len_.resize(kept);
    return removed;
  }
  const double end = w.arc.back();
  for (std::size_t i = 0; i < n; ++i) {
    const double s0 = s_[i], s1 = s0 + dt * u[i];
    const double y1 = std::abs(y_[i] + dt * v[i] + dy[i]);
    const double gamma = xi_[i] * len_[i];
    const cplx vel = u[i] * w.tangent[w.panelAt(s0)] + v[i] * w.normal(w.panelAt(s0));
    // A convex corner between s0 and s1: released there, on the side of the panel it leaves.
    std::size_t k0 = w.panelAt(s0), k1 = w.panelAt(std::clamp(s1, 0.0, end));
    bool released = false;
    if (k1 != k0) {
      const std::size_t lo = std::min(k0, k1) + 1, hi = std::max(k0, k1);
      for (std::size_t c = k1 > k0 ? lo : hi; c >= lo && c <= hi; c = k1 > k0 ? c + 1 : c - 1)
        if (w.corner[c]) {
          // Along the panel it leaves, extended past the corner (the separating shear layer leaves the
          // wall tangentially): the corner + the rest of the move along that panel's t + y n.
          const std::size_t from = k1 > k0 ? c - 1 : c;
          out.push_back({w.node[c] + (s1 - w.arc[c]) * w.tangent[from] + y1 * w.normal(from), gamma, vel});
          released = true;
          break;
        }
    }
    if (released) continue;
    if (s1 <= 0 || s1 >= end || !w.creates[k1]) {
      removed += gamma;  // the shear-free surface band (or past the waterline)
      continue;
    }
    if (y1 > thickness_) {
      out.push_back({w.point(s1, y1), gamma, vel});
      continue;
    }
    s_[kept] = s1, y_[kept] = y1, xi_[kept] = xi_[i], len_[kept] = len_[i], ++kept;
  }
  s_.resize(kept), y_.resize(kept), xi_.resize(kept), len_.resize(kept);
  return removed;
}

std::vector<double> WallSheets::wallVorticity(const WallChain& w, double dt) const {
  std::vector<double> om(w.panels(), 0.0);
  const double h = std::sqrt(4 * nu_ * dt);
  if (!(h > 0)) return om;
  if (w.closed) {
    for (std::size_t j = 0; j < s_.size(); ++j) {
      const double density = xi_[j] * 2 * std::exp(-y_[j] * y_[j] / (h * h)) / (std::sqrt(std::numbers::pi) * h);
      forEachCoveredPanel(w, s_[j] - 0.5 * len_[j], s_[j] + 0.5 * len_[j],
                          [&](std::size_t k, double c) { om[k] += density * c / w.length(k); });
    }
    return om;
  }
  for (std::size_t j = 0; j < s_.size(); ++j) {
    const double a = s_[j] - 0.5 * len_[j], b = s_[j] + 0.5 * len_[j];
    const double density = xi_[j] * 2 * std::exp(-y_[j] * y_[j] / (h * h)) / (std::sqrt(std::numbers::pi) * h);
    for (std::size_t k = w.panelAt(a); k < w.panels() && w.arc[k] < b; ++k)
      om[k] += density * overlap(a, b, w.arc[k], w.arc[k + 1]) / w.length(k);
  }
  return om;
}

double WallSheets::circulation() const {
  double g = 0;
  for (std::size_t j = 0; j < s_.size(); ++j) g += xi_[j] * len_[j];
  return g;
}

void WallSheets::set(std::vector<double> s, std::vector<double> y, std::vector<double> xi, std::vector<double> len) {
  if (y.size() != s.size() || xi.size() != s.size() || len.size() != s.size())
    throw InputError("wall sheets", fmt::format("{} arclengths, {} heights, {} strengths and {} lengths", s.size(), y.size(),
                                                xi.size(), len.size()));
  for (std::size_t j = 0; j < y.size(); ++j)
    if (!(y[j] >= 0) || !(len[j] > 0))
      throw InputError("wall sheets", fmt::format("sheet {}: height {} and length {} (need height >= 0, length > 0)", j, y[j], len[j]));
  s_ = std::move(s), y_ = std::move(y), xi_ = std::move(xi), len_ = std::move(len);
}

void WallSheets::save(CheckpointWriter& w) const {
  w.tag("wall-sheets");
  w.f64(nu_), w.f64(thickness_);
  w.doubles(s_), w.doubles(y_), w.doubles(xi_), w.doubles(len_);
}

void WallSheets::restore(CheckpointReader& r) {
  r.expect("wall-sheets");
  const double nu = r.f64(), thickness = r.f64();
  if (nu != nu_ || thickness != thickness_) r.fail("wall sheets of another viscosity or layer thickness");
  s_ = r.doubles(), y_ = r.doubles(), xi_ = r.doubles(), len_ = r.doubles();
  if (y_.size() != s_.size() || xi_.size() != s_.size() || len_.size() != s_.size()) r.fail("wall sheets of unequal lists");
}

}  // namespace ssfsrvm::section::vortex
