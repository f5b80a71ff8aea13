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

#include "render/gl_api.hpp"

#include <functional>
#include <memory>

struct ImGuiContext;

namespace ssfsrvm::render {

class OffscreenContext;
class ImGuiRenderer;

/// A persistent off-screen ImGui session: an OSMesa context, the GL table, a private ImGui
/// context with the project's fonts and style, and the ImGui renderer. Any ImGui drawing
/// (panels, plots, the hull view through a FigureRenderer made on gl()/fonts()) is rendered
/// with the same code as in the window. The first frame pays for shader and font set-up; keep
/// the session for a sequence of frames. Not thread-safe (ImGui's current context is global).
class OffscreenUi {
 public:
  OffscreenUi(int width, int height, const OffscreenRenderOptions& options = {});
  ~OffscreenUi();
  OffscreenUi(const OffscreenUi&) = delete;
  OffscreenUi& operator=(const OffscreenUi&) = delete;

  [[nodiscard]] const GlApi& gl() const { return gl_; }
  [[nodiscard]] const UiFonts& fonts() const { return fonts_; }
  [[nodiscard]] int width() const;
  [[nodiscard]] int height() const;

  /// Runs `frames` ImGui frames (clearing to `clear` first unless `draw` draws a background)
  /// calling `draw` between NewFrame and Render, and returns the last one's pixels (top-down).
  Image render(const std::function<void()>& draw, int frames = 2, Rgba clear = {1.f, 1.f, 1.f, 1.f});

 private:
  std::unique_ptr<OffscreenContext> context_;
  GlApi gl_;
  ImGuiContext* imgui_ = nullptr;
  UiFonts fonts_;
  std::unique_ptr<ImGuiRenderer> renderer_;
};

}  // namespace ssfsrvm::render
