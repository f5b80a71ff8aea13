// The mean sway force of the viscous station with the sheet wall layer in regular beam waves, part by part
// (not a test; `--target bench_wave_drift`; issue 7, solver/section/README.md). The NTNU section
// (tests/solver/waves/ntnu_waves.hpp) at the station defaults (80 panels, 60 steps per period, sheets of
// 4 walk lengths) in the tank of section_waves over a measured record's window, stepped as runSectionInWaves
// steps the viscous station (velocity Verlet on the loads). Prints the window mean of every part of the
// load: surfaceRest, the vortex force (blobs + sheets, body frame), its blobs' frame part, the viscous and
// slip terms, and the earth-frame correction (the load with the elements' earth velocities instead of their
// velocities relative to the body, plus the wall's rho int |V_b|^2 / 2 n_k ds): blobs -frame, sheets
// -rho sum Gamma (e_z x V_b) . grad X_k, wall. With FIX=1 the correction is in the load that moves the body
// (the full earth-frame form, the prototype of c69f326; the sheets' correction is taken after their move, a step's
// lag). EARTH=1 puts the sheets' earth-frame wall term (StationVortices::setEarthFrameWall, opt-in) in the station's
// load; it is printed as a part either way, with two variants of its slip (the elements' own slip too; the potential
// less the elements' images).
// Or: semicircle [period_s heave_m roll_rad periods panels steps_per_period seed] (see semicircle()).
// Args: period_s record.csv seed hold(none|sway|heave|roll, a list) [csv|-] [panels] [steps_per_period]
// Environment: EARTH=1 (the station's earth-frame wall term on), FIX=1 (the full earth-frame correction in the motion), FIXSLIP=1 (with FIX: also the wall's rho int s V_b . t n_k ds,
// s the slip left after the sheets' move, not after their creation as the load's: a rough figure), HEIGHT (m, default 0.024).
#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fmt/format.h>
#include <memory>
#include <numbers>
#include <string>

#include "solver/analysis/harmonic.hpp"
#include "solver/analysis/csv.hpp"
#include "solver/section/shapes2d.hpp"
#include "solver/section/vortex/semicircle_run.hpp"
#include "solver/section/station_model.hpp"
#include "solver/section/vortex/station_vortices.hpp"
#include "solver/section/vortex/wall_sheets.hpp"
#include "solver/waves/flume_record.hpp"
#include "solver/waves/ntnu_waves.hpp"

using namespace ssfsrvm;
using namespace ssfsrvm::section;

