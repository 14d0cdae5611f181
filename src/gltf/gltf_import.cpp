// glTF scenes and meshes from the checked model (gltf_model.hpp): node transforms, meshes,
// materials, every camera (the first is the scene's) and KHR_lights_punctual lights.
#include "lightpack/gltf.hpp"
#include "lightpack/timings.hpp"

#include "gltf_model.hpp"
#include "gltf_variants.hpp"
#include "gltf_kept_extensions.hpp"
#include "gltf_compression.hpp"
#include "scene/scene_json.hpp"
#include "lightpack/error.hpp"
#include "lightpack/file_io.hpp"

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <set>

namespace lightpack {

bool isGltfPath(const std::filesystem::path& path) {
  const std::string ext = lowercaseExtension(path);
  return ext == ".gltf" || ext == ".glb";
}

namespace {

namespace fs = std::filesystem;
using gltf::Problems;

glm::mat4 localMatrix(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) {
    glm::mat4 m;
    for (int i = 0; i < 16; ++i) m[i / 4][i % 4] = static_cast<float>(node.matrix[static_cast<std::size_t>(i)]);
    return m;
  }
  glm::mat4 m(1);
  if (node.translation.size() == 3) {
    m = glm::translate(m, glm::vec3(node.translation[0], node.translation[1], node.translation[2]));
  }
  if (node.rotation.size() == 4) {  // glTF quaternions are (x, y, z, w)
    const glm::quat q(static_cast<float>(node.rotation[3]), static_cast<float>(node.rotation[0]),
                      static_cast<float>(node.rotation[1]), static_cast<float>(node.rotation[2]));
    m *= glm::mat4_cast(glm::normalize(q));
  }
  if (node.scale.size() == 3) m = glm::scale(m, glm::vec3(node.scale[0], node.scale[1], node.scale[2]));
  return m;
}

struct Visit {
  int node;
  glm::mat4 world;
};

// The nodes of the default scene (or every root), depth first, with their world matrices.
std::vector<Visit> traverse(const tinygltf::Model& m) {
  std::vector<int> roots;
  if (!m.scenes.empty()) {
    const int s = m.defaultScene >= 0 && m.defaultScene < static_cast<int>(m.scenes.size()) ? m.defaultScene : 0;
    roots = m.scenes[static_cast<std::size_t>(s)].nodes;
  } else {
    std::vector<bool> child(m.nodes.size());
    for (const tinygltf::Node& n : m.nodes) {
      for (int c : n.children) child[static_cast<std::size_t>(c)] = true;
    }
    for (std::size_t i = 0; i < m.nodes.size(); ++i) {
      if (!child[i]) roots.push_back(static_cast<int>(i));
    }
  }
  std::vector<Visit> out;
  std::function<void(int, const glm::mat4&)> visit = [&](int index, const glm::mat4& parent) {
    if (index < 0 || index >= static_cast<int>(m.nodes.size())) return;
    const tinygltf::Node& node = m.nodes[static_cast<std::size_t>(index)];
    const glm::mat4 world = parent * localMatrix(node);
    out.push_back({index, world});
    for (int c : node.children) visit(c, world);  // acyclic and depth-limited: checked before
  };
  for (int r : roots) visit(r, glm::mat4(1));
  return out;
}

// KHR_mesh_quantization (what gltfpack writes by default) allows integer positions, normals and
// texture coordinates; without it only the core types are legal.
bool quantized(const tinygltf::Model& m) {
  return std::find(m.extensionsUsed.begin(), m.extensionsUsed.end(), "KHR_mesh_quantization") != m.extensionsUsed.end();
}

// TANGENT, TEXCOORD_1 and COLOR_0, where the primitive has them; each must have one element a vertex.
void readExtraAttributes(const tinygltf::Model& m, const tinygltf::Primitive& prim, const std::string& where,
                         bool ownNormals, Problems& p, MeshData& mesh) {
  constexpr int kF = TINYGLTF_COMPONENT_TYPE_FLOAT, kB = TINYGLTF_COMPONENT_TYPE_BYTE,
                kUB = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, kS = TINYGLTF_COMPONENT_TYPE_SHORT,
                kUS = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
  const bool q = quantized(m);
  const std::size_t n = mesh.positions.size();
  // Reads attribute `name` with `components` per vertex; empty when absent or wrong.
  auto read = [&](const char* name, int components, const std::vector<int>& types) {
    const auto it = prim.attributes.find(name);
    if (it == prim.attributes.end()) return std::vector<float>{};
    std::vector<float> v = gltf::readFloats(m, it->second, components, where + " " + name, p, types);
    if (!v.empty() && v.size() != n * static_cast<std::size_t>(components)) {
      p.add(where, fmt::format("{} and POSITION counts differ", name));
      v.clear();
    }
    return v;
  };
  // TANGENT (xyz, w = handedness) only beside the file's own normals, which it was made for.
  if (ownNormals) {
    const std::vector<float> t = read("TANGENT", 4, q ? std::vector<int>{kF, kB, kS} : std::vector<int>{kF});
    for (std::size_t i = 0; i + 3 < t.size(); i += 4) mesh.tangents.push_back({t[i], t[i + 1], t[i + 2], t[i + 3]});
  }
  const std::vector<float> uv1 = read("TEXCOORD_1", 2, q ? std::vector<int>{kF, kB, kUB, kS, kUS} : std::vector<int>{kF, kUB, kUS});
  for (std::size_t i = 0; i + 1 < uv1.size(); i += 2) mesh.uvs1.push_back({uv1[i], 1.0f - uv1[i + 1]});  // v flipped, as TEXCOORD_0
  // COLOR_0: VEC3 or VEC4 (alpha 1 when absent), float or normalized unsigned bytes or shorts.
  if (const auto it = prim.attributes.find("COLOR_0"); it != prim.attributes.end()) {
    const auto accessor = static_cast<std::size_t>(it->second);  // readFloats reports a bad index
    const int components = accessor < m.accessors.size() && m.accessors[accessor].type == TINYGLTF_TYPE_VEC3 ? 3 : 4;
    const std::vector<float> c = read("COLOR_0", components, {kF, kUB, kUS});
    for (std::size_t i = 0; i + components - 1 < c.size(); i += components) {
      mesh.colors.push_back({c[i], c[i + 1], c[i + 2], components == 4 ? c[i + 3] : 1.0f});
    }
  }
}

MeshData primitiveMesh(const tinygltf::Model& m, const tinygltf::Primitive& prim, const std::string& where, Problems& p) {
  MeshData mesh;
  constexpr int kF = TINYGLTF_COMPONENT_TYPE_FLOAT, kB = TINYGLTF_COMPONENT_TYPE_BYTE,
                kUB = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, kS = TINYGLTF_COMPONENT_TYPE_SHORT,
                kUS = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
  const bool q = quantized(m);
  const std::vector<int> positionTypes = q ? std::vector<int>{kF, kB, kUB, kS, kUS} : std::vector<int>{kF};
  const std::vector<int> normalTypes = q ? std::vector<int>{kF, kB, kS} : std::vector<int>{kF};
  const std::vector<int> uvTypes = q ? std::vector<int>{kF, kB, kUB, kS, kUS} : std::vector<int>{kF, kUB, kUS};
  const auto position = prim.attributes.find("POSITION");
  if (position == prim.attributes.end()) {
    p.add(where, "has no POSITION");
    return mesh;
  }
  const std::vector<float> pos = gltf::readFloats(m, position->second, 3, where + " POSITION", p, positionTypes);
  const std::size_t n = pos.size() / 3;
  if (n == 0) return mesh;  // reported (or empty): nothing to build
  for (std::size_t i = 0; i < n; ++i) mesh.positions.push_back({pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]});
  std::vector<float> normals, uvs;
  if (const auto it = prim.attributes.find("NORMAL"); it != prim.attributes.end()) {
    normals = gltf::readFloats(m, it->second, 3, where + " NORMAL", p, normalTypes);
  }
  if (const auto it = prim.attributes.find("TEXCOORD_0"); it != prim.attributes.end()) {
    uvs = gltf::readFloats(m, it->second, 2, where + " TEXCOORD_0", p, uvTypes);
  }
  if (!normals.empty() && normals.size() != pos.size()) p.add(where, "NORMAL and POSITION counts differ"), normals.clear();
  if (!uvs.empty() && uvs.size() / 2 != n) p.add(where, "TEXCOORD_0 and POSITION counts differ"), uvs.clear();
  for (std::size_t i = 0; i < n; ++i) {
    mesh.normals.push_back(normals.empty() ? glm::vec3(0) : glm::vec3(normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]));
    // glTF's v = 0 is the image's top; lightpack's (OpenGL's) is its bottom.
    mesh.uvs.push_back(uvs.empty() ? glm::vec2(0) : glm::vec2(uvs[2 * i], 1.0f - uvs[2 * i + 1]));
  }
  if (prim.indices >= 0) {
    mesh.indices = gltf::readIndices(m, prim.indices, n, where + " indices", p);
  } else {
    if (n % 3 != 0) p.add(where, fmt::format("has {} vertices and no indices: not whole triangles", n));
    for (std::uint32_t i = 0; i + 2 < n; i += 3) mesh.indices.insert(mesh.indices.end(), {i, i + 1, i + 2});
  }
  bool normalsUsable = !normals.empty();
  for (glm::vec3& v : mesh.normals) {
    const float len = glm::length(v);
    if (len > 0) v /= len; else normalsUsable = false;
  }
  if (!normalsUsable) generateSmoothNormals(mesh);
  readExtraAttributes(m, prim, where, normalsUsable, p, mesh);
  mesh.closed = isClosed(mesh);
  return mesh;
}

