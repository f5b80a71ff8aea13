#include "app/workbench/pmm_panel.hpp"

#include "solver/analysis/csv.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ssfsrvm::workbench {

namespace {

std::string num(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

bool isCsv(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e == ".csv" || e == ".txt" || e == ".dat";
}

}  // namespace

PmmInput::PmmInput() {
  test.motion = analysis::PmmMotion::PureSway;
  test.u = 0.599, test.y_max = 0.2, test.period = 20, test.lpp = 3.984, test.draft = 0.163, test.rho = 1000, test.t_start = 0;
}

PmmView analysePmmRecord(const PmmInput& in) {
  PmmView v;
  v.input = in;
  v.label = std::filesystem::path(in.path).filename().string();
  v.reference = matchPmmReference(in.h_over_t, in.test.u, in.test.motion);
  if (in.path.empty()) {
    v.status = "no record loaded";
    return v;
  }
  try {
    // As `ssfsrvm analyze pmm` reads it (app/cli/analyze_command.cpp).
    const analysis::Table table = analysis::readTable(in.path);
    analysis::PmmRecord rec;
    rec.t = table.numbers(in.time_column);
    rec.sway_force = table.numbers(in.force_column);
    rec.yaw_moment = table.numbers(in.moment_column);
    if (!in.heave_column.empty() && table.has(in.heave_column)) rec.heave = table.numbers(in.heave_column);
    if (!in.pitch_column.empty() && table.has(in.pitch_column)) rec.pitch = table.numbers(in.pitch_column);
    v.t = rec.t;
    v.force = rec.sway_force;
    v.result = analysis::analysePmm(in.test, rec);
  } catch (const std::exception& e) {
    v.status = e.what();
  }
  return v;
}

std::vector<PmmRow> pmmRows(const PmmView& v) {
  const bool sway = v.input.test.motion == analysis::PmmMotion::PureSway;
  const analysis::PmmResult* r = v.result ? &*v.result : nullptr;
  const PmmReference* x = v.reference;
  auto row = [](const char* name, const char* fmt, std::optional<double> got, std::optional<double> exp) {
    PmmRow out{name, got ? num(fmt, *got) : "--", exp ? num(fmt, *exp) : "--", "--"};
    if (got && exp && *exp != 0) out.difference = num("%+.1f %%", 100.0 * (*got - *exp) / std::abs(*exp));
    return out;
  };
  auto opt = [r](double value) { return r ? std::optional<double>(value) : std::nullopt; };
  std::vector<PmmRow> rows;
  // The CLI's formats: 5 decimals for the derivatives, 6 for sinkage and trim.
  rows.push_back(row(sway ? "Y'v" : "Y'r", "%.5f", opt(r ? r->y_rate : 0), x ? x->yv : std::nullopt));
  rows.push_back(row(sway ? "Y'vdot" : "Y'rdot", "%.5f", opt(r ? r->y_acc : 0), x ? x->yvdot : std::nullopt));
  rows.push_back(row(sway ? "N'v" : "N'r", "%.5f", opt(r ? r->n_rate : 0), x ? x->nv : std::nullopt));
  rows.push_back(row(sway ? "N'vdot" : "N'rdot", "%.5f", opt(r ? r->n_acc : 0), x ? x->nvdot : std::nullopt));
  rows.push_back(row("sinkage'", "%.6f", r ? r->sinkage : std::nullopt, x ? x->sinkage : std::nullopt));
  rows.push_back(row("trim' [rad]", "%.6f", r ? r->trim : std::nullopt, x ? x->trim : std::nullopt));
  return rows;
}

render::LinePlot pmmForcePlot(const PmmView& v) {
  render::LinePlot p;
  p.title = "sway force Y";
  p.x_label = "t [s]";
  p.y_label = "Y [N]";
  p.opaque_fill = false;
  if (v.t.empty()) return p;
  render::PlotSeries m;
  m.label = "measured";
  m.colour = {0.15f, 0.15f, 0.18f, 0.9f};
  m.width = 1.2f;
  for (std::size_t i = 0; i < v.t.size(); ++i) m.x.push_back(static_cast<float>(v.t[i])), m.y.push_back(static_cast<float>(v.force[i]));
  p.series.push_back(std::move(m));
  if (v.result) {
    const analysis::Harmonic& h = v.result->y_fit;
    const double w = v.result->omega;
    render::PlotSeries f;
    f.label = "1st harmonic (" + std::to_string(h.periods) + (h.periods == 1 ? " period)" : " periods)");
    f.colour = {0.80f, 0.20f, 0.10f, 1.f};
    f.width = 1.6f;
    f.dashed = true;
    const int n = 200 * std::max(1, h.periods);
    for (int k = 0; k <= n; ++k) {
      const double t = h.t0 + (h.t1 - h.t0) * k / n;
      f.x.push_back(static_cast<float>(t));
      f.y.push_back(static_cast<float>(h.mean + h.cos * std::cos(w * t) + h.sin * std::sin(w * t)));
    }
    p.series.push_back(std::move(f));
  }
  return p;
}

std::vector<std::string> listCsvFiles(const std::filesystem::path& dir, std::vector<bool>* isDir) {
  std::vector<std::pair<bool, std::string>> items;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, std::filesystem::directory_options::skip_permission_denied, ec)) {
    std::error_code ec2;
    const bool d = e.is_directory(ec2);
    if (d || isCsv(e.path())) items.emplace_back(!d, e.path().filename().string());  // folders first
  }
  std::sort(items.begin(), items.end());
  std::vector<std::string> names;
  if (isDir != nullptr) isDir->clear();
  for (const auto& [file, name] : items) {
    names.push_back(name);
    if (isDir != nullptr) isDir->push_back(!file);
  }
  return names;
}

