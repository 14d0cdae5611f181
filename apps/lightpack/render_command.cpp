// lightpack render SCENE -o OUT.png|OUT.exr|OUT.pfm [--size WxH] [--renderer ...] [--debug light-count]
#include "cli.hpp"
#include "ui/show_options.hpp"
#include "ui/wording.hpp"

#include "lightpack/error.hpp"
#include "lightpack/gl/context.hpp"
#include "lightpack/gl/renderer.hpp"
#include "lightpack/image_io.hpp"
#include "lightpack/scene_assets.hpp"
#include "lightpack/scene_io.hpp"
#include "lightpack/tone_mapping.hpp"

#include <epoxy/gl.h>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <memory>

namespace lightpack::cli {

namespace {
struct RenderArgs {
  std::string scene;
  std::string output;
  std::string size = "1280x720";
  std::string renderer = "auto";
  std::string debug;
  ui::ShowOptions show;
};
}  // namespace

std::function<int()> addRender(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* command = app.add_subcommand("render", "Render a scene file to an image, headless");
  command->add_option("scene", args->scene, "Scene file (.json, .gltf or .glb)")->required();
  command->add_option("-o,--output", args->output, "Output image: .png (8-bit sRGB), .exr or .pfm (linear float)")
      ->required();
  command->add_option("--size", args->size, "Image size WxH, 1 to 16384 on a side")->capture_default_str();
  addRendererOption(*command, args->renderer);
  command->add_option("--debug", args->debug,
                      "light-count: a heat map of the lights each pixel evaluates (.pfm/.exr: R = evaluated, "
                      "G = lights that add something)")
      ->check(CLI::IsMember({"light-count"}));
  ui::addShowOptions(*command, args->show);

  return [args]() {
    const glm::ivec2 size = parseSize(args->size);
    try {
      imageFormatFor(args->output);
    } catch (const Error& e) {
      throw UsageError(e.what());
    }
    const auto start = std::chrono::steady_clock::now();
    LoadedScene loaded = ui::loadToShow(args->scene, args->show);
    if (args->debug.empty()) ui::lightWithDefaultRig(loaded.scene, args->show, args->scene, "lightpack render");
    const Scene& scene = loaded.scene;
    const SceneAssets& assets = loaded.assets;
    const gl::RendererKind kind = gl::rendererKindFor(args->renderer, scene.lights.size());

    const auto context = gl::createHeadlessContext();
    GLint maxSize = 0, viewport[2] = {0, 0};
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport);
    const int limit = std::min({maxSize, viewport[0], viewport[1]});
    if (size.x > limit || size.y > limit) {
      throw UsageError(fmt::format("--size {}x{} is larger than this GL allows ({} on a side)", size.x, size.y, limit));
    }
    std::unique_ptr<gl::Renderer> renderer;
    try {
      renderer = gl::makeRenderer(kind, scene, assets);
    } catch (const Error& e) {
      const bool forward = kind == gl::RendererKind::Forward;
      throw Error(fmt::format("{}: {}{}", args->scene, e.what(), forward ? " (try --renderer clustered, or auto)" : ""));
    }
    Image image;
    if (args->debug == "light-count") {
      float most = 0;
      if (imageFormatFor(args->output) == ImageFormat::Png) {
        image = renderer->renderHeatMap(scene.camera, size, 0, &most);
      } else {
        image = renderer->renderLightCounts(scene.camera, size);
        for (std::size_t p = 0; p < image.rgba.size(); p += 4) most = std::max(most, image.rgba[p]);
      }
      std::printf("light count: at most %g lights evaluated per pixel\n", static_cast<double>(most));
    } else {
      image = renderer->render(scene.camera, size);
      // 8-bit output is exposed and tone-mapped; EXR and PFM keep the shader's linear values.
      if (imageFormatFor(args->output) == ImageFormat::Png) image = toneMapped(image, scene.exposure, scene.toneMap);
    }
    writeImage(args->output, image);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::printf("wrote %s (%dx%d, %s, %s, %s renderer, %.0f ms)\n", args->output.c_str(), size.x, size.y,
                ui::count(scene.lights.size(), "light").c_str(), ui::count(scene.objects.size(), "object").c_str(),
                gl::toString(renderer->kind()), ms);
    return kSuccess;
  };
}

}  // namespace lightpack::cli
