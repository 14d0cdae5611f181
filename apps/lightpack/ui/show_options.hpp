// How `render` and `view` show a scene beyond what its file says: the glTF materials' model,
// exposure and tone mapping for 8-bit output, the default rig for a scene with no light, and
// the anti-aliasing samples.
#pragma once

#include "lightpack/gl/renderer.hpp"
#include "lightpack/scene_assets.hpp"
#include "lightpack/timings.hpp"

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace lightpack::ui {

struct ShowOptions {
  std::optional<float> exposure;        ///< --exposure EV; unset: the scene's
  std::optional<std::string> toneMap;   ///< --tone-map NAME; unset: the scene's
  std::string shading = "pbr";          ///< --shading: how glTF materials import
  bool noDefaultLights = false;         ///< --no-default-lights
  int samples = 4;                      ///< --samples: MSAA samples per pixel
  std::optional<std::string> environment;          ///< --environment FILE|neutral|none; unset: the scene's
  std::optional<float> environmentIntensity;       ///< --environment-intensity
  std::optional<float> environmentRotation;        ///< --environment-rotation DEG
  std::optional<std::string> background;           ///< --background none|color|sharp|blurred
  std::optional<std::string> variant;              ///< --variant NAME: a glTF file's material variant
};

/// Selects `name` (KHR_materials_variants) in `scene`; an unknown name is a usage error.
void applyVariant(Scene& scene, const std::string& name);

/// --exposure, --tone-map, --shading, --no-default-lights, --samples, --environment and its
/// intensity and rotation, --variant.
void addShowOptions(CLI::App& command, ShowOptions& options);

/// Loads `path` (a scene or glTF file) as `options` say (glTF shading, exposure, tone mapper),
/// printing its warnings; the load's phases go to `timings` when set.
LoadedScene loadToShow(const std::string& path, const ShowOptions& options, PhaseTimes* timings = nullptr);

/// Sets `renderer`'s environment light from `scene` (ui::environmentMaps; none: nothing, but a
/// transparent background with --background none).
void lightWithEnvironment(gl::Renderer& renderer, const Scene& scene, const ShowOptions& options = {});

/// Throws UsageError when `samples` (--samples) is not a count this GL offers (a context must be current).
void checkSamples(int samples);

/// For a scene with no lights and no ambient light (isUnlit): a glTF file (`path`) gets the
/// neutral studio environment (unless `environmentNone`: then the rig), a scene file the default
/// rig (docs/scene-format.md#default-lights). Returns what it added ("the default rig, ..."),
/// "" when the scene has light of its own.
std::string addDefaultLighting(Scene& scene, const std::string& path, bool environmentNone = false);

/// For an unlit scene, unless --no-default-lights: a glTF file gets the neutral studio
/// environment (as glTF viewers light one; with --environment none the rig), a scene file the default rig
/// (docs/scene-format.md#default-lights); says so in one line on standard error ("<who>: <file>
/// has no lights; ..."). True when it added either.
bool lightWithDefaultRig(Scene& scene, const ShowOptions& options, const std::string& path, const std::string& who);

}  // namespace lightpack::ui