void drawPmmResults(const PmmView& v, const render::UiFonts& fonts) {
  const float s = fonts.scale;
  if (ImGui::BeginTable("pmm", 4, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingStretchProp)) {
    ImGui::TableSetupColumn(v.input.test.motion == analysis::PmmMotion::PureSway ? "pure sway" : "pure yaw",
                            ImGuiTableColumnFlags_WidthStretch, 1.0f);
    ImGui::TableSetupColumn("record", ImGuiTableColumnFlags_WidthStretch, 1.0f);
    ImGui::TableSetupColumn("measured", ImGuiTableColumnFlags_WidthStretch, 1.0f);
    ImGui::TableSetupColumn("diff.", ImGuiTableColumnFlags_WidthStretch, 0.8f);
    ImGui::TableHeadersRow();
    for (const PmmRow& r : pmmRows(v)) {
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGui::TextUnformatted(r.name.c_str());
      ImGui::TableSetColumnIndex(1);
      ImGui::TextUnformatted(r.computed.c_str());
      ImGui::TableSetColumnIndex(2);
      ImGui::TextUnformatted(r.experiment.c_str());
      ImGui::TableSetColumnIndex(3);
      ImGui::TextUnformatted(r.difference.c_str());
    }
    ImGui::EndTable();
  }
  if (!v.status.empty()) ImGui::TextColored(ImVec4(0.75f, 0.1f, 0.1f, 1.f), "%s", v.status.c_str());
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
  if (v.result)
    ImGui::TextWrapped("%d periods, %.1f..%.1f s; Y residual %.3g N rms", v.result->y_fit.periods, v.result->y_fit.t0,
                       v.result->y_fit.t1, v.result->y_fit.residual);
  if (v.reference != nullptr)
    ImGui::TextWrapped("measured: DTC test %s (h/T %.1f, u %.3f m/s), %s", v.reference->test.c_str(), v.reference->h_over_t,
                       v.reference->u, v.reference->source.c_str());
  else
    ImGui::TextWrapped("no measured values for h/T %.2f, u %.3f m/s%s", v.input.h_over_t, v.input.test.u,
                       v.input.test.motion == analysis::PmmMotion::PureSway ? "" : " (pure yaw)");
  ImGui::PopStyleColor();
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const ImVec2 p1(p0.x + std::max(60.f, avail.x), p0.y + std::max(60.f * s, avail.y));
  render::LinePlot plot = pmmForcePlot(v);
  if (p1.y - p0.y < 130.f * s) {  // too short for a legend over the curves: say it here
    plot.show_legend = false;
    plot.title = "Y: measured (grey), 1st harmonic (red)";
  }
  ImDrawList* dl = ImGui::GetWindowDrawList();
  render::PlotAxisView x, y;
  if (plot.series.empty())
    render::drawPlotAxes(dl, p0, p1, plot.title, plot.x_label, plot.y_label, 0, 20, -1, 1, fonts, false, true, 0.f, false);
  else
    render::drawLinePlot(dl, p0, p1, plot, x, y, fonts);
  ImGui::Dummy(ImVec2(p1.x - p0.x, p1.y - p0.y));
}

void PmmPanel::load(const std::string& path) {
  input_.path = path;
  view_ = analysePmmRecord(input_);
}