// Appends `part`, transformed by `world`, to `into`. Tangents are kept where any part has them
// (zero where a part has none: the shader then derives them per pixel).
// Appends a part's optional per-vertex values (`from`, empty or one per vertex) to `to`, padding
// with `fallback` so that `to` stays empty or one per vertex of the merged mesh.
template <class T>
void appendOptional(std::vector<T>& to, const std::vector<T>& from, std::size_t before, std::size_t added, T fallback) {
  if (from.empty() && to.empty()) return;
  to.resize(before, fallback);
  if (from.empty()) to.resize(before + added, fallback);
  else to.insert(to.end(), from.begin(), from.end());
}

void appendTransformed(MeshData& into, const MeshData& part, const glm::mat4& world) {
  const auto base = static_cast<std::uint32_t>(into.positions.size());
  appendOptional(into.uvs1, part.uvs1, base, part.positions.size(), glm::vec2(0));
  appendOptional(into.colors, part.colors, base, part.positions.size(), glm::vec4(1));
  const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(world)));
  const bool flip = glm::determinant(glm::mat3(world)) < 0;  // mirrored: keep triangles facing out
  if (!part.tangents.empty() && into.tangents.size() < into.positions.size()) into.tangents.resize(into.positions.size());
  for (std::size_t i = 0; i < part.positions.size(); ++i) {
    into.positions.push_back(glm::vec3(world * glm::vec4(part.positions[i], 1)));
    into.normals.push_back(glm::normalize(normalMatrix * part.normals[i]));
    into.uvs.push_back(part.uvs[i]);
    if (!part.tangents.empty()) {
      const glm::vec4 t = part.tangents[i];
      into.tangents.push_back(glm::vec4(glm::mat3(world) * glm::vec3(t), flip ? -t.w : t.w));
    } else if (!into.tangents.empty()) {
      into.tangents.emplace_back(0);
    }
  }
  for (std::size_t t = 0; t + 2 < part.indices.size(); t += 3) {
    into.indices.push_back(base + part.indices[t]);
    into.indices.push_back(base + part.indices[t + (flip ? 2 : 1)]);
    into.indices.push_back(base + part.indices[t + (flip ? 1 : 2)]);
  }
}

}  // namespace

LoadedScene loadGltf(const fs::path& path, ShadingModel shading, PhaseTimes* timings) {
  const std::string ext = lowercaseExtension(path);
  std::vector<unsigned char> bytes;
  {
    const PhaseTimer timer(timings, "read and parse");
    bytes = gltf::readFile(path, path.string());
  }
  return loadGltfFromMemory(bytes, ext == ".glb", path.parent_path(), path.string(), shading, timings);
}

