// `ssfsrvm pmm CASE.toml [--set k=v] [--out DIR] [--json]`: a captive PMM test as a ship run (the
// case's [pmm] table, solver/cases/ship_case.hpp) and its derivatives in seed 001's tables'
// non-dimensional form (analysis/pmm.hpp; Yv, Yvdot, Nv, Nvdot or the yaw set, sinkage, trim) beside the measured values of the same
// test (seed 001 Tables 4 and 6). `--matrix [--tests C,D]` runs the case once per condition of seed
// 001's Table 5 (solver/cases/pmm_matrix.hpp) into DIR/<test>/ and writes DIR/pmm_matrix.{csv,md}.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <imgui.h>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <utility>
#include <unistd.h>

#include "app/cli/commands.hpp"
#include "render/image.hpp"
#include "render/offscreen_render.hpp"
#include "render/plot.hpp"
#include "solver/cases/pmm_matrix.hpp"
#include "solver/cases/pmm_reference.hpp"
#include "solver/cases/ship_case.hpp"
#include "solver/common/error.hpp"

namespace ssfsrvm::app {

namespace {

struct PmmCliOptions {
  std::string case_file, out, plot;
  std::vector<std::string> sets, tests;
  bool json = false, matrix = false, quiet = false, reuse = false;
};

PmmCliOptions o;

// The measured values of the same test beside the computed ones, and the error of each.
nlohmann::json compared(const nlohmann::json& pmm, double h_over_t, double u) {
  nlohmann::json out = pmm;
  const bool sway = pmm.value("motion", "") == "pure_sway";
  const cases::PmmReference* r =
      cases::matchPmmReference(h_over_t, u, sway ? analysis::PmmMotion::PureSway : analysis::PmmMotion::PureYaw);
  if (!r) {
    out["measured"] = nullptr;
    return out;
  }
  nlohmann::json m, e;
  auto add = [&](const char* key, const std::optional<double>& v) {
    if (!v) return;
    m[key] = *v;
    if (pmm.contains(key) && pmm[key].is_number() && *v != 0)
      e[key] = 100.0 * (pmm[key].get<double>() - *v) / std::abs(*v);
  };
  add("Yv", r->yv), add("Yvdot", r->yvdot), add("Nv", r->nv), add("Nvdot", r->nvdot);
  add("sinkage", r->sinkage), add("trim", r->trim);
  out["measured"] = {{"test", r->test}, {"source", r->source}, {"values", m}, {"error_percent", e}};
  return out;
}

std::filesystem::path sharedDataDir(const cases::ShipCase& ship) {
  if (!ship.data_dir.empty()) return ship.data_dir;
  const char* env = std::getenv("SSFSRVM_DATA_DIR");
  return env && *env ? std::filesystem::path(env) : std::filesystem::path("../shared/data");
}

void plotStraightRun(const std::filesystem::path& run_dir, const cases::StraightRunComparison& c, const std::string& file);

// A straight run (pmm.motion = "none" with a speed): steady sinkage and trim beside the measured
// MASHCON run of the same h/T and speed.
int reportStraightRun(const cases::ShipCase& ship, const std::filesystem::path& out, const nlohmann::json& summary) {
  if (summary.value("status", "") != "finished") {
    std::cerr << fmt::format("ssfsrvm pmm: the straight run did not finish: {}\n", summary.value("error", summary.value("status", "?")));
    return 1;
  }
  const auto c = cases::compareStraightRun(out, sharedDataDir(ship));
  const auto j = cases::straightRunJson(c);
  std::ofstream(out / "straight_run.json") << j.dump(2) << "\n";
  if (!o.plot.empty()) plotStraightRun(out, c, o.plot);
  if (o.json) {
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << fmt::format("{} (straight run, h/T {:.3g}, u {} m/s): steady window {:.3g} to {:.3g} s\n", c.case_name,
                           c.h_over_t, c.u, c.computed.t0, c.computed.t1);
  std::cout << fmt::format("  computed  sinkage {:+.3f} mm  trim {:+.3f} mm/m   (sinkage + down, trim < 0 by the bow)\n",
                           c.computed.sinkage_mm, c.computed.trim_mm_per_m);
  if (c.measured)
    std::cout << fmt::format("  measured  sinkage {:+.3f} mm  trim {:+.3f} mm/m   ({}, {:.0f} to {:.0f} s)\n  error     "
                             "sinkage {:+.1f} %  trim {:+.1f} %\n",
                             c.measured->sinkage_mm, c.measured->trim_mm_per_m, c.reference->test, c.measured->t0,
                             c.measured->t1, c.sinkage_error_pct.value_or(NAN), c.trim_error_pct.value_or(NAN));
  else
    std::cout << "  no measured straight run at this h/T and speed\n";
  return 0;
}

// ---- Plots (drawn by render/ off screen, the workbench's line plots) ----

struct PointSet {
  std::string label;
  std::vector<double> x, y;  // x non-decreasing
  render::Rgba colour;
  bool hollow = false, dashed = false, markers = true;
};

struct Panel {
  std::string title, x_label, y_label;
  std::vector<PointSet> sets;
  std::optional<std::pair<double, double>> x_range;  // unset: fitted to the data
};

// Panels in a grid of `cols` columns, each set a line through its points with a marker at each.
render::Image drawPanels(const std::vector<Panel>& panels, int cols, int width, int height) {
  render::OffscreenRenderOptions ro;
  ro.ui_scale = 1.f;
  render::OffscreenUi off(width, height, ro);
  const int rows = static_cast<int>((panels.size() + cols - 1) / cols);
  return off.render([&] {
    ImDrawList* dl = ImGui::GetBackgroundDrawList();
    const float pw = static_cast<float>(width) / static_cast<float>(cols), ph = static_cast<float>(height) / static_cast<float>(rows);
    for (std::size_t i = 0; i < panels.size(); ++i) {
      const Panel& p = panels[i];
      const ImVec2 p0(pw * static_cast<float>(i % static_cast<std::size_t>(cols)) + 6, ph * static_cast<float>(i / static_cast<std::size_t>(cols)) + 6);
      const ImVec2 p1(p0.x + pw - 12, p0.y + ph - 12);
      render::LinePlot plot;
      plot.title = p.title, plot.x_label = p.x_label, plot.y_label = p.y_label;
      for (const auto& set : p.sets) {
        render::PlotSeries ser;
        ser.label = set.label, ser.colour = set.colour, ser.dashed = set.dashed;
        for (std::size_t k = 0; k < set.x.size(); ++k)
          ser.x.push_back(static_cast<float>(set.x[k])), ser.y.push_back(static_cast<float>(set.y[k]));
        plot.series.push_back(std::move(ser));
      }
      render::PlotAxisView xv, yv;
      if (p.x_range) xv = {false, p.x_range->first, p.x_range->second};
      const render::PlotFrame f = render::drawLinePlot(dl, p0, p1, plot, xv, yv, off.fonts());
      for (const auto& set : p.sets) {
        if (!set.markers) continue;
        const ImU32 col = ImGui::ColorConvertFloat4ToU32(ImVec4(set.colour.r, set.colour.g, set.colour.b, set.colour.a));
        for (std::size_t k = 0; k < set.x.size(); ++k) {
          if (!std::isfinite(set.y[k])) continue;
          const ImVec2 c(f.sx(set.x[k]), f.sy(set.y[k]));
          if (set.hollow)
            dl->AddCircle(c, 5.f, col, 16, 2.f);
          else
            dl->AddCircleFilled(c, 4.5f, col, 16);
        }
      }
    }
  }, 2);
}

constexpr render::Rgba kOurs{0.10f, 0.30f, 0.75f, 1.f}, kMeasured{0.05f, 0.05f, 0.05f, 1.f},
    kRans{0.80f, 0.15f, 0.10f, 1.f};

// Seed 001's figures against h/T (log10 axis): ours, the measured (EFD) and the paper's RANS values,
// u 0.872 m/s filled markers, u 0.599 m/s (test C) hollow.
void plotMatrix(const std::vector<cases::PmmMatrixRow>& rows, const std::string& file) {
  std::vector<Panel> panels;
  for (const auto& [key, label] : cases::pmmMatrixFigures()) {
    Panel p;
    p.title = label + (key == "sinkage" ? " (heave/L, + up)" : key == "trim" ? " (rad, + bow down)" : "");
    p.x_label = "log10(h/T): 1.2, 1.5, 3, 10 at 0.08, 0.18, 0.48, 1";
    p.y_label = "[-]";
    p.x_range = std::make_pair(0.0, 1.05);
    for (const bool slow : {false, true}) {
      PointSet ours{slow ? "ours, u 0.599" : "ours, u 0.872", {}, {}, kOurs, slow};
      PointSet efd{slow ? "EFD, u 0.599" : "EFD, u 0.872", {}, {}, kMeasured, slow};
      PointSet rans{slow ? "RANS, u 0.599" : "RANS, u 0.872", {}, {}, kRans, slow, true};
      for (const auto& r : rows) {
        if ((r.condition.u < 0.7) != slow) continue;
        const double x = std::log10(r.condition.h_over_t);
        if (r.computed.is_object() && r.computed.contains(key) && r.computed[key].is_number())
          ours.x.push_back(x), ours.y.push_back(r.computed[key].get<double>());
        if (!r.reference) continue;
        const auto& ref = *r.reference;
        const std::optional<double> m = key == "Yv" ? ref.yv : key == "Yvdot" ? ref.yvdot : key == "Nv" ? ref.nv
                                      : key == "Nvdot" ? ref.nvdot : key == "sinkage" ? ref.sinkage : ref.trim;
        const std::optional<double> q = key == "Yv" ? ref.rans.yv : key == "Yvdot" ? ref.rans.yvdot : key == "Nv" ? ref.rans.nv
                                      : key == "Nvdot" ? ref.rans.nvdot : key == "sinkage" ? ref.rans.sinkage : ref.rans.trim;
        if (m) efd.x.push_back(x), efd.y.push_back(*m);
        if (q) rans.x.push_back(x), rans.y.push_back(*q);
      }
      for (PointSet* s : {&ours, &efd, &rans})
        if (!s->x.empty()) p.sets.push_back(*s);
    }
    panels.push_back(std::move(p));
  }
  render::writePng(drawPanels(panels, 3, 1500, 900), file);
}

// A straight run: computed sinkage and trim against time, their steady means over the window, and
// the measured means (the tank record's own window) as dashed lines.
void plotStraightRun(const std::filesystem::path& run_dir, const cases::StraightRunComparison& c, const std::string& file) {
  const auto rec = cases::readShipRunRecord(run_dir);
  std::vector<Panel> panels(2);
  panels[0] = {fmt::format("sinkage at G, {}", c.case_name), "t [s]", "sinkage [mm, + down]", {}, std::nullopt};
  panels[1] = {"trim (z_aft - z_fore) / L", "t [s]", "trim [mm/m, < 0 by the bow]", {}, std::nullopt};
  const double t_end = rec.t.back();
  for (int k = 0; k < 2; ++k) {
    PointSet trace{"computed", rec.t, k == 0 ? rec.sinkage_mm : rec.trim_mm_per_m, kOurs};
    const double mean = k == 0 ? c.computed.sinkage_mm : c.computed.trim_mm_per_m;
    PointSet steady{fmt::format("computed mean {:.0f}-{:.0f} s: {:+.2f}", c.computed.t0, c.computed.t1, mean),
                    {c.computed.t0, c.computed.t1}, {mean, mean}, {0.2f, 0.6f, 0.95f, 1.f}, false, true, false};
    panels[k].sets = {trace, steady};
    if (c.measured) {
      const double m = k == 0 ? c.measured->sinkage_mm : c.measured->trim_mm_per_m;
      panels[k].sets.push_back({fmt::format("measured {} mean ({:.0f}-{:.0f} s of the tank run): {:+.2f}", c.reference->test,
                                            c.measured->t0, c.measured->t1, m),
                                {0.0, t_end}, {m, m}, kMeasured, true, true, false});
    }
  }
  for (auto& p : panels) p.sets[0].markers = false;  // a trace: a line, not a marker per sample
  render::writePng(drawPanels(panels, 2, 1400, 520), file);
}

}  // namespace

void addPmmTestCommand(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("pmm", "Captive PMM test (the case's [pmm] table): derivatives, sinkage and trim "
                                        "beside seed 001's measurements; --matrix runs its Table 5");
  cmd->add_option("case", o.case_file, "Case file (TOML) with pmm.motion = sway or yaw")->required()->check(CLI::ExistingFile);
  cmd->add_option("--set", o.sets, "key=value (after the case file). Repeatable")->allow_extra_args(false);
  cmd->add_option("--out", o.out, "Output directory: traces.csv and summary.json (with --matrix: DIR/<test>/ and "
                                  "DIR/pmm_matrix.{csv,md})");
  cmd->add_flag("--json", o.json, "Print the result as JSON");
  cmd->add_flag("--matrix", o.matrix, "Run seed 001 Table 5's conditions (speed, h/T, y_max, period) with this case");
  cmd->add_option("--tests", o.tests, "With --matrix: only these tests (C, D, E, F, G)")->delimiter(',');
  cmd->add_flag("--quiet", o.quiet, "No progress on stderr");
  cmd->add_flag("--reuse", o.reuse, "A run (with --matrix: a test) whose summary.json in the output directory finished "
                                     "with the same parameters is read, not run again");
  cmd->add_option("--plot", o.plot, "PNG: with --matrix the figures against h/T beside seed 001's EFD and RANS; for a "
                                    "straight run sinkage and trim against time beside the measured means");
  cmd->callback([&run] { run = [] {
    if (o.matrix) {
      if (o.out.empty()) throw InputError("--out", "--matrix needs an output directory");
      cases::PmmMatrixSpec spec;
      spec.case_file = o.case_file;
      spec.sets = o.sets;
      spec.tests = o.tests;
      spec.out = o.out;
      spec.reuse = o.reuse;
      std::ostringstream sink;
      const auto rows = cases::runPmmMatrix(spec, o.quiet ? static_cast<std::ostream&>(sink) : std::cerr);
      int failed = 0;
      for (const auto& r : rows) failed += r.status == "finished" ? 0 : 1;
      if (!o.plot.empty()) plotMatrix(rows, o.plot);
      if (o.json) {
        nlohmann::json j = nlohmann::json::array();
        for (const auto& r : rows)
          j.push_back({{"test", r.condition.test}, {"h_over_t", r.condition.h_over_t}, {"status", r.status},
                       {"pmm", compared(r.computed, r.condition.h_over_t, r.condition.u)}});
        std::cout << j.dump(2) << "\n";
      } else {
        std::cout << cases::pmmMatrixMarkdown(rows);
        std::cout << fmt::format("wrote {}/pmm_matrix.csv and pmm_matrix.md: {} tests, {} not finished\n", o.out,
                                 rows.size(), failed);
      }
      return failed ? 1 : 0;
    }
    cases::ShipCase ship;
    cases::ParamTable table;
    cases::declareShipCase(table, ship);
    table.loadFile(o.case_file);
    for (const auto& s : o.sets) table.assign(s);
    cases::recordParameters(table, ship);
    const bool straight = ship.pmm_motion == "none";
    if (!straight && !o.plot.empty())
      throw InputError("--plot", "plots are made for --matrix or for a straight run (pmm.motion = \"none\" with a speed)");
    if (straight && !(ship.speed > 0))
      throw InputError(o.case_file, "not a PMM case: set pmm.motion = \"sway\" or \"yaw\" (and pmm.y_max, pmm.period), "
                                    "or a speed (motion.speed > 0) for a straight run");
    // The summary carries the analysis: without --out the run goes to a scratch directory.
    const std::filesystem::path out =
        o.out.empty() ? std::filesystem::temp_directory_path() / fmt::format("ssfsrvm_pmm_{}", ::getpid())
                      : std::filesystem::path(o.out);
    if (o.out.empty() && !o.quiet) std::cerr << "ssfsrvm pmm: traces and summary in " << out.string() << "\n";
    if (o.reuse && !o.out.empty() && cases::sameFinishedRun(out / "summary.json", ship, !straight)) {
      if (!o.quiet) std::cerr << "ssfsrvm pmm: " << (out / "summary.json").string() << " has this run (same parameters)\n";
    } else {
      auto sim = cases::makeShipRun(ship, out);
      if (straight) cases::straightRunWindow(sim->snapshot().hull_length, ship.speed, ship.t_end);  // long enough?
      long n = 0;
      while (!sim->finished()) {
        sim->step();
        if (!o.quiet && ++n % 200 == 0) std::cerr << sim->snapshot().status << "\n";
      }
    }
    std::ifstream in(out / "summary.json");
    const auto j = nlohmann::json::parse(in);
    if (straight) return reportStraightRun(ship, out, j);
    const double h_over_t = ship.depth > 0 && ship.condition.draft ? ship.depth / *ship.condition.draft : 0;
    const nlohmann::json r = compared(j.value("pmm", nlohmann::json::object()), h_over_t, ship.speed);
    if (o.json) {
      std::cout << r.dump(2) << "\n";
    } else {
      std::cout << fmt::format("{} ({}): status {}\n", ship.name, r.value("motion", "?"), j.value("status", "?"));
      for (const auto& [key, label] : cases::pmmMatrixFigures())
        if (r.contains(key) && r[key].is_number())
          std::cout << fmt::format("  {:<9} {:+.5g}\n", label, r[key].get<double>());
      if (r["measured"].is_object())
        std::cout << fmt::format("  measured (test {}, {}): {}\n  error %: {}\n", r["measured"]["test"].get<std::string>(),
                                 r["measured"]["source"].get<std::string>(), r["measured"]["values"].dump(),
                                 r["measured"]["error_percent"].dump());
    }
    return j.value("status", "") == "finished" ? 0 : 1;
  }; });
}

}  // namespace ssfsrvm::app
