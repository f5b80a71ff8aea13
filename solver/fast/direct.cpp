// Direct regularised Biot-Savart sums (blob kernels after Cottet & Koumoutsakos 2000).
// Velocity of blob j at z:  u - i v = Gamma_j / (2 pi i) * conj(z - z_j) / r^2 * f(r^2),
// so u = -g dy K, v = g dx K with g = Gamma / (2 pi), K = f / r^2:
//   algebraic: K = 1 / (r^2 + delta^2)
//   Gaussian:  K = (1 - exp(-s)) / r^2 = phi(s) / delta^2,  s = r^2 / delta^2,
// where phi(s) = (1 - e^-s) / s is evaluated without cancellation (phi(0) = 1).
#include "solver/fast/direct.hpp"

#include <omp.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define SSFSRVM_FAST_CLONES \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#define SSFSRVM_FAST_INLINE __attribute__((always_inline)) inline
#else
#define SSFSRVM_FAST_CLONES
#define SSFSRVM_FAST_INLINE inline
#endif

namespace ssfsrvm::fast {
namespace detail {
namespace {

// phi(s) = (1 - exp(-s)) / s for s >= 0, branch-free so that it vectorises.
// exp(-s) = 2^k e^f with k = round(-s / ln 2), |f| <= ln2 / 2, and e^f = 1 + f Q(f) with the
// Taylor polynomial Q(f) = sum_j f^j / (j+1)!. When k = 0, f = -s and phi = Q(f) exactly, which
// removes the cancellation of 1 - exp(-s) near the core centre (see the return statement).
SSFSRVM_FAST_INLINE double phiGauss(double s0) {
  const double s = s0 < 700.0 ? s0 : 700.0;  // exp(-700) is already negligible
  constexpr double kShift = 6755399441055744.0;  // 1.5 * 2^52: round-to-integer trick
  constexpr double kLog2e = 1.4426950408889634;
  constexpr double kLn2Hi = 6.93145751953125e-1;
  constexpr double kLn2Lo = 1.42860682030941723212e-6;
  const double t = -s * kLog2e + kShift;
  const double k = t - kShift;
  const double f = (-s - k * kLn2Hi) - k * kLn2Lo;
  // Q(f), terms to f^13 / 14! (|f| <= 0.347: truncation < 1e-17)
  double q = 1.0 / 87178291200.0;
  q = q * f + 1.0 / 6227020800.0;
  q = q * f + 1.0 / 479001600.0;
  q = q * f + 1.0 / 39916800.0;
  q = q * f + 1.0 / 3628800.0;
  q = q * f + 1.0 / 362880.0;
  q = q * f + 1.0 / 40320.0;
  q = q * f + 1.0 / 5040.0;
  q = q * f + 1.0 / 720.0;
  q = q * f + 1.0 / 120.0;
  q = q * f + 1.0 / 24.0;
  q = q * f + 1.0 / 6.0;
  q = q * f + 0.5;
  q = q * f + 1.0;
  const std::uint64_t bits = (std::bit_cast<std::uint64_t>(t) << 52) + (std::uint64_t{1023} << 52);
  const double p2 = std::bit_cast<double>(bits);  // 2^k
  // 1 - exp(-s) = (1 - 2^k) - 2^k f Q; for k = 0 the first term vanishes exactly and s = -f, so
  // the quotient is Q(f) to rounding. The 1e-300 terms make s = 0 give 1 without a branch.
  return ((1.0 - p2) - p2 * f * q + 1e-300) / (s0 + 1e-300);
}

SSFSRVM_FAST_INLINE float phiGauss(float s0) {
  const float s = s0 < 80.0f ? s0 : 80.0f;
  constexpr float kShift = 12582912.0f;  // 1.5 * 2^23
  constexpr float kLog2e = 1.44269504f;
  constexpr float kLn2Hi = 0.693359375f;
  constexpr float kLn2Lo = -2.12194440e-4f;
  const float t = -s * kLog2e + kShift;
  const float k = t - kShift;
  const float f = (-s - k * kLn2Hi) - k * kLn2Lo;
  float q = 1.0f / 3628800.0f;
  q = q * f + 1.0f / 362880.0f;
  q = q * f + 1.0f / 40320.0f;
  q = q * f + 1.0f / 5040.0f;
  q = q * f + 1.0f / 720.0f;
  q = q * f + 1.0f / 120.0f;
  q = q * f + 1.0f / 24.0f;
  q = q * f + 1.0f / 6.0f;
  q = q * f + 0.5f;
  q = q * f + 1.0f;
  const std::uint32_t bits = (std::bit_cast<std::uint32_t>(t) << 23) + (std::uint32_t{127} << 23);
  const float p2 = std::bit_cast<float>(bits);
  return ((1.0f - p2) - p2 * f * q + 1e-30f) / (s0 + 1e-30f);
}

template <class T>
SSFSRVM_FAST_INLINE void algebraicBody(const SourceBlock<T>& s, const T* tx, const T* ty,
                                       std::size_t nt, T* u, T* v) {
  const T* __restrict sx = s.x;
  const T* __restrict sy = s.y;
  const T* __restrict sg = s.g;
  const T* __restrict sc = s.c;
  const std::size_t ns = s.n;
  for (std::size_t i = 0; i < nt; ++i) {
    const T xi = tx[i];
    const T yi = ty[i];
    T au = 0;
    T av = 0;
#pragma omp simd reduction(+ : au, av)
    for (std::size_t j = 0; j < ns; ++j) {
      const T dx = xi - sx[j];
      const T dy = yi - sy[j];
      const T den = dx * dx + dy * dy + sc[j];
      const T k = sg[j] / den;
      au += -dy * k;
      av += dx * k;
    }
    u[i] += au;
    v[i] += av;
  }
}

template <class T>
SSFSRVM_FAST_INLINE void gaussianBody(const SourceBlock<T>& s, const T* tx, const T* ty,
                                      std::size_t nt, T* u, T* v) {
  const T* __restrict sx = s.x;
  const T* __restrict sy = s.y;
  const T* __restrict sg = s.g;
  const T* __restrict sc = s.c;
  const std::size_t ns = s.n;
  for (std::size_t i = 0; i < nt; ++i) {
    const T xi = tx[i];
    const T yi = ty[i];
    T au = 0;
    T av = 0;
#pragma omp simd reduction(+ : au, av)
    for (std::size_t j = 0; j < ns; ++j) {
      const T dx = xi - sx[j];
      const T dy = yi - sy[j];
      const T ic = sc[j];
      const T k = sg[j] * ic * phiGauss((dx * dx + dy * dy) * ic);
      au += -dy * k;
      av += dx * k;
    }
    u[i] += au;
    v[i] += av;
  }
}

}  // namespace

// Runtime-dispatched clones (ifunc); not static because GCC 12 clones need external linkage.
SSFSRVM_FAST_CLONES void accumulateAlgebraicD(const SourceBlock<double>& s, const double* tx,
                                              const double* ty, std::size_t nt, double* u,
                                              double* v) {
  algebraicBody(s, tx, ty, nt, u, v);
}
SSFSRVM_FAST_CLONES void accumulateGaussianD(const SourceBlock<double>& s, const double* tx,
                                             const double* ty, std::size_t nt, double* u,
                                             double* v) {
  gaussianBody(s, tx, ty, nt, u, v);
}
SSFSRVM_FAST_CLONES void accumulateAlgebraicF(const SourceBlock<float>& s, const float* tx,
                                              const float* ty, std::size_t nt, float* u, float* v) {
  algebraicBody(s, tx, ty, nt, u, v);
}
SSFSRVM_FAST_CLONES void accumulateGaussianF(const SourceBlock<float>& s, const float* tx,
                                             const float* ty, std::size_t nt, float* u, float* v) {
  gaussianBody(s, tx, ty, nt, u, v);
}

void accumulate(CoreKind core, const SourceBlock<double>& s, const double* tx, const double* ty,
                std::size_t nt, double* u, double* v) {
  if (core == CoreKind::Algebraic) accumulateAlgebraicD(s, tx, ty, nt, u, v);
  else accumulateGaussianD(s, tx, ty, nt, u, v);
}
void accumulate(CoreKind core, const SourceBlock<float>& s, const float* tx, const float* ty,
                std::size_t nt, float* u, float* v) {
  if (core == CoreKind::Algebraic) accumulateAlgebraicF(s, tx, ty, nt, u, v);
  else accumulateGaussianF(s, tx, ty, nt, u, v);
}

}  // namespace detail

namespace {

// Tiles: a source tile of kSrcTile blobs (4 arrays, 32 KB in double) stays in L1/L2 while a block
// of targets runs over it. Both sizes are constants, so the summation order never depends on the
// thread count.
constexpr std::size_t kSrcTile = 1024;
constexpr std::size_t kTgtBlock = 128;

template <class T>
void directImpl(const BlobSetT<T>& src, PointsViewT<T> tgt, VelocityT<T>& out,
                const DirectOptions& opt) {
  const std::size_t ns = src.size();
  const std::size_t nt = tgt.size();
  out.assign(nt);
  if (ns == 0 || nt == 0) return;
  std::vector<T> g(ns), c(ns);
  const T inv2pi = T(0.5 / std::numbers::pi);
  for (std::size_t j = 0; j < ns; ++j) {
    g[j] = src.gamma[j] * inv2pi;
    c[j] = detail::coreParam(opt.core, src.core[j]);
  }
  const std::size_t nblocks = (nt + kTgtBlock - 1) / kTgtBlock;
  const int threads = opt.threads > 0 ? opt.threads : omp_get_max_threads();
  T* u = out.u.data();
  T* v = out.v.data();
#pragma omp parallel for schedule(dynamic, 4) num_threads(threads) if (ns * nt >= 2000000)
  for (std::size_t b = 0; b < nblocks; ++b) {
    const std::size_t i0 = b * kTgtBlock;
    const std::size_t m = std::min(kTgtBlock, nt - i0);
    for (std::size_t j0 = 0; j0 < ns; j0 += kSrcTile) {
      const detail::SourceBlock<T> blk{src.x.data() + j0, src.y.data() + j0, g.data() + j0,
                                       c.data() + j0, std::min(kSrcTile, ns - j0)};
      detail::accumulate(opt.core, blk, tgt.x + i0, tgt.y + i0, m, u + i0, v + i0);
    }
  }
}

template <class T>
#if defined(__GNUC__) && !defined(__clang__)
__attribute__((optimize("no-tree-vectorize")))
#endif
void scalarImpl(const BlobSetT<T>& src, PointsViewT<T> tgt, VelocityT<T>& out, CoreKind core) {
  out.assign(tgt.size());
  const T inv2pi = T(0.5 / std::numbers::pi);
  for (std::size_t i = 0; i < tgt.size(); ++i) {
    T au = 0, av = 0;
    for (std::size_t j = 0; j < src.size(); ++j) {
      const T dx = tgt.x[i] - src.x[j];
      const T dy = tgt.y[i] - src.y[j];
      const T r2 = dx * dx + dy * dy;
      const T d2 = src.core[j] * src.core[j];
      T k;
      if (core == CoreKind::Algebraic) {
        k = T(1) / (r2 + d2);
      } else {
        k = r2 > T(0) ? -std::expm1(-r2 / d2) / r2 : T(1) / d2;
      }
      k *= src.gamma[j] * inv2pi;
      au -= dy * k;
      av += dx * k;
    }
    out.u[i] = au;
    out.v[i] = av;
  }
}

}  // namespace

void directVelocity(const BlobSet& sources, PointsView targets, Velocity& out,
                    const DirectOptions& options) {
  directImpl(sources, targets, out, options);
}
void directVelocity(const BlobSetF& sources, PointsViewF targets, VelocityF& out,
                    const DirectOptions& options) {
  directImpl(sources, targets, out, options);
}
void directVelocityScalar(const BlobSet& sources, PointsView targets, Velocity& out,
                          CoreKind core) {
  scalarImpl(sources, targets, out, core);
}
void directVelocityScalar(const BlobSetF& sources, PointsViewF targets, VelocityF& out,
                          CoreKind core) {
  scalarImpl(sources, targets, out, core);
}

}  // namespace ssfsrvm::fast