namespace {

// lightpack's own `extras.lightpack` object on a glTF object (what a lightpack export kept that
// glTF cannot say), or nullptr.
const gltf::Json* lightpackExtras(const gltf::Json& object) {
  if (!object.is_object()) return nullptr;
  const auto extras = object.find("extras");
  if (extras == object.end() || !extras->is_object()) return nullptr;
  const auto own = extras->find("lightpack");
  return own != extras->end() && own->is_object() ? &*own : nullptr;
}

// element[index] of an array member of `object`, or a null JSON value.
const gltf::Json& element(const gltf::Json& object, const char* key, std::size_t index) {
  static const gltf::Json none;
  if (!object.is_object() || !object.contains(key) || !object[key].is_array() || index >= object[key].size()) return none;
  return object[key][index];
}

// The texture arrays being filled: colour (sRGB) and data (linear); each image gets one layer
// per array it is used in. Images keep the name "#image<i>" and their encoded bytes, for export.
struct ImportedTextures {
  std::vector<TextureData> color, data;
  std::map<int, int> colorLayerOfImage, dataLayerOfImage;
  const std::map<int, std::vector<unsigned char>>* encoded = nullptr;
};

// The layer that holds texture `info`'s image in the colour or data array, adding it the first
// time; `fallback` when the material has no such texture or it names no image. `name` receives
// the image's name ("#image3").
int layerFor(const tinygltf::Model& m, int textureIndex, bool color, int fallback, const std::string& where,
             ImportedTextures& t, LoadedScene& out, Problems& p, std::string& name) {
  if (textureIndex < 0) return fallback;
  const int source = gltf::textureSource(m, textureIndex);
  if (source < 0 || source >= static_cast<int>(m.images.size())) {
    p.add(where, "names no image");
    return fallback;
  }
  name = fmt::format("#image{}", source);
  if (const auto it = t.encoded->find(source); it != t.encoded->end()) out.assets.embeddedImages[name] = it->second;
  std::map<int, int>& layerOfImage = color ? t.colorLayerOfImage : t.dataLayerOfImage;
  std::vector<TextureData>& list = color ? t.color : t.data;
  if (const auto it = layerOfImage.find(source); it != layerOfImage.end()) return it->second;
  const tinygltf::Image& image = m.images[static_cast<std::size_t>(source)];
  if (image.image.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
    p.add(fmt::format("images[{}]", source), "was not decoded to RGBA8");
    return fallback;
  }
  list.push_back({image.width, image.height, image.image});
  return layerOfImage[source] = static_cast<int>(list.size());
}

// glTF's metallic-roughness material onto the lecture's Blinn-Phong (the mapping of
// docs/scene-format.md#gltf, for --shading blinn-phong).
Material blinnPhongFromGltf(glm::vec3 base, float metallic, float roughness) {
  Material material;
  material.baseColor = base * (1 - metallic);
  material.specularColor = glm::vec3(0.04f * (1 - metallic)) + base * metallic;
  const float r4 = roughness * roughness * roughness * roughness;
  material.shininess = r4 > 0 ? std::clamp(2 / r4 - 2, 1.0f, kMaxGltfShininess) : kMaxGltfShininess;
  return material;
}

glm::vec3 vec3Of(const std::vector<double>& v, glm::vec3 fallback) {
  return v.size() >= 3 ? glm::vec3(v[0], v[1], v[2]) : fallback;
}

// The material's factors: glTF's exactly, or mapped onto Blinn-Phong. KHR_materials_unlit asks for
// the base colour alone whatever the shading (its other factors are fallbacks for viewers
// without the extension: the extension's "Extending Materials").
Material materialFactors(const tinygltf::Material& g, ShadingModel shading) {
  const tinygltf::PbrMetallicRoughness& pbr = g.pbrMetallicRoughness;
  const glm::vec3 base = vec3Of(pbr.baseColorFactor, glm::vec3(1));
  if (g.extensions.contains("KHR_materials_unlit")) {
    Material unlit;
    unlit.model = ShadingModel::Unlit;
    unlit.baseColor = base;
    return unlit;
  }
  const float metallic = std::clamp(static_cast<float>(pbr.metallicFactor), 0.0f, 1.0f);
  const float roughness = std::clamp(static_cast<float>(pbr.roughnessFactor), 0.0f, 1.0f);
  if (shading == ShadingModel::BlinnPhong) return blinnPhongFromGltf(base, metallic, roughness);
  Material material = lightpack::pbr(base, metallic, roughness);
  material.emissive = vec3Of(g.emissiveFactor, glm::vec3(0));
  material.normalScale = static_cast<float>(g.normalTexture.scale);
  material.occlusionStrength = std::clamp(static_cast<float>(g.occlusionTexture.strength), 0.0f, 1.0f);
  return material;
}

TextureWrap wrapFromGl(int wrap) {
  if (wrap == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE) return TextureWrap::ClampToEdge;
  if (wrap == TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT) return TextureWrap::MirroredRepeat;
  return TextureWrap::Repeat;
}

TextureFilter filterFromGl(int filter, TextureFilter fallback) {
  switch (filter) {
    case TINYGLTF_TEXTURE_FILTER_NEAREST: return TextureFilter::Nearest;
    case TINYGLTF_TEXTURE_FILTER_LINEAR: return TextureFilter::Linear;
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST: return TextureFilter::NearestMipmapNearest;
    case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST: return TextureFilter::LinearMipmapNearest;
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR: return TextureFilter::NearestMipmapLinear;
    case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR: return TextureFilter::LinearMipmapLinear;
    default: return fallback;  // undefined: the viewer chooses (glTF §3.8.4); lightpack's defaults
  }
}

// The number at `key` of `o` as a double (checked before any cast: an int cast of 1e30 is
// undefined), `fallback` where there is none; one of another type is named at `at`.KEY.
double numberAt(const gltf::Json& o, const char* key, double fallback, const std::string& at, Problems& p) {
  if (!o.contains(key)) return fallback;
  if (o[key].is_number()) return o[key].get<double>();
  p.add(at + "." + key, "must be a number");
  return fallback;
}

// `d` as a float, ±inf beyond its range (a plain cast of 1e300 is undefined); the checks that
// follow name a non-finite value.
float floatOf(double d) {
  constexpr double kMax = std::numeric_limits<float>::max();
  return d > kMax ? std::numeric_limits<float>::infinity() : d < -kMax ? -std::numeric_limits<float>::infinity()
                                                                        : static_cast<float>(d);
}

// How a textureInfo is sampled: its texture's sampler, its texCoord and KHR_texture_transform
// (whose texCoord wins). `info` is the textureInfo's JSON ({"index": …, "texCoord": …, …}).
TextureMapping mappingFor(const tinygltf::Model& m, const gltf::Json& info, const std::string& where, LoadedScene& out,
                          Problems& p) {
  TextureMapping mapping;
  const int texture = info.value("index", -1);
  if (texture >= 0 && texture < static_cast<int>(m.textures.size())) {
    const int sampler = m.textures[static_cast<std::size_t>(texture)].sampler;
    if (sampler >= 0 && sampler < static_cast<int>(m.samplers.size())) {
      const tinygltf::Sampler& s = m.samplers[static_cast<std::size_t>(sampler)];
      mapping.wrapS = wrapFromGl(s.wrapS);
      mapping.wrapT = wrapFromGl(s.wrapT);
      mapping.magFilter = filterFromGl(s.magFilter, mapping.magFilter);
      mapping.minFilter = filterFromGl(s.minFilter, mapping.minFilter);
    }
  }
  double texCoord = numberAt(info, "texCoord", 0, where, p);
  const gltf::Json none;
  const gltf::Json& ext = info.contains("extensions") ? info["extensions"] : none;
  if (ext.is_object() && ext.contains("KHR_texture_transform") && ext["KHR_texture_transform"].is_object()) {
    const gltf::Json& t = ext["KHR_texture_transform"];
    auto vec2 = [&](const char* key, glm::vec2 fallback) {
      const gltf::Json& v = t.contains(key) ? t[key] : none;
      return v.is_array() && v.size() == 2 && v[0].is_number() && v[1].is_number() ? glm::vec2(v[0].get<float>(), v[1].get<float>())
                                                                                   : fallback;
    };
    mapping.offset = vec2("offset", mapping.offset);
    mapping.scale = vec2("scale", mapping.scale);
    const std::string at = where + ".extensions.KHR_texture_transform";
    mapping.rotation = glm::degrees(floatOf(numberAt(t, "rotation", 0, at, p)));
    texCoord = numberAt(t, "texCoord", texCoord, at, p);
  }
  if (texCoord == 0 || texCoord == 1) {
    mapping.texCoord = static_cast<int>(texCoord);
  } else {
    out.warnings.push_back(fmt::format("{}: {} uses TEXCOORD_{:g}; lightpack reads TEXCOORD_0 and TEXCOORD_1 only, "
                                       "and samples TEXCOORD_0 instead", p.file(), where, texCoord));
  }
  return mapping;
}

// Alpha (baseColorFactor's fourth component, alphaMode, alphaCutoff), doubleSided and
// KHR_materials_emissive_strength.
void coverageFromGltf(const tinygltf::Material& g, const gltf::Json& json, Material& material) {
  const std::vector<double>& base = g.pbrMetallicRoughness.baseColorFactor;
  material.alpha = base.size() >= 4 ? std::clamp(static_cast<float>(base[3]), 0.0f, 1.0f) : 1.0f;
  material.alphaMode = g.alphaMode == "MASK" ? AlphaMode::Mask : g.alphaMode == "BLEND" ? AlphaMode::Blend : AlphaMode::Opaque;
  material.alphaCutoff = std::max(0.0f, static_cast<float>(g.alphaCutoff));
  material.doubleSided = g.doubleSided;
  const gltf::Json& strength = gltf::extensionOf(json, "KHR_materials_emissive_strength");
  const gltf::Json factor = strength.is_object() ? strength.value("emissiveStrength", gltf::Json(1.0)) : gltf::Json(1.0);
  material.emissive *= std::max(0.0f, factor.is_number() ? factor.get<float>() : 1.0f);  // (a wrong type: as absent)
}

// What an extension's reader fills: the material and its layers, from the model's textures.
struct ExtensionTarget {
  const tinygltf::Model& model;
  ImportedTextures& textures;
  SceneMaterial& material;
  MaterialLayers& layers;
  LoadedScene& out;
  Problems& p;
};

// An extension's texture (tinygltf reads no extension's textureInfo): its index checked, its
// image a layer of its array, its sampler and transform the slot's mapping; for a normal map its
// scale too.
void extensionTexture(const gltf::Json& extension, const char* key, const std::string& at, TextureSlot which, ExtensionTarget& x) {
  if (!extension.contains(key)) return;
  const std::string where = at + "." + key;
  const gltf::Json& info = extension[key];
  if (!info.is_object()) {
    x.p.add(where, "must be a textureInfo object ({\"index\": …})");
    return;
  }
  if (!info.contains("index")) {
    x.p.add(where + ".index", "is missing: a textureInfo names its texture");
    return;
  }
  const double index = numberAt(info, "index", -1, where, x.p);
  if (!info["index"].is_number()) return;  // named by numberAt
  if (!(index >= 0 && index == std::floor(index) && index < static_cast<double>(x.model.textures.size()))) {
    x.p.add(where + ".index", fmt::format("{:g} names no texture (the file has {})", index, x.model.textures.size()));
    return;
  }
  std::string& name = *texturePaths(x.material)[static_cast<std::size_t>(which)].second;
  const int fallback = which == TextureSlot::ClearcoatNormal ? -1 : 0;
  x.layers.of(which) = layerFor(x.model, static_cast<int>(index), isColorSlot(which), fallback, where, x.textures, x.out, x.p, name);
  x.material.mapping(which) = mappingFor(x.model, info, where, x.out, x.p);
  if (which == TextureSlot::ClearcoatNormal) {
    x.material.material.clearcoatNormalScale = floatOf(numberAt(info, "scale", 1, where, x.p));
  }
}

// KHR_materials_ior's ior.
void iorFromGltf(const gltf::Json& ior, const std::string& at, ExtensionTarget& x) {
  x.material.material.ior = floatOf(numberAt(ior, "ior", x.material.material.ior, at, x.p));
}

// KHR_materials_specular's factors and textures.
void specularFromGltf(const gltf::Json& specular, const std::string& at, ExtensionTarget& x) {
  Material& material = x.material.material;
  material.specularWeight = floatOf(numberAt(specular, "specularFactor", material.specularWeight, at, x.p));
  if (specular.contains("specularColorFactor")) {
    const gltf::Json& c = specular["specularColorFactor"];
    if (c.is_array() && c.size() == 3 && std::all_of(c.begin(), c.end(), [](const gltf::Json& v) { return v.is_number(); })) {
      material.specularTint = glm::vec3(floatOf(c[0].get<double>()), floatOf(c[1].get<double>()), floatOf(c[2].get<double>()));
    } else {
      x.p.add(at + ".specularColorFactor", "must be 3 numbers");
    }
  }
  extensionTexture(specular, "specularTexture", at, TextureSlot::Specular, x);
  extensionTexture(specular, "specularColorTexture", at, TextureSlot::SpecularColor, x);
}

// KHR_materials_clearcoat's factors and textures.
void clearcoatFromGltf(const gltf::Json& coat, const std::string& at, ExtensionTarget& x) {
  Material& material = x.material.material;
  material.clearcoat = floatOf(numberAt(coat, "clearcoatFactor", material.clearcoat, at, x.p));
  material.clearcoatRoughness = floatOf(numberAt(coat, "clearcoatRoughnessFactor", material.clearcoatRoughness, at, x.p));
  extensionTexture(coat, "clearcoatTexture", at, TextureSlot::Clearcoat, x);
  extensionTexture(coat, "clearcoatRoughnessTexture", at, TextureSlot::ClearcoatRoughness, x);
  extensionTexture(coat, "clearcoatNormalTexture", at, TextureSlot::ClearcoatNormal, x);
}

// The material extensions lightpack reads (docs/scene-format.md#gltf), each checked as the scene
// format checks it: a problem of the Material's field is named at the extension's key.
void extensionsFromGltf(const gltf::Json& json, const std::string& where, ExtensionTarget& x) {
  if (!json.contains("extensions") || !json["extensions"].is_object()) return;
  const gltf::Json& ext = json["extensions"];
  auto read = [&](const char* name, void (*reader)(const gltf::Json&, const std::string&, ExtensionTarget&)) {
    if (ext.contains(name) && ext[name].is_object()) reader(ext[name], where + ".extensions." + name, x);
  };
  read("KHR_materials_ior", iorFromGltf);
  read("KHR_materials_specular", specularFromGltf);
  read("KHR_materials_clearcoat", clearcoatFromGltf);
  // The Material's field → where the file says it.
  constexpr std::pair<const char*, const char*> kKeys[] = {
      {"ior", "KHR_materials_ior.ior"},
      {"specularWeight", "KHR_materials_specular.specularFactor"},
      {"specularColor", "KHR_materials_specular.specularColorFactor"},
      {"clearcoat", "KHR_materials_clearcoat.clearcoatFactor"},
      {"clearcoatRoughness", "KHR_materials_clearcoat.clearcoatRoughnessFactor"},
      {"clearcoatNormalScale", "KHR_materials_clearcoat.clearcoatNormalTexture.scale"}};
  for (const Problem& problem : validate(x.material.material)) {
    for (const auto& [field, key] : kKeys) {
      if (problem.field == field) x.p.add(where + ".extensions." + key, problem.detail);
    }
  }
}

// One material, exactly: every factor, and every texture as a layer of its array. A material
// lightpack wrote as Blinn-Phong comes back from its extras.
void importMaterial(const gltf::LoadedModel& loaded, std::size_t i, const std::string& sceneName, ShadingModel shading,
                    ImportedTextures& t, LoadedScene& out, Problems& p) {
  const tinygltf::Model& m = loaded.model;
  const tinygltf::Material& g = m.materials[i];
  const tinygltf::PbrMetallicRoughness& pbr = g.pbrMetallicRoughness;
  const std::string where = fmt::format("materials[{}]", i);
  SceneMaterial material{.material = materialFactors(g, shading)};
  const gltf::Json& json = element(loaded.json, "materials", i);
  coverageFromGltf(g, json, material.material);
  MaterialLayers layers;
  // The slot's layer and, where it has a texture, how it is sampled. `path` is the textureInfo's
  // place in the material's JSON ("pbrMetallicRoughness", "baseColorTexture").
  auto slot = [&](const auto& info, bool color, int fallback, TextureSlot which, std::string& name) {
    const std::string key = texturePaths(material)[static_cast<std::size_t>(which)].first;
    const bool inPbr = which == TextureSlot::BaseColor || which == TextureSlot::MetallicRoughness;
    const std::string gltfKey = which == TextureSlot::BaseColor ? "baseColorTexture"
                                : which == TextureSlot::MetallicRoughness ? "metallicRoughnessTexture" : key;
    const std::string at = where + (inPbr ? ".pbrMetallicRoughness." : ".") + gltfKey;
    const int layer = layerFor(m, info.index, color, fallback, at, t, out, p, name);
    const gltf::Json none;
    const gltf::Json& parent = inPbr ? (json.contains("pbrMetallicRoughness") ? json["pbrMetallicRoughness"] : none) : json;
    if (info.index >= 0 && parent.is_object() && parent.contains(gltfKey)) {
      material.mapping(which) = mappingFor(m, parent[gltfKey], at, out, p);
    }
    return layer;
  };
  layers.baseColor = slot(pbr.baseColorTexture, true, 0, TextureSlot::BaseColor, material.texture);
  if (const gltf::Json* extras = lightpackExtras(json)) {
    JsonFields fields(p.file());
    const auto mapping = material.mapping(TextureSlot::BaseColor);
    material = SceneMaterial{.texture = material.texture};  // the extras hold the whole material
    material.mapping(TextureSlot::BaseColor) = mapping;
    scene_json::readMaterial(fields, *extras, where + ".extras.lightpack", material);
    p.addAll(fields.problems());
  } else if (material.material.model == ShadingModel::Pbr) {
    ExtensionTarget target{m, t, material, layers, out, p};
    extensionsFromGltf(json, where, target);
    layers.metallicRoughness = slot(pbr.metallicRoughnessTexture, false, 0, TextureSlot::MetallicRoughness,
                                    material.metallicRoughnessTexture);
    layers.normal = slot(g.normalTexture, false, -1, TextureSlot::Normal, material.normalTexture);
    layers.occlusion = slot(g.occlusionTexture, false, 0, TextureSlot::Occlusion, material.occlusionTexture);
    layers.emissive = slot(g.emissiveTexture, true, 0, TextureSlot::Emissive, material.emissiveTexture);
  }
  if (!lightpackExtras(json)) {
    material.keptExtensions =
        gltf::keepMaterialExtensions(m, json, p.file(), where, loaded.encodedImages, out.assets.embeddedImages, out.warnings);
  }
  out.scene.materials[sceneName] = material;
  out.assets.materialLayers[sceneName] = layers;
}

// The scene's name of each glTF material: its own name, so that a convert keeps it, unless it
// has none or shares it with another ("#material3" then, its index).
std::vector<std::string> materialKeys(const tinygltf::Model& m) {
  std::map<std::string, int> uses;
  for (const tinygltf::Material& g : m.materials) ++uses[g.name];
  std::vector<std::string> keys;
  for (std::size_t i = 0; i < m.materials.size(); ++i) {
    const std::string& name = m.materials[i].name;
    const bool own = !name.empty() && uses[name] == 1 && name.front() != '#';
    keys.push_back(own ? name : fmt::format("#material{}", i));
  }
  return keys;
}

// The world-space bounds of everything imported so far, for a default camera.
struct Bounds {
  glm::vec3 lo{std::numeric_limits<float>::max()}, hi{-std::numeric_limits<float>::max()};
  void add(const MeshData& mesh, const glm::mat4& world) {
    for (const glm::vec3& pos : mesh.positions) {
      const glm::vec3 w = glm::vec3(world * glm::vec4(pos, 1));
      lo = glm::min(lo, w);
      hi = glm::max(hi, w);
    }
  }
};

// An object per triangle primitive of the node's mesh (primitives are loaded once, by key).
void importMesh(const gltf::LoadedModel& loaded, const Visit& v, const std::string& name, const std::vector<std::string>& materials,
                LoadedScene& out, Bounds& bounds, Problems& p) {
  const tinygltf::Model& m = loaded.model;
  const tinygltf::Node& node = m.nodes[static_cast<std::size_t>(v.node)];
  if (node.mesh >= static_cast<int>(m.meshes.size())) {
    p.add(fmt::format("nodes[{}].mesh", v.node), "is not a mesh index");
    return;
  }
  const tinygltf::Mesh& mesh = m.meshes[static_cast<std::size_t>(node.mesh)];
  for (std::size_t k = 0; k < mesh.primitives.size(); ++k) {
    const tinygltf::Primitive& prim = mesh.primitives[k];
    const std::string key = fmt::format("#mesh{}.{}", node.mesh, k);
    const std::string primWhere = fmt::format("meshes[{}].primitives[{}]", node.mesh, k);
    if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1) {
      out.warnings.push_back(fmt::format("{}: {} has mode {}; only triangles are drawn", name, primWhere, prim.mode));
      continue;
    }
    const bool firstUse = !out.assets.meshes.contains(key);  // a mesh's problems are said once, not per node
    if (firstUse) {
      MeshData data = primitiveMesh(m, prim, primWhere, p);
      if (data.indices.empty()) continue;
      out.assets.meshes[key] = std::move(data);
    }
    SceneObject object;
    object.mesh = key;
    object.name = node.name;
    if (prim.material >= 0 && prim.material < static_cast<int>(m.materials.size())) {
      object.material = materials[static_cast<std::size_t>(prim.material)];
    } else if (prim.material >= 0) {
      p.add(primWhere + ".material", "is not a material index");
    }
    object.matrix = v.world;
    if (!out.scene.materialVariants.empty()) {
      Problems again(p.file());
      object.variantMaterials = gltf::importVariantMaterials(loaded.json, node.mesh, k, materials,
                                                             out.scene.materialVariants.size(), firstUse ? p : again);
    }
    out.scene.objects.push_back(object);
    bounds.add(out.assets.meshes[key], v.world);
  }
}

