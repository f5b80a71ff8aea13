#include "app/workbench/workbench.hpp"

#include "app/workbench/camera_controller.hpp"

#include "render/detail/math.hpp"
#include "render/figure_renderer.hpp"
#include "render/gl_api.hpp"
#include "render/image.hpp"
#include "render/imgui_renderer.hpp"
#include "render/imgui_setup.hpp"
#include "render/readback.hpp"

#define GLFW_INCLUDE_NONE
#include "app/workbench/glfw_session.hpp"
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <string_view>
#include <utility>

namespace ssfsrvm::workbench {


int runWorkbench(render::HullFigure figure, const WorkbenchOptions& options) {
  WindowSession win;
  std::string error;
  if (!win.open(options.width, options.height, options.window_title.c_str(), options.vsync && options.frames == 0, error)) {
    std::fprintf(stderr, "ssfsrvm-workbench: %s\n", error.c_str());
    return 1;
  }
  GlfwSession& glfw = win.glfw;
  render::GlApi& gl = win.gl;
  render::UiSetupOptions ui;
  ui.scale = win.content_scale;
  const render::UiFonts fonts = render::setupImGuiFontsAndStyle(ui);

  int status = 0;
  try {
    render::ImGuiRenderer imguiRenderer(gl);
    render::FigureRenderer figureRenderer(gl, fonts, options.msaa_samples);
    render::ViewState view = options.view;
    if (view.hint.empty()) {
      view.hint =
          "Left drag: orbit  \xC2\xB7  right/middle drag: pan  \xC2\xB7  wheel: zoom  \xC2\xB7  "
          "double click: reset  \xC2\xB7  Esc: quit";
    }
    CameraController controller;
    bool screenshotTaken = false;
    int fbWidth = 0;
    int fbHeight = 0;

    auto drawFrame = [&] {
      glfwGetFramebufferSize(glfw.window, &fbWidth, &fbHeight);
      imguiRenderer.newFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      controller.update(view, figureRenderer);
      render::drawHullFigure(figureRenderer, figure, view, fbWidth, fbHeight);
      ImGui::Render();
      imguiRenderer.render(ImGui::GetDrawData());
    };
    auto saveScreenshot = [&] {
      const render::Image shot = render::readFramebufferRgba(gl, fbWidth, fbHeight);
      render::writePng(shot, options.screenshot_path);
      screenshotTaken = true;
    };

    for (int frame = 0; !glfwWindowShouldClose(glfw.window);) {
      glfwPollEvents();
      if (glfwGetKey(glfw.window, GLFW_KEY_ESCAPE) == GLFW_PRESS) glfwSetWindowShouldClose(glfw.window, GLFW_TRUE);
      int w = 0;
      int h = 0;
      glfwGetFramebufferSize(glfw.window, &w, &h);
      if (w <= 0 || h <= 0) {  // minimised
        glfwWaitEventsTimeout(0.1);
        continue;
      }
      drawFrame();
      ++frame;
      const bool last = options.frames > 0 && frame >= options.frames;
      if (last && !options.screenshot_path.empty()) saveScreenshot();
      glfwSwapBuffers(glfw.window);
      if (last) break;
    }
    if (!options.screenshot_path.empty() && !screenshotTaken) {
      drawFrame();  // the window was closed: draw the final state once more and save it
      saveScreenshot();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ssfsrvm-workbench: %s\n", e.what());
    status = 1;
  }
  return status;
}

}  // namespace ssfsrvm::workbench
