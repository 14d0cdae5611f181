#include "lightpack/gl/context.hpp"

#include <epoxy/gl.h>
#include <fmt/format.h>

namespace lightpack::gl {

namespace {
std::string glString(GLenum name) {
  const auto* s = reinterpret_cast<const char*>(glGetString(name));
  return s ? s : "";
}
}  // namespace

void Context::readInfo(std::string platform) {
  info_.platform = std::move(platform);
  info_.vendor = glString(GL_VENDOR);
  info_.renderer = glString(GL_RENDERER);
  info_.version = glString(GL_VERSION);
  info_.glslVersion = glString(GL_SHADING_LANGUAGE_VERSION);
  glGetIntegerv(GL_MAJOR_VERSION, &info_.major);
  glGetIntegerv(GL_MINOR_VERSION, &info_.minor);
  GLint profile = 0;
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  if (info_.major * 10 + info_.minor < 33 || !(profile & GL_CONTEXT_CORE_PROFILE_BIT)) {
    throw ContextError(fmt::format("{} gave OpenGL {} ({}); lightpack needs OpenGL 3.3 core",
                                   info_.platform, info_.version, info_.renderer));
  }
}

}  // namespace lightpack::gl
