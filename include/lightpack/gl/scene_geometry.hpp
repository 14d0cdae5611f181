// A scene's meshes and textures on the GPU, and the per-object draw loop every renderer shares.
#pragma once

#include "lightpack/gl/objects.hpp"
#include "lightpack/gl/program.hpp"
#include "lightpack/scene.hpp"
#include "lightpack/scene_assets.hpp"

#include <map>
#include <string>

namespace lightpack::gl {

class SceneGeometry {
 public:
  SceneGeometry(const Scene& scene, const SceneAssets& assets);

  /// Binds the texture array to `textureUnit` and draws every object with `program`, setting
  /// worldMatrix, normalMatrix, baseColor, specularColor, shininess and texLayer per object.
  /// Depth test on; back faces culled on closed meshes. Restores cull and depth state.
  void draw(Program& program, int textureUnit = 0) const;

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
  std::map<std::string, int> materialLayers_;
  std::map<std::string, GpuMesh> meshes_;
  Texture2DArray textures_;
};

}  // namespace lightpack::gl
