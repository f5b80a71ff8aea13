#include "solver/section/cauchy_solver.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <mutex>
#include <stdexcept>

#include "solver/common/error.hpp"
#include "solver/fast/vector_math.hpp"

namespace ssfsrvm::section {

namespace {

// Adds oint over the polygon of f(z) / (z - z0) dz for linear f as coefficients of the nodal f.
// On the element a -> b, with u = z - z0 and L = log(u_b / u_a) (the angle the element subtends,
// |Im L| < pi): f_a (L u_b / dz - 1) + f_b (1 - L u_a / dz). In real arithmetic, ln|u|^2 once per
// node and 1 / dz once per element (ws), as the assembly is most of a fresh solver's cost
// (bench/section/bench_boundary_solve).
struct RowWork {
  std::vector<double> inv_re, inv_im, lr, r2, ay, ax, ang, ux, uy, xr, xi, yr, yi;
};

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define SSFSRVM_CAUCHY_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define SSFSRVM_CAUCHY_CLONES
#endif

// The two coefficients of the elements a -> a + 1, a < ne: x (of f_a) and y (of f_b), from the nodes'
// u = z - z0 (ux, uy), ln|u|^2 (lr), the elements' angles and 1 / dz. A plain loop the clones
// vectorise, without FMA contraction: the bits of the scalar loop it replaced, on every machine.
SSFSRVM_CAUCHY_CLONES __attribute__((optimize("fp-contract=off"))) void elementTerms(std::size_t ne, const double* __restrict ux, const double* __restrict uy,
                                        const double* __restrict lr, const double* __restrict ang,
                                        const double* __restrict inv_re, const double* __restrict inv_im,
                                        double* __restrict xr, double* __restrict xi, double* __restrict yr,
                                        double* __restrict yi) {
#pragma omp simd
  for (std::size_t a = 0; a < ne; ++a) {
    const double ax = ux[a], ay = uy[a], bx = ux[a + 1], by = uy[a + 1];
    // L = ln|u_b / u_a| + i arg(u_b conj(u_a))
    const double lre = 0.5 * (lr[a + 1] - lr[a]);
    const double lim = ang[a];
    const double dr = inv_re[a], di = inv_im[a];
    // u_b / dz and u_a / dz
    const double pbr = bx * dr - by * di, pbi = bx * di + by * dr;
    const double par = ax * dr - ay * di, pai = ax * di + ay * dr;
    xr[a] = lre * pbr - lim * pbi - 1.0, xi[a] = lre * pbi + lim * pbr;
    yr[a] = 1.0 - (lre * par - lim * pai), yi[a] = -(lre * pai + lim * par);
  }
}

// The elements a -> a + 1 of the polyline z[0 .. n) (and n - 1 -> 0 when closed) into row[0 .. n):
// the point z0 is the node `self`, or off the polyline (self < 0: no singular element). Each node
// gets its two elements' terms (the one ending and the one starting there), summed.
void elementRow(const cplx* z, std::size_t n, bool closed, cplx z0, std::ptrdiff_t self, cplx* row, RowWork& ws) {
  const std::size_t ne = closed ? n : n - 1;
  const auto i = static_cast<std::size_t>(self);
  const double x0 = z0.real(), y0 = z0.imag();
  // ln|u_a|^2 at every node and the angle arg(u_b conj(u_a)) of every element, as whole arrays
  // (fast/vector_math.hpp: the logs and atan2s were most of the assembly). The closed polygon's
  // last element n - 1 -> 0 through a copy of node 0 at n.
  ws.lr.resize(n + 1), ws.r2.resize(n + 1), ws.ay.resize(n), ws.ax.resize(n), ws.ang.resize(n), ws.ux.resize(n + 1),
      ws.uy.resize(n + 1), ws.xr.resize(n), ws.xi.resize(n), ws.yr.resize(n), ws.yi.resize(n);
  double* __restrict ux = ws.ux.data();
  double* __restrict uy = ws.uy.data();
  for (std::size_t a = 0; a < n; ++a) ux[a] = z[a].real() - x0, uy[a] = z[a].imag() - y0;
  ux[n] = ux[0], uy[n] = uy[0];
  for (std::size_t a = 0; a < n; ++a) ws.r2[a] = ux[a] * ux[a] + uy[a] * uy[a];
  if (self >= 0) ws.r2[i] = 1.0;
  for (std::size_t a = 0; a < ne; ++a) {
    const double ax = ux[a], ay = uy[a], bx = ux[a + 1], by = uy[a + 1];
    ws.ay[a] = by * ax - bx * ay, ws.ax[a] = bx * ax + by * ay;
  }
  fast::logs(ws.r2.data(), ws.lr.data(), n);
  fast::atan2s(ws.ay.data(), ws.ax.data(), ws.ang.data(), ne);
  if (self >= 0) ws.lr[i] = 0.0;
  ws.lr[n] = ws.lr[0];
  elementTerms(ne, ux, uy, ws.lr.data(), ws.ang.data(), ws.inv_re.data(), ws.inv_im.data(), ws.xr.data(), ws.xi.data(),
               ws.yr.data(), ws.yi.data());
  if (self >= 0) {
    // The two elements at z0: their L is singular, their principal-value parts are +-1 (the rest of
    // the node's coefficient comes from the rigid mode).
    if (i < ne) ws.xr[i] = 0.0, ws.xi[i] = 0.0, ws.yr[i] = 1.0, ws.yi[i] = 0.0;
    const std::size_t before = i > 0 ? i - 1 : (closed ? n - 1 : n);
    if (before < ne) ws.xr[before] = -1.0, ws.xi[before] = 0.0, ws.yr[before] = 0.0, ws.yi[before] = 0.0;
  }
  // Node j: the element j - 1 -> j (y) and the element j -> j + 1 (x).
  row[0] = cplx(ws.xr[0], ws.xi[0]);
  if (closed) row[0] = cplx(ws.xr[0] + ws.yr[n - 1], ws.xi[0] + ws.yi[n - 1]);
  for (std::size_t j = 1; j + 1 < n; ++j) row[j] = cplx(ws.yr[j - 1] + ws.xr[j], ws.yi[j - 1] + ws.xi[j]);
  if (n > 1) row[n - 1] = closed ? cplx(ws.yr[n - 2] + ws.xr[n - 1], ws.yi[n - 2] + ws.xi[n - 1]) : cplx(ws.yr[n - 2], ws.yi[n - 2]);
}

// The row's sum but for entry i (the rigid mode) as one vectorised sum, for the band rows of the
// block paths (the dense path keeps cauchyRow's sequential sum and its bits).
SSFSRVM_CAUCHY_CLONES cplx sumBut(const cplx* row, std::size_t n, std::size_t i) {
  const double* p = reinterpret_cast<const double*>(row);
  double re = 0, im = 0;
#pragma omp simd reduction(+ : re, im)
  for (std::size_t j = 0; j < n; ++j) re += p[2 * j], im += p[2 * j + 1];
  return cplx(re, im) - row[i];
}

void cauchyRow(const std::vector<cplx>& z, std::size_t i, std::vector<cplx>& row, RowWork& ws) {
  const std::size_t n = z.size();
  elementRow(z.data(), n, true, z[i], static_cast<std::ptrdiff_t>(i), row.data(), ws);
  // Rigid mode f = 1: the full row sums to zero once i alpha is moved to the left.
  cplx s = 0;
  for (std::size_t j = 0; j < n; ++j)
    if (j != i) s += row[j];
  row[i] = -s;
}

// 1 / dz of the elements of z (closed: also n - 1 -> 0) into ws.inv_re, inv_im.
void inverseSteps(const std::vector<cplx>& z, bool closed, RowWork& ws) {
  const std::size_t n = z.size(), ne = closed ? n : n - 1;
  ws.inv_re.resize(n), ws.inv_im.resize(n);
  for (std::size_t a = 0; a < ne; ++a) {
    const cplx inv = 1.0 / (z[(a + 1) % n] - z[a]);
    ws.inv_re[a] = inv.real(), ws.inv_im[a] = inv.imag();
  }
}

bool unknownPhi(NodeKind k) { return k == NodeKind::Body || k == NodeKind::Wall; }
bool unknownPsi(NodeKind k) { return k == NodeKind::FreeSurface; }
bool onC(NodeKind k) { return k == NodeKind::Wall || k == NodeKind::WallCorner; }

// The fixed nodes of a domain as one arc of the polygon: its first node (after the moving band) and
// length. False when there is none usable: no flags, no body, not one arc, or an arc that does not
// end on free-surface nodes.
bool fixedArc(const Domain& d, std::size_t& start, std::size_t& len) {
  const std::size_t n = d.size();
  if (!d.has_body || d.fixed.size() != n) return false;
  std::size_t starts = 0, count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (d.fixed[i]) ++count;
    if (d.fixed[i] && !d.fixed[(i + n - 1) % n]) ++starts, start = i;
  }
  if (starts != 1 || count < 3 || count + 1 > n) return false;
  len = count;
  const std::size_t end = (start + len - 1) % n;
  if (d.kind[start] != NodeKind::FreeSurface || d.kind[end] != NodeKind::FreeSurface) return false;
  for (std::size_t k = len; k < n; ++k)
    if (onC(d.kind[(start + k) % n])) return false;
  return true;
}

// The element treecode's points come in groups of at most kGroup; the kernels below run over a
// whole group padded to kGroup (fixed trip counts the compiler vectorises: 4 AVX-512 vectors). 32 points: at
// 3e3 points (a station's blobs) 3.2-3.4 ms a 4-solution call against 4.3-5.6 with 16 and 4.8-5.4 with 64
// (bench_cauchy_velocity, 2026-12-14, load 8); 64 is faster from 3e4 points.
constexpr std::size_t kGroup = 32;

// - sum_{k >= 1} (A_k / k) t^k, t = h / (z - c), added into (sr, si) at the kGroup points (x, y): the
// far field of fast::farLogSeries, with ar, ai = A_k / k. Horner over k outside, the points inside.
SSFSRVM_CAUCHY_CLONES void farLogSeriesAt(const double* __restrict ar, const double* __restrict ai, int p, double cx,
                                          double cy, double h, const double* __restrict x, const double* __restrict y,
                                          double* __restrict sr, double* __restrict si) {
  alignas(64) double tr[kGroup], ti[kGroup], s_r[kGroup], s_i[kGroup];
#pragma omp simd
  for (std::size_t q = 0; q < kGroup; ++q) {
    const double dx = x[q] - cx, dy = y[q] - cy, inv = h / (dx * dx + dy * dy);
    tr[q] = dx * inv, ti[q] = -dy * inv;  // h / (z - c)
    s_r[q] = 0, s_i[q] = 0;
  }
  for (int k = p - 1; k >= 1; --k) {
    const double a = ar[k], b = ai[k];
#pragma omp simd
    for (std::size_t q = 0; q < kGroup; ++q) {
      const double u = s_r[q] + a, v = s_i[q] + b;
      s_r[q] = u * tr[q] - v * ti[q], s_i[q] = u * ti[q] + v * tr[q];
    }
  }
  for (std::size_t q = 0; q < kGroup; ++q) sr[q] -= s_r[q], si[q] -= s_i[q];
}

// For the group's points and each near element e (ends za, zb): ln(|zb - z0|^2 / |za - z0|^2) into
// ratio (before its log) and u_b conj(u_a) into (qre, qim) (before its atan2), element-major.
SSFSRVM_CAUCHY_CLONES void nearElementTerms(const double* __restrict ex, const double* __restrict ey, std::size_t nn,
                                            const double* __restrict x, const double* __restrict y, double* __restrict ratio,
                                            double* __restrict qre, double* __restrict qim) {
  for (std::size_t e = 0; e < nn; ++e) {
    const double xa = ex[2 * e], ya = ey[2 * e], xb = ex[2 * e + 1], yb = ey[2 * e + 1];
    double* __restrict re = ratio + e * kGroup;
    double* __restrict qr = qre + e * kGroup;
    double* __restrict qi = qim + e * kGroup;
#pragma omp simd
    for (std::size_t q = 0; q < kGroup; ++q) {
      const double uar = xa - x[q], uai = ya - y[q], ubr = xb - x[q], ubi = yb - y[q];
      re[q] = (ubr * ubr + ubi * ubi) / (uar * uar + uai * uai);
      qr[q] = ubr * uar + ubi * uai, qi[q] = ubi * uar - ubr * uai;
    }
  }
}

// (sr, si) += sum_e k_e (lnr_e / 2 + i arg_e) over the near elements, element-major arrays.
SSFSRVM_CAUCHY_CLONES void nearElementSum(const double* __restrict kre, const double* __restrict kim, std::size_t nn,
                                          const double* __restrict lnr, const double* __restrict arg, double* __restrict sr,
                                          double* __restrict si) {
  for (std::size_t e = 0; e < nn; ++e) {
    const double a = kre[e], b = kim[e];
    const double* __restrict l = lnr + e * kGroup;
    const double* __restrict g = arg + e * kGroup;
#pragma omp simd
    for (std::size_t q = 0; q < kGroup; ++q) {
      const double lr = 0.5 * l[q];
      sr[q] += a * lr - b * g[q], si[q] += a * g[q] + b * lr;
    }
  }
}

}  // namespace

