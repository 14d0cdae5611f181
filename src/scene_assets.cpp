#include "lightpack/scene_assets.hpp"

#include "lightpack/gltf.hpp"
#include "lightpack/scene_io.hpp"

#include <fmt/format.h>

namespace lightpack {

namespace {

// The textures of one array (colour or data) in the order their layers get, each file once.
struct LayerList {
  std::vector<TextureData> textures;
  std::map<std::string, int> layerOfFile;
};

// Loads the texture of one slot into `list` (once per file) and returns its layer.
int layerFor(const Scene& scene, const std::string& file, const std::string& where, LayerList& list,
             std::vector<std::string>& problems, const std::string& sceneName) {
  if (const auto it = list.layerOfFile.find(file); it != list.layerOfFile.end()) return it->second;
  try {
    list.textures.push_back(loadTexture(resolveInside(scene.baseDir, file, where)));
    return list.layerOfFile[file] = static_cast<int>(list.textures.size());
  } catch (const Error& e) {
    problems.push_back(fmt::format("{}: {}: {}", sceneName, where, e.what()));
    return 0;
  }
}

MeshData loadMesh(const Scene& scene, const std::string& mesh, std::size_t objectIndex) {
  if (isBuiltinMesh(mesh)) return makeBuiltinMesh(mesh);
  const auto file = resolveInside(scene.baseDir, mesh, fmt::format("objects[{}].mesh", objectIndex));
  return isGltfPath(file) ? loadGltfMesh(file) : loadObj(file);
}

}  // namespace

SceneAssets builtinAssets(const Scene& scene) {
  SceneAssets assets;
  for (const SceneObject& object : scene.objects) {
    if (isBuiltinMesh(object.mesh) && !assets.meshes.contains(object.mesh)) {
      assets.meshes[object.mesh] = makeBuiltinMesh(object.mesh);
    }
  }
  assets.colorTextures = buildTextureArray({});
  assets.dataTextures = buildTextureArray({}, /*srgb=*/false);
  return assets;
}

SceneAssets loadAssets(const Scene& scene, const std::string& sceneName) {
  SceneAssets assets;
  std::vector<std::string> problems;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const std::string& mesh = scene.objects[i].mesh;
    if (assets.meshes.contains(mesh)) continue;
    try {
      assets.meshes[mesh] = loadMesh(scene, mesh, i);
    } catch (const Error& e) {
      problems.push_back(fmt::format("{}: objects[{}].mesh: {}", sceneName, i, e.what()));
    }
  }
  LayerList color, data;
  for (const auto& [name, m] : scene.materials) {
    const std::string where = "materials." + name + ".";
    MaterialLayers& layers = assets.materialLayers[name];
    auto slot = [&](const std::string& file, const char* key, LayerList& list, int& layer) {
      if (!file.empty()) layer = layerFor(scene, file, where + key, list, problems, sceneName);
    };
    slot(m.texture, "texture", color, layers.baseColor);
    slot(m.emissiveTexture, "emissiveTexture", color, layers.emissive);
    slot(m.metallicRoughnessTexture, "metallicRoughnessTexture", data, layers.metallicRoughness);
    slot(m.occlusionTexture, "occlusionTexture", data, layers.occlusion);
    slot(m.normalTexture, "normalTexture", data, layers.normal);
  }
  if (!problems.empty()) throw SceneError(problems);
  assets.colorTextures = buildTextureArray(color.textures);
  assets.dataTextures = buildTextureArray(data.textures, /*srgb=*/false);
  return assets;
}

LoadedScene loadSceneFile(const std::filesystem::path& path, const SceneLoadOptions& options) {
  if (isGltfPath(path)) {
    GltfScene gltf = loadGltf(path, options.gltfShading);
    return {std::move(gltf.scene), std::move(gltf.assets), std::move(gltf.warnings)};
  }
  LoadedScene loaded;
  loaded.scene = loadScene(path, &loaded.warnings);
  loaded.assets = loadAssets(loaded.scene, path.string());
  return loaded;
}

}  // namespace lightpack
