// glTF export: a scene (meshes, materials, lights, camera) as glTF 2.0 with KHR_lights_punctual,
// written directly as JSON (plus a binary buffer), so that every byte is under our control.
#include "lightpack/texture.hpp"
#include "lightpack/gltf.hpp"

#include "gltf/gltf_variants.hpp"
#include "gltf/gltf_kept_extensions.hpp"

#include "lightpack/error.hpp"
#include "lightpack/file_io.hpp"
#include "lightpack/scene_io.hpp"
#include "scene/scene_json.hpp"

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <tuple>
#include <sstream>

namespace lightpack {

namespace {

namespace fs = std::filesystem;

std::string base64(const std::vector<unsigned char>& data) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((data.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < data.size(); i += 3) {
    const std::uint32_t n = std::uint32_t(data[i]) << 16 | (i + 1 < data.size() ? std::uint32_t(data[i + 1]) << 8 : 0) |
                            (i + 2 < data.size() ? std::uint32_t(data[i + 2]) : 0);
    out += table[n >> 18 & 63];
    out += table[n >> 12 & 63];
    out += i + 1 < data.size() ? table[n >> 6 & 63] : '=';
    out += i + 2 < data.size() ? table[n & 63] : '=';
  }
  return out;
}

// The rotation taking glTF's light axis (0, 0, -1) to `direction`.
glm::quat rotationTo(glm::vec3 direction) {
  const glm::vec3 from(0, 0, -1), to = glm::normalize(direction);
  const float c = glm::dot(from, to);
  if (c < -0.999999f) return glm::angleAxis(glm::pi<float>(), glm::vec3(0, 1, 0));  // opposite: turn about Y
  const glm::vec3 axis = glm::cross(from, to);
  return glm::normalize(glm::quat(1 + c, axis.x, axis.y, axis.z));
}

Json quat(const glm::quat& q) { return Json::array({q.x, q.y, q.z, q.w}); }  // glTF order: x, y, z, w

class Writer {
 public:
  // Appends bytes to the buffer, 4-byte aligned, and returns the buffer view's index.
  int view(const void* data, std::size_t size, int target) {
    while (buffer_.size() % 4) buffer_.push_back(0);
    Json v{{"buffer", 0}, {"byteOffset", buffer_.size()}, {"byteLength", size}};
    if (target) v["target"] = target;
    const auto* bytes = static_cast<const unsigned char*>(data);
    buffer_.insert(buffer_.end(), bytes, bytes + size);
    views_.push_back(v);
    return static_cast<int>(views_.size()) - 1;
  }
  int accessor(int viewIndex, int componentType, std::size_t count, const char* type, Json extra = Json::object()) {
    Json a{{"bufferView", viewIndex}, {"componentType", componentType}, {"count", count}, {"type", type}};
    for (auto& [k, v] : extra.items()) a[k] = v;
    accessors_.push_back(a);
    return static_cast<int>(accessors_.size()) - 1;
  }
  Json views() const { return views_; }
  Json accessors() const { return accessors_; }
  const std::vector<unsigned char>& buffer() const { return buffer_; }

