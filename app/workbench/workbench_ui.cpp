#include "app/workbench/workbench_ui.hpp"

#include "solver/common/error.hpp"
#include "solver/section/station_model.hpp"

#include "app/cli/hull_figure.hpp"
#include "app/cli/hull_options.hpp"
#include "solver/cases/hull_report.hpp"

#include <imgui.h>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <numbers>
#include <sstream>

namespace ssfsrvm::workbench {

namespace {

constexpr ImGuiWindowFlags kPanel = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                    ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                    ImGuiWindowFlags_NoBringToFrontOnFocus;

constexpr double kDeg = 180.0 / std::numbers::pi;

void placeWindow(const render::RectF& r) {
  ImGui::SetNextWindowPos(ImVec2(r.x, r.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(r.w, r.h), ImGuiCond_Always);
}

const char* stateName(cases::RunState s) {
  switch (s) {
    case cases::RunState::Idle: return "idle";
    case cases::RunState::Running: return "running";
    case cases::RunState::Paused: return "paused";
    case cases::RunState::Finished: return "finished";
    case cases::RunState::Stopped: return "stopped";
    case cases::RunState::Failed: return "failed";
  }
  return "?";
}

std::string clockText(double seconds) {
  if (!(seconds >= 0)) return "--";
  const long s = std::lround(seconds);
  char buf[32];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  else std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
  return buf;
}

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) {
    const auto b = cell.find_first_not_of(" \t\r\"");
    const auto e = cell.find_last_not_of(" \t\r\"");
    out.push_back(b == std::string::npos ? std::string() : cell.substr(b, e - b + 1));
  }
  return out;
}

// The value widget of one parameter (the case and hull panels share it); true: changed.
bool editParam(cases::ParamTable& table, cases::Param& p, std::string& message) {
  ImGui::SetNextItemWidth(-1.f);
  auto clampNum = [&p](double v) {
    if (p.min) v = std::max(v, *p.min);
    if (p.max) v = std::min(v, *p.max);
    return v;
  };
  bool changed = false;
  if (auto* b = std::get_if<bool*>(&p.target)) {
    changed = ImGui::Checkbox("##v", *b);
  } else if (auto* i = std::get_if<int*>(&p.target)) {
    int v = **i;
    if (ImGui::InputInt("##v", &v, 0, 0)) **i = static_cast<int>(clampNum(v)), changed = true;
  } else if (auto* d = std::get_if<double*>(&p.target)) {
    double v = **d;
    if (ImGui::InputDouble("##v", &v, 0, 0, "%.6g")) **d = clampNum(v), changed = true;
  } else if (auto* o = std::get_if<std::optional<double>*>(&p.target)) {
    bool on = (*o)->has_value();
    if (ImGui::Checkbox("##on", &on)) {
      if (on) **o = clampNum(p.min.value_or(0.0));
      else (*o)->reset();
      changed = true;
    }
    if ((*o)->has_value()) {
      ImGui::SameLine();
      ImGui::SetNextItemWidth(-1.f);
      double v = ***o;
      if (ImGui::InputDouble("##v", &v, 0, 0, "%.6g")) **o = clampNum(v), changed = true;
    }
  } else if (auto* str = std::get_if<std::string*>(&p.target)) {
    if (!p.choices.empty()) {
      if (ImGui::BeginCombo("##v", (*str)->c_str())) {
        for (const std::string& c : p.choices)
          if (ImGui::Selectable(c.c_str(), c == **str)) **str = c, changed = true;
        ImGui::EndCombo();
      }
    } else {
      char buf[512];
      std::snprintf(buf, sizeof buf, "%s", (*str)->c_str());
      if (ImGui::InputText("##v", buf, sizeof buf)) **str = buf, changed = true;
    }
  } else {  // lists: edited as TOML text, checked by the table on Enter
    char buf[512];
    std::snprintf(buf, sizeof buf, "%s", p.valueText().c_str());
    if (ImGui::InputText("##v", buf, sizeof buf, ImGuiInputTextFlags_EnterReturnsTrue)) {
      try {
        table.setFromText(p.key, buf, "gui");
      } catch (const std::exception& e) {
        message = e.what();
      }
    }
  }
  if (changed) p.origin = "gui";
  return changed;
}

}  // namespace

TraceOverlay loadTraceCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot open the CSV file");
  std::string line;
  if (!std::getline(in, line)) throw InputError(path + ":1", "empty file");
  const std::vector<std::string> head = splitCsv(line);
  int ct = -1, cr = -1;
  double factor = 1.0;
  for (int i = 0; i < static_cast<int>(head.size()); ++i) {
    std::string h = head[static_cast<std::size_t>(i)];
    std::transform(h.begin(), h.end(), h.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ct < 0 && (h == "time" || h == "t")) ct = i;
    if (cr < 0 && h == "phi") cr = i, factor = kDeg;
    if (cr < 0 && (h == "roll_deg" || h == "roll")) cr = i, factor = 1.0;
  }
  if (ct < 0 || cr < 0) throw InputError(path + ":1", "needs a 'time' (or 't') column and a 'phi' (rad) or 'roll_deg' column");
  TraceOverlay o;
  o.label = std::filesystem::path(path).stem().string();
  int lineNo = 1;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> cells = splitCsv(line);
    if (cells.size() <= static_cast<std::size_t>(std::max(ct, cr)))
      throw InputError(path + ":" + std::to_string(lineNo), "too few columns");
    auto number = [&](int col) {
      const std::string& cell = cells[static_cast<std::size_t>(col)];
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      if (cell.empty() || *end != '\0' || !std::isfinite(v))
        throw InputError(path + ":" + std::to_string(lineNo), "'" + cell + "' in column " + head[static_cast<std::size_t>(col)] + " is not a number");
      return v;
    };
    const double t = number(ct);
    const double r = number(cr);
    if (!o.t.empty() && t < o.t.back()) throw InputError(path + ":" + std::to_string(lineNo), "time decreases");
    o.t.push_back(static_cast<float>(t));
    o.roll_deg.push_back(static_cast<float>(r * factor));
  }
  if (o.t.empty()) throw InputError(path, "no data rows");
  return o;
}