struct CauchySolver::FixedBlock {
  std::vector<cplx> z;  // the fixed arc, from the node after the band round to the one before it
  std::vector<NodeKind> kind;
  std::vector<int> f_node, f_part;           // per F unknown (and row): arc index (-1: the wall constant), part
  std::vector<std::pair<int, bool>> known;   // arc index and psi (true) of the arc's inner known values
  Eigen::MatrixXd b_fk;                      // the F rows' coefficients of those values
  std::vector<cplx> end_first, end_last;     // per F row: the arc's own elements' coefficient of its end nodes
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;   // of A_FF
  Eigen::MatrixXd inv;                       // A_FF^-1: X and every solve are then products (GEMM, GEMV)
  Eigen::VectorXd col_abs;                   // column sums of |A_FF|
};

namespace {
// Scatters a row of complex coefficients (f at a node) of an equation into the real unknowns' and
// known values' coefficients: M f = (Mr + i Mi)(phi + i psi), real part Mr phi - Mi psi,
// imaginary part Mi phi + Mr psi. unknown(node, psi?, c, on_c) / known(node, psi?, c).
template <class Unknown, class Known>
void scatterCoefficient(cplx c, int part, NodeKind k, Unknown&& unknown, Known&& known) {
  const double cphi = part == 0 ? c.real() : c.imag();
  const double cpsi = part == 0 ? -c.imag() : c.real();
  if (unknownPhi(k)) unknown(false, cphi);
  else known(false, cphi);
  if (unknownPsi(k)) unknown(true, cpsi);
  else known(true, cpsi);
}
}  // namespace

namespace {
// Where each node's phi and psi coefficients of a row go: t >= 0 the unknowns' row buffer at t,
// t < 0 the known values' row buffer at -t - 1; on_c: a wall node, whose known psi also adds to the
// wall constant's column c.
struct RowTargets {
  std::vector<int> phi, psi;
  std::vector<unsigned char> on_c;
  int c = -1;
};

// scatterCoefficient over a whole row: the same values and, per entry, the same additions in the same order.
// The same into rows that are not cleared first (the block paths' band and fixed rows): every
// unknown but the wall constant is one node's, so its entry is assigned; the constant's is summed.
void scatterRowAssign(const cplx* row, std::size_t n, int part, const RowTargets& t, double* __restrict u, double* __restrict kn) {
  if (t.c >= 0) u[t.c] = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    const double re = row[j].real(), im = row[j].imag();
    const double cphi = part == 0 ? re : im;
    const double cpsi = part == 0 ? -im : re;
    const int tp = t.phi[j], ts = t.psi[j];
    (tp >= 0 ? u[tp] : kn[-tp - 1]) = cphi;
    if (ts >= 0) {
      u[ts] = cpsi;
    } else {
      kn[-ts - 1] = cpsi;
      if (t.on_c[j] && t.c >= 0) u[t.c] += cpsi;
    }
  }
}

void scatterRow(const cplx* row, std::size_t n, int part, const RowTargets& t, double* __restrict u, double* __restrict kn) {
  for (std::size_t j = 0; j < n; ++j) {
    const double re = row[j].real(), im = row[j].imag();
    const double cphi = part == 0 ? re : im;
    const double cpsi = part == 0 ? -im : re;
    const int tp = t.phi[j], ts = t.psi[j];
    if (tp >= 0) u[tp] += cphi;
    else kn[-tp - 1] = cphi;
    if (ts >= 0) {
      u[ts] += cpsi;
    } else {
      kn[-ts - 1] = cpsi;
      if (t.on_c[j] && t.c >= 0) u[t.c] += cpsi;
    }
  }
}
// A row is scattered into contiguous buffers, then copied into the column-major matrices (scattered
// entry by entry there, through the kinds and index maps, it was most of the block path's assembly).
// No matrix-sized temporaries: fresh megabytes per section are page faults, costly on this machine
// (measured, 400 panels: row-major temporaries copied whole were ~2-5 ms slower a section).
}  // namespace

