// lightpack render SCENE -o OUT.png|OUT.exr|OUT.pfm [--size WxH] [--renderer forward]
#include "cli.hpp"

#include "lightpack/error.hpp"
#include "lightpack/gl/context.hpp"
#include "lightpack/image_io.hpp"
#include "lightpack/gl/forward_renderer.hpp"
#include "lightpack/scene_assets.hpp"
#include "lightpack/scene_io.hpp"

#include <epoxy/gl.h>
#include <fmt/format.h>

#include <chrono>
#include <memory>

namespace lightpack::cli {

namespace {
struct RenderArgs {
  std::string scene;
  std::string output;
  std::string size = "1280x720";
  std::string renderer = "forward";
};
}  // namespace

std::function<int()> addRender(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* command = app.add_subcommand("render", "Render a scene file to an image, headless");
  command->add_option("scene", args->scene, "Scene file (.json)")->required();
  command->add_option("-o,--output", args->output, "Output image: .png (8-bit sRGB), .exr or .pfm (linear float)")
      ->required();
  command->add_option("--size", args->size, "Image size WxH, 1 to 16384 on a side")->capture_default_str();
  command->add_option("--renderer", args->renderer, "Which renderer draws the scene")
      ->check(CLI::IsMember({"forward"}))
      ->capture_default_str();

  return [args]() {
    const glm::ivec2 size = parseSize(args->size);
    try {
      imageFormatFor(args->output);
    } catch (const Error& e) {
      throw UsageError(e.what());
    }
    const auto start = std::chrono::steady_clock::now();
    const Scene scene = loadScene(args->scene);
    const SceneAssets assets = loadAssets(scene, args->scene);
    if (static_cast<int>(scene.lights.size()) > kDefaultMaxLights) {
      throw Error(fmt::format("{}: {} lights, but the forward renderer holds at most {} (MAX_LIGHTS)",
                              args->scene, scene.lights.size(), kDefaultMaxLights));
    }

    const auto context = gl::createHeadlessContext();
    GLint maxSize = 0, viewport[2] = {0, 0};
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport);
    const int limit = std::min({maxSize, viewport[0], viewport[1]});
    if (size.x > limit || size.y > limit) {
      throw UsageError(fmt::format("--size {}x{} is larger than this GL allows ({} on a side)", size.x, size.y, limit));
    }
    ForwardRenderer renderer(scene, assets);
    const Image image = renderer.render(scene.camera, size);
    writeImage(args->output, image);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::printf("wrote %s (%dx%d, %zu lights, %zu objects, %s renderer, %.0f ms)\n", args->output.c_str(), size.x,
                size.y, scene.lights.size(), scene.objects.size(), args->renderer.c_str(), ms);
    return kSuccess;
  };
}

}  // namespace lightpack::cli
