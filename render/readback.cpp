#include "render/readback.hpp"

#include <stdexcept>

namespace ssfsrvm::render {

Image readFramebufferRgba(const GlApi& gl, int width, int height) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("readFramebufferRgba: empty size");
  Image img(width, height);
  gl.Finish();
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
  flipRows(img);  // GL rows are bottom-up
  for (std::size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
  return img;
}

}  // namespace ssfsrvm::render
