#include "render/figure_renderer.hpp"

#include "render/detail/math.hpp"
#include "render/detail/section_plot.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace ssfsrvm::render {

namespace {

const Rgba kBackgroundTop{0.975f, 0.980f, 0.988f, 1.f};
const Rgba kBackgroundBottom{0.848f, 0.874f, 0.910f, 1.f};

ImU32 toU32(const Rgba& c) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, c.a)); }

constexpr ImGuiWindowFlags kFixedWindow = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                          ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                          ImGuiWindowFlags_NoFocusOnAppearing |
                                          ImGuiWindowFlags_NoBringToFrontOnFocus;

std::size_t figureSignature(const HullFigure& f) {
  std::size_t h = 0;
  auto mix = [&h](std::size_t v) { h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2); };
  auto mixFloats = [&](const std::vector<float>& v) {
    mix(v.size());
    if (!v.empty()) {
      mix(std::hash<float>{}(v.front()));
      mix(std::hash<float>{}(v[v.size() / 2]));
      mix(std::hash<float>{}(v.back()));
    }
  };
  mix(f.meshes.size());
  for (const TriangleMesh& m : f.meshes) {
    mixFloats(m.xyz);
    mixFloats(m.normals);
    mix(std::hash<float>{}(m.colour.r + 2.f * m.colour.g + 4.f * m.colour.b + 8.f * m.colour.a));
  }
  mix(f.lines.size());
  for (const Polyline3& l : f.lines) mixFloats(l.xyz);
  mix(f.stations.size());
  for (const StationPlane& s : f.stations) mix(std::hash<float>{}(s.x));
  return h;
}

std::optional<ImVec2> project(const CameraMatrices& m, const Vec3f& p, const RectF& r) {
  const auto c = detail::transform(m.viewProj, p);
  if (c[3] <= 1e-6f) return std::nullopt;
  const float nx = c[0] / c[3];
  const float ny = c[1] / c[3];
  return ImVec2(r.x + (0.5f * nx + 0.5f) * r.w, r.y + (0.5f - 0.5f * ny) * r.h);
}

void centredText(ImDrawList* dl, ImFont* font, ImVec2 anchorBottomCentre, ImU32 col, const std::string& text) {
  const ImVec2 ts = font->CalcTextSizeA(font->FontSize, 1e9f, 0.f, text.c_str());
  const ImVec2 pos(std::round(anchorBottomCentre.x - 0.5f * ts.x), std::round(anchorBottomCentre.y - ts.y));
  // A soft halo keeps labels readable over geometry.
  const ImU32 halo = IM_COL32(255, 255, 255, 170);
  for (const ImVec2 d : {ImVec2(-1, 0), ImVec2(1, 0), ImVec2(0, -1), ImVec2(0, 1)})
    dl->AddText(font, font->FontSize, ImVec2(pos.x + d.x, pos.y + d.y), halo, text.c_str());
  dl->AddText(font, font->FontSize, pos, col, text.c_str());
}

void drawCaption(ImDrawList* dl, const UiFonts& fonts, const RectF& area, const std::string& title) {
  if (title.empty()) return;
  const float s = fonts.scale;
  const float x = area.x + 12.f * s;
  const float wrap = std::max(50.f, area.w - 24.f * s);
  float y = area.y + 10.f * s;
  std::string_view rest = title;
  for (bool first = true;; first = false) {  // first line bold, further lines regular; long lines wrap
    const std::size_t nl = rest.find('\n');
    const std::string line(rest.substr(0, nl));
    ImFont* f = first ? fonts.bold : fonts.regular;
    const ImU32 col = first ? IM_COL32(24, 30, 40, 255) : IM_COL32(70, 78, 92, 255);
    dl->AddText(f, f->FontSize, ImVec2(x, y), col, line.c_str(), nullptr, wrap);
    y += f->CalcTextSizeA(f->FontSize, 1e9f, wrap, line.c_str()).y + 3.f * s;
    if (nl == std::string_view::npos) break;
    rest.remove_prefix(nl + 1);
  }
}

