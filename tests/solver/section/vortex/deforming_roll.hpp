#pragma once
// One flow station (makeFlowStation, as the ship driver steps it) in a prescribed roll while its section
// deforms as a passing hull's does: a rounded box whose beam and draft change linearly in time
// (a bow entering the plane: growing; a stern leaving it: shrinking), re-given every step. The roll
// damping is the energy the roll moment takes out over the window, B44 = -int M v dt / int v^2 dt,
// M the hydrodynamic roll moment of the station's loads (rest - A a without the hydrostatics of the
// displaced section: with a changing section its restoring moment does work over a cycle). Shared by bench_deforming_roll and
// test_station_vortices_speed.
#include <cmath>
#include <functional>
#include <memory>
#include <vector>

#include "solver/section/flow_station.hpp"
#include "solver/section/loads.hpp"
#include "solver/section/shapes2d.hpp"
#include "solver/section/vortex/station_vortices.hpp"

namespace ssfsrvm::section::test {

struct DeformingRollSpec {
  // Box of KVLCC2's midship at 1:68 (B 0.853 m, T 0.306 m, bilge radius 0.05 m), rolled about G
  // (KG 0.2735 m) at the ship's period.
  double beam = 0.853, draft = 0.306, bilge = 0.05, kg = 0.2735;
  double period = 2.53, amplitude = 0.1;  // s, rad
  // Beam and draft at t are (1 + growth (t - t_mid)) times the above (growth 0: a fixed section).
  double growth = 0, t_mid = 0;
  double dt = 0.0125;
  int cycles = 2;       // periods run; the last `analysed` are analysed
  int analysed = 1;
  int panels = 80;
};

struct DeformingRoll {
  double b44 = 0;                   // N m s / m, from the station's roll moment
  double b44_viscous = 0;           // of its viscous part (SectionLoads::viscous)
  double b44_speed_terms = 0;       // of flowStationSpeedTerms (the potential flow's terms the linear rest leaves out)
  double b44_speed_quadratic = 0;   // its body-frame quadratic pressure
  Vec3d mean_viscous = Vec3d::Zero(), mean_speed_quadratic = Vec3d::Zero();  // means over the window
  double b44_parts[4] = {0, 0, 0, 0};  // vortexLoad's parts: vortex force, viscous term, slip, frame diagnostic
  std::vector<double> t, moment;    // the roll moment at every step of the window
};

inline StationSpec deformingRollStation(const DeformingRollSpec& c) {
  const double lam = 9.81 * c.period * c.period / (2 * M_PI);
  StationSpec s;
  s.flow.domain.depth = std::max(lam / 2, 3 * c.beam);
  s.flow.domain.half_length = 0.5 * c.beam + 5 * lam;
  s.flow.domain.body_panels = c.panels;
  s.flow.domain.fs_dx = lam / 20;
  s.flow.domain.fs_dx_near = std::min(lam / 60, c.beam / 20);
  s.flow.domain.fs_growth = 1.15;
  s.flow.domain.closure_dx_max = lam / 8;
  s.flow.beach = {2 * lam, 2 * M_PI / c.period};
  s.dt = c.dt;
  return s;
}

// configure: called on the station's vortices (when viscous) after its first section, before the first step.
inline DeformingRoll deformingRoll(const DeformingRollSpec& c, const StationSpec& s,
                                   const std::function<void(vortex::StationVortices&)>& configure = {}) {
  const double w = 2 * M_PI / c.period;
  const cplx ref(0, c.kg - c.draft);
  auto section = [&](double t) {
    const double f = 1 + c.growth * (t - c.t_mid);
    const double T = c.draft * f;
    return rectangleSection(c.beam * f, T, c.bilge * f, 0.2, 64);
  };
  auto motion = [&](double t) {
    Kinematics k;
    k.x(2) = c.amplitude * std::sin(w * t);
    k.v(2) = c.amplitude * w * std::cos(w * t);
    k.a(2) = -c.amplitude * w * w * std::sin(w * t);
    return k;
  };
  auto st = makeFlowStation(s);
  const int steps = static_cast<int>(std::lround(c.cycles * c.period / c.dt));
  const int from = static_cast<int>(std::lround((c.cycles - c.analysed) * c.period / c.dt));
  DeformingRoll out;
  double v2 = 0, p = 0, pv = 0, pst = 0, psq = 0, pp[4] = {0, 0, 0, 0};
  Vec3d quad;
  int count = 0;
  for (int n = 0; n <= steps; ++n) {
    const double t = n * c.dt;
    st->setSection({section(t)}, ref);
    if (n == 0 && configure)
      if (auto* v = flowStationVortices(*st)) configure(*v);
    const Kinematics k = motion(t);
    const SectionLoads l = st->loads(t, k);
    const Contour body = section(t);
    const Vec3d hydrostatic =
        hydrostaticLoads(moved(body, Vec2(ref.real(), ref.imag()), k.x(2), k.x(0), k.x(1)), ref + cplx(k.x(0), k.x(1)), s.flow.rho, s.flow.g);
    const double m = (l.rest - hydrostatic - l.added_mass * k.a)(2);
    if (n >= from && n < steps) {
      const double v = k.v(2);
      v2 += v * v, p += -m * v, pv += -l.viscous(2) * v, pst += -flowStationSpeedTerms(*st, k, &quad)(2) * v;
      psq += -quad(2) * v;
      out.mean_viscous += l.viscous, out.mean_speed_quadratic += quad, ++count;
      if (const auto* sv = flowStationVortices(*st); sv && sv->hasVortexLoad()) {
        pp[0] += -sv->vortexLoadForce()(2) * v, pp[1] += -sv->vortexLoadViscous()(2) * v;
        pp[2] += -sv->vortexLoadSlip()(2) * v, pp[3] += -sv->vortexLoadFrame()(2) * v;
      }
      out.t.push_back(t), out.moment.push_back(m);
    }
    if (n == steps) break;
    st->advance(t, c.dt, StepMotion{k, motion(t + c.dt), c.dt});
  }
  out.mean_viscous /= std::max(count, 1), out.mean_speed_quadratic /= std::max(count, 1);
  out.b44 = p / v2, out.b44_viscous = pv / v2, out.b44_speed_terms = pst / v2, out.b44_speed_quadratic = psq / v2;
  for (int i = 0; i < 4; ++i) out.b44_parts[i] = pp[i] / v2;
  return out;
}

}  // namespace ssfsrvm::section::test
