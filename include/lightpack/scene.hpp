// A scene: camera, ambient light, lights, materials and objects (docs/scene-format.md). Plain values;
// scene_io.hpp reads and writes them as JSON.
#pragma once

#include "lightpack/light.hpp"
#include "lightpack/mesh.hpp"
#include "lightpack/material.hpp"
#include "lightpack/image_io.hpp"
#include "lightpack/tone_mapping.hpp"

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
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
  std::string name;    ///< optional; glTF's camera name both ways (convert keeps it)

  glm::mat4 view() const;
  /// `aspect` = image width / height. Orthographic: width = height * aspect.
  glm::mat4 projection(float aspect) const;
  friend bool operator==(const Camera&, const Camera&) = default;
};

inline constexpr EnumName<Camera::Type> kCameraTypeNames[] = {{Camera::Type::Perspective, "perspective"},
                                                                {Camera::Type::Orthographic, "orthographic"}};
constexpr std::span<const EnumName<Camera::Type>> namesOf(Camera::Type) { return kCameraTypeNames; }
/// "perspective" or "orthographic", as scene files write it.
inline const char* toString(Camera::Type type) { return nameOf(type); }

/// Every rule a camera breaks (docs/scene-format.md): fovY, height, near/far, position == target, up.
std::vector<Problem> validate(const Camera& camera);

enum class TextureWrap { Repeat, ClampToEdge, MirroredRepeat };
enum class TextureFilter { Nearest, Linear, NearestMipmapNearest, LinearMipmapNearest, NearestMipmapLinear, LinearMipmapLinear };

/// How one texture slot is sampled: glTF's sampler and KHR_texture_transform. The defaults are
/// glTF's (repeat, linear, trilinear; identity transform; TEXCOORD_0).
struct TextureMapping {
  glm::vec2 offset{0, 0};
  glm::vec2 scale{1, 1};
  float rotation = 0;  ///< degrees; uv' = T(offset) · R(rotation) · S(scale) · uv, R(r): (u, v) → (cos r u + sin r v, −sin r u + cos r v), glTF's v down
  int texCoord = 0;    ///< 0: TEXCOORD_0, 1: TEXCOORD_1
  TextureWrap wrapS = TextureWrap::Repeat, wrapT = TextureWrap::Repeat;
  TextureFilter magFilter = TextureFilter::Linear;
  TextureFilter minFilter = TextureFilter::LinearMipmapLinear;
  /// The 2 × 3 affine map of uv (columns: x axis, y axis, offset) the shader applies.
  glm::mat3 matrix() const;
  bool isIdentityTransform() const { return offset == glm::vec2(0) && scale == glm::vec2(1) && rotation == 0; }
  friend bool operator==(const TextureMapping&, const TextureMapping&) = default;
};

/// The texture slots of a material, in the order of SceneMaterial::mappings and texturePaths().
enum class TextureSlot {
  BaseColor,
  MetallicRoughness,
  Normal,
  Emissive,
  Occlusion,
  Specular,            ///< KHR_materials_specular's specularTexture
  SpecularColor,       ///< its specularColorTexture
  Clearcoat,           ///< KHR_materials_clearcoat's clearcoatTexture
  ClearcoatRoughness,  ///< its clearcoatRoughnessTexture
  ClearcoatNormal,     ///< its clearcoatNormalTexture
};
inline constexpr int kTextureSlots = 10;
/// The slots whose textures are colour (sRGB, the colour array); the others are linear data.
constexpr bool isColorSlot(TextureSlot slot) {
  return slot == TextureSlot::BaseColor || slot == TextureSlot::Emissive || slot == TextureSlot::SpecularColor;
}

inline constexpr EnumName<TextureWrap> kTextureWrapNames[] = {{TextureWrap::Repeat, "repeat"},
                                                               {TextureWrap::ClampToEdge, "clamp-to-edge"},
                                                               {TextureWrap::MirroredRepeat, "mirrored-repeat"}};
constexpr std::span<const EnumName<TextureWrap>> namesOf(TextureWrap) { return kTextureWrapNames; }
inline constexpr EnumName<TextureFilter> kTextureFilterNames[] = {
    {TextureFilter::Nearest, "nearest"},
    {TextureFilter::Linear, "linear"},
    {TextureFilter::NearestMipmapNearest, "nearest-mipmap-nearest"},
    {TextureFilter::LinearMipmapNearest, "linear-mipmap-nearest"},
    {TextureFilter::NearestMipmapLinear, "nearest-mipmap-linear"},
    {TextureFilter::LinearMipmapLinear, "linear-mipmap-linear"}};