void drawAxesTriad(ImDrawList* dl, const UiFonts& fonts, const RectF& area, const OrbitCamera& cam) {
  const float s = fonts.scale;
  const float len = 26.f * s;
  const ImVec2 o(area.x + 20.f * s + len, area.y + area.h - 20.f * s - len);
  const detail::CameraFrame f = detail::cameraFrame(cam);
  struct Axis {
    Vec3f dir;
    const char* name;
    ImU32 col;
  };
  Axis axes[3] = {{{1.f, 0.f, 0.f}, "x", IM_COL32(200, 52, 52, 255)},
                  {{0.f, 1.f, 0.f}, "y", IM_COL32(40, 150, 70, 255)},
                  {{0.f, 0.f, 1.f}, "z", IM_COL32(40, 90, 210, 255)}};
  std::sort(std::begin(axes), std::end(axes),
            [&](const Axis& a, const Axis& b) { return detail::dot(a.dir, f.forward) > detail::dot(b.dir, f.forward); });
  dl->AddCircleFilled(o, len + 12.f * s, IM_COL32(255, 255, 255, 120), 32);
  for (const Axis& a : axes) {
    const ImVec2 d(detail::dot(a.dir, f.right), -detail::dot(a.dir, f.up));
    const ImVec2 tip(o.x + d.x * len, o.y + d.y * len);
    dl->AddLine(o, tip, a.col, 2.f * s);
    dl->AddCircleFilled(tip, 2.5f * s, a.col, 12);
    const ImVec2 ts = fonts.regular->CalcTextSizeA(fonts.regular->FontSize, 1e9f, 0.f, a.name);
    const float lx = o.x + d.x * (len + 8.f * s) - 0.5f * ts.x;
    const float ly = o.y + d.y * (len + 8.f * s) - 0.5f * ts.y;
    dl->AddText(fonts.regular, fonts.regular->FontSize, ImVec2(lx, ly), a.col, a.name);
  }
}

/// Width the info window needs to show its table rows and headings unwrapped (plain lines and
/// the hint wrap).
float infoContentWidth(const HullFigure& figure, const UiFonts& fonts) {
  const ImGuiStyle& st = ImGui::GetStyle();
  auto width = [](ImFont* f, const char* b, const char* e) { return f->CalcTextSizeA(f->FontSize, 1e9f, 0.f, b, e).x; };
  float names = 0.f, values = 0.f, headings = 0.f;
  for (const std::string& line : figure.info_lines) {
    const char* b = line.c_str();
    const std::size_t tab = line.find('\t');
    if (tab != std::string::npos) {
      names = std::max(names, width(fonts.regular, b, b + tab));
      values = std::max(values, width(fonts.regular, b + tab + 1, b + line.size()));
    } else if (line.rfind("# ", 0) == 0) {
      headings = std::max(headings, width(fonts.bold, b + 2, b + line.size()));
    }
  }
  const float table = names + values + 4.f * st.CellPadding.x + 3.f * st.ItemSpacing.x;
  return std::ceil(std::max(table, headings) + 2.f * st.WindowPadding.x + 2.f * st.WindowBorderSize + 2.f);
}

