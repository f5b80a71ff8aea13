// `ssfsrvm analyze decay FILE`: roll-decay analysis of a measured or computed record
// (solver/analysis/decay.hpp): period, log decrement per half cycle, equivalent linear damping
// against amplitude, and B1, B2 (per unit inertia; dimensional and as Ikeda's B_hat when the
// ship's volume, GM and beam are given).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <fmt/format.h>
#include <iostream>
#include <optional>

#include "app/cli/commands.hpp"
#include "solver/analysis/csv.hpp"
#include "solver/analysis/decay.hpp"
#include "solver/analysis/pmm.hpp"
#include "solver/common/error.hpp"

namespace ssfsrvm::app {

namespace {

struct DecayCliOptions {
  std::string file, time_column = "time", roll_column = "phi", roll_unit = "rad", method;
  std::optional<double> t_start, t_end, volume, gm, beam;
  double rho = 1000.0, g = 9.81, min_amplitude_deg = 0;
  int cycles = 0;
  bool json = false;
  std::string compare;  // a run or ensemble directory (its summary.json)
};

// The measured record against a computed run or ensemble: per figure, the measured value, the
// computed mean and band, and whether the measurement lies inside it. A single run has no band; an
// ensemble of a deterministic case has a zero-width one (both say so rather than "outside").
nlohmann::json compareWithRun(const analysis::DecayResult& measured, const std::string& dir) {
  using nlohmann::json;
  const auto file = std::filesystem::path(dir) / "summary.json";
  std::ifstream in(file);
  if (!in) throw InputError("--compare", fmt::format("no {} (give a run or ensemble output directory)", file.string()));
  json s;
  try {
    s = json::parse(in);
  } catch (const std::exception& e) {
    throw InputError(file.string(), std::string("not a summary: ") + e.what());
  }
  if (!s.contains("decay") || !s["decay"].is_object() || s["decay"].contains("error"))
    throw InputError(file.string(), "its run has no decay analysis to compare with");
  const bool ensemble = s.contains("ensemble");
  const bool seed_dependent = ensemble && s["ensemble"].value("seed_dependent", false);
  const json m = analysis::decayJson(measured);
  json rows = json::array();
  for (const char* key : {"natural_period_s", "period_s", "zeta_mean", "p1_1_s", "p2", "B1_hat", "B2_hat"}) {
    if (!m.contains(key) || !m[key].is_number() || !s["decay"].contains(key)) continue;
    const double mv = m[key].get<double>();
    json row = {{"figure", key}, {"measured", mv}};
    const json& c = s["decay"][key];
    if (ensemble && c.is_object()) {
      row["mean"] = c["mean"];
      row["low"] = c["low"];
      row["high"] = c["high"];
      row["n_seeds"] = c["n_seeds"];
      if (!c["low"].is_number() || !c["high"].is_number()) {
        row["verdict"] = "no band (one seed)";
      } else {
        const bool inside = mv >= c["low"].get<double>() && mv <= c["high"].get<double>();
        row["inside"] = inside;
        row["verdict"] = inside ? "inside" : seed_dependent ? "outside" : "outside (zero-width band: deterministic run)";
      }
    } else if (c.is_number()) {
      row["mean"] = c;
      row["verdict"] = "no band (a single run; run --seeds N for one)";
    } else {
      continue;
    }
    rows.push_back(row);
  }
  return {{"against", file.string()},
          {"kind", ensemble ? "ensemble" : "single run"},
          {"band", ensemble ? s["ensemble"].value("band", "") : "none"},
          {"measured_method", analysis::decayMethodName(measured.method)},
          {"rows", rows}};
}

// The decay method of the figures a run or ensemble directory reports: an ensemble's are by the record
// fit (ensemble_run.hpp), a single run's by the envelope (its summary says so).
analysis::DecayMethod runDecayMethod(const std::string& dir) {
  std::ifstream in(std::filesystem::path(dir) / "summary.json");
  if (!in) return analysis::DecayMethod::Envelope;
  try {
    const auto s = nlohmann::json::parse(in);
    if (s.contains("ensemble")) return analysis::DecayMethod::RecordFit;
    if (s.contains("decay") && s["decay"].is_object() && s["decay"].contains("method"))
      return analysis::decayMethodFromName(s["decay"]["method"].get<std::string>(), dir);
  } catch (const std::exception&) {
  }
  return analysis::DecayMethod::Envelope;
}

// The ship of a run's summary (hull volume, GM, waterline beam), for the measured B_hat.
std::optional<analysis::ShipParticulars> runParticulars(const std::string& dir, double rho, double g) {
  std::ifstream in(std::filesystem::path(dir) / "summary.json");
  if (!in) return std::nullopt;
  try {
    const auto s = nlohmann::json::parse(in);
    const auto& h = s.at("hull");
    return analysis::ShipParticulars{h.at("volume_m3").get<double>(), h.at("gm_m").get<double>(),
                                     h.at("waterline_beam_m").get<double>(), rho, g};
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

void printComparison(const nlohmann::json& c) {
  auto cell = [](const nlohmann::json& v) { return v.is_number() ? fmt::format("{:.5g}", v.get<double>()) : std::string("-"); };
  fmt::print("\ncomparison with {} ({}; measured record analysed by {})\n", c["against"].get<std::string>(),
             c["kind"].get<std::string>(), c["measured_method"].get<std::string>());
  fmt::print("{:<17} {:>11} {:>11} {:>11} {:>11}  {}\n", "figure", "measured", "computed", "low", "high", "measured in band?");
  for (const auto& r : c["rows"])
    fmt::print("{:<17} {:>11} {:>11} {:>11} {:>11}  {}\n", r["figure"].get<std::string>(), cell(r["measured"]),
               cell(r["mean"]), cell(r.value("low", nlohmann::json())), cell(r.value("high", nlohmann::json())),
               r["verdict"].get<std::string>());
}

void printDecay(const analysis::DecayResult& r) {
  constexpr double deg = 180.0 / M_PI;
  fmt::print("period (mean, damped)  {:10.5f} s   natural {:.5f} s\n", r.period, 2 * M_PI / r.omega0);
  fmt::print("offset                 {:10.4f} deg  noise {:.4f} deg  min amplitude {:.3f} deg\n", r.offset * deg,
             r.noise * deg, r.min_amplitude * deg);
  fmt::print("extrema used           {:10}\n", r.extrema.size());
  fmt::print("method                 {:>10}", analysis::decayMethodName(r.method));
  if (r.fit_rms) fmt::print("   fit RMS {:.4g} deg over {} samples", *r.fit_rms * deg, r.fit_samples);
  fmt::print("\n");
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

struct PmmCliOptions {
  std::string file, time_column = "t", force_column = "Y", moment_column = "N", heave_column, pitch_column;
  analysis::PmmTest test;
  bool yaw = false, json = false;
};

void addPmmCommand(CLI::App& analyze, Runner& run) {
  auto* cmd = analyze.add_subcommand(
      "pmm",
      "Hydrodynamic derivatives of a pure-sway (or --yaw: pure-yaw) PMM record by first-harmonic analysis over "
      "whole periods, non-dimensional as seed 001's tables (forces over 0.5 rho u^2 Lpp T, analysis/pmm.hpp; the section "
      "4.1 form over Lpp^2 beside it in --json); mean sinkage and trim when their columns are given");
  static PmmCliOptions o;
  cmd->add_option("file", o.file, "Record (CSV): time, sway force Y (N, +port), yaw moment N (N m, +bow to port)")
      ->required();
  cmd->add_option("--time-column", o.time_column, "Time column (s)")->capture_default_str();
  cmd->add_option("--force-column", o.force_column, "Sway force column (N)")->capture_default_str();
  cmd->add_option("--moment-column", o.moment_column, "Yaw moment column (N m)")->capture_default_str();
  cmd->add_option("--heave-column", o.heave_column, "Heave column (m, +up), for the mean sinkage");
  cmd->add_option("--pitch-column", o.pitch_column, "Pitch column (rad, +bow down), for the mean trim");
  cmd->add_option("--u", o.test.u, "Carriage speed (m/s)")->required()->check(CLI::PositiveNumber);
  cmd->add_option("--ymax", o.test.y_max, "Sway amplitude (m)")->required()->check(CLI::PositiveNumber);
  cmd->add_option("--period", o.test.period, "Motion period (s)")->required()->check(CLI::PositiveNumber);
  cmd->add_option("--lpp", o.test.lpp, "Length between perpendiculars (m)")->required()->check(CLI::PositiveNumber);
  cmd->add_option("--draft", o.test.draft, "Draft T of the non-dimensional forms (m)")->required()->check(CLI::PositiveNumber);
  cmd->add_option("--rho", o.test.rho, "Water density (kg/m^3)")->capture_default_str();
  cmd->add_option("--t-start", o.test.t_start, "Start of the analysis window (s)")->capture_default_str();
  cmd->add_option("--t-end", o.test.t_end, "End of the analysis window (s); default: the end of the record");
  cmd->add_flag("--yaw", o.yaw, "Pure yaw (heading along the path): gives Yr, Yrdot, Nr, Nrdot");
  cmd->add_flag("--json", o.json, "Print JSON: Yv, Yvdot, Nv, Nvdot (or Yr...), sinkage, trim, Y_mean, N_mean, periods");
  cmd->callback([&run] {
    run = [] {
      o.test.motion = o.yaw ? analysis::PmmMotion::PureYaw : analysis::PmmMotion::PureSway;
      const analysis::Table table = analysis::readTable(o.file);
      analysis::PmmRecord rec;
      rec.t = table.numbers(o.time_column);
      rec.sway_force = table.numbers(o.force_column);
      rec.yaw_moment = table.numbers(o.moment_column);
      if (!o.heave_column.empty()) rec.heave = table.numbers(o.heave_column);
      if (!o.pitch_column.empty()) rec.pitch = table.numbers(o.pitch_column);
      const analysis::PmmResult r = analysis::analysePmm(o.test, rec);
      auto j = analysis::pmmJson(o.test, r);
      j["file"] = o.file;
      if (o.json) {
        std::cout << j.dump(2) << "\n";
        return 0;
      }
      const bool sway = !o.yaw;
      fmt::print("record   {}\nwindow   {:.3f} .. {:.3f} s ({} periods)\n", o.file, r.y_fit.t0, r.y_fit.t1, r.y_fit.periods);
      fmt::print("{:<7}{:12.5f}\n{:<7}{:12.5f}\n{:<7}{:12.5f}\n{:<7}{:12.5f}\n", sway ? "Yv" : "Yr", r.y_rate,
                 sway ? "Yvdot" : "Yrdot", r.y_acc, sway ? "Nv" : "Nr", r.n_rate, sway ? "Nvdot" : "Nrdot", r.n_acc);
      if (r.sinkage) fmt::print("sinkage{:12.6f}  (mean heave / Lpp, + up)\n", *r.sinkage);
      if (r.trim) fmt::print("trim   {:12.6f}  (mean pitch, rad, + bow down)\n", *r.trim);
      return 0;
    };
  });
}

}  // namespace

void addAnalyzeCommand(CLI::App& app, Runner& run) {
  auto* analyze = app.add_subcommand("analyze", "Analyse records (roll decays, PMM tests)");
  addPmmCommand(*analyze, run);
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
  cmd->add_option("--method", o.method,
                  "How p1, p2 and omega0 are found: envelope (of the refined extrema; default) or record_fit (the "
                  "decay model fitted to every sample: unbiased under noise). With --compare: default the compared "
                  "run's (an ensemble's: record_fit)")
      ->check(CLI::IsMember({"envelope", "record_fit"}));
  cmd->add_option("--compare", o.compare,
                  "Run or ensemble directory (ssfsrvm run --out DIR [--seeds N]): a table of the measured and computed "
                  "figures and whether the measurement lies inside the computed band; without --volume/--gm/--beam "
                  "the run's hull particulars give the measured B_hat");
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
      opt.method = !o.method.empty()      ? analysis::decayMethodFromName(o.method, "--method")
                   : !o.compare.empty() ? runDecayMethod(o.compare)
                                        : analysis::DecayMethod::Envelope;
      std::optional<analysis::ShipParticulars> ship;
      if (given == 3) ship = analysis::ShipParticulars{*o.volume, *o.gm, *o.beam, o.rho, o.g};
      if (!ship && !o.compare.empty()) ship = runParticulars(o.compare, o.rho, o.g);
      const analysis::DecayResult r = analysis::analyseDecay(rec, opt, ship);
      const nlohmann::json comparison = o.compare.empty() ? nlohmann::json() : compareWithRun(r, o.compare);
      if (o.json) {
        auto j = analysis::decayJson(r);
        j["file"] = o.file;
        if (!comparison.is_null()) j["comparison"] = comparison;
        std::cout << j.dump(2) << "\n";
      } else {
        fmt::print("record                 {}\n", o.file);
        printDecay(r);
        if (!comparison.is_null()) printComparison(comparison);
      }
      return 0;
    };
  });
}

}  // namespace ssfsrvm::app
