#include "render/imgui_renderer.hpp"

#include "render/detail/gl_util.hpp"

#include <imgui.h>

#include <cstddef>
#include <cstdint>
#include <stdexcept>

namespace ssfsrvm::render {

namespace {

constexpr const char* kVs = R"(#version 330 core
layout(location = 0) in vec2 a_pos;
layout(location = 1) in vec2 a_uv;
layout(location = 2) in vec4 a_colour;
uniform mat4 u_proj;
out vec2 v_uv;
out vec4 v_colour;
void main() {
  v_uv = a_uv;
  v_colour = a_colour;
  gl_Position = u_proj * vec4(a_pos, 0.0, 1.0);
}
)";

constexpr const char* kFs = R"(#version 330 core
in vec2 v_uv;
in vec4 v_colour;
uniform sampler2D u_texture;
layout(location = 0) out vec4 o_colour;
void main() {
  o_colour = v_colour * texture(u_texture, v_uv);
}
)";

GLuint textureFromId(ImTextureID id) {
  return static_cast<GLuint>(reinterpret_cast<std::uintptr_t>(id));
}

}  // namespace

ImGuiRenderer::ImGuiRenderer(const GlApi& gl) : gl_(gl) {
  if (ImGui::GetCurrentContext() == nullptr) throw std::logic_error("ImGuiRenderer: no current ImGui context");
  ImGuiIO& io = ImGui::GetIO();
  io.BackendRendererName = "ssfsrvm_glapi_330";
  io.BackendFlags |= ImGuiBackendFlags_RendererHasVtxOffset;

  program_ = detail::buildProgram(gl_, kVs, kFs, "ImGui shader");
  projLoc_ = gl_.GetUniformLocation(program_, "u_proj");
  textureLoc_ = gl_.GetUniformLocation(program_, "u_texture");

  gl_.GenVertexArrays(1, &vao_);
  gl_.GenBuffers(1, &vbo_);
  gl_.GenBuffers(1, &ibo_);
  gl_.BindVertexArray(vao_);
  gl_.BindBuffer(GL_ARRAY_BUFFER, vbo_);
  gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo_);
  const auto stride = static_cast<GLsizei>(sizeof(ImDrawVert));
  gl_.EnableVertexAttribArray(0);
  gl_.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride, detail::bufferOffset(offsetof(ImDrawVert, pos)));
  gl_.EnableVertexAttribArray(1);
  gl_.VertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, stride, detail::bufferOffset(offsetof(ImDrawVert, uv)));
  gl_.EnableVertexAttribArray(2);
  gl_.VertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride, detail::bufferOffset(offsetof(ImDrawVert, col)));
  gl_.BindVertexArray(0);
  gl_.BindBuffer(GL_ARRAY_BUFFER, 0);
}

ImGuiRenderer::~ImGuiRenderer() {
  if (fontTexture_ != 0) {
    gl_.DeleteTextures(1, &fontTexture_);
    if (ImGui::GetCurrentContext() != nullptr) ImGui::GetIO().Fonts->SetTexID(nullptr);
  }
  gl_.DeleteBuffers(1, &vbo_);
  gl_.DeleteBuffers(1, &ibo_);
  gl_.DeleteVertexArrays(1, &vao_);
  gl_.DeleteProgram(program_);
  if (ImGui::GetCurrentContext() != nullptr) {
    ImGuiIO& io = ImGui::GetIO();
    io.BackendRendererName = nullptr;
    io.BackendFlags &= ~ImGuiBackendFlags_RendererHasVtxOffset;
  }
}

void ImGuiRenderer::newFrame() {
  if (fontTexture_ == 0) createFontTexture();
}

void ImGuiRenderer::createFontTexture() {
  ImGuiIO& io = ImGui::GetIO();
  unsigned char* pixels = nullptr;
  int w = 0;
  int h = 0;
  io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
  gl_.GenTextures(1, &fontTexture_);
  gl_.ActiveTexture(GL_TEXTURE0);
  gl_.BindTexture(GL_TEXTURE_2D, fontTexture_);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  io.Fonts->SetTexID(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(fontTexture_)));
}

