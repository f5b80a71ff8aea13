// The results panel: its numbers are the analysers' (decay.hpp on the run's trace, ikeda.hpp on
// the case's hull) on fixed inputs; the decay is re-analysed by cycles, not per frame; and the
// panel drawn off screen from fixed data matches its reference image.
#include "app/workbench/results.hpp"
#include "app/workbench/pmm_panel.hpp"
#include "solver/analysis/csv.hpp"
#include "app/workbench/run_case.hpp"
#include "app/workbench/synthetic_run.hpp"
#include "app/workbench/workbench_ui.hpp"
#include "app/cli/hull_options.hpp"
#include "render/image.hpp"
#include "render/offscreen_render.hpp"
#include "solver/cases/ensemble_run.hpp"
#include "solver/cases/hull_report.hpp"
#include "solver/common/error.hpp"

#include <gtest/gtest.h>
#include <imgui.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <chrono>
#include <sstream>
#include <thread>

namespace wb = ssfsrvm::workbench;
namespace cs = ssfsrvm::cases;
namespace an = ssfsrvm::analysis;
namespace sr = ssfsrvm::render;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// A finished synthetic decay (period 2.5 s, zeta 0.04, 10 deg), as the run publishes it.
cs::RunSnapshot syntheticSnapshot(double t_end) {
  wb::SyntheticCase c;
  c.t_end = t_end;
  c.step_delay_ms = 0;
  c.blobs_per_cloud = 4;
  auto sim = wb::makeSyntheticRun(c);
  while (!sim->finished()) sim->step();
  return sim->snapshot();
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

}  // namespace

TEST(Results, DecayNumbersAreTheAnalysers) {
  const cs::RunSnapshot snap = syntheticSnapshot(12.0);
  wb::ResultsModel m;
  m.setCase(std::nullopt);
  m.update(&snap);
  ASSERT_TRUE(m.view().decay.has_value()) << m.view().decay_status;
  const an::DecayResult ref = an::analyseDecay(wb::decayRecord(snap.trace));
  const an::DecayResult& got = *m.view().decay;
  EXPECT_EQ(got.period, ref.period);
  EXPECT_EQ(got.zeta_mean, ref.zeta_mean);
  ASSERT_EQ(got.half_cycles.size(), ref.half_cycles.size());
  // The table's text is the analyser's numbers.
  const std::vector<wb::ResultsRow> rows = wb::decayRows(m.view());
  double logDec = 0, amp = 0;
  for (const auto& h : ref.half_cycles) logDec += h.log_decrement, amp += h.amplitude;
  logDec /= static_cast<double>(ref.half_cycles.size());
  amp /= static_cast<double>(ref.half_cycles.size());
  EXPECT_EQ(rows[0].computed, fmt("%.4f", ref.period));
  EXPECT_EQ(rows[1].computed, fmt("%.3f", amp / kDeg));
  EXPECT_EQ(rows[2].computed, fmt("%.4f", logDec));
  EXPECT_EQ(rows[3].computed, fmt("%.5f", ref.zeta_mean));
  // The test double is built with zeta 0.04 and T 2.5 s: the analysis reads them back.
  EXPECT_NEAR(got.zeta_mean, 0.04, 0.004);
  EXPECT_NEAR(got.period, 2.5 * std::sqrt(1.0), 0.05);
  // Without particulars (no hull) there are no dimensional B1, B2.
  EXPECT_EQ(rows[4].computed, "--");
  EXPECT_EQ(wb::ikedaRows(m.view()).back().computed, "--");
}

TEST(Results, DecayIsAnalysedByCyclesNotPerFrame) {
  const cs::RunSnapshot full = syntheticSnapshot(12.0);
  wb::ResultsModel m;
  m.setCase(std::nullopt);
  // Feed the trace as it grows (a frame every 0.05 s of simulated time): about one analysis per
  // period (2.5 s) plus the final one, not one per frame (240 frames).
  cs::RunSnapshot s = full;
  const std::size_t n = full.trace.size();
  int frames = 0;
  for (std::size_t k = 5; k <= n; k += 5) {
    cs::TraceLog part;
    for (std::size_t i = 0; i < k; ++i) part.push(full.trace[i]);
    s.trace = part;
    s.step = static_cast<long>(k);
    s.steps = static_cast<long>(n);
    m.update(&s);
    ++frames;
  }
  EXPECT_GT(frames, 200);
  EXPECT_GE(m.analyses(), 4);
  EXPECT_LE(m.analyses(), 12 / 1 + 2);  // the first periods are guessed at 1 s until one is found
  const int before = m.analyses();
  m.update(&s);  // the same finished trace again: nothing to do
  EXPECT_EQ(m.analyses(), before);
  ASSERT_TRUE(m.view().decay.has_value());
  EXPECT_EQ(m.view().decay->period, an::analyseDecay(wb::decayRecord(full.trace)).period);
}