std::shared_ptr<const CauchySolver::FixedBlock> CauchySolver::fixedBlock(const Domain& d) {
  std::size_t start = 0, len = 0;
  if (!fixedArc(d, start, len)) return nullptr;
  auto blk = std::make_shared<FixedBlock>();
  for (std::size_t k = 0; k < len; ++k) blk->z.push_back(d.z[(start + k) % d.size()]), blk->kind.push_back(d.kind[(start + k) % d.size()]);
  const auto& z = blk->z;
  const auto& kind = blk->kind;
  // The F unknowns: the arc's inner nodes (both neighbours fixed) in arc order, then the wall constant.
  std::vector<int> fpos(len, -1), kphi(len, -1), kpsi(len, -1);
  bool walls = false;
  for (std::size_t k = 1; k + 1 < len; ++k) {
    walls = walls || kind[k] == NodeKind::Wall;
    if (unknownPhi(kind[k]) || unknownPsi(kind[k])) {
      fpos[k] = static_cast<int>(blk->f_node.size());
      blk->f_node.push_back(static_cast<int>(k)), blk->f_part.push_back(unknownPsi(kind[k]) ? 0 : 1);
    }
    if (!unknownPhi(kind[k])) kphi[k] = static_cast<int>(blk->known.size()), blk->known.emplace_back(static_cast<int>(k), false);
    if (!unknownPsi(kind[k])) kpsi[k] = static_cast<int>(blk->known.size()), blk->known.emplace_back(static_cast<int>(k), true);
  }
  const int cpos = walls ? static_cast<int>(blk->f_node.size()) : -1;
  if (walls) blk->f_node.push_back(-1), blk->f_part.push_back(1);
  const auto nf = static_cast<Eigen::Index>(blk->f_node.size());
  Eigen::MatrixXd a_ff = Eigen::MatrixXd::Zero(nf, nf);
  blk->b_fk = Eigen::MatrixXd::Zero(nf, static_cast<Eigen::Index>(blk->known.size()));
  RowWork ws;
  inverseSteps(z, false, ws);
  std::vector<cplx> row(len);
  for (Eigen::Index r = 0; r < nf; ++r) {
    const int k = blk->f_node[static_cast<std::size_t>(r)];
    if (k >= 0) {
      elementRow(z.data(), len, false, z[static_cast<std::size_t>(k)], k, row.data(), ws);
      // Rigid mode: the band's elements (the last arc node round to the first) sum to
      // log(u_first / u_last); the band stays off the segment between the two and does not wind round
      // a fixed node, so the principal value holds, the same for every section.
      cplx sum = std::log((z.front() - z[static_cast<std::size_t>(k)]) / (z.back() - z[static_cast<std::size_t>(k)]));
      for (std::size_t j = 0; j < len; ++j)
        if (j != static_cast<std::size_t>(k)) sum += row[j];
      row[static_cast<std::size_t>(k)] = -sum;
    } else {
      std::fill(row.begin(), row.end(), cplx(0));
      for (std::size_t a = 0; a + 1 < len; ++a) row[a] += 0.5 * (z[a + 1] - z[a]), row[a + 1] += 0.5 * (z[a + 1] - z[a]);
    }
    blk->end_first.push_back(row.front()), blk->end_last.push_back(row.back());
    const int part = blk->f_part[static_cast<std::size_t>(r)];
    for (std::size_t j = 1; j + 1 < len; ++j)
      scatterCoefficient(
          row[j], part, kind[j], [&](bool, double c) { a_ff(r, fpos[j]) += c; },
          [&](bool psi, double c) {
            blk->b_fk(r, psi ? kpsi[j] : kphi[j]) = c;
            if (psi && onC(kind[j]) && cpos >= 0) a_ff(r, cpos) += c;
          });
  }
  blk->lu.compute(a_ff);
  blk->inv = blk->lu.inverse();
  blk->col_abs = a_ff.cwiseAbs().colwise().sum().transpose();
  if (!(blk->lu.rcond() > kMinRcond)) return nullptr;  // the dense path then
  return blk;
}

bool CauchySolver::fits(const FixedBlock& blk, const Domain& d) {
  std::size_t start = 0, len = 0;
  if (!fixedArc(d, start, len) || len != blk.z.size()) return false;
  for (std::size_t k = 0; k < len; ++k)
    if (d.z[(start + k) % d.size()] != blk.z[k] || d.kind[(start + k) % d.size()] != blk.kind[k]) return false;
  return true;
}

namespace {
// Freed buffers of the band's matrices, per thread, reused by the next solver: fresh megabytes are
// page faults, costly on this machine (the 400-panel changed section's solver allocates ~7 MB).
constexpr std::size_t kPooledBuffers = 3;
struct BufferPool {
  std::vector<std::vector<double>> free;
  ~BufferPool() { gone = true; }
  static thread_local bool gone;
};
thread_local bool BufferPool::gone = false;
thread_local BufferPool buffer_pool;
}  // namespace

CauchySolver::PooledRows& CauchySolver::PooledRows::operator=(PooledRows&& o) noexcept {
  if (this != &o) {
    release();
    buf_ = std::move(o.buf_), rows_ = o.rows_, cols_ = o.cols_;
    o.rows_ = o.cols_ = 0;
  }
  return *this;
}

void CauchySolver::PooledRows::reset(Eigen::Index rows, Eigen::Index cols, bool zero) {
  release();
  const auto n = static_cast<std::size_t>(rows * cols);
  if (!BufferPool::gone) {
    // The smallest free buffer that holds n values.
    auto& f = buffer_pool.free;
    std::size_t best = f.size();
    for (std::size_t i = 0; i < f.size(); ++i)
      if (f[i].capacity() >= n && (best == f.size() || f[i].capacity() < f[best].capacity())) best = i;
    if (best < f.size()) buf_ = std::move(f[best]), f.erase(f.begin() + static_cast<std::ptrdiff_t>(best));
  }
  if (zero) buf_.assign(n, 0.0);
  else buf_.resize(n);
  rows_ = rows, cols_ = cols;
}

void CauchySolver::PooledRows::release() {
  rows_ = cols_ = 0;
  if (buf_.capacity() == 0) return;
  if (!BufferPool::gone) {
    auto& f = buffer_pool.free;
    if (f.size() < kPooledBuffers) {
      f.push_back(std::move(buf_));
    } else if (!f.empty()) {
      // Keep the largest: drop the smallest of the pool and this one.
      auto small = std::min_element(f.begin(), f.end(), [](const auto& a, const auto& b) { return a.capacity() < b.capacity(); });
      if (small->capacity() < buf_.capacity()) *small = std::move(buf_);
    }
  }
  buf_ = std::vector<double>();
}

CauchySolver::CauchySolver(const Domain& domain) : d_(domain) {
  index();
  assembleDense();
  finish();
}

CauchySolver::CauchySolver(const Domain& domain, std::shared_ptr<const FixedBlock> block) : d_(domain) {
  index();
  if (!block || !assembleWithBlock(std::move(block))) assembleDense();
  else factoriseBand();
  finish();
}

int CauchySolver::fixedUnknowns() const { return static_cast<int>(f_idx_.size()); }

CauchySolver::CauchySolver(const Domain& domain, std::shared_ptr<const FixedBlock> block,
                           std::shared_ptr<const CauchySolver> reference, int refactor_iterations)
    : d_(domain) {
  index();
  if (!block || !assembleWithBlock(std::move(block))) {
    assembleDense();
    finish();
    return;
  }
  if (reference && referenceFits(*reference)) {
    ref_ = std::move(reference);
    // The probe: a fixed right-hand side of the band's size through the preconditioned iteration. Its
    // iterations decide whether the reference is still close enough; its first residual reduction
    // estimates the contraction rho = ||I - S S_ref^-1|| for the rcond bound below.
    Eigen::MatrixXd g(static_cast<Eigen::Index>(b_idx_.size()), 1), x;
    for (Eigen::Index i = 0; i < g.rows(); ++i) g(i, 0) = std::sin(0.7 * static_cast<double>(i) + 0.3) + 0.25;
    long iterations = 0;
    double first = 1;
    // Stopped at the limit: a probe that has not converged by then is refused either way.
    const bool ok = schurIterate(g, x, iterations, &first, std::max(refactor_iterations, 1));
    probe_iterations_ = static_cast<int>(iterations);
    if (ok && iterations <= refactor_iterations && first < 0.5) {
      // ||A^-1|| <= ||A_ref^-1|| / (1 - rho) (Neumann), with rho from the probe (an estimate, as the
      // L1 estimate of the factorised paths is).
      const double ref_inv = 1.0 / (ref_->rcond_ * ref_->norm1_);
      rcond_ = (1 - first) / (ref_inv * norm1_);
      buildElements();
      if (!(rcond_ > kMinRcond)) throw illConditioned();
      return;
    }
    ref_.reset();  // refactorise: this section becomes its own (and the next sections') reference
  }
  factoriseBand();
  finish();
}

bool CauchySolver::referenceFits(const CauchySolver& r) const {
  // A factorised block-path solver of the same block and the same band layout (unknowns, equations,
  // node kinds): only then is S_ref of the same shape and meaning as this section's S.
  if (!r.block_ || r.ref_ || r.lu_s_.rows() == 0 || !block_) return false;
  if (r.block_ != block_ && (r.block_->z != block_->z || r.block_->kind != block_->kind)) return false;
  return r.m_ == m_ && r.f_idx_ == f_idx_ && r.b_idx_ == b_idx_ && r.eq_part_ == eq_part_ && r.d_.kind == d_.kind;
}