PanelRects computeWorkbenchLayout(float W, float H, float s) {
  PanelRects r;
  const float m = std::round(8.f * s);
  const float leftW = std::round(0.40f * W);
  const float hullH = std::round(0.36f * H);
  const float runH = std::round(std::min(200.f * s, 0.26f * H));
  r.hull = {m, m, leftW, hullH};
  r.run = {m, r.hull.y + hullH + m, leftW, runH};
  r.kase = {m, r.run.y + runH + m, leftW, std::max(40.f, H - (r.run.y + runH + m) - m)};
  const float rx = leftW + 2.f * m;
  const float rw = W - rx - m;
  const float secH = std::round(0.46f * H);
  r.section = {rx, m, rw, secH};
  // Traces and results share the bottom right: the traces need the width, the table less.
  const float trW = std::round(0.54f * (rw - m));
  const float bottomH = std::max(40.f, H - (secH + 3.f * m));
  r.traces = {rx, m + secH + m, trW, bottomH};
  r.results = {rx + trW + m, m + secH + m, rw - trW - m, bottomH};
  return r;
}

std::array<render::LinePlot, 4> tracePlots(const cases::TraceLog& trace) {
  std::array<render::LinePlot, 4> p;
  const char* titles[4] = {"Roll", "Heave", "Sway", "Pitch"};
  const char* units[4] = {"[deg]", "[m]", "[m]", "[deg]"};
  const int dof[4] = {2, 1, 0, 3};  // TraceSample order: sway, heave, roll, pitch
  const double scale[4] = {kDeg, 1.0, 1.0, kDeg};
  const render::Rgba colours[4] = {{0.80f, 0.20f, 0.10f, 1.f}, {0.10f, 0.35f, 0.75f, 1.f},
                                   {0.10f, 0.55f, 0.30f, 1.f}, {0.50f, 0.25f, 0.65f, 1.f}};
  const std::size_t n = trace.size();
  for (int k = 0; k < 4; ++k) {
    render::LinePlot& plot = p[static_cast<std::size_t>(k)];
    plot.title = titles[k];
    plot.y_label = units[k];
    plot.x_label = "t [s]";
    plot.show_x_tick_labels = k == 3;
    plot.show_legend = k == 0;  // one legend: computed against experiment
    plot.opaque_fill = false;   // the panel is white already
    render::PlotSeries s;
    s.label = "computed";
    s.colour = colours[k];
    s.x.reserve(n);
    s.y.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      const cases::TraceSample& smp = trace[i];
      s.x.push_back(static_cast<float>(smp.t));
      s.y.push_back(static_cast<float>(smp.position[dof[k]] * scale[k]));
    }
    plot.series.push_back(std::move(s));
  }
  return p;
}

SectionWindow parseSectionWindow(const std::string& text, const std::string& origin) {
  SectionWindow w;
  double* v[4] = {&w.y0, &w.y1, &w.z0, &w.z1};
  std::size_t b = 0;
  for (int k = 0; k < 4; ++k) {
    const std::size_t e = std::min(text.find(',', b), text.size());
    const std::string item = text.substr(b, e - b);
    char* end = nullptr;
    *v[k] = std::strtod(item.c_str(), &end);
    if (item.empty() || end == item.c_str() || *end != '\0' || !std::isfinite(*v[k]))
      throw InputError(origin, "expected y0,y1,z0,z1 in metres (four numbers), got \"" + text + "\"");
    if ((k < 3) != (e < text.size()))
      throw InputError(origin, "expected exactly four numbers y0,y1,z0,z1, got \"" + text + "\"");
    b = e + 1;
  }
  if (w.empty()) throw InputError(origin, "needs y0 < y1 and z0 < z1, got \"" + text + "\"");
  return w;
}

render::SectionFlowFigure sectionFigure(const section::StationView& v, double beam, double draft, int ny, int nz,
                                        const SectionWindow& window) {
  render::SectionFlowFigure f;
  char title[96];
  std::snprintf(title, sizeof title, "Station %ld   x = %.3f m   t = %.2f s", v.id, v.x, v.t);
  f.title = title;
  f.title += "   vorticity";
  // A steady window around the section so the picture does not jump as the body moves.
  double b = beam, d = draft;
  if (!(b > 0) || !(d > 0)) {
    double ylo = 1e30, yhi = -1e30, zlo = 1e30, zhi = -1e30;
    for (const auto& loop : v.body)
      for (const auto& q : loop) ylo = std::min(ylo, q[0]), yhi = std::max(yhi, q[0]), zlo = std::min(zlo, q[1]), zhi = std::max(zhi, q[1]);
    b = yhi > ylo ? yhi - ylo : 1.0;
    d = zlo < 0 ? -zlo : 0.5 * b;
  }
  double y0 = -1.5 * b, y1 = 1.5 * b, z0 = -d - 0.6 * b, z1 = 0.55 * b;  // room for the wake below the bilges
  if (!window.empty()) y0 = window.y0, y1 = window.y1, z0 = window.z0, z1 = window.z1;
  const section::VorticityGrid g = section::vorticityOnGrid(v, y0, y1, z0, z1, ny, nz);
  const std::string text = f.title;
  f = app::sectionFlowFigure(v, g, true);
  f.title = text;
  f.y0 = static_cast<float>(y0), f.y1 = static_cast<float>(y1), f.z0 = static_cast<float>(z0), f.z1 = static_cast<float>(z1);
  return f;
}

render::HullFigure previewHullFigure(const cases::HullSource& hull, const cases::ConditionInput& condition, int stations,
                                     const std::string& spacing) {
  cases::ConditionInput c = condition;
  c.heel_deg = 0;  // the run starts upright
  const app::ResolvedHull r = app::resolveHull(hull, c);
  cases::HullReportOptions opt;
  opt.condition = r.condition;
  opt.stations = stations;
  opt.spacing = spacing == "cosine" ? geometry::Spacing::Cosine : geometry::Spacing::Uniform;
  const cases::HullReport rep = cases::makeHullReport(r.loaded.mesh, r.loaded.report, r.keels, opt);
  return app::hullFigure(r.loaded.mesh, rep);
}

WorkbenchUi::WorkbenchUi(const render::GlApi& gl, render::UiFonts fonts, render::HullFigure hull, RunCase* runCase,
                         int msaaSamples)
    : fonts_(fonts), figureRenderer_(gl, fonts, msaaSamples), baseHull_(std::move(hull)), hull_(baseHull_), case_(runCase) {
  view_.show_info = false;
  view_.show_sections = false;
  figureRenderer_.setCacheView3d(true);
  hull_.stations.clear();
}

