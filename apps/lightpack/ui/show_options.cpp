#include "ui/show_options.hpp"

#include "ui/environment_light.hpp"
#include "ui/exit_codes.hpp"

#include "lightpack/gl/multisample.hpp"
#include "lightpack/tone_mapping.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <optional>

namespace lightpack::ui {

void applyVariant(Scene& scene, const std::string& name) {
  try {
    selectVariant(scene, name);
  } catch (const Error& e) {
    throw UsageError(std::string("--") + e.what());  // the option's name: "--variant blue: ..."
  }
}

void addShowOptions(CLI::App& command, ShowOptions& options) {
  command.add_option("--variant", options.variant,
                     "A material variant of a glTF file (KHR_materials_variants; lightpack info FILE lists them)");
  command.add_option("--exposure", options.exposure, "EV: 8-bit output is scaled by 2^EV (default: the scene's, 0)");
  command.add_option("--tone-map", options.toneMap, "none, pbr-neutral or aces, for 8-bit output (default: the scene's, none)")
      ->check(CLI::IsMember(enumNames<ToneMapper>()));
  command.add_option("--shading", options.shading,
                     "glTF materials as pbr (exactly, the default) or blinn-phong (mapped onto the lecture's model)")
      ->check(CLI::IsMember({toString(ShadingModel::Pbr), toString(ShadingModel::BlinnPhong)}))
      ->capture_default_str();
  command.add_flag("--no-default-lights", options.noDefaultLights,
                   "Keep a scene with no lights dark instead of lighting it with the default rig");
  command.add_option("--environment", options.environment,
                     "Environment light: an equirectangular .hdr or .exr panorama, neutral (the built-in studio) or none "
                     "(default: the scene's; a glTF file with no lights gets neutral)");
  command.add_option("--environment-intensity", options.environmentIntensity, "Scales the environment's radiance (default: the scene's, 1)")
      ->check(CLI::NonNegativeNumber);
  command.add_option("--environment-rotation", options.environmentRotation,
                     "Turns the environment about +Y, degrees counter-clockwise seen from above (default: the scene's, 0)");
  command.add_option("--background", options.background,
                     "Behind the scene: none (transparent, alpha 0 in PNG and WebP: thumbnails; with or without an "
                     "environment), and while an environment lights it color (its mean), sharp or blurred (the environment "
                     "itself; default: the scene's, blurred)")
      ->check(CLI::IsMember(enumNames<Background>()));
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

namespace {
bool isGltf(const std::string& path) {
  const std::string extension = std::filesystem::path(path).extension().string();
  return extension == ".gltf" || extension == ".glb" || extension == ".GLTF" || extension == ".GLB";
}

// --environment and its intensity and rotation over what the scene says. A file named on the
// command line is relative to the working folder (the scene's own are relative to its folder).
void applyEnvironmentOptions(Scene& scene, const ShowOptions& options, const std::string& path) {
  if (options.environment) {
    if (*options.environment == "none") {
      scene.environment.reset();
    } else {
      const bool neutral = *options.environment == kNeutralEnvironment;
      scene.environment = SceneEnvironment{neutral ? *options.environment : std::filesystem::absolute(*options.environment).string()};
    }
  }
  const bool tuned = options.environmentIntensity || options.environmentRotation || options.background;
  if (tuned && !scene.environment && isGltf(path) && isUnlit(scene) && !options.noDefaultLights && options.environment != "none") {
    scene.environment = SceneEnvironment{kNeutralEnvironment};  // the default it gets (lightWithDefaultRig), tuned
  }
  const bool transparentOnly = options.background == "none" && !options.environmentIntensity && !options.environmentRotation;
  if (tuned && !scene.environment && !transparentOnly) {
    throw UsageError("--environment-intensity, --environment-rotation and --background (but none) need an environment "
                     "(--environment FILE|neutral, or the scene's)");
  }
  if (!scene.environment) return;  // --background none alone: lightWithEnvironment makes it transparent
  if (options.environmentIntensity) scene.environment->intensity = *options.environmentIntensity;
  if (options.environmentRotation) scene.environment->rotation = *options.environmentRotation;
  if (options.background) scene.environment->background = *enumNamed<Background>(*options.background);
}

}  // namespace

void lightWithEnvironment(gl::Renderer& renderer, const Scene& scene, const ShowOptions& options) {
  if (!scene.environment) {
    if (options.background == "none") renderer.setEnvironment(nullptr, 1, 0, Background::None);  // transparent
    return;
  }
  renderer.setEnvironment(environmentMaps(*scene.environment, scene.baseDir), scene.environment->intensity,
                          scene.environment->rotation, scene.environment->background);
}

LoadedScene loadToShow(const std::string& path, const ShowOptions& options, PhaseTimes* timings) {
  SceneLoadOptions load;
  load.timings = timings;
  // glTF's materials shade as PBR or as the lecture's Blinn-Phong; unlit is a material's own choice.
  const std::optional<ShadingModel> shading = enumNamed<ShadingModel>(options.shading);
  if (!shading || *shading == ShadingModel::Unlit) {
    throw UsageError(fmt::format("--shading {} must be \"pbr\" or \"blinn-phong\"", options.shading));
  }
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
  applyEnvironmentOptions(scene, options, path);
  if (options.variant) applyVariant(scene, *options.variant);
  return loaded;
}

std::string addDefaultLighting(Scene& scene, const std::string& path, bool environmentNone) {
  if (!isUnlit(scene)) return "";
  if (isGltf(path) && !environmentNone) {  // --environment none: the rig, as before environments
    scene.environment = SceneEnvironment{kNeutralEnvironment};
    return "the neutral studio environment, as glTF viewers light it";
  }
  addDefaultLights(scene);
  return "the default rig, a key and a fill light";
}

bool lightWithDefaultRig(Scene& scene, const ShowOptions& options, const std::string& path, const std::string& who) {
  if (!isUnlit(scene)) return false;
  if (options.noDefaultLights) {
    std::fprintf(stderr, "%s: %s has no lights and no ambient light: the image will be black\n", who.c_str(),
                 path.c_str());
    return false;
  }
  const bool studio = isGltf(path) && options.environment != "none";
  const std::string added = addDefaultLighting(scene, path, options.environment == "none");
  std::fprintf(stderr, "%s: %s has no lights; lit by %s (%s--no-default-lights keeps it dark)\n", who.c_str(), path.c_str(),
               added.c_str(), studio ? "--environment FILE picks another, " : "");
  return true;
}

}  // namespace lightpack::ui
