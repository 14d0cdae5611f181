// A scene: camera, ambient light, lights, materials and objects (docs/scene-format.md). Plain values;
// scene_io.hpp reads and writes them as JSON.
#pragma once

#include "lightpack/light.hpp"
#include "lightpack/mesh.hpp"
#include "lightpack/shading.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace lightpack {

struct Camera {
  enum class Type { Perspective, Orthographic };
  Type type = Type::Perspective;
  glm::vec3 position{0, 4, 8};
  glm::vec3 target{0, 0, 0};
  glm::vec3 up{0, 1, 0};
  float fovY = 45;     ///< perspective: full vertical field of view, degrees, in (0, 180)
  float height = 10;   ///< orthographic: visible height in world units, > 0
  float near = 0.1f;   ///< 0 < near < far
  float far = 100;

  glm::mat4 view() const;
  /// `aspect` = image width / height. Orthographic: width = height * aspect.
  glm::mat4 projection(float aspect) const;
  friend bool operator==(const Camera&, const Camera&) = default;
};

/// Every rule a camera breaks (docs/scene-format.md): fovY, height, near/far, position == target, up.
std::vector<Problem> validate(const Camera& camera);

/// A named material: Blinn-Phong values and an optional texture (a path relative to the scene).
struct SceneMaterial {
  Material material;
  std::string texture;  ///< empty: untextured (a white layer)
  friend bool operator==(const SceneMaterial&, const SceneMaterial&) = default;
};

struct SceneObject {
  std::string mesh;      ///< "plane", "cube", "sphere" or a path relative to the scene file
  std::string material;  ///< a key of Scene::materials; empty: the default material
  glm::vec3 position{0, 0, 0};
  glm::vec3 rotation{0, 0, 0};  ///< Euler angles, degrees: R = Rz * Ry * Rx
  glm::vec3 scale{1, 1, 1};
  std::optional<glm::mat4> matrix;  ///< replaces position / rotation / scale (column-major)

  /// T * Rz * Ry * Rx * S, or `matrix`.
  glm::mat4 worldMatrix() const;
  friend bool operator==(const SceneObject&, const SceneObject&) = default;
};

struct Scene {
  Camera camera;
  glm::vec3 ambient{0, 0, 0};
  std::vector<Light> lights;
  std::map<std::string, SceneMaterial> materials;
  std::vector<SceneObject> objects;
  /// The folder relative paths resolve against (the scene file's folder).
  std::filesystem::path baseDir;

  friend bool operator==(const Scene& a, const Scene& b) {
    return a.camera == b.camera && a.ambient == b.ambient && a.lights == b.lights &&
           a.materials == b.materials && a.objects == b.objects;
  }
};

}  // namespace lightpack