void WorkbenchUi::updateActiveStations(const cases::RunSnapshot* snap) {
  std::vector<double> xs;
  if (snap != nullptr)
    for (const auto& st : snap->stations) xs.push_back(st.x);
  xs.push_back(station_x_offset);
  if (xs == shownStations_ && station_ == shownPick_) return;
  shownStations_ = xs;
  shownPick_ = station_;
  // The run's planes replace the report's: they are the ones with flow in them.
  hull_.stations.clear();
  const render::Bounds3 b = render::figureBounds(baseHull_);
  const std::size_t n = snap != nullptr ? snap->stations.size() : 0;
  for (std::size_t i = 0; i < n; ++i) {
    render::StationPlane p;
    p.x = static_cast<float>(xs[i] + station_x_offset);
    p.y_min = b.valid ? b.min[1] * 1.15f : -1.f;
    p.y_max = b.valid ? b.max[1] * 1.15f : 1.f;
    p.z_min = b.valid ? b.min[2] - 0.1f * (b.max[2] - b.min[2]) : 0.f;
    p.z_max = b.valid ? b.max[2] + 0.1f * (b.max[2] - b.min[2]) : 1.f;
    const bool picked = static_cast<int>(i) == station_;
    p.fill = picked ? render::Rgba{0.85f, 0.35f, 0.10f, 0.28f} : render::Rgba{0.15f, 0.55f, 0.60f, 0.20f};
    p.outline = picked ? render::Rgba{0.75f, 0.25f, 0.05f, 0.95f} : render::Rgba{0.10f, 0.40f, 0.45f, 0.85f};
    // Many planes: label the picked one and the ends only, or the labels run into each other.
    if (n <= 8 || picked || i == 0 || i + 1 == n) p.label = "St " + std::to_string(snap->stations[i].id);
    hull_.stations.push_back(p);
  }
  if (n == 0) hull_.stations = baseHull_.stations;  // before a run: the case's strips (station count preview)
  ++hull_.revision;
}

UiRequests WorkbenchUi::draw(const std::shared_ptr<const cases::RunSnapshot>& shared, const RunStatus& status, int fbWidth,
                             int fbHeight) {
  UiRequests req;
  const cases::RunSnapshot* snap = shared.get();
  if (snap != nullptr) {
    // A new run (time went back): forget the old one's snapshots.
    if (!history_.empty() && (snap->t < history_.back()->t || snap->case_name != history_.back()->case_name)) history_.clear();
    if (history_.empty() || snap->t >= history_.back()->t + history_every || (snap->step == snap->steps && history_.back() != shared)) {
      history_.push_back(shared);
      if (history_.size() > history_max) {  // thin out evenly: drop every second one
        std::vector<std::shared_ptr<const cases::RunSnapshot>> kept;
        for (std::size_t i = 0; i < history_.size(); i += 2) kept.push_back(history_[i]);
        history_.swap(kept);
        history_every *= 2.0;
      }
    }
  }
  const ImGuiIO& io = ImGui::GetIO();
  const float W = io.DisplaySize.x, H = io.DisplaySize.y;
  rects_ = computeWorkbenchLayout(W, H, fonts_.scale);
  if (snap != nullptr && !snap->stations.empty()) {
    const int n = static_cast<int>(snap->stations.size());
    station_ = station_ < 0 ? n / 2 : std::clamp(station_, 0, n - 1);  // first look: the middle plane
  }
  pollHullPreview();
  figureRenderer_.drawBackdrop(fbWidth, fbHeight, false);  // the panels cover the frame
  // The panels' backgrounds are cleared here rather than drawn by ImGui: in software GL (llvmpipe)
  // a blended, textured quad over most of the window was the largest part of every frame. Their
  // colour is the style's window background over the backdrop, as ImGui would have blended it;
  // the panels then draw with a transparent background (and square corners, which a clear makes).
  {
    const ImVec4 bg = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
    const render::Rgba under = render::FigureRenderer::backdropColour();
    const render::Rgba c{bg.x * bg.w + under.r * (1.f - bg.w), bg.y * bg.w + under.g * (1.f - bg.w),
                         bg.z * bg.w + under.b * (1.f - bg.w), 1.f};
    // One clear of the whole frame (llvmpipe's fast path) to the panels' colour, then the
    // backdrop back into what no panel covers: the margins and the transparent hull panel.
    figureRenderer_.fillRect({0.f, 0.f, W, H}, c, fbWidth, fbHeight);
    const std::array<const render::RectF*, 5> panels{&rects_.run, &rects_.kase, &rects_.section, &rects_.traces, &rects_.results};
    std::vector<float> xs{0.f, W}, ys{0.f, H};
    for (const render::RectF* p : panels) xs.insert(xs.end(), {p->x, p->x + p->w}), ys.insert(ys.end(), {p->y, p->y + p->h});
    std::sort(xs.begin(), xs.end());
    std::sort(ys.begin(), ys.end());
    xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
    ys.erase(std::unique(ys.begin(), ys.end()), ys.end());
    for (std::size_t j = 0; j + 1 < ys.size(); ++j) {
      const float cy = 0.5f * (ys[j] + ys[j + 1]);
      for (std::size_t i = 0; i + 1 < xs.size();) {
        auto covered = [&](std::size_t k) {
          const float cx = 0.5f * (xs[k] + xs[k + 1]);
          return std::any_of(panels.begin(), panels.end(), [&](const render::RectF* p) { return p->contains(cx, cy); });
        };
        if (covered(i)) {
          ++i;
          continue;
        }
        std::size_t k = i;
        while (k + 2 < xs.size() && !covered(k + 1)) ++k;  // a run of uncovered cells along the row
        figureRenderer_.fillRect({xs[i], ys[j], xs[k + 1] - xs[i], ys[j + 1] - ys[j]}, under, fbWidth, fbHeight);
        i = k + 1;
      }
    }
  }
  ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0, 0, 0, 0));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowRounding, 0.f);
  drawHullPanel(snap, fbWidth, fbHeight);
  drawRunPanel(snap, status, req);
  drawCasePanel(status);
  drawSectionPanel(snap, fbWidth, fbHeight);
  results_.update(snap);  // cheap per frame: re-analyses by cycles, polls the Ikeda job
  drawTracesPanel(snap);
  drawResultsPanel();
  ImGui::PopStyleVar();
  ImGui::PopStyleColor();
  return req;
}

