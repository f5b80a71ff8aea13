#pragma once
// An off-screen OpenGL 3.3 core context behind a small interface, so the implementation
// (OSMesa today; EGL surfaceless + a framebuffer object once Mesa drops OSMesa) can change
// without touching the drawing code. Needs no display server.

#include "render/get_proc.hpp"
#include "render/image.hpp"

#include <memory>

namespace ssfsrvm::render {

class OffscreenContext {
 public:
  virtual ~OffscreenContext() = default;

  /// Creates a width x height RGBA8 context with a 24-bit depth buffer, OpenGL 3.3 core or
  /// newer, and makes it current on the calling thread. Throws std::runtime_error on failure.
  static std::unique_ptr<OffscreenContext> create(int width, int height);

  virtual void makeCurrent() = 0;
  /// Loader for GlApi::load (valid for this context).
  [[nodiscard]] virtual GetProcAddressFn procLoader() const = 0;
  [[nodiscard]] virtual int width() const = 0;
  [[nodiscard]] virtual int height() const = 0;
  /// Waits for rendering to finish and returns the colour buffer, rows top-down, opaque.
  [[nodiscard]] virtual Image readPixels() = 0;
  /// "OSMesa", "EGL" ...
  [[nodiscard]] virtual const char* backendName() const = 0;
};

}  // namespace ssfsrvm::render
