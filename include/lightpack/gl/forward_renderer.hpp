// The forward renderer: the lecture's classic layout and shader over a whole scene.
#pragma once

#include "lightpack/gl/objects.hpp"
#include "lightpack/gl/program.hpp"
#include "lightpack/image_io.hpp"
#include "lightpack/light_manager.hpp"
#include "lightpack/scene.hpp"
#include "lightpack/scene_assets.hpp"

#include <map>
#include <span>
#include <string>

namespace lightpack {

/// Flips a framebuffer's rows (GL: bottom first) into an Image (top first).
Image readImage(const gl::Framebuffer& framebuffer);

/// Draws a scene with one forward pass: every object, every light in the classic uniform
/// arrays (at most MAX_LIGHTS), depth test, back faces culled on closed meshes.
/// Needs a current OpenGL 3.3 core context for its whole life.
class ForwardRenderer {
 public:
  ForwardRenderer(const Scene& scene, const SceneAssets& assets, int maxLights = kDefaultMaxLights);

  /// Replaces the lights (validated; more than maxLights is an error naming the limit).
  void setLights(std::span<const Light> lights);
  void setAmbient(glm::vec3 ambient) { scene_.ambient = ambient; }

  /// Draws into the bound framebuffer's `viewport` (clears colour and depth first).
  void draw(const Camera& camera, glm::ivec2 viewport);

  /// Renders offscreen into an RGBA32F target: the linear values the shader computed.
  Image render(const Camera& camera, glm::ivec2 size);

  const LightManager& lights() const { return lights_; }

 private:
  struct GpuMesh {
    gl::VertexArray vao;
    gl::Buffer vertices;
    gl::Buffer indices;
    GLsizei indexCount = 0;
    bool closed = false;
  };

  Scene scene_;
  std::map<std::string, int> materialLayers_;
  std::map<std::string, GpuMesh> meshes_;
  gl::Texture2DArray textures_;
  LightManager lights_;
  gl::Program program_;
};

}  // namespace lightpack
