#pragma once
// The window program's GLFW and ImGui lifetimes (RAII), shared by the hull-only window
// (workbench.cpp) and the run workbench (run_workbench.cpp). Only these two files include GLFW.
#ifndef GLFW_INCLUDE_NONE
#define GLFW_INCLUDE_NONE  // GL comes from render/'s own loader, never from GLFW's headers
#endif
#include <GLFW/glfw3.h>
#include <cstdio>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <algorithm>
#include <exception>
#include <string>

#include "render/gl_api.hpp"

namespace ssfsrvm::workbench {

inline void* glfwLoader(const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); }

inline void printGlfwError(int code, const char* description) {
  std::fprintf(stderr, "ssfsrvm-workbench: GLFW error %d: %s\n", code, description);
}

struct GlfwSession {
  bool ok = false;
  GLFWwindow* window = nullptr;
  GlfwSession() {
    glfwSetErrorCallback(printGlfwError);
    ok = glfwInit() == GLFW_TRUE;
  }
  ~GlfwSession() {
    if (window != nullptr) glfwDestroyWindow(window);
    if (ok) glfwTerminate();
  }
  GlfwSession(const GlfwSession&) = delete;
  GlfwSession& operator=(const GlfwSession&) = delete;
};

struct ImGuiSession {
  ImGuiContext* context = nullptr;
  bool platform = false;  // the GLFW platform backend was initialised
  ImGuiSession() {
    IMGUI_CHECKVERSION();
    context = ImGui::CreateContext();
    ImGui::SetCurrentContext(context);
  }
  ~ImGuiSession() {
    if (platform) ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext(context);
  }
  ImGuiSession(const ImGuiSession&) = delete;
  ImGuiSession& operator=(const ImGuiSession&) = delete;
};

// A window with an OpenGL 3.3 core context, our GL table loaded through GLFW and ImGui's GLFW
// platform backend: what both windows need before their first frame. Members are destroyed in
// reverse order, so ImGui shuts down before the window goes.
struct WindowSession {
  GlfwSession glfw;
  render::GlApi gl;
  ImGuiSession imgui;
  float content_scale = 1.f;  // the monitor's, clamped to 1..3

  // False with `error` set when a step fails (no display, no 3.3 context, missing GL entry points).
  bool open(int width, int height, const char* title, bool vsync, std::string& error) {
    if (!glfw.ok) return error = "cannot initialise GLFW (is a display available? --headless needs none)", false;
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    glfw.window = glfwCreateWindow(width, height, title, nullptr, nullptr);
    if (glfw.window == nullptr) return error = "cannot create a window with an OpenGL 3.3 core context", false;
    glfwMakeContextCurrent(glfw.window);
    glfwSwapInterval(vsync ? 1 : 0);
    try {
      gl.loadOrThrow(&glfwLoader);
    } catch (const std::exception& e) {
      return error = e.what(), false;
    }
    imgui.platform = ImGui_ImplGlfw_InitForOpenGL(glfw.window, true);
    if (!imgui.platform) return error = "ImGui GLFW platform backend failed", false;
    float xs = 1.f, ys = 1.f;
    glfwGetWindowContentScale(glfw.window, &xs, &ys);
    content_scale = std::clamp(std::max(xs, ys), 1.f, 3.f);
    return true;
  }
};

}  // namespace ssfsrvm::workbench
