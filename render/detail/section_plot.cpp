#include "render/detail/section_plot.hpp"

#include "render/detail/plot_style.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace ssfsrvm::render::detail {

namespace {

const ImU32 kCentreLine = IM_COL32(150, 156, 166, 255);
const ImU32 kWater = IM_COL32(64, 140, 230, 34);
const ImU32 kWaterline = IM_COL32(24, 96, 214, 255);

void dashedHLine(ImDrawList* dl, float x0, float x1, float y, ImU32 col, float dash, float gap, float thickness) {
  for (float x = x0; x < x1; x += dash + gap) dl->AddLine(ImVec2(x, y), ImVec2(std::min(x + dash, x1), y), col, thickness);
}

void dashedVLine(ImDrawList* dl, float x, float y0, float y1, ImU32 col, float dash, float gap, float thickness) {
  for (float y = y0; y < y1; y += dash + gap) dl->AddLine(ImVec2(x, y), ImVec2(x, std::min(y + dash, y1)), col, thickness);
}

}  // namespace

PlotRange sectionRange(const SectionPanel& panel) {
  PlotRange r;
  auto add = [&r](float y, float z) {
    if (!r.valid) {
      r = PlotRange{y, y, z, z, true};
      return;
    }
    r.y0 = std::min(r.y0, y);
    r.y1 = std::max(r.y1, y);
    r.z0 = std::min(r.z0, z);
    r.z1 = std::max(r.z1, z);
  };
  for (const Polyline2& c : panel.curves)
    for (std::size_t i = 0; i + 1 < c.xy.size(); i += 2) add(c.xy[i], c.xy[i + 1]);
  if (!r.valid) return r;
  if (panel.show_waterline) add(r.y0, panel.waterline_z);
  const float span = std::max({r.y1 - r.y0, r.z1 - r.z0, 1e-3f});
  const float pad = 0.06f * span;
  r.y0 -= pad;
  r.y1 += pad;
  r.z0 -= pad;
  r.z1 += pad;
  return r;
}

PlotRange unite(const PlotRange& a, const PlotRange& b) {
  if (!a.valid) return b;
  if (!b.valid) return a;
  return PlotRange{std::min(a.y0, b.y0), std::max(a.y1, b.y1), std::min(a.z0, b.z0), std::max(a.z1, b.z1), true};
}

double niceStep(double raw) {
  if (!(raw > 0.0) || !std::isfinite(raw)) return 1.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * p >= raw * (1.0 - 1e-9)) return m * p;
  }
  return 10.0 * p;
}

ImVec2 sectionPanelInsets(const UiFonts& fonts) {
  const float s = fonts.scale;
  ImFont* font = fonts.regular != nullptr ? fonts.regular : ImGui::GetFont();
  const float fs = font->FontSize;
  const float smallFs = std::round(fs * 0.9f);
  const float pad = 6.f * s;
  const float label = font->CalcTextSizeA(smallFs, 1e9f, 0.f, "-00.0").x;
  return ImVec2(pad + label + 6.f * s + pad + 2.f * s, pad + fs + 4.f * s + pad + smallFs + 5.f * s);
}

