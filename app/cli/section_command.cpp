// `ssfsrvm section forced|decay`: the 2-D section flow (solver/section) on one section — a circle, a
// rectangle with bilge radius, a Lewis form, or a station of a hull — in forced harmonic motion
// (added mass and damping per mode, infinite-frequency added mass) or in a free 3-DOF decay.
// `section cylinder|oscillating-cylinder|plate`: the open-water random vortex method cases (issue 4).
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "app/cli/commands.hpp"
#include "app/cli/hull_options.hpp"
#include "solver/common/error.hpp"
#include "solver/analysis/ensemble.hpp"
#include "solver/section/forced_motion.hpp"
#include "solver/section/mel_body.hpp"
#include "solver/section/vortex/cylinder.hpp"
#include "solver/section/vortex/oscillating_cylinder.hpp"
#include "solver/section/vortex/oscillating_plate.hpp"
#include "solver/section/vortex/station_vortices.hpp"

namespace ssfsrvm::app {

namespace {

constexpr double kDeg = M_PI / 180.0;

struct ShapeOptions {
  std::string shape = "circle";
  double radius = 1.0, beam = 0, bilge_radius = 0, freeboard = 0;
  std::optional<double> sigma, a1, a3;
  int station = -1, station_count = 21;
  HullOptions hull;
  ConditionOptions cond;  // --draft (section draft for rectangle/lewis, hull draft for hull), --kg, --rho
};

void addShapeOptions(CLI::App& cmd, ShapeOptions& o) {
  cmd.add_option("--shape", o.shape, "Section: circle, rectangle, lewis or hull (a station of --hull, or the default hull)")
      ->check(CLI::IsMember({"circle", "rectangle", "lewis", "hull"}))
      ->capture_default_str();
  cmd.add_option("--radius", o.radius, "Circle radius (m), centred on the waterline")->capture_default_str();
  cmd.add_option("--beam", o.beam, "Beam B (m) of the rectangle or Lewis form");
  cmd.add_option("--bilge-radius", o.bilge_radius, "Bilge radius of the rectangle (m)")->capture_default_str();
  cmd.add_option("--freeboard", o.freeboard, "Freeboard above the waterline (m; default: the draft)");
  cmd.add_option("--sigma", o.sigma, "Lewis form: sectional area coefficient A / (B T)");
  cmd.add_option("--a1", o.a1, "Lewis form: coefficient a1 (with --a3; the draft follows)");
  cmd.add_option("--a3", o.a3, "Lewis form: coefficient a3");
  cmd.add_option("--station", o.station, "Hull station index (0 = aft; default: the middle one)");
  cmd.add_option("--station-count", o.station_count, "Number of hull stations")->capture_default_str();
  addHullOptions(cmd, o.hull);
  addConditionOptions(cmd, o.cond);
}

geometry::Contour makeShape(const ShapeOptions& o) {
  using namespace section;
  auto need = [](const char* name, double v) {
    if (!(v > 0)) throw InputError(name, fmt::format("must be positive, got {}", v));
  };
  if (o.shape == "circle") {
    need("--radius", o.radius);
    return circleSection(o.radius, 0.0);
  }
  if (o.shape == "rectangle") {
    need("--beam", o.beam);
    if (!o.cond.draft) throw InputError("--draft", "the rectangle needs a draft");
    need("--draft", *o.cond.draft);
    return rectangleSection(o.beam, *o.cond.draft, o.bilge_radius, o.freeboard > 0 ? o.freeboard : *o.cond.draft);
  }
  if (o.shape == "lewis") {
    need("--beam", o.beam);
    LewisCoefficients c;
    if (o.a1 || o.a3) {
      c = lewisFromBeam(o.beam, o.a1.value_or(0), o.a3.value_or(0));
      const double t = c.scale * (1 - c.a1 + c.a3);
      if (o.cond.draft && std::abs(*o.cond.draft - t) > 1e-6 * t)
        throw InputError("--draft", fmt::format("a1, a3 and the beam give a draft of {:.6g} m, not {}", t, *o.cond.draft));
    } else {
      if (!o.cond.draft) throw InputError("--draft", "the Lewis form needs a draft (with --sigma) or --a1/--a3");
      need("--draft", *o.cond.draft);
      if (!o.sigma) throw InputError("--sigma", "the Lewis form needs --sigma (or --a1 and --a3)");
      c = lewisFromBeamDraftArea(o.beam, *o.cond.draft, *o.sigma);
    }
    const double t = c.scale * (1 - c.a1 + c.a3);
    return lewisSection(c, o.freeboard > 0 ? o.freeboard : t);
  }
  // A hull station at the floating position.
  const ResolvedHull r = resolveHull(o.hull, o.cond);
  cases::HullReportOptions opt;
  opt.condition = r.condition;
  if (!opt.condition.kg) opt.condition.kg = 0;
  if (o.station_count < 1) throw InputError("--station-count", "need at least one station");
  opt.stations = o.station_count;
  const cases::HullReport rep = cases::makeHullReport(r.loaded.mesh, r.loaded.report, r.keels, opt);
  const int i = o.station < 0 ? static_cast<int>(rep.stations.size()) / 2 : o.station;
  if (i >= static_cast<int>(rep.stations.size()))
    throw InputError("--station", fmt::format("index {} out of range (0..{})", i, rep.stations.size() - 1));
  const auto& st = rep.stations[static_cast<std::size_t>(i)];
  if (st.loops.size() != 1)
    throw InputError("--station", fmt::format("station {} has {} contours; one closed section is needed", i, st.loops.size()));
  if (!st.loops[0].closed) throw InputError("--station", fmt::format("station {} is open (the mesh is open there)", i));
  return st.loops[0];
}

int modeIndex(const std::string& m) { return m == "sway" ? 0 : m == "heave" ? 1 : 2; }

nlohmann::json matrixJson(const section::Mat3d& a) {
  nlohmann::json j = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) j.push_back({a(r, 0), a(r, 1), a(r, 2)});
  return j;
}

// --viscous: seeded runs of the random vortex method beside the potential result r.
int printViscous(const geometry::Contour& body, section::ForcedMotionSpec s, const section::ForcedMotionResult& r,
                 const std::string& mode, double nu, double core, int seeds, std::uint64_t seed0, bool json) {
  const int m = s.mode;
  s.viscous.on = true;
  s.viscous.nu = nu;
  s.viscous.core = core;
  std::vector<section::ForcedMotionResult> runs(static_cast<std::size_t>(seeds));
  // Seeds are independent runs, each with its own generator: the results do not depend on the threads.
#pragma omp parallel for schedule(dynamic, 1)
  for (int i = 0; i < seeds; ++i) {
    section::ForcedMotionSpec si = s;
    si.viscous.seed = seed0 + static_cast<std::uint64_t>(i);
    runs[static_cast<std::size_t>(i)] = section::runForcedMotion(body, si);
  }
  std::vector<double> b, a;
  for (const auto& v : runs) b.push_back(v.damping(m)), a.push_back(v.added_mass(m));
  const analysis::Interval bi = analysis::meanInterval(b), ai = analysis::meanInterval(a);
  const int k = m + 1;
  if (json) {
    nlohmann::json j;
    j["mode"] = mode;
    j["omega_rad_s"] = r.omega;
    j["nu_m2_s"] = nu;
    j["core_m"] = runs.front().core;
    j["potential"] = {{"added_mass", r.added_mass(m)}, {"damping", r.damping(m)}, {"damping_energy", r.damping_energy}};
    nlohmann::json per = nlohmann::json::array();
    for (std::size_t i = 0; i < runs.size(); ++i)
      per.push_back({{"seed", seed0 + i},
                     {"added_mass", runs[i].added_mass(m)},
                     {"damping", runs[i].damping(m)},
                     {"damping_energy", runs[i].damping_energy},
                     {"blobs", runs[i].blobs},
                     {"circulation_total", runs[i].circulation_total}});
    j["seeds"] = per;
    j["damping"] = analysis::intervalJson(bi);
    j["added_mass"] = analysis::intervalJson(ai);
    j["viscous_damping"] = {{"mean", bi.mean - r.damping(m)}, {"low", bi.low - r.damping(m)}, {"high", bi.high - r.damping(m)}};
    j["units"] = "per unit length; damping N s/m (sway, heave) or N m s/m (roll), added mass kg/m or kg m^2/m";
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  fmt::print("{} {} at T = {} s, nu {:.3g} m^2/s, core {:.4g} m; potential: A_{}{} {:.6g}, B_{}{} {:.6g} (wave energy {:.6g})\n",
             "section", mode, s.period, nu, runs.front().core, k, k, r.added_mass(m), k, k, r.damping(m), r.damping_energy);
  for (std::size_t i = 0; i < runs.size(); ++i)
    fmt::print("seed {:3d}: A_{}{} {:.6g}  B_{}{} {:.6g}  wave energy {:.6g}  blobs {}  circulation {:.3g} m^2/s\n",
               seed0 + i, k, k, runs[i].added_mass(m), k, k, runs[i].damping(m), runs[i].damping_energy, runs[i].blobs,
               runs[i].circulation_total);
  fmt::print("B_{}{} {:.6g} [{:.6g}, {:.6g}] (95%, {} seeds); viscous part B - B_potential {:.6g} [{:.6g}, {:.6g}]\n", k, k,
             bi.mean, bi.low, bi.high, bi.n_seeds, bi.mean - r.damping(m), bi.low - r.damping(m), bi.high - r.damping(m));
  fmt::print("A_{}{} {:.6g} [{:.6g}, {:.6g}]\n", k, k, ai.mean, ai.low, ai.high);
  return 0;
}

// --surface and its MEL options (mel_body.hpp).
struct SurfaceOptions {
  std::string surface = "linear";
  int regrid_every = 5, smooth_every = 5;
  bool nonlinear() const { return surface == "nonlinear"; }
};

void addSurfaceOptions(CLI::App& cmd, SurfaceOptions& o) {
  cmd.add_option("--surface", o.surface,
                 "Free-surface model: linear (mean geometry, one LU per run) or nonlinear (fully nonlinear mixed "
                 "Eulerian-Lagrangian surface, the body-exact problem on the instantaneous geometry every stage)")
      ->check(CLI::IsMember({"linear", "nonlinear"}))
      ->capture_default_str();
  cmd.add_option("--regrid-every", o.regrid_every, "Nonlinear surface: steps between regriddings (0: never)")->capture_default_str();
  cmd.add_option("--smooth-every", o.smooth_every, "Nonlinear surface: steps between 5-point smoothings (0: never)")
      ->capture_default_str();
}

void checkSurfaceOptions(const SurfaceOptions& o) {
  if (o.regrid_every < 0) throw InputError("--regrid-every", fmt::format("must be >= 0, got {}", o.regrid_every));
  if (o.smooth_every < 0) throw InputError("--smooth-every", fmt::format("must be >= 0, got {}", o.smooth_every));
}

// A nonlinear run that stops (a breaking surface, an intersection off the body): one line, exit code 3.
template <class F>
int reportFaults(F&& f) {
  try {
    return f();
  } catch (const NumericalFault& e) {
    std::cerr << "ssfsrvm: " << e.what() << "\n";
    return 3;
  }
}

}  // namespace

void addSectionCommand(CLI::App& app, Runner& run) {
  auto* sec = app.add_subcommand("section", "2-D section flow: forced motion and free decay of one section");
  sec->require_subcommand(1);

  // ---- forced
  auto* fc = sec->add_subcommand(
      "forced",
      "Forced harmonic sway, heave or roll of a section in the time domain (linear free surface, or --surface nonlinear; beaches): "
      "infinite-frequency added mass (3x3), and added mass and damping from a Fourier analysis of the force over "
      "the steady cycles; damping also from the radiated wave energy at wave probes. Per unit length, SI; roll "
      "about (0, --roll-centre-z), positive port up; moments in N m / m.");
  static ShapeOptions fs;
  static std::string mode = "heave";
  static double amplitude = 0, period = 0, depth = 0, roll_z = 0;
  static int cycles = 30, ppw = 30, steps = 60, panels = 80, ramp_cycles = 2, analysis_cycles = 6;
  static bool fjson = false, viscous = false;
  static double nu = 1e-6, core = 0;
  static std::string wall_layer = "blobs";
  static int seeds = 1;
  static std::uint64_t seed0 = 1;
  static SurfaceOptions fsurf;
  addShapeOptions(*fc, fs);
  addSurfaceOptions(*fc, fsurf);
  fc->add_option("--mode", mode, "sway, heave or roll")->check(CLI::IsMember({"sway", "heave", "roll"}))->capture_default_str();
  fc->add_option("--amplitude", amplitude, "Motion amplitude (m; deg for roll)")->required();
  fc->add_option("--period", period, "Motion period (s)")->required();
  fc->add_option("--cycles", cycles, "Simulated periods (ramp included)")->capture_default_str();
  fc->add_option("--ramp-cycles", ramp_cycles, "Periods over which the motion is ramped up")->capture_default_str();
  fc->add_option("--analysis-cycles", analysis_cycles, "The last periods, Fourier-analysed")->capture_default_str();
  fc->add_option("--depth", depth, "Water depth (m); 0: deep (half a deep-water wavelength, at least 4 drafts)")
      ->capture_default_str();
  fc->add_option("--roll-centre-z", roll_z, "Height of the roll centre above the waterline (m)")->capture_default_str();
  fc->add_option("--points-per-wavelength", ppw, "Free-surface resolution")->capture_default_str();
  fc->add_option("--steps-per-period", steps, "Time steps per period (RK4)")->capture_default_str();
  fc->add_option("--panels", panels, "Panels on the wetted body")->capture_default_str();
  fc->add_flag("--json", fjson, "Print JSON (a_inf, added_mass, damping, damping_energy, ...)");
  fc->add_flag("--viscous", viscous,
               "Random vortex method on the same flow (eddy damping): the potential run first, then --seeds seeded "
               "viscous runs (in parallel); prints each seed, the ensemble mean with its 95% t-interval, and the "
               "viscous part (mean minus potential)");
  fc->add_option("--nu", nu, "Kinematic viscosity (m^2/s), with --viscous")->capture_default_str();
  fc->add_option("--seeds", seeds, "Seeded viscous runs, with --viscous")->capture_default_str();
  fc->add_option("--seed", seed0, "First seed (the runs use seed, seed + 1, ...)")->capture_default_str();
  fc->add_option("--core", core, "Blob core radius (m); 0: the body panel length")->capture_default_str();
  fc->add_option("--wall-layer", wall_layer,
                 "Viscous wall layer: blobs (a created row one core off the wall) or sheets (Chorin's vortex sheets, "
                 "solver/section/vortex/wall_sheets.hpp), with --viscous")
      ->capture_default_str();
  fc->callback([&run] {
    run = [] {
      const geometry::Contour body = makeShape(fs);
      section::ForcedMotionSpec s;
      if (viscous && !(nu > 0)) throw InputError("--nu", fmt::format("must be positive, got {}", nu));
      if (viscous && seeds < 1) throw InputError("--seeds", fmt::format("need at least 1, got {}", seeds));
      if (core < 0) throw InputError("--core", fmt::format("must be >= 0, got {}", core));
      section::vortex::parseWallLayer(wall_layer, "--wall-layer");
      s.viscous.wall_layer = wall_layer;
      s.mode = modeIndex(mode);
      s.amplitude = s.mode == 2 ? amplitude * kDeg : amplitude;
      s.period = period;
      s.cycles = cycles;
      s.ramp_cycles = ramp_cycles;
      s.analysis_cycles = analysis_cycles;
      if (ramp_cycles < 0) throw InputError("--ramp-cycles", fmt::format("must be >= 0, got {}", ramp_cycles));
      if (analysis_cycles < 1) throw InputError("--analysis-cycles", fmt::format("need at least 1, got {}", analysis_cycles));
      s.depth = depth;
      if (depth < 0) throw InputError("--depth", fmt::format("must be positive (or 0 for deep water), got {}", depth));
      s.rho = fs.cond.rho;
      s.ref = section::cplx(0, roll_z);
      if (ppw < 8) throw InputError("--points-per-wavelength", fmt::format("need at least 8, got {}", ppw));
      if (steps < 10) throw InputError("--steps-per-period", fmt::format("need at least 10, got {}", steps));
      if (panels < 8) throw InputError("--panels", fmt::format("need at least 8, got {}", panels));
      s.points_per_wavelength = ppw;
      s.steps_per_period = steps;
      s.body_panels = panels;
      s.smooth_every = 10;
      checkSurfaceOptions(fsurf);
      if (fsurf.nonlinear() && viscous) throw InputError("--viscous", "runs on the linear surface only (--surface linear)");
      section::ForcedMotionResult r;
      double volume_drift = -1;
      section::Vec3d mean_force = section::Vec3d::Zero(), second_harmonic = section::Vec3d::Zero();
      if (fsurf.nonlinear()) {
        const int code = reportFaults([&] {
          const auto nl = section::runForcedMotionNonlinear(body, s, fsurf.regrid_every, fsurf.smooth_every);
          r = nl.result;
          volume_drift = nl.volume_drift;
          mean_force = nl.mean_force;
          second_harmonic = nl.second_harmonic;
          return 0;
        });
        if (code != 0) return code;
      } else {
        r = section::runForcedMotion(body, s);
      }
      const int m = s.mode;
      if (viscous) return printViscous(body, s, r, mode, nu, core, seeds, seed0, fjson);
      if (fjson) {
        nlohmann::json j;
        j["shape"] = fs.shape;
        j["mode"] = mode;
        j["omega_rad_s"] = r.omega;
        j["period_s"] = period;
        j["depth_m"] = r.depth;
        j["wavelength_m"] = r.wavelength;
        j["a_inf"] = matrixJson(r.a_inf);
        j["added_mass"] = {r.added_mass(0), r.added_mass(1), r.added_mass(2)};
        j["damping"] = {r.damping(0), r.damping(1), r.damping(2)};
        j["damping_energy"] = r.damping_energy;
        j["wave_amplitude_m"] = {r.wave_amplitude[0], r.wave_amplitude[1]};
        j["reflection"] = {r.reflection[0], r.reflection[1]};
        j["nodes"] = r.nodes;
        j["surface"] = fsurf.surface;
        if (fsurf.nonlinear()) {
          j["volume_drift"] = volume_drift;
          j["mean_force"] = {mean_force(0), mean_force(1), mean_force(2)};
          j["second_harmonic_force"] = {second_harmonic(0), second_harmonic(1), second_harmonic(2)};
          j["regrid_every"] = fsurf.regrid_every;
          j["smooth_every"] = fsurf.smooth_every;
        }
        j["units"] = "per unit length: rows/columns sway (kg/m), heave (kg/m), roll (kg m^2/m); damping per s";
        std::cout << j.dump(2) << "\n";
      } else {
        fmt::print("{} {} at T = {} s (omega {:.5g} rad/s), depth {:.4g} m, wavelength {:.4g} m, {} nodes, {} surface\n", fs.shape, mode,
                   period, r.omega, r.depth, r.wavelength, r.nodes, fsurf.surface);
        if (fsurf.nonlinear())
          fmt::print("fluid volume drift {:.3g} (relative); regrid every {} steps, smoothing every {}; hydrodynamic force: "
                     "mean ({:.5g}, {:.5g}, {:.5g}), second harmonic ({:.5g}, {:.5g}, {:.5g}) (sway, heave N/m; roll N m/m)\n",
                     volume_drift, fsurf.regrid_every, fsurf.smooth_every, mean_force(0), mean_force(1), mean_force(2),
                     second_harmonic(0), second_harmonic(1), second_harmonic(2));
        fmt::print("a_inf (sway, heave, roll):\n");
        for (int i = 0; i < 3; ++i) fmt::print("  {:12.6g} {:12.6g} {:12.6g}\n", r.a_inf(i, 0), r.a_inf(i, 1), r.a_inf(i, 2));
        const char* names[3] = {"sway", "heave", "roll"};
        for (int i = 0; i < 3; ++i)
          fmt::print("A_{}{} {:12.6g}   B_{}{} {:12.6g}   ({} load)\n", i + 1, m + 1, r.added_mass(i), i + 1, m + 1, r.damping(i), names[i]);
        fmt::print("B_{}{} from the radiated wave energy {:.6g} ({:+.2f}%); wave amplitude {:.4g} / {:.4g} m; reflection {:.1f}% / {:.1f}%\n",
                   m + 1, m + 1, r.damping_energy, 100 * (r.damping_energy / r.damping(m) - 1), r.wave_amplitude[0],
                   r.wave_amplitude[1], 100 * r.reflection[0], 100 * r.reflection[1]);
      }
      return 0;
    };
  });

  // ---- decay
  auto* dc = sec->add_subcommand(
      "decay",
      "Free 3-DOF (sway, heave, roll) decay of a floating section released from a heel or a heave offset in calm "
      "water: explicit equation of motion with the instantaneous added mass (seed 000, eq. 3), hydrostatic restoring "
      "from the pressure on the displaced body. Prints the damped natural periods.");
  static ShapeOptions ds;
  static std::optional<double> mass_per_length;
  static double gyradius = 0, heel0 = 0, heave0 = 0, sway0 = 0, duration = 10, period_scale = 0, ddepth = 0, sway_spring = 0;
  static std::string out;
  static bool djson = false;
  static SurfaceOptions dsurf;
  addShapeOptions(*dc, ds);
  addSurfaceOptions(*dc, dsurf);
  dc->add_option("--mass-per-length", mass_per_length, "Mass per unit length (kg/m); default: the displacement at rest");
  dc->add_option("--gyradius", gyradius, "Roll radius of gyration about G (m)")->required();
  dc->add_option("--release-heel", heel0, "Initial heel (deg, positive port up)")->capture_default_str();
  dc->add_option("--release-heave", heave0, "Initial heave offset (m)")->capture_default_str();
  dc->add_option("--release-sway", sway0, "Initial sway offset (m)")->capture_default_str();
  dc->add_option("--sway-spring", sway_spring, "Rig spring in sway (N/m per m)")->capture_default_str();
  dc->add_option("--duration", duration, "Simulated time (s)")->capture_default_str();
  dc->add_option("--period-scale", period_scale, "Expected period (s) for mesh and step (default: the dry roll period)");
  dc->add_option("--depth", ddepth, "Water depth (m); 0: deep")->capture_default_str();
  dc->add_option("--out", out, "CSV of the record (t, sway, heave, roll_deg, F_sway, F_heave, M_roll)");
  dc->add_flag("--json", djson, "Print JSON (periods_s, a_inf, ...)");
  dc->callback([&run] {
    run = [] {
      checkSurfaceOptions(dsurf);
      const geometry::Contour body = makeShape(ds);
      if (!ds.cond.kg) throw InputError("--kg", "give the height of G above the keel (m)");
      double keel = 0;
      for (const auto& p : body.points) keel = std::min(keel, p.y());
      const section::cplx G(0, keel + *ds.cond.kg);
      const section::Vec3d buoy = section::hydrostaticLoads(body, G, ds.cond.rho, 9.81);
      section::DecaySpec s;
      s.body.mass = mass_per_length ? *mass_per_length : buoy(1) / 9.81;
      if (!(s.body.mass > 0)) throw InputError("--mass-per-length", "must be positive");
      if (!(gyradius > 0)) throw InputError("--gyradius", fmt::format("must be positive, got {}", gyradius));
      s.body.inertia = s.body.mass * gyradius * gyradius;
      s.body.rig_stiffness(0, 0) = sway_spring;
      s.centre_of_gravity = G;
      s.initial.x << sway0, heave0, heel0 * kDeg;
      s.depth = ddepth;
      if (ddepth < 0) throw InputError("--depth", fmt::format("must be positive (or 0 for deep water), got {}", ddepth));
      s.duration = duration;
      s.rho = ds.cond.rho;
      if (period_scale > 0) {
        s.period_scale = period_scale;
      } else {
        // Dry roll period from the restoring of the pressure integral.
        const double dh = 1e-4;
        const double c44 = -section::hydrostaticLoads(section::moved(body, section::Vec2(G.real(), G.imag()), dh, 0, 0), G,
                                                      ds.cond.rho, 9.81)(2) / dh;
        if (!(c44 > 0)) throw InputError("--kg", "the section is unstable in roll (GM <= 0) at this KG");
        s.period_scale = 2 * M_PI * std::sqrt(s.body.inertia / c44);
      }
      section::DecayResult r;
      if (dsurf.nonlinear()) {
        const int code = reportFaults([&] {
          r = section::runDecayNonlinear(body, s, dsurf.regrid_every, dsurf.smooth_every);
          return 0;
        });
        if (code != 0) return code;
      } else {
        r = section::runDecay(body, s);
      }
      if (!out.empty()) {
        std::ofstream f(out);
        if (!f) throw InputError(out, "cannot write the file");
        f << "t_s,sway_m,heave_m,roll_deg,f_sway_N_m,f_heave_N_m,m_roll_N\n";
        for (std::size_t i = 0; i < r.record.t.size(); ++i) {
          const auto& x = r.record.x[i];
          const auto F = r.record.hydrodynamic[i] + r.record.hydrostatic[i];
          f << fmt::format("{:.6g},{:.8g},{:.8g},{:.8g},{:.8g},{:.8g},{:.8g}\n", r.record.t[i], x(0), x(1), x(2) / kDeg, F(0), F(1), F(2));
        }
      }
      if (djson) {
        nlohmann::json j;
        j["shape"] = ds.shape;
        j["periods_s"] = {{"sway", r.period[0]}, {"heave", r.period[1]}, {"roll", r.period[2]}};
        j["range"] = {{"sway_m", r.range[0]}, {"heave_m", r.range[1]}, {"roll_deg", r.range[2] / kDeg}};
        j["a_inf"] = matrixJson(r.a_inf);
        j["mass_kg_m"] = s.body.mass;
        j["inertia_kg_m2_m"] = s.body.inertia;
        j["depth_m"] = r.depth;
        j["nodes"] = r.nodes;
        j["surface"] = dsurf.surface;
        std::cout << j.dump(2) << "\n";
      } else {
        fmt::print("{} decay ({} surface): mass {:.6g} kg/m, roll inertia {:.6g} kg m^2/m, depth {:.4g} m, {} nodes\n", ds.shape, dsurf.surface, s.body.mass,
                   s.body.inertia, r.depth, r.nodes);
        const char* names[3] = {"sway", "heave", "roll"};
        for (int k = 0; k < 3; ++k)
          if (r.period[k] > 0)
            fmt::print("{:5} period {:.5f} s   (peak to peak {:.4g} {})\n", names[k], r.period[k], k == 2 ? r.range[k] / kDeg : r.range[k],
                       k == 2 ? "deg" : "m");
          else
            fmt::print("{:5} period: no oscillation in the record\n", names[k]);
      }
      return 0;
    };
  });

  // ---- cylinder
  auto* cc = sec->add_subcommand(
      "cylinder",
      "Impulsively started circular cylinder (Koumoutsakos & Leonard 1995) by the random vortex method: R = 1 m, "
      "U = 1 m/s, nu = 2 U R / Re, no free surface (circle theorem for the irrotational part, Kelvin kept by the "
      "creation); drag from the fluid impulse (cd) and from the vortex force (cd_vortex, the load with the sheet layer), "
      "ensemble over seeds. T = U t / R, Cd = D / (rho U^2 R).");
  static section::vortex::CylinderSpec cs;
  static bool cjson = false;
  cc->add_option("--re", cs.re, "Reynolds number on the diameter")->required();
  cc->add_option("--t-end", cs.t_end, "End of the run in T = U t / R")->capture_default_str();
  cc->add_option("--seeds", cs.seeds, "Ensemble size (seeds first-seed, first-seed + 1, ...)")->capture_default_str();
  cc->add_option("--first-seed", cs.first_seed, "First seed")->capture_default_str();
  cc->add_option("--panels", cs.panels, "Creation panels on the wall (even; 0: default 256)")->capture_default_str();
  cc->add_option("--dt", cs.dt, "Time step in T (0: default 0.04, the validated one)")->capture_default_str();
  cc->add_option("--core", cs.core, "Blob core radius in R (0: the panel length)")->capture_default_str();
  cc->add_option("--window", cs.window, "Width in T of the central difference of the impulse")->capture_default_str();
  cc->add_option("--t-step", cs.t_step, "Output grid step in T")->capture_default_str();
  static std::string cyl_layer = "blobs";
  cc->add_option("--wall-layer", cyl_layer,
                 "Wall layer: blobs (the created row one panel off the wall) or sheets (Chorin's vortex sheets, "
                 "delta_L = --sheet-walks sqrt(2 nu dt))")
      ->capture_default_str();
  cc->add_option("--sheet-walks", cs.sheet_walks, "Sheet layer thickness delta_L in walk lengths sqrt(2 nu dt)")->capture_default_str();
  cc->add_flag("--json", cjson, "Print JSON (T, cd_mean, cd_std, parameters, circulation budget)");
  cc->callback([&run] {
    run = [] {
      cs.wall_sheets = section::vortex::parseWallLayer(cyl_layer, "--wall-layer") == section::vortex::WallLayer::Sheets;
      if (cs.panels != 0 && (cs.panels < 8 || cs.panels % 2))
        throw InputError("--panels", fmt::format("must be even and at least 8 (or 0), got {}", cs.panels));
      if (cs.dt < 0) throw InputError("--dt", fmt::format("must be positive (or 0), got {}", cs.dt));
      if (cs.core < 0) throw InputError("--core", fmt::format("must be positive (or 0), got {}", cs.core));
      if (!(cs.t_step > 0)) throw InputError("--t-step", fmt::format("must be positive, got {}", cs.t_step));
      if (!(cs.window > 0)) throw InputError("--window", fmt::format("must be positive, got {}", cs.window));
      const section::vortex::CylinderResult r = section::vortex::runImpulsiveCylinder(cs);
      if (cjson) {
        nlohmann::json j;
        j["re"] = cs.re;
        j["T"] = r.T;
        j["cd_mean"] = r.cd_mean;
        j["cd_std"] = r.cd_std;
        j["cd_vortex_mean"] = r.cd_vortex_mean;
        j["cd_vortex_std"] = r.cd_vortex_std;
        j["seeds"] = cs.seeds;
        j["panels"] = r.panels;
        j["dt"] = r.dt;
        j["core"] = r.core;
        j["nu"] = r.nu;
        j["blobs_end"] = r.blobs_end;
        j["wall_layer"] = cyl_layer;
        j["sheets_end"] = r.sheets_end;
        j["sheet_thickness"] = r.sheet_thickness;
        j["circulation_residual"] = r.budget_residual;
        j["circulation_created_abs"] = r.created_abs;
        j["seconds"] = r.seconds;
        std::cout << j.dump(2) << "\n";
      } else {
        fmt::print("impulsive cylinder Re {}: {} seeds, {} panels, dt {} R/U, core {:.4g} R, wall layer {}, {} blobs and {} sheets "
                   "at the end, circulation residual {:.2g} m^2/s, {:.1f} s\n",
                   cs.re, cs.seeds, r.panels, r.dt, r.core, cyl_layer, r.blobs_end, r.sheets_end, r.budget_residual, r.seconds);
        fmt::print("{:>6} {:>9} {:>9} {:>9} {:>9}   (cd: the impulse's; cd_vortex: the vortex force's)\n", "T", "cd_mean", "cd_std",
                   "cd_vortex", "std");
        for (std::size_t i = 0; i < r.T.size(); ++i)
          fmt::print("{:6.2f} {:9.4f} {:9.4f} {:9.4f} {:9.4f}\n", r.T[i], r.cd_mean[i], r.cd_std[i], r.cd_vortex_mean[i], r.cd_vortex_std[i]);
      }
      return 0;
    };
  });

  // ---- oscillating-cylinder
  auto* oc = sec->add_subcommand(
      "oscillating-cylinder",
      "In-line oscillating circular cylinder in fluid at rest (Dutsch et al. 1998) by the random vortex method: D = 1, "
      "U = 1, V(t) = -U cos(2 pi t / T), T = KC D / U, nu = U D / Re, no free surface. In-line force on the moving body "
      "(earth frame) from the vortex force (cd) and from the fluid impulse without the creation jumps (cd_impulse), "
      "phase-averaged over the last cycles and the seeds; Cd(t) = F / (rho U^2 D / 2); Morison fits.");
  static section::vortex::OscillatingCylinderSpec os;
  static bool ojson = false;
  oc->add_option("--re", os.re, "Reynolds number U D / nu")->capture_default_str();
  oc->add_option("--kc", os.kc, "Keulegan-Carpenter number U T / D")->capture_default_str();
  oc->add_option("--panels", os.panels, "Creation panels on the wall (even)")->capture_default_str();
  oc->add_option("--steps-per-period", os.steps_per_period, "Time steps per period")->capture_default_str();
  oc->add_option("--cycles", os.cycles, "Cycles run")->capture_default_str();
  oc->add_option("--analysis", os.analysis, "Last cycles averaged")->capture_default_str();
  oc->add_option("--seeds", os.seeds, "Ensemble size (seeds first-seed, first-seed + 1, ...)")->capture_default_str();
  oc->add_option("--first-seed", os.first_seed, "First seed")->capture_default_str();
  oc->add_option("--bins", os.bins, "Phase bins per period (must divide the steps per period)")->capture_default_str();
  oc->add_option("--window", os.window, "Window of the impulse slope, in periods")->capture_default_str();
  static std::string osc_layer = "blobs";
  oc->add_option("--wall-layer", osc_layer,
                 "Wall layer: blobs (the created row one panel off the wall) or sheets (Chorin's vortex sheets, "
                 "delta_L = --sheet-walks sqrt(2 nu dt))")
      ->capture_default_str();
  oc->add_option("--sheet-walks", os.sheet_walks, "Sheet layer thickness delta_L in walk lengths sqrt(2 nu dt)")->capture_default_str();
  oc->add_flag("--json", ojson, "Print JSON (phase, cd, cd_impulse, Morison fits, parameters)");
  oc->callback([&run] {
    run = [] {
      os.wall_sheets = section::vortex::parseWallLayer(osc_layer, "--wall-layer") == section::vortex::WallLayer::Sheets;
      const section::vortex::OscillatingCylinderResult r = section::vortex::runOscillatingCylinder(os);
      if (ojson) {
        nlohmann::json j;
        j["re"] = os.re, j["kc"] = os.kc, j["panels"] = os.panels, j["steps_per_period"] = os.steps_per_period;
        j["cycles"] = os.cycles, j["analysis"] = os.analysis, j["seeds"] = os.seeds;
        j["phase"] = r.phase, j["cd"] = r.cd, j["cd_std"] = r.cd_std, j["cd_impulse"] = r.cd_impulse, j["cd_impulse_std"] = r.cd_impulse_std;
        j["morison_cd"] = r.morison_cd, j["morison_cm"] = r.morison_cm, j["impulse_cd"] = r.impulse_cd, j["impulse_cm"] = r.impulse_cm;
        j["viscous_cd"] = r.viscous_cd, j["viscous_cm"] = r.viscous_cm;
        j["nu"] = r.nu, j["dt"] = r.dt, j["core"] = r.core, j["blobs_end"] = r.blobs_end;
        j["wall_layer"] = osc_layer, j["sheets_end"] = r.sheets_end;
        j["circulation_residual"] = r.budget_residual, j["seconds"] = r.seconds;
        std::cout << j.dump(2) << "\n";
      } else {
        fmt::print("oscillating cylinder Re {} KC {}: {} seeds, {} panels, {} steps per period, core {:.4g} D, {} blobs at the end, "
                   "circulation residual {:.2g}, {:.1f} s\n",
                   os.re, os.kc, os.seeds, os.panels, os.steps_per_period, r.core, r.blobs_end, r.budget_residual, r.seconds);
        fmt::print("Morison fit: vortex force Cd {:.4f} Cm {:.4f} (its viscous wall term Cd {:.4f} Cm {:.4f}); slope of I* Cd {:.4f} Cm {:.4f}\n",
                   r.morison_cd, r.morison_cm, r.viscous_cd, r.viscous_cm, r.impulse_cd, r.impulse_cm);
        fmt::print("{:>7} {:>9} {:>9} {:>10} {:>9}\n", "t/T", "cd", "cd_std", "cd_impulse", "std");
        for (std::size_t i = 0; i < r.phase.size(); ++i)
          fmt::print("{:7.4f} {:9.4f} {:9.4f} {:10.4f} {:9.4f}\n", r.phase[i], r.cd[i], r.cd_std[i], r.cd_impulse[i], r.cd_impulse_std[i]);
      }
      return 0;
    };
  });

  // ---- plate
  auto* pc = sec->add_subcommand(
      "plate",
      "Flat plate (a bilge keel alone) oscillating normal to itself in fluid at rest by the random vortex method, over a "
      "list of KC at one beta = c^2 / (nu T): Morison Cd and Ca per KC and the log-log slope of Cd over KC.");
  static section::vortex::PlateSpec ps;
  static std::vector<double> kc_list{1, 2, 4, 8, 16, 20};
  static int steps_per_kc = 10, min_steps = 60;
  static bool pjson = false;
  ps.panels = 32;
  pc->add_option("--kc-list", kc_list, "KC values")->capture_default_str();
  pc->add_option("--beta", ps.beta, "Frequency parameter c^2 / (nu T)")->capture_default_str();
  pc->add_option("--panels", ps.panels, "Creation panels (even)")->capture_default_str();
  pc->add_option("--cycles", ps.cycles, "Cycles run")->capture_default_str();
  pc->add_option("--analysis", ps.analysis, "Last cycles fitted")->capture_default_str();
  pc->add_option("--seeds", ps.seeds, "Ensemble size")->capture_default_str();
  pc->add_option("--first-seed", ps.first_seed, "First seed")->capture_default_str();
  pc->add_option("--min-steps", min_steps, "Steps per period at least")->capture_default_str();
  pc->add_option("--steps-per-kc", steps_per_kc, "Steps per period per unit KC (the plate moves chord / this per step)")
      ->capture_default_str();
  pc->add_flag("--json", pjson, "Print JSON (kc, cd, cd_std, ca, slope, parameters)");
  pc->callback([&run] {
    run = [] {
      if (kc_list.empty()) throw InputError("--kc-list", "needs at least one KC");
      if (ps.panels < 8 || ps.panels % 2) throw InputError("--panels", fmt::format("must be even and at least 8, got {}", ps.panels));
      if (min_steps < 8) throw InputError("--min-steps", fmt::format("must be at least 8, got {}", min_steps));
      if (steps_per_kc < 0) throw InputError("--steps-per-kc", fmt::format("must be >= 0, got {}", steps_per_kc));
      std::vector<double> cd, sd, ca, secs;
      double sx = 0, sy = 0, sxx = 0, sxy = 0;
      for (double kc : kc_list) {
        section::vortex::PlateSpec p = ps;
        p.kc = kc;
        p.steps_per_period = std::max(min_steps, static_cast<int>(std::lround(steps_per_kc * kc)));
        const section::vortex::PlateResult r = section::vortex::runOscillatingPlate(p);
        cd.push_back(r.cd_mean), sd.push_back(r.cd_std), ca.push_back(r.ca_mean), secs.push_back(r.seconds);
        const double x = std::log(kc), y = std::log(r.cd_mean);
        sx += x, sy += y, sxx += x * x, sxy += x * y;
      }
      const double n = static_cast<double>(kc_list.size());
      const double slope = kc_list.size() > 1 ? (n * sxy - sx * sy) / (n * sxx - sx * sx) : 0.0;
      if (pjson) {
        nlohmann::json j;
        j["kc"] = kc_list, j["cd"] = cd, j["cd_std"] = sd, j["ca"] = ca, j["seconds"] = secs, j["slope"] = slope;
        j["beta"] = ps.beta, j["panels"] = ps.panels, j["seeds"] = ps.seeds, j["cycles"] = ps.cycles, j["analysis"] = ps.analysis;
        std::cout << j.dump(2) << "\n";
      } else {
        fmt::print("plate, beta {}, {} panels, {} seeds, {} cycles ({} fitted)\n", ps.beta, ps.panels, ps.seeds, ps.cycles, ps.analysis);
        fmt::print("{:>6} {:>9} {:>9} {:>9} {:>8}\n", "KC", "Cd", "Cd_std", "Ca", "s");
        for (std::size_t i = 0; i < kc_list.size(); ++i)
          fmt::print("{:6.3g} {:9.4f} {:9.4f} {:9.4f} {:8.1f}\n", kc_list[i], cd[i], sd[i], ca[i], secs[i]);
        fmt::print("log-log slope of Cd over KC: {:.4f} (Keulegan-Carpenter: -1/3)\n", slope);
      }
      return 0;
    };
  });
}

}  // namespace ssfsrvm::app
