#pragma once
// A section flow figure alone in an image, drawn off screen by drawSectionFlow: the drawing of the
// workbench's section view, so a picture written by `ssfsrvm run` looks as that view does.

#include "render/contour.hpp"
#include "render/image.hpp"
#include "render/offscreen_render.hpp"

#include <memory>

namespace ssfsrvm::render {

class SectionFlowPicture {
 public:
  /// Makes the off-screen session (OSMesa context, ImGui, fonts) once for a sequence of pictures.
  /// Throws std::runtime_error when no off-screen context can be made. Not thread-safe; use it
  /// from one thread at a time (ImGui's current context is global).
  SectionFlowPicture(int width, int height, const OffscreenRenderOptions& options = {});
  ~SectionFlowPicture();
  SectionFlowPicture(const SectionFlowPicture&) = delete;
  SectionFlowPicture& operator=(const SectionFlowPicture&) = delete;

  [[nodiscard]] int width() const;
  [[nodiscard]] int height() const;
  /// The figure over the whole image on white (top-down RGBA8, opaque).
  Image draw(const SectionFlowFigure& figure);

 private:
  std::unique_ptr<OffscreenUi> ui_;
};

}  // namespace ssfsrvm::render
