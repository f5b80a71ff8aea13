#include "render/offscreen_render.hpp"

#include "render/figure_renderer.hpp"
#include "render/gl_api.hpp"
#include "render/imgui_renderer.hpp"
#include "render/offscreen_context.hpp"

#include <imgui.h>

#include <algorithm>

namespace ssfsrvm::render {

namespace {

/// Owns a fresh ImGui context for the lifetime of one off-screen render.
class ScopedImGuiContext {
 public:
  ScopedImGuiContext() : previous_(ImGui::GetCurrentContext()), context_(ImGui::CreateContext()) {
    ImGui::SetCurrentContext(context_);
  }
  ~ScopedImGuiContext() {
    ImGui::DestroyContext(context_);
    ImGui::SetCurrentContext(previous_);
  }
  ScopedImGuiContext(const ScopedImGuiContext&) = delete;
  ScopedImGuiContext& operator=(const ScopedImGuiContext&) = delete;

 private:
  ImGuiContext* previous_;
  ImGuiContext* context_;
};

}  // namespace

Image renderHullFigureOffscreen(const HullFigure& figure, const ViewState& view, int width, int height) {
  return renderHullFigureOffscreen(figure, view, width, height, OffscreenRenderOptions{});
}

Image renderHullFigureOffscreen(const HullFigure& figure, const ViewState& view, int width, int height,
                                const OffscreenRenderOptions& options) {
  IMGUI_CHECKVERSION();
  const auto context = OffscreenContext::create(width, height);
  GlApi gl;
  gl.loadOrThrow(context->procLoader());

  ScopedImGuiContext imguiContext;
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  io.DisplayFramebufferScale = ImVec2(1.f, 1.f);
  io.DeltaTime = 1.f / 60.f;

  UiSetupOptions ui;
  ui.scale = options.ui_scale > 0.f ? options.ui_scale
                                    : uiScaleForDisplay(static_cast<float>(width), static_cast<float>(height));
  ui.font_path = options.font_path;
  ui.bold_font_path = options.bold_font_path;
  const UiFonts fonts = setupImGuiFontsAndStyle(ui);

  ImGuiRenderer imguiRenderer(gl);
  FigureRenderer figureRenderer(gl, fonts, options.msaa_samples);
  for (int frame = 0; frame < std::max(1, options.frames); ++frame) {
    imguiRenderer.newFrame();
    ImGui::NewFrame();
    drawHullFigure(figureRenderer, figure, view, width, height);
    ImGui::Render();
    imguiRenderer.render(ImGui::GetDrawData());
  }
  return context->readPixels();
}

}  // namespace ssfsrvm::render

namespace ssfsrvm::render {

namespace {

/// Makes `ctx` current for a scope and restores the caller's context after.
class CurrentImGui {
 public:
  explicit CurrentImGui(ImGuiContext* ctx) : previous_(ImGui::GetCurrentContext()) { ImGui::SetCurrentContext(ctx); }
  ~CurrentImGui() { ImGui::SetCurrentContext(previous_); }
  CurrentImGui(const CurrentImGui&) = delete;
  CurrentImGui& operator=(const CurrentImGui&) = delete;

 private:
  ImGuiContext* previous_;
};

}  // namespace

OffscreenUi::OffscreenUi(int width, int height, const OffscreenRenderOptions& options)
    : context_(OffscreenContext::create(width, height)) {
  IMGUI_CHECKVERSION();
  gl_.loadOrThrow(context_->procLoader());
  imgui_ = ImGui::CreateContext();
  CurrentImGui current(imgui_);
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  io.DisplayFramebufferScale = ImVec2(1.f, 1.f);
  io.DeltaTime = 1.f / 60.f;
  UiSetupOptions ui;
  ui.scale = options.ui_scale > 0.f ? options.ui_scale
                                    : uiScaleForDisplay(static_cast<float>(width), static_cast<float>(height));
  ui.font_path = options.font_path;
  ui.bold_font_path = options.bold_font_path;
  fonts_ = setupImGuiFontsAndStyle(ui);
  renderer_ = std::make_unique<ImGuiRenderer>(gl_);
}

OffscreenUi::~OffscreenUi() {
  if (imgui_ != nullptr) {
    CurrentImGui current(imgui_);
    context_->makeCurrent();
    renderer_.reset();  // GL objects go while the context is current
    ImGui::DestroyContext(imgui_);
  }
}

int OffscreenUi::width() const { return context_->width(); }
int OffscreenUi::height() const { return context_->height(); }

Image OffscreenUi::render(const std::function<void()>& draw, int frames, Rgba clear) {
  CurrentImGui current(imgui_);
  context_->makeCurrent();
  for (int frame = 0; frame < std::max(1, frames); ++frame) {
    gl_.Disable(GL_SCISSOR_TEST);
    gl_.Viewport(0, 0, context_->width(), context_->height());
    gl_.ClearColor(clear.r, clear.g, clear.b, clear.a);
    gl_.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    renderer_->newFrame();
    ImGui::NewFrame();
    draw();
    ImGui::Render();
    renderer_->render(ImGui::GetDrawData());
  }
  return context_->readPixels();
}

}  // namespace ssfsrvm::render