namespace {
// y = A x for a few columns x (column-major, n x m, x m x c), A read once: four of its columns at a
// time into each column of y. Eigen's GEMM packs the whole matrix for each product (more than the
// product costs for 1-4 columns) and this build's Eigen kernels are SSE2; the clones run AVX-512.
SSFSRVM_CAUCHY_CLONES void skinnyKernel(const double* __restrict a, std::ptrdiff_t n, std::ptrdiff_t m,
                                        const double* __restrict x, std::ptrdiff_t c, double* __restrict y) {
  for (std::ptrdiff_t i = 0; i < n * c; ++i) y[i] = 0;
  std::ptrdiff_t j = 0;
  for (; j + 4 <= m; j += 4) {
    const double *a0 = a + j * n, *a1 = a0 + n, *a2 = a1 + n, *a3 = a2 + n;
    for (std::ptrdiff_t k = 0; k < c; ++k) {
      const double x0 = x[k * m + j], x1 = x[k * m + j + 1], x2 = x[k * m + j + 2], x3 = x[k * m + j + 3];
      double* yk = y + k * n;
#pragma omp simd
      for (std::ptrdiff_t i = 0; i < n; ++i) yk[i] += a0[i] * x0 + a1[i] * x1 + a2[i] * x2 + a3[i] * x3;
    }
  }
  for (; j < m; ++j) {
    const double* aj = a + j * n;
    for (std::ptrdiff_t k = 0; k < c; ++k) {
      const double xk = x[k * m + j];
      double* yk = y + k * n;
#pragma omp simd
      for (std::ptrdiff_t i = 0; i < n; ++i) yk[i] += aj[i] * xk;
    }
  }
}

// The same with A in single precision (the preconditioner), the sums in double.
SSFSRVM_CAUCHY_CLONES void skinnyKernelF(const float* __restrict a, std::ptrdiff_t n, std::ptrdiff_t m,
                                         const double* __restrict x, std::ptrdiff_t c, double* __restrict y) {
  for (std::ptrdiff_t i = 0; i < n * c; ++i) y[i] = 0;
  std::ptrdiff_t j = 0;
  for (; j + 4 <= m; j += 4) {
    const float *a0 = a + j * n, *a1 = a0 + n, *a2 = a1 + n, *a3 = a2 + n;
    for (std::ptrdiff_t k = 0; k < c; ++k) {
      const double x0 = x[k * m + j], x1 = x[k * m + j + 1], x2 = x[k * m + j + 2], x3 = x[k * m + j + 3];
      double* yk = y + k * n;
#pragma omp simd
      for (std::ptrdiff_t i = 0; i < n; ++i)
        yk[i] += static_cast<double>(a0[i]) * x0 + static_cast<double>(a1[i]) * x1 + static_cast<double>(a2[i]) * x2 +
                 static_cast<double>(a3[i]) * x3;
    }
  }
  for (; j < m; ++j) {
    const float* aj = a + j * n;
    for (std::ptrdiff_t k = 0; k < c; ++k) {
      const double xk = x[k * m + j];
      double* yk = y + k * n;
#pragma omp simd
      for (std::ptrdiff_t i = 0; i < n; ++i) yk[i] += static_cast<double>(aj[i]) * xk;
    }
  }
}

Eigen::MatrixXd skinnyProduct(const Eigen::MatrixXf& a, const Eigen::MatrixXd& x) {
  Eigen::MatrixXd y(a.rows(), x.cols());
  skinnyKernelF(a.data(), a.rows(), a.cols(), x.data(), x.cols(), y.data());
  return y;
}

Eigen::MatrixXd skinnyProduct(const Eigen::MatrixXd& a, const Eigen::MatrixXd& x) {
  Eigen::MatrixXd y(a.rows(), x.cols());
  skinnyKernel(a.data(), a.rows(), a.cols(), x.data(), x.cols(), y.data());
  return y;
}

// y = A x with A row-major (n x m, row stride lda), x column-major (m x c): each row of A read once
// for up to four columns of x (dot products; the rows are where the assembly writes them).
template <int C>
__attribute__((always_inline)) inline void rowDots(const double* __restrict a, std::ptrdiff_t n, std::ptrdiff_t m, std::ptrdiff_t lda,
                    const double* __restrict x, double* __restrict y) {
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const double* __restrict ai = a + i * lda;
    double s[C] = {};
    if constexpr (C == 1) {
      double s0 = 0;
#pragma omp simd reduction(+ : s0)
      for (std::ptrdiff_t j = 0; j < m; ++j) s0 += ai[j] * x[j];
      s[0] = s0;
    } else if constexpr (C == 2) {
      double s0 = 0, s1 = 0;
#pragma omp simd reduction(+ : s0, s1)
      for (std::ptrdiff_t j = 0; j < m; ++j) s0 += ai[j] * x[j], s1 += ai[j] * x[m + j];
      s[0] = s0, s[1] = s1;
    } else if constexpr (C == 3) {
      double s0 = 0, s1 = 0, s2 = 0;
#pragma omp simd reduction(+ : s0, s1, s2)
      for (std::ptrdiff_t j = 0; j < m; ++j) s0 += ai[j] * x[j], s1 += ai[j] * x[m + j], s2 += ai[j] * x[2 * m + j];
      s[0] = s0, s[1] = s1, s[2] = s2;
    } else {
      double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
#pragma omp simd reduction(+ : s0, s1, s2, s3)
      for (std::ptrdiff_t j = 0; j < m; ++j)
        s0 += ai[j] * x[j], s1 += ai[j] * x[m + j], s2 += ai[j] * x[2 * m + j], s3 += ai[j] * x[3 * m + j];
      s[0] = s0, s[1] = s1, s[2] = s2, s[3] = s3;
    }
    for (int k = 0; k < C; ++k) y[k * n + i] = s[k];
  }
}

SSFSRVM_CAUCHY_CLONES void rowKernel(const double* __restrict a, std::ptrdiff_t n, std::ptrdiff_t m, std::ptrdiff_t lda,
                                     const double* __restrict x, std::ptrdiff_t c, double* __restrict y) {
  std::ptrdiff_t k = 0;
  for (; k + 4 <= c; k += 4) rowDots<4>(a, n, m, lda, x + k * m, y + k * n);
  switch (c - k) {
    case 3: rowDots<3>(a, n, m, lda, x + k * m, y + k * n); break;
    case 2: rowDots<2>(a, n, m, lda, x + k * m, y + k * n); break;
    case 1: rowDots<1>(a, n, m, lda, x + k * m, y + k * n); break;
    default: break;
  }
}

// A block of columns [c0, c0 + cols) of a row-major matrix times x.
template <class M>
Eigen::MatrixXd rowProduct(const M& a, Eigen::Index c0, Eigen::Index cols, const Eigen::MatrixXd& x) {
  Eigen::MatrixXd y(a.rows(), x.cols());
  rowKernel(a.data() + c0, a.rows(), cols, a.cols(), x.data(), x.cols(), y.data());
  return y;
}
template <class M>
Eigen::MatrixXd rowProduct(const M& a, const Eigen::MatrixXd& x) {
  return rowProduct(a, 0, a.cols(), x);
}


}  // namespace

Eigen::MatrixXd CauchySolver::schurProduct(const Eigen::MatrixXd& v, Eigen::MatrixXd* fv) const {
  // S v = A_BB v - A_BF A_FF^-1 A_FB v, never formed (forming it is the O(n_F^2 n_B) cost avoided).
  // One pass over the band's rows [A_BF | A_BB] with [-u; v] stacked.
  const Eigen::Index nf = a_fb_.rows();
  const Eigen::MatrixXd u = skinnyProduct(block_->inv, rowProduct(a_fb_, v));
  Eigen::MatrixXd uv(nf + v.rows(), v.cols());
  uv.topRows(nf) = -u, uv.bottomRows(v.rows()) = v;
  if (fv) *fv = u;
  return rowProduct(a_b_, uv);
}

Eigen::MatrixXd CauchySolver::precondition(const Eigen::MatrixXd& v) const {
  // S_ref^-1 column by column (two triangular solves each; a solve with several columns goes
  // through the blocked GEMM path, slower for so few).
  if (ref_->s_inv_.size() > 0) return skinnyProduct(ref_->s_inv_, v);
  Eigen::MatrixXd y(v.rows(), v.cols());
  for (Eigen::Index c = 0; c < v.cols(); ++c) y.col(c) = ref_->lu_s_.solve(v.col(c));
  return y;
}

void CauchySolver::prepareAsReference() {
  if (block_ && !ref_ && lu_s_.rows() > 0 && s_inv_.size() == 0) s_inv_ = lu_s_.inverse().cast<float>();
}

