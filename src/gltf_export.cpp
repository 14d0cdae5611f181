// glTF export: a scene (meshes, materials, lights, camera) as glTF 2.0 with KHR_lights_punctual,
// written directly as JSON (plus a binary buffer), so that every byte is under our control.
#include "lightpack/gltf.hpp"

#include "lightpack/error.hpp"
#include "lightpack/file_io.hpp"
#include "lightpack/scene_io.hpp"

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

namespace lightpack {

namespace {

using Json = nlohmann::ordered_json;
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
       textures = Json::array(), lights = Json::array(), camera;
  std::map<std::string, int> materialIndex;
  std::vector<std::string> warnings;
};

// The image file of a texture as a buffer view, once per file; returns the texture's index.
int textureFor(Document& d, const Scene& scene, const std::string& materialName, const std::string& file,
               std::map<std::string, int>& textureOfFile) {
  if (const auto it = textureOfFile.find(file); it != textureOfFile.end()) return it->second;
  const fs::path path = resolveInside(scene.baseDir, file, "materials." + materialName + ".texture");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  const std::string data = bytes.str();
  const bool png = data.size() >= 4 && data.compare(1, 3, "PNG") == 0;
  d.images.push_back({{"bufferView", d.w.view(data.data(), data.size(), 0)}, {"mimeType", png ? "image/png" : "image/jpeg"}});
  d.textures.push_back({{"source", d.images.size() - 1}});
  return textureOfFile[file] = static_cast<int>(d.textures.size()) - 1;
}

// Materials: Blinn-Phong back to metallic-roughness with metallic 0, so that lightpack's own
// import mapping gives back baseColor and shininess: roughness = (2 / (shininess + 2))^(1/4).
void writeMaterials(Document& d, const Scene& scene) {
  std::map<std::string, int> textureOfFile;
  for (const auto& [name, m] : scene.materials) {
    const float roughness = std::pow(2.0f / (m.material.shininess + 2.0f), 0.25f);
    Json pbr{{"baseColorFactor", Json::array({m.material.baseColor.x, m.material.baseColor.y, m.material.baseColor.z, 1.0})},
             {"metallicFactor", 0.0},
             {"roughnessFactor", roughness}};
    if (glm::any(glm::greaterThan(glm::abs(m.material.specularColor - glm::vec3(0.04f)), glm::vec3(1e-6f)))) {
      d.warnings.push_back(fmt::format("materials.{}: specular ({:g}, {:g}, {:g}) becomes glTF's dielectric 0.04", name,
                                       m.material.specularColor.x, m.material.specularColor.y, m.material.specularColor.z));
    }
    if (!m.texture.empty()) pbr["baseColorTexture"] = {{"index", textureFor(d, scene, name, m.texture, textureOfFile)}};
    d.materials.push_back({{"name", name}, {"pbrMetallicRoughness", pbr}});
    d.materialIndex[name] = static_cast<int>(d.materials.size()) - 1;
  }
}

// One glTF mesh with one primitive: vertices in the mesh's own space.
Json meshJson(Document& d, const std::string& name, const MeshData& mesh, const std::string& material) {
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
  Json primitive{{"attributes", attributes},
                 {"indices", w.accessor(w.view(mesh.indices.data(), mesh.indices.size() * 4, kElementBuffer), kUInt,
                                        mesh.indices.size(), "SCALAR")},
                 {"mode", 4}};
  if (const auto it = d.materialIndex.find(material); it != d.materialIndex.end()) primitive["material"] = it->second;
  return {{"name", name}, {"primitives", Json::array({primitive})}};
}

// Meshes: one glTF mesh per (mesh, material) pair, and a node per object.
void writeObjects(Document& d, const Scene& scene, const SceneAssets& assets) {
  std::map<std::pair<std::string, std::string>, int> meshIndex;
  for (const SceneObject& object : scene.objects) {
    const auto key = std::pair(object.mesh, object.material);
    if (!meshIndex.contains(key)) {
      d.meshes.push_back(meshJson(d, object.mesh, assets.meshes.at(object.mesh), object.material));
      meshIndex[key] = static_cast<int>(d.meshes.size()) - 1;
    }
    const glm::mat4 m = object.worldMatrix();
    Json matrix = Json::array();
    for (int i = 0; i < 16; ++i) matrix.push_back(m[i / 4][i % 4]);
    d.nodes.push_back({{"name", object.mesh}, {"mesh", meshIndex[key]}, {"matrix", matrix}});
  }
}

// Lights. glTF has only the inverse square law: A = (0, 0, A2) maps exactly (intensity / A2);
// A0 and A1 terms cannot be expressed.
void writeLights(Document& d, const Scene& scene) {
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    const Light& l = scene.lights[i];
    Json light{{"type", toString(l.type)}, {"color", Json::array({l.color.x, l.color.y, l.color.z})}};
    float intensity = l.intensity;
    if (l.isPositional()) {
      const Attenuation& a = l.attenuation;
      if (a.constant != 0 || a.linear != 0 || a.quadratic <= 0) {
        d.warnings.push_back(fmt::format("lights[{}]: attenuation ({:g}, {:g}, {:g}) has A0 or A1 terms, which glTF cannot "
                                         "express; exported as the inverse square law", i, a.constant, a.linear, a.quadratic));
      }
      if (a.quadratic > 0) intensity /= a.quadratic;
      if (l.range) light["range"] = *l.range;
    }
    light["intensity"] = intensity;
    if (l.type == LightType::Spot) {
      float inner = l.effectiveInnerAngle();
      if (inner >= l.outerAngle) {
        inner = l.outerAngle * 0.999f;
        d.warnings.push_back(fmt::format("lights[{}]: a hard-edged spot; glTF needs innerConeAngle < outerConeAngle", i));
      }
      light["spot"] = {{"innerConeAngle", inner * M_PI / 180}, {"outerConeAngle", l.outerAngle * M_PI / 180}};
    }
    d.lights.push_back(light);
    Json node{{"name", fmt::format("light {}", i)}, {"extensions", {{"KHR_lights_punctual", {{"light", i}}}}}};
    if (l.isPositional()) node["translation"] = Json::array({l.position.x, l.position.y, l.position.z});
    if (l.type != LightType::Point) node["rotation"] = quat(rotationTo(l.direction));
    d.nodes.push_back(node);
  }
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
  d.nodes.push_back({{"name", "camera"}, {"camera", 0}, {"translation", Json::array({c.position.x, c.position.y, c.position.z})},
                     {"rotation", quat(glm::normalize(glm::quat_cast(basis)))}});
}

// The root object; the buffer is referenced as `bufferUri` (empty: the GLB's BIN chunk).
Json rootJson(const Document& d, const std::string& bufferUri) {
  Json root;
  root["asset"] = {{"version", "2.0"}, {"generator", "lightpack " LIGHTPACK_VERSION}};
  Json sceneNodes = Json::array();
  for (std::size_t i = 0; i < d.nodes.size(); ++i) sceneNodes.push_back(i);
  root["scene"] = 0;
  root["scenes"] = Json::array({{{"nodes", sceneNodes}}});
  root["nodes"] = d.nodes;
  if (!d.meshes.empty()) root["meshes"] = d.meshes;
  if (!d.materials.empty()) root["materials"] = d.materials;
  if (!d.images.empty()) root["images"] = d.images, root["textures"] = d.textures;
  root["cameras"] = Json::array({d.camera});
  if (!d.lights.empty()) {
    root["extensionsUsed"] = Json::array({"KHR_lights_punctual"});
    root["extensions"] = {{"KHR_lights_punctual", {{"lights", d.lights}}}};
  }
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
  writeMaterials(d, scene);
  writeObjects(d, scene, assets);
  writeLights(d, scene);
  writeCamera(d, scene.camera);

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
