#include "lightpack/gl/context.hpp"
#include "lightpack/gl/objects.hpp"

#include "lightpack/error.hpp"
#include "lightpack/log.hpp"

#include "lightpack/gl/gl_api.hpp"
#include <fmt/format.h>

#include <atomic>
#include <mutex>
#include <set>
#include <string>

namespace lightpack::gl {

namespace {
std::atomic<std::uint64_t> nextSerial{1};
thread_local std::uint64_t currentSerial = 0;  // 0: no lightpack context is current here
}  // namespace

Context::Context() : serial_(nextSerial++) {}

Context::~Context() {
  if (currentSerial == serial_) currentSerial = 0;
}

void Context::noteCurrent() { currentSerial = serial_; }

void Context::release() {
  if (currentSerial != serial_) return;
  releasePlatform();
  currentSerial = 0;
}

std::uint64_t currentContextSerial() { return currentSerial; }

std::uint64_t detail::requireContext(const char* what) {
  if (currentSerial == 0) {
    throw Error(fmt::format("making {} needs a current OpenGL context: create a lightpack::gl::Context "
                            "(createHeadlessContext() or WindowContext) first", what));
  }
  return currentSerial;
}

bool detail::stillCurrent(std::uint64_t context, const char* what) {
  if (context == currentSerial) return true;
  static std::mutex mutex;
  static std::set<std::string> reported;
  const std::lock_guard lock(mutex);
  if (reported.insert(what).second) {
    logWarning(fmt::format("lightpack: {} outlived its OpenGL context (or was destroyed while another was "
                           "current) and could not be deleted; destroy GL objects before their context",
                           what));
  }
  return false;
}

namespace {
std::string glString(GLenum name) {
  const auto* s = reinterpret_cast<const char*>(glGetString(name));
  return s ? s : "";
}
}  // namespace

bool currentContextIsSoftware() {
#ifdef __EMSCRIPTEN__
  return false;
#else
  const std::string renderer = glString(GL_RENDERER);
  return renderer.find("llvmpipe") != std::string::npos || renderer.find("softpipe") != std::string::npos;
#endif
}

void Context::readInfo(std::string platform) {
  noteCurrent();
  info_.platform = std::move(platform);
  info_.vendor = glString(GL_VENDOR);
  info_.renderer = glString(GL_RENDERER);
  info_.version = glString(GL_VERSION);
  info_.glslVersion = glString(GL_SHADING_LANGUAGE_VERSION);
  glGetIntegerv(GL_MAJOR_VERSION, &info_.major);
  glGetIntegerv(GL_MINOR_VERSION, &info_.minor);
#if defined(__EMSCRIPTEN__)
  if (info_.major < 3) {
    throw ContextError(fmt::format("{} gave OpenGL ES {} ({}); lightpack needs WebGL 2 (OpenGL ES 3.0)",
                                   info_.platform, info_.version, info_.renderer));
  }
#else
  GLint profile = 0;
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  if (info_.major * 10 + info_.minor < 33 || !(profile & GL_CONTEXT_CORE_PROFILE_BIT)) {
    throw ContextError(fmt::format("{} gave OpenGL {} ({}); lightpack needs OpenGL 3.3 core",
                                   info_.platform, info_.version, info_.renderer));
  }
#endif
}

}  // namespace lightpack::gl