TEST(Results, IkedaNumbersAreTheAnalysers) {
  // The ship case as the workbench has it (embedded default hull with its bilge keels).
  auto ship = wb::makeShipCase();
  const std::optional<wb::ResultsCase> rc = ship->resultsCase();
  ASSERT_TRUE(rc.has_value());
  wb::IkedaRequest q;
  q.omega = 2 * std::numbers::pi / 1.7;
  q.amplitude = 4 * kDeg;
  q.phi0 = 8 * kDeg;
  q.t_end = 6;
  const wb::IkedaEstimate e = wb::estimateIkeda(*rc, q);
  // The same hull straight through the analysers.
  const ssfsrvm::app::ResolvedHull r = ssfsrvm::app::resolveHull(rc->hull, rc->condition);
  ASSERT_TRUE(r.condition.draft && r.condition.kg);
  const an::IkedaHull h = an::ikedaHullFromMesh(r.loaded.mesh, *r.condition.draft, *r.condition.kg, r.keels, rc->ikeda_stations, 0,
                                                rc->condition.rho, rc->nu, rc->g);
  const an::IkedaComponents b = an::ikedaDamping(h, {*q.amplitude, *q.omega, rc->speed});
  EXPECT_DOUBLE_EQ(e.b44[0], b.friction);
  EXPECT_DOUBLE_EQ(e.b44[1], b.eddy);
  EXPECT_DOUBLE_EQ(e.b44[3], b.wave);
  EXPECT_DOUBLE_EQ(e.b44[4], b.bk_normal);
  EXPECT_DOUBLE_EQ(e.b44[6], b.total());
  EXPECT_GT(e.b44[4], 0.0);  // the default hull has bilge keels
  EXPECT_DOUBLE_EQ(e.b_hat[6], an::bHat(h, b.total()));
  EXPECT_DOUBLE_EQ(e.zeta, an::dampingRatio(h, b.total(), *q.omega));
  wb::ResultsView v;
  v.ikeda = e;
  EXPECT_EQ(wb::ikedaRows(v).back().computed, fmt("%.5g", b.total()));
  // The predicted decay starts at the release and decays.
  ASSERT_FALSE(e.predicted.t.empty());
  EXPECT_DOUBLE_EQ(e.predicted.phi.front(), q.phi0);
  double late = 0;
  for (std::size_t i = 0; i < e.predicted.t.size(); ++i)
    if (e.predicted.t[i] > 4.0) late = std::max(late, std::abs(e.predicted.phi[i]));
  EXPECT_LT(late, 0.95 * q.phi0);
  EXPECT_GT(late, 0.0);
}

TEST(Results, ModelRunsIkedaOffTheCallingThreadOncePerCase) {
  auto ship = wb::makeShipCase();
  const cs::RunSnapshot snap = syntheticSnapshot(1.0);  // too short for a decay analysis
  wb::ResultsModel m;
  m.setCase(ship->resultsCase());
  m.update(&snap);
  EXPECT_EQ(m.view().ikeda_status, "computing ...");  // started, not waited for
  m.wait();
  ASSERT_TRUE(m.view().ikeda.has_value()) << m.view().ikeda_status;
  for (int i = 0; i < 20; ++i) m.update(&snap);
  m.wait();
  EXPECT_EQ(m.estimates(), 1);  // no decay period to move to: one estimate for the case
  // With the particulars the decay analysis gives dimensional B1, B2 (when it can run at all).
  EXPECT_FALSE(m.view().decay.has_value());
}

// --- The panel's picture from fixed data ---------------------------------------------------------

