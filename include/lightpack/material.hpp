// Materials: the lecture's Blinn-Phong, or glTF 2.0's metallic-roughness ("pbr"), chosen per
// material. Colours are linear RGB. docs/lighting-model.md gives both models' formulas;
// docs/scene-format.md the scene-file keys.
#pragma once

#include "lightpack/light.hpp"

#include <glm/vec3.hpp>

#include <optional>
#include <vector>

namespace lightpack {

enum class ShadingModel {
  BlinnPhong,  ///< the lecture's: ambient·base + diffuse·base + specular·specularColor
  Pbr,         ///< glTF 2.0 metallic-roughness (Appendix B's BRDF)
  Unlit,       ///< KHR_materials_unlit: the base colour (× texture × vertex colour) as it is, no light
};

inline constexpr EnumName<ShadingModel> kShadingModelNames[] = {{ShadingModel::BlinnPhong, "blinn-phong"},
                                                                 {ShadingModel::Pbr, "pbr"},
                                                                 {ShadingModel::Unlit, "unlit"}};
constexpr std::span<const EnumName<ShadingModel>> namesOf(ShadingModel) { return kShadingModelNames; }
/// "blinn-phong", "pbr" or "unlit", as scene files write it.
inline const char* toString(ShadingModel model) { return nameOf(model); }

/// How the base colour's alpha (factor × texture × vertex colour) is used: glTF's alphaMode.
enum class AlphaMode {
  Opaque,  ///< ignored: the surface is opaque
  Mask,    ///< drawn where alpha ≥ alphaCutoff, not drawn elsewhere
  Blend,   ///< blended over what is behind ("over"), after the opaque objects, back to front
};

inline constexpr EnumName<AlphaMode> kAlphaModeNames[] = {
    {AlphaMode::Opaque, "opaque"}, {AlphaMode::Mask, "mask"}, {AlphaMode::Blend, "blend"}};
constexpr std::span<const EnumName<AlphaMode>> namesOf(AlphaMode) { return kAlphaModeNames; }
/// "opaque", "mask" or "blend", as scene files write it.
inline const char* toString(AlphaMode mode) { return nameOf(mode); }

struct Material {
  ShadingModel model = ShadingModel::BlinnPhong;
  glm::vec3 baseColor{1, 1, 1};     ///< multiplies the base colour texture; ≥ 0
  // Blinn-Phong
  glm::vec3 specularColor{0, 0, 0}; ///< colour of highlights; ≥ 0
  float shininess = 32;             ///< the exponent; > 0 (pow(0, 0) is undefined in GLSL)
  // PBR: glTF's factors (each multiplies its texture, where one is given)
  float metallic = 0;               ///< in [0, 1]; blue channel of the metallic-roughness texture
  float roughness = 0.5f;           ///< perceptual, in [0, 1] (α = roughness²); green channel
  glm::vec3 emissive{0, 0, 0};      ///< linear, added as it is; ≥ 0
  float normalScale = 1;            ///< scales the normal texture's X and Y
  float occlusionStrength = 1;      ///< in [0, 1]: 1 + strength × (occlusion − 1), ambient only
  float ior = 1.5f;                 ///< KHR_materials_ior: ≥ 1, or 0; the dielectric F0 = ((ior − 1) / (ior + 1))²
  float specularWeight = 1;         ///< KHR_materials_specular's specularFactor, in [0, 1]: scales the dielectric's Fresnel
  glm::vec3 specularTint{1, 1, 1};  ///< KHR_materials_specular's specularColorFactor, ≥ 0: tints the dielectric's F0
  float clearcoat = 0;              ///< KHR_materials_clearcoat's clearcoatFactor, in [0, 1]: a clear layer over the base
  float clearcoatRoughness = 0;     ///< KHR_materials_clearcoat's clearcoatRoughnessFactor, in [0, 1]: the layer's perceptual roughness
  float clearcoatNormalScale = 1;   ///< scales the clearcoat normal texture's X and Y (its normalTextureInfo's scale)
  // Both models: coverage and sides
  float alpha = 1;                  ///< base colour alpha factor, in [0, 1]
  AlphaMode alphaMode = AlphaMode::Opaque;
  float alphaCutoff = 0.5f;         ///< Mask: drawn where alpha ≥ this; ≥ 0
  /// true: back faces drawn, lit with the normal flipped; false: back faces culled (glTF's
  /// default); unset (scene files' default): culled on closed meshes only, drawn as they are
  /// on open ones.
  std::optional<bool> doubleSided;
  friend bool operator==(const Material&, const Material&) = default;
};

/// A Blinn-Phong material (the lecture's).
inline Material blinnPhong(glm::vec3 baseColor, glm::vec3 specularColor, float shininess) {
  Material m;
  m.baseColor = baseColor;
  m.specularColor = specularColor;
  m.shininess = shininess;
  return m;
}

/// A PBR (glTF metallic-roughness) material with no emission.
inline Material pbr(glm::vec3 baseColor, float metallic, float roughness) {
  Material m;
  m.model = ShadingModel::Pbr;
  m.baseColor = baseColor;
  m.metallic = metallic;
  m.roughness = roughness;
  return m;
}

/// The dielectric F0 of a PBR material before the clamp to 1 and any texture:
/// ((ior − 1) / (ior + 1))² × specularTint (KHR_materials_ior, KHR_materials_specular; 0.04 at
/// their defaults).
glm::vec3 dielectricF0(const Material& material);

/// Every rule a material breaks (negative colours, shininess ≤ 0, factors outside [0, 1],
/// a negative alphaCutoff, non-finite numbers).
std::vector<Problem> validate(const Material& material);

}  // namespace lightpack
