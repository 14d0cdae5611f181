// Tangents where a normal map needs them (scene_assets.hpp, addNormalMapTangents).
#include "lightpack/scene_assets.hpp"
#include "lightpack/tangents.hpp"

namespace lightpack {
namespace {

// The UV set a material's normal map reads (the coat's where it has none), or -1.
int normalMapUvSet(const SceneMaterial& material) {
  if (!material.normalTexture.empty()) return material.mapping(TextureSlot::Normal).texCoord;
  if (!material.clearcoatNormalTexture.empty()) return material.mapping(TextureSlot::ClearcoatNormal).texCoord;
  return -1;
}

}  // namespace

void addNormalMapTangents(const Scene& scene, SceneAssets& assets) {
  for (const SceneObject& object : scene.objects) {
    const auto mesh = assets.meshes.find(object.mesh);
    if (mesh == assets.meshes.end() || !mesh->second.tangents.empty()) continue;
    std::vector<std::string> drawnWith = object.variantMaterials;
    drawnWith.insert(drawnWith.begin(), object.material);
    for (const std::string& name : drawnWith) {
      const auto material = scene.materials.find(name);
      const int uvSet = material == scene.materials.end() ? -1 : normalMapUvSet(material->second);
      if (uvSet == 0 || uvSet == 1) {
        generateTangents(mesh->second, uvSet);
        break;
      }
    }
  }
}

}  // namespace lightpack