constexpr std::span<const EnumName<TextureFilter>> namesOf(TextureFilter) { return kTextureFilterNames; }
/// "repeat", "clamp-to-edge", "mirrored-repeat"; "nearest", "linear", "nearest-mipmap-nearest", …
inline const char* toString(TextureWrap wrap) { return nameOf(wrap); }
inline const char* toString(TextureFilter filter) { return nameOf(filter); }

/// A named material and its textures (paths relative to the scene; empty: none). The base colour
/// and emissive textures are sRGB colour; the others are linear data.
struct SceneMaterial {
  Material material{};
  std::string texture{};                   ///< base colour (both models); none: a white layer
  std::string metallicRoughnessTexture{};  ///< pbr: G = roughness, B = metallic (glTF's channels)
  std::string normalTexture{};             ///< pbr: tangent-space normals, +Y up (glTF's convention)
  std::string emissiveTexture{};           ///< pbr: multiplies `emissive`
  std::string occlusionTexture{};          ///< pbr: R = ambient occlusion
  std::string specularTexture{};           ///< pbr: A scales specularWeight (KHR_materials_specular)
  std::string specularColorTexture{};      ///< pbr: sRGB RGB tints the dielectric's F0 (KHR_materials_specular)
  std::string clearcoatTexture{};          ///< pbr: R scales clearcoat (KHR_materials_clearcoat)
  std::string clearcoatRoughnessTexture{}; ///< pbr: G scales clearcoatRoughness
  std::string clearcoatNormalTexture{};    ///< pbr: the coat's tangent-space normals (clearcoatNormalScale)
  /// How each slot is sampled, by TextureSlot.
  std::array<TextureMapping, kTextureSlots> mappings{};
  /// glTF files: the material's extensions lightpack does not read (KHR_materials_transmission,
  /// _sheen, …) as JSON text, each texture they use named by its image ("#image3"), so that
  /// convert writes them back unchanged (docs/scene-format.md#kept-extensions). Not drawn, and
  /// not written to scene files. Empty: none.
  std::string keptExtensions{};
  TextureMapping& mapping(TextureSlot slot) { return mappings[static_cast<std::size_t>(slot)]; }
  const TextureMapping& mapping(TextureSlot slot) const { return mappings[static_cast<std::size_t>(slot)]; }
  friend bool operator==(const SceneMaterial&, const SceneMaterial&) = default;
};

/// A material's texture slots with their scene-file keys ("texture", "normalTexture", …), for
/// code that treats every slot alike (path checks, loading, moving a scene).
std::array<std::pair<const char*, const std::string*>, kTextureSlots> texturePaths(const SceneMaterial& material);
std::array<std::pair<const char*, std::string*>, kTextureSlots> texturePaths(SceneMaterial& material);

/// In SceneObject::variantMaterials: the variant gives the object no material of its own (the
/// renderer's default), which glTF cannot map (written back, such a variant keeps the default).
inline constexpr const char* kUnsetMaterial = "(unset)";

struct SceneObject {
  std::string mesh;      ///< "plane", "cube", "sphere" or a path relative to the scene file
  std::string material;  ///< a key of Scene::materials; empty: the default material
  std::string name;      ///< optional; glTF's node name both ways (convert keeps it)
  glm::vec3 position{0, 0, 0};
  glm::vec3 rotation{0, 0, 0};  ///< Euler angles, degrees: R = Rz * Ry * Rx
  glm::vec3 scale{1, 1, 1};
  std::optional<glm::mat4> matrix;  ///< replaces position / rotation / scale (column-major)
  /// KHR_materials_variants (glTF files): the object's material under each of
  /// Scene::materialVariants, "" where it keeps `material` (kUnsetMaterial where that is unset:
  /// selectVariant writes it); empty when the file has no variants.
  std::vector<std::string> variantMaterials;

  /// T * Rz * Ry * Rx * S, or `matrix`.
  glm::mat4 worldMatrix() const;
  friend bool operator==(const SceneObject&, const SceneObject&) = default;
};

/// The largest |exposure| in EV: 2^64 is far past any picture, and 2^128 overflows a float.
inline constexpr float kMaxExposure = 64;
/// Why `exposure` (EV) is not one lightpack takes ("nan is not a number", "1e+09 is outside
/// [-64, 64]"), or "" when it is: one rule for scene files and the --exposure flag.
std::string exposureProblem(float exposure);