bool CauchySolver::schurIterate(const Eigen::MatrixXd& g, Eigen::MatrixXd& x, long& iterations, double* first, long limit,
                                Eigen::MatrixXd* fx) const {
  // GMRES on S x = g, right-preconditioned by S_ref^-1 (the reference's LU), modified Gram-Schmidt and
  // Givens rotations, restarted from the true residual until that is below kReferenceTol ||g|| in
  // every column. The columns are independent problems iterated side by side, their products with S
  // and S_ref^-1 as one matrix product each (the matrices are read once for all of them).
  const Eigen::Index nb = g.rows(), nc = g.cols();
  x = Eigen::MatrixXd::Zero(nb, nc);
  iterations = 0;
  if (nc == 0) return true;
  struct Column {
    Eigen::MatrixXd V, H;
    Eigen::VectorXd e, cs, sn;
    int j = 0;
    bool running = false;
  };
  std::vector<Column> col(static_cast<std::size_t>(nc));
  Eigen::VectorXd target(nc);
  for (Eigen::Index c = 0; c < nc; ++c) {
    const double gn = g.col(c).norm();
    if (!std::isfinite(gn)) return false;
    target(c) = kReferenceTol * gn;
  }
  Eigen::MatrixXd r = g;
  for (int cycle = 0; cycle < kGmresCycles; ++cycle) {
    std::vector<Eigen::Index> run;
    for (Eigen::Index c = 0; c < nc; ++c) {
      const double beta = r.col(c).norm();
      if (!std::isfinite(beta)) return false;
      auto& k = col[static_cast<std::size_t>(c)];
      k.running = beta > target(c);
      if (!k.running) continue;
      run.push_back(c);
      k.V.resize(nb, kGmresDepth + 1);
      k.H = Eigen::MatrixXd::Zero(kGmresDepth + 1, kGmresDepth);
      k.e = Eigen::VectorXd::Zero(kGmresDepth + 1), k.cs.resize(kGmresDepth), k.sn.resize(kGmresDepth);
      k.V.col(0) = r.col(c) / beta;
      k.e(0) = beta;
      k.j = 0;
    }
    if (run.empty()) return true;
    for (;;) {
      std::vector<Eigen::Index> act;
      for (Eigen::Index c : run)
        if (col[static_cast<std::size_t>(c)].running) act.push_back(c);
      if (act.empty()) break;
      Eigen::MatrixXd z(nb, static_cast<Eigen::Index>(act.size()));
      for (std::size_t q = 0; q < act.size(); ++q) {
        const auto& k = col[static_cast<std::size_t>(act[q])];
        z.col(static_cast<Eigen::Index>(q)) = k.V.col(k.j);
      }
      const Eigen::MatrixXd w_all = schurProduct(precondition(z));
      iterations += static_cast<long>(act.size());
      for (std::size_t q = 0; q < act.size(); ++q) {
        auto& k = col[static_cast<std::size_t>(act[q])];
        const int j = k.j;
        Eigen::VectorXd w = w_all.col(static_cast<Eigen::Index>(q));
        for (int i = 0; i <= j; ++i) {
          k.H(i, j) = k.V.col(i).dot(w);
          w -= k.H(i, j) * k.V.col(i);
        }
        k.H(j + 1, j) = w.norm();
        if (k.H(j + 1, j) > 0) k.V.col(j + 1) = w / k.H(j + 1, j);
        for (int i = 0; i < j; ++i) {
          const double t = k.cs(i) * k.H(i, j) + k.sn(i) * k.H(i + 1, j);
          k.H(i + 1, j) = -k.sn(i) * k.H(i, j) + k.cs(i) * k.H(i + 1, j);
          k.H(i, j) = t;
        }
        const double h = std::hypot(k.H(j, j), k.H(j + 1, j));
        if (!(h > 0) || !std::isfinite(h)) return false;
        k.cs(j) = k.H(j, j) / h, k.sn(j) = k.H(j + 1, j) / h;
        k.H(j, j) = h, k.H(j + 1, j) = 0;
        const double e0 = k.e(j);
        k.e(j + 1) = -k.sn(j) * e0, k.e(j) = k.cs(j) * e0;
        k.j = j + 1;
        if (first && cycle == 0 && j == 0 && act[q] == 0) *first = std::abs(k.e(1)) / k.e.head(2).norm();
        if (!(std::abs(k.e(j + 1)) > target(act[q])) || k.j == kGmresDepth || (limit > 0 && iterations >= limit)) k.running = false;
      }
    }
    Eigen::MatrixXd u(nb, static_cast<Eigen::Index>(run.size()));
    for (std::size_t q = 0; q < run.size(); ++q) {
      const auto& k = col[static_cast<std::size_t>(run[q])];
      const Eigen::VectorXd y = k.H.topLeftCorner(k.j, k.j).triangularView<Eigen::Upper>().solve(k.e.head(k.j));
      u.col(static_cast<Eigen::Index>(q)) = k.V.leftCols(k.j) * y;
    }
    const Eigen::MatrixXd du = precondition(u);
    for (std::size_t q = 0; q < run.size(); ++q) x.col(run[q]) += du.col(static_cast<Eigen::Index>(q));
    r = g - schurProduct(x, fx);
    bool done = true;
    for (Eigen::Index c = 0; c < nc; ++c) {
      const double rn = r.col(c).norm();
      if (!std::isfinite(rn)) return false;
      done = done && rn <= target(c);
    }
    if (done) return true;
    if (limit > 0 && iterations >= limit) return false;
  }
  return false;
}

const CauchySolver& CauchySolver::ownFactorisation() const {
  const std::lock_guard<std::mutex> lock(*own_mutex_);
  if (!own_) own_ = std::make_unique<CauchySolver>(d_, block_);
  return *own_;
}

void CauchySolver::index() {
  const std::size_t n = d_.size();
  col_phi_.assign(n, -1);
  col_psi_.assign(n, -1);
  int m = 0;
  bool walls = false;
  for (std::size_t i = 0; i < n; ++i) {
    switch (d_.kind[i]) {
      case NodeKind::FreeSurface:
        col_psi_[i] = m++;
        eq_node_.push_back(static_cast<int>(i)), eq_part_.push_back(0);
        break;
      case NodeKind::Body:
        col_phi_[i] = m++;
        eq_node_.push_back(static_cast<int>(i)), eq_part_.push_back(1);
        break;
      case NodeKind::Wall:
        col_phi_[i] = m++;
        eq_node_.push_back(static_cast<int>(i)), eq_part_.push_back(1);
        walls = true;
        break;
      case NodeKind::Intersection:
      case NodeKind::WallCorner:
        break;
    }
  }
  // psi = C on the walls; without a body C is the free global constant of psi: set to zero.
  if (walls && d_.has_body) {
    col_c_ = m++;
    // The extra equation: Cauchy's theorem oint f dz = 0, imaginary part oint (phi dz + psi dy) = 0, where
    // C enters with the bottom's length. A collocation equation at one more node would do in exact
    // arithmetic, but its local discretisation error goes straight into the flux split (sway then
    // loses ~15% of its radiated energy in the checks); the global condition does not.
    eq_node_.push_back(-1), eq_part_.push_back(1);
  }
  m_ = m;
  // Only the known values' columns of the assembly are nonzero: gathered, a solve is one product.
  for (std::size_t j = 0; j < n; ++j) {
    if (col_phi_[j] < 0) known_.emplace_back(static_cast<int>(j), false);
    if (col_psi_[j] < 0) known_.emplace_back(static_cast<int>(j), true);
  }
}

void CauchySolver::assembleDense() {
  const std::size_t n = d_.size();
  const int m = m_;
  const auto nk = static_cast<Eigen::Index>(known_.size());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(m, m);
  b_known_ = Eigen::MatrixXd::Zero(m, nk);
  std::vector<double> ua(static_cast<std::size_t>(m)), ka(static_cast<std::size_t>(nk));
  RowTargets t;
  t.phi.resize(n), t.psi.resize(n), t.on_c.resize(n), t.c = col_c_;
  {
    std::vector<int> kphi(n, -1), kpsi(n, -1);
    for (std::size_t q = 0; q < known_.size(); ++q) (known_[q].second ? kpsi : kphi)[static_cast<std::size_t>(known_[q].first)] = static_cast<int>(q);
    for (std::size_t j = 0; j < n; ++j) {
      t.phi[j] = col_phi_[j] >= 0 ? col_phi_[j] : -kphi[j] - 1;
      t.psi[j] = col_psi_[j] >= 0 ? col_psi_[j] : -kpsi[j] - 1;
      t.on_c[j] = d_.kind[j] == NodeKind::Wall || d_.kind[j] == NodeKind::WallCorner;
    }
  }
  std::vector<cplx> row(n);
  RowWork ws;
  ws.inv_re.resize(n), ws.inv_im.resize(n);
  for (std::size_t a = 0; a < n; ++a) {
    const cplx inv = 1.0 / (d_.z[(a + 1) % n] - d_.z[a]);
    ws.inv_re[a] = inv.real(), ws.inv_im[a] = inv.imag();
  }
  for (int e = 0; e < m; ++e) {
    if (eq_node_[e] >= 0) {
      cauchyRow(d_.z, static_cast<std::size_t>(eq_node_[e]), row, ws);
    } else {
      std::fill(row.begin(), row.end(), cplx(0));
      for (std::size_t a = 0; a < n; ++a) {
        const std::size_t b = (a + 1) % n;
        row[a] += 0.5 * (d_.z[b] - d_.z[a]);
        row[b] += 0.5 * (d_.z[b] - d_.z[a]);
      }
    }
    // M f = (Mr + i Mi)(phi + i psi): real part Mr phi - Mi psi, imaginary part Mi phi + Mr psi; walls:
    // the known part of psi added to C.
    std::fill(ua.begin(), ua.end(), 0.0), std::fill(ka.begin(), ka.end(), 0.0);
    scatterRow(row.data(), n, eq_part_[e], t, ua.data(), ka.data());
    A.row(e) = Eigen::Map<const Eigen::RowVectorXd>(ua.data(), m);
    b_known_.row(e) = Eigen::Map<const Eigen::RowVectorXd>(ka.data(), nk);
  }
  lu_.compute(A);
}

