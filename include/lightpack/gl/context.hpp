// OpenGL contexts: headless (EGL) and windowed (GLFW) behind one small interface.
// Floor: OpenGL 3.3 core (docs/architecture.md#opengl-baseline). Functions load through libepoxy.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

struct GLFWwindow;

namespace lightpack::gl {

/// No usable OpenGL 3.3 core context could be made. lightpack tools exit with code 3.
class ContextError : public std::runtime_error {
 public:
  explicit ContextError(const std::string& message) : std::runtime_error(message) {}
};

struct ContextInfo {
  std::string platform;  ///< "EGL device", "EGL surfaceless", "GLFW"
  std::string vendor, renderer, version, glslVersion;
  int major = 0, minor = 0;
};

struct ContextOptions {
  bool debug = false;  ///< request a debug context (KHR_debug messages)
};

class Context {
 public:
  virtual ~Context() = default;
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  virtual void makeCurrent() = 0;
  const ContextInfo& info() const { return info_; }

 protected:
  Context() = default;
  /// Fills info_ from the current context; throws ContextError below GL 3.3 core.
  void readInfo(std::string platform);
  ContextInfo info_;
};

/// A context with no window. Prefers the EGL device platform of a hardware driver, falls back
/// to Mesa's surfaceless platform (llvmpipe). Render into a Framebuffer.
std::unique_ptr<Context> createHeadlessContext(const ContextOptions& options = {});

/// A window with a context (GLFW). Needs a display (Xvfb in CI).
class WindowContext final : public Context {
 public:
  WindowContext(int width, int height, const std::string& title, const ContextOptions& options = {});
  ~WindowContext() override;
  void makeCurrent() override;
  GLFWwindow* window() const { return window_; }

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace lightpack::gl
