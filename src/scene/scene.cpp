#include "lightpack/scene.hpp"

#include "lightpack/error.hpp"
#include "lightpack/panorama.hpp"
#include "lightpack/spelling.hpp"

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace lightpack {

namespace {
bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
}  // namespace

glm::mat4 Camera::view() const { return glm::lookAt(position, target, up); }

glm::mat4 Camera::projection(float aspect) const {
  if (type == Type::Orthographic) {
    const float halfHeight = height / 2, halfWidth = halfHeight * aspect;
    return glm::ortho(-halfWidth, halfWidth, -halfHeight, halfHeight, near, far);
  }
  return glm::perspective(glm::radians(fovY), aspect, near, far);
}

std::vector<Problem> validate(const Camera& c) {
  std::vector<Problem> problems;
  auto fail = [&](const char* field, std::string detail) { problems.push_back({field, std::move(detail)}); };
  if (!finite(c.position)) fail("position", "is not finite");
  if (!finite(c.target)) fail("target", "is not finite");
  if (!finite(c.up)) fail("up", "is not finite");
  if (c.type == Camera::Type::Perspective && !(c.fovY > 0 && c.fovY < 180)) {
    fail("fovY", fmt::format("{:g}° is outside (0°, 180°)", c.fovY));
  }
  if (c.type == Camera::Type::Orthographic && !(c.height > 0 && std::isfinite(c.height))) {
    fail("height", fmt::format("{:g} must be greater than 0", c.height));
  }
  if (!(c.near > 0 && std::isfinite(c.near))) fail("near", fmt::format("{:g} must be greater than 0", c.near));
  else if (!(c.far > c.near && std::isfinite(c.far))) {
    fail("far", fmt::format("{:g} must be greater than near ({:g})", c.far, c.near));
  }
  if (finite(c.position) && finite(c.target) && finite(c.up)) {
    const glm::vec3 forward = c.target - c.position;
    if (glm::length(forward) == 0.0f) {
      fail("target", "equals position: the camera looks nowhere");
    } else if (glm::length(c.up) == 0.0f ||
               glm::length(glm::cross(glm::normalize(forward), glm::normalize(c.up))) < 1e-6f) {
      fail("up", "is zero or parallel to the view direction");
    }
  }
  return problems;
}

// KHR_texture_transform: matrix = translation · rotation · scale, with (GLSL, column-major)
// rotation = mat3(cos r, sin r, 0, −sin r, cos r, 0, 0, 0, 1).
glm::mat3 TextureMapping::matrix() const {
  const float r = glm::radians(rotation), c = std::cos(r), s = std::sin(r);
  const glm::mat3 translation(1, 0, 0, 0, 1, 0, offset.x, offset.y, 1);
  // u' = cos r u + sin r v, v' = −sin r u + cos r v (v down), as the Khronos sample renderer and
  // the TextureTransformTest asset's markers have it. The extension's sample GLSL, read as GLSL
  // reads a mat3 (column by column), gives the opposite turn; lightpack followed it until the
  // asset showed its arrow on the "wrong" marker (docs/scene-format.md#materials).
  const glm::mat3 rotate(c, -s, 0, s, c, 0, 0, 0, 1);
  const glm::mat3 scaling(scale.x, 0, 0, 0, scale.y, 0, 0, 0, 1);
  return translation * rotate * scaling;
}

std::array<std::pair<const char*, std::string*>, kTextureSlots> texturePaths(SceneMaterial& m) {
  return {{{"texture", &m.texture},
           {"metallicRoughnessTexture", &m.metallicRoughnessTexture},
           {"normalTexture", &m.normalTexture},
           {"emissiveTexture", &m.emissiveTexture},
           {"occlusionTexture", &m.occlusionTexture},
           {"specularTexture", &m.specularTexture},
           {"specularColorTexture", &m.specularColorTexture},
           {"clearcoatTexture", &m.clearcoatTexture},
           {"clearcoatRoughnessTexture", &m.clearcoatRoughnessTexture},
           {"clearcoatNormalTexture", &m.clearcoatNormalTexture}}};
}

std::array<std::pair<const char*, const std::string*>, kTextureSlots> texturePaths(const SceneMaterial& m) {
  const auto paths = texturePaths(const_cast<SceneMaterial&>(m));
  std::array<std::pair<const char*, const std::string*>, kTextureSlots> out;
  for (std::size_t i = 0; i < paths.size(); ++i) out[i] = {paths[i].first, paths[i].second};
  return out;
}

bool isUnlit(const Scene& scene) { return scene.lights.empty() && scene.ambient == glm::vec3(0) && !scene.environment; }

void addDefaultLights(Scene& scene) {
  const Camera& c = scene.camera;
  const glm::vec3 forward = glm::normalize(c.target - c.position);
  const glm::vec3 right = glm::normalize(glm::cross(forward, c.up));
  const glm::vec3 up = glm::cross(right, forward);
  const float unit = scene.lightFalloff == LightFalloff::Gltf ? 3.14159265f : 1.0f;
  // Directions the light travels: the key from above-left of the camera, the fill from the right.
  const glm::vec3 key = glm::normalize(forward + 0.6f * right - 0.8f * up);
  const glm::vec3 fill = glm::normalize(forward - 0.9f * right - 0.2f * up);
  scene.lights.push_back(Light::directional(key).withColor({1, 0.97f, 0.92f}).withIntensity(0.9f * unit));
  scene.lights.push_back(Light::directional(fill).withColor({0.85f, 0.9f, 1}).withIntensity(0.3f * unit));
  scene.ambient = glm::vec3(0.04f);
}

glm::mat4 SceneObject::worldMatrix() const {
  if (matrix) return *matrix;
  glm::mat4 m = glm::translate(glm::mat4(1), position);
  m = glm::rotate(m, glm::radians(rotation.z), {0, 0, 1});  // R = Rz * Ry * Rx: X applies first
  m = glm::rotate(m, glm::radians(rotation.y), {0, 1, 0});
  m = glm::rotate(m, glm::radians(rotation.x), {1, 0, 0});
  return glm::scale(m, scale);
}

void selectVariant(Scene& scene, const std::string& name) {
  const auto& variants = scene.materialVariants;
  const auto found = std::find(variants.begin(), variants.end(), name);
  if (found == variants.end()) {
    if (variants.empty()) throw Error(fmt::format("variant {}: the scene has no material variants (KHR_materials_variants)", name));
    std::string list;
    for (const std::string& v : variants) list += (list.empty() ? "" : ", ") + v;
    const std::string closest = closestName(name, variants);
    throw Error(fmt::format("variant {}: no such variant{} (the scene's: {})", name,
                            closest.empty() ? "" : "; did you mean " + closest + "?", list));
  }
  const auto index = static_cast<std::size_t>(found - variants.begin());
  for (SceneObject& object : scene.objects) {
    if (object.variantMaterials.empty()) continue;  // no variant maps it
    object.variantMaterials.resize(variants.size());
    // The variants that kept the default keep it by name, so that the default can change and
    // every other variant still means what the file said (and says so when written back).
    for (std::string& material : object.variantMaterials) {
      if (material.empty()) material = object.material.empty() ? kUnsetMaterial : object.material;
    }
    object.material = object.variantMaterials[index] == kUnsetMaterial ? "" : object.variantMaterials[index];
  }
}

std::string exposureProblem(float exposure) {
  if (!std::isfinite(exposure)) return fmt::format("{} is not a finite number", exposure);
  if (std::abs(exposure) > kMaxExposure) {
    return fmt::format("{:g} is outside [{:g}, {:g}] (EV: the image is scaled by 2^EV)", exposure, -kMaxExposure, kMaxExposure);
  }
  return "";
}

Image environmentPanorama(const SceneEnvironment& environment, const std::filesystem::path& baseDir) {
  if (environment.file == kNeutralEnvironment) return neutralPanorama(kNeutralPanoramaWidth);
  return loadPanorama(baseDir / environment.file);
}

}  // namespace lightpack
