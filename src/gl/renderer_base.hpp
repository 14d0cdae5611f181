// What the built-in renderers share, private to lightpack::gl: the scene's geometry, the
// ambient light, frame statistics, and the two factories makeRenderer() chooses between.
#pragma once

#include "lightpack/gl/renderer.hpp"
#include "scene_geometry.hpp"

#include <memory>

namespace lightpack::gl {

class RendererBase : public Renderer {
 public:
  void setAmbient(glm::vec3 ambient) override { ambient_ = ambient; }
  void setMaterials(const std::map<std::string, SceneMaterial>& materials) override { geometry_.setMaterials(materials); }
  void draw(const Camera& camera, glm::ivec2 viewport) override { drawFrame(camera, viewport, false); }
  void drawLightCounts(const Camera& camera, glm::ivec2 viewport) override { drawFrame(camera, viewport, true); }
  const FrameStats& stats() const override { return stats_; }

 protected:
  RendererBase(const Scene& scene, const SceneAssets& assets) : geometry_(scene, assets), ambient_(scene.ambient) {}
  virtual void drawFrame(const Camera& camera, glm::ivec2 viewport, bool counts) = 0;
  /// Viewport, a black clear, and `program`'s per-frame uniforms.
  void beginFrame(GeometryProgram& program, const Camera& camera, glm::ivec2 viewport) const;

  SceneGeometry geometry_;
  glm::vec3 ambient_;
  FrameStats stats_;
};

/// The lecture's forward path; `maxLights` 0: max(kDefaultMaxLights, the scene's lights).
std::unique_ptr<Renderer> makeForwardRenderer(const Scene& scene, const SceneAssets& assets, int maxLights);
/// The buffer-texture layout: clustered, or every light for every fragment (`bruteForce`).
std::unique_ptr<Renderer> makeClusteredRenderer(const Scene& scene, const SceneAssets& assets, bool bruteForce,
                                                const ClusterConfig& config);

}  // namespace lightpack::gl
