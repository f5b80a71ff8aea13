#include "render/gl_api.hpp"

#include <stdexcept>

namespace ssfsrvm::render {

namespace {

template <class Fn>
Fn castProc(void* p) {
  // Object pointer to function pointer: conditionally supported, fine on every platform
  // with dlsym-style loaders (POSIX requires it).
  return reinterpret_cast<Fn>(p);
}

std::string glString(const GlApi& gl, GLenum what) {
  if (gl.GetString == nullptr) return {};
  const GLubyte* s = gl.GetString(what);
  return s != nullptr ? std::string(reinterpret_cast<const char*>(s)) : std::string{};
}

}  // namespace

std::vector<std::string> GlApi::load(GetProcAddressFn getProc) {
  std::vector<std::string> missing;
  if (getProc == nullptr) throw std::invalid_argument("GlApi::load: null loader");
#define SSFSRVM_GL_LOAD_MEMBER(type, name)            \
  name = castProc<type>(getProc("gl" #name));         \
  if (name == nullptr) missing.emplace_back("gl" #name);
  SSFSRVM_GL_FUNCTIONS(SSFSRVM_GL_LOAD_MEMBER)
#undef SSFSRVM_GL_LOAD_MEMBER
  return missing;
}

void GlApi::loadOrThrow(GetProcAddressFn getProc) {
  const std::vector<std::string> missing = load(getProc);
  if (!missing.empty()) {
    std::string msg = "OpenGL entry points not found:";
    for (const std::string& m : missing) msg += " " + m;
    throw std::runtime_error(msg);
  }
  GLint major = 0;
  GLint minor = 0;
  GetIntegerv(GL_MAJOR_VERSION, &major);
  GetIntegerv(GL_MINOR_VERSION, &minor);
  if (major < 3 || (major == 3 && minor < 3)) {
    throw std::runtime_error("OpenGL 3.3 core or newer is required, the context reports '" +
                             versionString() + "'");
  }
}

std::string GlApi::versionString() const { return glString(*this, GL_VERSION); }
std::string GlApi::rendererString() const { return glString(*this, GL_RENDERER); }

}  // namespace ssfsrvm::render