void ImGuiRenderer::setupState(int fbWidth, int fbHeight, const ImDrawData* dd) {
  gl_.Enable(GL_BLEND);
  gl_.BlendEquation(GL_FUNC_ADD);
  // Colour: straight alpha; destination alpha: kept opaque for read-back.
  gl_.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  gl_.Disable(GL_CULL_FACE);
  gl_.Disable(GL_DEPTH_TEST);
  gl_.Enable(GL_SCISSOR_TEST);
  gl_.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  gl_.Viewport(0, 0, fbWidth, fbHeight);

  // Orthographic projection from ImGui's display rectangle (y down) to clip space.
  const float l = dd->DisplayPos.x;
  const float r = dd->DisplayPos.x + dd->DisplaySize.x;
  const float t = dd->DisplayPos.y;
  const float b = dd->DisplayPos.y + dd->DisplaySize.y;
  const float proj[16] = {
      2.f / (r - l), 0.f, 0.f, 0.f,  //
      0.f, 2.f / (t - b), 0.f, 0.f,  //
      0.f, 0.f, -1.f, 0.f,           //
      (r + l) / (l - r), (t + b) / (b - t), 0.f, 1.f,
  };
  gl_.UseProgram(program_);
  gl_.Uniform1i(textureLoc_, 0);
  gl_.UniformMatrix4fv(projLoc_, 1, GL_FALSE, proj);
  gl_.ActiveTexture(GL_TEXTURE0);
  gl_.BindVertexArray(vao_);
  gl_.BindBuffer(GL_ARRAY_BUFFER, vbo_);  // not part of the VAO state
}

void ImGuiRenderer::render(const ImDrawData* dd) {
  if (dd == nullptr) return;
  const int fbWidth = static_cast<int>(dd->DisplaySize.x * dd->FramebufferScale.x);
  const int fbHeight = static_cast<int>(dd->DisplaySize.y * dd->FramebufferScale.y);
  if (fbWidth <= 0 || fbHeight <= 0) return;
  setupState(fbWidth, fbHeight, dd);

  const ImVec2 clipOff = dd->DisplayPos;
  const ImVec2 clipScale = dd->FramebufferScale;
  constexpr GLenum indexType = sizeof(ImDrawIdx) == 2 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT;

  for (int n = 0; n < dd->CmdListsCount; ++n) {
    const ImDrawList* list = dd->CmdLists[n];
    gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(list->VtxBuffer.Size) * static_cast<GLsizeiptr>(sizeof(ImDrawVert)),
                   list->VtxBuffer.Data, GL_STREAM_DRAW);
    gl_.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(list->IdxBuffer.Size) * static_cast<GLsizeiptr>(sizeof(ImDrawIdx)),
                   list->IdxBuffer.Data, GL_STREAM_DRAW);
    for (int c = 0; c < list->CmdBuffer.Size; ++c) {
      const ImDrawCmd& cmd = list->CmdBuffer[c];
      if (cmd.UserCallback != nullptr) {
        if (cmd.UserCallback == ImDrawCallback_ResetRenderState) {
          setupState(fbWidth, fbHeight, dd);
        } else {
          cmd.UserCallback(list, &cmd);
        }
        continue;
      }
      const float x0 = (cmd.ClipRect.x - clipOff.x) * clipScale.x;
      const float y0 = (cmd.ClipRect.y - clipOff.y) * clipScale.y;
      const float x1 = (cmd.ClipRect.z - clipOff.x) * clipScale.x;
      const float y1 = (cmd.ClipRect.w - clipOff.y) * clipScale.y;
      if (x1 <= x0 || y1 <= y0) continue;
      // GL scissor boxes start at the bottom-left corner.
      gl_.Scissor(static_cast<GLint>(x0), static_cast<GLint>(static_cast<float>(fbHeight) - y1),
                  static_cast<GLsizei>(x1 - x0), static_cast<GLsizei>(y1 - y0));
      gl_.BindTexture(GL_TEXTURE_2D, textureFromId(cmd.GetTexID()));
      gl_.DrawElementsBaseVertex(GL_TRIANGLES, static_cast<GLsizei>(cmd.ElemCount), indexType,
                                 detail::bufferOffset(cmd.IdxOffset * sizeof(ImDrawIdx)),
                                 static_cast<GLint>(cmd.VtxOffset));
    }
  }
  gl_.BindVertexArray(0);
  gl_.Disable(GL_SCISSOR_TEST);
  gl_.Disable(GL_BLEND);
}

}  // namespace ssfsrvm::render