// The node's camera: it looks down its own -Z with +Y up (glTF §3.10); its problems go to `p`.
void importCamera(const tinygltf::Model& m, const Visit& v, Camera& cam, Problems& p) {
  const int index = m.nodes[static_cast<std::size_t>(v.node)].camera;
  const tinygltf::Camera& c = m.cameras[static_cast<std::size_t>(index)];
  cam.name = c.name;
  cam.position = glm::vec3(v.world[3]);
  cam.target = cam.position + glm::normalize(glm::mat3(v.world) * glm::vec3(0, 0, -1));
  cam.up = glm::normalize(glm::mat3(v.world) * glm::vec3(0, 1, 0));
  if (c.type == "orthographic") {
    cam.type = Camera::Type::Orthographic;
    cam.height = static_cast<float>(2 * c.orthographic.ymag);  // ymag is half the view height
    cam.near = static_cast<float>(c.orthographic.znear);
    cam.far = static_cast<float>(c.orthographic.zfar);
  } else {
    cam.type = Camera::Type::Perspective;
    cam.fovY = static_cast<float>(c.perspective.yfov * 180 / M_PI);
    cam.near = static_cast<float>(c.perspective.znear);
    cam.far = c.perspective.zfar > 0 ? static_cast<float>(c.perspective.zfar) : cam.near * 1e5f;  // 0: infinite
  }
  for (const Problem& problem : validate(cam)) p.add(fmt::format("cameras[{}]", index), problem.field + " " + problem.detail);
}