void WorkbenchUi::drawHullPanel(const cases::RunSnapshot* snap, int fbWidth, int fbHeight) {
  updateActiveStations(snap);
  placeWindow(rects_.hull);
  ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0, 0, 0, 0));
  if (ImGui::Begin("Hull  \xC2\xB7  active stations###Hull", nullptr, kPanel | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse)) {
    const ImVec2 p = ImGui::GetCursorScreenPos();
    const ImVec2 a = ImGui::GetContentRegionAvail();
    const render::RectF area{p.x, p.y, std::max(1.f, a.x), std::max(1.f, a.y)};
    ImGui::InvisibleButton("##view3d", ImVec2(area.w, area.h),
                           ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight | ImGuiButtonFlags_MouseButtonMiddle);
    const bool hovered = ImGui::IsItemHovered() || ImGui::IsItemActive();
    figureRenderer_.drawView3d(hull_, view_, area, fbWidth, fbHeight);
    if (camera_input) camera_.update(view_, figureRenderer_, hovered);
  }
  ImGui::End();
  ImGui::PopStyleColor();
}

void WorkbenchUi::drawRunPanel(const cases::RunSnapshot* snap, const RunStatus& status, UiRequests& req) {
  placeWindow(rects_.run);
  if (ImGui::Begin("Run###Run", nullptr, kPanel | ImGuiWindowFlags_NoScrollbar)) {
    const cases::RunState st = status.state;
    const bool running = st == cases::RunState::Running;
    const bool paused = st == cases::RunState::Paused;
    const bool active = running || paused;
    ImGui::Text("%s", snap != nullptr && !snap->case_name.empty() ? snap->case_name.c_str() : "no run yet");
    ImGui::BeginDisabled(active || case_ == nullptr);
    if (ImGui::Button("Start")) req.start = true;
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!running);
    if (ImGui::Button("Pause")) req.pause = true;
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!paused);
    if (ImGui::Button("Resume")) req.resume = true;
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!active);
    if (ImGui::Button("Stop")) req.stop = true;
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::TextDisabled("state: %s", stateName(st));
    ImGui::BeginDisabled(active);
    ImGui::SetNextItemWidth(70.f * fonts_.scale);
    if (ImGui::InputInt("seeds", &run_seeds)) run_seeds = std::clamp(run_seeds, 1, 256);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("> 1: an ensemble (numerics.seed + k, k < seeds) into the directory beside; its mean and band "
                        "are shown when it ends");
    if (run_seeds > 1) {
      ImGui::SameLine();
      char out[256];
      std::snprintf(out, sizeof out, "%s", ensemble_out.c_str());
      ImGui::SetNextItemWidth(std::max(80.f, ImGui::GetContentRegionAvail().x));
      if (ImGui::InputText("##ensemble_out", out, sizeof out)) ensemble_out = out;
    }
    ImGui::EndDisabled();

    const double t = snap != nullptr ? snap->t : 0.0;
    const double tEnd = snap != nullptr ? snap->t_end : 0.0;
    const float frac = tEnd > 0 ? static_cast<float>(std::clamp(t / tEnd, 0.0, 1.0)) : 0.f;
    char bar[96];
    std::snprintf(bar, sizeof bar, "t = %.2f / %.2f s   (%.0f %%)", t, tEnd, 100.0 * frac);
    ImGui::ProgressBar(frac, ImVec2(-1.f, 0.f), bar);
    if (snap != nullptr) {
      ImGui::Text("step %ld / %ld     %.0f steps/s     ETA %s", snap->step, snap->steps, snap->steps_per_second,
                  active ? clockText(snap->eta_seconds).c_str() : "--");
      if (!snap->status.empty()) ImGui::TextDisabled("%s", snap->status.c_str());
    } else {
      ImGui::TextDisabled("Start runs the case below on a worker thread.");
    }
    if (!status.error.empty()) ImGui::TextColored(ImVec4(0.75f, 0.1f, 0.1f, 1.f), "error: %s", status.error.c_str());
    ImGui::Separator();
    ImGui::TextUnformatted("PNG:");
    for (const char* what : {"window", "hull", "section", "traces", "results"}) {
      ImGui::SameLine();
      if (ImGui::SmallButton(what)) req.export_png = what;
    }
    ImGui::SameLine();
    ImGui::BeginDisabled(snap == nullptr);
    if (ImGui::SmallButton("traces CSV")) req.export_csv = true;
    ImGui::EndDisabled();
    if (!message_.empty()) ImGui::TextWrapped("%s", message_.c_str());
  }
  ImGui::End();
}

