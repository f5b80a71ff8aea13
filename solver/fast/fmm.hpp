#pragma once
// Adaptive quadtree fast multipole method for the 2-D (regularised) vortex velocity.
// Far field: complex multipole / local expansions of the Cauchy kernel 1 / (z - z_j)
// (Greengard & Rokhlin 1987; adaptive tree after Carrier, Greengard & Rokhlin 1988), here with a
// dual-tree traversal and a multipole acceptance criterion instead of explicit U/V/W/X lists.
// Near field: the regularised direct kernels of direct.hpp. A cell pair is treated in the far field
// only if it is geometrically well separated AND every source core is far enough away that the blob
// kernel equals the point vortex to the tolerance:
//   Gaussian:  distance >= delta * sqrt(ln(1 / tol))
//   algebraic: distance >= delta / sqrt(tol)   (its core decays only like (delta / r)^2)
#include <cstddef>

#include "solver/fast/blobs.hpp"

namespace ssfsrvm::fast {

struct FmmOptions {
  CoreKind core = CoreKind::Gaussian;
  double tolerance = 1e-6;  // target relative L2 error of the velocity
  int order = 0;            // expansion terms p; 0: chosen from the tolerance
  int leafSize = 0;         // max sources (and max targets) in a leaf; 0: default
  double theta = 0.0;       // acceptance (r_T + r_S) / distance <= theta; 0: default
  int threads = 0;          // 0: OpenMP default; results do not depend on it
};

struct FmmStats {
  int order = 0;
  int depth = 0;
  std::size_t cells = 0;
  std::size_t m2l = 0;         // multipole-to-local translations
  std::size_t p2pPairs = 0;    // near-field blob-target pairs
  std::size_t bytes = 0;       // peak bytes held by the FMM's own containers
};

// Expansion order used for a tolerance (and acceptance parameter theta).
int fmmOrderForTolerance(double tolerance, double theta = 0.0);

// out is resized to targets.size() and overwritten. Deterministic: bit-identical for any thread
// count (the work split is fixed by the tree, not by the threads).
void fmmVelocity(const BlobSet& sources, PointsView targets, Velocity& out,
                 const FmmOptions& options = {}, FmmStats* stats = nullptr);

}  // namespace ssfsrvm::fast