void PmmPanel::draw(const render::UiFonts& fonts) {
  const float s = fonts.scale;
  char buf[512];
  std::snprintf(buf, sizeof buf, "%s", input_.path.c_str());
  const ImGuiStyle& st = ImGui::GetStyle();
  const float buttons = ImGui::CalcTextSize("Browse").x + ImGui::CalcTextSize("Analyse").x + 4.f * st.FramePadding.x + 2.f * st.ItemSpacing.x;
  ImGui::SetNextItemWidth(std::max(60.f, ImGui::GetContentRegionAvail().x - buttons - 2.f * s));
  bool analyse = false;
  if (ImGui::InputTextWithHint("##pmmfile", "PMM record (CSV: t, Y, N[, heave, pitch])", buf, sizeof buf,
                               ImGuiInputTextFlags_EnterReturnsTrue))
    input_.path = buf, analyse = true;
  else if (ImGui::IsItemEdited())
    input_.path = buf;
  ImGui::SameLine();
  if (ImGui::SmallButton(browsing_ ? "Close" : "Browse")) {
    browsing_ = !browsing_;
    if (browseDir_.empty()) {
      std::error_code ec;
      const std::filesystem::path f(input_.path);
      browseDir_ = f.has_parent_path() && std::filesystem::is_directory(f.parent_path(), ec)
                       ? std::filesystem::absolute(f.parent_path(), ec).string()
                       : std::filesystem::current_path(ec).string();
    }
    browseNames_ = listCsvFiles(browseDir_, &browseIsDir_);
  }
  ImGui::SameLine();
  if (ImGui::SmallButton("Analyse")) analyse = true;
  if (!browse_dir.empty()) {  // opened from the command line
    browseDir_ = browse_dir, browsing_ = true, browseNames_ = listCsvFiles(browseDir_, &browseIsDir_);
    browse_dir.clear();
  }
  if (browsing_) {
    ImGui::TextDisabled("%s", browseDir_.c_str());
    if (ImGui::BeginChild("##pmmbrowser", ImVec2(-1.f, 4.5f * ImGui::GetTextLineHeightWithSpacing()), true)) {
      std::string go;
      if (ImGui::Selectable("..")) go = std::filesystem::path(browseDir_).parent_path().string();
      for (std::size_t i = 0; i < browseNames_.size(); ++i) {
        const std::string label = browseIsDir_[i] ? browseNames_[i] + "/" : browseNames_[i];
        if (ImGui::Selectable(label.c_str())) {
          const std::string full = (std::filesystem::path(browseDir_) / browseNames_[i]).string();
          if (browseIsDir_[i]) go = full;
          else input_.path = full, browsing_ = false, analyse = true;
        }
      }
      if (!go.empty()) browseDir_ = go, browseNames_ = listCsvFiles(browseDir_, &browseIsDir_);
    }
    ImGui::EndChild();
  }
  // The test: three label + field pairs per row, widths from the panel's (no table: its
  // first frame has no column widths yet).
  {
    const float spacing = ImGui::GetStyle().ItemSpacing.x;
    const float labelW = ImGui::CalcTextSize("y_max").x;
    const float fieldW = std::max(30.f * s, std::floor((ImGui::GetContentRegionAvail().x - 3.f * labelW - 5.f * spacing) / 3.f));
    int col = 0;
    auto field = [&](const char* name, double* v, const char* tip) {
      if (col % 3 != 0) ImGui::SameLine();
      ImGui::AlignTextToFramePadding();
      ImGui::TextUnformatted(name);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tip);
      ImGui::SameLine(0.f, labelW - ImGui::CalcTextSize(name).x + spacing);
      ImGui::SetNextItemWidth(fieldW);
      ImGui::PushID(name);
      if (ImGui::InputDouble("##v", v, 0, 0, "%.4g", ImGuiInputTextFlags_EnterReturnsTrue)) analyse = true;
      ImGui::PopID();
      ++col;
    };
    field("u", &input_.test.u, "carriage speed [m/s]");
    field("y_max", &input_.test.y_max, "sway amplitude [m]");
    field("T", &input_.test.period, "motion period [s]");
    field("Lpp", &input_.test.lpp, "length between perpendiculars [m]");
    field("T_m", &input_.test.draft, "draft of the non-dimensional forms [m] (seed 001's tables: forces over 0.5 rho u^2 Lpp T)");
    field("h/T", &input_.h_over_t, "water depth over draft: picks the measured values");
    field("t0", &input_.test.t_start, "start of the analysis window [s]");
  }
  bool yaw = input_.test.motion == analysis::PmmMotion::PureYaw;
  if (ImGui::Checkbox("pure yaw", &yaw)) {
    input_.test.motion = yaw ? analysis::PmmMotion::PureYaw : analysis::PmmMotion::PureSway;
    analyse = true;
  }
  if (analyse) view_ = analysePmmRecord(input_);
  drawPmmResults(view_, fonts);
}

}  // namespace ssfsrvm::workbench
