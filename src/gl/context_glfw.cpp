#include "lightpack/gl/context.hpp"

#include <epoxy/gl.h>
#include <fmt/format.h>
#include <GLFW/glfw3.h>

namespace lightpack::gl {

WindowContext::WindowContext(int width, int height, const std::string& title, const ContextOptions& options) {
  if (!glfwInit()) {
    const char* why = nullptr;
    glfwGetError(&why);
    throw ContextError(fmt::format("GLFW could not start ({}); is there a display (DISPLAY, Xvfb)?",
                                   why ? why : "no reason given"));
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);  // macOS needs it for core contexts
  glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, options.debug ? GLFW_TRUE : GLFW_FALSE);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    const char* why = nullptr;
    glfwGetError(&why);
    glfwTerminate();
    throw ContextError(fmt::format("GLFW could not open an OpenGL 3.3 core window ({})", why ? why : "?"));
  }
  glfwMakeContextCurrent(window_);
  try {
    readInfo("GLFW");
  } catch (...) {
    glfwDestroyWindow(window_);
    glfwTerminate();
    throw;
  }
}

WindowContext::~WindowContext() {
  glfwDestroyWindow(window_);
  glfwTerminate();
}

void WindowContext::makeCurrent() {
  glfwMakeContextCurrent(window_);
  noteCurrent();
}

void WindowContext::releasePlatform() { glfwMakeContextCurrent(nullptr); }

}  // namespace lightpack::gl