 private:
  std::vector<unsigned char> buffer_;
  Json views_ = Json::array(), accessors_ = Json::array();
};

constexpr int kFloat = 5126, kUInt = 5125, kArrayBuffer = 34962, kElementBuffer = 34963;

// The parts of the glTF document, filled section by section.
struct Document {
  Writer w;
  Json nodes = Json::array(), meshes = Json::array(), materials = Json::array(), images = Json::array(),
       textures = Json::array(), samplers = Json::array(), lights = Json::array(), camera, sceneExtras = Json::object();
  std::vector<std::string> variants;  // KHR_materials_variants' names (Scene::materialVariants)
  std::map<std::string, int> materialIndex;
  std::map<std::string, int> imageOfFile;
  std::map<std::pair<int, int>, int> textureOf;  // (image, sampler or -1) → texture
  std::set<std::string> extensionsUsed, extensionsRequired;
  std::vector<std::string> warnings;
};

std::string vec(glm::vec3 v) { return fmt::format("({:g}, {:g}, {:g})", v.x, v.y, v.z); }
Json jsonArray(glm::vec3 v) { return Json::array({v.x, v.y, v.z}); }

// The bytes of a material's texture: a file beside the scene, or an image the glTF the scene came
// from stored ("#image3", kept byte for byte).
std::string textureBytes(const Scene& scene, const SceneAssets& assets, const std::string& file, const std::string& where) {
  if (const auto it = assets.embeddedImages.find(file); it != assets.embeddedImages.end()) {
    return std::string(it->second.begin(), it->second.end());
  }
  const fs::path path = resolveInside(scene.baseDir, file, where);
  try {
    return readFileCapped({path, kMaxTextureFileBytes, "texture file"});
  } catch (const Error& e) {
    throw Error(fmt::format("{}: {}", where, e.what()));
  }
}

constexpr int glWrap(TextureWrap wrap) {
  return wrap == TextureWrap::ClampToEdge ? 33071 : wrap == TextureWrap::MirroredRepeat ? 33648 : 10497;
}

constexpr int glFilter(TextureFilter filter) {
  constexpr int kEnums[] = {9728, 9729, 9984, 9985, 9986, 9987};  // nearest … linear-mipmap-linear
  return kEnums[static_cast<int>(filter)];
}

// The index of `sampler` (a sampler object), written once per distinct one.
int samplerIndex(Document& d, const Json& sampler) {
  for (std::size_t i = 0; i < d.samplers.size(); ++i) {
    if (d.samplers[i] == sampler) return static_cast<int>(i);
  }
  d.samplers.push_back(sampler);
  return static_cast<int>(d.samplers.size()) - 1;
}

// The sampler of `mapping` (written once per distinct one); -1 for glTF's defaults.
int samplerFor(Document& d, const TextureMapping& mapping) {
  const TextureMapping defaults;
  if (mapping.wrapS == defaults.wrapS && mapping.wrapT == defaults.wrapT && mapping.magFilter == defaults.magFilter &&
      mapping.minFilter == defaults.minFilter) {
    return -1;
  }
  return samplerIndex(d, {{"magFilter", glFilter(mapping.magFilter)}, {"minFilter", glFilter(mapping.minFilter)},
                          {"wrapS", glWrap(mapping.wrapS)}, {"wrapT", glWrap(mapping.wrapT)}});
}

// The texture of `file`'s image (each image written once per file) with `sampler` (-1: none),
// written once per pair.
int textureIndex(Document& d, const Scene& scene, const SceneAssets& assets, const std::string& file, const std::string& where,
                 int sampler) {
  if (!d.imageOfFile.contains(file)) {
    const std::string data = textureBytes(scene, assets, file, where);
    const bool png = data.size() >= 4 && data.compare(1, 3, "PNG") == 0;
    const bool webp = data.size() >= 12 && data.compare(0, 4, "RIFF") == 0 && data.compare(8, 4, "WEBP") == 0;
    d.images.push_back({{"bufferView", d.w.view(data.data(), data.size(), 0)},
                        {"mimeType", png ? "image/png" : webp ? "image/webp" : "image/jpeg"}});
    d.imageOfFile[file] = static_cast<int>(d.images.size()) - 1;
  }
  const auto key = std::pair(d.imageOfFile[file], sampler);
  if (!d.textureOf.contains(key)) {
    // A WebP image is EXT_texture_webp's (core glTF has PNG and JPEG), required: it has no fallback.
    const bool webp = d.images[static_cast<std::size_t>(key.first)]["mimeType"] == "image/webp";
    Json texture = webp ? Json{{"extensions", {{"EXT_texture_webp", {{"source", key.first}}}}}} : Json{{"source", key.first}};
    if (webp) d.extensionsUsed.insert("EXT_texture_webp"), d.extensionsRequired.insert("EXT_texture_webp");
    if (key.second >= 0) texture["sampler"] = key.second;
    d.textures.push_back(texture);
    d.textureOf[key] = static_cast<int>(d.textures.size()) - 1;
  }
  return d.textureOf[key];
}

// A texture info object for `file` sampled as `mapping`: {"index": i}, with texCoord and
// KHR_texture_transform where they are not the defaults.
Json textureInfo(Document& d, const Scene& scene, const SceneAssets& assets, const std::string& file,
                 const std::string& where, const TextureMapping& mapping) {
  Json info{{"index", textureIndex(d, scene, assets, file, where, samplerFor(d, mapping))}};
  if (mapping.texCoord != 0) info["texCoord"] = mapping.texCoord;
  if (!mapping.isIdentityTransform()) {
    info["extensions"]["KHR_texture_transform"] = {{"offset", Json::array({mapping.offset.x, mapping.offset.y})},
                                                   {"rotation", glm::radians(mapping.rotation)},
                                                   {"scale", Json::array({mapping.scale.x, mapping.scale.y})}};
    d.extensionsUsed.insert("KHR_texture_transform");
  }
  return info;
}

// Alpha, sides and emission strength: glTF's baseColorFactor[3], alphaMode, alphaCutoff,
// doubleSided (unset is written as glTF's default, false) and KHR_materials_emissive_strength.
void writeCoverage(Document& d, const Material& mat, Json& out) {
  out["pbrMetallicRoughness"]["baseColorFactor"][3] = mat.alpha;
  if (mat.alphaMode == AlphaMode::Mask) out["alphaMode"] = "MASK", out["alphaCutoff"] = mat.alphaCutoff;
  if (mat.alphaMode == AlphaMode::Blend) out["alphaMode"] = "BLEND";
  if (mat.doubleSided.value_or(false)) out["doubleSided"] = true;
  const float strongest = std::max({mat.emissive.x, mat.emissive.y, mat.emissive.z});
  if (strongest > 1) {  // glTF's emissiveFactor stops at 1: the rest is the strength
    out["emissiveFactor"] = jsonArray(mat.emissive / strongest);
    out["extensions"]["KHR_materials_emissive_strength"] = {{"emissiveStrength", strongest}};
    d.extensionsUsed.insert("KHR_materials_emissive_strength");
  }
}

// KHR_materials_ior, KHR_materials_specular and KHR_materials_clearcoat, where a factor is not its default.
void writeMaterialExtensions(Document& d, const Material& mat, Json& out) {
  const Material defaults;
  if (mat.ior != defaults.ior) {
    out["extensions"]["KHR_materials_ior"] = {{"ior", mat.ior}};
    d.extensionsUsed.insert("KHR_materials_ior");
  }
  if (mat.specularWeight != defaults.specularWeight || mat.specularTint != defaults.specularTint) {
    out["extensions"]["KHR_materials_specular"] = {{"specularFactor", mat.specularWeight},
                                                   {"specularColorFactor", jsonArray(mat.specularTint)}};
    d.extensionsUsed.insert("KHR_materials_specular");
  }
  if (mat.clearcoat != defaults.clearcoat || mat.clearcoatRoughness != defaults.clearcoatRoughness) {
    out["extensions"]["KHR_materials_clearcoat"] = {{"clearcoatFactor", mat.clearcoat},
                                                    {"clearcoatRoughnessFactor", mat.clearcoatRoughness}};
    d.extensionsUsed.insert("KHR_materials_clearcoat");
  }
}

// A PBR material: glTF's own model, written exactly.
Json pbrMaterial(Document& d, const Scene& scene, const SceneAssets& assets, const std::string& name,
                 const SceneMaterial& m) {
  const Material& mat = m.material;
  const std::string where = "materials." + name + ".";
  auto texture = [&](const std::string& file, const char* key) {
    const auto slots = texturePaths(m);
    std::size_t slot = 0;
    while (slot + 1 < slots.size() && std::string(slots[slot].first) != key) ++slot;
    return textureInfo(d, scene, assets, file, where + key, m.mappings[slot]);
  };
  Json pbr{{"baseColorFactor", Json::array({mat.baseColor.x, mat.baseColor.y, mat.baseColor.z, 1.0})},
           {"metallicFactor", mat.metallic}, {"roughnessFactor", mat.roughness}};
  if (!m.texture.empty()) pbr["baseColorTexture"] = texture(m.texture, "texture");
  if (!m.metallicRoughnessTexture.empty()) pbr["metallicRoughnessTexture"] = texture(m.metallicRoughnessTexture, "metallicRoughnessTexture");
  Json out{{"name", name}, {"pbrMetallicRoughness", pbr}};
  if (mat.emissive != glm::vec3(0)) out["emissiveFactor"] = jsonArray(mat.emissive);
  if (!m.emissiveTexture.empty()) out["emissiveTexture"] = texture(m.emissiveTexture, "emissiveTexture");
  if (!m.normalTexture.empty()) {
    out["normalTexture"] = texture(m.normalTexture, "normalTexture");
    out["normalTexture"]["scale"] = mat.normalScale;
  }
  if (!m.occlusionTexture.empty()) {
    out["occlusionTexture"] = texture(m.occlusionTexture, "occlusionTexture");
    out["occlusionTexture"]["strength"] = mat.occlusionStrength;
  }
  writeCoverage(d, mat, out);
  writeMaterialExtensions(d, mat, out);
  // The extensions' textures, beside their factors (the extension is written for a texture alone too).
  const auto extensionTexture = [&](const char* extension, const std::string& file, const char* key) {
    if (file.empty()) return;
    out["extensions"][extension][key] = texture(file, key);
    d.extensionsUsed.insert(extension);
  };
  extensionTexture("KHR_materials_specular", m.specularTexture, "specularTexture");
  extensionTexture("KHR_materials_specular", m.specularColorTexture, "specularColorTexture");
  extensionTexture("KHR_materials_clearcoat", m.clearcoatTexture, "clearcoatTexture");
  extensionTexture("KHR_materials_clearcoat", m.clearcoatRoughnessTexture, "clearcoatRoughnessTexture");
  extensionTexture("KHR_materials_clearcoat", m.clearcoatNormalTexture, "clearcoatNormalTexture");
  if (!m.clearcoatNormalTexture.empty()) out["extensions"]["KHR_materials_clearcoat"]["clearcoatNormalTexture"]["scale"] = mat.clearcoatNormalScale;
  return out;
}

// A Blinn-Phong material: the nearest metallic-roughness for other viewers (metallic 0,
// roughness = (2 / (shininess + 2))^(1/4), the inverse of the import mapping), and the material
// itself in extras.lightpack for lightpack.
Json blinnPhongMaterial(Document& d, const Scene& scene, const SceneAssets& assets, const std::string& name,
                        const SceneMaterial& m) {
  const Material& mat = m.material;
  const float roughness = std::pow(2.0f / (mat.shininess + 2.0f), 0.25f);
  Json pbr{{"baseColorFactor", Json::array({mat.baseColor.x, mat.baseColor.y, mat.baseColor.z, 1.0})},
           {"metallicFactor", 0.0}, {"roughnessFactor", roughness}};
  if (!m.texture.empty()) {
    pbr["baseColorTexture"] = textureInfo(d, scene, assets, m.texture, "materials." + name + ".texture",
                                          m.mapping(TextureSlot::BaseColor));
  }
  Json lightpack = scene_json::material(m);
  lightpack.erase("texture");  // the glTF texture is the same
  d.warnings.push_back(fmt::format("materials.{}: Blinn-Phong (specular {}, shininess {:g}) is not part of glTF: other "
                                   "viewers show a dielectric of roughness {:.3g} (lightpack reads the original back "
                                   "from extras)", name, vec(mat.specularColor), mat.shininess, roughness));
  Json out{{"name", name}, {"pbrMetallicRoughness", pbr}, {"extras", {{"lightpack", lightpack}}}};
  writeCoverage(d, mat, out);
  return out;
}

// An unlit material: KHR_materials_unlit, with the fallback its specification suggests for viewers
// without it (metallic 0, roughness 0.9, no other texture): they light the base colour.
Json unlitMaterial(Document& d, const Scene& scene, const SceneAssets& assets, const std::string& name,
                   const SceneMaterial& m) {
  const Material& mat = m.material;
  Json pbr{{"baseColorFactor", Json::array({mat.baseColor.x, mat.baseColor.y, mat.baseColor.z, 1.0})},
           {"metallicFactor", 0.0}, {"roughnessFactor", 0.9}};
  if (!m.texture.empty()) {
    pbr["baseColorTexture"] = textureInfo(d, scene, assets, m.texture, "materials." + name + ".texture",
                                          m.mapping(TextureSlot::BaseColor));
  }
  Json out{{"name", name}, {"pbrMetallicRoughness", pbr}, {"extensions", {{"KHR_materials_unlit", Json::object()}}}};
  d.extensionsUsed.insert("KHR_materials_unlit");
  writeCoverage(d, mat, out);
  return out;
}

Json materialJson(Document& d, const Scene& scene, const SceneAssets& assets, const std::string& name,
                  const SceneMaterial& m) {
  Json out;
  switch (m.material.model) {
    case ShadingModel::Pbr: out = pbrMaterial(d, scene, assets, name, m); break;
    case ShadingModel::Unlit: out = unlitMaterial(d, scene, assets, name, m); break;
    case ShadingModel::BlinnPhong: out = blinnPhongMaterial(d, scene, assets, name, m); break;
  }
  // What the file had that lightpack does not read, as it was, with its textures.
  const auto keptTexture = [&](const std::string& image, const Json& sampler) {
    return textureIndex(d, scene, assets, image, "materials." + name + ".keptExtensions", sampler.is_null() ? -1 : samplerIndex(d, sampler));
  };
  gltf::writeKeptExtensions(m.keptExtensions, out, keptTexture, d.extensionsUsed);
  return out;
}

// A PBR material with unset sides on an open mesh: glTF has no "unset", and its default (false)
// culls the back faces that lightpack draws (PBR and unlit materials; Blinn-Phong ones keep it in
// their extras).
void warnAboutSides(Document& d, const Scene& scene, const SceneAssets& assets, const std::string& name,
                    const Material& m) {
  if (m.model == ShadingModel::BlinnPhong || m.doubleSided) return;
  for (const SceneObject& object : scene.objects) {
    const auto mesh = assets.meshes.find(object.mesh);
    if (object.material == name && mesh != assets.meshes.end() && !mesh->second.closed) {
      d.warnings.push_back(fmt::format("materials.{}: doubleSided is unset, which glTF cannot say: written as false "
                                       "(glTF's default), so every viewer, lightpack too, culls the back faces of "
                                       "{} (set \"doubleSided\" to keep them)", name, object.mesh));
      return;
    }
  }
}

void writeMaterials(Document& d, const Scene& scene, const SceneAssets& assets) {
  for (const auto& [name, m] : scene.materials) {
    warnAboutSides(d, scene, assets, name, m.material);
    d.materials.push_back(materialJson(d, scene, assets, name, m));
    d.materialIndex[name] = static_cast<int>(d.materials.size()) - 1;
  }
  // The own materials of glTF files used as meshes ("barrel.glb#rust", "barrel.glb#material0"), for their pieces.
  for (const auto& [name, m] : assets.meshMaterials) {
    d.materials.push_back(materialJson(d, scene, assets, name, m));
    d.materialIndex[name] = static_cast<int>(d.materials.size()) - 1;
  }
}

// One glTF mesh with one primitive: vertices in the mesh's own space.
// A mesh's vertex data as accessors: {"attributes": ..., "indices": ...}, the primitive's fields.
Json meshAccessors(Document& d, const MeshData& mesh) {
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const glm::vec3& p : mesh.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  std::vector<glm::vec2> uvs = mesh.uvs;
  for (glm::vec2& uv : uvs) uv.y = 1 - uv.y;  // glTF's v = 0 is the image's top
  Writer& w = d.w;
  const std::size_t n = mesh.positions.size();
  Json attributes{
      {"POSITION", w.accessor(w.view(mesh.positions.data(), n * 12, kArrayBuffer), kFloat, n, "VEC3",
                              {{"min", Json::array({lo.x, lo.y, lo.z})}, {"max", Json::array({hi.x, hi.y, hi.z})}})},
      {"NORMAL", w.accessor(w.view(mesh.normals.data(), n * 12, kArrayBuffer), kFloat, n, "VEC3")},
      {"TEXCOORD_0", w.accessor(w.view(uvs.data(), n * 8, kArrayBuffer), kFloat, n, "VEC2")}};
  // Tangents only where every vertex has one (glTF requires unit xyz and w = ±1).
  const bool tangents = mesh.tangents.size() == n &&
                        std::all_of(mesh.tangents.begin(), mesh.tangents.end(), [](const glm::vec4& t) { return t.w != 0; });
  if (tangents) attributes["TANGENT"] = w.accessor(w.view(mesh.tangents.data(), n * 16, kArrayBuffer), kFloat, n, "VEC4");
  if (mesh.uvs1.size() == n) {
    std::vector<glm::vec2> uvs1 = mesh.uvs1;
    for (glm::vec2& uv : uvs1) uv.y = 1 - uv.y;
    attributes["TEXCOORD_1"] = w.accessor(w.view(uvs1.data(), n * 8, kArrayBuffer), kFloat, n, "VEC2");
  }
  if (mesh.colors.size() == n) attributes["COLOR_0"] = w.accessor(w.view(mesh.colors.data(), n * 16, kArrayBuffer), kFloat, n, "VEC4");
  return {{"attributes", attributes},
          {"indices", w.accessor(w.view(mesh.indices.data(), mesh.indices.size() * 4, kElementBuffer), kUInt,
                                 mesh.indices.size(), "SCALAR")}};
}

// One glTF mesh with one primitive; objects that share a mesh with other materials share its
// accessors (glTF keeps the material on the primitive).
Json meshJson(Document& d, const std::string& name, const Json& accessors, const std::string& material,
              const std::vector<std::string>& variantMaterials) {
  Json primitive = accessors;
  primitive["mode"] = 4;
  if (const auto it = d.materialIndex.find(material); it != d.materialIndex.end()) primitive["material"] = it->second;
  if (Json mappings = gltf::variantMappingsJson(variantMaterials, d.materialIndex); !mappings.is_null()) {
    primitive["extensions"] = {{"KHR_materials_variants", mappings}};
  }
  return {{"name", name}, {"primitives", Json::array({primitive})}};
}

// An object's node name: its own, else its mesh's.
std::string nodeName(const SceneObject& object) { return object.name.empty() ? object.mesh : object.name; }

// Meshes: one glTF mesh per (mesh, material) pair, its vertex data written once per mesh, and a
// node per object.
void writeObjects(Document& d, const Scene& scene, const SceneAssets& assets) {
  std::map<std::tuple<std::string, std::string, std::vector<std::string>>, int> meshIndex;
  std::map<std::string, Json> accessorsOf;
  // A node for mesh `mesh` with `material` (and its variants) at `world`, the glTF mesh written
  // once per such triple.
  auto node = [&](const std::string& mesh, const std::string& material, const glm::mat4& world, const std::string& name,
                  const std::vector<std::string>& variantMaterials = {}) {
    const auto key = std::tuple(mesh, material, variantMaterials);
    if (!meshIndex.contains(key)) {
      if (!accessorsOf.contains(mesh)) accessorsOf[mesh] = meshAccessors(d, assets.meshes.at(mesh));
      d.meshes.push_back(meshJson(d, name, accessorsOf[mesh], material, variantMaterials));
      meshIndex[key] = static_cast<int>(d.meshes.size()) - 1;
    }
    Json matrix = Json::array();
    for (int i = 0; i < 16; ++i) matrix.push_back(world[i / 4][i % 4]);
    d.nodes.push_back({{"name", name}, {"mesh", meshIndex[key]}, {"matrix", matrix}});
  };
  for (const SceneObject& object : scene.objects) {
    const auto parts = assets.meshParts.find(object.mesh);
    if (parts != assets.meshParts.end() && object.material.empty()) {  // a glTF file's pieces, own materials
      for (const MeshPart& part : parts->second) node(part.mesh, part.material, object.worldMatrix() * part.matrix, nodeName(object));
    } else {
      node(object.mesh, object.material, object.worldMatrix(), nodeName(object), object.variantMaterials);
    }
  }
}

// glTF's nearest light to one with the lecture's falloff: the inverse square law scaled to match
// the lecture's 1 / (A2 d²) far away (intensity / A2), or the linear or constant term when there
// is no quadratic one.
float nearestGltfIntensity(const Light& l) {
  const Attenuation& a = l.attenuation;
  if (a.quadratic > 0) return l.intensity / a.quadratic;
  if (a.linear > 0) return l.intensity / a.linear;
  return l.intensity / a.constant;
}

// One light as KHR_lights_punctual has it. Exact under the glTF falloff; under the lecture's,
// the nearest glTF light for other viewers, and what glTF cannot say (the attenuation terms, the
// intensity, a hard edge) in extras.lightpack.
Json lightJson(Document& d, const Light& l, std::size_t i, LightFalloff falloff) {
  Json light{{"type", toString(l.type)}, {"color", jsonArray(l.color)}, {"intensity", l.intensity}};
  if (!l.name.empty()) light["name"] = l.name;
  Json lightpack = Json::object();
  if (l.isPositional() && falloff == LightFalloff::ConstantLinearQuadratic) {
    const Attenuation& a = l.attenuation;
    light["intensity"] = nearestGltfIntensity(l);
    lightpack["attenuation"] = Json::array({a.constant, a.linear, a.quadratic});
    lightpack["intensity"] = l.intensity;
    d.warnings.push_back(fmt::format("lights[{}]: attenuation ({:g}, {:g}, {:g}) is the lecture's falloff: other viewers "
                                     "use the inverse square law with intensity {:g} (lightpack reads the original "
                                     "back from extras)", i, a.constant, a.linear, a.quadratic, nearestGltfIntensity(l)));
  }
  if (l.isPositional() && l.range) light["range"] = *l.range;
  if (l.type == LightType::Spot) {
    float inner = l.effectiveInnerAngle();
    if (inner >= l.outerAngle) {
      inner = l.outerAngle * 0.999f;
      lightpack["innerAngle"] = l.effectiveInnerAngle();
      d.warnings.push_back(fmt::format("lights[{}]: a hard-edged spot is not part of glTF (it needs innerConeAngle < "
                                       "outerConeAngle): other viewers fade over the outer 0.1% of the cone (lightpack "
                                       "reads the hard edge back from extras)", i));
    }
    light["spot"] = {{"innerConeAngle", inner * M_PI / 180}, {"outerConeAngle", l.outerAngle * M_PI / 180}};
  }
  if (l.shadow) lightpack["shadow"] = scene_json::shadow(*l.shadow);
  if (!lightpack.empty()) light["extras"] = {{"lightpack", lightpack}};
  return light;
}

void writeLights(Document& d, const Scene& scene) {
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    const Light& l = scene.lights[i];
    d.lights.push_back(lightJson(d, l, i, scene.lightFalloff));
    Json node{{"name", l.name.empty() ? fmt::format("light {}", i) : l.name},
              {"extensions", {{"KHR_lights_punctual", {{"light", i}}}}}};
    if (l.isPositional()) node["translation"] = jsonArray(l.position);
    if (l.type != LightType::Point) node["rotation"] = quat(rotationTo(l.direction));
    d.nodes.push_back(node);
  }
}

// What a glTF scene cannot say: the ambient light, the falloff, 8-bit output settings and the
// environment light; kept in scenes[0].extras.lightpack.
Json sceneExtras(Document& d, const Scene& scene) {
  Json lightpack = scene_json::rendering(scene);
  if (scene.ambient != glm::vec3(0)) {
    lightpack["ambient"] = jsonArray(scene.ambient);
    d.warnings.push_back(fmt::format("ambient {} is not part of glTF: other viewers show no ambient light (lightpack "
                                     "reads it back from extras)", vec(scene.ambient)));
  }
  if (scene.exposure != 0 || scene.toneMap != ToneMapper::None) {
    d.warnings.push_back("exposure and toneMap are viewer settings, not part of glTF: other viewers use their own "
                         "(lightpack reads them back from extras)");
  }
  if (scene.environment) {
    d.warnings.push_back(fmt::format("the environment \"{}\" is a viewer setting, not part of glTF: other viewers light "
                                     "the file with their own (lightpack reads it back from extras)", scene.environment->file));
  }
  // With positional lights the falloff is implied (lights with extras are the lecture's); it is
  // kept for a scene without them, whose falloff would otherwise read back as glTF's.
  if (std::any_of(scene.lights.begin(), scene.lights.end(), [](const Light& l) { return l.isPositional(); })) {
    lightpack.erase("lightFalloff");
  } else {
    lightpack["lightFalloff"] = toString(scene.lightFalloff);  // even the default: glTF's is the importer's
  }
  return lightpack;
}

// `scene` with its environment file relative to the glTF's folder (what the glTF's reader
// resolves it against); without it, with a warning, where that path would leave the folder.
Scene environmentBesideFile(Document& d, const Scene& scene, const fs::path& path) {
  Scene out = scene;
  if (!out.environment || out.environment->file == kNeutralEnvironment) return out;
  const fs::path from = fs::weakly_canonical(scene.baseDir.empty() ? fs::path(".") : scene.baseDir);
  const fs::path to = fs::weakly_canonical(path.parent_path().empty() ? fs::path(".") : path.parent_path());
  const std::string moved = (from / out.environment->file).lexically_normal().lexically_relative(to).generic_string();
  if (moved.empty() || moved.rfind("..", 0) == 0) {
    d.warnings.push_back(fmt::format("the environment \"{}\" is left out: it would have to leave the folder of {} "
                                     "(write the glTF beside it, or copy it)", out.environment->file, path.string()));
    out.environment.reset();
  } else {
    out.environment->file = moved;
  }
  return out;
}

// The camera: its node looks down its own -Z with +Y up (glTF §3.10).
void writeCamera(Document& d, const Camera& c) {
  const glm::vec3 forward = glm::normalize(c.target - c.position);
  const glm::vec3 right = glm::normalize(glm::cross(forward, c.up));
  const glm::mat3 basis(right, glm::cross(right, forward), -forward);
  d.camera = c.type == Camera::Type::Perspective
                 ? Json{{"type", "perspective"}, {"perspective", {{"yfov", c.fovY * M_PI / 180}, {"znear", c.near}, {"zfar", c.far}}}}
                 : Json{{"type", "orthographic"},
                        {"orthographic", {{"xmag", c.height / 2}, {"ymag", c.height / 2}, {"znear", c.near}, {"zfar", c.far}}}};
  if (!c.name.empty()) d.camera["name"] = c.name;
  d.nodes.push_back({{"name", c.name.empty() ? std::string("camera") : c.name}, {"camera", 0}, {"translation", Json::array({c.position.x, c.position.y, c.position.z})},
                     {"rotation", quat(glm::normalize(glm::quat_cast(basis)))}});
}

// The root object; the buffer is referenced as `bufferUri` (empty: the GLB's BIN chunk).
Json rootJson(const Document& d, const std::string& bufferUri) {
  Json root;
  root["asset"] = {{"version", "2.0"}, {"generator", "lightpack " LIGHTPACK_VERSION}};
  Json sceneNodes = Json::array();
  for (std::size_t i = 0; i < d.nodes.size(); ++i) sceneNodes.push_back(i);
  root["scene"] = 0;
  Json scene{{"nodes", sceneNodes}};
  if (!d.sceneExtras.empty()) scene["extras"] = {{"lightpack", d.sceneExtras}};
  root["scenes"] = Json::array({scene});
  root["nodes"] = d.nodes;
  if (!d.meshes.empty()) root["meshes"] = d.meshes;
  if (!d.materials.empty()) root["materials"] = d.materials;
  if (!d.images.empty()) root["images"] = d.images, root["textures"] = d.textures;
  if (!d.samplers.empty()) root["samplers"] = d.samplers;
  root["cameras"] = Json::array({d.camera});
  std::set<std::string> used = d.extensionsUsed;
  if (!d.lights.empty()) {
    used.insert("KHR_lights_punctual");
    root["extensions"]["KHR_lights_punctual"] = {{"lights", d.lights}};
  }
  if (!d.variants.empty()) {
    used.insert("KHR_materials_variants");
    root["extensions"]["KHR_materials_variants"] = gltf::variantsJson(d.variants);
  }
  if (!used.empty()) root["extensionsUsed"] = Json(used);
  if (!d.extensionsRequired.empty()) root["extensionsRequired"] = Json(d.extensionsRequired);
  if (!d.w.buffer().empty()) {
    root["bufferViews"] = d.w.views();
    root["accessors"] = d.w.accessors();
    Json buffer{{"byteLength", d.w.buffer().size()}};
    if (!bufferUri.empty()) buffer["uri"] = bufferUri;
    root["buffers"] = Json::array({buffer});
  }
  return root;
}

// GLB: header, JSON chunk (padded with spaces), BIN chunk (padded with zeros); glTF §4.4.
std::string glbBytes(const Json& root, std::vector<unsigned char> bin) {
  std::string json = root.dump();
  while (json.size() % 4) json += ' ';
  while (bin.size() % 4) bin.push_back(0);
  std::string out;
  auto u32 = [&](std::uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };  // little-endian hosts
  const std::uint32_t total = 12 + 8 + static_cast<std::uint32_t>(json.size()) + (bin.empty() ? 0 : 8 + static_cast<std::uint32_t>(bin.size()));
  u32(0x46546C67u);
  u32(2);
  u32(total);
  u32(static_cast<std::uint32_t>(json.size()));
  u32(0x4E4F534Au);
  out += json;
  if (!bin.empty()) {
    u32(static_cast<std::uint32_t>(bin.size()));
    u32(0x004E4942u);
    out.append(reinterpret_cast<const char*>(bin.data()), bin.size());
  }
  return out;
}

}  // namespace

std::vector<std::string> writeGltf(const Scene& scene, const SceneAssets& assets, const fs::path& path, bool embed) {
  const std::string ext = lowercaseExtension(path);
  if (ext != ".gltf" && ext != ".glb") throw Error(fmt::format("{}: write .gltf or .glb", path.string()));
  Document d;
  writeMaterials(d, scene, assets);
  d.variants = scene.materialVariants;
  writeObjects(d, scene, assets);
  writeLights(d, scene);
  writeCamera(d, scene.camera);
  d.sceneExtras = sceneExtras(d, environmentBesideFile(d, scene, path));

  const std::vector<unsigned char>& buffer = d.w.buffer();
  if (ext == ".glb") {
    writeText(path, glbBytes(rootJson(d, ""), buffer));
  } else if (embed || buffer.empty()) {
    writeText(path, rootJson(d, buffer.empty() ? "" : "data:application/octet-stream;base64," + base64(buffer)).dump(2) + "\n");
  } else {
    const fs::path bin = fs::path(path).replace_extension(".bin");
    writeText(bin, std::string(buffer.begin(), buffer.end()));
    writeText(path, rootJson(d, bin.filename().string()).dump(2) + "\n");
  }
  return d.warnings;
}

}  // namespace lightpack