void WorkbenchUi::drawCasePanel(const RunStatus& status) {
  placeWindow(rects_.kase);
  if (ImGui::Begin("Case###Case", nullptr, kPanel)) {
    if (case_ == nullptr) {
      ImGui::TextDisabled("no case");
      ImGui::End();
      return;
    }
    cases::ParamTable& table = case_->table();
    const bool locked = status.state == cases::RunState::Running || status.state == cases::RunState::Paused;
    // Two views of the one table: every key (Case) and the hull's keys with a file browser (Hull).
    bool hullTab = false;
    if (ImGui::BeginTabBar("casetabs")) {
      // open_tab selects a tab once (command line, screenshots); afterwards the user does.
      const ImGuiTabItemFlags pickHull = open_tab == "hull" ? ImGuiTabItemFlags_SetSelected : 0;
      const ImGuiTabItemFlags pickCase = open_tab == "case" ? ImGuiTabItemFlags_SetSelected : 0;
      if (ImGui::BeginTabItem("Case", nullptr, pickCase)) ImGui::EndTabItem();
      if (ImGui::BeginTabItem("Hull", nullptr, pickHull)) hullTab = true, ImGui::EndTabItem();
      if (!open_tab.empty() && ++openTabFrames_ >= 2) open_tab.clear();
      ImGui::EndTabBar();
    }
    if (hullTab) {
      drawHullEditor(table, locked);
      ImGui::End();
      return;
    }
    ImGui::Text("%s case%s", case_->kind().c_str(), case_->kind() == "synthetic" ? " (test double)" : "");
    char path[512];
    std::snprintf(path, sizeof path, "%s", case_path.c_str());
    ImGui::SetNextItemWidth(std::max(80.f, ImGui::GetContentRegionAvail().x - 110.f * fonts_.scale));
    if (ImGui::InputText("##casepath", path, sizeof path)) case_path = path;
    ImGui::SameLine();
    ImGui::BeginDisabled(locked);
    if (ImGui::SmallButton("Load")) {
      try {
        table.loadFile(case_path);
        message_ = "loaded " + case_path;
      } catch (const std::exception& e) {
        message_ = e.what();
      }
    }
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::SmallButton("Save")) {
      std::ofstream out(case_path);
      out << table.toToml();
      message_ = out ? "saved " + case_path : "cannot write " + case_path;
    }
    ImGui::BeginDisabled(locked);
    if (ImGui::BeginTable("params", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY | ImGuiTableFlags_SizingStretchProp)) {
      ImGui::TableSetupColumn("key", ImGuiTableColumnFlags_WidthStretch, 1.2f);
      ImGui::TableSetupColumn("value", ImGuiTableColumnFlags_WidthStretch, 1.0f);
      ImGui::TableSetupColumn("unit", ImGuiTableColumnFlags_WidthFixed, 34.f * fonts_.scale);
      for (cases::Param& p : table.params()) {
        ImGui::TableNextRow();
        ImGui::TableSetColumnIndex(0);
        ImGui::TextUnformatted(p.key.c_str());
        if (ImGui::IsItemHovered() && !p.help.empty()) ImGui::SetTooltip("%s", p.help.c_str());
        ImGui::TableSetColumnIndex(1);
        ImGui::PushID(p.key.c_str());
        editParam(table, p, message_);
        ImGui::PopID();
        ImGui::TableSetColumnIndex(2);
        ImGui::TextDisabled("%s", p.unit.c_str());
      }
      ImGui::EndTable();
    }
    ImGui::EndDisabled();
  }
  ImGui::End();
}

namespace {

bool isMeshFile(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  if (e == ".gz") e = p.stem().extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e == ".stl" || e == ".obj" || e == ".ply" || e == ".off" || e == ".3ds" || e == ".dae";
}

}  // namespace

const std::vector<std::string>& hullPanelKeys() {
  static const std::vector<std::string> keys = {
      "hull.file", "hull.unit", "hull.scale", "hull.forward", "hull.up", "hull.offset", "hull.mirror",
      "condition.draft", "condition.trim", "condition.kg",
      "bilge_keel.x_start", "bilge_keel.x_end", "bilge_keel.span", "bilge_keel.thickness", "bilge_keel.girth",
      "stations.count", "stations.spacing"};
  return keys;
}

std::vector<DirEntry> listDirectory(const std::filesystem::path& dir) {
  std::vector<DirEntry> out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, std::filesystem::directory_options::skip_permission_denied, ec)) {
    std::error_code ec2;
    const bool d = e.is_directory(ec2);
    if (d || isMeshFile(e.path())) out.push_back({e.path().filename().string(), d});
  }
  std::sort(out.begin(), out.end(), [](const DirEntry& a, const DirEntry& b) {
    return a.is_dir != b.is_dir ? a.is_dir : a.name < b.name;  // folders first
  });
  return out;
}

namespace {
std::atomic<int> runningJobs{0};
}  // namespace

int backgroundJobsRunning() { return runningJobs.load(); }

struct WorkbenchUi::PreviewJob {
  std::mutex m;
  bool done = false;
  std::optional<render::HullFigure> figure;
  std::string error;
};

std::string WorkbenchUi::hullSignature() {
  std::string sig;
  if (case_ == nullptr) return sig;
  for (const std::string& k : hullPanelKeys())
    if (const cases::Param* p = case_->table().find(k)) sig += k + "=" + p->valueText() + ";";
  return sig;
}

void WorkbenchUi::pollHullPreview() {
  if (case_ == nullptr) return;
  std::optional<render::HullFigure> ready;
  std::string failed;
  bool done = false;
  if (preview_ != nullptr) {
    const std::lock_guard<std::mutex> lock(preview_->m);
    done = preview_->done;
    if (done) ready = std::move(preview_->figure), failed = preview_->error;
  }
  if (done) {
    preview_.reset();
    try {
      if (!ready) throw std::runtime_error(failed);
      render::HullFigure f = std::move(*ready);
      f.revision = ++hullRevision_;
      baseHull_ = std::move(f);
      hull_ = baseHull_;
      shownStations_.assign(1, 1e300);  // force updateActiveStations to redo the planes
      previewError_.clear();
    } catch (const std::exception& e) {
      previewError_ = e.what();
    }
  }
  const std::string sig = hullSignature();
  if (previewSig_.empty()) previewSig_ = sig;  // the figure given at start shows the case as it is
  if (sig != previewSig_ && preview_ == nullptr) {
    // Wait until the edit settles (typing a number changes it per key), then rebuild off the GUI thread.
    if (sig != pendingSig_) pendingSig_ = sig, pendingSince_ = ImGui::GetTime();
    if (ImGui::GetTime() - pendingSince_ < 0.3) return;
    cases::HullSource h;
    cases::ConditionInput c;
    if (!case_->hullInput(h, c)) return;
    int stations = 21;
    std::string spacing = "uniform";
    if (const cases::Param* p = case_->table().find("stations.count"))
      if (auto* v = std::get_if<int*>(&p->target)) stations = **v;
    if (const cases::Param* p = case_->table().find("stations.spacing"))
      if (auto* v = std::get_if<std::string*>(&p->target)) spacing = **v;
    previewSig_ = sig;
    auto job = std::make_shared<PreviewJob>();
    preview_ = job;
    ++runningJobs;
    std::thread([job, h, c, stations, spacing]() mutable {
      std::optional<render::HullFigure> f;
      std::string error;
      try {
        f = previewHullFigure(h, c, stations, spacing);
      } catch (const std::exception& e) {
        error = e.what();
      }
      {
        const std::lock_guard<std::mutex> lock(job->m);
        job->figure = std::move(f);
        job->error = error.empty() && !job->figure ? "preview failed" : error;
        job->done = true;
      }
      job.reset();    // the figure goes with the last owner (here when the window has closed)
      --runningJobs;  // after this only the lambda's copies of the inputs are freed
    }).detach();
  }
}