// The first camera is the scene's, and its problems are the file's; a later one with a problem
// is left out with a warning (a file's unused camera does not stop it from loading).
void importCameras(const tinygltf::Model& m, const Visit& v, LoadedScene& out, bool& haveCamera, Problems& p) {
  if (!haveCamera) {
    importCamera(m, v, out.scene.camera, p);
    out.scene.cameras.push_back(out.scene.camera);
    haveCamera = true;
    return;
  }
  Problems own(p.file());
  Camera camera;
  importCamera(m, v, camera, own);
  if (own.empty()) {
    out.scene.cameras.push_back(camera);
  } else {
    out.warnings.push_back(fmt::format("{} (left out: only the first camera must be valid)", own.all().front()));
  }
}

// A glTF camera has a direction, not a target: lightpack's target (what a turntable turns
// about) is the point on its view axis nearest the bounds' centre, or 1 ahead when that is behind.
void aimAtBounds(Scene& scene, const Bounds& bounds) {
  if (bounds.lo.x > bounds.hi.x) return;  // nothing drawn
  const glm::vec3 centre = (bounds.lo + bounds.hi) * 0.5f;
  for (Camera& camera : scene.cameras) {
    const glm::vec3 forward = glm::normalize(camera.target - camera.position);
    const float along = glm::dot(centre - camera.position, forward);
    if (along > 1) camera.target = camera.position + forward * along;
  }
  if (!scene.cameras.empty()) scene.camera = scene.cameras.front();
}