namespace {
const cplx I(0, 1);

// The earth-frame correction of the vortex-force load (see the header): [blobs, sheets, wall |V_b|^2, wall
// slip x V_b], [4] the sheets' own (body-frame) vortex force, on the state after step() (the sheets moved), and
// [5] the outer flow's quadratic pressure on the mean wall rho int |u_out|^2 / 2 n_k ds (u_out = V_b + U t, U the
// outer slip without the sheets): the attached layer's earth-frame load, the inviscid body_quadratic's term.
std::array<Vec3d, 7> earthCorrection(const SectionFlow& flow, const vortex::StationVortices& v, const Eigen::VectorXd& phi, const Vec3d& vel,
                                     double rho, double band_depth, double corner_angle) {
  std::array<Vec3d, 7> c;
  for (auto& x : c) x = Vec3d::Zero();
  c[0] = -v.vortexLoadFrame();
  const Domain& d = flow.domain();
  const cplx ref = flow.spec().ref;
  auto rigid = [&](cplx p) { return cplx(vel(0), vel(1)) + I * vel(2) * (p - ref); };  // u + i v
  const auto& sh = v.sheets();
  const vortex::WallChain chain = vortex::WallChain::of(d, band_depth, corner_angle);
  auto U = v.slip(flow, flow.solveBoundary(phi, vel), vel);
  std::vector<double> su, sv;
  if (sh.size() > 0) {
    sh.velocities(chain, U, su, sv);
    for (std::size_t j = 0; j < sh.size(); ++j) {
      const std::size_t k = chain.panelAt(sh.arcs()[j]);
      const cplx t = chain.tangent[k], N = chain.normal(k);
      const cplx p = chain.point(sh.arcs()[j], sh.heights()[j]);
      const cplx r = p - ref;
      const double nk[3] = {N.real(), N.imag(), r.real() * N.imag() - r.imag() * N.real()};
      const double gamma = sh.strengths()[j] * sh.lengths()[j];
      const cplx vb = rigid(p);
      for (int m = 0; m < 3; ++m) {
        const auto& fm = flow.modePotential(m);
        const double dxds = (fm[d.body[k + 1]].real() - fm[d.body[k]].real()) / chain.length(k);
        const cplx grad = dxds * t + nk[m] * N;
        c[1](m) -= rho * gamma * (I * vb * std::conj(grad)).real();
        c[4](m) -= rho * gamma * (I * (su[j] * t + sv[j] * N) * std::conj(grad)).real();
      }
    }
  }
  const auto defect = sh.wallDefect(chain);
  // [6]: the earth-frame wall term with the slip of the potential less the elements' images (phi_p's response to the
  // elements alone, solveBoundary with no surface potential and no body velocity), on the state after the step.
  const auto fp = flow.solveBoundary(phi, vel), fi = flow.solveBoundary(Eigen::VectorXd::Zero(phi.size()), Vec3d::Zero());
  for (std::size_t k = 0; k + 1 < d.body.size(); ++k) {
    const cplx a = d.z[d.body[k]], b = d.z[d.body[k + 1]], m = 0.5 * (a + b), r = m - ref;
    const cplx nds = -I * (b - a);
    const double q = 0.5 * rho * std::norm(rigid(m));
    c[2](0) += q * nds.real(), c[2](1) += q * nds.imag(), c[2](2) += q * (r.real() * nds.imag() - r.imag() * nds.real());
    const double slip = U[k] - (defect.size() == U.size() ? defect[k] : 0.0);
    const double qs = rho * slip * (rigid(m) * std::conj((b - a) / std::abs(b - a))).real();  // rho s V_b . t
    c[3](0) += qs * nds.real(), c[3](1) += qs * nds.imag(), c[3](2) += qs * (r.real() * nds.imag() - r.imag() * nds.real());
    const double qo = 0.5 * rho * std::norm(rigid(m) + U[k] * (b - a) / std::abs(b - a));
    const double vt = (rigid(m) * std::conj((b - a) / std::abs(b - a))).real();
    const double up0 = ((fp[d.body[k + 1]] - fi[d.body[k + 1]]).real() - (fp[d.body[k]] - fi[d.body[k]]).real()) / std::abs(b - a) - vt;
    const double q6 = rho * (up0 * vt + 0.5 * std::norm(rigid(m)));
    c[6](0) += q6 * nds.real(), c[6](1) += q6 * nds.imag(), c[6](2) += q6 * (r.real() * nds.imag() - r.imag() * nds.real());
    c[5](0) += qo * nds.real(), c[5](1) += qo * nds.imag(), c[5](2) += qo * (r.real() * nds.imag() - r.imag() * nds.real());
  }
  return c;
}
}  // namespace

