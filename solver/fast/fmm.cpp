// Adaptive 2-D FMM for the vortex velocity. References for the method (no code taken from them):
//   Greengard & Rokhlin 1987, J. Comput. Phys. 73: complex multipole / local expansions in 2-D.
//   Carrier, Greengard & Rokhlin 1988, SIAM J. Sci. Stat. Comput. 9: the adaptive quadtree.
//   Dehnen 2002, J. Comput. Phys. 179: dual-tree traversal with an acceptance criterion.
//
// With real charges g_j = Gamma_j / (2 pi) the field F(z) = sum_j g_j / (z - z_j) gives the
// complex velocity w = u - i v = -i F, i.e. u = Im F, v = Re F.
// Expansions are scaled by the cell half-width h to keep all coefficients O(1) at any depth:
//   multipole about c:  F = (1/h) sum_k A_k (h / (z - c))^(k+1),  A_k = sum_j g_j ((z_j - c)/h)^k
//   local about c:      F = sum_l B_l ((z - c) / h)^l
// Translations (derived from the binomial series, D = c_t - c_s):
//   M2M  A0_l = sum_{k<=l} C(l,k) A1_k (h1/h0)^k ((c1-c0)/h0)^(l-k)
//   M2L  B_l  = (1/D) (-h_t/D)^l sum_k C(k+l,k) A_k (h_s/D)^k
//   L2L  B1_m = sum_{l>=m} C(l,m) B0_l ((c1-c0)/h0)^(l-m) (h1/h0)^m
#include "solver/fast/fmm.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <utility>
#include <vector>

#include "solver/fast/direct.hpp"

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define SSFSRVM_FMM_CLONES \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define SSFSRVM_FMM_CLONES
#endif

namespace ssfsrvm::fast {

namespace detail {
// s_l += sum_k C(k+l, k) a_k for l < p (real matrix times complex vector, vectorised over l).
SSFSRVM_FMM_CLONES void m2lCore(const double* binom, int p, const double* are, const double* aim,
                                double* sre, double* sim) {
  for (int k = 0; k < p; ++k) {
    const double ar = are[k];
    const double ai = aim[k];
    const double* __restrict row = binom + static_cast<std::size_t>(k) * static_cast<std::size_t>(p);
    double* __restrict r = sre;
    double* __restrict im = sim;
    for (int l = 0; l < p; ++l) {
      r[l] += row[l] * ar;
      im[l] += row[l] * ai;
    }
  }
}
}  // namespace detail

namespace {

using cd = std::complex<double>;
constexpr int kMaxLevel = 28;
constexpr int kMaxOrder = 64;
constexpr int kDefaultLeaf = 48;
constexpr double kDefaultTheta = 0.6;
constexpr std::size_t kRootTargetCells = 256;

std::uint64_t spreadBits(std::uint32_t v) {
  std::uint64_t x = v;
  x = (x | (x << 16)) & 0x0000FFFF0000FFFFull;
  x = (x | (x << 8)) & 0x00FF00FF00FF00FFull;
  x = (x | (x << 4)) & 0x0F0F0F0F0F0F0F0Full;
  x = (x | (x << 2)) & 0x3333333333333333ull;
  x = (x | (x << 1)) & 0x5555555555555555ull;
  return x;
}

struct Cell {
  double cx, cy, h;
  std::uint32_t sb, se, tb, te;
  std::array<std::int32_t, 4> child;
  std::int32_t level;
  bool leaf;
  double coreMax;
};

struct Thread {
  std::vector<std::pair<std::int32_t, std::int32_t>> p2p;
  std::vector<double> gx, gy, gg, gc;
  std::size_t m2l = 0;
  std::size_t pairs = 0;
  std::size_t bytes() const {
    return p2p.capacity() * sizeof(p2p[0]) +
           (gx.capacity() + gy.capacity() + gg.capacity() + gc.capacity()) * sizeof(double);
  }
};

class Fmm {
 public:
  Fmm(const BlobSet& src, PointsView tgt, const FmmOptions& opt) : opt_(opt) {
    p_ = opt.order > 0 ? std::min(opt.order, kMaxOrder) : fmmOrderForTolerance(opt.tolerance, opt.theta);
    leaf_ = opt.leafSize > 0 ? static_cast<std::uint32_t>(opt.leafSize) : kDefaultLeaf;
    theta_ = opt.theta > 0 ? opt.theta : kDefaultTheta;
    const double tol = std::clamp(opt.tolerance, 1e-15, 0.5);
    reach_ = opt.core == CoreKind::Gaussian ? std::sqrt(std::log(1.0 / tol)) : 1.0 / std::sqrt(tol);
    threads_ = opt.threads > 0 ? opt.threads : omp_get_max_threads();
    sort(src, tgt);
    buildTree();
    binomials();
  }