void drawSectionPanel(ImDrawList* dl, const ImVec2& pmin, const ImVec2& pmax, const SectionPanel& panel,
                      const PlotRange& rangeIn, const UiFonts& fonts) {
  const float s = fonts.scale;
  ImFont* font = fonts.regular != nullptr ? fonts.regular : ImGui::GetFont();
  ImFont* bold = fonts.bold != nullptr ? fonts.bold : font;
  const float fs = font->FontSize;
  const float smallFs = std::round(fs * 0.9f);
  auto textSize = [&](ImFont* f, float size, const std::string& t) {
    return f->CalcTextSizeA(size, 1e9f, 0.f, t.c_str());
  };

  dl->AddRectFilled(pmin, pmax, kCardBg, 4.f * s);
  dl->AddRect(pmin, pmax, kCardBorder, 4.f * s);
  dl->PushClipRect(pmin, pmax, true);

  PlotRange range = rangeIn;
  if (!range.valid) range = PlotRange{-1.f, 1.f, -1.f, 1.f, true};
  const float pad = 6.f * s;
  const std::string zTitle = "z [m]";
  const std::string yTitle = "y [m]";

  // The left margin depends on the z tick labels, which depend on the scale: two passes.
  float left = pad + textSize(font, smallFs, zTitle).x + 6.f * s;
  const float top = pmin.y + pad + fs + 4.f * s;
  const float bottom = pmax.y - (pad + smallFs + 5.f * s);
  ImVec2 p0, p1;
  double k = 1.0, yStep = 1.0, zStep = 1.0;
  double y0 = 0, y1 = 0, z0 = 0, z1 = 0;
  for (int pass = 0; pass < 2; ++pass) {
    p0 = ImVec2(pmin.x + left, top);
    p1 = ImVec2(pmax.x - pad - 2.f * s, bottom);
    const double pw = std::max(1.f, p1.x - p0.x);
    const double ph = std::max(1.f, p1.y - p0.y);
    const double dy = std::max(1e-6f, range.y1 - range.y0);
    const double dz = std::max(1e-6f, range.z1 - range.z0);
    k = std::min(pw / dy, ph / dz);  // pixels per metre, the same on both axes
    const double cy = 0.5 * (range.y0 + range.y1);
    const double cz = 0.5 * (range.z0 + range.z1);
    y0 = cy - 0.5 * pw / k;
    y1 = cy + 0.5 * pw / k;
    z0 = cz - 0.5 * ph / k;
    z1 = cz + 0.5 * ph / k;
    // z labels need about two text heights between ticks, y labels their width; the y step
    // is a multiple of the z step so every label sits on a grid line of the square grid.
    const float minGapY = textSize(font, smallFs, "-00.0").x + 10.f * s;
    const float minGapZ = std::max(2.2f * smallFs, 22.f * s);
    zStep = niceStep(minGapZ / k);
    yStep = zStep;
    for (double m : {1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1000.0}) {
      yStep = zStep * m;
      if (yStep * k >= minGapY) break;
    }
    float widest = textSize(font, smallFs, zTitle).x;
    for (double v : ticks(z0, z1, zStep)) widest = std::max(widest, textSize(font, smallFs, formatTick(v, zStep)).x);
    left = pad + widest + 6.f * s;
  }
  auto sx = [&](double y) { return static_cast<float>(p0.x + (y - y0) * k); };
  auto sy = [&](double z) { return static_cast<float>(p1.y - (z - z0) * k); };

  // Title (shrunk a little when the panel is narrow, then clipped), and the z axis title above
  // the tick labels.
  {
    const float room = pmax.x - pad - p0.x;
    const float natural = textSize(bold, fs, panel.title).x;
    const float size = natural > room ? std::max(0.8f * fs, fs * room / natural) : fs;
    dl->AddText(bold, size, ImVec2(p0.x, pmin.y + pad + (fs - size)), kText, panel.title.c_str());
  }
  dl->AddText(font, smallFs, ImVec2(pmin.x + pad, pmin.y + pad + (fs - smallFs)), kTextDim, zTitle.c_str());

  // Plot area: water, grid, centre line.
  dl->AddRectFilled(p0, p1, IM_COL32(252, 253, 255, 255));
  dl->PushClipRect(p0, p1, true);
  if (panel.show_waterline) {
    const float wl = sy(panel.waterline_z);
    if (wl < p1.y) dl->AddRectFilled(ImVec2(p0.x, std::max(wl, p0.y)), p1, kWater);
  }
  const std::vector<double> yt = ticks(y0, y1, yStep);
  const std::vector<double> zt = ticks(z0, z1, zStep);
  for (double v : ticks(y0, y1, zStep)) dl->AddLine(ImVec2(sx(v), p0.y), ImVec2(sx(v), p1.y), kGrid, 1.f);
  for (double v : zt) dl->AddLine(ImVec2(p0.x, sy(v)), ImVec2(p1.x, sy(v)), kGrid, 1.f);
  if (y0 < 0.0 && y1 > 0.0) dashedVLine(dl, sx(0.0), p0.y, p1.y, kCentreLine, 9.f * s, 3.f * s, 1.f);
  if (panel.show_waterline) {
    const float wl = sy(panel.waterline_z);
    dashedHLine(dl, p0.x, p1.x, wl, kWaterline, 7.f * s, 4.f * s, std::max(1.f, 1.6f * s));
    const ImVec2 ts = textSize(font, smallFs, "WL");
    dl->AddText(font, smallFs, ImVec2(p0.x + 4.f * s, wl - ts.y - 1.f * s), kWaterline, "WL");
  }
  // Side hints: seen from ahead, starboard is on the left, port on the right.
  {
    const ImVec2 sb = textSize(font, smallFs, "SB");
    const ImVec2 ps = textSize(font, smallFs, "PS");
    dl->AddText(font, smallFs, ImVec2(p0.x + 4.f * s, p1.y - sb.y - 2.f * s), kTextDim, "SB");
    dl->AddText(font, smallFs, ImVec2(p1.x - ps.x - 4.f * s, p1.y - ps.y - 2.f * s), kTextDim, "PS");
  }
  // Curves.
  std::vector<ImVec2> pts;
  for (const Polyline2& c : panel.curves) {
    pts.clear();
    for (std::size_t i = 0; i + 1 < c.xy.size(); i += 2) pts.emplace_back(sx(c.xy[i]), sy(c.xy[i + 1]));
    if (pts.size() < 2) continue;
    dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), toU32(c.colour), c.closed ? ImDrawFlags_Closed : 0,
                    std::max(1.f, c.width * s));
  }
  dl->PopClipRect();
  dl->AddRect(p0, p1, kPlotBorder, 0.f, 0, 1.f);

  // Ticks and labels. y labels sit below the plot, skipping any that would touch the
  // neighbouring label or the axis title at the right end.
  const float tick = 4.f * s;
  const ImVec2 yTitleSize = textSize(font, smallFs, yTitle);
  const float labelY = p1.y + tick + 1.f * s;
  for (double v : yt) dl->AddLine(ImVec2(sx(v), p1.y), ImVec2(sx(v), p1.y + tick), kPlotBorder, 1.f);
  // Labels that fit left of `limit`, none touching its neighbour.
  auto fittingLabels = [&](float limit) {
    std::vector<std::pair<float, std::string>> out;
    float lastRight = -1e9f;
    for (double v : yt) {
      std::string label = formatTick(v, yStep);
      const float w = textSize(font, smallFs, label).x;
      const float lx = sx(v) - 0.5f * w;
      if (lx < lastRight + 4.f * s || lx + w > limit) continue;
      lastRight = lx + w;
      out.emplace_back(lx, std::move(label));
    }
    return out;
  };
  const float yTitleX = p1.x - yTitleSize.x;
  auto labels = fittingLabels(yTitleX - 6.f * s);
  if (labels.size() < std::min<std::size_t>(2, yt.size())) {
    labels = fittingLabels(pmax.x - 2.f * s);  // narrow panel: tick labels matter more than the title
  } else {
    dl->AddText(font, smallFs, ImVec2(yTitleX, labelY), kTextDim, yTitle.c_str());
  }
  for (const auto& [lx, label] : labels) dl->AddText(font, smallFs, ImVec2(lx, labelY), kText, label.c_str());
  float lastTop = 1e9f;
  for (auto it = zt.begin(); it != zt.end(); ++it) {
    const float y = sy(*it);
    dl->AddLine(ImVec2(p0.x - tick, y), ImVec2(p0.x, y), kPlotBorder, 1.f);
    const std::string label = formatTick(*it, zStep);
    const ImVec2 ts = textSize(font, smallFs, label);
    const float ly = std::clamp(y - 0.5f * ts.y, p0.y - 0.5f * ts.y, p1.y - 0.5f * ts.y);
    if (ly + ts.y > lastTop) continue;
    dl->AddText(font, smallFs, ImVec2(p0.x - tick - 2.f * s - ts.x, ly), kText, label.c_str());
    lastTop = ly;
  }

  // Legend (top right inside the plot), one entry per distinct label.
  std::vector<const Polyline2*> entries;
  for (const Polyline2& c : panel.curves) {
    if (c.label.empty()) continue;
    const bool seen = std::any_of(entries.begin(), entries.end(), [&](const Polyline2* e) { return e->label == c.label; });
    if (!seen) entries.push_back(&c);
  }
  if (!entries.empty()) {
    const float swatch = 16.f * s;
    const float row = smallFs + 3.f * s;
    float textW = 0.f;
    for (const Polyline2* e : entries) textW = std::max(textW, textSize(font, smallFs, e->label).x);
    const float bw = 6.f * s + swatch + 5.f * s + textW + 6.f * s;
    const float bh = 4.f * s + row * static_cast<float>(entries.size()) + 2.f * s;
    const ImVec2 b1(p1.x - 5.f * s, p0.y + 5.f * s + bh);
    const ImVec2 b0(b1.x - bw, p0.y + 5.f * s);
    dl->AddRectFilled(b0, b1, IM_COL32(255, 255, 255, 225), 3.f * s);
    dl->AddRect(b0, b1, kCardBorder, 3.f * s);
    float y = b0.y + 4.f * s;
    for (const Polyline2* e : entries) {
      const float cy = y + 0.5f * smallFs;
      dl->AddLine(ImVec2(b0.x + 6.f * s, cy), ImVec2(b0.x + 6.f * s + swatch, cy), toU32(e->colour),
                  std::max(1.f, e->width * s));
      dl->AddText(font, smallFs, ImVec2(b0.x + 6.f * s + swatch + 5.f * s, y), kText, e->label.c_str());
      y += row;
    }
  }
  dl->PopClipRect();
}

}  // namespace ssfsrvm::render::detail