// The semicircle of test/semicircle_run.hpp with the flow station's population control: prints the window mean
// (the last `periods` / 2 periods) of the station's sway load and of the earth-frame one, part by part.
int semicircle(double period, double a, double b, int periods, int panels, int per, unsigned long seed) {
  section::test::SemicircleSpec c;
  c.period = period, c.heave = a, c.roll = b, c.periods = periods, c.panels = panels, c.steps_per_period = per, c.seed = seed;
  c.merging = true;
  c.earth_wall = std::getenv("EARTH") && std::atoi(std::getenv("EARTH")) != 0;
  Vec3d body_mean = Vec3d::Zero(), earth_mean = Vec3d::Zero(), parts[5] = {Vec3d::Zero(), Vec3d::Zero(), Vec3d::Zero(), Vec3d::Zero(), Vec3d::Zero()};
  int nw = 0;
  double vfm = 0, ewall = 0, elayer = 0, eimg = 0;
  const double rho = section::test::runSemicircle(c, [&](const section::test::SemicircleSample& x) {
    const Vec3d station = x.stationLoad();
    const auto corr = earthCorrection(x.flow, x.vortices, x.phi, x.body_velocity, x.rho, 3.0 * x.vortices.core(), x.corner);
    vfm += x.vortices.vortexLoadForce()(0), ewall += x.vortices.vortexLoadEarthWall()(0), elayer += x.vortices.vortexLoadEarthWallLayer()(0);
    eimg += corr[6](0);
    body_mean += station, earth_mean += station + corr[0] + corr[1] + corr[2] + corr[3];
    for (int i = 0; i < 5; ++i) parts[i] += corr[i];
    ++nw;
  });
  fmt::print("semicircle R 0.2 m, T {} s, heave {} m, roll {} rad in phase, {} periods (last {} averaged), {} panels, {} steps/T, seed {}\n",
             period, a, b, periods, periods - periods / 2, panels, per, seed);
  fmt::print("  mean sway: station ({} frame wall) {:+.4g} N/m, station + the full earth-frame correction {:+.4g} N/m (corrections: blobs {:+.4g}, sheets {:+.4g}, wall {:+.4g}, wall slip {:+.4g}); "
             "the sheets' own vortex force {:+.4g}; the vortex force {:+.4g}; scale rho Omega R V R / 2 = {:.4g} N/m\n",
             c.earth_wall ? "earth" : "body", body_mean(0) / nw, earth_mean(0) / nw, parts[0](0) / nw, parts[1](0) / nw, parts[2](0) / nw, parts[3](0) / nw, parts[4](0) / nw, vfm / nw,
             section::test::semicircleScale(c, rho));
  fmt::print("  the earth-frame wall term {:+.4g} N/m (in the station's load with EARTH=1); its variant with the elements' own slip {:+.4g} N/m, with the potential less the images {:+.4g} N/m\n", ewall / nw,
             elayer / nw, eimg / nw);
  return 0;
}

