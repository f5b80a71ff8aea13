// `ssfsrvm analyze decay FILE`: roll-decay analysis of a measured or computed record
// (solver/analysis/decay.hpp): period, log decrement per half cycle, equivalent linear damping
// against amplitude, and B1, B2 (per unit inertia; dimensional and as Ikeda's B_hat when the
// ship's volume, GM and beam are given).
#include <cmath>
#include <fmt/format.h>
#include <iostream>
#include <optional>

#include "app/cli/commands.hpp"
#include "solver/analysis/decay.hpp"
#include "solver/common/error.hpp"

namespace ssfsrvm::app {

namespace {

struct DecayCliOptions {
  std::string file, time_column = "time", roll_column = "phi", roll_unit = "rad";
  std::optional<double> t_start, t_end, volume, gm, beam;
  double rho = 1000.0, g = 9.81, min_amplitude_deg = 0;
  int cycles = 0;
  bool json = false;
};

void printDecay(const analysis::DecayResult& r) {
  constexpr double deg = 180.0 / M_PI;
  fmt::print("period (mean, damped)  {:10.5f} s   natural {:.5f} s\n", r.period, 2 * M_PI / r.omega0);
  fmt::print("offset                 {:10.4f} deg  noise {:.4f} deg  min amplitude {:.3f} deg\n", r.offset * deg,
             r.noise * deg, r.min_amplitude * deg);
  fmt::print("extrema used           {:10}\n", r.extrema.size());
  fmt::print("p1 = B1/(I+A)          {:10.5g} 1/s\n", r.p1);
  fmt::print("p2 = B2/(I+A)          {:10.5g}\n", r.p2);
  if (r.b1) {
    fmt::print("I + A                  {:10.5g} kg m^2\n", *r.inertia);
    fmt::print("B1                     {:10.5g} N m s      B1_hat {:.5g}\n", *r.b1, *r.b1_hat);
    fmt::print("B2                     {:10.5g} N m s^2    B2_hat {:.5g}\n", *r.b2, *r.b2_hat);
  }
  fmt::print("\n{:>9} {:>10} {:>10} {:>9} {:>9} {:>10}\n", "t_s", "ampl_deg", "log_decr", "zeta", "period_s",
             r.b1 ? "B_eq_hat" : "p_eq_1_s");
  for (const auto& s : r.half_cycles)
    fmt::print("{:9.3f} {:10.4f} {:10.5f} {:9.5f} {:9.4f} {:10.5g}\n", s.t, s.amplitude * deg, s.log_decrement, s.zeta,
               s.period, s.b_eq_hat ? *s.b_eq_hat : s.p_eq);
}

}  // namespace

void addAnalyzeCommand(CLI::App& app, Runner& run) {
  auto* analyze = app.add_subcommand("analyze", "Analyse records (roll decays)");
  analyze->require_subcommand(1);
  auto* cmd = analyze->add_subcommand(
      "decay",
      "Roll-decay analysis of a CSV record (header row; comma, semicolon or white-space separated): mean period, "
      "log decrement per half cycle, equivalent linear damping ratio against mean amplitude, and B1, B2 of "
      "(I+A) phi'' + B1 phi' + B2 phi'|phi'| + C phi = 0 fitted to B_eq = B1 + 8/(3 pi) omega phi_a B2");
  static DecayCliOptions o;
  cmd->add_option("file", o.file, "Record (CSV)")->required();
  cmd->add_option("--time-column", o.time_column, "Name of the time column (s)")->capture_default_str();
  cmd->add_option("--roll-column", o.roll_column, "Name of the roll column")->capture_default_str();
  cmd->add_option("--roll-unit", o.roll_unit, "Unit of the roll column: rad or deg")
      ->check(CLI::IsMember({"rad", "deg"}))
      ->capture_default_str();
  cmd->add_option("--t-start", o.t_start, "Analyse from this time (s); default: from the largest roll");
  cmd->add_option("--t-end", o.t_end, "Analyse up to this time (s)");
  cmd->add_option("--cycles", o.cycles, "Use only the first N full cycles (default: all above the minimum amplitude)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--min-amplitude", o.min_amplitude_deg,
                  "Stop at the first extremum below this amplitude (deg); default 10 % of the largest");
  cmd->add_option("--volume", o.volume, "Displaced volume (m^3), for dimensional B1, B2 and B_hat");
  cmd->add_option("--gm", o.gm, "Transverse metacentric height (m)");
  cmd->add_option("--beam", o.beam, "Beam (m)");
  cmd->add_option("--rho", o.rho, "Water density (kg/m^3)")->capture_default_str();
  cmd->add_option("--g", o.g, "Gravity (m/s^2)")->capture_default_str();
  cmd->add_flag("--json", o.json,
                "Print JSON: period_s, log_decrement (per half cycle), amplitude_deg, zeta, B_eq_hat, half_cycles, "
                "cycles, p1_1_s, p2, B1_Nms, B2_Nms2, B1_hat, B2_hat, ...");
  cmd->callback([&run] {
    run = [] {
      const int given = (o.volume ? 1 : 0) + (o.gm ? 1 : 0) + (o.beam ? 1 : 0);
      if (given != 0 && given != 3) throw InputError("analyze decay", "give --volume, --gm and --beam together");
      const analysis::DecayRecord rec = analysis::readDecayRecord(o.file, o.time_column, o.roll_column,
                                                                  o.roll_unit == "deg" ? M_PI / 180.0 : 1.0);
      analysis::DecayOptions opt;
      opt.t_start = o.t_start;
      opt.t_end = o.t_end;
      opt.cycles = o.cycles;
      opt.min_amplitude = o.min_amplitude_deg * M_PI / 180.0;
      std::optional<analysis::ShipParticulars> ship;
      if (given == 3) ship = analysis::ShipParticulars{*o.volume, *o.gm, *o.beam, o.rho, o.g};
      const analysis::DecayResult r = analysis::analyseDecay(rec, opt, ship);
      if (o.json) {
        auto j = analysis::decayJson(r);
        j["file"] = o.file;
        std::cout << j.dump(2) << "\n";
      } else {
        fmt::print("record                 {}\n", o.file);
        printDecay(r);
      }
      return 0;
    };
  });
}

}  // namespace ssfsrvm::app
