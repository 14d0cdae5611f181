// What a scene needs beyond its file: meshes and textures, loaded and checked on the CPU.
// `lightpack validate` and the renderers both go through here, so they find the same problems.
#pragma once

#include "lightpack/mesh.hpp"
#include "lightpack/scene.hpp"
#include "lightpack/texture.hpp"

#include <filesystem>
#include <map>
#include <vector>
#include <string>

namespace lightpack {

struct SceneAssets {
  std::map<std::string, MeshData> meshes;     ///< by SceneObject::mesh
  TextureArrayData textures;                  ///< layer 0 white, then one per texture file
  std::map<std::string, int> materialLayers;  ///< material name -> layer
};

/// Loads every mesh and texture the scene names. Throws SceneError listing every problem,
/// each naming the JSON path that referenced the file ("objects[3].mesh: teapot.obj: ...").
SceneAssets loadAssets(const Scene& scene, const std::string& sceneName);

/// A scene file of any kind lightpack reads, with its assets: scene JSON, or glTF (.gltf, .glb).
struct LoadedScene {
  Scene scene;
  SceneAssets assets;
  std::vector<std::string> warnings;
};
LoadedScene loadSceneFile(const std::filesystem::path& path);

}  // namespace lightpack
