#pragma once
// Headless rendering of a HullFigure to an image (no display server needed).

#include "render/figure.hpp"
#include "render/image.hpp"
#include "render/imgui_setup.hpp"

#include <string>

namespace ssfsrvm::render {

struct OffscreenRenderOptions {
  int frames = 2;        // frames drawn before the capture (the first one differs by focus state)
  float ui_scale = 0.f;  // 0: uiScaleForDisplay(width, height)
  int msaa_samples = 4;  // anti-aliasing of the 3-D view; 0 or 1: none
  std::string font_path = kDefaultFontPath;
  std::string bold_font_path = kDefaultBoldFontPath;
};

/// Creates an off-screen GL context and a private ImGui context, draws the figure exactly as
/// the workbench window does (drawHullFigure), and reads the result back (top-down RGBA8,
/// opaque). Deterministic for equal inputs. Restores the caller's current ImGui context.
/// Not thread-safe (ImGui keeps its current context in a global). Throws std::runtime_error
/// when no context can be created.
Image renderHullFigureOffscreen(const HullFigure& figure, const ViewState& view, int width, int height);
Image renderHullFigureOffscreen(const HullFigure& figure, const ViewState& view, int width, int height,
                                const OffscreenRenderOptions& options);

}  // namespace ssfsrvm::render
