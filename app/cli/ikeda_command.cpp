// `ssfsrvm ikeda [CASE.toml] --amplitude DEG ...`: Ikeda's component roll damping of a hull from its
// own stations (solver/analysis/ikeda.hpp): friction, eddy, lift, wave and bilge-keel components as
// B44 [N m s] and B_hat, the total and the equivalent linear damping ratio; --sweep gives B1, B2.
#include <cmath>
#include <fmt/format.h>
#include <iostream>
#include <optional>
#include <fstream>
#include <sstream>

#include "app/cli/commands.hpp"
#include "app/cli/hull_options.hpp"
#include "solver/analysis/ikeda.hpp"
#include "solver/analysis/roll_model.hpp"
#include "solver/common/error.hpp"
#include "solver/geometry/hydrostatics.hpp"

namespace ssfsrvm::app {

namespace {

struct IkedaCliOptions {
  std::optional<double> amplitude_deg, period, omega, kxx, lpp;
  double speed = 0, nu = 1.14e-6, g = 9.81;
  int stations = 41;
  std::string sweep, wave = "strip", decay_out;
  double decay_phi0_deg = 10, decay_t_end = 0;
  bool json = false;
};

// Roll amplitudes of the sweep: a:step:b in degrees, all positive.
std::vector<double> parseSweep(const std::string& spec) {
  const std::vector<double> out = parseAngles(spec, "--sweep");
  if (spec.find(':') == std::string::npos || out.empty() || !(out.front() > 0))
    throw InputError("--sweep", fmt::format("'{}' is not a range a:step:b (deg, a > 0)", spec));
  return out;
}

void printComponents(const analysis::IkedaHull& h, const analysis::IkedaCondition& c, const analysis::IkedaComponents& b) {
  auto row = [&](const char* name, double v) {
    fmt::print("  {:<22} {:14.6g} N m s   B_hat {:.6f}\n", name, v, analysis::bHat(h, v));
  };
  fmt::print("amplitude {:.3f} deg, omega {:.5f} rad/s (T {:.4f} s), speed {:.4f} m/s (Fn {:.4f})\n",
             c.amplitude * 180 / M_PI, c.omega, 2 * M_PI / c.omega, c.speed, c.speed / std::sqrt(h.g * h.lpp));
  row("friction", b.friction);
  row("eddy", b.eddy);
  row("lift", b.lift);
  row("wave", b.wave);
  row("bilge keel normal", b.bk_normal);
  row("bilge keel hull", b.bk_hull);
  row("total", b.total());
  fmt::print("  equivalent damping ratio zeta {:.5f}\n", analysis::dampingRatio(h, b.total(), c.omega));
}

}  // namespace

void addIkedaCommand(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand(
      "ikeda",
      "Ikeda's component roll damping from the hull's own stations: friction (Kato, speed factor), eddy (Lewis "
      "sections), lift, wave (the stations' 2-D radiation, or the Kawahara-Maekawa-Ikeda fit, with Ikeda's speed factor), bilge keels (normal force, hull "
      "pressure). Needs the draft (or mass) and KG; OG = draft - KG (G below the waterline positive)");
  static HullOptions hull;
  static ConditionOptions cond;
  static IkedaCliOptions o;
  addCaseFile(*cmd, hull, cond);
  addHullOptions(*cmd, hull);
  addConditionOptions(*cmd, cond);
  cmd->add_option("--amplitude", o.amplitude_deg, "Roll amplitude (deg)");
  auto* per = cmd->add_option("--period", o.period, "Roll period (s)");
  cmd->add_option("--omega", o.omega, "Roll frequency (rad/s)")->excludes(per);
  cmd->add_option("--kxx", o.kxx,
                  "Roll radius of gyration incl. added inertia (m) for the default frequency sqrt(g GM)/kxx; "
                  "default 0.4 B");
  cmd->add_option("--speed", o.speed, "Ship speed (m/s)")->capture_default_str();
  cmd->add_option("--sweep", o.sweep, "Amplitudes a:step:b (deg): B44 over amplitude and the fit B1, B2");
  cmd->add_option("--wave", o.wave,
                  "Zero-speed wave model: strip (the stations' 2-D roll radiation about G) or kmi (the "
                  "Kawahara-Maekawa-Ikeda fit)")
      ->check(CLI::IsMember({"strip", "kmi"}))
      ->capture_default_str();
  cmd->add_option("--decay-out", o.decay_out,
                  "With --sweep: write the decay (t_s, roll_deg) that Ikeda's B1, B2 predict from a release at "
                  "--phi0, for overlay on simulated and measured decays (I + A = C / omega^2)");
  cmd->add_option("--phi0", o.decay_phi0_deg, "Release angle of the predicted decay (deg)")->capture_default_str();
  cmd->add_option("--decay-t-end", o.decay_t_end, "Length of the predicted decay (s); default 10 periods");
  cmd->add_option("--lpp", o.lpp, "Length between perpendiculars (m); default: the waterline length");
  cmd->add_option("--nu", o.nu, "Kinematic viscosity (m^2/s)")->capture_default_str();
  cmd->add_option("--g", o.g, "Gravity (m/s^2)")->capture_default_str();
  cmd->add_option("--ikeda-stations", o.stations, "Number of stations of the strip sums")
      ->check(CLI::Range(5, 1000))
      ->capture_default_str();
  cmd->add_flag("--json", o.json,
                "Print JSON: components.{friction,eddy,lift,wave,bilge_keel_normal,bilge_keel_hull}.{B44_Nms,B_hat}, "
                "total, zeta, hull, (sweep, B1_Nms, B2_Nms2)");
  addSetOption(*cmd, hull, cond);
  cmd->callback([&run] {
    run = [] {
      const ResolvedHull r = resolveHull(hull, cond);
      if (!r.condition.kg) throw InputError("ikeda", "give --kg (the roll axis is taken through G)");
      double draft = 0;
      if (r.condition.draft) {
        draft = *r.condition.draft;
      } else if (r.condition.mass) {
        const geometry::HydrostaticModel model(r.loaded.mesh);
        const auto box = r.loaded.mesh.bounds();
        geometry::FloatingPosition start{0.5 * (box.lo.z() + box.hi.z()), 0, 0, 0.5 * (box.lo.x() + box.hi.x())};
        draft = geometry::draftForVolume(model, *r.condition.mass / r.condition.rho, start);
      } else {
        throw InputError("ikeda", "give --draft or --mass");
      }
      if (std::abs(r.condition.heel) > 0 || std::abs(r.condition.trim) > 0)
        std::cerr << "warning: ikeda: heel and trim are ignored (upright, even keel)\n";
      analysis::IkedaHull h = analysis::ikedaHullFromMesh(r.loaded.mesh, draft, *r.condition.kg, r.keels,
                                                                o.stations, o.lpp.value_or(0), r.condition.rho,
                                                                o.nu, o.g);
      h.wave_model = o.wave == "kmi" ? analysis::WaveModel::KawaharaFit : analysis::WaveModel::Strip2D;
      for (const auto& w : h.warnings) std::cerr << "warning: " << w << "\n";
      if (!(h.gm > 0)) throw InputError("ikeda", fmt::format("GM = {:.4f} m is not positive", h.gm));
      double omega = 0;
      if (o.omega) omega = *o.omega;
      else if (o.period) omega = 2 * M_PI / *o.period;
      else omega = std::sqrt(o.g * h.gm) / o.kxx.value_or(0.4 * h.beam);
      if (!(omega > 0)) throw InputError("ikeda", "the roll frequency must be positive");
      if (!o.amplitude_deg && o.sweep.empty()) throw InputError("ikeda", "give --amplitude DEG or --sweep a:step:b");
      const std::vector<double> sweep = o.sweep.empty() ? std::vector<double>{} : parseSweep(o.sweep);  // check first
      if (!o.decay_out.empty() && o.sweep.empty())
        throw InputError("--decay-out", "needs --sweep a:step:b (the predicted decay uses B1 and B2)");
      nlohmann::json j;
      if (o.amplitude_deg) {
        const analysis::IkedaCondition c{*o.amplitude_deg * M_PI / 180.0, omega, o.speed};
        const analysis::IkedaComponents b = analysis::ikedaDamping(h, c);
        if (o.json) j = analysis::ikedaJson(h, c, b);
        else printComponents(h, c, b);
      }
      std::optional<analysis::IkedaSweep> swept;
      if (!o.sweep.empty()) swept = analysis::ikedaSweep(h, omega, o.speed, sweep);
      if (swept) {
        const analysis::IkedaSweep& s = *swept;
        if (o.json) {
          nlohmann::json a = nlohmann::json::array();
          for (std::size_t k = 0; k < s.amplitude.size(); ++k) {
            const double t = s.components[k].total();
            a.push_back({{"amplitude_deg", s.amplitude[k] * 180 / M_PI},
                         {"B44_Nms", t},
                         {"B_hat", analysis::bHat(h, t)},
                         {"zeta", analysis::dampingRatio(h, t, omega)},
                         {"eddy_Nms", s.components[k].eddy},
                         {"friction_Nms", s.components[k].friction},
                         {"wave_Nms", s.components[k].wave},
                         {"lift_Nms", s.components[k].lift},
                         {"bilge_keel_Nms", s.components[k].bk_normal + s.components[k].bk_hull}});
          }
          const double root = std::sqrt(h.beam / (2 * h.g)), scale = h.rho * h.volume * h.beam * h.beam;
          j["sweep"] = a;
          j["B1_Nms"] = s.b1;
          j["B2_Nms2"] = s.b2;
          j["B1_hat"] = s.b1 / scale * root;
          j["B2_hat"] = s.b2 / scale;
          j["omega_rad_s"] = omega;
          if (!o.amplitude_deg) j["hull"] = analysis::ikedaJson(h, {s.amplitude.front(), omega, o.speed}, s.components.front())["hull"];
        } else {
          fmt::print("\n{:>10} {:>14} {:>10} {:>9}\n", "ampl_deg", "B44_Nms", "B_hat", "zeta");
          for (std::size_t k = 0; k < s.amplitude.size(); ++k) {
            const double t = s.components[k].total();
            fmt::print("{:10.3f} {:14.6g} {:10.6f} {:9.5f}\n", s.amplitude[k] * 180 / M_PI, t, analysis::bHat(h, t),
                       analysis::dampingRatio(h, t, omega));
          }
          fmt::print("B_eq = B1 + 8/(3 pi) omega phi_a B2:  B1 {:.6g} N m s, B2 {:.6g} N m s^2\n", s.b1, s.b2);
        }
      }
      if (!o.decay_out.empty()) {
        const analysis::IkedaSweep& s = *swept;
        const double c = h.rho * h.g * h.volume * h.gm;
        const analysis::RollModel m{c / (omega * omega), s.b1, std::max(s.b2, 0.0), c};
        const double t_end = o.decay_t_end > 0 ? o.decay_t_end : 10 * 2 * M_PI / omega;
        const analysis::RollTrace tr = analysis::predictDecay(m, o.decay_phi0_deg * M_PI / 180, t_end, 2 * M_PI / omega / 100);
        std::ofstream f(o.decay_out);
        if (!f) throw InputError(o.decay_out, "cannot write the predicted decay");
        f << "# Roll decay predicted by Ikeda's B1 " << s.b1 << " N m s, B2 " << s.b2 << " N m s^2, I + A " << m.inertia
          << " kg m^2, C " << c << " N m\nt_s,roll_deg\n";
        for (std::size_t k = 0; k < tr.t.size(); ++k) f << fmt::format("{:.5f},{:.6f}\n", tr.t[k], tr.phi[k] * 180 / M_PI);
        if (!o.json) fmt::print("wrote {}\n", o.decay_out);
      }
      if (o.json) std::cout << j.dump(2) << "\n";
      return 0;
    };
  });
}

}  // namespace ssfsrvm::app
