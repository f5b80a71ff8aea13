#pragma once
// Direct O(Ns * Nt) summation of the regularised 2-D Biot-Savart law, sources -> targets.
#include <cstddef>

#include "solver/fast/blobs.hpp"

namespace ssfsrvm::fast {

struct DirectOptions {
  CoreKind core = CoreKind::Gaussian;
  int threads = 0;  // 0: OpenMP default (all cores); results do not depend on it
};

// out.u, out.v are resized to targets.size() and overwritten. Vectorised (runtime-dispatched
// AVX-512 / AVX2 / SSE2 clones) and threaded over targets; each target's sum is formed by one
// thread in a fixed order, so the result is bit-identical for any thread count.
void directVelocity(const BlobSet& sources, PointsView targets, Velocity& out,
                    const DirectOptions& options = {});
void directVelocity(const BlobSetF& sources, PointsViewF targets, VelocityF& out,
                    const DirectOptions& options = {});

// Plain scalar reference (one thread, std::exp, no vectorisation): the yardstick for tests and
// benchmarks.
void directVelocityScalar(const BlobSet& sources, PointsView targets, Velocity& out, CoreKind core);
void directVelocityScalar(const BlobSetF& sources, PointsViewF targets, VelocityF& out,
                          CoreKind core);

namespace detail {
// Prepared source block: g = Gamma / (2 pi); c = delta^2 (algebraic) or 1 / delta^2 (Gaussian).
template <class T>
struct SourceBlock {
  const T* x;
  const T* y;
  const T* g;
  const T* c;
  std::size_t n;
};
// Prepared core parameter of one blob for the given kernel.
template <class T>
T coreParam(CoreKind core, T delta) {
  return core == CoreKind::Algebraic ? delta * delta : T(1) / (delta * delta);
}
// u[i] += sum_j ..., v[i] += sum_j ... over the block, for targets [0, nt). Sum order is fixed.
void accumulate(CoreKind core, const SourceBlock<double>& s, const double* tx, const double* ty,
                std::size_t nt, double* u, double* v);
void accumulate(CoreKind core, const SourceBlock<float>& s, const float* tx, const float* ty,
                std::size_t nt, float* u, float* v);
}  // namespace detail

}  // namespace ssfsrvm::fast
