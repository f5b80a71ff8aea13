#pragma once
// The 3-D part of the hull view: shaded triangle meshes, translucent station planes and
// screen-space polylines, drawn through the GlApi table with an orbit camera.

#include "render/detail/math.hpp"
#include "render/figure.hpp"
#include "render/gl_api.hpp"

#include <vector>

namespace ssfsrvm::render {

/// A rectangle in framebuffer pixels, GL convention (origin at the bottom-left corner).
struct PixelViewport {
  int x = 0, y = 0, w = 0, h = 0;
};

struct CameraMatrices {
  detail::Mat4 view;
  detail::Mat4 proj;
  detail::Mat4 viewProj;
};

/// View and projection for `camera` with near/far planes that enclose `bounds`.
CameraMatrices cameraMatrices(const OrbitCamera& camera, float aspect, const Bounds3& bounds);

class SceneRenderer {
 public:
  /// Needs a current GL 3.3 core context; `gl` must outlive the renderer.
  explicit SceneRenderer(const GlApi& gl);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  /// Converts meshes, station planes and lines of `figure` into GPU buffers.
  void upload(const HullFigure& figure);
  [[nodiscard]] const Bounds3& bounds() const { return bounds_; }

  /// Samples per pixel of the 3-D view: > 1 renders into a multisampled framebuffer object and
  /// resolves it into the viewport; 0 or 1 draws directly. Clamped to GL_MAX_SAMPLES; falls back
  /// to direct drawing when the framebuffer object cannot be made.
  void setMultisample(int samples);
  [[nodiscard]] int multisample() const { return samples_; }

  /// Fills the whole framebuffer with a vertical gradient (no depth test) and clears depth.
  /// The gradient is remembered as the backdrop of the multisampled 3-D view. `fill` false:
  /// only clears to `bottom` (when panels cover the frame, the gradient is wasted fill rate).
  void drawBackground(int fbWidth, int fbHeight, Rgba top, Rgba bottom, bool fill = true);

  /// Draws the uploaded scene into `viewport` of the framebuffer bound for drawing (scissored
  /// to it). `pixelScale` multiplies line widths (framebuffer pixels per UI unit).
  void draw(const CameraMatrices& camera, PixelViewport viewport, float pixelScale);

 private:
  struct Range {
    GLint first = 0;
    GLsizei count = 0;
    Vec3f centroid{0.f, 0.f, 0.f};
  };

  void fillBackground(int originX, int originY);
  bool ensureMsaaTarget(int width, int height);
  void releaseMsaaTarget();

  const GlApi& gl_;
  GLuint meshProgram_ = 0, lineProgram_ = 0, backgroundProgram_ = 0;
  GLint meshViewLoc_ = -1, meshProjLoc_ = -1;
  GLint lineViewProjLoc_ = -1, lineViewportLoc_ = -1, lineScaleLoc_ = -1, lineBiasLoc_ = -1;
  GLint bgTopLoc_ = -1, bgBottomLoc_ = -1, bgOriginLoc_ = -1, bgHeightLoc_ = -1;
  Rgba bgTop_{1.f, 1.f, 1.f, 1.f}, bgBottom_{1.f, 1.f, 1.f, 1.f};
  int fbHeight_ = 1;
  int samples_ = 4;
  GLuint msaaFbo_ = 0, msaaColour_ = 0, msaaDepth_ = 0;
  int msaaWidth_ = 0, msaaHeight_ = 0, msaaSamples_ = 0;
  bool msaaFailed_ = false;
  GLuint opaqueVao_ = 0, opaqueVbo_ = 0;
  GLuint translucentVao_ = 0, translucentVbo_ = 0;
  GLuint lineVao_ = 0, lineVbo_ = 0, lineIbo_ = 0;
  GLuint emptyVao_ = 0;
  GLsizei opaqueCount_ = 0;
  GLsizei lineIndexCount_ = 0;
  std::vector<Range> translucent_;
  Bounds3 bounds_;
};

}  // namespace ssfsrvm::render
