#include "ui/show_options.hpp"

#include "ui/exit_codes.hpp"

#include "lightpack/gl/multisample.hpp"
#include "lightpack/tone_mapping.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <optional>

namespace lightpack::ui {

void addShowOptions(CLI::App& command, ShowOptions& options) {
  command.add_option("--exposure", options.exposure, "EV: 8-bit output is scaled by 2^EV (default: the scene's, 0)");
  command.add_option("--tone-map", options.toneMap, "none, pbr-neutral or aces, for 8-bit output (default: the scene's, none)")
      ->check(CLI::IsMember(enumNames<ToneMapper>()));
  command.add_option("--shading", options.shading,
                     "glTF materials as pbr (exactly, the default) or blinn-phong (mapped onto the lecture's model)")
      ->check(CLI::IsMember(enumNames<ShadingModel>()))
      ->capture_default_str();
  command.add_flag("--no-default-lights", options.noDefaultLights,
                   "Keep a scene with no lights dark instead of lighting it with the default rig");
  command.add_option("--samples", options.samples,
                     "Anti-aliasing: samples per pixel (MSAA), 1 for none; the counts this GL offers (llvmpipe: 1, 4)")
      ->capture_default_str();
}

void checkSamples(int samples) {
  try {
    gl::checkSampleCount(samples);
  } catch (const Error& e) {
    throw UsageError(std::string("--samples: ") + e.what());
  }
}

LoadedScene loadToShow(const std::string& path, const ShowOptions& options) {
  SceneLoadOptions load;
  const std::optional<ShadingModel> shading = enumNamed<ShadingModel>(options.shading);
  if (!shading) throw UsageError(fmt::format("--shading {} must be {}", options.shading, quotedEnumNames<ShadingModel>()));
  load.gltfShading = *shading;
  LoadedScene loaded = loadSceneFile(path, load);
  for (const std::string& warning : loaded.warnings) std::fprintf(stderr, "warning: %s\n", warning.c_str());
  Scene& scene = loaded.scene;
  if (options.exposure) {
    if (const std::string problem = exposureProblem(*options.exposure); !problem.empty()) {
      throw UsageError("--exposure " + problem);
    }
    scene.exposure = *options.exposure;
  }
  if (options.toneMap) scene.toneMap = *toneMapperFor(*options.toneMap);
  return loaded;
}

bool lightWithDefaultRig(Scene& scene, const ShowOptions& options, const std::string& path, const std::string& who) {
  if (!isUnlit(scene)) return false;
  if (options.noDefaultLights) {
    std::fprintf(stderr, "%s: %s has no lights and no ambient light: the image will be black\n", who.c_str(),
                 path.c_str());
    return false;
  }
  addDefaultLights(scene);
  std::fprintf(stderr, "%s: %s has no lights; lit by the default rig, a key and a fill light "
               "(--no-default-lights keeps it dark)\n", who.c_str(), path.c_str());
  return true;
}

}  // namespace lightpack::ui
