#pragma once

#include "render/gl_api.hpp"
#include "render/image.hpp"

namespace ssfsrvm::render {

/// Reads the current read framebuffer (width x height from the bottom-left corner) with
/// glReadPixels through the table, returns it top-down and opaque (alpha forced to 255).
Image readFramebufferRgba(const GlApi& gl, int width, int height);

}  // namespace ssfsrvm::render
