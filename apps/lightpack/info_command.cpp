// lightpack info: the GL context, its limits, and how many lights each path holds; lightpack info
// FILE: what a scene or glTF file holds (lights, objects, materials, material variants, cameras).
#include "cli.hpp"
#include "render_views.hpp"
#include "ui/wording.hpp"

#include "lightpack/gl/context.hpp"
#include "lightpack/gl/light_uniforms.hpp"
#include "lightpack/packing.hpp"
#include "lightpack/scene_assets.hpp"

#include <epoxy/gl.h>

#include <cstdio>
#include <memory>

namespace lightpack::cli {

namespace {

// What `path` holds, one line each.
int describeFile(const std::string& path) {
  const LoadedScene loaded = loadSceneFile(path);
  const Scene& scene = loaded.scene;
  std::printf("%s: %s, %s, %s\n", path.c_str(), ui::count(scene.lights.size(), "light").c_str(),
              ui::count(scene.objects.size(), "object").c_str(), ui::count(scene.materials.size(), "material").c_str());
  if (scene.materialVariants.empty()) {
    std::printf("material variants: none\n");
  } else {
    std::printf("material variants (--variant NAME): ");
    for (std::size_t i = 0; i < scene.materialVariants.size(); ++i) std::printf("%s%s", i ? ", " : "", scene.materialVariants[i].c_str());
    std::printf("\n");
  }
  if (!scene.cameras.empty()) std::printf("cameras (--camera N|NAME|all): %s\n", cameraList(scene.cameras).c_str());
  return kSuccess;
}

}  // namespace

std::function<int()> addInfo(CLI::App& app) {
  auto file = std::make_shared<std::string>();
  CLI::App* command = app.add_subcommand("info", "Show the OpenGL context, its limits and the light capacity of each path; "
                                                 "with FILE, what a scene or glTF file holds");
  command->add_option("file", *file, "A scene or glTF file: its lights, objects, materials, material variants and cameras");
  return [file]() -> int {
    if (!file->empty()) return describeFile(*file);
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
