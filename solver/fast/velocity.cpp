#include "solver/fast/velocity.hpp"

#include "solver/fast/direct.hpp"
#include "solver/fast/fmm.hpp"

namespace ssfsrvm::fast {

Method induceVelocity(const BlobSet& sources, PointsView targets, Velocity& out,
                      const VelocityOptions& options) {
  Method m = options.method;
  if (m == Method::Auto) {
    const double work = static_cast<double>(sources.size()) * static_cast<double>(targets.size());
    const double c = static_cast<double>(options.crossover);
    m = work > c * c ? Method::Fmm : Method::Direct;
  }
  if (m == Method::Fmm) {
    FmmOptions f;
    f.core = options.core;
    f.tolerance = options.tolerance;
    f.threads = options.threads;
    fmmVelocity(sources, targets, out, f);
  } else {
    DirectOptions d;
    d.core = options.core;
    d.threads = options.threads;
    directVelocity(sources, targets, out, d);
  }
  return m;
}

Velocity induceVelocity(const BlobSet& sources, PointsView targets,
                        const VelocityOptions& options) {
  Velocity out;
  induceVelocity(sources, targets, out, options);
  return out;
}

}  // namespace ssfsrvm::fast
