// Materials in the scene format (docs/scene-format.md#materials), read and written: the model's
// factors and textures, alpha and sides, and how each texture slot is sampled.
#include "scene_json.hpp"

#include <fmt/format.h>

#include <array>

namespace lightpack::scene_json {

namespace {

constexpr const char* kPbrOnly = "it belongs to \"model\": \"pbr\" materials";
constexpr const char* kBlinnPhongOnly =
    "specular and shininess are Blinn-Phong's; pbr materials take metallic and roughness (and specularColor, specularWeight, ior, clearcoat)";

// glTF's magFilter takes only the first two filters.
constexpr std::span<const EnumName<TextureFilter>> kMagFilters = std::span(kTextureFilterNames).first<2>();

// The keys every model takes, and those only PBR materials take (their textures included).
constexpr const char* kCommonKeys[] = {"model", "baseColor", "texture", "alpha", "alphaMode", "alphaCutoff", "doubleSided", "mappings"};
constexpr const char* kPbrKeys[] = {
    "metallic", "roughness", "metallicRoughnessTexture", "emissive", "emissiveTexture", "normalTexture", "normalScale",
    "occlusionTexture", "occlusionStrength", "ior", "specularWeight", "specularColor", "specularTexture",
    "specularColorTexture", "clearcoat", "clearcoatRoughness", "clearcoatTexture", "clearcoatRoughnessTexture",
    "clearcoatNormalTexture", "clearcoatNormalScale"};

// The keys each model takes; the other models' keys get a hint.
void checkKeys(JsonFields& r, const Json& j, const std::string& where, ShadingModel model) {
  std::vector<const char*> allowed(std::begin(kCommonKeys), std::end(kCommonKeys));
  std::vector<KeyHint> hints;
  const auto hintAll = [&](std::span<const char* const> keys, const char* hint) {
    for (const char* key : keys) hints.push_back({key, hint});
  };
  constexpr const char* kLit = "an unlit material shows its base colour as it is, lit by nothing";
  constexpr const char* kBlinnPhongKeys[] = {"specular", "shininess"};
  if (model == ShadingModel::Pbr) {
    allowed.insert(allowed.end(), std::begin(kPbrKeys), std::end(kPbrKeys));
    hintAll(kBlinnPhongKeys, kBlinnPhongOnly);
  } else if (model == ShadingModel::Unlit) {
    hintAll(kBlinnPhongKeys, kLit);
    hintAll(kPbrKeys, kLit);
  } else {
    allowed.insert(allowed.end(), std::begin(kBlinnPhongKeys), std::end(kBlinnPhongKeys));
    hintAll(kPbrKeys, kPbrOnly);
  }
  const char* what = model == ShadingModel::Pbr ? "a pbr material" : model == ShadingModel::Unlit ? "an unlit material" : "a blinn-phong material";
  r.onlyKeys(j, where, what, allowed, hints);
}

void readAlpha(JsonFields& r, const Json& j, const std::string& where, Material& mat) {
  r.scalar(j, where, "alpha", mat.alpha);
  r.scalar(j, where, "alphaCutoff", mat.alphaCutoff);
  std::string mode = toString(mat.alphaMode);
  r.text(j, where, "alphaMode", mode);
  if (const auto named = enumNamed<AlphaMode>(mode)) mat.alphaMode = *named;
  else r.problem(where + ".alphaMode", fmt::format("\"{}\" must be {}", mode, quotedEnumNames<AlphaMode>()));
  if (const auto it = j.find("doubleSided"); it != j.end()) {
    if (it->is_boolean()) mat.doubleSided = it->get<bool>();
    else r.problem(where + ".doubleSided", fmt::format("must be true or false, not {}", jsonTypeName(*it)));
  }
}

// A wrap or filter name at `key` of `o`, one of `choices` (rows of its enum's table), into `out`.
template <class T>
void readChoice(JsonFields& r, const Json& o, const std::string& where, const char* key,
                std::span<const EnumName<T>> choices, T& out) {
  std::string name = toString(out);
  r.text(o, where, key, name);
  for (const EnumName<T>& choice : choices) {
    if (name == choice.name) {
      out = choice.value;
      return;
    }
  }
  std::string names;
  for (const EnumName<T>& choice : choices) names += fmt::format("{}\"{}\"", names.empty() ? "" : ", ", choice.name);
  r.problem(where + "." + key, fmt::format("\"{}\" must be one of {}", name, names));
}

std::optional<glm::vec2> readVec2(JsonFields& r, const Json& o, const std::string& where, const char* key) {
  const auto it = o.find(key);
  if (it == o.end()) return std::nullopt;
  if (!it->is_array() || it->size() != 2 || !(*it)[0].is_number() || !(*it)[1].is_number()) {
    r.problem(where + "." + key, "must be an array of 2 numbers");
    return std::nullopt;
  }
  return glm::vec2((*it)[0].get<float>(), (*it)[1].get<float>());
}

void readMapping(JsonFields& r, const Json& o, const std::string& where, TextureMapping& m) {
  if (!r.isObject(o, where)) return;
  r.onlyKeys(o, where, "a texture mapping", {"offset", "scale", "rotation", "texCoord", "wrapS", "wrapT", "magFilter", "minFilter"});
  if (const auto v = readVec2(r, o, where, "offset")) m.offset = *v;
  if (const auto v = readVec2(r, o, where, "scale")) m.scale = *v;
  r.scalar(o, where, "rotation", m.rotation);
  float texCoord = static_cast<float>(m.texCoord);
  r.scalar(o, where, "texCoord", texCoord);
  if (texCoord != 0 && texCoord != 1) r.problem(where + ".texCoord", fmt::format("{:g} must be 0 or 1", texCoord));
  else m.texCoord = static_cast<int>(texCoord);
  readChoice(r, o, where, "wrapS", namesOf(TextureWrap{}), m.wrapS);
  readChoice(r, o, where, "wrapT", namesOf(TextureWrap{}), m.wrapT);
  readChoice(r, o, where, "magFilter", kMagFilters, m.magFilter);
  readChoice(r, o, where, "minFilter", namesOf(TextureFilter{}), m.minFilter);
}

std::string slotList(const std::array<std::pair<const char*, std::string*>, kTextureSlots>& slots) {
  std::string list;
  for (const auto& slot : slots) list += (list.empty() ? "" : ", ") + std::string(slot.first);
  return list;
}

// "mappings": { "<slot key>": {…} } for the slots the model has.
void readMappings(JsonFields& r, const Json& j, const std::string& where, SceneMaterial& m) {
  const auto it = j.find("mappings");
  if (it == j.end() || !r.isObject(*it, where + ".mappings")) return;
  const auto slots = texturePaths(m);
  for (const auto& [key, value] : it->items()) {
    std::size_t slot = 0;
    while (slot < slots.size() && key != slots[slot].first) ++slot;
    const bool allowed = slot < slots.size() && (slot == 0 || m.material.model == ShadingModel::Pbr);
    if (!allowed) {
      r.problem(where + ".mappings." + key, m.material.model == ShadingModel::Pbr
                                                ? "is not a texture slot (" + slotList(slots) + ")"
                                                : fmt::format("is not a texture slot of {} material (it has \"texture\")",
                                                              m.material.model == ShadingModel::Unlit ? "an unlit" : "a blinn-phong"));
      continue;
    }
    readMapping(r, value, where + ".mappings." + key, m.mappings[slot]);
  }
}

Json vec2Json(glm::vec2 v) { return Json::array({tidy(v.x), tidy(v.y)}); }

Json mappingJson(const TextureMapping& m) {
  const TextureMapping defaults;
  Json j = Json::object();
  if (m.offset != defaults.offset) j["offset"] = vec2Json(m.offset);
  if (m.scale != defaults.scale) j["scale"] = vec2Json(m.scale);
  if (m.rotation != defaults.rotation) j["rotation"] = tidy(m.rotation);
  if (m.texCoord != defaults.texCoord) j["texCoord"] = m.texCoord;
  if (m.wrapS != defaults.wrapS) j["wrapS"] = toString(m.wrapS);
  if (m.wrapT != defaults.wrapT) j["wrapT"] = toString(m.wrapT);
  if (m.magFilter != defaults.magFilter) j["magFilter"] = toString(m.magFilter);
  if (m.minFilter != defaults.minFilter) j["minFilter"] = toString(m.minFilter);
  return j;
}

// Alpha, sides and mappings, where they are not the defaults.
void writeCoverage(const SceneMaterial& m, Json& j) {
  const Material& mat = m.material;
  if (mat.alpha != 1) j["alpha"] = tidy(mat.alpha);
  if (mat.alphaMode != AlphaMode::Opaque) j["alphaMode"] = toString(mat.alphaMode);
  if (mat.alphaCutoff != 0.5f) j["alphaCutoff"] = tidy(mat.alphaCutoff);
  if (mat.doubleSided) j["doubleSided"] = *mat.doubleSided;
  const auto slots = texturePaths(m);
  for (std::size_t slot = 0; slot < slots.size(); ++slot) {
    if (m.mappings[slot] != TextureMapping{}) j["mappings"][slots[slot].first] = mappingJson(m.mappings[slot]);
  }
}

}  // namespace

void readMaterial(JsonFields& r, const Json& j, const std::string& where, SceneMaterial& m) {
  if (!r.isObject(j, where)) return;
  std::string model = toString(ShadingModel::BlinnPhong);
  r.text(j, where, "model", model);
  Material& mat = m.material;
  if (const auto named = enumNamed<ShadingModel>(model)) {
    mat.model = *named;
    checkKeys(r, j, where, mat.model);
  } else {
    r.problem(where + ".model", fmt::format("\"{}\" must be {}", model, quotedEnumNames<ShadingModel>()));
  }
  r.vec3(j, where, "baseColor", mat.baseColor);
  r.vec3(j, where, "specular", mat.specularColor);
  r.scalar(j, where, "shininess", mat.shininess);
  r.scalar(j, where, "metallic", mat.metallic);
  r.scalar(j, where, "roughness", mat.roughness);
  r.vec3(j, where, "emissive", mat.emissive);
  r.scalar(j, where, "normalScale", mat.normalScale);
  r.scalar(j, where, "occlusionStrength", mat.occlusionStrength);
  r.scalar(j, where, "ior", mat.ior);
  r.scalar(j, where, "specularWeight", mat.specularWeight);
  r.vec3(j, where, "specularColor", mat.specularTint);
  r.scalar(j, where, "clearcoat", mat.clearcoat);
  r.scalar(j, where, "clearcoatRoughness", mat.clearcoatRoughness);
  r.scalar(j, where, "clearcoatNormalScale", mat.clearcoatNormalScale);
  for (const auto& [key, path] : texturePaths(m)) r.text(j, where, key, *path);
  readAlpha(r, j, where, mat);
  readMappings(r, j, where, m);
  for (const Problem& p : validate(mat)) r.problem(where + "." + p.field, p.detail);
}

Json material(const SceneMaterial& m) {
  const Material& mat = m.material;
  Json j;
  if (mat.model != ShadingModel::BlinnPhong) j["model"] = toString(mat.model);
  j["baseColor"] = array(mat.baseColor);
  if (!m.texture.empty()) j["texture"] = m.texture;
  if (mat.model == ShadingModel::Unlit) {
    // the base colour alone
  } else if (mat.model == ShadingModel::BlinnPhong) {
    j["specular"] = array(mat.specularColor);
    j["shininess"] = tidy(mat.shininess);
  } else {
    j["metallic"] = tidy(mat.metallic);
    j["roughness"] = tidy(mat.roughness);
    if (!m.metallicRoughnessTexture.empty()) j["metallicRoughnessTexture"] = m.metallicRoughnessTexture;
    j["emissive"] = array(mat.emissive);
    if (!m.emissiveTexture.empty()) j["emissiveTexture"] = m.emissiveTexture;
    if (!m.normalTexture.empty()) j["normalTexture"] = m.normalTexture, j["normalScale"] = tidy(mat.normalScale);
    if (!m.occlusionTexture.empty()) {
      j["occlusionTexture"] = m.occlusionTexture;
      j["occlusionStrength"] = tidy(mat.occlusionStrength);
    }
    const Material defaults;  // the KHR material extensions: written where they are not the defaults
    if (mat.ior != defaults.ior) j["ior"] = tidy(mat.ior);
    if (mat.specularWeight != defaults.specularWeight) j["specularWeight"] = tidy(mat.specularWeight);
    if (mat.specularTint != defaults.specularTint) j["specularColor"] = array(mat.specularTint);
    if (mat.clearcoat != defaults.clearcoat) j["clearcoat"] = tidy(mat.clearcoat);
    if (mat.clearcoatRoughness != defaults.clearcoatRoughness) j["clearcoatRoughness"] = tidy(mat.clearcoatRoughness);
    for (const TextureSlot slot : {TextureSlot::Specular, TextureSlot::SpecularColor, TextureSlot::Clearcoat,
                                   TextureSlot::ClearcoatRoughness, TextureSlot::ClearcoatNormal}) {
      const auto [key, path] = texturePaths(m)[static_cast<std::size_t>(slot)];
      if (!path->empty()) j[key] = *path;
    }
    if (!m.clearcoatNormalTexture.empty()) j["clearcoatNormalScale"] = tidy(mat.clearcoatNormalScale);
  }
  writeCoverage(m, j);
  return j;
}

}  // namespace lightpack::scene_json