int main(int argc, char** argv) {
  Eigen::setNbThreads(1);
  if (argc > 1 && std::string(argv[1]) == "semicircle")
    return semicircle(argc > 2 ? std::atof(argv[2]) : 1.21, argc > 3 ? std::atof(argv[3]) : 0.01, argc > 4 ? std::atof(argv[4]) : 0.1,
                      argc > 5 ? std::atoi(argv[5]) : 4, argc > 6 ? std::atoi(argv[6]) : 80, argc > 7 ? std::atoi(argv[7]) : 60,
                      argc > 8 ? std::strtoul(argv[8], nullptr, 10) : 1);
  if (argc < 3) {
    fmt::print(stderr, "usage: bench_wave_drift period_s record.csv [seed] [hold] [csv|-] [panels] [steps_per_period]\n");
    return 2;
  }
  const double period = std::atof(argv[1]);
  const std::string record = argv[2];
  const unsigned long seed = argc > 3 ? std::strtoul(argv[3], nullptr, 10) : 1;
  const std::string hold = argc > 4 ? argv[4] : "none";
  const char* csv = argc > 5 && std::string(argv[5]) != "-" ? argv[5] : nullptr;
  const int panels = argc > 6 ? std::atoi(argv[6]) : 80;
  const int per = argc > 7 ? std::atoi(argv[7]) : 60;
  const bool fix = std::getenv("FIX") && std::atoi(std::getenv("FIX")) != 0;
  const bool body_frame = !(std::getenv("EARTH") && std::atoi(std::getenv("EARTH")) != 0);
  const double height = std::getenv("HEIGHT") ? std::atof(std::getenv("HEIGHT")) : 0.024;

  const Contour body = waves::test::ntnuSection();
  waves::SectionWaveSpec s = waves::test::ntnuSpec(period, height);
  s.body_panels = panels;
  s.steps_per_period = per;
  if (hold.find("sway") != std::string::npos) s.body.free[0] = false;
  if (hold.find("heave") != std::string::npos) s.body.free[1] = false;
  if (hold.find("roll") != std::string::npos) s.body.free[2] = false;
  {
    waves::FlumeRecordSpec fs;
    fs.period = period;
    fs.depth = s.depth;
    const auto measured = waves::analyseFlumeRecord(analysis::readTable(record), fs);
    s.window_from = measured.window[0] - measured.arrival;
    s.window_to = measured.window[1] - measured.arrival;
    fmt::print("measured: sway {:.5g} m, heave {:.5g} m, roll {:.5g} rad (amplitudes)\n", measured.sway.amplitude(),
               measured.heave.amplitude(), measured.roll.amplitude());
  }
  waves::SectionWaveResult r;
  const double trial = s.rho * s.g * 0.5 * s.height;
  const double a_trial = waves::emptyTankAmplitude(body, s, trial, r);
  waves::WaveTank tank = waves::waveTank(body, s, r);
  tank.flow.patch->amplitude = trial * 0.5 * s.height / a_trial;
  const double dt = tank.dt;

  // The flow station's viscous set-up (flow_station.cpp) with sheets: core = mean wetted panel length
  // (>= sqrt(2 nu dt)), the counter-vortex at the wetted centroid, the default population, field sums at 1e-6.
  const double corner = vortex::StationVortices::kDefaultSheetCornerDeg * std::numbers::pi / 180, band = 3.0;
  const auto vort = section::test::stationVortices(body, tank.flow, s.nu, s.rho, dt, seed);
  vort->setMerging(6, 1, 5);
  vort->setSurfaceBand(band);
  vort->setWallLayer(vortex::WallLayer::Sheets, vortex::StationVortices::kDefaultSheetThicknessWalks * std::sqrt(2 * s.nu * dt), corner,
                     vortex::StationVortices::kDefaultSheetSplit);
  vort->setEarthFrameWall(!body_frame);
  const SectionFlow flow(&body, tank.flow, vort);
  Eigen::VectorXd eta = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(flow.surfaceSize())), phi = eta;

  Mat3d M = Mat3d::Zero();
  M.diagonal() << s.body.mass, s.body.mass, s.body.inertia;
  const Vec3d weight(0, -s.body.mass * s.g, 0);
  constexpr int kParts = 15;
  const char* names[kParts] = {"surfaceRest",         "vortex force (all)",     "  of it blobs' frame part", "viscous",
                               "slip",                "earth corr.: blobs",     "earth corr.: sheets",      "earth corr.: wall",
                               "total (as the station)", "earth corr.: wall slip", "sheets' v. force (moved)",
                               "outer quadratic pressure", "earth-frame wall term (in)", "  variant: all but c.-vortices", "  variant: potential less images"};
  const bool fix_slip = std::getenv("FIXSLIP") && std::atoi(std::getenv("FIXSLIP")) != 0;
  std::array<Vec3d, kParts> p;
  Vec3d vel_step = Vec3d::Zero();
  auto acc = [&](const Vec3d& rest, const Kinematics& k) {
    const Vec3d rhs = rest + weight - s.body.rig_stiffness * k.x - s.body.rig_damping * k.v;
    return freeAccelerations(M + flow.addedMass(), rhs, s.body);
  };
  auto viscousLoads = [&](double t, const Kinematics& k) {
    for (auto& x : p) x = Vec3d::Zero();
    Vec3d rest = flow.hydrostatic(k.x);
    if (!vort->hasVortexLoad()) return Vec3d(rest + flow.evaluate(t, eta, phi, k.v).rest);
    p[0] = flow.surfaceRest(t, eta, phi);
    p[1] = vort->vortexLoadForce(), p[2] = vort->vortexLoadFrame(), p[3] = vort->vortexLoadViscous(), p[4] = vort->vortexLoadSlip();
    const auto c = earthCorrection(flow, *vort, phi, vel_step, s.rho, band * vort->core(), corner);
    p[5] = c[0], p[6] = c[1], p[7] = c[2], p[9] = c[3], p[10] = c[4], p[11] = c[5], p[12] = vort->vortexLoadEarthWall(), p[13] = vort->vortexLoadEarthWallLayer(), p[14] = c[6];
    p[8] = p[0] + vort->vortexLoad();
    rest += p[8];
    if (fix) rest += c[0] + c[1] + c[2];
    if (fix && fix_slip) rest += c[3];
    return rest;
  };
  FILE* out = csv ? std::fopen(csv, "w") : nullptr;
  if (out) {
    std::fprintf(out, "t,x0,x1,x2,v0,v1,v2");
    for (int i = 0; i < kParts; ++i) std::fprintf(out, ",p%d_0,p%d_1,p%d_2", i, i, i);
    std::fprintf(out, ",circ,blobs,sheets\n");
  }
  Kinematics k;
  Vec3d a = acc(viscousLoads(0, k), k);
  const int steps = static_cast<int>(std::lround(tank.t_end / dt));
  std::array<Vec3d, kParts> mean;
  for (auto& x : mean) x = Vec3d::Zero();
  int nw = 0;
  std::vector<double> tt, xr[3];
  for (int n = 0; n < steps; ++n) {
    const double t = n * dt;
    StepMotion m;
    m.start = k;
    m.end.x = k.x + dt * k.v + 0.5 * dt * dt * a;
    m.end.v = k.v + dt * a;
    m.dt = dt;
    stepSurfaceRk4(flow, t, dt, eta, phi, [&](double f) { return Vec3d(m.at(f).v); });
    vort->step(flow, phi, m.end.v, &body, dt);
    vel_step = m.end.v;
    if (tank.flow.smooth_every > 0 && (n + 1) % tank.flow.smooth_every == 0) flow.smooth(eta, phi);
    const Vec3d a1 = acc(viscousLoads(t + dt, m.end), m.end);
    k.x = m.end.x;
    k.v += 0.5 * dt * (a + a1);
    k.a = a = a1;
    tt.push_back(t + dt);
    for (int j = 0; j < 3; ++j) xr[j].push_back(k.x(j));
    if (t + dt >= r.window[0] && t + dt <= r.window[1]) {
      for (int i = 0; i < kParts; ++i) mean[i] += p[i];
      ++nw;
    }
    if (out) {
      std::fprintf(out, "%.6f", t + dt);
      for (int j = 0; j < 3; ++j) std::fprintf(out, ",%.8g", k.x(j));
      for (int j = 0; j < 3; ++j) std::fprintf(out, ",%.8g", k.v(j));
      for (const auto& x : p)
        for (int j = 0; j < 3; ++j) std::fprintf(out, ",%.8g", x(j));
      std::fprintf(out, ",%.8g,%zu,%zu\n", vort->budget().total, vort->positions().size(), vort->sheets().size());
    }
  }
  if (out) std::fclose(out);
  fmt::print("T {} s, H {} m, {} panels, {} steps/T, seed {}, sheets ({} frame wall), hold {}, fix {}{}: window {:.2f}-{:.2f} s ({:.1f} periods), core {:.4g} m\n",
             period, height, panels, per, seed, body_frame ? "body" : "earth", hold, fix ? "on" : "off", fix && fix_slip ? " (with the wall slip term)" : "", r.window[0], r.window[1], (r.window[1] - r.window[0]) / period,
             vort->core());
  const double w = 2 * std::numbers::pi / period;
  for (int j = 0; j < 3; ++j) {
    const auto h = analysis::firstHarmonic(tt, xr[j], w, r.window[0], r.window[1], "x");
    fmt::print("  {:5} amplitude {:.5g}, mean {:+.4g}\n", j == 0 ? "sway" : j == 1 ? "heave" : "roll", h.amplitude(), h.mean);
  }
  for (int i = 0; i < kParts; ++i)
    fmt::print("  {:26}: mean sway {:+.4g} N/m, heave {:+.4g} N/m, roll {:+.4g} N m/m\n", names[i], mean[i](0) / nw, mean[i](1) / nw,
               mean[i](2) / nw);
  fmt::print("  circulation at the end {:.4g} m^2/s, {} blobs, {} sheets\n", vort->budget().total, vort->positions().size(),
             vort->sheets().size());
}