namespace {

constexpr int kW = 340, kH = 420;

wb::ResultsView fixedView() {
  wb::ResultsView v;
  an::DecayRecord rec;
  for (int i = 0; i <= 2000; ++i) {
    const double t = 0.01 * i;
    rec.t.push_back(t);
    rec.phi.push_back(10 * kDeg * std::exp(-0.12 * t) * std::cos(2 * std::numbers::pi * t / 2.0));
  }
  an::ShipParticulars sp;
  sp.volume = 0.05, sp.gm = 0.03, sp.beam = 0.4;
  v.decay = an::analyseDecay(rec, {}, sp);
  wb::IkedaEstimate e;
  e.omega = std::numbers::pi, e.amplitude = 4 * kDeg, e.speed = 0;
  e.b44 = {0.05, 0.2, 0, 0.12, 0.15, 0.05, 0.57};
  e.b_hat = {0.0005, 0.002, 0, 0.0012, 0.0015, 0.0005, 0.0057};
  e.zeta = 0.035;
  e.b1 = 0.3, e.b2 = 1.1, e.b1_hat = 0.003, e.b2_hat = 0.05;
  for (int k = 0; k < 6; ++k) e.sweep_amplitude.push_back((1 + 1.8 * k) * kDeg), e.sweep_zeta.push_back(0.02 + 0.004 * k);
  v.ikeda = e;
  return v;
}

sr::Image renderResults(const wb::ResultsView& v) {
  sr::OffscreenUi ui(kW, kH);
  return ui.render(
      [&] {
        ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
        ImGui::SetNextWindowSize(ImVec2(kW, kH), ImGuiCond_Always);
        ImGui::Begin("Results", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoSavedSettings);
        wb::drawResultsContents(v, ui.fonts());
        ImGui::End();
      },
      2);
}

}  // namespace

TEST(ResultsImage, PanelMatchesReference) {
  unsetenv("DISPLAY");
  const sr::Image img = renderResults(fixedView());
  const std::string ref = (std::filesystem::path(SSFSRVM_RENDER_REFERENCE_DIR) / "results_panel.png").string();
  const char* u = std::getenv("UPDATE_REFERENCES");
  if (u != nullptr && std::string(u) == "1") {
    sr::writePng(img, ref);
    GTEST_SKIP() << "UPDATE_REFERENCES=1: wrote " << ref;
  }
  ASSERT_TRUE(std::filesystem::exists(ref)) << ref << " is missing; build ssfsrvm_update_render_references";
  const sr::Image expected = sr::readPng(ref);
  ASSERT_EQ(expected.width, img.width);
  ASSERT_EQ(expected.height, img.height);
  // Same tolerance as the widget images (widget_image_test.cpp).
  const double diff = sr::fractionDiffering(img, expected, 24);
  if (diff > 0.005) {
    const std::string actual = (std::filesystem::temp_directory_path() / "results_panel_actual.png").string();
    sr::writePng(img, actual);
    FAIL() << 100.0 * diff << " % of pixels differ from " << ref << "; this run's image: " << actual;
  }
  // A changed number changes the picture beyond the tolerance (the test can fail).
  wb::ResultsView v = fixedView();
  v.ikeda->b44[6] = 0.97;
  v.ikeda->b44[1] = 0.61;
  v.ikeda->b1 = 0.8;
  EXPECT_GT(sr::fractionDiffering(img, renderResults(v), 24), 0.0);
}

// The hull panel's live preview: an edit of the case's table reaches the 3-D view through the
// worker-thread rebuild (and nothing is rebuilt while nothing changes).
TEST(HullPreview, EditingTheTableRedrawsTheHullView) {
  unsetenv("DISPLAY");
  auto ship = wb::makeShipCase();
  cs::HullSource h;
  cs::ConditionInput c;
  ASSERT_TRUE(ship->hullInput(h, c));
  sr::OffscreenUi off(1280, 800);
  wb::WorkbenchUi ui(off.gl(), off.fonts(), wb::previewHullFigure(h, c, 21, "uniform"), ship.get());
  ui.camera_input = false;
  const wb::RunStatus idle;
  auto frame = [&](int n) { return off.render([&] { ui.draw(nullptr, idle, 1280, 800); }, n); };
  const sr::Image before = frame(2);
  for (int i = 0; i < 30; ++i) frame(1);
  EXPECT_FALSE(ui.busy());  // no edit, no rebuild
  ship->table().setFromText("stations.count", "5", "test");
  ship->table().setFromText("hull.no_bilge_keels", "true", "test");
  int frames = 0;
  sr::Image after = frame(1);
  bool started = false;
  while (frames < 400) {  // 0.3 s of UI time to settle (18 frames), then the rebuild
    after = frame(1);
    ++frames;
    started = started || ui.busy();
    if (started && !ui.busy()) break;
  }
  ASSERT_TRUE(started) << "no preview job after " << frames << " frames";
  after = frame(2);
  const sr::RectF r = ui.rects().hull;
  const double diff = sr::fractionDiffering(wb::cropImage(before, r), wb::cropImage(after, r), 24);
  EXPECT_GT(diff, 0.01);  // 21 strips with keels -> 5 without
}

