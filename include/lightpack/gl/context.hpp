// OpenGL contexts: headless (EGL) and windowed (GLFW) behind one small interface.
// Floor: OpenGL 3.3 core (docs/architecture.md#opengl-baseline). Functions load through libepoxy.
#pragma once

#include "lightpack/error.hpp"

#include <cstdint>
#include <memory>
#include <string>

struct GLFWwindow;

namespace lightpack::gl {

/// No usable OpenGL 3.3 core context could be made. A lightpack::Error, so that a caller
/// catching those sees it too; lightpack tools exit with code 3 for it.
class ContextError : public Error {
 public:
  using Error::Error;
};

struct ContextInfo {
  std::string platform;  ///< "EGL device", "EGL surfaceless", "GLFW"
  std::string vendor, renderer, version, glslVersion;
  int major = 0, minor = 0;
};

/// Whether the current context draws on the CPU (Mesa's llvmpipe or softpipe), where work the
/// GL would do on one core is better done on lightpack's threads (texture mipmaps). False in the
/// web build, which has no threads.
bool currentContextIsSoftware();

struct ContextOptions {
  bool debug = false;  ///< request a debug context (KHR_debug messages)
};

/// Owns an OpenGL context. lightpack tracks which one is current on each thread (the one made or
/// made current last), so that GL objects can refuse to be made without one and know whether
/// theirs is still there when they go. Make it current through makeCurrent(), not the platform.
class Context {
 public:
  virtual ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  virtual void makeCurrent() = 0;
  /// Makes no context current on this thread if this one is, so that another thread may make it
  /// current (a context is current on one thread at a time).
  void release();
  const ContextInfo& info() const { return info_; }
  /// Tells this context from every other one of the process (GL objects remember it).
  std::uint64_t serial() const { return serial_; }

 protected:
  Context();
  /// Fills info_ from the current context; throws ContextError below GL 3.3 core.
  void readInfo(std::string platform);
  /// Records that this context is now current on this thread (makeCurrent and construction).
  void noteCurrent();
  /// The platform's part of release(): unbinds this context from the calling thread.
  virtual void releasePlatform() {}
  ContextInfo info_;

 private:
  std::uint64_t serial_;
};

/// The serial of the lightpack context current on this thread; 0 when none is.
std::uint64_t currentContextSerial();

/// A context with no window. Prefers the EGL device platform of a hardware driver, falls back
/// to Mesa's surfaceless platform (llvmpipe). Render into a Framebuffer.
std::unique_ptr<Context> createHeadlessContext(const ContextOptions& options = {});

/// The web build only: a WebGL 2 context on the canvas `selector` names ("#view"). Needs
/// EXT_color_buffer_float and EXT_float_blend (throws ContextError without them).
std::unique_ptr<Context> createCanvasContext(const std::string& selector);

/// A window with a context (GLFW). Needs a display (Xvfb in CI).
class WindowContext final : public Context {
 public:
  WindowContext(int width, int height, const std::string& title, const ContextOptions& options = {});
  ~WindowContext() override;
  void makeCurrent() override;
  GLFWwindow* window() const { return window_; }

 protected:
  void releasePlatform() override;

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace lightpack::gl
