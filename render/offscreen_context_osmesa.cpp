// OSMesa implementation of OffscreenContext. The only file that includes <GL/osmesa.h> (which
// pulls in <GL/gl.h>); it therefore stays away from gl_api.hpp and <GL/glcorearb.h>.
#include <GL/osmesa.h>

#include "render/offscreen_context.hpp"

#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace ssfsrvm::render {

namespace {

void* osmesaGetProc(const char* name) {
  return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
}

class OsMesaContext final : public OffscreenContext {
 public:
  OsMesaContext(int width, int height) : width_(width), height_(height) {
    if (width <= 0 || height <= 0) throw std::invalid_argument("OffscreenContext: empty size");
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           24,
                           OSMESA_STENCIL_BITS,
                           8,
                           OSMESA_ACCUM_BITS,
                           0,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           3,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           3,
                           0};
    context_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (context_ == nullptr) throw std::runtime_error("OSMesaCreateContextAttribs failed (OpenGL 3.3 core)");
    buffer_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4u, 0);
    makeCurrent();
  }

  ~OsMesaContext() override {
    if (context_ == nullptr) return;
    if (OSMesaGetCurrentContext() == context_) OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(context_);
  }

  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  void makeCurrent() override {
    if (OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_) != GL_TRUE) {
      throw std::runtime_error("OSMesaMakeCurrent failed");
    }
  }

  [[nodiscard]] GetProcAddressFn procLoader() const override { return &osmesaGetProc; }
  [[nodiscard]] int width() const override { return width_; }
  [[nodiscard]] int height() const override { return height_; }
  [[nodiscard]] const char* backendName() const override { return "OSMesa"; }

  [[nodiscard]] Image readPixels() override {
    // The colour buffer is our own memory; glFinish makes sure llvmpipe is done with it.
    using FinishFn = void (*)();
    const auto finish = reinterpret_cast<FinishFn>(OSMesaGetProcAddress("glFinish"));
    if (finish == nullptr) throw std::runtime_error("OSMesa: glFinish not found");
    finish();
    Image img;
    img.width = width_;
    img.height = height_;
    img.rgba = buffer_;
    GLint yUp = 1;
    OSMesaGetIntegerv(OSMESA_Y_UP, &yUp);
    if (yUp != 0) flipRows(img);  // OSMesa's row 0 is the bottom row by default
    for (std::size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
    return img;
  }

 private:
  int width_;
  int height_;
  OSMesaContext context_ = nullptr;
  std::vector<unsigned char> buffer_;
};

}  // namespace

std::unique_ptr<OffscreenContext> OffscreenContext::create(int width, int height) {
  return std::make_unique<OsMesaContext>(width, height);
}

}  // namespace ssfsrvm::render
