#pragma once
// Shader/program helpers over the GlApi table (internal to render/).

#include "render/gl_api.hpp"

#include <string>

namespace ssfsrvm::render::detail {

/// Compiles and links a vertex + fragment program; throws std::runtime_error with the info
/// log on failure. `what` names the program in error messages.
GLuint buildProgram(const GlApi& gl, const char* vertexSource, const char* fragmentSource,
                    const std::string& what);

/// Offset of a byte position inside a bound buffer, as the pointer GL expects.
inline const void* bufferOffset(std::size_t bytes) {
  return reinterpret_cast<const void*>(bytes);
}

}  // namespace ssfsrvm::render::detail
