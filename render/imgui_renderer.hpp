#pragma once
// A renderer for Dear ImGui draw data over the GlApi table (GLSL 330 core).
// It replaces ImGui's own OpenGL3 backend, whose built-in loader does not work under OSMesa.

#include "render/gl_api.hpp"

struct ImDrawData;

namespace ssfsrvm::render {

class ImGuiRenderer {
 public:
  /// Needs a current GL 3.3 core context and a current ImGui context; `gl` must outlive the
  /// renderer. Registers itself as the ImGui renderer backend (vertex offsets supported).
  explicit ImGuiRenderer(const GlApi& gl);
  ~ImGuiRenderer();
  ImGuiRenderer(const ImGuiRenderer&) = delete;
  ImGuiRenderer& operator=(const ImGuiRenderer&) = delete;

  /// Call before ImGui::NewFrame(): builds the font atlas texture on first use (add fonts
  /// to io.Fonts before the first call).
  void newFrame();

  /// Draws the data of ImGui::GetDrawData() into the current framebuffer (origin at the
  /// bottom-left, size DisplaySize * FramebufferScale). Leaves blending and scissor disabled.
  void render(const ImDrawData* drawData);

 private:
  void createFontTexture();
  void setupState(int fbWidth, int fbHeight, const ImDrawData* drawData);

  const GlApi& gl_;
  GLuint program_ = 0;
  GLint projLoc_ = -1, textureLoc_ = -1;
  GLuint vao_ = 0, vbo_ = 0, ibo_ = 0;
  GLuint fontTexture_ = 0;
};

}  // namespace ssfsrvm::render