// Closing the window while the hull panel rebuilds a large mesh must not wait for the rebuild: the
// UI goes at once and the job, on its own thread, ends by itself.
TEST(HullPreview, DestroyingTheUiDoesNotWaitForARebuild) {
  unsetenv("DISPLAY");
  const std::filesystem::path dtc = std::filesystem::path(SSFSRVM_SHARED_DATA_DIR) / "hulls" / "DTC-scaled.stl.gz";
  if (!std::filesystem::exists(dtc)) GTEST_SKIP() << dtc << " is absent (shared data set)";
  auto ship = wb::makeShipCase();
  cs::HullSource h;
  cs::ConditionInput c;
  ASSERT_TRUE(ship->hullInput(h, c));
  sr::OffscreenUi off(640, 400);
  const wb::RunStatus idle;
  const int before = wb::backgroundJobsRunning();
  int during = 0;
  {
    wb::WorkbenchUi ui(off.gl(), off.fonts(), wb::previewHullFigure(h, c, 5, "uniform"), ship.get());
    ui.camera_input = false;
    off.render([&] { ui.draw(nullptr, idle, 640, 400); }, 2);  // the case as it is: no rebuild
    ship->table().setFromText("hull.file", "\"" + dtc.string() + "\"", "test");  // 116 062 triangles
    ship->table().setFromText("condition.draft", "0.244", "test");
    for (int i = 0; i < 400 && !ui.busy(); ++i) off.render([&] { ui.draw(nullptr, idle, 640, 400); }, 1);
    ASSERT_TRUE(ui.busy()) << "the edit started no rebuild";
    during = wb::backgroundJobsRunning();
  }  // the UI is destroyed here, the rebuild still running
  const int after = wb::backgroundJobsRunning();
  for (int i = 0; i < 1200 && wb::backgroundJobsRunning() > before; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(wb::backgroundJobsRunning(), before) << "the rebuild did not end";
  EXPECT_EQ(during, before + 1);
  if (after == before) GTEST_SKIP() << "the rebuild finished before the UI was destroyed; nothing shown";
  EXPECT_EQ(after, before + 1);  // the destructor returned with the job still under way
}

TEST(Results, ExperimentColumnIsTheAnalyserOnTheOverlay) {
  an::DecayRecord rec;
  rec.source = "fixed";
  for (int i = 0; i <= 3000; ++i) {
    const double t = 0.01 * i;
    rec.t.push_back(t);
    rec.phi.push_back(8 * kDeg * std::exp(-0.08 * t) * std::cos(2 * std::numbers::pi * t / 2.2));
  }
  wb::ResultsModel m;
  m.setExperiment("fixed", rec);
  m.setCase(std::nullopt);  // a new run keeps the overlay
  ASSERT_TRUE(m.view().experiment.has_value()) << m.view().experiment_status;
  const an::DecayResult ref = an::analyseDecay(rec);
  EXPECT_EQ(m.view().experiment->period, ref.period);
  const std::vector<wb::ResultsRow> rows = wb::decayRows(m.view());
  EXPECT_EQ(rows[0].experiment, fmt("%.4f", ref.period));
  EXPECT_EQ(rows[3].experiment, fmt("%.5f", ref.zeta_mean));
  EXPECT_EQ(rows[0].computed, "--");  // nothing run yet
  EXPECT_EQ(wb::zetaPlot(m.view()).series.size(), 1u);
}

// An ensemble read back from `run --seeds` output (quasi-static: deterministic, zero width) and its
// rows against an experiment: the measured period lies outside a zero-width band at another value,
// and inside a band made around it.
TEST(Results, EnsembleRowsSayWhetherTheMeasurementIsInTheBand) {
  cs::EnsembleSpec spec;
  spec.base.name = "ensemble";
  spec.base.station_model = "quasi-static";
  spec.base.stations.count = 10;
  spec.base.dt = 0.02;
  spec.base.t_end = 6.0;
  spec.base.heel_deg = 10;
  spec.seeds = 2;
  spec.cores = 1;
  spec.out = std::filesystem::temp_directory_path() / "ssfsrvm_results_ensemble";
  std::filesystem::remove_all(spec.out);
  std::ostringstream log;
  cs::runEnsembleSeeds(spec, {}, nullptr, log);
  cs::mergeEnsemble(spec);
  const wb::EnsembleResult e = wb::loadEnsemble(spec.out.string());
  EXPECT_EQ(e.seeds_finished, 2);
  EXPECT_FALSE(e.seed_dependent);
  ASSERT_FALSE(e.t.empty());
  EXPECT_EQ(e.roll_low_deg, e.roll_high_deg);  // zero width
  EXPECT_NEAR(e.roll_mean_deg.front(), 10.0, 1e-4);

  an::DecayRecord rec;  // a measured decay of period 2.2 s
  rec.source = "fixed";
  for (int i = 0; i <= 3000; ++i) {
    const double t = 0.01 * i;
    rec.t.push_back(t);
    rec.phi.push_back(8 * kDeg * std::exp(-0.08 * t) * std::cos(2 * std::numbers::pi * t / 2.2));
  }
  wb::ResultsModel m;
  m.setExperiment("fixed", rec);
  m.setEnsemble(e);
  m.setCase(std::nullopt);  // a new run keeps the ensemble
  ASSERT_TRUE(m.view().ensemble.has_value());
  std::vector<wb::ResultsRow> rows = wb::ensembleRows(m.view());
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows[0].name, "nat. period [s]");
  EXPECT_EQ(rows[0].ikeda, "outside (0-width)");
  // The measured value beside an ensemble is the record fit's (the ensembles' method), not the envelope's.
  ASSERT_TRUE(m.view().experiment_record_fit.has_value());
  const double measured = 2 * std::numbers::pi / m.view().experiment_record_fit->omega0;
  EXPECT_EQ(rows[0].experiment, fmt("%.5g", measured));
  const double wd = 2 * std::numbers::pi / 2.2;  // the record's damped frequency; omega0^2 = wd^2 + 0.08^2
  EXPECT_NEAR(measured, 2 * std::numbers::pi / std::sqrt(wd * wd + 0.08 * 0.08), 1e-4);
  wb::ResultsView v = m.view();
  v.ensemble->figures[0].key = "natural_period_s";
  v.ensemble->figures[0].low = measured - 0.01, v.ensemble->figures[0].high = measured + 0.01;
  v.ensemble->figures.resize(1);
  rows = wb::ensembleRows(v);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].ikeda, "inside");
  const sr::PlotBand band = wb::ensembleRollBand(m.view());
  EXPECT_EQ(band.x.size(), e.t.size());
  EXPECT_THROW(wb::loadEnsemble((spec.out / "seed_0").string()), ssfsrvm::InputError);  // a single run
}