  void run(Velocity& out, FmmStats* stats) {
    const std::size_t pc = static_cast<std::size_t>(p_) * cells_.size();
    mre_.assign(pc, 0.0);
    mim_.assign(pc, 0.0);
    lre_.assign(pc, 0.0);
    lim_.assign(pc, 0.0);
    hasL_.assign(cells_.size(), 0);
    su_.assign(ti_.size(), 0.0);
    sv_.assign(ti_.size(), 0.0);
    upward();
    std::vector<Thread> work(static_cast<std::size_t>(threads_));
    const std::size_t nroots = roots_.size();
    std::vector<std::size_t> m2lCount(nroots, 0), pairCount(nroots, 0);
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads_) if (ti_.size() >= 4096)
    for (std::size_t r = 0; r < nroots; ++r) {
      Thread& th = work[static_cast<std::size_t>(omp_get_thread_num())];
      th.p2p.clear();
      th.m2l = 0;
      th.pairs = 0;
      interact(roots_[r], 0, th);
      downward(roots_[r]);
      nearField(th);
      m2lCount[r] = th.m2l;
      pairCount[r] = th.pairs;
    }
    out.assign(ti_.size());
    for (std::size_t i = 0; i < ti_.size(); ++i) {
      out.u[ti_[i]] = su_[i];
      out.v[ti_[i]] = sv_[i];
    }
    if (stats != nullptr) {
      stats->order = p_;
      stats->cells = cells_.size();
      stats->depth = 0;
      for (const Cell& c : cells_) stats->depth = std::max(stats->depth, c.level);
      stats->m2l = 0;
      stats->p2pPairs = 0;
      for (std::size_t r = 0; r < nroots; ++r) {
        stats->m2l += m2lCount[r];
        stats->p2pPairs += pairCount[r];
      }
      std::size_t b = (mre_.capacity() + mim_.capacity() + lre_.capacity() + lim_.capacity() +
                       sx_.capacity() + sy_.capacity() + sg_.capacity() + sc_.capacity() +
                       sd_.capacity() + tx_.capacity() + ty_.capacity() + su_.capacity() +
                       sv_.capacity() + binom_.capacity() + binomL_.capacity()) * sizeof(double);
      b += (skey_.capacity() + tkey_.capacity()) * sizeof(std::uint64_t);
      b += ti_.capacity() * sizeof(std::uint32_t) + cells_.capacity() * sizeof(Cell);
      b += roots_.capacity() * sizeof(std::int32_t) + hasL_.capacity() + sortBytes_;
      for (const Thread& th : work) b += th.bytes();
      stats->bytes = b;
    }
  }