bool CauchySolver::assembleWithBlock(std::shared_ptr<const FixedBlock> blk) {
  std::size_t start = 0, len = 0;
  if (!fits(*blk, d_) || !fixedArc(d_, start, len)) return false;
  const std::size_t n = d_.size();
  auto node = [&](std::size_t k) { return (start + k) % n; };
  const auto nf = static_cast<Eigen::Index>(blk->f_node.size());
  // Unknown index -> position in F or B.
  std::vector<int> fpos(static_cast<std::size_t>(m_), -1), bpos(static_cast<std::size_t>(m_), -1);
  f_idx_.clear(), b_idx_.clear();
  for (int k : blk->f_node) {
    const int u = k < 0 ? col_c_ : std::max(col_phi_[node(static_cast<std::size_t>(k))], col_psi_[node(static_cast<std::size_t>(k))]);
    if (u < 0) return false;
    fpos[static_cast<std::size_t>(u)] = static_cast<int>(f_idx_.size());
    f_idx_.push_back(u);
  }
  for (int u = 0; u < m_; ++u)
    if (fpos[static_cast<std::size_t>(u)] < 0) bpos[static_cast<std::size_t>(u)] = static_cast<int>(b_idx_.size()), b_idx_.push_back(u);
  const auto nb = static_cast<Eigen::Index>(b_idx_.size());
  std::vector<int> kcol_phi(n, -1), kcol_psi(n, -1);
  for (std::size_t q = 0; q < known_.size(); ++q) (known_[q].second ? kcol_psi : kcol_phi)[static_cast<std::size_t>(known_[q].first)] = static_cast<int>(q);
  const auto nk = static_cast<Eigen::Index>(known_.size());
  // Every entry of a row is one node's (but the wall constant's): assigned by scatterRowAssign, the
  // rows are not cleared first.
  bk_.reset(m_, nk, false);
  a_fb_.reset(nf, nb, false), a_b_.reset(nb, nf + nb, false);
  // The band's rows in full, as the dense path's: unknowns to [F | B] of the row buffer.
  {
    RowTargets t;
    t.phi.resize(n), t.psi.resize(n), t.on_c.resize(n), t.c = col_c_ >= 0 ? fpos[static_cast<std::size_t>(col_c_)] : -1;
    auto target = [&](int u, int k) {
      if (u < 0) return -k - 1;
      return fpos[static_cast<std::size_t>(u)] >= 0 ? fpos[static_cast<std::size_t>(u)] : static_cast<int>(nf) + bpos[static_cast<std::size_t>(u)];
    };
    for (std::size_t j = 0; j < n; ++j) {
      t.phi[j] = target(col_phi_[j], kcol_phi[j]), t.psi[j] = target(col_psi_[j], kcol_psi[j]);
      t.on_c[j] = onC(d_.kind[j]);
    }
    std::vector<cplx> row(n);
    RowWork ws;
    inverseSteps(d_.z, true, ws);
    for (Eigen::Index r = 0; r < nb; ++r) {
      const int e = b_idx_[static_cast<std::size_t>(r)];
      const auto i = static_cast<std::size_t>(eq_node_[static_cast<std::size_t>(e)]);
      elementRow(d_.z.data(), n, true, d_.z[i], static_cast<std::ptrdiff_t>(i), row.data(), ws);
      row[i] = -sumBut(row.data(), n, i);  // the rigid mode, as cauchyRow
      scatterRowAssign(row.data(), n, eq_part_[static_cast<std::size_t>(e)], t, a_b_.row(r), bk_.row(e));
    }
  }
  // The fixed rows: the band's elements (from the arc's last node round to its first) and the
  // block's end parts into the band's nodes; the arc's inner nodes from the block.
  {
    const std::size_t nc = n - len + 2;
    std::vector<cplx> zc(nc), row(nc);
    std::vector<std::size_t> cn(nc);
    for (std::size_t t = 0; t < nc; ++t) cn[t] = node(len - 1 + t), zc[t] = d_.z[cn[t]];
    RowTargets t;  // the band has no wall nodes (fixedArc): no wall constant here
    t.phi.resize(nc), t.psi.resize(nc), t.on_c.assign(nc, 0), t.c = -1;
    for (std::size_t q = 0; q < nc; ++q) {
      const std::size_t j = cn[q];
      t.phi[q] = col_phi_[j] >= 0 ? bpos[static_cast<std::size_t>(col_phi_[j])] : -kcol_phi[j] - 1;
      t.psi[q] = col_psi_[j] >= 0 ? bpos[static_cast<std::size_t>(col_psi_[j])] : -kcol_psi[j] - 1;
    }
    std::vector<int> kq(blk->known.size());
    for (std::size_t q = 0; q < blk->known.size(); ++q) {
      const auto [kk, psi] = blk->known[q];
      const std::size_t j = node(static_cast<std::size_t>(kk));
      kq[q] = psi ? kcol_psi[j] : kcol_phi[j];
    }
    RowWork ws;
    inverseSteps(zc, false, ws);
    for (Eigen::Index r = 0; r < nf; ++r) {
      const int k = blk->f_node[static_cast<std::size_t>(r)];
      if (k >= 0) {
        elementRow(zc.data(), nc, false, blk->z[static_cast<std::size_t>(k)], -1, row.data(), ws);
      } else {
        std::fill(row.begin(), row.end(), cplx(0));
        for (std::size_t a = 0; a + 1 < nc; ++a) row[a] += 0.5 * (zc[a + 1] - zc[a]), row[a + 1] += 0.5 * (zc[a + 1] - zc[a]);
      }
      row.front() += blk->end_last[static_cast<std::size_t>(r)];
      row.back() += blk->end_first[static_cast<std::size_t>(r)];
      double* kn = bk_.row(f_idx_[static_cast<std::size_t>(r)]);
      scatterRowAssign(row.data(), nc, blk->f_part[static_cast<std::size_t>(r)], t, a_fb_.row(r), kn);
      for (std::size_t q = 0; q < kq.size(); ++q) kn[kq[q]] = blk->b_fk(r, static_cast<Eigen::Index>(q));
    }
  }
  const Eigen::VectorXd ab = a_b_.map().cwiseAbs().colwise().sum().transpose();
  const Eigen::VectorXd cf = blk->col_abs + ab.head(nf);
  const Eigen::VectorXd cb = a_fb_.map().cwiseAbs().colwise().sum().transpose() + ab.tail(nb);
  norm1_ = std::max(nf > 0 ? cf.maxCoeff() : 0.0, nb > 0 ? cb.maxCoeff() : 0.0);
  block_ = std::move(blk);
  return true;
}

void CauchySolver::factoriseBand() {
  const Eigen::Index nf = a_fb_.rows(), nb = a_b_.rows();
  // X and A_BF X through the cloned kernels (this build's Eigen GEMM is SSE2): the refactorisations
  // are a tenth of a reference path's step and more of a ship replay's.
  x_fb_ = skinnyProduct(block_->inv, Eigen::MatrixXd(a_fb_.map()));
  a_bf_ = a_b_.map().leftCols(nf);
  Eigen::MatrixXd s = a_b_.map().rightCols(nb);
  s -= rowProduct(a_b_, 0, nf, x_fb_);
  lu_s_.compute(s);
  a_fb_.release(), a_b_.release();
}

