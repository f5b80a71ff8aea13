#pragma once
// What every 2-D panel drawn on ImGui draw lists shares (line plots, contour views, the station
// plot of the hull figure): the card and axis palette, fonts with fall-backs, and axis ticks.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "render/figure.hpp"
#include "render/imgui_setup.hpp"

namespace ssfsrvm::render::detail {

inline const ImU32 kCardBg = IM_COL32(255, 255, 255, 255);
inline const ImU32 kCardBorder = IM_COL32(196, 203, 212, 255);
inline const ImU32 kPlotBorder = IM_COL32(120, 128, 140, 255);
inline const ImU32 kGrid = IM_COL32(226, 230, 236, 255);
inline const ImU32 kText = IM_COL32(30, 34, 40, 255);
inline const ImU32 kTextDim = IM_COL32(96, 104, 116, 255);

inline ImU32 toU32(const Rgba& c) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, c.a)); }

inline ImFont* regularFont(const UiFonts& f) { return f.regular != nullptr ? f.regular : ImGui::GetFont(); }
inline ImFont* boldFont(const UiFonts& f) { return f.bold != nullptr ? f.bold : regularFont(f); }

// Decimals that show a tick step exactly (0.05 -> 2).
inline int decimalsFor(double step) { return std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9))); }

inline std::string formatTick(double v, double step) {
  if (std::abs(v) < step * 1e-6) v = 0.0;  // no "-0.00"
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", std::min(6, decimalsFor(step)), v);
  return buf;
}

// Multiples of step in [lo, hi] (at most 200: a degenerate range must not hang a frame).
inline std::vector<double> ticks(double lo, double hi, double step) {
  std::vector<double> t;
  if (!(step > 0) || !(hi >= lo)) return t;
  const double first = std::ceil(lo / step - 1e-9);
  for (int i = 0; i < 200; ++i) {
    const double v = (first + i) * step;
    if (v > hi + step * 1e-9) break;
    t.push_back(v);
  }
  return t;
}

}  // namespace ssfsrvm::render::detail