// A light as KHR_lights_punctual defines it, and what a lightpack export kept in its extras.
struct ImportedLight {
  Light light;
  std::string where;
  bool lecture = false;  // the extras give the lecture's attenuation
};

// The node's KHR_lights_punctual light (docs/scene-format.md#gltf); a light lightpack exported
// from a scene with the lecture's falloff gets its attenuation, intensity and hard edge back.
// A shadow asked for on the light's node: extras.lightpack.shadow, or extras.shadow (what a
// custom property "shadow" on a Blender light becomes), in the scene format's forms.
void importNodeShadow(const gltf::LoadedModel& loaded, int nodeIndex, Light& light, Problems& p) {
  const gltf::Json& node = element(loaded.json, "nodes", static_cast<std::size_t>(nodeIndex));
  const std::string at = fmt::format("nodes[{}].extras", nodeIndex);
  JsonFields fields(p.file());
  if (const gltf::Json* own = lightpackExtras(node)) scene_json::readShadow(fields, *own, at + ".lightpack", light.shadow);
  else if (node.contains("extras") && node["extras"].is_object()) scene_json::readShadow(fields, node["extras"], at, light.shadow);
  p.addAll(fields.problems());
}

void importLight(const gltf::LoadedModel& loaded, const Visit& v, std::vector<ImportedLight>& lights, Problems& p) {
  const tinygltf::Model& m = loaded.model;
  const std::string node = fmt::format("nodes[{}]", v.node);
  // From the file's own JSON, as a double: tinygltf's value has been through an int already (2^32
  // arrives as 0), and its GetNumberAsInt casts without a range check (undefined past INT_MAX).
  const gltf::Json& raw = element(loaded.json, "nodes", static_cast<std::size_t>(v.node));
  const gltf::Json* ext = raw.contains("extensions") && raw["extensions"].is_object() && raw["extensions"].contains("KHR_lights_punctual")
                              ? &raw["extensions"]["KHR_lights_punctual"] : nullptr;
  const double number = ext && ext->is_object() && ext->contains("light") && (*ext)["light"].is_number()
                            ? (*ext)["light"].get<double>() : -1.0;
  if (!(number >= 0.0 && number < static_cast<double>(m.lights.size())) || number != std::floor(number)) {
    p.add(node + ".extensions.KHR_lights_punctual.light", "is not a light index");
    return;
  }
  const int index = static_cast<int>(number);
  const tinygltf::Light& gl = m.lights[static_cast<std::size_t>(index)];
  const glm::vec3 position = glm::vec3(v.world[3]);
  const glm::vec3 direction = glm::normalize(glm::mat3(v.world) * glm::vec3(0, 0, -1));
  ImportedLight out;
  out.where = fmt::format("extensions.KHR_lights_punctual.lights[{}] (on {})", index, node);
  Light& light = out.light;
  if (gl.type == "directional") light = Light::directional(direction);
  else if (gl.type == "spot") light = Light::spot(position, direction);
  else light = Light::point(position);
  if (gl.color.size() == 3) light.color = glm::vec3(gl.color[0], gl.color[1], gl.color[2]);
  light.name = gl.name;
  light.intensity = static_cast<float>(gl.intensity);
  if (light.isPositional() && gl.range > 0) light.range = static_cast<float>(gl.range);
  if (light.type == LightType::Spot) {
    light.outerAngle = static_cast<float>(gl.spot.outerConeAngle * 180 / M_PI);
    light.innerAngle = static_cast<float>(gl.spot.innerConeAngle * 180 / M_PI);
  }
  const gltf::Json* lightsJson = nullptr;
  if (loaded.json.contains("extensions") && loaded.json["extensions"].contains("KHR_lights_punctual")) {
    lightsJson = &loaded.json["extensions"]["KHR_lights_punctual"];
  }
  if (const gltf::Json* extras = lightsJson ? lightpackExtras(element(*lightsJson, "lights", static_cast<std::size_t>(index))) : nullptr) {
    JsonFields fields(p.file());
    const std::string at = fmt::format("extensions.KHR_lights_punctual.lights[{}].extras.lightpack", index);
    if (extras->contains("attenuation")) {  // only a positional light has one (validation says so otherwise)
      glm::vec3 terms{0, 0, 1};
      fields.vec3(*extras, at, "attenuation", terms);
      light.attenuation = {terms.x, terms.y, terms.z};
    }
    fields.scalar(*extras, at, "intensity", light.intensity);
    fields.optional(*extras, at, "innerAngle", light.innerAngle, &JsonFields::readNumber);
    scene_json::readShadow(fields, *extras, at, light.shadow);
    out.lecture = extras->contains("attenuation");
    p.addAll(fields.problems());
  }
  importNodeShadow(loaded, v.node, light, p);
  lights.push_back(out);
}