void drawInfoWindow(const HullFigure& figure, const ViewState& view, const FigureLayout& layout, const UiFonts& fonts) {
  ImGui::SetNextWindowPos(ImVec2(layout.info.x, layout.info.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(layout.info.w, layout.info.h), ImGuiCond_Always);
  // No scroll bar (clean screenshots); the mouse wheel still scrolls content that does not fit.
  if (ImGui::Begin("Particulars", nullptr, kFixedWindow | ImGuiWindowFlags_NoScrollbar)) {
    int tableId = 0;
    bool inTable = false;
    auto endTable = [&] {
      if (inTable) ImGui::EndTable();
      inTable = false;
    };
    for (const std::string& line : figure.info_lines) {
      const std::size_t tab = line.find('\t');
      if (tab != std::string::npos) {
        if (!inTable) {
          const std::string id = "info" + std::to_string(tableId++);
          inTable = ImGui::BeginTable(id.c_str(), 2, ImGuiTableFlags_RowBg);
          if (inTable) {  // names keep their width, values take the rest, right-aligned
            ImGui::TableSetupColumn("name", ImGuiTableColumnFlags_WidthFixed);
            ImGui::TableSetupColumn("value", ImGuiTableColumnFlags_WidthStretch);
          }
        }
        if (inTable) {
          ImGui::TableNextRow();
          ImGui::TableSetColumnIndex(0);
          ImGui::TextUnformatted(line.c_str(), line.c_str() + tab);
          ImGui::TableSetColumnIndex(1);
          const char* value = line.c_str() + tab + 1;
          const float w = ImGui::CalcTextSize(value).x;
          const float avail = ImGui::GetContentRegionAvail().x;
          if (w < avail) ImGui::SetCursorPosX(ImGui::GetCursorPosX() + avail - w);
          ImGui::TextUnformatted(value);
        }
        continue;
      }
      endTable();
      if (line.empty()) {
        ImGui::Separator();
      } else if (line.rfind("# ", 0) == 0) {
        ImGui::PushFont(fonts.bold);
        ImGui::TextUnformatted(line.c_str() + 2);
        ImGui::PopFont();
      } else {
        ImGui::TextWrapped("%s", line.c_str());
      }
    }
    endTable();
    if (!view.hint.empty()) {
      const float wrap = ImGui::GetContentRegionAvail().x;
      const float h = ImGui::CalcTextSize(view.hint.c_str(), nullptr, false, wrap).y;
      const float bottom = ImGui::GetWindowHeight() - ImGui::GetStyle().WindowPadding.y - h;
      if (bottom > ImGui::GetCursorPosY()) ImGui::SetCursorPosY(bottom);
      ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
      ImGui::TextWrapped("%s", view.hint.c_str());
      ImGui::PopStyleColor();
    }
  }
  ImGui::End();
}

void drawSectionsWindow(const HullFigure& figure, const ViewState& view, const FigureLayout& layout,
                        const UiFonts& fonts) {
  ImGui::SetNextWindowPos(ImVec2(layout.sections.x, layout.sections.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(layout.sections.w, layout.sections.h), ImGuiCond_Always);
  const ImGuiWindowFlags flags = kFixedWindow | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse;
  if (ImGui::Begin("Sections  \xC2\xB7  seen from ahead, +y (port) to the right###Sections", nullptr, flags)) {
    const float s = fonts.scale;
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const int n = static_cast<int>(figure.sections.size());
    const float gap = 8.f * s;

    detail::PlotRange common;
    detail::PlotRange largest;  // for the grid choice: the biggest range any panel shows
    for (const SectionPanel& p : figure.sections) {
      const detail::PlotRange r = detail::sectionRange(p);
      common = detail::unite(common, r);
      if (r.valid && (!largest.valid || (r.y1 - r.y0) * (r.z1 - r.z0) > (largest.y1 - largest.y0) * (largest.z1 - largest.z0)))
        largest = r;
    }
    const detail::PlotRange& sizing = view.sections_common_scale ? common : largest;
    const float dy = sizing.valid ? std::max(1e-6f, sizing.y1 - sizing.y0) : 1.f;
    const float dz = sizing.valid ? std::max(1e-6f, sizing.z1 - sizing.z0) : 1.f;

    // Choose the column count that gives the largest plot scale (equal axes), preferring
    // fewer rows on ties; panels narrower than ~120 px are not considered unless unavoidable.
    const ImVec2 inset = detail::sectionPanelInsets(fonts);
    int cols = 1;
    float bestScale = -1.f;
    for (int c = 1; c <= n; ++c) {
      const int r = (n + c - 1) / c;
      const float pw = (avail.x - gap * static_cast<float>(c - 1)) / static_cast<float>(c);
      const float ph = (avail.y - gap * static_cast<float>(r - 1)) / static_cast<float>(r);
      if (pw < 120.f * s && c > 1) break;
      const float k = std::min((pw - inset.x) / dy, (ph - inset.y) / dz);
      if (k > bestScale * 1.02f) {
        bestScale = k;
        cols = c;
      }
    }
    const int rows = (n + cols - 1) / cols;
    const float pw = (avail.x - gap * static_cast<float>(cols - 1)) / static_cast<float>(cols);
    const float ph = (avail.y - gap * static_cast<float>(rows - 1)) / static_cast<float>(rows);

    ImDrawList* dl = ImGui::GetWindowDrawList();
    for (int i = 0; i < n; ++i) {
      const int r = i / cols;
      const int c = i % cols;
      const ImVec2 p0(std::round(origin.x + static_cast<float>(c) * (pw + gap)),
                      std::round(origin.y + static_cast<float>(r) * (ph + gap)));
      const ImVec2 p1(std::round(p0.x + pw), std::round(p0.y + ph));
      const SectionPanel& panel = figure.sections[static_cast<std::size_t>(i)];
      detail::drawSectionPanel(dl, p0, p1, panel,
                               view.sections_common_scale ? common : detail::sectionRange(panel), fonts);
    }
    ImGui::Dummy(ImVec2(std::max(1.f, avail.x), std::max(1.f, avail.y)));
  }
  ImGui::End();
}

}  // namespace

FigureLayout computeFigureLayout(const HullFigure& figure, const ViewState& view, float W, float H, float s,
                                 float infoContentWidth) {
  FigureLayout l;
  const float m = std::round(8.f * s);
  l.sections_visible = view.show_sections && !figure.sections.empty();
  l.info_visible = view.show_info && (!figure.info_lines.empty() || !view.hint.empty());
  const float sectionsH = l.sections_visible ? std::round(std::clamp(0.40f * H, std::min(170.f * s, 0.6f * H), 0.6f * H)) : 0.f;
  const float wanted = infoContentWidth > 0.f ? infoContentWidth : 0.25f * W;
  const float infoW = l.info_visible ? std::round(std::clamp(wanted, std::min(190.f * s, 0.34f * W), 0.34f * W)) : 0.f;
  l.view3d = RectF{0.f, 0.f, W - (l.info_visible ? infoW + m : 0.f), H - (l.sections_visible ? sectionsH + m : 0.f)};
  l.info = RectF{W - infoW - m, m, infoW, std::max(1.f, l.view3d.h - m)};
  l.sections = RectF{m, H - sectionsH - m, W - 2.f * m, sectionsH};
  return l;
}

FigureRenderer::FigureRenderer(const GlApi& gl, UiFonts fonts, int msaaSamples) : gl_(gl), fonts_(fonts), scene_(gl) {
  scene_.setMultisample(msaaSamples);
}

FigureRenderer::~FigureRenderer() {
  if (cacheFbo_ != 0) gl_.DeleteFramebuffers(1, &cacheFbo_);
  if (cacheColour_ != 0) gl_.DeleteRenderbuffers(1, &cacheColour_);
}

void FigureRenderer::ensureUploaded(const HullFigure& figure) {
  const std::size_t sig = figureSignature(figure);
  if (uploadedFigure_ == &figure && uploadedRevision_ == figure.revision && uploadedSignature_ == sig) return;
  scene_.upload(figure);
  uploadedFigure_ = &figure;
  uploadedRevision_ = figure.revision;
  uploadedSignature_ = sig;
}

void FigureRenderer::draw(const HullFigure& figure, const ViewState& view, int fbWidth, int fbHeight) {
  if (fbWidth <= 0 || fbHeight <= 0) return;
  UiFonts fonts = fonts_;
  if (fonts.regular == nullptr) fonts.regular = ImGui::GetFont();
  if (fonts.bold == nullptr) fonts.bold = fonts.regular;

  const ImGuiIO& io = ImGui::GetIO();
  const float W = io.DisplaySize.x > 0.f ? io.DisplaySize.x : static_cast<float>(fbWidth);
  const float H = io.DisplaySize.y > 0.f ? io.DisplaySize.y : static_cast<float>(fbHeight);
  const float infoWidth = view.show_info ? infoContentWidth(figure, fonts) : 0.f;
  const FigureLayout layout = computeFigureLayout(figure, view, W, H, fonts.scale, infoWidth);
  lastLayout_ = layout;

  drawBackdrop(fbWidth, fbHeight);
  drawView3d(figure, view, layout.view3d, fbWidth, fbHeight);

  if (layout.info_visible) drawInfoWindow(figure, view, layout, fonts);
  if (layout.sections_visible) drawSectionsWindow(figure, view, layout, fonts);
}

void FigureRenderer::drawBackdrop(int fbWidth, int fbHeight, bool gradient) {
  if (fbWidth <= 0 || fbHeight <= 0) return;
  scene_.drawBackground(fbWidth, fbHeight, kBackgroundTop, kBackgroundBottom, gradient);
}

Rgba FigureRenderer::backdropColour() { return kBackgroundBottom; }

void FigureRenderer::fillRect(const RectF& a, Rgba colour, int fbWidth, int fbHeight) {
  if (fbWidth <= 0 || fbHeight <= 0 || a.w <= 0.f || a.h <= 0.f) return;
  const ImGuiIO& io = ImGui::GetIO();
  const float fx = static_cast<float>(fbWidth) / (io.DisplaySize.x > 0.f ? io.DisplaySize.x : static_cast<float>(fbWidth));
  const float fy = static_cast<float>(fbHeight) / (io.DisplaySize.y > 0.f ? io.DisplaySize.y : static_cast<float>(fbHeight));
  const int x0 = static_cast<int>(std::lround(a.x * fx)), x1 = static_cast<int>(std::lround((a.x + a.w) * fx));
  const int top = static_cast<int>(std::lround(a.y * fy)), bottom = static_cast<int>(std::lround((a.y + a.h) * fy));
  gl_.Enable(GL_SCISSOR_TEST);
  gl_.Scissor(x0, fbHeight - bottom, x1 - x0, bottom - top);
  gl_.ClearColor(colour.r, colour.g, colour.b, 1.f);
  gl_.Clear(GL_COLOR_BUFFER_BIT);
  gl_.Disable(GL_SCISSOR_TEST);
}

void FigureRenderer::drawView3d(const HullFigure& figure, const ViewState& view, const RectF& a, int fbWidth,
                                int fbHeight) {
  if (fbWidth <= 0 || fbHeight <= 0 || a.w <= 0.f || a.h <= 0.f) return;
  UiFonts fonts = fonts_;
  if (fonts.regular == nullptr) fonts.regular = ImGui::GetFont();
  if (fonts.bold == nullptr) fonts.bold = fonts.regular;
  const ImGuiIO& io = ImGui::GetIO();
  const float W = io.DisplaySize.x > 0.f ? io.DisplaySize.x : static_cast<float>(fbWidth);
  const float H = io.DisplaySize.y > 0.f ? io.DisplaySize.y : static_cast<float>(fbHeight);
  const float fx = static_cast<float>(fbWidth) / W;
  const float fy = static_cast<float>(fbHeight) / H;
  lastLayout_.view3d = a;
  ensureUploaded(figure);

  const float aspect = a.h > 0.f ? a.w / a.h : 1.f;
  OrbitCamera cam = view.camera;
  cam.elevation_deg = std::clamp(cam.elevation_deg, -89.f, 89.f);
  if (view.auto_fit) cam = fitCamera(cam, scene_.bounds(), aspect, 0.94f);
  lastCamera_ = cam;
  const CameraMatrices mats = cameraMatrices(cam, aspect, scene_.bounds());

  PixelViewport vp;
  vp.x = static_cast<int>(std::lround(a.x * fx));
  vp.w = static_cast<int>(std::lround((a.x + a.w) * fx)) - vp.x;
  const int top = static_cast<int>(std::lround(a.y * fy));
  const int bottom = static_cast<int>(std::lround((a.y + a.h) * fy));
  vp.y = fbHeight - bottom;
  vp.h = bottom - top;
  if (!cacheEnabled_) {
    scene_.draw(mats, vp, fx * fonts.scale);
  } else {
    std::size_t key = figureSignature(figure);
    auto mix = [&key](std::size_t v) { key ^= v + 0x9e3779b97f4a7c15ull + (key << 6) + (key >> 2); };
    for (float f : {cam.azimuth_deg, cam.elevation_deg, cam.distance, cam.target[0], cam.target[1], cam.target[2],
                    cam.fov_y_deg, fx * fonts.scale})
      mix(std::hash<float>{}(f));
    for (int v : {vp.x, vp.y, vp.w, vp.h, fbWidth, fbHeight}) mix(std::hash<int>{}(v));
    mix(figure.revision);
    mix(reinterpret_cast<std::uintptr_t>(&figure));
    GLint target = 0, previousRead = 0;
    gl_.GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
    gl_.GetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previousRead);
    gl_.Disable(GL_SCISSOR_TEST);  // blits are scissored
    if (cacheValid_ && key == cacheKey_ && cacheW_ == vp.w && cacheH_ == vp.h) {
      gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, cacheFbo_);
      gl_.BlitFramebuffer(0, 0, vp.w, vp.h, vp.x, vp.y, vp.x + vp.w, vp.y + vp.h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    } else {
      scene_.draw(mats, vp, fx * fonts.scale);
      gl_.Disable(GL_SCISSOR_TEST);
      if (cacheW_ != vp.w || cacheH_ != vp.h || cacheFbo_ == 0) {
        if (cacheFbo_ == 0) gl_.GenFramebuffers(1, &cacheFbo_);
        if (cacheColour_ == 0) gl_.GenRenderbuffers(1, &cacheColour_);
        gl_.BindRenderbuffer(GL_RENDERBUFFER, cacheColour_);
        gl_.RenderbufferStorageMultisample(GL_RENDERBUFFER, 0, GL_RGBA8, vp.w, vp.h);
        gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, cacheFbo_);
        gl_.FramebufferRenderbuffer(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, cacheColour_);
        cacheW_ = vp.w;
        cacheH_ = vp.h;
      }
      gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(target));
      gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, cacheFbo_);
      cacheValid_ = gl_.CheckFramebufferStatus(GL_DRAW_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
      if (cacheValid_)
        gl_.BlitFramebuffer(vp.x, vp.y, vp.x + vp.w, vp.y + vp.h, 0, 0, vp.w, vp.h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
      cacheKey_ = key;
    }
    gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(target));
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(previousRead));
  }

  // 2-D overlays on the 3-D view (behind the windows).
  ImDrawList* bg = ImGui::GetBackgroundDrawList();
  bg->PushClipRect(ImVec2(a.x, a.y), ImVec2(a.x + a.w, a.y + a.h), true);
  if (view.show_labels) {
    for (const StationPlane& st : figure.stations) {
      if (st.label.empty()) continue;
      const auto p = project(mats, {st.x, 0.5f * (st.y_min + st.y_max), st.z_max}, a);
      if (p) centredText(bg, fonts.regular, ImVec2(p->x, p->y - 3.f * fonts.scale), toU32(st.outline), st.label);
    }
    for (const Label3& lb : figure.labels) {
      const auto p = project(mats, lb.position, a);
      if (p) centredText(bg, fonts.regular, ImVec2(p->x, p->y - 3.f * fonts.scale), toU32(lb.colour), lb.text);
    }
  }
  if (view.show_axes) drawAxesTriad(bg, fonts, a, cam);
  drawCaption(bg, fonts, a, figure.title);
  bg->PopClipRect();
}

void drawHullFigure(FigureRenderer& renderer, const HullFigure& figure, const ViewState& view, int fbWidth,
                    int fbHeight) {
  renderer.draw(figure, view, fbWidth, fbHeight);
}

}  // namespace ssfsrvm::render
