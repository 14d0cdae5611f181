#include "targets.hpp"

#include "lightpack/error.hpp"
#include "lightpack/gltf.hpp"
#include "lightpack/mesh.hpp"
#include "lightpack/packing.hpp"
#include "lightpack/scene_io.hpp"
#include "lightpack/pbr.hpp"
#include "lightpack/shading.hpp"
#include "lightpack/panorama.hpp"
#include "lightpack/texture.hpp"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <vector>

namespace lightpack::fuzz {

namespace {

// An empty folder: relative paths in fuzz inputs resolve here and find nothing.
const std::filesystem::path& emptyDir() {
  static const std::filesystem::path dir = [] {
    const auto d = std::filesystem::temp_directory_path() / "lightpack-fuzz-empty";
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Reads floats from the input, then zeros.
struct Floats {
  const std::uint8_t* data;
  std::size_t size, at = 0;
  float next() {
    float f = 0;
    if (at + 4 <= size) std::memcpy(&f, data + at, 4);
    at += 4;
    return f;
  }
  glm::vec3 vec() { return {next(), next(), next()}; }
  /// A float folded into [0, 1] (a valid metallic or roughness): NaN and infinities become 0.
  float unit() {
    const float f = std::abs(next());
    return std::isfinite(f) ? f - std::floor(f) : 0.0f;
  }
};

}  // namespace

void sceneJson(const std::uint8_t* data, std::size_t size) {
  try {
    const Scene s = parseScene(std::string_view(reinterpret_cast<const char*>(data), size), emptyDir(), "fuzz.json");
    // What was accepted must write and read back to the same scene.
    if (!(parseScene(toJson(s), emptyDir(), "roundtrip.json") == s)) __builtin_trap();
  } catch (const Error&) {
  }
}

void obj(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const MeshData m = parseObj(in, "fuzz.obj");
    for (std::uint32_t i : m.indices) {
      if (i >= m.positions.size()) __builtin_trap();  // an index the renderer would read past
    }
  } catch (const Error&) {
  }
}

void gltf(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return;
  const bool binary = data[0] & 1;
  const std::vector<unsigned char> bytes(data + 1, data + size);
  try {
    const LoadedScene g = loadGltfFromMemory(bytes, binary, emptyDir(), binary ? "fuzz.glb" : "fuzz.gltf");
    for (const auto& [name, mesh] : g.assets.meshes) {
      for (std::uint32_t i : mesh.indices) {
        if (i >= mesh.positions.size()) __builtin_trap();
      }
    }
  } catch (const Error&) {
  }
}

void texture(const std::uint8_t* data, std::size_t size) {
  try {
    const TextureData t = decodeTexture(data, size, "fuzz.png");
    if (t.rgba.size() != static_cast<std::size_t>(t.width) * t.height * 4) __builtin_trap();
  } catch (const Error&) {
  }
}

void lights(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return;
  Floats in{data + 1, size - 1};
  Light light;
  light.type = static_cast<LightType>(data[0] % 3);
  light.position = in.vec();
  light.direction = in.vec();
  light.color = in.vec();
  light.intensity = in.next();
  light.attenuation = {in.next(), in.next(), in.next()};
  if (data[0] & 4) light.range = in.next();
  light.outerAngle = in.next();
  if (data[0] & 8) light.innerAngle = in.next();
  const LightFalloff falloff = data[0] & 16 ? LightFalloff::Gltf : LightFalloff::ConstantLinearQuadratic;
  if (falloff == LightFalloff::Gltf) light.attenuation = {};
  if (!validate(light, falloff).empty()) return;  // rejected with a message: fine
  // Accepted: packing and shading must stay finite for any fragment, in both models
  // (docs/lighting-model.md#no-nan-reaches-the-output).
  const PackedLight packed = pack(light, 0, falloff);
  const Material material = blinnPhong({0.8f, 0.8f, 0.8f}, {0.5f, 0.5f, 0.5f}, 32);
  PbrSurface surface{{0.8f, 0.5f, 0.3f}, in.unit(), in.unit(), 1.0f, {0, 0, 0}};
  if (data[0] & 32) {  // a clear coat, of any roughness (0 is its default), with a normal of its own or none
    surface.clearcoat = in.unit();
    surface.clearcoatRoughness = in.unit();
    if (data[0] & 64) surface.clearcoatNormal = safeNormalize(in.vec());
  }
  for (int k = 0; k < 4; ++k) {
    const SurfacePoint p{in.vec(), in.vec(), {1, 1, 1}};
    const glm::vec3 eye = in.vec();
    if (!finite(p.position) || !finite(p.normal) || !finite(eye)) continue;
    // Inputs beyond ~1e18 overflow squared distances by design of float; lightpack scenes are
    // validated finite, and such fragments are outside any sane view.
    if (glm::length(p.position) > 1e15f || glm::length(eye) > 1e15f || glm::length(light.position) > 1e15f) continue;
    const glm::vec3 out = shade(p, eye, material, glm::vec3(0.01f), {&packed, 1}, falloff);
    const glm::vec3 physical = shadePbr(p.position, p.normal, eye, surface, glm::vec3(0.01f), {&packed, 1}, falloff);
    if (!finite(out) || !finite(physical)) __builtin_trap();
  }
}

void panorama(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return;
  try {
    const Image p = decodePanorama({data + 1, size - 1}, data[0] % 2 ? ".exr" : ".hdr", "fuzz");
    if (p.rgba.size() != static_cast<std::size_t>(p.width) * p.height * 4) __builtin_trap();
  } catch (const Error&) {
  }
}

Target targetNamed(const std::string& name) {
  if (name == "scene_json") return sceneJson;
  if (name == "obj") return obj;
  if (name == "gltf") return gltf;
  if (name == "texture") return texture;
  if (name == "lights") return lights;
  if (name == "panorama") return panorama;
  return nullptr;
}

}  // namespace lightpack::fuzz
