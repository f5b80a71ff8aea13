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
  std::size_t kept = 0;  // the ineligible blobs, first in the result
};

// Merges the blobs j with eligible(j) true (cells on the positions z); the others are kept as they
// are, in their order, and the merged ones follow in the order of each cell's first blob
// (deterministic). `extra` holds further per-blob
// values (e.g. a velocity) carried along: a merged blob takes its cell's circulation-weighted mean.
MergeStats mergeSameSign(std::vector<std::complex<double>>& z, std::vector<double>& gamma, double cell,
                         const std::function<bool(std::size_t)>& eligible,
                         std::vector<std::complex<double>>* extra = nullptr);

}  // namespace ssfsrvm::section::vortex
