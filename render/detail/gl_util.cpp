#include "render/detail/gl_util.hpp"

#include <stdexcept>
#include <vector>

namespace ssfsrvm::render::detail {

namespace {

GLuint compile(const GlApi& gl, GLenum type, const char* source, const std::string& what) {
  const GLuint shader = gl.CreateShader(type);
  gl.ShaderSource(shader, 1, &source, nullptr);
  gl.CompileShader(shader);
  GLint ok = GL_FALSE;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint len = 0;
    gl.GetShaderiv(shader, GL_INFO_LOG_LENGTH, &len);
    std::vector<char> log(static_cast<std::size_t>(len > 1 ? len : 1), '\0');
    gl.GetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
    gl.DeleteShader(shader);
    throw std::runtime_error(what + ": " + (type == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                             " shader does not compile:\n" + log.data());
  }
  return shader;
}

}  // namespace

GLuint buildProgram(const GlApi& gl, const char* vertexSource, const char* fragmentSource,
                    const std::string& what) {
  const GLuint vs = compile(gl, GL_VERTEX_SHADER, vertexSource, what);
  GLuint fs = 0;
  try {
    fs = compile(gl, GL_FRAGMENT_SHADER, fragmentSource, what);
  } catch (...) {
    gl.DeleteShader(vs);
    throw;
  }
  const GLuint program = gl.CreateProgram();
  gl.AttachShader(program, vs);
  gl.AttachShader(program, fs);
  gl.LinkProgram(program);
  gl.DetachShader(program, vs);
  gl.DetachShader(program, fs);
  gl.DeleteShader(vs);
  gl.DeleteShader(fs);
  GLint ok = GL_FALSE;
  gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint len = 0;
    gl.GetProgramiv(program, GL_INFO_LOG_LENGTH, &len);
    std::vector<char> log(static_cast<std::size_t>(len > 1 ? len : 1), '\0');
    gl.GetProgramInfoLog(program, static_cast<GLsizei>(log.size()), nullptr, log.data());
    gl.DeleteProgram(program);
    throw std::runtime_error(what + ": program does not link:\n" + std::string(log.data()));
  }
  return program;
}

}  // namespace ssfsrvm::render::detail