// The lights, under the falloff their file implies: glTF's, unless lightpack exported them from
// a scene with the lecture's (their extras say so); then a light without extras (added in another
// tool) falls off as the inverse square law, the lecture's (0, 0, 1).
void addLights(std::vector<ImportedLight>& lights, Scene& scene, Problems& p, std::vector<std::string>& warnings) {
  const bool lecture = std::any_of(lights.begin(), lights.end(), [](const ImportedLight& l) { return l.lecture; });
  scene.lightFalloff = lecture ? LightFalloff::ConstantLinearQuadratic : LightFalloff::Gltf;
  for (ImportedLight& l : lights) {
    if (lecture && l.light.isPositional() && !l.lecture) l.light.attenuation = {0, 0, 1};
    for (const Problem& problem : validate(l.light, scene.lightFalloff)) p.add(l.where, problem.field + " " + problem.detail);
    // The scene reader's warning for a colour written 0-255 (the schema's range is [0, 1]). Its
    // angle warning does not apply: glTF's cone angles are radians, small ones are meant.
    for (const Problem& mistake : likelyMistakes(l.light)) {
      if (mistake.field == "color") warnings.push_back(fmt::format("{}: {} color {}", p.file(), l.where, mistake.detail));
    }
    scene.lights.push_back(l.light);
  }
}

// What a lightpack export kept of the scene: its ambient light, exposure, tone mapper and environment.
void importSceneExtras(const gltf::LoadedModel& loaded, Scene& scene, Problems& p) {
  const int s = loaded.model.defaultScene >= 0 ? loaded.model.defaultScene : 0;
  const gltf::Json* extras = lightpackExtras(element(loaded.json, "scenes", static_cast<std::size_t>(s)));
  if (!extras) return;
  JsonFields fields(p.file());
  const std::string at = fmt::format("scenes[{}].extras.lightpack", s);
  fields.vec3(*extras, at, "ambient", scene.ambient);
  const LightFalloff falloff = scene.lightFalloff;
  scene_json::readRendering(fields, *extras, at, scene);
  scene_json::readEnvironment(fields, *extras, at, scene);
  // Positional lights decide the falloff (addLights); a scene without them keeps the extras' one.
  if (std::any_of(scene.lights.begin(), scene.lights.end(), [](const Light& l) { return l.isPositional(); })) {
    scene.lightFalloff = falloff;
  }
  if (glm::any(glm::lessThan(scene.ambient, glm::vec3(0)))) fields.problem(at + ".ambient", "has a negative component");
  p.addAll(fields.problems());
}