void WorkbenchUi::drawHullEditor(cases::ParamTable& table, bool locked) {
  if (table.find("hull.file") == nullptr) {
    ImGui::TextDisabled("this case has no hull parameters (the test double runs a box section)");
    return;
  }
  cases::Param* file = table.find("hull.file");
  auto* filePath = std::get_if<std::string*>(&file->target);
  ImGui::BeginDisabled(locked);
  ImGui::TextUnformatted("mesh");
  ImGui::SameLine();
  char buf[512];
  std::snprintf(buf, sizeof buf, "%s", filePath ? (*filePath)->c_str() : "");
  ImGui::SetNextItemWidth(std::max(80.f, ImGui::GetContentRegionAvail().x - 150.f * fonts_.scale));
  if (ImGui::InputTextWithHint("##hullfile", "(embedded default hull)", buf, sizeof buf, ImGuiInputTextFlags_EnterReturnsTrue) &&
      filePath)
    **filePath = buf, file->origin = "gui";
  ImGui::SameLine();
  if (ImGui::SmallButton(browsing_ ? "Close" : "Browse")) {
    browsing_ = !browsing_;
    if (browseDir_.empty()) {
      std::error_code ec;
      const std::filesystem::path f = filePath ? std::filesystem::path(**filePath) : std::filesystem::path();
      browseDir_ = f.has_parent_path() && std::filesystem::is_directory(f.parent_path(), ec)
                       ? std::filesystem::absolute(f.parent_path(), ec).string()
                       : std::filesystem::current_path(ec).string();
    }
    browseList_ = listDirectory(browseDir_);
  }
  ImGui::SameLine();
  if (ImGui::SmallButton("default") && filePath) **filePath = "", file->origin = "gui";
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the embedded default hull");
  if (!browse_dir.empty()) {  // opened from the command line
    browseDir_ = browse_dir, browsing_ = true, browseList_ = listDirectory(browseDir_);
    browse_dir.clear();
  }
  if (browsing_) {
    ImGui::TextDisabled("%s", browseDir_.c_str());
    if (ImGui::BeginChild("##browser", ImVec2(-1.f, 5.5f * ImGui::GetTextLineHeightWithSpacing()), true)) {
      std::string go;
      if (ImGui::Selectable("..")) go = std::filesystem::path(browseDir_).parent_path().string();
      for (const DirEntry& e : browseList_) {
        const std::string label = e.is_dir ? e.name + "/" : e.name;
        if (ImGui::Selectable(label.c_str())) {
          const std::string full = (std::filesystem::path(browseDir_) / e.name).string();
          if (e.is_dir) go = full;
          else if (filePath) **filePath = full, file->origin = "gui", browsing_ = false;
        }
      }
      if (!go.empty()) browseDir_ = go, browseList_ = listDirectory(browseDir_);
    }
    ImGui::EndChild();
  }
  if (ImGui::BeginTable("hullparams", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY | ImGuiTableFlags_SizingStretchProp,
                        ImVec2(0.f, std::max(6.f * ImGui::GetFrameHeightWithSpacing(),
                                             ImGui::GetContentRegionAvail().y - ImGui::GetTextLineHeightWithSpacing())))) {
    ImGui::TableSetupColumn("key", ImGuiTableColumnFlags_WidthStretch, 1.2f);
    ImGui::TableSetupColumn("value", ImGuiTableColumnFlags_WidthStretch, 1.0f);
    ImGui::TableSetupColumn("unit", ImGuiTableColumnFlags_WidthFixed, 34.f * fonts_.scale);
    std::string group;
    for (const std::string& key : hullPanelKeys()) {
      if (key == "hull.file") continue;  // above, with the browser
      cases::Param* p = table.find(key);
      if (p == nullptr) continue;
      const std::string g = key.substr(0, key.find('.'));
      if (g != group) {  // a tinted title row per table section
        group = g;
        ImGui::TableNextRow();
        ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg0, ImGui::GetColorU32(ImVec4(0.95f, 0.85f, 0.60f, 1.f)));
        ImGui::TableSetColumnIndex(0);
        ImGui::TextUnformatted(g == "hull" ? "mesh: units and axes" : g == "condition" ? "condition" : g == "bilge_keel" ? "bilge keel (both sides)" : "stations");
      }
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGui::TextUnformatted(p->key.c_str());
      if (ImGui::IsItemHovered() && !p->help.empty()) ImGui::SetTooltip("%s", p->help.c_str());
      ImGui::TableSetColumnIndex(1);
      ImGui::PushID(p->key.c_str());
      editParam(table, *p, message_);
      ImGui::PopID();
      ImGui::TableSetColumnIndex(2);
      ImGui::TextDisabled("%s", p->unit.c_str());
    }
    ImGui::EndTable();
  }
  ImGui::EndDisabled();
  if (!previewError_.empty()) ImGui::TextColored(ImVec4(0.75f, 0.1f, 0.1f, 1.f), "preview: %s", previewError_.c_str());
  else if (preview_ != nullptr) ImGui::TextDisabled("updating the 3-D view ...");
  else ImGui::TextDisabled("edits show in the 3-D view; Start runs them");
}

