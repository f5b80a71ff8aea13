#include "solver/fast/potential.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "solver/fast/treecode.hpp"
#include "solver/fast/vector_math.hpp"

namespace ssfsrvm::fast {

namespace {
using cplx = std::complex<double>;
constexpr double kPi = std::numbers::pi;
// Acceptance and leaf size of the treecode (the error is set by the order, treecodeOrder).
constexpr double kTheta = 0.5;
constexpr int kLeaf = 32;

// E1(x) for the fast path's near field, 2e-14 relative on (0, 40) against std::expint and twice as
// fast: the series -gamma - ln x + sum_k (-1)^(k+1) x^k / (k k!) below 2, above it the continued
// fraction e^-x / (x + 1 - 1 / (x + 3 - 4 / (x + 5 - ...))) evaluated backwards from a depth that
// shrinks with x (tests/solver/fast/test_potential.cpp).
const std::array<double, 31> kE1Series = [] {
  std::array<double, 31> c{};
  double f = 1;
  for (int k = 1; k <= 30; ++k) f *= k, c[static_cast<std::size_t>(k)] = ((k % 2) != 0 ? 1.0 : -1.0) / (k * f);
  return c;
}();
}  // namespace

double expintE1(double x) {
  if (x < 2.0) {
    double s = kE1Series[30];
    for (std::size_t k = 29; k >= 1; --k) s = s * x + kE1Series[k];
    return -std::numbers::egamma - std::log(x) + s * x;
  }
  const int depth = x < 4 ? 40 : x < 8 ? 22 : 14;
  double f = x + 2 * depth + 1;
  for (int k = depth; k >= 1; --k) f = x + 2 * k - 1 - static_cast<double>(k) * k / f;
  return std::exp(-x) / f;
}

namespace {
// Ein on [0, kEinMax]: kEinCells intervals of width 1 / kEinPerUnit, on each a polynomial of degree
// kEinDegree in t = 2 (x - x_mid) * kEinPerUnit (t in [-1, 1]), from Chebyshev interpolation of the
// reference below at kEinDegree + 1 nodes (Ein is entire: the interpolation error on an interval of
// width 1/4 is far below round-off at this degree; the test measures the table).
constexpr int kEinPerUnit = 4, kEinDegree = 11;
constexpr int kEinCells = static_cast<int>(kEinMax) * kEinPerUnit;
constexpr int kEinCoeffs = kEinDegree + 1;

// Reference Ein: the series in long double below 2 (its terms stay below 1 there: no cancellation),
// E1 + gamma + ln x above (E1 < 0.05 there, so its relative error is negligible in the sum).
double einReference(double x) {
  if (x < 2.0) {
    long double s = 0, term = 1;
    for (int k = 1; k < 60; ++k) {
      term *= static_cast<long double>(x) / k;  // x^k / k!
      s += ((k % 2) != 0 ? 1.0L : -1.0L) * term / k;
    }
    return static_cast<double>(s);
  }
  return -std::expint(-x) + std::numbers::egamma + std::log(x);
}

const std::vector<double>& einTable() {
  static const std::vector<double> table = [] {
    std::vector<double> tab(static_cast<std::size_t>(kEinCells) * kEinCoeffs, 0.0);
    const int n = kEinCoeffs;
    for (int cell = 0; cell < kEinCells; ++cell) {
      const double mid = (cell + 0.5) / kEinPerUnit, half = 0.5 / kEinPerUnit;
      // Chebyshev coefficients c_k from the values at the Chebyshev nodes ...
      std::vector<double> f(static_cast<std::size_t>(n)), c(static_cast<std::size_t>(n), 0.0);
      for (int j = 0; j < n; ++j) f[static_cast<std::size_t>(j)] = einReference(mid + half * std::cos(kPi * (j + 0.5) / n));
      for (int k = 0; k < n; ++k) {
        double s = 0;
        for (int j = 0; j < n; ++j) s += f[static_cast<std::size_t>(j)] * std::cos(kPi * k * (j + 0.5) / n);
        c[static_cast<std::size_t>(k)] = (k == 0 ? 1.0 : 2.0) * s / n;
      }
      // ... to monomials in t: T_0 = 1, T_1 = t, T_{k+1} = 2 t T_k - T_{k-1}.
      std::vector<double> tm1(static_cast<std::size_t>(n), 0.0), t0(static_cast<std::size_t>(n), 0.0), t1(static_cast<std::size_t>(n));
      double* a = &tab[static_cast<std::size_t>(cell) * n];
      tm1[0] = 1;  // T_0
      t0[1] = 1;   // T_1
      for (int k = 0; k < n; ++k) {
        const auto& T = k == 0 ? tm1 : t0;
        for (int i = 0; i < n; ++i) a[i] += c[static_cast<std::size_t>(k)] * T[static_cast<std::size_t>(i)];
        if (k == 0) continue;
        for (int i = 0; i < n; ++i) t1[static_cast<std::size_t>(i)] = (i > 0 ? 2 * t0[static_cast<std::size_t>(i - 1)] : 0.0) - tm1[static_cast<std::size_t>(i)];
        tm1 = t0, t0 = t1;
      }
    }
    return tab;
  }();
  return table;
}

inline double einFromTable(const double* table, double x) {
  const double u = x * kEinPerUnit;
  const int cell = std::min(static_cast<int>(u), kEinCells - 1);
  const double t = 2 * (u - cell) - 1;
  const double* a = table + static_cast<std::size_t>(cell) * kEinCoeffs;
  double s = a[kEinDegree];
  for (int k = kEinDegree - 1; k >= 0; --k) s = s * t + a[k];
  return s;
}
}  // namespace

double ein(double x) {
  if (!(x >= 0 && x <= kEinMax)) return std::numeric_limits<double>::quiet_NaN();
  return einFromTable(einTable().data(), x);
}

namespace {
// One blob's (phi, psi) as the direct sum of StationVortices forms it.
inline void pairPotential(cplx zi, cplx zj, cplx c, double d2, double g, double& phi, double& psi) {
  const cplx d = zi - zj;
  const double a = std::arg(d / (zi - c));
  const double r2 = std::norm(d), x = r2 / d2;
  double lr;
  if (x < 1e-12) lr = 0.5 * std::log(d2) - 0.5 * std::numbers::egamma;
  else lr = 0.5 * std::log(r2) + (x < 40 ? -0.5 * std::expint(-x) : 0.0);
  phi += g * a / (2 * kPi);
  psi -= g * (lr - std::log(std::abs(zi - c))) / (2 * kPi);
}
}  // namespace

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define SSFSRVM_POT_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define SSFSRVM_POT_CLONES
#endif

// The far cells of one target (lanes: the cells; moments A_k / k, cell-major with stride P, real and
// imaginary parts apart): s = sum_{k >= 1} (A_k / k) t^k, t = h / (z - c_S), by Horner over k with the
// cells inside (a loop of gathers the compiler vectorises). (tr, ti) hold t and are overwritten.
SSFSRVM_POT_CLONES void farSeriesOverCells(const double* __restrict ar, const double* __restrict ai, std::size_t P, int p,
                                           const std::int32_t* __restrict ids, std::size_t nf, const double* __restrict tr,
                                           const double* __restrict ti, double* __restrict sr, double* __restrict si) {
#pragma omp simd
  for (std::size_t c = 0; c < nf; ++c) sr[c] = 0, si[c] = 0;
  for (int k = p - 1; k >= 1; --k) {
    const auto kk = static_cast<std::size_t>(k);
#pragma omp simd
    for (std::size_t c = 0; c < nf; ++c) {
      const std::size_t o = static_cast<std::size_t>(ids[c]) * P + kk;
      const double u = sr[c] + ar[o], v = si[c] + ai[o];
      sr[c] = u * tr[c] - v * ti[c], si[c] = u * ti[c] + v * tr[c];
    }
  }
}

// The near blobs' exact kernel at one target, summed: phi += g arg, psi -= g (ln r + E1 / 2), with
// ln r + E1(x) / 2 = (ln delta^2 - gamma + Ein(x)) / 2 below x_cut (Ein from its table) and ln r above.
SSFSRVM_POT_CLONES void nearBlobSum(const double* __restrict gj, const double* __restrict r2s, const double* __restrict args,
                                    const double* __restrict logs_r2, std::size_t nn, double inv_d2, double x_cut,
                                    double log_core, const double* __restrict table, double& phi_out, double& psi_out,
                                    double& g_out) {
  double phi = 0, psi = 0, gn = 0;
#pragma omp simd reduction(+ : phi, psi, gn)
  for (std::size_t e = 0; e < nn; ++e) {
    const double x = r2s[e] * inv_d2;
    // Ein's cell (x < x_cut <= kEinMax where it is used; clamped so that far pairs index the table safely).
    const double u = std::min(x, x_cut) * kEinPerUnit;
    const int cell = std::min(static_cast<int>(u), kEinCells - 1);
    const double t = 2 * (u - cell) - 1;
    const double* a = table + static_cast<std::size_t>(cell) * kEinCoeffs;
    double ein_x = a[kEinDegree];
    for (int k = kEinDegree - 1; k >= 0; --k) ein_x = ein_x * t + a[k];
    const double lr = x < x_cut ? 0.5 * (log_core + ein_x) : 0.5 * logs_r2[e];
    phi += gj[e] * args[e];
    psi -= gj[e] * lr;
    gn += gj[e];
  }
  phi_out += phi, psi_out += psi, g_out += gn;
}

void blobPotential(const std::vector<cplx>& zb, const std::vector<double>& g, double core, cplx c,
                   const std::vector<cplx>& z, std::vector<cplx>& f, double tol) {
  if (g.size() != zb.size()) throw std::invalid_argument("blobPotential: positions and circulations differ in size");
  f.assign(z.size(), cplx(0));
  if (zb.empty()) return;
  const double d2 = core * core;
  if (!(tol > 0)) {
    for (std::size_t i = 0; i < z.size(); ++i) {
      double phi = 0, psi = 0;
      for (std::size_t j = 0; j < zb.size(); ++j) pairPotential(z[i], zb[j], c, d2, g[j], phi, psi);
      f[i] = {phi, psi};
    }
    return;
  }
  const SourceTree tree(zb, {}, kLeaf);
  const int p = treecodeOrder(tol, kTheta);
  const auto P = static_cast<std::size_t>(p);
  std::vector<cplx> A;
  const auto& order = tree.order();
  tree.pointMoments(
      p,
      [&](const SourceTree::Cell& cl, SourceTree::PointCharges& pc) {
        for (std::uint32_t k = cl.b; k < cl.e; ++k) pc.add(zb[order[k]], g[order[k]]);
      },
      A);
  // Beyond reach the E1 term is below e^-x / x < tol / 7.
  const double reach = core * std::sqrt(std::log(1.0 / std::min(tol, 0.1)) + 2.0);
  // Near pairs beyond x_cut = |z - z_j|^2 / delta^2 drop the E1 term as the far cells do.
  const double x_cut = std::min(40.0, std::log(1.0 / std::min(tol, 0.1)) + 2.0);
  const auto& cells = tree.cells();
  const double* ein_table = einTable().data();
  // ln r + E1(x) / 2 = (ln delta^2 - gamma + Ein(x)) / 2 below x_cut; Ein(0) = 0 is the x -> 0 limit.
  const double log_core = std::log(d2) - std::numbers::egamma;
  // The moments as A_k / k in real and imaginary parts (the far series' coefficients), A_0 real.
  std::vector<double> a_re(A.size()), a_im(A.size());
  for (std::size_t i = 0; i < A.size(); ++i) {
    const double kk = static_cast<double>(std::max<std::size_t>(i % P, 1));
    a_re[i] = A[i].real() / kk, a_im[i] = A[i].imag() / kk;
  }
  // The branch test below in cosines: |arg w| < pi - 1e-3 - asin(s) with s = r / dist <= kTheta, i.e.
  // Re w > -|w| cos(1e-3 + asin s) = -|w| (cos(1e-3) sqrt(1 - s^2) - sin(1e-3) s): no atan2, no asin.
  const double cos_margin = std::cos(1e-3), sin_margin = std::sin(1e-3);
  std::vector<std::uint32_t> near;
  std::vector<std::int32_t> far;
  std::vector<double> dre, dim, r2s, args, logs_r2, gj, tr, ti, fr, fi, fre, fim, fratio, fargs, flogs;
  for (std::size_t i = 0; i < z.size(); ++i) {
    const cplx zi = z[i], zc = zi - c, zc_conj = std::conj(zc);
    const double zc_abs = std::abs(zc);
    double phi = 0, psi = 0, g_near = 0;
    near.clear(), far.clear();
    tree.visit(
        [&](const SourceTree::Cell& cl) {
          const double n2 = std::norm(zi - cl.c);
          if (!(cl.r * cl.r <= kTheta * kTheta * n2)) return false;
          const double dist = std::sqrt(n2);
          if (dist - cl.r < reach) return false;
          // arg((z - z_j)/(z - c)) = arg((z - c_S)/(z - c)) + arg(1 - (z_j - c_S)/(z - c_S)) without a
          // 2 pi jump when the sum stays inside (-pi, pi); the second term is below asin(r / dist).
          const cplx w = (zi - cl.c) * zc_conj;
          const double sr = cl.r / dist;
          return w.real() > -dist * zc_abs * (cos_margin * std::sqrt(1 - sr * sr) - sin_margin * sr);
        },
        [&](std::int32_t id) { far.push_back(id); }, [&](std::uint32_t j) { near.push_back(j); });
    // The far cells: A_0 ln((z - c_S)/(z - c)) (ln|.|^2 / 2 and the arg over all cells at once,
    // vector_math.hpp) and the series, phi the imaginary part, -psi the real part.
    const std::size_t nf = far.size();
    tr.resize(nf), ti.resize(nf), fr.resize(nf), fi.resize(nf), fre.resize(nf), fim.resize(nf), fratio.resize(nf),
        fargs.resize(nf), flogs.resize(nf);
    const double zc2 = std::norm(zc);
    for (std::size_t e = 0; e < nf; ++e) {
      const auto& cl = cells[static_cast<std::size_t>(far[e])];
      const double dx = zi.real() - cl.c.real(), dy = zi.imag() - cl.c.imag(), n2 = dx * dx + dy * dy, inv = cl.h / n2;
      tr[e] = dx * inv, ti[e] = -dy * inv;
      fratio[e] = n2 / zc2;
      fre[e] = dx * zc.real() + dy * zc.imag(), fim[e] = dy * zc.real() - dx * zc.imag();  // (z - c_S) conj(z - c)
    }
    if (nf > 0) {
      farSeriesOverCells(a_re.data(), a_im.data(), P, p, far.data(), nf, tr.data(), ti.data(), fr.data(), fi.data());
      logs(fratio.data(), flogs.data(), nf);
      atan2s(fim.data(), fre.data(), fargs.data(), nf);
      for (std::size_t e = 0; e < nf; ++e) {
        const double a0 = a_re[static_cast<std::size_t>(far[e]) * P];
        phi += a0 * fargs[e] - fi[e];
        psi -= a0 * 0.5 * flogs[e] - fr[e];
      }
    }
    // The near blobs' exact kernel, the args and logs over all of them at once (vector_math.hpp):
    // arg(d / (z - c)) as arg(d conj(z - c)), ln|z - c| once per target (below).
    const std::size_t nn = near.size();
    dre.resize(nn), dim.resize(nn), r2s.resize(nn), args.resize(nn), logs_r2.resize(nn), gj.resize(nn);
    for (std::size_t e = 0; e < nn; ++e) {
      const cplx zj = zb[near[e]];
      const double dx = zi.real() - zj.real(), dy = zi.imag() - zj.imag();
      dre[e] = dx * zc.real() + dy * zc.imag(), dim[e] = dy * zc.real() - dx * zc.imag(), r2s[e] = dx * dx + dy * dy;
      gj[e] = g[near[e]];
    }
    atan2s(dim.data(), dre.data(), args.data(), nn);
    logs(r2s.data(), logs_r2.data(), nn);
    nearBlobSum(gj.data(), r2s.data(), args.data(), logs_r2.data(), nn, 1.0 / d2, x_cut, log_core, ein_table, phi, psi, g_near);
    psi += g_near * std::log(zc_abs);
    f[i] = {phi / (2 * kPi), psi / (2 * kPi)};
  }
}

void cauchySum(const std::vector<cplx>& zs, const std::vector<cplx>& q, const std::vector<cplx>& z, std::vector<cplx>& s,
               double tol) {
  if (q.size() != zs.size()) throw std::invalid_argument("cauchySum: positions and strengths differ in size");
  s.assign(z.size(), cplx(0));
  if (zs.empty()) return;
  auto pair = [&](cplx zi, std::size_t j, cplx& acc) {
    const cplx d = zi - zs[j];
    if (std::norm(d) < 1e-24) return;
    acc += q[j] / d;
  };
  if (!(tol > 0)) {
    for (std::size_t i = 0; i < z.size(); ++i)
      for (std::size_t j = 0; j < zs.size(); ++j) pair(z[i], j, s[i]);
    return;
  }
  const SourceTree tree(zs, {}, kLeaf);
  const int p = treecodeOrder(tol, kTheta);
  const auto P = static_cast<std::size_t>(p);
  std::vector<cplx> A;
  const auto& order = tree.order();
  tree.pointMoments(
      p,
      [&](const SourceTree::Cell& cl, SourceTree::PointCharges& pc) {
        for (std::uint32_t k = cl.b; k < cl.e; ++k) pc.add(zs[order[k]], q[order[k]]);
      },
      A);
  const auto& cells = tree.cells();
  for (std::size_t i = 0; i < z.size(); ++i) {
    const cplx zi = z[i];
    cplx acc = 0;
    tree.visit([&](const SourceTree::Cell& cl) { return cl.r * cl.r <= kTheta * kTheta * std::norm(zi - cl.c); },
               [&](std::int32_t id) {
                 const auto& cl = cells[static_cast<std::size_t>(id)];
                 acc += farCauchy(&A[static_cast<std::size_t>(id) * P], p, zi - cl.c, cl.h);
               },
               [&](std::uint32_t j) { pair(zi, j, acc); });
    s[i] = acc;
  }
}

}  // namespace ssfsrvm::fast
