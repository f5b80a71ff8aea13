#pragma once
// 2-D section plots drawn with an ImDrawList (internal to render/).

#include "render/figure.hpp"
#include "render/imgui_setup.hpp"

struct ImDrawList;
struct ImVec2;

namespace ssfsrvm::render::detail {

/// Data range of a panel in metres (y horizontal, z vertical).
struct PlotRange {
  float y0 = 0.f, y1 = 0.f, z0 = 0.f, z1 = 0.f;
  bool valid = false;
};

/// Range of the curves and the waterline of `panel`, padded by a small margin.
PlotRange sectionRange(const SectionPanel& panel);
PlotRange unite(const PlotRange& a, const PlotRange& b);

/// 1, 2 or 5 times a power of ten, the smallest such value >= raw (raw > 0).
double niceStep(double raw);

/// Horizontal and vertical space a panel spends around its plot area (approximate: the z tick
/// labels are taken as wide as "-00.0").
ImVec2 sectionPanelInsets(const UiFonts& fonts);

/// Draws one panel (card, title, equal-scaled axes with ticks and labels in metres, grid,
/// water below the dashed waterline, curves, legend) into the rectangle [pmin, pmax].
void drawSectionPanel(ImDrawList* dl, const ImVec2& pmin, const ImVec2& pmax, const SectionPanel& panel,
                      const PlotRange& range, const UiFonts& fonts);

}  // namespace ssfsrvm::render::detail