Eigen::MatrixXd CauchySolver::applyInverse(const Eigen::MatrixXd& r) const {
  if (!block_) return lu_.solve(r);
  const auto nf = static_cast<Eigen::Index>(f_idx_.size()), nb = static_cast<Eigen::Index>(b_idx_.size());
  Eigen::MatrixXd rf(nf, r.cols()), rb(nb, r.cols());
  for (Eigen::Index i = 0; i < nf; ++i) rf.row(i) = r.row(f_idx_[static_cast<std::size_t>(i)]);
  for (Eigen::Index i = 0; i < nb; ++i) rb.row(i) = r.row(b_idx_[static_cast<std::size_t>(i)]);
  const Eigen::MatrixXd w = ref_ ? skinnyProduct(block_->inv, rf) : Eigen::MatrixXd(block_->inv * rf);
  Eigen::MatrixXd xb, xf;
  if (ref_) {
    // x_B from S x_B = r_B - A_BF A_FF^-1 r_F iteratively, then x_F = A_FF^-1 (r_F - A_FB x_B); a
    // right-hand side the iteration does not take to the tolerance goes through this section's own
    // factorisation (made once, when first needed: each solve's result depends on its data alone).
    const Eigen::MatrixXd g = rb - rowProduct(a_b_, 0, nf, w);
    long it = 0;
    Eigen::MatrixXd fxb;
    const bool ok = schurIterate(g, xb, it, nullptr, 0, &fxb);
    iterations_ += it;
    if (!ok) {
      ++fallbacks_;
      return ownFactorisation().applyInverse(r);
    }
    // A_FF^-1 A_FB x_B from the last residual's product (the same values; not made when g was zero).
    if (fxb.rows() != nf || fxb.cols() != xb.cols()) fxb = skinnyProduct(block_->inv, rowProduct(a_fb_, xb));
    xf = w - fxb;
  } else {
    xb = lu_s_.solve(rb - a_bf_ * w);
    xf = w - x_fb_ * xb;
  }
  Eigen::MatrixXd x(r.rows(), r.cols());
  for (Eigen::Index i = 0; i < nf; ++i) x.row(f_idx_[static_cast<std::size_t>(i)]) = xf.row(i);
  for (Eigen::Index i = 0; i < nb; ++i) x.row(b_idx_[static_cast<std::size_t>(i)]) = xb.row(i);
  return x;
}

Eigen::MatrixXd CauchySolver::applyInverseTransposed(const Eigen::MatrixXd& r) const {
  if (!block_) {
    Eigen::MatrixXd y = lu_.transpose().solve(r);
    return y;
  }
  if (ref_) return ownFactorisation().applyInverseTransposed(r);
  // A = [I 0; A_BF A_FF^-1 I] [A_FF 0; 0 S] [I X; 0 I], so A^-T = [I -A_FF^-T A_BF^T; 0 I] [A_FF^-T 0; 0 S^-T] [I 0; -X^T I].
  const auto nf = static_cast<Eigen::Index>(f_idx_.size()), nb = static_cast<Eigen::Index>(b_idx_.size());
  Eigen::MatrixXd rf(nf, r.cols()), rb(nb, r.cols());
  for (Eigen::Index i = 0; i < nf; ++i) rf.row(i) = r.row(f_idx_[static_cast<std::size_t>(i)]);
  for (Eigen::Index i = 0; i < nb; ++i) rb.row(i) = r.row(b_idx_[static_cast<std::size_t>(i)]);
  const Eigen::MatrixXd tf = block_->inv.transpose() * rf;
  const Eigen::MatrixXd sb = rb - x_fb_.transpose() * rf;
  const Eigen::MatrixXd tb = lu_s_.transpose().solve(sb);
  const Eigen::MatrixXd rt = a_bf_.transpose() * tb;
  const Eigen::MatrixXd ut = block_->inv.transpose() * rt;
  const Eigen::MatrixXd yf = tf - ut;
  Eigen::MatrixXd y(r.rows(), r.cols());
  for (Eigen::Index i = 0; i < nf; ++i) y.row(f_idx_[static_cast<std::size_t>(i)]) = yf.row(i);
  for (Eigen::Index i = 0; i < nb; ++i) y.row(b_idx_[static_cast<std::size_t>(i)]) = tb.row(i);
  return y;
}

namespace {
// ||A^-1||_1 from solves with A and A^T (Hager 1984, Higham 1988: LAPACK's xLACN2, as Eigen's rcond).
template <class Solve, class SolveT>
double inverseNorm1Estimate(Eigen::Index n, Solve&& solve, SolveT&& solve_t) {
  if (n == 0) return 0;
  Eigen::VectorXd v = solve(Eigen::VectorXd::Constant(n, 1.0 / static_cast<double>(n)));
  double lower = v.lpNorm<1>();
  if (n == 1 || !std::isfinite(lower)) return lower;
  Eigen::VectorXd sign = v.unaryExpr([](double x) { return x >= 0 ? 1.0 : -1.0; }), old_sign = sign;
  Eigen::Index at = -1;
  for (int k = 0; k < 5; ++k) {
    const Eigen::VectorXd w = solve_t(sign);
    Eigen::Index j = 0;
    w.cwiseAbs().maxCoeff(&j);
    if (j == at) break;
    at = j;
    v = solve(Eigen::VectorXd::Unit(n, j));
    const double l = v.lpNorm<1>();
    if (!std::isfinite(l)) return l;
    if (l <= lower) break;
    lower = l;
    sign = v.unaryExpr([](double x) { return x >= 0 ? 1.0 : -1.0; });
    if (sign == old_sign) break;
    old_sign = sign;
  }
  Eigen::VectorXd alt(n);
  for (Eigen::Index i = 0; i < n; ++i) alt(i) = (i % 2 ? -1.0 : 1.0) * (1.0 + static_cast<double>(i) / static_cast<double>(n - 1));
  const Eigen::VectorXd va = solve(alt);
  const double alt_est = 2 * va.lpNorm<1>() / (3.0 * static_cast<double>(n));
  return std::max(lower, alt_est);
}
}  // namespace

void CauchySolver::buildElements() {
  const std::size_t n = d_.size();
  {
    std::vector<cplx> mid(n);
    std::vector<double> half(n);
    for (std::size_t a = 0; a < n; ++a) {
      const std::size_t b = (a + 1) % n;
      mid[a] = 0.5 * (d_.z[a] + d_.z[b]);
      half[a] = 0.5 * std::abs(d_.z[b] - d_.z[a]);
    }
    elements_ = fast::SourceTree(mid, half, 8);
  }
}

NumericalFault CauchySolver::illConditioned() const {
  return NumericalFault(
      fmt::format("ill-conditioned boundary system: reciprocal condition number {:.3g} (below {:.0e}) for {} unknowns",
                  rcond_, kMinRcond, m_),
      "check the section (coincident or crossing contour points, a sliver) or change numerics.body_panels");
}

void CauchySolver::finish() {
  buildElements();
  // An ill-conditioned system (nodes that coincide, a sliver of a section, a NaN node) would give
  // boundary values that are round-off: refuse it. rcond is LAPACK's L1 estimate, O(m^2); on the
  // block path the same estimate through the block solves.
  if (block_) {
    const double inv = inverseNorm1Estimate(
        m_, [&](const Eigen::VectorXd& v) { return Eigen::VectorXd(applyInverse(v)); },
        [&](const Eigen::VectorXd& v) { return Eigen::VectorXd(applyInverseTransposed(v)); });
    rcond_ = inv > 0 && norm1_ > 0 ? 1.0 / (inv * norm1_) : 0.0;
  } else {
    rcond_ = lu_.rcond();
  }
  if (!(rcond_ > kMinRcond)) throw illConditioned();
}

std::vector<cplx> CauchySolver::solve(const std::vector<double>& phi_known, const std::vector<double>& psi_known) const {
  ++solves_;
  Eigen::VectorXd v(static_cast<Eigen::Index>(known_.size()));
  for (std::size_t k = 0; k < known_.size(); ++k)
    v(static_cast<Eigen::Index>(k)) = known_[k].second ? psi_known[known_[k].first] : phi_known[known_[k].first];
  Eigen::VectorXd x;
  if (map_.size() > 0) {
    x.noalias() = map_ * v;
  } else if (block_) {
    const Eigen::VectorXd rhs = -(bk_.map() * v);
    x = applyInverse(rhs).col(0);
  } else {
    const Eigen::VectorXd rhs = -(b_known_ * v);
    x = lu_.solve(rhs);
  }
  return nodeValues(x, phi_known, psi_known);
}

std::vector<cplx> CauchySolver::nodeValues(const Eigen::Ref<const Eigen::VectorXd>& x, const std::vector<double>& phi_known,
                                           const std::vector<double>& psi_known) const {
  const std::size_t n = d_.size();
  const double c = col_c_ >= 0 ? x(col_c_) : 0.0;
  std::vector<cplx> f(n);
  for (std::size_t j = 0; j < n; ++j) {
    const bool on_c = d_.kind[j] == NodeKind::Wall || d_.kind[j] == NodeKind::WallCorner;
    const double phi = col_phi_[j] >= 0 ? x(col_phi_[j]) : phi_known[j];
    const double psi = col_psi_[j] >= 0 ? x(col_psi_[j]) : (on_c ? c + psi_known[j] : psi_known[j]);
    f[j] = cplx(phi, psi);
  }
  return f;
}

std::vector<std::vector<cplx>> CauchySolver::solve(const std::vector<const std::vector<double>*>& phi_known,
                                                   const std::vector<const std::vector<double>*>& psi_known) const {
  const std::size_t ns = phi_known.size();
  if (psi_known.size() != ns) throw std::invalid_argument("CauchySolver::solve: as many phi as psi vectors");
  std::vector<std::vector<cplx>> f(ns);
  if (!ref_ || map_.size() > 0) {
    for (std::size_t k = 0; k < ns; ++k) f[k] = solve(*phi_known[k], *psi_known[k]);
    return f;
  }
  solves_ += static_cast<long>(ns);
  Eigen::MatrixXd v(static_cast<Eigen::Index>(known_.size()), static_cast<Eigen::Index>(ns));
  for (std::size_t s = 0; s < ns; ++s)
    for (std::size_t k = 0; k < known_.size(); ++k)
      v(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(s)) =
          known_[k].second ? (*psi_known[s])[known_[k].first] : (*phi_known[s])[known_[k].first];
  const Eigen::MatrixXd rhs = -rowProduct(bk_, v);
  const Eigen::MatrixXd x = applyInverse(rhs);
  for (std::size_t s = 0; s < ns; ++s) f[s] = nodeValues(x.col(static_cast<Eigen::Index>(s)), *phi_known[s], *psi_known[s]);
  return f;
}

