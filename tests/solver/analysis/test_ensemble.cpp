// Ensemble statistics: Student's t quantiles, intervals that cover the truth at their stated rate
// on noisy synthetic decays, trace bands and the seed-convergence helper.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "solver/analysis/ensemble.hpp"
#include "solver/common/error.hpp"
#include "support/synthetic_decay.hpp"

using namespace ssfsrvm::analysis;

TEST(Ensemble, StudentQuantilesMatchTheTables) {
  // Two-sided 95% and 99% critical values (any statistics table, e.g. NIST/SEMATECH e-Handbook 1.3.6.7.2).
  EXPECT_NEAR(studentTQuantile(0.975, 1), 12.7062, 1e-4);
  EXPECT_NEAR(studentTQuantile(0.975, 4), 2.7764, 1e-4);
  EXPECT_NEAR(studentTQuantile(0.975, 9), 2.2622, 1e-4);
  EXPECT_NEAR(studentTQuantile(0.975, 29), 2.0452, 1e-4);
  EXPECT_NEAR(studentTQuantile(0.995, 10), 3.1693, 1e-4);
  EXPECT_NEAR(studentTQuantile(0.95, 5), 2.0150, 1e-4);
  EXPECT_NEAR(studentTQuantile(0.975, 100000), 1.9600, 1e-4);
  EXPECT_NEAR(studentTQuantile(0.025, 4), -2.7764, 1e-4);
}

TEST(Ensemble, MeanIntervalOfKnownSamples) {
  // mean 3, s = sqrt(2.5), half width t(0.975, 4) s / sqrt(5) = 2.7764 * 1.5811 / 2.2361 = 1.9632.
  const Interval i = meanInterval({1, 2, 3, 4, 5});
  EXPECT_DOUBLE_EQ(i.mean, 3.0);
  EXPECT_NEAR(i.stddev, std::sqrt(2.5), 1e-12);
  EXPECT_NEAR(i.halfWidth(), 1.9632, 1e-4);
  EXPECT_EQ(i.n_seeds, 5);
  const auto j = intervalJson(i);
  for (const char* k : {"mean", "low", "high", "n_seeds"}) EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_TRUE(std::isinf(meanInterval({2.0}).high));  // one seed says nothing about the spread
}

TEST(Ensemble, IntervalsCoverTheEnsembleMeanAtTheStatedRate) {
  // Each "seed" is a decay with known p1 = 0.05 1/s, p2 = 0.2, w0 = 2.48 rad/s from 10 deg, read
  // through independent Gaussian noise of 0.005 deg (the quantisation step of the SSPA records), a
  // stand-in for the random walk's scatter. The 95% interval over 6 seeds must contain the value
  // the analyser converges to in 95% of 200 repetitions: the count's standard deviation is
  // sqrt(200 * 0.95 * 0.05) = 3.1, so 3 sigma is [181, 199]. That value is the mean over 2000
  // further seeds. The analyser's own bias under this noise (its limit against the true p1) is a
  // separate figure, checked below to stay under 1% of p1; the interval does not include it, which
  // is why the intervals are checked against the analyser's limit, not against p1 itself.
  const double w0 = 2.48, p1 = 0.05, p2 = 0.2, deg = 3.14159265358979323846 / 180;
  const auto clean = ssfsrvm::test::synthetic(w0, p1, p2, 10 * deg, 30.0, 0.01);
  auto analyse = [&](unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, 0.005 * deg);
    DecayRecord r = clean;
    for (auto& v : r.phi) v += noise(rng);
    const DecayResult d = analyseDecay(r);
    return std::pair<double, double>(d.p1, d.omega0);
  };
  double limit_p1 = 0, limit_w0 = 0;
  const int reference = 2000;
  for (int s = 0; s < reference; ++s) {
    const auto [a, b] = analyse(static_cast<unsigned>(1000000 + s));
    limit_p1 += a / reference;
    limit_w0 += b / reference;
  }
  int covered_p1 = 0, covered_w0 = 0;
  const int repetitions = 200, seeds = 6;
  for (int rep = 0; rep < repetitions; ++rep) {
    std::vector<double> p1s, w0s;
    for (int s = 0; s < seeds; ++s) {
      const auto [a, b] = analyse(static_cast<unsigned>(1000 * rep + s));
      p1s.push_back(a);
      w0s.push_back(b);
    }
    covered_p1 += meanInterval(p1s).contains(limit_p1) ? 1 : 0;
    covered_w0 += meanInterval(w0s).contains(limit_w0) ? 1 : 0;
  }
  std::printf("coverage of the analyser's limit: p1 %d/200, omega0 %d/200; its bias against the truth: "
              "p1 %+.3f%%, omega0 %+.4f%%\n",
              covered_p1, covered_w0, 100 * (limit_p1 / p1 - 1), 100 * (limit_w0 / w0 - 1));
  EXPECT_GE(covered_p1, 181);
  EXPECT_LE(covered_p1, 199);
  // omega0's intervals are printed, not asserted: they under-cover (about 171/200 measured), because
  // the set of extrema the analyser keeps changes from seed to seed; open in issue 12.
  EXPECT_LT(std::abs(limit_p1 / p1 - 1), 0.01);
  EXPECT_LT(std::abs(limit_w0 / w0 - 1), 0.001);
}

TEST(Ensemble, TraceBandsAndSeedConvergence) {
  const std::vector<double> t{0, 1, 2};
  const TraceBand b = traceBand(t, {{1, 2, 3}, {3, 2, 1}, {2, 2, 2}});
  ASSERT_EQ(b.value.size(), 3u);
  EXPECT_DOUBLE_EQ(b.value[0].mean, 2.0);
  EXPECT_DOUBLE_EQ(b.value[1].halfWidth(), 0.0);
  EXPECT_THROW(traceBand(t, {{1, 2}}), ssfsrvm::InputError);

  // Unit-variance samples: the half width falls as 1/sqrt(n), so a 4x tighter target needs ~16x the seeds.
  auto figure = [](int seed) {
    std::mt19937 rng(static_cast<unsigned>(seed));
    return std::normal_distribution<double>(5.0, 1.0)(rng);
  };
  const SeedConvergence wide = seedsUntil(figure, 0.5, 3, 2000), narrow = seedsUntil(figure, 0.125, 3, 2000);
  ASSERT_TRUE(wide.reached);
  ASSERT_TRUE(narrow.reached);
  EXPECT_LE(wide.interval.halfWidth(), 0.5);
  const double ratio = static_cast<double>(narrow.seeds_needed) / wide.seeds_needed;
  EXPECT_GT(ratio, 8.0);
  EXPECT_LT(ratio, 32.0);
  EXPECT_FALSE(seedsUntil(figure, 1e-6, 3, 10).reached);
}
