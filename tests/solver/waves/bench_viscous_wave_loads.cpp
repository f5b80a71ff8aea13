// The viscous station's loads in regular beam waves, part by part (not a test; `--target
// bench_viscous_wave_loads`). The NTNU section (ntnu_waves.hpp) in the tank of section_waves, stepped
// as runSectionInWaves steps the viscous flow station (velocity Verlet on the station's loads), on
// SectionFlow + StationVortices directly so that the vortex-force load's parts, the wall relation and
// the blobs' circulation are at hand. Prints, over the analysis window (from the ramp's end for 6
// periods after the front's arrival), the mean of each part of the sway force and the work per period
// of each part of the roll moment and of the sway force on the body's motion (negative: it damps).
// Args: period_s panels steps_per_period seed viscous(0|1) hold(none|all|sway|heave|roll, a list) [csv|-]
//       [creation_offset_cores surface_band_cores replay.csv]
// replay.csv (this program's csv of an earlier run): the body follows that run's motion (forced motion), scaled
// by the environment's SCALE; CALM=1: no patch (calm water). The csv has t, x, v, each part (surface, vortex
// force, viscous, slip, wall relation, -rho phi_t) and the blobs' budget per step.
#include <Eigen/Core>
#include <cstdio>
#include <cstdlib>
#include <fmt/format.h>
#include <memory>
#include <string>

#include "ntnu_waves.hpp"
#include "solver/analysis/harmonic.hpp"
#include "solver/section/station_model.hpp"
#include "solver/section/vortex/station_vortices.hpp"
#include "support/station_vortices_setup.hpp"

using namespace ssfsrvm;
using namespace ssfsrvm::section;