 private:
  // ---- tree ------------------------------------------------------------------------------------
  void sort(const BlobSet& src, PointsView tgt) {
    const std::size_t ns = src.size(), nt = tgt.size();
    double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
    bool first = true;
    auto extend = [&](double x, double y) {
      if (first) { x0 = x1 = x; y0 = y1 = y; first = false; return; }
      x0 = std::min(x0, x); x1 = std::max(x1, x); y0 = std::min(y0, y); y1 = std::max(y1, y);
    };
    for (std::size_t j = 0; j < ns; ++j) extend(src.x[j], src.y[j]);
    for (std::size_t i = 0; i < nt; ++i) extend(tgt.x[i], tgt.y[i]);
    double size = std::max(x1 - x0, y1 - y0);
    if (!(size > 0)) size = 1.0;
    size *= 1.0 + 1e-9;
    rootX_ = 0.5 * (x0 + x1);
    rootY_ = 0.5 * (y0 + y1);
    rootH_ = 0.5 * size;
    const double scale = static_cast<double>(1u << kMaxLevel) / size;
    const double ox = rootX_ - rootH_, oy = rootY_ - rootH_;
    const std::uint32_t maxq = (1u << kMaxLevel) - 1;
    auto key = [&](double x, double y) {
      const double fx = std::clamp((x - ox) * scale, 0.0, static_cast<double>(maxq));
      const double fy = std::clamp((y - oy) * scale, 0.0, static_cast<double>(maxq));
      return spreadBits(static_cast<std::uint32_t>(fx)) |
             (spreadBits(static_cast<std::uint32_t>(fy)) << 1);
    };
    std::vector<std::pair<std::uint64_t, std::uint32_t>> ks(ns), kt(nt);
    sortBytes_ = (ns + nt) * sizeof(ks[0]);
    for (std::size_t j = 0; j < ns; ++j) ks[j] = {key(src.x[j], src.y[j]), static_cast<std::uint32_t>(j)};
    for (std::size_t i = 0; i < nt; ++i) kt[i] = {key(tgt.x[i], tgt.y[i]), static_cast<std::uint32_t>(i)};
    std::sort(ks.begin(), ks.end());
    std::sort(kt.begin(), kt.end());
    skey_.resize(ns); sx_.resize(ns); sy_.resize(ns); sg_.resize(ns); sc_.resize(ns); sd_.resize(ns);
    const double inv2pi = 0.5 / std::numbers::pi;
    for (std::size_t j = 0; j < ns; ++j) {
      const std::uint32_t o = ks[j].second;
      skey_[j] = ks[j].first;
      sx_[j] = src.x[o];
      sy_[j] = src.y[o];
      sg_[j] = src.gamma[o] * inv2pi;
      sd_[j] = src.core[o];
      sc_[j] = detail::coreParam(opt_.core, src.core[o]);
    }
    tkey_.resize(nt); tx_.resize(nt); ty_.resize(nt); ti_.resize(nt);
    for (std::size_t i = 0; i < nt; ++i) {
      const std::uint32_t o = kt[i].second;
      tkey_[i] = kt[i].first;
      tx_[i] = tgt.x[o];
      ty_[i] = tgt.y[o];
      ti_[i] = o;
    }
  }

  std::int32_t build(int level, double cx, double cy, double h, std::uint64_t keyLo,
                     std::uint32_t sb, std::uint32_t se, std::uint32_t tb, std::uint32_t te) {
    const auto id = static_cast<std::int32_t>(cells_.size());
    cells_.push_back(Cell{cx, cy, h, sb, se, tb, te, {-1, -1, -1, -1}, level, true, 0.0});
    if ((se - sb <= leaf_ && te - tb <= leaf_) || level >= kMaxLevel) return id;
    cells_[static_cast<std::size_t>(id)].leaf = false;
    const std::uint64_t quarter = std::uint64_t{1} << (2 * (kMaxLevel - level - 1));
    std::uint32_t s0 = sb, t0 = tb;
    for (int q = 0; q < 4; ++q) {
      const std::uint64_t hi = keyLo + static_cast<std::uint64_t>(q + 1) * quarter;
      const auto s1 = static_cast<std::uint32_t>(
          std::lower_bound(skey_.begin() + s0, skey_.begin() + se, hi) - skey_.begin());
      const auto t1 = static_cast<std::uint32_t>(
          std::lower_bound(tkey_.begin() + t0, tkey_.begin() + te, hi) - tkey_.begin());
      if (s1 > s0 || t1 > t0) {
        const double hh = 0.5 * h;
        const std::int32_t c = build(level + 1, cx + ((q & 1) != 0 ? hh : -hh),
                                     cy + ((q & 2) != 0 ? hh : -hh), hh,
                                     keyLo + static_cast<std::uint64_t>(q) * quarter, s0, s1, t0, t1);
        cells_[static_cast<std::size_t>(id)].child[static_cast<std::size_t>(q)] = c;
      }
      s0 = s1;
      t0 = t1;
    }
    return id;
  }

