#pragma once
// Population control of vortex blobs: same-sign blobs in one square cell merged into one at their
// circulation-weighted centroid. That keeps the total circulation and its first moment (the linear
// impulse) exactly, to round-off; the field changes only at the cell's scale (a quadrupole), so
// merging is done away from walls, where the boundary layer must stay resolved.
//
// Cells that grow with the distance from the body (mergeSameSignLevels): the field error a merge
// makes at the body, a distance d away, is of relative order (h / d)^2 for a cell of side h (the
// cluster's quadrupole against its monopole), so a cell may grow in proportion to d at the same error.
// Level L >= 0 holds the blobs with d in [d0 2^L, d0 2^(L+1)) and merges them in cells of side
// h0 2^L on a grid aligned to multiples of that side, so h / d stays within (h0 / 2 d0, h0 / d0]
// at every level; blobs of different levels are never merged together. With fixed cells (one level)
// the number of far cells a wake fills grows with its area; with cells proportional to d it grows
// only with the logarithm of the wake's extent.
#include <complex>
#include <functional>
#include <limits>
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

// The same with a cell side per blob: side(j) <= 0 keeps blob j as it is, side(j) = h > 0 merges it
// with the same-sign blobs of the same side in its cell of that side (a grid aligned to multiples
// of h). Order as mergeSameSign. accept(c), when given, is asked for every centroid c of two or more
// blobs: false keeps that cell's blobs as they are (e.g. a centroid that would fall inside a body,
// which a cell across a convex corner allows); a cell of one blob keeps it to the bit.
// max_strength bounds a merged blob's |Gamma|: a cell's blobs join its open group in their order
// until the next would take the group's |Gamma| above it; that blob opens a new group (a blob
// stronger than the bound alone is kept as it is).
MergeStats mergeSameSignCells(std::vector<std::complex<double>>& z, std::vector<double>& gamma,
                              const std::function<double(std::size_t)>& side,
                              std::vector<std::complex<double>>* extra = nullptr,
                              const std::function<bool(std::complex<double>)>& accept = {},
                              double max_strength = std::numeric_limits<double>::infinity());

// The cell side for a blob at distance d from the body (all lengths in the same unit):
//   d < from:                   near_cell (0: not merged, the wall layer kept as it is);
//   from 2^L <= d < from 2^(L+1): cell 2^L, L = 0 .. levels (the last level open-ended).
// levels = 0 and near_cell = 0 give the fixed cells of mergeSameSign beyond `from`.
struct MergeCells {
  double from = 6, cell = 1, near_cell = 0;
  int levels = 0;
};
double mergeCellSide(double d, const MergeCells& c);

// The strongest blob a viscous station's merge may make, as a blob Reynolds number |Gamma| / nu
// (StationVortices::kDefaultMergeMaxReynolds, StationSpec and the case file's numerics.merge_max_re
// default to it; the study in bench/README.md "Population control").
inline constexpr double kDefaultMergeMaxReynolds = 300;

}  // namespace ssfsrvm::section::vortex
