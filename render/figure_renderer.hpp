#pragma once
// The hull view: one drawing code for the GLFW window and the off-screen renderer.
//
// Per frame, with a current GL context and inside an ImGui frame:
//   imguiRenderer.newFrame();  /* platform input / io.DisplaySize */  ImGui::NewFrame();
//   drawHullFigure(figureRenderer, figure, view, fbWidth, fbHeight);
//   ImGui::Render();  imguiRenderer.render(ImGui::GetDrawData());
// drawHullFigure draws the background and the 3-D view with GL immediately, and submits the
// 2-D parts (caption, orientation triad, labels, "Particulars" and "Sections" windows) to ImGui.

#include "render/figure.hpp"
#include "render/gl_api.hpp"
#include "render/imgui_setup.hpp"
#include "render/scene_renderer.hpp"

#include <cstddef>
#include <cstdint>

namespace ssfsrvm::render {

/// A rectangle in ImGui display units, origin at the top-left corner.
struct RectF {
  float x = 0.f, y = 0.f, w = 0.f, h = 0.f;
  [[nodiscard]] bool contains(float px, float py) const {
    return px >= x && py >= y && px < x + w && py < y + h;
  }
};

/// Where the parts of the hull view go (display units).
struct FigureLayout {
  RectF view3d;    // the 3-D area
  RectF info;      // "Particulars" window
  RectF sections;  // "Sections" window
  bool info_visible = false;
  bool sections_visible = false;
};

/// `infoContentWidth` > 0: the width the info window's lines need (measured by the renderer),
/// kept within [190 * uiScale, 0.34 * displayWidth]; 0: a quarter of the display width.
FigureLayout computeFigureLayout(const HullFigure& figure, const ViewState& view, float displayWidth,
                                 float displayHeight, float uiScale, float infoContentWidth = 0.f);

class FigureRenderer {
 public:
  /// Needs a current GL 3.3 core context; `gl` must outlive the renderer. `fonts` as returned
  /// by setupImGuiFontsAndStyle (null fonts: ImGui's current font). `msaaSamples` > 1
  /// anti-aliases the 3-D view through a multisampled framebuffer object (see SceneRenderer).
  explicit FigureRenderer(const GlApi& gl, UiFonts fonts = {}, int msaaSamples = 4);
  ~FigureRenderer();
  FigureRenderer(const FigureRenderer&) = delete;
  FigureRenderer& operator=(const FigureRenderer&) = delete;

  /// Keep the last 3-D picture of drawView3d in a framebuffer object and copy it back while
  /// camera, viewport and figure stay the same: a software rasteriser (llvmpipe) spends most of
  /// a workbench frame on the multisampled scene otherwise. Off by default.
  void setCacheView3d(bool on) { cacheEnabled_ = on; }

  /// See drawHullFigure.
  void draw(const HullFigure& figure, const ViewState& view, int fbWidth, int fbHeight);

  /// The parts of draw() for a view of one's own layout: the backdrop gradient over the whole
  /// framebuffer (clears colour and depth), then the 3-D view with its labels, triad and
  /// caption inside `area` (display units). Call inside an ImGui frame.
  void drawBackdrop(int fbWidth, int fbHeight, bool gradient = true);
  void drawView3d(const HullFigure& figure, const ViewState& view, const RectF& area, int fbWidth, int fbHeight);
  /// Fills `area` (display units) with an opaque colour by a scissored clear: for panels whose
  /// background would otherwise be a blended, textured ImGui quad per pixel. A software
  /// rasteriser (llvmpipe) clears at a fraction of that cost; call after drawBackdrop.
  void fillRect(const RectF& area, Rgba colour, int fbWidth, int fbHeight);
  /// The colour drawBackdrop(.., gradient = false) clears to.
  [[nodiscard]] static Rgba backdropColour();

  /// The camera used by the last draw (after auto-fit) and the layout it used; the workbench
  /// uses them to turn mouse input into camera motion.
  [[nodiscard]] const OrbitCamera& lastCamera() const { return lastCamera_; }
  [[nodiscard]] const FigureLayout& lastLayout() const { return lastLayout_; }

 private:
  void ensureUploaded(const HullFigure& figure);

  const GlApi& gl_;
  UiFonts fonts_;
  SceneRenderer scene_;
  const HullFigure* uploadedFigure_ = nullptr;
  std::uint64_t uploadedRevision_ = 0;
  std::size_t uploadedSignature_ = 0;
  OrbitCamera lastCamera_;
  FigureLayout lastLayout_;
  bool cacheEnabled_ = false;
  bool cacheValid_ = false;
  std::size_t cacheKey_ = 0;
  GLuint cacheFbo_ = 0, cacheColour_ = 0;
  int cacheW_ = 0, cacheH_ = 0;
};

/// Clears the framebuffer (fbWidth x fbHeight pixels), draws the 3-D view of `figure` and
/// submits its ImGui windows. Call between ImGui::NewFrame() and ImGui::Render(); the ImGui
/// display size sets the layout, the framebuffer size the GL viewport (HiDPI aware).
void drawHullFigure(FigureRenderer& renderer, const HullFigure& figure, const ViewState& view,
                    int fbWidth, int fbHeight);

}  // namespace ssfsrvm::render
