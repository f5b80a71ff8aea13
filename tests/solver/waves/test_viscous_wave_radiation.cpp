// The viscous station's radiated waves: the NTNU section (ntnu_waves.hpp) in calm water, rolled about G at
// 0.02 rad and the period of the 3061 record (T 1.158 s), 40 panels, 30 steps per period (the viscous 3061
// test's resolution), the loop of flow_station's viscous advance on SectionFlow + StationVortices.
//
// At this amplitude the flow stays attached: the eddy and friction damping are below 1 % of the radiation
// damping, and a Stokes layer (sqrt(2 nu / omega) = 0.6 mm) does not change the radiated waves. The target
// is therefore the potential flow's waves and radiation damping (ratios 1). NOT MET: the blob layer one core
// (18.9 mm here) off the wall has an outer effect that the physical layer does not have, and it cancels
// about half the roll wave (solver/section/README.md, "The blob layer's outer effect"). The figures below
// are regression guards; the ratio falls further when the row is created farther from the wall (the test
// checks that too: it is the diagnosis, and a fix must change it).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <fmt/format.h>
#include <memory>

#include "ntnu_waves.hpp"
#include "solver/analysis/harmonic.hpp"
#include "solver/section/body_motion.hpp"
#include "solver/section/vortex/station_vortices.hpp"

using namespace ssfsrvm;
using namespace ssfsrvm::section;

namespace {

struct Radiation {
  double surface_damping = 0;  // roll damping of the surface-pressure term (SectionFlow::surfaceRest), N m s
  double wave = 0;             // first-harmonic wave amplitude at 1.5 wavelengths to port, m
};

// offset <= 0: the potential flow (no blobs); else the created row's distance from the wall in cores.
Radiation forcedRoll(double offset) {
  const double T = 1.158, w = 2 * M_PI / T, amp = 0.02;
  const int per = 30, periods = 5;
  const double dt = T / per, lam = 9.81 * T * T / (2 * M_PI) * std::tanh(2 * M_PI / (9.81 * T * T / (2 * M_PI)));
  const Contour body = waves::test::ntnuSection();
  const cplx ref = waves::test::ntnuSpec(T, 0.024).centre_of_gravity;
  FlowSpec f;
  f.domain.depth = 1.0;
  f.domain.half_length = 4 * lam;
  f.domain.body_panels = 40;
  f.domain.fs_dx = lam / 20;
  f.domain.fs_dx_near = 0.01;
  f.domain.fs_growth = 1.15;
  f.domain.closure_dx_max = lam / 8;
  f.beach = {1.5 * lam, w};
  f.ref = ref;
  f.smooth_every = 10;
  std::shared_ptr<vortex::StationVortices> vort;
  if (offset > 0) {
    // As flow_station sets a viscous station up: core = the mean wetted panel length.
    const SectionFlow probe(&body, f);
    const Domain& d = probe.domain();
    double len = 0;
    for (std::size_t k = 0; k + 1 < d.body.size(); ++k) len += std::abs(d.z[d.body[k + 1]] - d.z[d.body[k]]);
    vort = std::make_shared<vortex::StationVortices>(1e-6, len / static_cast<double>(d.body.size() - 1), 1000.0, 1);
    vort->setCentre(vortex::wettedCentroid(body));
    vort->setFieldTolerance(1e-6);
    vort->setCreationOffset(offset);
  }
  const SectionFlow flow(&body, f, vort);
  const std::size_t probe = flow.surfaceIndexNear(1.5 * lam);
  const auto motion = harmonicMotion(2, amp, w, T);
  Eigen::VectorXd eta = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(flow.surfaceSize())), phi = eta;
  std::vector<double> t, e;
  double p = 0, v2 = 0;
  for (int n = 0; n < periods * per; ++n) {
    const double t0 = n * dt;
    stepSurfaceRk4(flow, t0, dt, eta, phi, [&](double s) { return Vec3d(motion(t0 + s * dt).v); });
    if (vort) vort->step(flow, phi, motion(t0 + dt).v, &body, dt);
    if ((n + 1) % f.smooth_every == 0) flow.smooth(eta, phi);
    t.push_back(t0 + dt), e.push_back(eta(static_cast<Eigen::Index>(probe)));
    if (n >= (periods - 2) * per) {
      const double v = motion(t0 + dt).v(2);
      p += -flow.surfaceRest(t0 + dt, eta, phi)(2) * v, v2 += v * v;
    }
  }
  Radiation r;
  r.surface_damping = p / v2;
  r.wave = analysis::firstHarmonic(t, e, w, (periods - 2) * T, periods * T, "probe").amplitude();
  return r;
}

}  // namespace

TEST(ViscousWaveRadiation, BlobLayerCancelsPartOfTheRollWaveOfTheNtnuSection) {
  Eigen::setNbThreads(1);
  const Radiation pot = forcedRoll(0), vis = forcedRoll(1), far = forcedRoll(2);
  const double damping = vis.surface_damping / pot.surface_damping, wave = vis.wave / pot.wave;
  fmt::print("potential: surface-term B44 {:.4f} N m s, wave {:.4g} m; blobs (row 1 core off): {:.4f} ({:.3f} of it), wave {:.4g} ({:.3f}); "
             "row 2 cores off: {:.4f} ({:.3f}), wave {:.4g} ({:.3f})\n",
             pot.surface_damping, pot.wave, vis.surface_damping, damping, vis.wave, wave, far.surface_damping,
             far.surface_damping / pot.surface_damping, far.wave, far.wave / pot.wave);
  EXPECT_GT(pot.surface_damping, 0.0);
  // Target 1 (NOT MET); guards at the measured ratios with 0.05 of slack.
  EXPECT_GT(damping, 0.460 - 0.05);  // measured 0.460 (1.042 -> 0.479 N m s)
  EXPECT_GT(wave, 0.497 - 0.05);  // measured 0.497 (0.511 -> 0.254 mm)
  // The outer effect grows with the row's distance from the wall (its first moment): measured 2 cores off
  // -0.027 N m s (-0.026 of the potential), wave 0.244 of it.
  EXPECT_LT(far.surface_damping, vis.surface_damping);
}
