// A scene's meshes and textures on the GPU, and the per-object draw loop every renderer shares.
// Private to lightpack::gl: users draw through gl::Renderer.
#pragma once

#include "lightpack/gl/objects.hpp"
#include "lightpack/gl/program.hpp"
#include "lightpack/scene.hpp"
#include "lightpack/scene_assets.hpp"

#include <map>
#include <string>

namespace lightpack::gl {

/// A program that draws scene geometry (forward.vert with a lighting fragment stage), with the
/// uniforms set per frame and per object resolved once.
struct GeometryProgram {
  explicit GeometryProgram(const ProgramSources& sources);

  /// viewProjMatrix, eyePos and ambient for one frame.
  void setFrame(const Camera& camera, glm::ivec2 viewport, glm::vec3 ambient);

  Program program;
  UniformSlot viewProj, eye, ambient;  // per frame
  UniformSlot world, normal;           // per object
  UniformSlot model, baseColor, specularColor, shininess, metallic, roughness, emissive, normalScale,
      occlusionStrength;               // per material
  UniformSlot baseLayer, emissiveLayer, metallicRoughnessLayer, occlusionLayer, normalLayer;
  UniformSlot colorTextures, dataTextures;
};

class SceneGeometry {
 public:
  SceneGeometry(const Scene& scene, const SceneAssets& assets);

  /// Binds the two texture arrays to `textureUnit` and the next unit and draws every object with
  /// `target`, setting its per-object uniforms. Depth test on; back faces culled on closed
  /// meshes. Restores cull and depth state.
  void draw(GeometryProgram& target, int textureUnit = 0) const;
  /// Replaces the materials' factors (textures are kept: they are uploaded once).
  void setMaterials(const std::map<std::string, SceneMaterial>& materials) { materials_ = materials; }

 private:
  struct GpuMesh {
    VertexArray vao;
    Buffer vertices;
    Buffer indices;
    GLsizei indexCount = 0;
    bool closed = false;
  };
  std::vector<SceneObject> objects_;
  std::map<std::string, SceneMaterial> materials_;
  std::map<std::string, MaterialLayers> materialLayers_;
  std::map<std::string, GpuMesh> meshes_;
  Texture2DArray colorTextures_, dataTextures_;
};

}  // namespace lightpack::gl
