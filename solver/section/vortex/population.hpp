#pragma once
// Population control of vortex blobs: same-sign blobs in one square cell merged into one at their
// circulation-weighted centroid. That keeps the total circulation and its first moment (the linear
// impulse) exactly; the field changes only at the cell's scale (a quadrupole), so merging is done
// away from walls, where the boundary layer must stay resolved.
#include <complex>
#include <functional>
#include <vector>

namespace ssfsrvm::section::vortex {

struct MergeStats {
  std::size_t before = 0, after = 0;
};

// Merges the blobs with eligible(z) true; the others are kept as they are, in their order, and the
// merged ones follow in the order of each cell's first blob (deterministic). `extra` holds further
// per-blob values (e.g. a velocity) carried along: a merged blob takes its cell's circulation-weighted mean.
MergeStats mergeSameSign(std::vector<std::complex<double>>& z, std::vector<double>& gamma, double cell,
                         const std::function<bool(std::complex<double>)>& eligible,
                         std::vector<std::complex<double>>* extra = nullptr);

}  // namespace ssfsrvm::section::vortex