/// What is drawn where no object is, while an environment lights the scene (docs/environment.md#background).
enum class Background {
  None,     ///< black, and alpha 0 in PNG output (for compositing)
  Color,    ///< a flat colour: the environment's mean radiance
  Sharp,    ///< the environment itself (its roughness-0 level)
  Blurred,  ///< the environment blurred (its roughness-0.5 level): the default
};
inline constexpr EnumName<Background> kBackgroundNames[] = {
    {Background::None, "none"}, {Background::Color, "color"}, {Background::Sharp, "sharp"}, {Background::Blurred, "blurred"}};
constexpr std::span<const EnumName<Background>> namesOf(Background) { return kBackgroundNames; }

/// The scene's environment light (docs/environment.md): an HDR panorama or the built-in studio.
struct SceneEnvironment {
  std::string file;      ///< a .hdr or .exr relative to the scene's folder, or "neutral"
  float intensity = 1;   ///< its radiance is scaled by this, ≥ 0
  float rotation = 0;    ///< degrees about +Y (counter-clockwise seen from above)
  Background background = Background::Blurred;
  friend bool operator==(const SceneEnvironment&, const SceneEnvironment&) = default;
};

/// The name of the built-in environment in scene files and on the command line.
inline constexpr const char* kNeutralEnvironment = "neutral";

/// The width the neutral studio is made at (1024 × 512).
inline constexpr int kNeutralPanoramaWidth = 1024;

/// The panorama `environment` names: its file read (relative to `baseDir`; throws
/// lightpack::Error naming the file when it cannot be read), or neutralPanorama(kNeutralPanoramaWidth).
Image environmentPanorama(const SceneEnvironment& environment, const std::filesystem::path& baseDir);

struct Scene {
  Camera camera;
  /// glTF files: every camera the file's nodes place, in the order they are visited (`camera` is
  /// the first, or the framing camera when there is none: then this is empty); scene files: empty.
  /// `lightpack render --camera all|N|NAME` picks from them.
  std::vector<Camera> cameras;
  glm::vec3 ambient{0, 0, 0};
  LightFalloff lightFalloff = LightFalloff::ConstantLinearQuadratic;  ///< how every positional light falls off
  float exposure = 0;                                 ///< EV: 8-bit output is scaled by 2^exposure, |EV| ≤ kMaxExposure
  ToneMapper toneMap = ToneMapper::None;              ///< 8-bit output's tone mapper
  std::vector<Light> lights;
  std::map<std::string, SceneMaterial> materials;
  std::vector<SceneObject> objects;
  std::optional<SceneEnvironment> environment;  ///< none: the constant ambient light only
  /// KHR_materials_variants (glTF files): the variants' names, in the file's order; each object
  /// says its material under each (SceneObject::variantMaterials). selectVariant picks one.
  std::vector<std::string> materialVariants;
  /// The folder relative paths resolve against (the scene file's folder).
  std::filesystem::path baseDir;

  friend bool operator==(const Scene& a, const Scene& b) {
    return a.camera == b.camera && a.cameras == b.cameras && a.ambient == b.ambient && a.lightFalloff == b.lightFalloff &&
           a.exposure == b.exposure && a.toneMap == b.toneMap && a.lights == b.lights &&
           a.materials == b.materials && a.objects == b.objects && a.environment == b.environment &&
           a.materialVariants == b.materialVariants;
  }
};

/// Gives every object its material under the variant `name` (KHR_materials_variants; objects the
/// variant does not map keep theirs): the variant's materials become the defaults, and every
/// other variant keeps its materials (a variant that kept the old default now names it), so
/// selecting again, or writing the scene back, means what the file meant. Throws lightpack::Error
/// when the scene has no such variant (naming the closest and its variants) or none at all.
void selectVariant(Scene& scene, const std::string& name);

/// True when the scene gives no light at all (no lights, no ambient, no environment): it would render black.
bool isUnlit(const Scene& scene);

/// The default rig for an unlit scene (docs/scene-format.md#default-lights): a key light from
/// the camera's upper left and a soft fill from its right, both directional, and a little
/// ambient; intensities × π under the glTF falloff, whose lights are physical (irradiance).
void addDefaultLights(Scene& scene);

}  // namespace lightpack
