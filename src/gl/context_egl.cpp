// Headless contexts through EGL (docs/architecture.md#opengl-baseline). Pitfalls on Debian 12 (Mesa 22.3, libepoxy 1.5):
// include <epoxy/egl.h> (not <EGL/egl.h>), and use eglGetPlatformDisplayEXT, which is a client
// extension and so has a provider before any display exists.
#include "lightpack/gl/context.hpp"

#include <epoxy/egl.h>
#include <epoxy/gl.h>
#include <fmt/format.h>

#include <cstring>
#include <map>
#include <mutex>
#include <vector>

namespace lightpack::gl {
namespace {

bool hasExtension(const char* list, const char* name) {
  if (!list) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  }
  return false;
}

// EGL gives one EGLDisplay per platform and device, however often it is asked, and
// eglTerminate on it ends every context made on it (EGL 1.5, section 3.2) — a second context's
// destructor would end the first (seen as eglMakeCurrent failing with EGL_BAD_DISPLAY). So the
// contexts count their uses of each display, and the last one terminates it.
class DisplayUses {
 public:
  static bool initialize(EGLDisplay display) {
    const std::lock_guard<std::mutex> lock(mutex());
    int& uses = counts()[display];
    EGLint major = 0, minor = 0;
    if (uses == 0 && !eglInitialize(display, &major, &minor)) {
      counts().erase(display);
      return false;
    }
    ++uses;
    return true;
  }
  static void terminate(EGLDisplay display) {
    const std::lock_guard<std::mutex> lock(mutex());
    const auto found = counts().find(display);
    if (found == counts().end() || --found->second > 0) return;
    counts().erase(found);
    eglTerminate(display);
  }

 private:
  // Never destroyed: a context held by a static (a test fixture's) goes after every static
  // destructor has run, and still counts its display.
  static std::map<EGLDisplay, int>& counts() {
    static auto* uses = new std::map<EGLDisplay, int>;
    return *uses;
  }
  static std::mutex& mutex() {
    static auto* m = new std::mutex;
    return *m;
  }
};

class EglContext final : public Context {
 public:
  explicit EglContext(const ContextOptions& options) {
    const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!hasExtension(clientExtensions, "EGL_EXT_platform_base")) {
      throw ContextError("EGL has no EGL_EXT_platform_base: no headless OpenGL on this machine");
    }
    std::string platform;
    if (EGLDisplay device = hardwareDeviceDisplay(clientExtensions); device != EGL_NO_DISPLAY) {
      if (tryCreate(device, options)) platform = "EGL device";
    }
    if (platform.empty() && hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless")) {
      EGLDisplay surfaceless = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
      if (surfaceless != EGL_NO_DISPLAY && tryCreate(surfaceless, options)) platform = "EGL surfaceless";
    }
    if (platform.empty()) {
      throw ContextError("no EGL platform (device or Mesa surfaceless) gave an OpenGL 3.3 core context");
    }
    try {
      readInfo(platform);
    } catch (...) {
      destroy();
      throw;
    }
  }

  ~EglContext() override { destroy(); }

  // EGL binds a context for the thread's current API, which is OpenGL ES until the thread says
  // otherwise: each thread that makes or releases this context says OpenGL first.
  void makeCurrent() override {
    eglBindAPI(EGL_OPENGL_API);
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      throw ContextError(fmt::format("eglMakeCurrent failed (0x{:x})", eglGetError()));
    }
    noteCurrent();
  }

 private:
  void releasePlatform() override {
    eglBindAPI(EGL_OPENGL_API);
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }

  // Unbinds this context only if it is this thread's (another one current here stays so).
  void destroy() {
    eglBindAPI(EGL_OPENGL_API);
    if (eglGetCurrentContext() == context_) eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    DisplayUses::terminate(display_);
  }

  // The first EGL device that is not a software renderer, as a display; EGL_NO_DISPLAY if none.
  static EGLDisplay hardwareDeviceDisplay(const char* clientExtensions) {
    if (!hasExtension(clientExtensions, "EGL_EXT_device_enumeration") ||
        !hasExtension(clientExtensions, "EGL_EXT_platform_device")) {
      return EGL_NO_DISPLAY;
    }
    EGLint count = 0;
    if (!eglQueryDevicesEXT(0, nullptr, &count) || count <= 0) return EGL_NO_DISPLAY;
    std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
    eglQueryDevicesEXT(count, devices.data(), &count);
    for (EGLDeviceEXT device : devices) {
      const char* deviceExtensions = eglQueryDeviceStringEXT(device, EGL_EXTENSIONS);
      if (hasExtension(deviceExtensions, "EGL_MESA_device_software")) continue;  // llvmpipe
      EGLDisplay display = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
      if (display != EGL_NO_DISPLAY) return display;
    }
    return EGL_NO_DISPLAY;
  }

  bool tryCreate(EGLDisplay display, const ContextOptions& options) {
    if (!DisplayUses::initialize(display)) return false;
    const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
    if (!hasExtension(extensions, "EGL_KHR_no_config_context") ||
        !hasExtension(extensions, "EGL_KHR_surfaceless_context") || !eglBindAPI(EGL_OPENGL_API)) {
      DisplayUses::terminate(display);
      return false;
    }
    const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3,
                                 EGL_CONTEXT_MINOR_VERSION, 3,
                                 EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                 EGL_CONTEXT_OPENGL_DEBUG, options.debug ? EGL_TRUE : EGL_FALSE,
                                 EGL_NONE};
    EGLContext context = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
    if (context == EGL_NO_CONTEXT) {
      DisplayUses::terminate(display);
      return false;
    }
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
      eglDestroyContext(display, context);
      DisplayUses::terminate(display);
      return false;
    }
    display_ = display;
    context_ = context;
    return true;
  }

  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<Context> createHeadlessContext(const ContextOptions& options) {
  return std::make_unique<EglContext>(options);
}

}  // namespace lightpack::gl