TEST(ResultsImage, ZetaAgainstAmplitudeMatchesReference) {
  unsetenv("DISPLAY");
  const wb::ResultsView v = fixedView();
  const wb::ResultsView none;
  const sr::LinePlot plot = wb::zetaPlot(v);
  ASSERT_EQ(plot.series.size(), 2u);  // the decay's half cycles and Ikeda's sweep
  EXPECT_EQ(wb::zetaPlot(none).series.size(), 0u);
  sr::OffscreenUi ui(kW, 260);
  const sr::Image img = ui.render([&] {
    sr::PlotAxisView x, y;
    sr::drawLinePlot(ImGui::GetBackgroundDrawList(), ImVec2(4, 4), ImVec2(kW - 4, 256), plot, x, y, ui.fonts());
  });
  const std::string ref = (std::filesystem::path(SSFSRVM_RENDER_REFERENCE_DIR) / "results_zeta.png").string();
  const char* u = std::getenv("UPDATE_REFERENCES");
  if (u != nullptr && std::string(u) == "1") {
    sr::writePng(img, ref);
    GTEST_SKIP() << "UPDATE_REFERENCES=1: wrote " << ref;
  }
  ASSERT_TRUE(std::filesystem::exists(ref)) << ref << " is missing; build ssfsrvm_update_render_references";
  const sr::Image expected = sr::readPng(ref);
  ASSERT_EQ(expected.width, img.width);
  ASSERT_EQ(expected.height, img.height);
  EXPECT_LE(sr::fractionDiffering(img, expected, 24), 0.005) << "differs from " << ref;
}

