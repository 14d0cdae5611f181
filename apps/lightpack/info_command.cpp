// lightpack info: the GL context, its limits, and how many lights each path holds.
#include "cli.hpp"

#include "lightpack/gl/context.hpp"
#include "lightpack/gl/light_uniforms.hpp"
#include "lightpack/packing.hpp"

#include <epoxy/gl.h>

#include <cstdio>

namespace lightpack::cli {

std::function<int()> addInfo(CLI::App& app) {
  app.add_subcommand("info", "Show the OpenGL context, its limits and the light capacity of each path");
  return []() {
    const auto context = gl::createHeadlessContext();
    const gl::ContextInfo& info = context->info();
    GLint fragmentVectors = 0, renderbuffer = 0, textureBuffer = 0, layers = 0;
    glGetIntegerv(GL_MAX_FRAGMENT_UNIFORM_VECTORS, &fragmentVectors);
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &renderbuffer);
    glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &textureBuffer);
    glGetIntegerv(GL_MAX_ARRAY_TEXTURE_LAYERS, &layers);
    std::printf("platform:        %s\n", info.platform.c_str());
    std::printf("renderer:        %s (%s)\n", info.renderer.c_str(), info.vendor.c_str());
    std::printf("OpenGL:          %s, GLSL %s\n", info.version.c_str(), info.glslVersion.c_str());
    std::printf("limits:          %d fragment uniform vec4, %d px renderbuffers, %d texture-buffer texels, "
                "%d array layers\n", fragmentVectors, renderbuffer, textureBuffer, layers);
    std::printf("forward path:    MAX_LIGHTS %d by default; this GL's uniform budget holds up to %d\n",
                kDefaultMaxLights, gl::uniformArrayCapacity(fragmentVectors));
    return kSuccess;
  };
}

}  // namespace lightpack::cli