void WorkbenchUi::drawSectionPanel(const cases::RunSnapshot* liveSnap, int fbWidth, int fbHeight) {
  placeWindow(rects_.section);
  if (ImGui::Begin("Section flow  \xC2\xB7  seen from ahead, +y (port) to the right###Section", nullptr,
                   kPanel | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse)) {
    // Time slider over the kept snapshots; "live" follows the run.
    const int nh = static_cast<int>(history_.size());
    ImGui::Checkbox("live", &live_);
    ImGui::SameLine();
    ImGui::BeginDisabled(live_ || nh < 2);
    ImGui::SetNextItemWidth(std::max(80.f, ImGui::GetContentRegionAvail().x - 60.f * fonts_.scale));
    if (live_ || nh == 0) historyIndex_ = std::max(0, nh - 1);
    historyIndex_ = std::clamp(historyIndex_, 0, std::max(0, nh - 1));
    // A slider over time, not over the index: its look must not depend on how many snapshots
    // were kept (the window keeps more than a headless run that draws every 0.1 s).
    const float tFirst = nh > 0 ? static_cast<float>(history_.front()->t) : 0.f;
    const float tLast = nh > 0 ? static_cast<float>(history_.back()->t) : 1.f;
    float tPick = nh > 0 ? static_cast<float>(history_[static_cast<std::size_t>(historyIndex_)]->t) : 0.f;
    if (ImGui::SliderFloat("time", &tPick, tFirst, std::max(tLast, tFirst + 1e-6f), "t = %.3f s") && nh > 0) {
      const auto it = std::lower_bound(history_.begin(), history_.end(), static_cast<double>(tPick),
                                       [](const auto& h, double t) { return h->t < t; });
      historyIndex_ = static_cast<int>(std::min<std::ptrdiff_t>(it - history_.begin(), nh - 1));
    }
    ImGui::EndDisabled();
    const cases::RunSnapshot* snap = live_ || nh == 0 ? liveSnap : history_[static_cast<std::size_t>(historyIndex_)].get();
    if (snap != nullptr && !snap->stations.empty()) station_ = std::clamp(station_, 0, static_cast<int>(snap->stations.size()) - 1);
    const int n = snap != nullptr ? static_cast<int>(snap->stations.size()) : 0;
    ImGui::SetNextItemWidth(190.f * fonts_.scale);
    char current[64] = "none";
    if (n > 0) {
      const auto& st = snap->stations[static_cast<std::size_t>(station_)];
      std::snprintf(current, sizeof current, "St %ld  x = %.2f m", st.id, st.x);
    }
    if (ImGui::BeginCombo("station", current)) {
      for (int i = 0; i < n; ++i) {
        const auto& st = snap->stations[static_cast<std::size_t>(i)];
        char item[64];
        std::snprintf(item, sizeof item, "St %ld  x = %.2f m", st.id, st.x);
        if (ImGui::Selectable(item, i == station_)) station_ = i;
      }
      ImGui::EndCombo();
    }
    ImGui::SameLine();
    ImGui::Checkbox("contours", &showContours_);
    ImGui::SameLine();
    ImGui::Checkbox("blobs", &showBlobs_);
    ImGui::SameLine();
    ImGui::Checkbox("auto range", &autoRange_);
    ImGui::SameLine();
    ImGui::BeginDisabled(autoRange_);
    ImGui::SetNextItemWidth(90.f * fonts_.scale);
    ImGui::DragFloat("range", &vmax_, 0.01f * std::max(vmax_, 1e-3f), 1e-4f, 1e5f, "%.3g");
    ImGui::EndDisabled();

    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const ImVec2 p1(p0.x + std::max(60.f, avail.x), p0.y + std::max(60.f, avail.y));
    ImDrawList* dl = ImGui::GetWindowDrawList();
    if (n > 0) {
      if (snap != cachedSnap_ || snap->step != cachedStep_ || station_ != cachedStation_) {
        const auto& st = snap->stations[static_cast<std::size_t>(station_)];
        // A close window keeps the grid's resolution per metre near that of the full view.
        cachedFigure_ = sectionFigure(st, snap->hull_beam, snap->draft, section_window.empty() ? 160 : 240,
                                      section_window.empty() ? 100 : 160, section_window);
        cachedSnap_ = snap;
        cachedStep_ = snap->step;
        cachedStation_ = station_;
      }
      render::SectionFlowFigure& f = cachedFigure_;
      f.show_blobs = showBlobs_;
      f.show_contours = showContours_;
      f.opaque_fill = false;
      if (section_range > 0.f && !rangeApplied_) autoRange_ = false, vmax_ = section_range;  // once: the user may change it
      rangeApplied_ = true;
      if (autoRange_) {
        f.levels.vmax = render::symmetricRange(f.omega.v, 1e-3f);
        vmax_ = f.levels.vmax;
      } else {
        f.levels.vmax = std::max(vmax_, 1e-6f);
      }
      f.levels.bands = bands_;
      // The quiet middle band (most of the view) by a GL clear, the other bands by ImGui on top.
      f.middle_band_filled = f.show_contours && bands_ % 2 == 1;
      const render::PlotFrame frame = render::drawSectionFlow(dl, p0, p1, f, fonts_);
      if (f.middle_band_filled) {
        const ImVec4 a = render::contourArea(frame, f.omega);
        figureRenderer_.fillRect({a.x, a.y, a.z - a.x, a.w - a.y}, f.levels.colour(bands_ / 2), fbWidth, fbHeight);
      }
    } else {
      render::drawPlotAxes(dl, p0, p1, "no station yet", "y [m]", "z [m]", -1, 1, -1, 1, fonts_, true);
    }
    ImGui::Dummy(ImVec2(p1.x - p0.x, p1.y - p0.y));
  }
  ImGui::End();
}

