// What the built-in renderers share, private to lightpack::gl: the scene's geometry, the
// ambient light, frame statistics, the program of each pass, and the two
// factories makeRenderer() chooses between.
#pragma once

#include "lightpack/gl/environment_maps.hpp"
#include "lightpack/gl/renderer.hpp"
#include "lightpack/light_table.hpp"
#include "scene_geometry.hpp"
#include "shadow_maps.hpp"
#include "texture_units.hpp"

#include <array>
#include <memory>
#include <optional>

namespace lightpack::gl {

/// Which program draws: the colour pass of each shading model, or the light-count view (one
/// variant for every model). Each is compiled separately (LP_SHADING_PBR, LP_COUNT_LIGHTS), so
/// that the lecture's path carries no instruction of the PBR one: on llvmpipe a uniform branch
/// around the PBR code cost 40 % of a frame of the grid scene.
enum class Pass { BlinnPhong, Pbr, Unlit, Counts };
inline constexpr int kPassCount = 4;
/// Whether `pass` shades with the lights (and shadows and the environment): not the unlit
/// materials' pass, not the light-count view.
constexpr bool isLit(Pass pass) { return pass == Pass::BlinnPhong || pass == Pass::Pbr; }

class RendererBase : public Renderer {
 public:
  /// Checks the lights against the layout's limits (checkLights), then stores them in the one
  /// table every pass reads (validated: lightpack::Error names the light).
  void setLights(std::span<const Light> lights) final;
  void setAmbient(glm::vec3 ambient) override { ambient_ = ambient; }
  void setEnvironment(std::shared_ptr<const EnvironmentMaps> maps, float intensity, float rotationDegrees,
                      Background background) override;
  void setMaterials(const std::map<std::string, SceneMaterial>& materials) override;
  void draw(const FrameView& view, glm::ivec2 viewport) override { drawFrame(view, viewport, false); }
  void drawLightCounts(const FrameView& view, glm::ivec2 viewport) override;
  const FrameStats& stats() const override { return stats_; }
  const ShadowPlan* shadowPlan() const override { return shadows_ ? &shadows_->plan() : nullptr; }
  std::vector<Image> shadowMapLayers() const override;

 protected:
  RendererBase(const Scene& scene, const SceneAssets& assets, const RendererOptions& options)
      : geometry_(scene, assets), ambient_(scene.ambient), falloff_(scene.lightFalloff), loop_(options.loop),
        finishShadowPasses_(options.finishShadowPasses), pbrFeatures_(geometry_.pbrFeatures()), programCache_(options.programs),
        lights_(scene.lightFalloff) {}
  virtual void drawFrame(const FrameView& view, glm::ivec2 viewport, bool counts) = 0;
  /// Throws lightpack::Error when `lights` do not fit the renderer's layout (naming the limit).
  virtual void checkLights(std::span<const Light> lights) const = 0;
  /// The sources of `pass`'s program: the renderer's fragment stage and defines.
  virtual ProgramSources sources(Pass pass) const = 0;
  /// Sets the renderer's own uniforms (lights, cluster tables) on `program` for this frame.
  virtual void prepare(GeometryProgram& program, Pass pass) = 0;

  /// Viewport, a black clear, then every object with the program of its material's model (or
  /// the counts program), each program prepared once, before its first object.
  void drawScene(const FrameView& view, glm::ivec2 viewport, bool counts);
  /// The program of `pass`, compiled the first time a frame needs it.
  GeometryProgram& program(Pass pass);
  /// The defines every variant of `pass` gets: the model's, the scene's falloff, the loop's, and
  /// the shadows' while a light casts one (never the counts view's).
  std::vector<std::pair<std::string, std::string>> passDefines(Pass pass) const;
  /// Draws this frame's shadow maps (when a light casts a shadow), before anything else; the
  /// lights that got one are excluded from the table (the layouts read them as dark) while they
  /// have one: the shadowed lights have a loop of their own (shaders/lightpack/shadowed_lights.glsl).
  void drawShadows(const FrameView& view);
  /// The lights, in the order setLights() gave them; each slot is that light's index.
  const LightTable& lights() const { return lights_; }
  std::span<const Light> lightList() const { return lights_.lights().first(static_cast<std::size_t>(lights_.slotCount())); }
  /// The shadow maps while a light casts a shadow, else nullptr.
  const ShadowMaps* shadows() const { return shadows_ ? &*shadows_ : nullptr; }

  SceneGeometry geometry_;
  glm::vec3 ambient_;
  LightFalloff falloff_;
  LightLoop loop_;
  bool finishShadowPasses_;
  FrameStats stats_;

 private:
  // When whether any light casts a shadow changes, the programs are compiled anew (without
  // LP_SHADOWS a program is the lecture's exactly).
  void updateShadowState();

  // What the PBR program compiles in (LP_CLEARCOAT, LP_SPECULAR_TEXTURES): only what a material
  // uses, so that a scene without them draws with the program of before (a coat computed for
  // every fragment took a PBR frame 1.3× as long on llvmpipe).
  SceneGeometry::PbrFeatures pbrFeatures_;
  std::array<std::shared_ptr<GeometryProgram>, kPassCount> programs_;  // shared with programCache_'s other renderers
  std::shared_ptr<ProgramCache> programCache_;  // RendererOptions::programs
  std::shared_ptr<const EnvironmentMaps> environment_;  // with LP_ENVIRONMENT in the colour passes
  float environmentIntensity_ = 1, environmentRotation_ = 0;
  Background background_ = Background::Blurred;
  std::optional<Program> backgroundProgram_;  // shaders/environment_background.frag, made when first drawn
  VertexArray backgroundTriangle_{NoCreate};
  // The clear (and, for sharp and blurred, the environment drawn) behind the objects.
  void drawBackground(const FrameView& view);
  LightTable lights_;  // excluded: the lights with a shadow map last frame
  std::optional<ShadowMaps> shadows_;
};

/// The lecture's forward path; `maxLights` 0: max(kDefaultMaxLights, the scene's lights).
std::unique_ptr<Renderer> makeForwardRenderer(const Scene& scene, const SceneAssets& assets, const RendererOptions& options);
/// The texel-table layout: clustered, or every light for every fragment (`bruteForce`).
std::unique_ptr<Renderer> makeClusteredRenderer(const Scene& scene, const SceneAssets& assets, bool bruteForce,
                                                const RendererOptions& options);

}  // namespace lightpack::gl