  void buildTree() {
    cells_.clear();
    cells_.reserve(4 * (skey_.size() + tkey_.size()) / leaf_ + 16);
    build(0, rootX_, rootY_, rootH_, 0, 0, static_cast<std::uint32_t>(skey_.size()), 0,
          static_cast<std::uint32_t>(tkey_.size()));
    int maxLevel = 0;
    for (const Cell& c : cells_) maxLevel = std::max(maxLevel, c.level);
    levels_.assign(static_cast<std::size_t>(maxLevel) + 1, {});
    for (std::size_t i = 0; i < cells_.size(); ++i)
      levels_[static_cast<std::size_t>(cells_[i].level)].push_back(static_cast<std::int32_t>(i));
    // Target roots: a frontier fixed by the tree alone (never by the thread count).
    roots_.assign(1, 0);
    while (roots_.size() < kRootTargetCells) {
      std::vector<std::int32_t> next;
      bool grew = false;
      for (std::int32_t r : roots_) {
        const Cell& c = cells_[static_cast<std::size_t>(r)];
        if (c.leaf) { next.push_back(r); continue; }
        grew = true;
        for (std::int32_t ch : c.child) if (ch >= 0) next.push_back(ch);
      }
      roots_.swap(next);
      if (!grew) break;
    }
    std::erase_if(roots_, [&](std::int32_t r) {
      const Cell& c = cells_[static_cast<std::size_t>(r)];
      return c.te == c.tb;
    });
  }

  void binomials() {
    // binom_[k * p + l] = C(k + l, k) (M2L); binomL_[n * p + k] = C(n, k) (M2M, L2L)
    const auto p = static_cast<std::size_t>(p_);
    std::vector<double> pas((2 * p + 1) * (2 * p + 1), 0.0);
    const std::size_t w = 2 * p + 1;
    for (std::size_t n = 0; n < w; ++n) {
      pas[n * w] = 1.0;
      for (std::size_t k = 1; k <= n; ++k) pas[n * w + k] = pas[(n - 1) * w + k - 1] + (k < n ? pas[(n - 1) * w + k] : 0.0);
    }
    binom_.resize(p * p);
    binomL_.resize(p * p);
    for (std::size_t k = 0; k < p; ++k)
      for (std::size_t l = 0; l < p; ++l) {
        binom_[k * p + l] = pas[(k + l) * w + k];
        binomL_[k * p + l] = l <= k ? pas[k * w + l] : 0.0;
      }
  }

  // ---- upward pass -------------------------------------------------------------------------------
  void upward() {
    const auto p = static_cast<std::size_t>(p_);
    for (std::size_t lv = levels_.size(); lv-- > 0;) {
      const std::vector<std::int32_t>& ids = levels_[lv];
#pragma omp parallel for schedule(dynamic, 16) num_threads(threads_) if (ids.size() >= 256)
      for (std::size_t n = 0; n < ids.size(); ++n) {
        Cell& c = cells_[static_cast<std::size_t>(ids[n])];
        if (c.se == c.sb) continue;
        double* ar = &mre_[static_cast<std::size_t>(ids[n]) * p];
        double* ai = &mim_[static_cast<std::size_t>(ids[n]) * p];
        if (c.leaf) {
          double cm = 0.0;
          const double ih = 1.0 / c.h;
          for (std::uint32_t j = c.sb; j < c.se; ++j) {
            cm = std::max(cm, sd_[j]);
            const cd w((sx_[j] - c.cx) * ih, (sy_[j] - c.cy) * ih);
            cd pw(sg_[j], 0.0);
            for (std::size_t k = 0; k < p; ++k) {
              ar[k] += pw.real();
              ai[k] += pw.imag();
              pw *= w;
            }
          }
          c.coreMax = cm;
          continue;
        }
        double cm = 0.0;
        std::array<cd, kMaxOrder> a{}, dp{};
        for (std::int32_t ch : c.child) {
          if (ch < 0) continue;
          const Cell& cc = cells_[static_cast<std::size_t>(ch)];
          if (cc.se == cc.sb) continue;
          cm = std::max(cm, cc.coreMax);
          const double* br = &mre_[static_cast<std::size_t>(ch) * p];
          const double* bi = &mim_[static_cast<std::size_t>(ch) * p];
          const cd d((cc.cx - c.cx) / c.h, (cc.cy - c.cy) / c.h);
          double half = 1.0;
          dp[0] = 1.0;
          for (std::size_t k = 0; k < p; ++k) {
            a[k] = cd(br[k], bi[k]) * half;
            half *= 0.5;
            if (k > 0) dp[k] = dp[k - 1] * d;
          }
          for (std::size_t l = 0; l < p; ++l) {
            cd s = 0.0;
            for (std::size_t k = 0; k <= l; ++k) s += binomL_[l * p + k] * a[k] * dp[l - k];
            ar[l] += s.real();
            ai[l] += s.imag();
          }
        }
        c.coreMax = cm;
      }
    }
  }