// --- The PMM tab: the record through the analyser the CLI uses, beside seed 001's measurements -----

namespace {

std::string pmmFixture() { return (std::filesystem::path(SSFSRVM_TEST_DATA_DIR) / "pmm_sway_synthetic.csv").string(); }

}  // namespace

TEST(Pmm, PanelNumbersAreTheAnalysers) {
  wb::PmmInput in;  // seed 001 test C, the fixture's test
  in.path = pmmFixture();
  const wb::PmmView v = wb::analysePmmRecord(in);
  ASSERT_TRUE(v.result.has_value()) << v.status;
  // The same record straight through the analyser, read as `ssfsrvm analyze pmm` reads it.
  const an::Table table = an::readTable(in.path);
  an::PmmRecord rec;
  rec.t = table.numbers("t");
  rec.sway_force = table.numbers("Y");
  rec.yaw_moment = table.numbers("N");
  rec.heave = table.numbers("heave");
  rec.pitch = table.numbers("pitch");
  an::PmmTest test;
  test.u = 0.599, test.y_max = 0.2, test.period = 20, test.lpp = 3.984, test.draft = 0.163;
  const an::PmmResult ref = an::analysePmm(test, rec);
  EXPECT_EQ(v.result->y_rate, ref.y_rate);
  EXPECT_EQ(v.result->y_acc, ref.y_acc);
  EXPECT_EQ(v.result->n_rate, ref.n_rate);
  EXPECT_EQ(v.result->n_acc, ref.n_acc);
  ASSERT_TRUE(ref.sinkage && ref.trim);
  const std::vector<wb::PmmRow> rows = wb::pmmRows(v);
  ASSERT_EQ(rows.size(), 6u);
  EXPECT_EQ(rows[0].name, "Y'v");
  EXPECT_EQ(rows[0].computed, fmt("%.5f", ref.y_rate));
  EXPECT_EQ(rows[1].computed, fmt("%.5f", ref.y_acc));
  EXPECT_EQ(rows[2].computed, fmt("%.5f", ref.n_rate));
  EXPECT_EQ(rows[3].computed, fmt("%.5f", ref.n_acc));
  EXPECT_EQ(rows[4].computed, fmt("%.6f", *ref.sinkage));
  EXPECT_EQ(rows[5].computed, fmt("%.6f", *ref.trim));
  // The fixture's loads were made from Table 4's EFD derivatives of test C: the measured column is
  // that table and the record reads it back (the CLI test prints the same 5 decimals).
  ASSERT_NE(v.reference, nullptr);
  EXPECT_EQ(v.reference->test, "C");
  EXPECT_EQ(rows[0].experiment, "-0.21860");
  EXPECT_EQ(rows[1].experiment, "-0.14610");
  EXPECT_EQ(rows[2].experiment, "-0.12140");
  EXPECT_EQ(rows[3].experiment, "0.00750");
  EXPECT_EQ(rows[0].computed, rows[0].experiment);
  EXPECT_EQ(rows[3].computed, rows[3].experiment);
  // The difference is the record's against the measurement, relative to the measurement.
  EXPECT_EQ(rows[0].difference, fmt("%+.1f %%", 100.0 * (ref.y_rate + 0.2186) / 0.2186));
  // Test C has no published sinkage or trim (Table 6 gives test D's only).
  EXPECT_EQ(rows[4].experiment, "--");
  EXPECT_EQ(rows[4].difference, "--");
  // The plot: the record and its first harmonic over the analysed window.
  const sr::LinePlot plot = wb::pmmForcePlot(v);
  ASSERT_EQ(plot.series.size(), 2u);
  EXPECT_EQ(plot.series[0].x.size(), rec.t.size());
  const double w = 2 * std::numbers::pi / 20.0;
  const auto& fit = plot.series[1];
  ASSERT_FALSE(fit.x.empty());
  EXPECT_NEAR(fit.x.front(), ref.y_fit.t0, 1e-4);
  EXPECT_NEAR(fit.x.back(), ref.y_fit.t1, 1e-4);
  const double t = fit.x[fit.x.size() / 3];
  EXPECT_NEAR(fit.y[fit.x.size() / 3], ref.y_fit.mean + ref.y_fit.cos * std::cos(w * t) + ref.y_fit.sin * std::sin(w * t), 1e-3);
}

