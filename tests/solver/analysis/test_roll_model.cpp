#include <gtest/gtest.h>

#include <cmath>

#include "solver/analysis/decay.hpp"
#include "solver/analysis/roll_model.hpp"
#include "solver/common/error.hpp"

using namespace ssfsrvm::analysis;

TEST(RollModel, LinearDecayMatchesTheClosedForm) {
  // phi = phi0 e^{-zeta w t} (cos wd t + zeta w / wd sin wd t) for B2 = 0.
  const RollModel m{2.0, 0.3, 0.0, 50.0};
  const double w = std::sqrt(50.0 / 2.0), zeta = 0.3 / (2 * std::sqrt(50.0 * 2.0)), wd = w * std::sqrt(1 - zeta * zeta);
  const RollTrace r = predictDecay(m, 0.2, 10.0, 0.01);
  ASSERT_EQ(r.t.size(), 1001u);
  for (std::size_t k = 0; k < r.t.size(); k += 97) {
    const double t = r.t[k];
    const double exact = 0.2 * std::exp(-zeta * w * t) * (std::cos(wd * t) + zeta * w / wd * std::sin(wd * t));
    EXPECT_NEAR(r.phi[k], exact, 1e-9) << t;
  }
}

TEST(RollModel, TheDecayAnalyserRecoversB1AndB2OfAPredictedDecay) {
  // The same analyser reads measured, simulated and predicted decays: on a predicted one it must give
  // back the model's p1 = B1 / (I + A) and p2 = B2 / (I + A) (1 % as issue 6 asks of the analyser).
  const RollModel m{1.5, 0.06, 0.15, 30.0};
  const RollTrace r = predictDecay(m, 15 * M_PI / 180, 40.0, 0.005);
  DecayRecord rec;
  rec.t = r.t;
  rec.phi = r.phi;
  rec.source = "predicted";
  const DecayResult d = analyseDecay(rec);
  EXPECT_NEAR(d.p1, m.b1 / m.inertia, 0.01 * m.b1 / m.inertia);
  EXPECT_NEAR(d.p2, m.b2 / m.inertia, 0.01 * m.b2 / m.inertia);
}

TEST(RollModel, RefusesNonPhysicalInput) {
  EXPECT_THROW(predictDecay({0.0, 0.1, 0.0, 1.0}, 0.1, 1.0, 0.01), ssfsrvm::InputError);
  EXPECT_THROW(predictDecay({1.0, -0.1, 0.0, 1.0}, 0.1, 1.0, 0.01), ssfsrvm::InputError);
}
