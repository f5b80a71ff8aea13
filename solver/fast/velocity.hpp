#pragma once
// One entry point for blob-induced velocities: direct sum for small problems, FMM above a
// measured crossover (bench/fast/bench_fast --crossover).
#include <cstddef>

#include "solver/fast/blobs.hpp"

namespace ssfsrvm::fast {

enum class Method { Auto, Direct, Fmm };

// Ns * Nt above which Auto uses the FMM, i.e. sqrt of it for Ns = Nt. Measured on the reference
// machine (bench/README.md) at tolerance 1e-6, Gaussian core (500..1000 there). With the algebraic
// core the FMM keeps a much wider near field (see fmm.hpp), so its gain comes later.
inline constexpr std::size_t kDefaultCrossover = 800;

struct VelocityOptions {
  CoreKind core = CoreKind::Gaussian;
  double tolerance = 1e-6;          // relative L2 error allowed to the FMM
  Method method = Method::Auto;
  std::size_t crossover = kDefaultCrossover;  // Auto: FMM when Ns * Nt > crossover^2
  int threads = 0;                  // 0: OpenMP default; results do not depend on it
};

// Velocity (u, v) induced at the targets by the blobs; out is resized and overwritten.
// Targets may be the blobs themselves (points(blobs)) or boundary points.
// Returns the method actually used.
Method induceVelocity(const BlobSet& sources, PointsView targets, Velocity& out,
                      const VelocityOptions& options = {});
Velocity induceVelocity(const BlobSet& sources, PointsView targets,
                        const VelocityOptions& options = {});

}  // namespace ssfsrvm::fast
