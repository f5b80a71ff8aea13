#pragma once
// The random walk's spread as a result: a figure computed from N independent seeds is reported
// as the ensemble mean with a confidence interval for it (Student's t, two-sided, the seeds taken
// as independent samples), and a trace as a per-time mean with the same band.
#include <functional>
#include <nlohmann/json.hpp>
#include <vector>

namespace ssfsrvm::analysis {

struct Interval {
  double mean = 0, low = 0, high = 0;  // mean and the confidence interval of the mean
  double stddev = 0;                   // sample standard deviation of the seeds
  int n_seeds = 0;
  double confidence = 0.95;
  double halfWidth() const { return 0.5 * (high - low); }
  bool contains(double v) const { return v >= low && v <= high; }
};

// Quantile of Student's t distribution with `dof` degrees of freedom (dof >= 1), 0 < p < 1.
double studentTQuantile(double p, int dof);

// Mean and t-interval of independent samples; with one sample the interval is unbounded.
Interval meanInterval(const std::vector<double>& samples, double confidence = 0.95);

struct TraceBand {
  std::vector<double> t;
  std::vector<Interval> value;  // per time
};

// Per-time band over runs sampled on the same time grid (runs[r][k] at t[k]).
TraceBand traceBand(const std::vector<double>& t, const std::vector<std::vector<double>>& runs,
                    double confidence = 0.95);

// {"mean", "low", "high", "n_seeds", "confidence", "stddev"}.
nlohmann::json intervalJson(const Interval& i);

struct SeedConvergence {
  Interval interval;
  int seeds_needed = 0;
  bool reached = false;  // false: max_seeds ran out first
};

// Adds seeds 0, 1, 2, ... (figure(seed) runs one seed and returns the figure) until the interval's
// half width is at most `target_half_width`, with at least `min_seeds` and at most `max_seeds`.
SeedConvergence seedsUntil(const std::function<double(int)>& figure, double target_half_width, int min_seeds,
                           int max_seeds, double confidence = 0.95);

}  // namespace ssfsrvm::analysis