  // ---- traversal -----------------------------------------------------------------------------
  void m2l(std::int32_t s, std::int32_t t) {
    const auto p = static_cast<std::size_t>(p_);
    const Cell& S = cells_[static_cast<std::size_t>(s)];
    const Cell& T = cells_[static_cast<std::size_t>(t)];
    const cd inv = 1.0 / cd(T.cx - S.cx, T.cy - S.cy);
    const cd xs = S.h * inv;
    const cd xt = -T.h * inv;
    std::array<double, kMaxOrder> are{}, aim{}, sre{}, sim{};
    const double* mr = &mre_[static_cast<std::size_t>(s) * p];
    const double* mi = &mim_[static_cast<std::size_t>(s) * p];
    cd pw = 1.0;
    for (std::size_t k = 0; k < p; ++k) {
      const cd a = cd(mr[k], mi[k]) * pw;
      are[k] = a.real();
      aim[k] = a.imag();
      pw *= xs;
    }
    detail::m2lCore(binom_.data(), p_, are.data(), aim.data(), sre.data(), sim.data());
    double* lr = &lre_[static_cast<std::size_t>(t) * p];
    double* li = &lim_[static_cast<std::size_t>(t) * p];
    pw = inv;
    for (std::size_t l = 0; l < p; ++l) {
      const cd b = cd(sre[l], sim[l]) * pw;
      lr[l] += b.real();
      li[l] += b.imag();
      pw *= xt;
    }
    hasL_[static_cast<std::size_t>(t)] = 1;
  }

  void interact(std::int32_t t, std::int32_t s, Thread& th) {
    const Cell& T = cells_[static_cast<std::size_t>(t)];
    const Cell& S = cells_[static_cast<std::size_t>(s)];
    if (T.te == T.tb || S.se == S.sb) return;
    const double dx = T.cx - S.cx, dy = T.cy - S.cy;
    const double dist = std::sqrt(dx * dx + dy * dy);
    const double rad = std::numbers::sqrt2 * (T.h + S.h);
    const std::size_t pairs = static_cast<std::size_t>(S.se - S.sb) * (T.te - T.tb);
    if (rad <= theta_ * dist && dist - rad >= reach_ * S.coreMax) {
      if (pairs <= static_cast<std::size_t>(p_ * p_)) {
        th.p2p.emplace_back(t, s);
        th.pairs += pairs;
      } else {
        m2l(s, t);
        ++th.m2l;
      }
      return;
    }
    if (T.leaf && S.leaf) {
      th.p2p.emplace_back(t, s);
      th.pairs += pairs;
      return;
    }
    if (S.leaf || (!T.leaf && T.h >= S.h)) {
      for (std::int32_t c : T.child) if (c >= 0) interact(c, s, th);
    } else {
      for (std::int32_t c : S.child) if (c >= 0) interact(t, c, th);
    }
  }

  // ---- downward pass -------------------------------------------------------------------------
  void downward(std::int32_t id) {
    const auto p = static_cast<std::size_t>(p_);
    const Cell& c = cells_[static_cast<std::size_t>(id)];
    if (c.te == c.tb) return;
    const double* br = &lre_[static_cast<std::size_t>(id) * p];
    const double* bi = &lim_[static_cast<std::size_t>(id) * p];
    if (c.leaf) {
      if (hasL_[static_cast<std::size_t>(id)] == 0) return;
      const double ih = 1.0 / c.h;
      for (std::uint32_t i = c.tb; i < c.te; ++i) {
        const cd w((tx_[i] - c.cx) * ih, (ty_[i] - c.cy) * ih);
        cd f(br[p - 1], bi[p - 1]);
        for (std::size_t l = p - 1; l-- > 0;) f = f * w + cd(br[l], bi[l]);
        su_[i] += f.imag();
        sv_[i] += f.real();
      }
      return;
    }
    if (hasL_[static_cast<std::size_t>(id)] != 0) {
      std::array<cd, kMaxOrder> dp{};
      for (std::int32_t ch : c.child) {
        if (ch < 0) continue;
        const Cell& cc = cells_[static_cast<std::size_t>(ch)];
        if (cc.te == cc.tb) continue;
        const cd d((cc.cx - c.cx) / c.h, (cc.cy - c.cy) / c.h);
        dp[0] = 1.0;
        for (std::size_t k = 1; k < p; ++k) dp[k] = dp[k - 1] * d;
        double* cr = &lre_[static_cast<std::size_t>(ch) * p];
        double* ci = &lim_[static_cast<std::size_t>(ch) * p];
        double half = 1.0;
        for (std::size_t m = 0; m < p; ++m) {
          cd s = 0.0;
          for (std::size_t l = m; l < p; ++l) s += binomL_[l * p + m] * cd(br[l], bi[l]) * dp[l - m];
          s *= half;
          half *= 0.5;
          cr[m] += s.real();
          ci[m] += s.imag();
        }
        hasL_[static_cast<std::size_t>(ch)] = 1;
      }
    }
    for (std::int32_t ch : c.child) if (ch >= 0) downward(ch);
  }

