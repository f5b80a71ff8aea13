#pragma once
// Our own table of OpenGL 3.3 core entry points.
//
// Nothing in render/ calls a gl* symbol directly and no GL library is linked: every entry
// point is fetched at run time through a `void* (*)(const char*)` loader (OSMesaGetProcAddress
// off screen, glfwGetProcAddress in a window). Linking libGL/libOpenGL next to OSMesa makes
// the GLVND stubs shadow OSMesa's functions, so keep it that way.
//
// The function-pointer typedefs (PFNGL...PROC) and enums come from <GL/glcorearb.h>, which
// declares no prototypes unless GL_GLEXT_PROTOTYPES is defined (we never define it).
// Do not include <GL/gl.h> (or <GL/osmesa.h>, which includes it) in the same translation unit.

#include "render/get_proc.hpp"

#include <GL/glcorearb.h>

#include <string>
#include <vector>

namespace ssfsrvm::render {

// X(typedef, Name): the member is `Name`, the loaded symbol is "gl" #Name.
#define SSFSRVM_GL_FUNCTIONS(X)                                   \
  /* state, clearing, queries */                                  \
  X(PFNGLGETERRORPROC, GetError)                                  \
  X(PFNGLGETSTRINGPROC, GetString)                                \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                            \
  X(PFNGLGETFLOATVPROC, GetFloatv)                                \
  X(PFNGLENABLEPROC, Enable)                                      \
  X(PFNGLDISABLEPROC, Disable)                                    \
  X(PFNGLVIEWPORTPROC, Viewport)                                  \
  X(PFNGLSCISSORPROC, Scissor)                                    \
  X(PFNGLCLEARCOLORPROC, ClearColor)                              \
  X(PFNGLCLEARDEPTHPROC, ClearDepth)                              \
  X(PFNGLCLEARPROC, Clear)                                        \
  X(PFNGLBLENDEQUATIONPROC, BlendEquation)                        \
  X(PFNGLBLENDFUNCSEPARATEPROC, BlendFuncSeparate)                \
  X(PFNGLDEPTHFUNCPROC, DepthFunc)                                \
  X(PFNGLDEPTHMASKPROC, DepthMask)                                \
  X(PFNGLPOLYGONOFFSETPROC, PolygonOffset)                        \
  X(PFNGLPOLYGONMODEPROC, PolygonMode)                            \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                            \
  X(PFNGLREADPIXELSPROC, ReadPixels)                              \
  X(PFNGLREADBUFFERPROC, ReadBuffer)                              \
  X(PFNGLFINISHPROC, Finish)                                      \
  /* framebuffer objects (multisampled 3-D view) */               \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                    \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)              \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                    \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)    \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)      \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                  \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)            \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                  \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample) \
  X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)                    \
  /* textures */                                                  \
  X(PFNGLGENTEXTURESPROC, GenTextures)                            \
  X(PFNGLDELETETEXTURESPROC, DeleteTextures)                      \
  X(PFNGLBINDTEXTUREPROC, BindTexture)                            \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                        \
  X(PFNGLTEXIMAGE2DPROC, TexImage2D)                              \
  X(PFNGLTEXPARAMETERIPROC, TexParameteri)                        \
  /* shaders and programs */                                      \
  X(PFNGLCREATESHADERPROC, CreateShader)                          \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                          \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                        \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                            \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                  \
  X(PFNGLDELETESHADERPROC, DeleteShader)                          \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                        \
  X(PFNGLATTACHSHADERPROC, AttachShader)                          \
  X(PFNGLDETACHSHADERPROC, DetachShader)                          \
  X(PFNGLBINDATTRIBLOCATIONPROC, BindAttribLocation)              \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                            \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                          \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                        \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                              \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)              \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                                \
  X(PFNGLUNIFORM1FPROC, Uniform1f)                                \
  X(PFNGLUNIFORM2FPROC, Uniform2f)                                \
  X(PFNGLUNIFORM3FPROC, Uniform3f)                                \
  X(PFNGLUNIFORM4FPROC, Uniform4f)                                \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)                  \
  /* buffers, vertex arrays, drawing */                           \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                              \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                        \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                              \
  X(PFNGLBUFFERDATAPROC, BufferData)                              \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                    \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)              \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                    \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)    \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)            \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)                              \
  X(PFNGLDRAWELEMENTSPROC, DrawElements)                          \
  X(PFNGLDRAWELEMENTSBASEVERTEXPROC, DrawElementsBaseVertex)

/// The loaded entry points. Call as `gl.Clear(GL_COLOR_BUFFER_BIT)`.
/// A table is tied to the context that was current when it was loaded (GL pointers are
/// context-independent on Mesa and GLX, but keep one table per context to be safe).
struct GlApi {
#define SSFSRVM_GL_DECLARE_MEMBER(type, name) type name = nullptr;
  SSFSRVM_GL_FUNCTIONS(SSFSRVM_GL_DECLARE_MEMBER)
#undef SSFSRVM_GL_DECLARE_MEMBER

  /// Fills every entry through `getProc`; returns the names ("glXxx") that came back null.
  std::vector<std::string> load(GetProcAddressFn getProc);

  /// Loads and throws std::runtime_error naming the missing entry points if any is null, or if
  /// the current context is older than OpenGL 3.3.
  void loadOrThrow(GetProcAddressFn getProc);

  /// GL_VERSION / GL_RENDERER of the current context ("" before loading).
  [[nodiscard]] std::string versionString() const;
  [[nodiscard]] std::string rendererString() const;
};

}  // namespace ssfsrvm::render
