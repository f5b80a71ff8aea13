#include "solver/fast/treecode.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define SSFSRVM_TREE_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define SSFSRVM_TREE_CLONES
#endif

namespace ssfsrvm::fast {

namespace {
using cplx = std::complex<double>;
constexpr int kMaxDepth = 40;  // below this a leaf keeps what it has (coincident sources)
}

SourceTree::SourceTree(const std::vector<cplx>& z, const std::vector<double>& extent, int leaf)
    : leaf_(std::max(1, leaf)) {
  if (!extent.empty() && extent.size() != z.size()) throw std::invalid_argument("SourceTree: extent and sources differ in size");
  if (z.empty()) return;
  double x0 = z[0].real(), x1 = x0, y0 = z[0].imag(), y1 = y0;
  for (const cplx& p : z) {
    x0 = std::min(x0, p.real()), x1 = std::max(x1, p.real());
    y0 = std::min(y0, p.imag()), y1 = std::max(y1, p.imag());
  }
  double h = 0.5 * std::max(x1 - x0, y1 - y0);
  if (!(h > 0)) h = 1;
  h *= 1 + 1e-9;
  order_.resize(z.size());
  for (std::size_t j = 0; j < z.size(); ++j) order_[j] = static_cast<std::uint32_t>(j);
  cells_.reserve(2 * z.size() / static_cast<std::size_t>(leaf_) + 16);
  Cell root;
  root.c = cplx(0.5 * (x0 + x1), 0.5 * (y0 + y1));
  root.h = h;
  root.b = 0;
  root.e = static_cast<std::uint32_t>(z.size());
  cells_.push_back(root);
  std::vector<std::uint32_t> scratch(2 * z.size());  // quadrant codes, then the sorted order
  build(0, 0, z, extent, scratch);
}

void SourceTree::build(std::int32_t id, int depth, const std::vector<cplx>& z, const std::vector<double>& extent,
                       std::vector<std::uint32_t>& scratch) {
  if (static_cast<int>(levels_.size()) <= depth) levels_.resize(static_cast<std::size_t>(depth) + 1);
  levels_[static_cast<std::size_t>(depth)].push_back(id);
  Cell cl = cells_[static_cast<std::size_t>(id)];
  double r = 0;
  for (std::uint32_t k = cl.b; k < cl.e; ++k) {
    const std::uint32_t j = order_[k];
    r = std::max(r, std::sqrt(std::norm(z[j] - cl.c)) + (extent.empty() ? 0.0 : extent[j]));
  }
  cells_[static_cast<std::size_t>(id)].r = r;
  if (cl.e - cl.b <= static_cast<std::uint32_t>(leaf_) || depth >= kMaxDepth) return;
  // Quadrants (x < c first, then y < c within each half) by a stable counting sort, so the order is a
  // function of the positions (the order stable partitions by x then y give).
  std::uint32_t count[4] = {0, 0, 0, 0};
  for (std::uint32_t k = cl.b; k < cl.e; ++k) {
    const std::uint32_t j = order_[k];
    const std::uint32_t quad = (z[j].real() < cl.c.real() ? 0u : 2u) + (z[j].imag() < cl.c.imag() ? 0u : 1u);
    scratch[k] = quad;
    ++count[quad];
  }
  std::uint32_t bounds[5] = {cl.b, 0, 0, 0, cl.e};
  for (int k = 1; k < 4; ++k) bounds[k] = bounds[k - 1] + count[k - 1];
  {
    std::uint32_t next[4] = {bounds[0], bounds[1], bounds[2], bounds[3]};
    std::uint32_t* sorted = scratch.data() + z.size();
    for (std::uint32_t k = cl.b; k < cl.e; ++k) sorted[next[scratch[k]]++] = order_[k];
    std::copy(sorted + cl.b, sorted + cl.e, order_.begin() + cl.b);
  }
  const double q = 0.5 * cl.h;
  const cplx centres[4] = {cl.c + cplx(-q, -q), cl.c + cplx(-q, q), cl.c + cplx(q, -q), cl.c + cplx(q, q)};
  const auto first_child = static_cast<std::int32_t>(cells_.size());
  std::int32_t n = 0;
  for (int k = 0; k < 4; ++k) {
    if (bounds[k + 1] == bounds[k]) continue;
    Cell c;
    c.c = centres[k];
    c.h = q;
    c.b = bounds[k];
    c.e = bounds[k + 1];
    cells_.push_back(c);
    ++n;
  }
  cells_[static_cast<std::size_t>(id)].child = first_child;
  cells_[static_cast<std::size_t>(id)].children = n;
  for (std::int32_t k = 0; k < n; ++k) build(first_child + k, depth + 1, z, extent, scratch);
}

void SourceTree::shiftUp(int p, std::vector<cplx>& out) const {
  const auto P = static_cast<std::size_t>(p);
  // Binomials C(l, k) for the shift, stored k-major: CT[k * P + l].
  std::vector<double> CT(P * P, 0.0);
  for (std::size_t l = 0; l < P; ++l) {
    CT[l] = 1;
    for (std::size_t k = 1; k <= l; ++k) CT[k * P + l] = CT[(k - 1) * P + l - 1] + (k < l ? CT[k * P + l - 1] : 0.0);
  }
  for (std::size_t lv = levels_.size(); lv-- > 0;) {
    for (std::int32_t id : levels_[lv]) {
      const Cell& cl = cells_[static_cast<std::size_t>(id)];
      if (cl.child < 0) continue;
      for (std::int32_t ch = cl.child; ch < cl.child + cl.children; ++ch) {
        const Cell& cc = cells_[static_cast<std::size_t>(ch)];
        shiftMoments(CT.data(), p, &out[static_cast<std::size_t>(ch) * P], cc.c, cc.h, cl.c, cl.h,
                     &out[static_cast<std::size_t>(id) * P]);
      }
    }
  }
}

namespace {
constexpr int kMaxTerms = 64;
}

SSFSRVM_TREE_CLONES void addPointMomentsMany(const double* x, const double* y, const double* q_re, const double* q_im,
                                             std::size_t n, cplx c, double h, int p, cplx* A) {
  constexpr std::size_t kChunk = 64;
  alignas(64) double wr[kChunk], wi[kChunk], pr[kChunk], pi[kChunk];
  const double cx = c.real(), cy = c.imag(), inv_h = 1.0 / h;
  for (std::size_t b = 0; b < n; b += kChunk) {
    const std::size_t m = std::min(kChunk, n - b);
#pragma omp simd
    for (std::size_t j = 0; j < m; ++j) {
      wr[j] = (x[b + j] - cx) * inv_h, wi[j] = (y[b + j] - cy) * inv_h;
      pr[j] = q_re[b + j], pi[j] = q_im[b + j];
    }
    for (int k = 0; k < p; ++k) {
      double sr = 0, si = 0;
#pragma omp simd reduction(+ : sr, si)
      for (std::size_t j = 0; j < m; ++j) {
        sr += pr[j], si += pi[j];
        const double r = pr[j] * wr[j] - pi[j] * wi[j];
        pi[j] = pr[j] * wi[j] + pi[j] * wr[j];
        pr[j] = r;
      }
      A[k] += cplx(sr, si);
    }
  }
}

SSFSRVM_TREE_CLONES void shiftMoments(const double* CT, int p, const cplx* A1, cplx c1, double h1, cplx c0, double h0,
                                      cplx* A0) {
  // a_k = A1_k (h1 / h0)^k and d^m, d = (c1 - c0) / h0, in real and imaginary parts.
  alignas(64) double ar[kMaxTerms], ai[kMaxTerms], dr[kMaxTerms], di[kMaxTerms];
  const cplx d = (c1 - c0) / h0;
  const double ratio = h1 / h0;
  double sc = 1, pr = 1, pim = 0;
  for (int k = 0; k < p; ++k) {
    ar[k] = A1[k].real() * sc, ai[k] = A1[k].imag() * sc;
    dr[k] = pr, di[k] = pim;
    sc *= ratio;
    const double r = pr * d.real() - pim * d.imag();
    pim = pr * d.imag() + pim * d.real();
    pr = r;
  }
  // A0_l += sum_k a_k C(l, k) d^(l - k): k outside, l >= k inside (contiguous: C transposed, CT[k p + l]).
  alignas(64) double sr[kMaxTerms] = {}, si[kMaxTerms] = {};
  const auto P = static_cast<std::size_t>(p);
  for (std::size_t k = 0; k < P; ++k) {
    const double a = ar[k], b = ai[k];
    const double* __restrict col = CT + k * P + k;
    double* __restrict tr = sr + k;
    double* __restrict ti = si + k;
#pragma omp simd
    for (std::size_t j = 0; j < P - k; ++j) {  // l = k + j
      tr[j] += col[j] * (a * dr[j] - b * di[j]);
      ti[j] += col[j] * (a * di[j] + b * dr[j]);
    }
  }
  for (std::size_t l = 0; l < P; ++l) A0[l] += cplx(sr[l], si[l]);
}

}  // namespace ssfsrvm::fast