void WorkbenchUi::drawTracesPanel(const cases::RunSnapshot* snap) {
  placeWindow(rects_.traces);
  if (ImGui::Begin("Traces###Traces", nullptr, kPanel | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse)) {
    ImGui::Checkbox("experiment", &showOverlay_);
    ImGui::SameLine();
    char path[512];
    std::snprintf(path, sizeof path, "%s", overlay_path.c_str());
    ImGui::SetNextItemWidth(std::max(80.f, ImGui::GetContentRegionAvail().x - 320.f * fonts_.scale));
    if (ImGui::InputText("##overlay", path, sizeof path)) overlay_path = path;
    ImGui::SameLine();
    if (ImGui::SmallButton("Load CSV")) {
      try {
        setOverlay(loadTraceCsv(overlay_path));
        message_ = "overlay: " + overlay_path;
      } catch (const std::exception& e) {
        message_ = e.what();
      }
    }
    ImGui::SameLine();
    if (ImGui::SmallButton("Ensemble")) loadEnsembleDir(overlay_path);  // the field holds a CSV or an ensemble directory
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("load the directory in the field as an ensemble (ssfsrvm run --seeds N --out DIR): its roll "
                        "mean and band here, its figures in the results panel");
    ImGui::SameLine();
    if (ImGui::SmallButton("Fit")) {
      time_.autofit = true;
      for (auto& y : traceY_) y.autofit = true;
    }

    ImGui::SameLine();
    ImGui::SetNextItemWidth(70.f * fonts_.scale);
    ImGui::DragFloat("shift [s]", &overlayShift_, 0.01f, -1e4f, 1e4f, "%.2f");
    ImGui::SameLine();
    ImGui::Checkbox("invert", &overlayInvert_);  // the record's heel sign may be the other way
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("plot the experiment's roll with the opposite sign");

    cases::TraceLog empty;
    std::array<render::LinePlot, 4> plots = tracePlots(snap != nullptr ? snap->trace : empty);
    // The time axis follows the run (all four share it); the experiment does not stretch it.
    if (time_.autofit) {
      double x0 = 0, x1 = 1, y0 = 0, y1 = 0;
      if (render::seriesRange(plots[0].series, 0, 0, false, x0, x1, y0, y1)) time_.lo = x0, time_.hi = x1;
      else time_.lo = 0, time_.hi = 1;
      if (snap != nullptr && snap->t_end > time_.lo) time_.hi = std::max(time_.hi, snap->t_end);
    }
    if (showOverlay_ && !overlay_.t.empty()) {
      render::PlotSeries o;
      o.label = overlay_.label;
      o.x = overlay_.t;
      for (float& t : o.x) t += overlayShift_;
      o.y = overlay_.roll_deg;
      if (overlayInvert_)
        for (float& v : o.y) v = -v;
      o.colour = render::Rgba{0.15f, 0.15f, 0.18f, 0.9f};
      o.width = 1.3f;
      o.dashed = true;
      plots[0].series.push_back(std::move(o));
    }
    if (results_.view().ensemble) {
      plots[0].bands.push_back(ensembleRollBand(results_.view()));
      plots[0].series.push_back(ensembleRollMean(results_.view()));
    }
    if (showPrediction_) {
      render::PlotSeries pred = predictedRollSeries(results_.view());
      if (!pred.x.empty()) plots[0].series.push_back(std::move(pred));
    }
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const float spacing = ImGui::GetStyle().ItemSpacing.y;
    const float lastExtra = std::round(ImGui::GetFontSize() * 0.9f) + 6.f * fonts_.scale;  // the bottom plot's time labels
    const float h = std::floor((avail.y - 3.f * spacing - lastExtra) / 4.f);
    for (int k = 0; k < 4; ++k) {
      render::PlotAxisView x = time_;
      x.autofit = false;
      const std::string id = "##trace" + std::to_string(k);
      if (render::plotWidget(id.c_str(), ImVec2(avail.x, h + (k == 3 ? lastExtra : 0.f)), plots[static_cast<std::size_t>(k)], x,
                             traceY_[static_cast<std::size_t>(k)], fonts_)) {
        if (traceY_[static_cast<std::size_t>(k)].autofit) time_.autofit = true;  // double click: fit all
        else time_.lo = x.lo, time_.hi = x.hi, time_.autofit = false;
      }
    }
  }
  ImGui::End();
}

void WorkbenchUi::drawResultsPanel() {
  placeWindow(rects_.results);
  if (ImGui::Begin("Results  \xC2\xB7  roll damping, PMM###Results", nullptr, kPanel | ImGuiWindowFlags_NoScrollbar)) {
    ImGui::Checkbox("Ikeda decay in the roll plot", &showPrediction_);
    drawResultsContents(results_.view(), fonts_, &pmm_, results_tab, &split_);
    if (!results_tab.empty() && ++resultsTabFrames_ >= 2) results_tab.clear();
  }
  ImGui::End();
}

bool WorkbenchUi::loadEnsembleDir(const std::string& dir) {
  try {
    EnsembleResult e = loadEnsemble(dir);
    message_ = "ensemble: " + dir + " (" + std::to_string(e.seeds_finished) + " seeds)";
    ensemble_path = dir;
    results_.setEnsemble(std::move(e));
    results_tab = "ensemble";
    return true;
  } catch (const std::exception& e) {
    message_ = e.what();
    return false;
  }
}

void WorkbenchUi::setOverlay(TraceOverlay overlay) {
  overlay_ = std::move(overlay);
  // A decay record starts before the release: put its largest heel at t = 0, where the run starts.
  std::size_t peak = 0;
  for (std::size_t i = 0; i < overlay_.roll_deg.size(); ++i)
    if (std::abs(overlay_.roll_deg[i]) > std::abs(overlay_.roll_deg[peak])) peak = i;
  overlayShift_ = overlay_.t.empty() ? 0.f : -overlay_.t[peak];
  // The results panel analyses the record as it does the run (time as read, roll in rad).
  analysis::DecayRecord rec;
  rec.source = overlay_.label;
  for (std::size_t i = 0; i < overlay_.t.size(); ++i) {
    if (!rec.t.empty() && !(overlay_.t[i] > rec.t.back())) continue;
    rec.t.push_back(overlay_.t[i]);
    rec.phi.push_back(overlay_.roll_deg[i] / kDeg);
  }
  results_.setExperiment(overlay_.label, std::move(rec));
}

render::Image cropImage(const render::Image& image, const render::RectF& rect, float scale) {
  const int x0 = std::clamp(static_cast<int>(std::lround(rect.x * scale)), 0, image.width);
  const int y0 = std::clamp(static_cast<int>(std::lround(rect.y * scale)), 0, image.height);
  const int x1 = std::clamp(static_cast<int>(std::lround((rect.x + rect.w) * scale)), x0, image.width);
  const int y1 = std::clamp(static_cast<int>(std::lround((rect.y + rect.h) * scale)), y0, image.height);
  render::Image out(x1 - x0, y1 - y0);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) out.set(x - x0, y - y0, image.at(x, y));
  return out;
}

void writeTracesCsv(const cases::TraceLog& trace, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw InputError(path, "cannot write");
  out << "t,sway,heave,roll_deg,pitch_deg\n";
  for (std::size_t i = 0; i < trace.size(); ++i) {
    const cases::TraceSample& s = trace[i];
    out << s.t << ',' << s.position[0] << ',' << s.position[1] << ',' << s.position[2] * kDeg << ','
        << s.position[3] * kDeg << '\n';
  }
}

}  // namespace ssfsrvm::workbench