// A camera for files without one, as glTF viewers frame a file (the Khronos sample renderer's
// fit to the extents): from +Z towards −Z at the bounds' centre, back far enough that the bounds'
// front face fills the view in its tighter direction, at 45° vertically and the default 16:9
// picture (docs/scene-format.md#gltf), with 5 % to spare.
void frameBounds(Scene& scene, const Bounds& bounds) {
  const bool empty = scene.objects.empty();
  const glm::vec3 center = empty ? glm::vec3(0) : (bounds.lo + bounds.hi) * 0.5f;
  const glm::vec3 half = empty ? glm::vec3(1) : glm::max((bounds.hi - bounds.lo) * 0.5f, glm::vec3(1e-3f));
  constexpr float kFovY = 45, kAspect = 16.0f / 9.0f, kMargin = 1.05f;
  const float tanY = std::tan(glm::radians(kFovY) / 2), tanX = tanY * kAspect;
  const float distance = half.z + kMargin * std::max(half.y / tanY, half.x / tanX);
  scene.camera.target = center;
  scene.camera.position = center + glm::vec3(0, 0, distance);
  scene.camera.fovY = kFovY;
  const float radius = glm::length(half);  // near and far hold the whole bounding sphere
  scene.camera.near = std::max(distance - radius, distance * 1e-3f) * 0.5f;
  scene.camera.far = (distance + radius) * 2;
}

}  // namespace

namespace {

// Each extension the file uses that lightpack does not read (and the file does not require), said
// once, after the materials: with whether convert writes it back (keepMaterialExtensions kept it).
void noteUnreadExtensions(const tinygltf::Model& m, LoadedScene& out, const std::string& file) {
  const std::set<std::string> kept = gltf::keptExtensionNames(out.scene.materials);
  for (const std::string& e : m.extensionsUsed) {
    const bool required = std::find(m.extensionsRequired.begin(), m.extensionsRequired.end(), e) != m.extensionsRequired.end();
    if (!gltf::readsExtension(e) && !required) {
      out.warnings.push_back(fmt::format("{}: extension {} is not supported: lightpack draws the file as if it were absent ({})", file,
                                         e, kept.contains(e) ? "convert writes it back unchanged" : "convert leaves it out"));
    }
  }
}

// What the file has that lightpack does not draw, each said once: extensions it does not read
// (an error where the file requires one), animations, skins, morph targets, sparse accessors.
void noteUnsupported(const tinygltf::Model& m, LoadedScene& out, Problems& p) {
  const std::string& file = p.file();
  for (const std::string& e : m.extensionsRequired) {
    const bool compressed = gltf::isCompressedMeshExtension(e);
    if (!gltf::readsExtension(e)) {
      p.add("extensionsRequired", fmt::format("\"{}\" is required, and lightpack cannot read it{}", e,
                                              compressed ? " (the web build decodes no compressed meshes: use the desktop tools)" : ""));
    }
  }
  if (!m.animations.empty()) {
    out.warnings.push_back(fmt::format("{}: {} not played: lightpack draws the scene as it stands, without them", file,
                                       m.animations.size() == 1 ? "1 animation is" : std::to_string(m.animations.size()) + " animations are"));
  }
  if (!m.skins.empty()) out.warnings.push_back(fmt::format("{}: skins are not applied: skinned meshes are drawn in their bind pose", file));
  const bool morphs = std::any_of(m.meshes.begin(), m.meshes.end(), [](const tinygltf::Mesh& mesh) {
    return std::any_of(mesh.primitives.begin(), mesh.primitives.end(), [](const tinygltf::Primitive& pr) { return !pr.targets.empty(); });
  });
  if (morphs) out.warnings.push_back(fmt::format("{}: morph targets are not applied: meshes are drawn in their base shape", file));
  for (std::size_t i = 0; i < m.accessors.size(); ++i) {
    if (m.accessors[i].sparse.isSparse) p.add(fmt::format("accessors[{}]", i), "is sparse, which lightpack does not read");
  }
}

}  // namespace

namespace {
LoadedScene importModel(const std::vector<unsigned char>& bytes, bool binary, const fs::path& baseDir,
                      const std::string& name, ShadingModel shading, PhaseTimes* timings) {
  gltf::LoadedModel loaded = gltf::loadModel(bytes, binary, baseDir, name, timings);
  std::optional<PhaseTimer> importing(std::in_place, timings, "import");
  const tinygltf::Model& m = loaded.model;
  Problems p(name);
  LoadedScene out;
  out.warnings = loaded.warnings;
  out.scene.baseDir = baseDir;
  noteUnsupported(m, out, p);
  ImportedTextures textures;
  textures.encoded = &loaded.encodedImages;
  const std::vector<std::string> materials = materialKeys(m);
  for (std::size_t i = 0; i < m.materials.size(); ++i) importMaterial(loaded, i, materials[i], shading, textures, out, p);
  noteUnreadExtensions(m, out, name);

  out.scene.materialVariants = gltf::importVariantNames(loaded.json, p);
  Bounds bounds;
  bool haveCamera = false;
  std::vector<ImportedLight> lights;
  for (const Visit& v : traverse(m)) {
    const tinygltf::Node& node = m.nodes[static_cast<std::size_t>(v.node)];
    if (node.mesh >= 0) importMesh(loaded, v, name, materials, out, bounds, p);
    if (node.camera >= 0 && node.camera < static_cast<int>(m.cameras.size())) importCameras(m, v, out, haveCamera, p);
    if (node.extensions.contains("KHR_lights_punctual")) importLight(loaded, v, lights, p);
  }
  addLights(lights, out.scene, p, out.warnings);
  importSceneExtras(loaded, out.scene, p);
  p.throwIfAny();
  addNormalMapTangents(out.scene, out.assets);
  if (!haveCamera) frameBounds(out.scene, bounds);
  aimAtBounds(out.scene, bounds);
  importing.reset();
  const PhaseTimer building(timings, "build texture arrays");
  out.assets.colorTextures = buildTextureArray(textures.color);
  out.assets.dataTextures = buildTextureArray(textures.data, /*srgb=*/false);
  return out;
}
}  // namespace

LoadedScene loadGltfFromMemory(const std::vector<unsigned char>& bytes, bool binary, const fs::path& baseDir,
                             const std::string& name, ShadingModel shading, PhaseTimes* timings) {
  // A value of the wrong JSON type where no check above looks (an extension's field, read with
  // nlohmann's value()) is bad input like any other: a message naming the file, not a crash.
  try {
    return importModel(bytes, binary, baseDir, name, shading, timings);
  } catch (const nlohmann::json::exception& e) {
    throw SceneError({fmt::format("{}: a value has the wrong JSON type ({})", name, e.what())});
  }
}

MeshData loadGltfMesh(const fs::path& path) {
  const LoadedScene loaded = loadGltf(path);
  MeshData merged;
  for (const SceneObject& object : loaded.scene.objects) {
    appendTransformed(merged, loaded.assets.meshes.at(object.mesh), object.worldMatrix());
  }
  if (merged.indices.empty()) throw SceneError({fmt::format("{}: has no triangles", path.string())});
  merged.closed = isClosed(merged);
  return merged;
}

}  // namespace lightpack
