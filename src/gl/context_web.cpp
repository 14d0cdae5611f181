// The web build's context: WebGL 2 on an HTML canvas, through emscripten's html5 API. WebGL 2 is
// OpenGL ES 3.0; lightpack's renderers draw into RGBA32F targets, which WebGL 2 renders to and
// blends only with EXT_color_buffer_float and EXT_float_blend, so both are required.
#include "lightpack/gl/context.hpp"
#include "lightpack/gl/gl_api.hpp"

#include <emscripten/html5.h>
#include <fmt/format.h>

namespace lightpack::gl {

namespace {

class CanvasContext final : public Context {
 public:
  explicit CanvasContext(const std::string& selector) {
    EmscriptenWebGLContextAttributes attributes;
    emscripten_webgl_init_context_attributes(&attributes);
    attributes.majorVersion = 2;
    attributes.minorVersion = 0;
    attributes.alpha = false;
    attributes.antialias = false;  // the desktop renders without multisampling: same pixels
    attributes.depth = true;
    attributes.preserveDrawingBuffer = true;  // pages and tests read the canvas after a frame
    context_ = emscripten_webgl_create_context(selector.c_str(), &attributes);
    if (context_ <= 0) throw ContextError(fmt::format("{}: this browser gave no WebGL 2 context", selector));
    makeCurrent();
    for (const char* extension : {"EXT_color_buffer_float", "EXT_float_blend"}) {
      if (!emscripten_webgl_enable_extension(context_, extension)) {
        throw ContextError(fmt::format("this browser's WebGL 2 lacks {} (lightpack renders into float targets)", extension));
      }
    }
    emscripten_webgl_enable_extension(context_, "OES_texture_float_linear");  // optional: filtered float reads
    readInfo("WebGL 2");
  }
  ~CanvasContext() override { emscripten_webgl_destroy_context(context_); }

  void makeCurrent() override {
    emscripten_webgl_make_context_current(context_);
    noteCurrent();
  }

 private:
  EMSCRIPTEN_WEBGL_CONTEXT_HANDLE context_ = 0;
};

}  // namespace

std::unique_ptr<Context> createCanvasContext(const std::string& selector) {
  return std::make_unique<CanvasContext>(selector);
}

}  // namespace lightpack::gl