int main(int argc, char** argv) {
  Eigen::setNbThreads(1);
  const double period = argc > 1 ? std::atof(argv[1]) : 1.158;
  const int panels = argc > 2 ? std::atoi(argv[2]) : 40;
  const int per = argc > 3 ? std::atoi(argv[3]) : 30;
  const unsigned long seed = argc > 4 ? std::strtoul(argv[4], nullptr, 10) : 1;
  const bool viscous = argc > 5 ? std::atoi(argv[5]) != 0 : true;
  const std::string hold = argc > 6 ? argv[6] : "none";
  const char* csv = argc > 7 && std::string(argv[7]) != "-" ? argv[7] : nullptr;
  const double offset = argc > 8 ? std::atof(argv[8]) : 1.0;  // the created row's distance from the wall, cores
  const double band = argc > 9 ? std::atof(argv[9]) : 3.0;  // the shear-free surface band, cores
  // Replay: the body follows the motion of an earlier run's csv (this program's) instead of the free motion.
  std::vector<Kinematics> replay;
  if (argc > 10) {
    FILE* in = std::fopen(argv[10], "r");
    if (!in) return 1;
    char line[4096];
    if (!std::fgets(line, sizeof line, in)) return 1;
    Kinematics k0;
    while (std::fgets(line, sizeof line, in)) {
      double v[7];
      if (std::sscanf(line, "%lf,%lf,%lf,%lf,%lf,%lf,%lf", &v[0], &v[1], &v[2], &v[3], &v[4], &v[5], &v[6]) != 7) break;
      const double scale = std::getenv("SCALE") ? std::atof(std::getenv("SCALE")) : 1.0;
      k0.x = scale * Vec3d(v[1], v[2], v[3]), k0.v = scale * Vec3d(v[4], v[5], v[6]);
      replay.push_back(k0);
    }
    std::fclose(in);
  }

  const Contour body = waves::test::ntnuSection();
  waves::SectionWaveSpec s = waves::test::ntnuSpec(period, 0.024);
  s.body_panels = panels;
  s.steps_per_period = per;
  if (hold.find("all") != std::string::npos || hold.find("sway") != std::string::npos) s.body.free[0] = false;
  if (hold.find("all") != std::string::npos || hold.find("heave") != std::string::npos) s.body.free[1] = false;
  if (hold.find("all") != std::string::npos || hold.find("roll") != std::string::npos) s.body.free[2] = false;
  waves::SectionWaveResult r;
  const double trial = s.rho * s.g * 0.5 * s.height;
  const double a_trial = waves::emptyTankAmplitude(body, s, trial, r);
  waves::WaveTank tank = waves::waveTank(body, s, r);
  tank.flow.patch->amplitude = trial * 0.5 * s.height / a_trial;
  if (std::getenv("CALM")) tank.flow.patch->amplitude = 0;
  const double dt = tank.dt;

  // The flow station's viscous set-up (flow_station.cpp): core = mean wetted panel length (>= sqrt(2 nu dt)),
  // the counter-vortex at the wetted centroid, the default population control, field sums at 1e-6.
  const auto vort = section::test::stationVortices(body, tank.flow, s.nu, s.rho, dt, seed);
  vort->setMerging(6, 1, 5);
  vort->setSurfaceBand(band);
  vort->setCreationOffset(offset);
  const SectionFlow flow(&body, tank.flow, viscous ? vort : nullptr);
  Eigen::VectorXd eta = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(flow.surfaceSize())), phi = eta;

  Mat3d M = Mat3d::Zero();
  M.diagonal() << s.body.mass, s.body.mass, s.body.inertia;
  const Vec3d weight(0, -s.body.mass * s.g, 0);
  struct Parts {
    Vec3d surface = Vec3d::Zero(), force = Vec3d::Zero(), visc = Vec3d::Zero(), slip = Vec3d::Zero();
    Vec3d wall = Vec3d::Zero(), phi_t = Vec3d::Zero(), frame = Vec3d::Zero();
  };
  auto loads = [&](double t, const Kinematics& k, Parts& p) {
    p = Parts{};
    const Vec3d hs = flow.hydrostatic(k.x);
    p.phi_t = flow.evaluate(t, eta, phi, k.v).rest;  // the potential formula (with the blobs' phi_t)
    if (viscous && vort->hasVortexLoad()) {
      p.surface = flow.surfaceRest(t, eta, phi);
      p.force = vort->vortexLoadForce(), p.visc = vort->vortexLoadViscous(), p.slip = vort->vortexLoadSlip();
      p.frame = vort->vortexLoadFrame();
      p.wall = vort->hasWallLoad() ? vort->wallLoad() : Vec3d::Zero();
      return Vec3d(hs + p.surface + vort->vortexLoad());
    }
    p.surface = p.phi_t;
    return Vec3d(hs + p.phi_t);
  };
  auto acc = [&](const Vec3d& rest, const Kinematics& k) {
    const Vec3d rhs = rest + weight - s.body.rig_stiffness * k.x - s.body.rig_damping * k.v;
    return freeAccelerations(M + flow.addedMass(), rhs, s.body);
  };
  FILE* out = csv ? std::fopen(csv, "w") : nullptr;
  if (out)
    std::fprintf(out, "t,x0,x1,x2,v0,v1,v2,surf0,surf1,surf2,force0,force1,force2,visc0,visc1,visc2,slip0,slip1,slip2,"
                      "wall0,wall1,wall2,phit0,phit1,phit2,circ,created,removed,blobs\n");
  Kinematics k;
  Parts p;
  Vec3d a = acc(loads(0, k, p), k);
  const int steps = static_cast<int>(std::lround(tank.t_end / dt));
  // Window sums: mean sway parts, work of the parts on the motion.
  Vec3d mean[7], work[7];
  for (int i = 0; i < 7; ++i) mean[i] = work[i] = Vec3d::Zero();
  int nw = 0;
  std::vector<double> tt, xr[3];
  for (int n = 0; n < steps; ++n) {
    const double t = n * dt;
    StepMotion m;
    m.start = k;
    m.end.x = k.x + dt * k.v + 0.5 * dt * dt * a;
    m.end.v = k.v + dt * a;
    m.dt = dt;
    if (static_cast<std::size_t>(n) < replay.size()) m.end.x = replay[static_cast<std::size_t>(n)].x, m.end.v = replay[static_cast<std::size_t>(n)].v;
    stepSurfaceRk4(flow, t, dt, eta, phi, [&](double f) { return Vec3d(m.at(f).v); });
    if (viscous) vort->step(flow, phi, m.end.v, &body, dt);
    if (tank.flow.smooth_every > 0 && (n + 1) % tank.flow.smooth_every == 0) flow.smooth(eta, phi);
    const Vec3d a1 = acc(loads(t + dt, m.end, p), m.end);
    k.x = m.end.x;
    k.v += 0.5 * dt * (a + a1);
    k.a = a = a1;
    if (static_cast<std::size_t>(n) < replay.size()) k.v = m.end.v, k.a = a = (m.end.v - m.start.v) / dt;
    tt.push_back(t + dt);
    for (int j = 0; j < 3; ++j) xr[j].push_back(k.x(j));
    if (t + dt >= r.window[0] && t + dt <= r.window[1]) {
      const Vec3d* part[7] = {&p.surface, &p.force, &p.visc, &p.slip, &p.wall, &p.phi_t, &p.frame};
      for (int i = 0; i < 7; ++i) {
        mean[i] += *part[i];
        // Work on the body's velocity (the wall load is over the step: the mid-step velocity).
        const Vec3d v = i == 4 ? Vec3d(0.5 * (m.start.v + m.end.v)) : Vec3d(m.end.v);
        work[i] += dt * part[i]->cwiseProduct(v);
      }
      ++nw;
    }
    if (out) {
      const auto& b = vort->budget();
      std::fprintf(out, "%.6f", t + dt);
      for (const Vec3d* v : {&k.x, &k.v, &p.surface, &p.force, &p.visc, &p.slip, &p.wall, &p.phi_t})
        for (int j = 0; j < 3; ++j) std::fprintf(out, ",%.8g", (*v)(j));
      std::fprintf(out, ",%.8g,%.8g,%.8g,%zu\n", b.total, b.created, b.removed, vort->positions().size());
    }
  }
  if (out) std::fclose(out);
  const double periods = (r.window[1] - r.window[0]) / period;
  const char* names[7] = {"surface", "vortex force", "viscous", "slip", "wall relation", "-rho phi_t with blobs", "frame part of v. force"};
  fmt::print("T {} s, {} panels, {} steps/T, seed {}, {}, hold {}: window {:.2f}-{:.2f} s ({:.1f} periods), core {:.4g} m\n", period,
             panels, per, seed, viscous ? "viscous" : "inviscid", hold, r.window[0], r.window[1], periods, vort->core());
  const double w = 2 * M_PI / period;
  for (int j = 0; j < 3; ++j) {
    const auto h = analysis::firstHarmonic(tt, xr[j], w, r.window[0], r.window[1], "x");
    fmt::print("  {:5} amplitude {:.5g}, mean {:.4g}\n", j == 0 ? "sway" : j == 1 ? "heave" : "roll", h.amplitude(), h.mean);
  }
  for (int i = 0; i < 7; ++i)
    fmt::print("  {:22}: mean sway {:+.4g} N/m, heave {:+.4g}, roll {:+.4g} N m/m; work per period: sway {:+.4g}, heave {:+.4g}, roll {:+.4g} J/m\n",
               names[i], mean[i](0) / nw, mean[i](1) / nw, mean[i](2) / nw, work[i](0) / periods, work[i](1) / periods,
               work[i](2) / periods);
  if (viscous) {
    const auto& b = vort->budget();
    fmt::print("  blobs {}, circulation {:.4g} m^2/s (created {:.4g}, removed {:.4g}, |created| {:.4g})\n", vort->positions().size(),
               b.total, b.created, b.removed, b.created_abs);
  }
}
