#pragma once
// The semicircle check of the sheets' vortex-force load in the station's earth-fixed domain (issue 7;
// test_station_vortices_earth, bench_wave_drift semicircle): a semicircle (R 0.2 m, centre on the calm
// surface) in calm water, sway held, heaving z = a sin(w t) and rolling about its centre
// theta = b sin(w t), with sheets at the station defaults (4 walk lengths, 60-degree corners, split 8).
// The roll of a circle about its centre moves no potential flow and the heave flow is symmetric about the
// centreline, so the attached flow's mean sway force is zero (to the layer's O(delta / R)); the body-frame
// load carries the cross term of the roll's wall velocity with the heave's slip, of the size
// rho (Omega_a R) (V_a R) / 2.
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <numbers>

#include "solver/section/shapes2d.hpp"
#include "solver/section/station_model.hpp"
#include "solver/section/vortex/station_vortices.hpp"
#include "solver/waves/ntnu_waves.hpp"
#include "support/station_vortices_setup.hpp"

namespace ssfsrvm::section::test {

struct SemicircleSpec {
  double period = 1.21, heave = 0.01, roll = 0.1, radius = 0.2;  // s, m, rad, m
  int periods = 4, panels = 40, steps_per_period = 30;
  std::uint64_t seed = 1;
  bool earth_wall = false;  // StationVortices::setEarthFrameWall
  bool merging = false;     // the flow station's population control, setMerging(6, 1, 5)
};

// What a sample sees after a step of the second half of the run (t: the time after the step).
struct SemicircleSample {
  const SectionFlow& flow;
  const vortex::StationVortices& vortices;
  const Eigen::VectorXd& eta;
  const Eigen::VectorXd& phi;
  Vec3d body_velocity;
  double t = 0, rho = 0, corner = 0;  // s, kg/m^3, rad (the sheets' corner angle)
  Vec3d stationLoad() const { return flow.surfaceRest(t, eta, phi) + vortices.vortexLoad(); }
};

// The scale of the body-frame cross term, N/m.
inline double semicircleScale(const SemicircleSpec& c, double rho) {
  const double w = 2 * std::numbers::pi / c.period;
  return rho * c.roll * w * c.radius * c.heave * w * c.radius / 2;
}

// Runs the spec and calls `sample` after every step of the run's second half that has a vortex load;
// returns the water density of the tank.
inline double runSemicircle(const SemicircleSpec& c, const std::function<void(const SemicircleSample&)>& sample) {
  const Contour body = circleSection(c.radius, 0.0);
  waves::SectionWaveSpec s = waves::test::ntnuSpec(c.period, 0.024);
  s.centre_of_gravity = cplx(0, 0);
  s.body_panels = c.panels, s.steps_per_period = c.steps_per_period;
  waves::SectionWaveResult r;
  waves::WaveTank tank = waves::waveTank(body, s, r);
  tank.flow.patch->amplitude = 0;
  const double dt = tank.dt, w = 2 * std::numbers::pi / c.period;
  const double corner = vortex::StationVortices::kDefaultSheetCornerDeg * std::numbers::pi / 180;
  const auto vort = stationVortices(body, tank.flow, s.nu, s.rho, dt, c.seed);
  if (c.merging) vort->setMerging(6, 1, 5);
  vort->setWallLayer(vortex::WallLayer::Sheets, vortex::StationVortices::kDefaultSheetThicknessWalks * std::sqrt(2 * s.nu * dt), corner,
                     vortex::StationVortices::kDefaultSheetSplit);
  vort->setEarthFrameWall(c.earth_wall);
  const SectionFlow flow(&body, tank.flow, vort);
  Eigen::VectorXd eta = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(flow.surfaceSize())), phi = eta;
  auto motion = [&](double t) {
    Kinematics k;
    k.x = Vec3d(0, c.heave * std::sin(w * t), c.roll * std::sin(w * t));
    k.v = Vec3d(0, c.heave * w * std::cos(w * t), c.roll * w * std::cos(w * t));
    return k;
  };
  const int steps = c.periods * c.steps_per_period;
  for (int n = 0; n < steps; ++n) {
    const double t = n * dt;
    StepMotion m;
    m.start = motion(t), m.end = motion(t + dt), m.dt = dt;
    stepSurfaceRk4(flow, t, dt, eta, phi, [&](double f) { return Vec3d(m.at(f).v); });
    vort->step(flow, phi, m.end.v, &body, dt);
    if (tank.flow.smooth_every > 0 && (n + 1) % tank.flow.smooth_every == 0) flow.smooth(eta, phi);
    if (n >= steps / 2 && vort->hasVortexLoad()) sample({flow, *vort, eta, phi, Vec3d(m.end.v), t + dt, s.rho, corner});
  }
  return s.rho;
}

}  // namespace ssfsrvm::section::test