TEST(Pmm, MeasuredValuesFollowDepthAndSpeed) {
  using an::PmmMotion;
  const wb::PmmReference* d = wb::matchPmmReference(1.2, 0.872, PmmMotion::PureSway);
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->test, "D");
  EXPECT_DOUBLE_EQ(*d->yv, -0.7154);
  EXPECT_DOUBLE_EQ(*d->sinkage, -4.833e-3);
  EXPECT_EQ(wb::matchPmmReference(1.5, 0.872, PmmMotion::PureSway), nullptr);  // only h/T 1.2 was measured
  EXPECT_EQ(wb::matchPmmReference(1.2, 0.70, PmmMotion::PureSway), nullptr);
  EXPECT_EQ(wb::matchPmmReference(1.2, 0.599, PmmMotion::PureYaw), nullptr);
  // The same record analysed as test D: the measured column changes with the speed.
  wb::PmmInput in;
  in.path = pmmFixture();
  in.test.u = 0.872;
  const wb::PmmView v = wb::analysePmmRecord(in);
  ASSERT_TRUE(v.result.has_value()) << v.status;
  const std::vector<wb::PmmRow> rows = wb::pmmRows(v);
  EXPECT_EQ(rows[0].experiment, "-0.71540");
  EXPECT_EQ(rows[4].experiment, "-0.004833");
  EXPECT_NE(rows[4].difference, "--");
  // A record that is not there: a message, no numbers, no throw.
  in.path = "/nonexistent/pmm.csv";
  const wb::PmmView bad = wb::analysePmmRecord(in);
  EXPECT_FALSE(bad.result.has_value());
  EXPECT_NE(bad.status.find("pmm.csv"), std::string::npos);
  EXPECT_EQ(wb::pmmRows(bad)[0].computed, "--");
}

TEST(ResultsImage, PmmTabMatchesReference) {
  unsetenv("DISPLAY");
  wb::PmmPanel pmm;
  pmm.load(pmmFixture());
  ASSERT_TRUE(pmm.view().result.has_value()) << pmm.view().status;
  pmm.input().path = "pmm_sway_synthetic.csv";  // the field shows the name, not this machine's path
  const wb::ResultsView none;
  auto render = [&] {
    sr::OffscreenUi ui(kW, kH);
    return ui.render(
        [&] {
          ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
          ImGui::SetNextWindowSize(ImVec2(kW, kH), ImGuiCond_Always);
          ImGui::Begin("Results", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoSavedSettings);
          wb::drawResultsContents(none, ui.fonts(), &pmm, "pmm");
          ImGui::End();
        },
        2);
  };
  const sr::Image img = render();
  const std::string ref = (std::filesystem::path(SSFSRVM_RENDER_REFERENCE_DIR) / "results_pmm.png").string();
  const char* u = std::getenv("UPDATE_REFERENCES");
  if (u != nullptr && std::string(u) == "1") {
    sr::writePng(img, ref);
    GTEST_SKIP() << "UPDATE_REFERENCES=1: wrote " << ref;
  }
  ASSERT_TRUE(std::filesystem::exists(ref)) << ref << " is missing; build ssfsrvm_update_render_references";
  const sr::Image expected = sr::readPng(ref);
  ASSERT_EQ(expected.width, img.width);
  ASSERT_EQ(expected.height, img.height);
  const double diff = sr::fractionDiffering(img, expected, 24);
  if (diff > 0.005) {
    const std::string actual = (std::filesystem::temp_directory_path() / "results_pmm_actual.png").string();
    sr::writePng(img, actual);
    FAIL() << 100.0 * diff << " % of pixels differ from " << ref << "; this run's image: " << actual;
  }
  // Another speed (test D's measured column, other derivatives): another picture.
  pmm.input().test.u = 0.872;
  pmm.load(pmmFixture());
  EXPECT_GT(sr::fractionDiffering(img, render(), 24), 0.0);
}
