#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "solver/analysis/pmm.hpp"
#include "solver/common/error.hpp"

using namespace ssfsrvm::analysis;

namespace {

// The seed 001 test C conditions (its Table 5): DTC 1:89.11, Lpp 3.984 m, T 0.163 m, u 0.599 m/s,
// y_max 0.2 m, period 20 s.
PmmTest testC(PmmMotion m) {
  PmmTest p;
  p.motion = m;
  p.u = 0.599, p.y_max = 0.2, p.period = 20, p.lpp = 3.984, p.draft = 0.163, p.rho = 1000, p.t_start = 10;
  return p;
}

// 0.5 rho L T: the tables' force scale over u^2 (pmm.hpp); a moment's has one more L.
double forceScale(const PmmTest& p) { return 0.5 * p.rho * p.lpp * p.draft; }

}  // namespace

TEST(Pmm, PureSwayRecoversTheDerivativesOfALinearModel) {
  const PmmTest p = testC(PmmMotion::PureSway);
  // Loads built from known dimensional derivatives, with the seed's EFD values (Table 4, u 0.599) as targets.
  const double q = forceScale(p), L = p.lpp, u = p.u, w = 2 * M_PI / p.period;
  const double Yv = -0.2186 * q * u, Yvd = -0.1461 * q * L;
  const double Nv = -0.1214 * q * u * L, Nvd = 0.0075 * q * L * L;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 0.05);  // N, a noisy carriage
  PmmRecord r;
  for (double t = 0; t <= 70; t += 0.05) {
    const double v = -p.y_max * w * std::sin(w * t), vd = -p.y_max * w * w * std::cos(w * t);
    r.t.push_back(t);
    r.sway_force.push_back(0.2 + Yv * v + Yvd * vd + noise(rng));
    r.yaw_moment.push_back(-0.05 + Nv * v + Nvd * vd + noise(rng));
    r.heave.push_back(-0.004833 * L + 1e-4 * std::cos(2 * w * t));  // sinkage oscillates at twice the frequency
    r.pitch.push_back(-0.001464);
  }
  const PmmResult res = analysePmm(p, r);
  EXPECT_EQ(res.y_fit.periods, 3);
  // The noise (0.05 N over 1200 samples) bounds the error of the first harmonics to ~0.003 N;
  // against amplitudes of ~2.7 N (Y_v v_max), that is about a per mille. Tolerances: 2 %.
  EXPECT_NEAR(res.y_rate, -0.2186, 0.02 * 0.2186);
  EXPECT_NEAR(res.y_acc, -0.1461, 0.02 * 0.1461);
  EXPECT_NEAR(res.n_rate, -0.1214, 0.02 * 0.1214);
  // N_vdot is small (0.0075): judged against the size of the N_v term instead.
  EXPECT_NEAR(res.n_acc, 0.0075, 0.02 * 0.1214);
  ASSERT_TRUE(res.sinkage && res.trim);
  EXPECT_NEAR(*res.sinkage, -0.004833, 1e-6);
  EXPECT_NEAR(*res.trim, -0.001464, 1e-9);
  EXPECT_NEAR(res.y_mean, 0.2 / (q * u * u), 1e-3);
  const auto j = pmmJson(p, res);
  EXPECT_TRUE(j.contains("Yv") && j.contains("Nvdot") && j.contains("sinkage"));
  // Seed 001 section 4.1's printed form (over L^2, L^3): the same figures times T / L.
  EXPECT_DOUBLE_EQ(j["section_4_1_form"]["Yv"].get<double>(), res.y_rate * p.draft / p.lpp);
  EXPECT_DOUBLE_EQ(j["section_4_1_form"]["Nvdot"].get<double>(), res.n_acc * p.draft / p.lpp);
}

TEST(Pmm, PureYawRecoversTheYawDerivatives) {
  const PmmTest p = testC(PmmMotion::PureYaw);
  const double q = forceScale(p), L = p.lpp, u = p.u, w = 2 * M_PI / p.period;
  const double psi_max = std::atan(p.y_max * w / u);
  const double Yr = 0.05 * q * u * L, Yrd = -0.01 * q * L * L;
  const double Nr = -0.03 * q * u * L * L, Nrd = -0.002 * q * L * L * L;
  PmmRecord r;
  for (double t = 0; t <= 50; t += 0.02) {
    const double rr = -psi_max * w * std::cos(w * t), rd = psi_max * w * w * std::sin(w * t);
    r.t.push_back(t);
    r.sway_force.push_back(Yr * rr + Yrd * rd);
    r.yaw_moment.push_back(Nr * rr + Nrd * rd);
  }
  const PmmResult res = analysePmm(p, r);
  EXPECT_NEAR(res.y_rate, 0.05, 1e-6);
  EXPECT_NEAR(res.y_acc, -0.01, 1e-6);
  EXPECT_NEAR(res.n_rate, -0.03, 1e-6);
  EXPECT_NEAR(res.n_acc, -0.002, 1e-6);
  EXPECT_FALSE(res.sinkage.has_value());
}

TEST(Pmm, BadInputSaysWhat) {
  PmmTest p = testC(PmmMotion::PureSway);
  PmmRecord r;
  r.t = {0, 1, 2};
  r.sway_force = {0, 1};
  r.yaw_moment = {0, 1, 2};
  EXPECT_THROW(analysePmm(p, r), ssfsrvm::InputError);
  p.u = 0;
  EXPECT_THROW(analysePmm(p, r), ssfsrvm::InputError);
  p = testC(PmmMotion::PureSway);
  p.draft = 0;  // the tables' forms need the draft
  r.sway_force = {0, 1, 2};
  EXPECT_THROW(analysePmm(p, r), ssfsrvm::InputError);
}