  void nearField(Thread& th) {
    std::stable_sort(th.p2p.begin(), th.p2p.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::size_t g0 = 0;
    while (g0 < th.p2p.size()) {
      std::size_t g1 = g0;
      const std::int32_t t = th.p2p[g0].first;
      th.gx.clear(); th.gy.clear(); th.gg.clear(); th.gc.clear();
      while (g1 < th.p2p.size() && th.p2p[g1].first == t) {
        const Cell& S = cells_[static_cast<std::size_t>(th.p2p[g1].second)];
        th.gx.insert(th.gx.end(), sx_.begin() + S.sb, sx_.begin() + S.se);
        th.gy.insert(th.gy.end(), sy_.begin() + S.sb, sy_.begin() + S.se);
        th.gg.insert(th.gg.end(), sg_.begin() + S.sb, sg_.begin() + S.se);
        th.gc.insert(th.gc.end(), sc_.begin() + S.sb, sc_.begin() + S.se);
        ++g1;
      }
      const Cell& T = cells_[static_cast<std::size_t>(t)];
      const detail::SourceBlock<double> blk{th.gx.data(), th.gy.data(), th.gg.data(), th.gc.data(),
                                            th.gx.size()};
      detail::accumulate(opt_.core, blk, tx_.data() + T.tb, ty_.data() + T.tb, T.te - T.tb,
                         su_.data() + T.tb, sv_.data() + T.tb);
      g0 = g1;
    }
  }

  FmmOptions opt_;
  int p_ = 0;
  std::uint32_t leaf_ = kDefaultLeaf;
  double theta_ = kDefaultTheta;
  double reach_ = 0.0;
  int threads_ = 1;
  double rootX_ = 0, rootY_ = 0, rootH_ = 1;
  std::size_t sortBytes_ = 0;
  std::vector<std::uint64_t> skey_, tkey_;
  std::vector<double> sx_, sy_, sg_, sc_, sd_, tx_, ty_, su_, sv_;
  std::vector<std::uint32_t> ti_;
  std::vector<Cell> cells_;
  std::vector<std::vector<std::int32_t>> levels_;
  std::vector<std::int32_t> roots_;
  std::vector<double> binom_, binomL_, mre_, mim_, lre_, lim_;
  std::vector<char> hasL_;
};

}  // namespace

int fmmOrderForTolerance(double tolerance, double theta) {
  const double tol = std::clamp(tolerance, 1e-15, 0.5);
  const double th = theta > 0 ? theta : kDefaultTheta;
  // Measured (tests/solver/fast, uniform and shear-layer sets): the relative L2 error behaves like
  // 0.02 rho^p with rho ~ 0.58 at theta = 0.6; ask for half the tolerance.
  const double rho = std::min(0.95, 0.58 * th / kDefaultTheta);
  const int p = static_cast<int>(std::ceil(std::log(25.0 * tol) / std::log(rho)));
  return std::clamp(p, 4, kMaxOrder);
}

void fmmVelocity(const BlobSet& sources, PointsView targets, Velocity& out,
                 const FmmOptions& options, FmmStats* stats) {
  if (!sources.consistent()) throw std::invalid_argument("fmmVelocity: inconsistent blob arrays");
  if (sources.empty() || targets.size() == 0) {
    out.assign(targets.size());
    if (stats != nullptr) *stats = FmmStats{};
    return;
  }
  Fmm fmm(sources, targets, options);
  fmm.run(out, stats);
}

}  // namespace ssfsrvm::fast
