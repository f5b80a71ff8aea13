// The viscous station's wall layer of sheets on a deforming section (forward speed: the hull's cut
// in a plane changes every step): solver/section/README.md, "Vortex-force load", the deforming wall.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <fmt/format.h>

#include "deforming_roll.hpp"

using namespace ssfsrvm::section;

// The wall's deformation velocity in the sheets' vortex force (StationVortices::setDeformingWall). A
// layer of circulation U ds per panel (no-slip after creation) at a wall moving along its normal at V_def
// carries -rho int U V_def dX_k/ds ds (the normal part of u relative to the body frame), and by parts
// (X_k = 0 at the waterlines) it is the potential flow's rho int X_k V_def dU/ds ds for a uniform V_def:
// the term of d(u . n)/dt at a fixed point of a moving wall that a potential flow's body condition has
// (flowStationSpeedTerms; for a circle in unbounded fluid it is the -dm_a/dt V of -d(m_a V)/dt). A
// half-immersed circle growing at dR/dt = 0.05 m/s (R 0.5 -> 0.6 m over 2 s, 80 panels) in sway
// (0.05 m/s amplitude, period 2 s), sheets: two stations of one seed, the term on and off (it changes no
// motion), their vortex force's difference against the potential term on the same state, steps 20-160.
// Without the term the difference is zero. Measured (seed 1): the sway damping of the sheets' term
// 29.79 N s/m^2 against the potential term's 27.88 (+6.9 %); per step they differ by 34 % of the rms
// (the sheets' term lags the potential one by about 0.1 s, not explained: both are on the state after the
// same creation). Asserted: the same sign and the damping within 25 %.
TEST(StationVorticesSpeed, DeformationVelocityTermOfTheSheetsIsThePotentialFlowsMovingWallTerm) {
  Eigen::setNbThreads(1);
  StationSpec s;
  s.flow.domain.depth = 10;
  s.flow.domain.half_length = 20;
  s.flow.domain.body_panels = 80;
  s.flow.domain.fs_dx = 0.2;
  s.flow.domain.fs_dx_near = 0.03;
  s.flow.domain.fs_growth = 1.1;
  s.flow.domain.closure_dx_max = 1.0;
  s.flow.beach = {6, 3.0};
  s.viscous = true, s.wall_layer = "sheets", s.dt = 0.0125;
  const double w = M_PI, amp = 0.05 / w;
  auto motion = [&](double t) {
    Kinematics k;
    k.x(0) = amp * std::sin(w * t), k.v(0) = amp * w * std::cos(w * t), k.a(0) = -amp * w * w * std::sin(w * t);
    return k;
  };
  std::unique_ptr<StationModel> st[2] = {makeFlowStation(s), makeFlowStation(s)};
  double d2 = 0, c2 = 0, v2 = 0, work_sheets = 0, work_potential = 0;
  for (int n = 0; n < 160; ++n) {
    const double t = n * s.dt;
    for (int on = 0; on < 2; ++on) {
      st[on]->setSection({circleSection(0.5 + 0.05 * t, 0.0, 1024)}, 0);
      if (n == 0) {
        // A layer that never releases (1 m thick; a circle has no corners): all the wall vorticity is
        // in the sheets, and the outer slip is the potential flow's.
        auto* v = flowStationVortices(*st[on]);
        v->setWallLayer(vortex::WallLayer::Sheets, 1.0, M_PI / 3, vortex::StationVortices::kDefaultSheetSplit);
        v->setDeformingWall(true, on == 1);
      }
      (void)st[on]->loads(t, motion(t));
      st[on]->advance(t, s.dt, StepMotion{motion(t), motion(t + s.dt), s.dt});
    }
    if (n < 20) continue;
    const double term = flowStationVortices(*st[1])->vortexLoadForce()(0) - flowStationVortices(*st[0])->vortexLoadForce()(0);
    Vec3d quadratic;
    const double potential = (flowStationSpeedTerms(*st[1], motion(t + s.dt), &quadratic) - quadratic)(0);
    if (n % 20 == 0) fmt::print("t {:.3f} s: sheets' V_def term {:+.5f} N/m, potential moving-wall term {:+.5f} N/m\n", t + s.dt, term, potential);
    d2 += (term - potential) * (term - potential), c2 += potential * potential;
    const double v = motion(t + s.dt).v(0);
    v2 += v * v, work_sheets += -term * v, work_potential += -potential * v;
  }
  const double rel = std::sqrt(d2 / c2);
  const double b_sheets = work_sheets / v2, b_potential = work_potential / v2;
  fmt::print("rms difference {:.4f} of the potential term's rms {:.5f} N/m; sway damping of the sheets' term {:.4f}, "
             "of the potential term {:.4f} N s/m^2\n", rel, std::sqrt(c2 / 140), b_sheets, b_potential);
  EXPECT_GT(c2, 0);
  EXPECT_GT(b_sheets * b_potential, 0);  // the same sign: zero without the term
  EXPECT_NEAR(b_sheets, b_potential, 0.25 * std::abs(b_potential));
}
