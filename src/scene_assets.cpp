#include "lightpack/scene_assets.hpp"

#include "lightpack/gltf.hpp"
#include "lightpack/scene_io.hpp"

#include <fmt/format.h>

namespace lightpack {

SceneAssets loadAssets(const Scene& scene, const std::string& sceneName) {
  SceneAssets assets;
  std::vector<std::string> problems;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const std::string& mesh = scene.objects[i].mesh;
    if (assets.meshes.contains(mesh)) continue;
    try {
      if (isBuiltinMesh(mesh)) {
        assets.meshes[mesh] = makeBuiltinMesh(mesh);
      } else {
        const auto file = resolveInside(scene.baseDir, mesh, fmt::format("objects[{}].mesh", i));
        assets.meshes[mesh] = isGltfPath(file) ? loadGltfMesh(file) : loadObj(file);
      }
    } catch (const Error& e) {
      problems.push_back(fmt::format("{}: objects[{}].mesh: {}", sceneName, i, e.what()));
    }
  }
  std::vector<TextureData> textures;
  std::map<std::string, int> layerOfFile;
  for (const auto& [name, material] : scene.materials) {
    if (material.texture.empty()) {
      assets.materialLayers[name] = 0;
      continue;
    }
    if (const auto it = layerOfFile.find(material.texture); it != layerOfFile.end()) {
      assets.materialLayers[name] = it->second;
      continue;
    }
    try {
      textures.push_back(loadTexture(resolveInside(scene.baseDir, material.texture, "materials." + name + ".texture")));
      const int layer = static_cast<int>(textures.size());
      layerOfFile[material.texture] = layer;
      assets.materialLayers[name] = layer;
    } catch (const Error& e) {
      problems.push_back(fmt::format("{}: materials.{}.texture: {}", sceneName, name, e.what()));
    }
  }
  if (!problems.empty()) throw SceneError(problems);
  assets.textures = buildTextureArray(textures);
  return assets;
}

LoadedScene loadSceneFile(const std::filesystem::path& path) {
  if (isGltfPath(path)) {
    GltfScene gltf = loadGltf(path);
    return {std::move(gltf.scene), std::move(gltf.assets), std::move(gltf.warnings)};
  }
  Scene scene = loadScene(path);
  SceneAssets assets = loadAssets(scene, path.string());
  return {std::move(scene), std::move(assets), {}};
}

}  // namespace lightpack