void CauchySolver::formKnownMap() {
  if (map_.size() > 0) return;
  map_ = block_ ? Eigen::MatrixXd(-applyInverse(Eigen::MatrixXd(bk_.map()))) : Eigen::MatrixXd(-lu_.solve(b_known_));
  b_known_ = Eigen::MatrixXd(), bk_.release();
}

cplx CauchySolver::potentialAt(const std::vector<cplx>& f, cplx z0) const {
  // f(z0) = (1 / 2 pi i) oint f / (z - z0) dz, with the element integrals of cauchyRow.
  const auto& z = d_.z;
  const std::size_t n = z.size();
  cplx s = 0;
  for (std::size_t a = 0; a < n; ++a) {
    const std::size_t b = (a + 1) % n;
    const cplx dz = z[b] - z[a];
    const cplx L = std::log((z[b] - z0) / (z[a] - z0));
    s += f[a] * (L * (z[b] - z0) / dz - 1.0) + f[b] * ((z0 - z[a]) / dz * L + 1.0);
  }
  return s / cplx(0, 2 * M_PI);
}

cplx CauchySolver::velocityAt(const std::vector<cplx>& f, cplx z0) const {
  // w(z0) = (1 / 2 pi i) oint f / (z - z0)^2 dz; on an element f = fa + k (z - za):
  // integral = (fa + k (z0 - za)) (1 / (za - z0) - 1 / (zb - z0)) + k log((zb - z0) / (za - z0)).
  const auto& z = d_.z;
  const std::size_t n = z.size();
  cplx s = 0;
  for (std::size_t a = 0; a < n; ++a) {
    const std::size_t b = (a + 1) % n;
    const cplx k = (f[b] - f[a]) / (z[b] - z[a]);
    const cplx L = std::log((z[b] - z0) / (z[a] - z0));
    s += (f[a] + k * (z0 - z[a])) * (1.0 / (z[a] - z0) - 1.0 / (z[b] - z0)) + k * L;
  }
  return s / cplx(0, 2 * M_PI);
}

std::vector<cplx> CauchySolver::velocityAt(const std::vector<cplx>& f, const std::vector<cplx>& z0, double tol) const {
  if (!(tol > 0)) {
    std::vector<cplx> w(z0.size());
    for (std::size_t i = 0; i < z0.size(); ++i) w[i] = velocityAt(f, z0[i]);
    return w;
  }
  return std::move(velocityAt(std::vector<const std::vector<cplx>*>{&f}, z0, tol).front());
}

std::vector<std::vector<cplx>> CauchySolver::velocityAt(const std::vector<const std::vector<cplx>*>& fs,
                                                        const std::vector<cplx>& z0, double tol) const {
  const std::size_t ns = fs.size();
  std::vector<std::vector<cplx>> w(ns, std::vector<cplx>(z0.size()));
  if (!(tol > 0)) {
    for (std::size_t r = 0; r < ns; ++r)
      for (std::size_t i = 0; i < z0.size(); ++i) w[r][i] = velocityAt(*fs[r], z0[i]);
    return w;
  }
  const auto& z = d_.z;
  const std::size_t n = z.size();
  constexpr double theta = 0.5;
  const int p = fast::treecodeOrder(tol, theta);
  const auto P = static_cast<std::size_t>(p);
  // k_e = df/dz on each element and the cells' moments A_k, per solution; the far series takes
  // A_k / k in real and imaginary parts.
  std::vector<std::vector<double>> k_re(ns, std::vector<double>(n)), k_im(ns, std::vector<double>(n)), a_re(ns), a_im(ns);
  {
    std::vector<cplx> kr(n), A;
    for (std::size_t r = 0; r < ns; ++r) {
      const auto& f = *fs[r];
      for (std::size_t a = 0; a < n; ++a) {
        const std::size_t b = (a + 1) % n;
        kr[a] = (f[b] - f[a]) / (z[b] - z[a]);
        k_re[r][a] = kr[a].real(), k_im[r][a] = kr[a].imag();
      }
      const auto& order = elements_.order();
      elements_.pointMoments(
          p,
          [&](const fast::SourceTree::Cell& cl, fast::SourceTree::PointCharges& pc) {
            for (std::uint32_t i = cl.b; i < cl.e; ++i) {
              const std::uint32_t a = order[i];
              pc.add(z[(a + 1) % n], kr[a]), pc.add(z[a], -kr[a]);
            }
          },
          A);
      a_re[r].resize(A.size()), a_im[r].resize(A.size());
      for (std::size_t i = 0; i < A.size(); ++i) {
        const double kk = static_cast<double>(std::max<std::size_t>(i % P, 1));
        a_re[r][i] = A[i].real() / kk, a_im[r][i] = A[i].imag() / kk;
      }
    }
  }
  // The points in groups (the leaves of a tree over them, kGroup points at most): one traversal per
  // group. A cell is far for the whole group when cl.r <= theta (|c_T - c| - r_T), which implies the
  // single point's test cl.r <= theta |z0 - c| for each point of the group: the same error bound.
  // The far series are then summed cell by cell over the group's points, the near elements exactly,
  // both over the group padded to kGroup points (the padding repeats its first point and is dropped).
  const fast::SourceTree groups(z0, {}, static_cast<int>(kGroup));
  const auto& cells = elements_.cells();
  const auto& order = groups.order();
  std::vector<std::int32_t> far;
  std::vector<std::uint32_t> near;
  std::vector<double> ex, ey, kre, kim, ratio, qre, qim, lnr, arg;
  alignas(64) double gx[kGroup], gy[kGroup], sr[kGroup], si[kGroup];
  for (const auto& g : groups.cells()) {
    if (g.child >= 0) continue;
    far.clear(), near.clear();
    elements_.visit(
        [&](const fast::SourceTree::Cell& cl) {
          const double room = std::sqrt(std::norm(g.c - cl.c)) - g.r;
          return room > 0 && cl.r <= theta * room;
        },
        [&](std::int32_t id) { far.push_back(id); }, [&](std::uint32_t a) { near.push_back(a); });
    const std::size_t m = g.e - g.b;
    for (std::size_t q = 0; q < kGroup; ++q) {
      const cplx zq = z0[order[g.b + (q < m ? q : 0)]];
      gx[q] = zq.real(), gy[q] = zq.imag();
    }
    // log((z_b - z0) / (z_a - z0)) = ln(|u_b|^2 / |u_a|^2) / 2 + i arg(u_b conj(u_a)) for every point and
    // near element, the logs and args over the whole block at once (fast/vector_math.hpp).
    const std::size_t nn = near.size(), mn = kGroup * nn;
    ex.resize(2 * nn), ey.resize(2 * nn), kre.resize(nn), kim.resize(nn);
    ratio.resize(mn), qre.resize(mn), qim.resize(mn), lnr.resize(mn), arg.resize(mn);
    for (std::size_t e = 0; e < nn; ++e) {
      const std::uint32_t a = near[e];
      const cplx za = z[a], zb = z[(a + 1) % n];
      ex[2 * e] = za.real(), ey[2 * e] = za.imag(), ex[2 * e + 1] = zb.real(), ey[2 * e + 1] = zb.imag();
    }
    nearElementTerms(ex.data(), ey.data(), nn, gx, gy, ratio.data(), qre.data(), qim.data());
    fast::logs(ratio.data(), lnr.data(), mn);
    fast::atan2s(qim.data(), qre.data(), arg.data(), mn);
    for (std::size_t r = 0; r < ns; ++r) {
      std::fill(sr, sr + kGroup, 0.0), std::fill(si, si + kGroup, 0.0);
      for (std::int32_t id : far) {
        const auto& cl = cells[static_cast<std::size_t>(id)];
        const std::size_t o = static_cast<std::size_t>(id) * P;
        farLogSeriesAt(&a_re[r][o], &a_im[r][o], p, cl.c.real(), cl.c.imag(), cl.h, gx, gy, sr, si);
      }
      for (std::size_t e = 0; e < nn; ++e) kre[e] = k_re[r][near[e]], kim[e] = k_im[r][near[e]];
      nearElementSum(kre.data(), kim.data(), nn, lnr.data(), arg.data(), sr, si);
      for (std::size_t q = 0; q < m; ++q) w[r][order[g.b + q]] = cplx(sr[q], si[q]) / cplx(0, 2 * M_PI);
    }
  }
  return w;
}

}  // namespace ssfsrvm::section
