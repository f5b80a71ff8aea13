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

}  // namespace ssfsrvm::workbench
