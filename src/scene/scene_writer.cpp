// Writing scene files: the canonical form (every field, stable order), edits that change only
// what changed in the author's own text, settings by JSON path, and moving a scene's paths to
// another folder.
#include "json_patch.hpp"
#include "lightpack/file_io.hpp"
#include "lightpack/scene_io.hpp"
#include "scene_json.hpp"

#include <fmt/format.h>

#include <cmath>
#include <regex>

namespace lightpack {

using Json = nlohmann::ordered_json;

// The shortest decimal that reads back as the same float, so files stay readable ("0.1", and
// "5" rather than "5.0").
Json scene_json::tidy(float value) {
  if (std::floor(value) == value && std::abs(value) < 1e9f) return static_cast<std::int64_t>(value);
  // fmt's shortest form (std::to_chars of a float is missing from the web build's libc++).
  return std::strtod(fmt::format("{}", value).c_str(), nullptr);
}
Json scene_json::array(glm::vec3 v) { return Json::array({tidy(v.x), tidy(v.y), tidy(v.z)}); }

using scene_json::array;
using scene_json::tidy;

namespace {
Json terms(const Attenuation& a) { return array(glm::vec3(a.constant, a.linear, a.quadratic)); }
}  // namespace

Json scene_json::light(const Light& l) {
  Json j;
  j["type"] = toString(l.type);
  if (!l.name.empty()) j["name"] = l.name;
  if (l.isPositional()) j["position"] = array(l.position);
  if (l.type != LightType::Point) j["direction"] = array(l.direction);
  j["color"] = array(l.color);
  j["intensity"] = tidy(l.intensity);
  if (l.isPositional()) {
    j["attenuation"] = terms(l.attenuation);
    if (l.range) j["range"] = tidy(*l.range);
  }
  if (l.type == LightType::Spot) {
    j["outerAngle"] = tidy(l.outerAngle);
    if (l.innerAngle) j["innerAngle"] = tidy(*l.innerAngle);
  }
  if (l.shadow) j["shadow"] = shadow(*l.shadow);
  return j;
}

Json scene_json::shadow(const ShadowSettings& s) {
  const ShadowSettings defaults;
  if (s == defaults) return true;
  Json j = Json::object();
  if (s.resolution != defaults.resolution) j["resolution"] = s.resolution;
  if (s.normalOffset != defaults.normalOffset) j["normalOffset"] = tidy(s.normalOffset);
  if (s.bias != defaults.bias) j["bias"] = tidy(s.bias);
  return j;
}

Json scene_json::rendering(const Scene& scene) {
  Json j = Json::object();
  if (scene.lightFalloff != LightFalloff::ConstantLinearQuadratic) j["lightFalloff"] = toString(scene.lightFalloff);
  if (scene.exposure != 0) j["exposure"] = tidy(scene.exposure);
  if (scene.toneMap != ToneMapper::None) j["toneMap"] = toString(scene.toneMap);
  if (scene.environment) {
    Json environment{{"file", scene.environment->file}};
    if (scene.environment->intensity != 1) environment["intensity"] = tidy(scene.environment->intensity);
    if (scene.environment->rotation != 0) environment["rotation"] = tidy(scene.environment->rotation);
    if (scene.environment->background != Background::Blurred) environment["background"] = nameOf(scene.environment->background);
    j["environment"] = environment;
  }
  return j;
}

namespace {

Json cameraJson(const Camera& c) {
  Json camera;
  camera["type"] = toString(c.type);
  if (!c.name.empty()) camera["name"] = c.name;
  camera["position"] = array(c.position);
  camera["target"] = array(c.target);
  camera["up"] = array(c.up);
  if (c.type == Camera::Type::Perspective) camera["fovY"] = tidy(c.fovY); else camera["height"] = tidy(c.height);
  camera["near"] = tidy(c.near);
  camera["far"] = tidy(c.far);
  return camera;
}

Json objectJson(const SceneObject& o) {
  Json j;
  j["mesh"] = o.mesh;
  if (!o.material.empty()) j["material"] = o.material;
  if (!o.name.empty()) j["name"] = o.name;
  if (o.matrix) {
    j["matrix"] = Json::array();
    for (int i = 0; i < 16; ++i) j["matrix"].push_back(tidy((*o.matrix)[i / 4][i % 4]));
  } else {
    j["position"] = array(o.position);
    j["rotation"] = array(o.rotation);
    j["scale"] = array(o.scale);
  }
  return j;
}

// The canonical document: every field, in a stable order; scene-wide settings only when they
// are not the defaults, so that files written before they existed read the same.
Json sceneDocument(const Scene& scene) {
  Json root;
  root["camera"] = cameraJson(scene.camera);
  root["ambient"] = array(scene.ambient);
  const Json rendering = scene_json::rendering(scene);
  root.update(rendering);
  root["lights"] = Json::array();
  for (const Light& l : scene.lights) root["lights"].push_back(scene_json::light(l));
  root["materials"] = Json::object();
  for (const auto& [name, m] : scene.materials) root["materials"][name] = scene_json::material(m);
  root["objects"] = Json::array();
  for (const SceneObject& o : scene.objects) root["objects"].push_back(objectJson(o));
  return root;
}

}  // namespace

std::string toJson(const Scene& scene) { return sceneDocument(scene).dump(2) + "\n"; }

void writeScene(const std::filesystem::path& path, const Scene& scene) { writeText(path, toJson(scene)); }

std::string updateSceneJson(std::string_view originalJson, const Scene& original, const Scene& edited) {
  return applyJsonEdits(originalJson, jsonDiff(sceneDocument(original), sceneDocument(edited)));
}

Scene rebased(const Scene& scene, const std::filesystem::path& newBaseDir) {
  namespace fs = std::filesystem;
  const fs::path from = fs::weakly_canonical(scene.baseDir.empty() ? fs::path(".") : scene.baseDir);
  const fs::path to = fs::weakly_canonical(newBaseDir.empty() ? fs::path(".") : newBaseDir);
  auto move = [&](std::string& path, const std::string& where) {
    if (path.empty()) return;
    const std::string moved = (from / path).lexically_normal().lexically_relative(to).generic_string();
    if (moved.empty() || moved.rfind("..", 0) == 0) {
      throw Error(fmt::format("{} \"{}\" would have to leave the folder {} (paths stay inside their scene's folder); "
                              "save the scene where its files are, or copy them", where, path, newBaseDir.string()));
    }
    path = moved;
  };
  Scene out = scene;
  out.baseDir = newBaseDir;
  for (auto& [name, m] : out.materials) {
    for (const auto& [key, path] : texturePaths(m)) move(*path, "materials." + name + "." + key);
  }
  for (std::size_t i = 0; i < out.objects.size(); ++i) {
    if (!isBuiltinMesh(out.objects[i].mesh)) move(out.objects[i].mesh, fmt::format("objects[{}].mesh", i));
  }
  if (out.environment && out.environment->file != kNeutralEnvironment) move(out.environment->file, "environment.file");
  return out;
}

Scene applySetting(const Scene& scene, const std::string& name, const std::string& value) {
  Json root = Json::parse(toJson(scene));
  Json parsed;
  try {
    parsed = Json::parse(value);
  } catch (const Json::parse_error&) {
    if (value.find(',') != std::string::npos) {
      try {
        parsed = Json::parse("[" + value + "]");
      } catch (const Json::parse_error&) {
        throw SceneError({fmt::format("{}=\"{}\": the value is neither JSON nor a list of numbers", name, value)});
      }
    } else {
      parsed = value;  // a bare word: a string
    }
  }
  // Walk "a.b[2].c": keys and indices, each of which must exist except the last key.
  static const std::regex part(R"(([A-Za-z_][A-Za-z0-9_]*)|\[(\d+)\])");
  Json* node = &root;
  std::string walked;
  auto it = std::sregex_iterator(name.begin(), name.end(), part);
  std::size_t consumed = 0;
  std::vector<std::smatch> parts;
  for (; it != std::sregex_iterator(); ++it) {
    const std::string token = (*it)[0];
    consumed += token.size() + (name.size() > consumed + token.size() && name[consumed + token.size()] == '.' ? 1 : 0);
    parts.push_back(*it);
  }
  if (parts.empty() || consumed != name.size() || parts.back()[1].length() == 0) {
    throw UnknownSettingError(fmt::format("{}: not a path like lights[0].intensity", name));
  }
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    if (parts[i][1].length() > 0) {
      walked += (walked.empty() ? "" : ".") + parts[i][1].str();
      if (!node->is_object() || !node->contains(parts[i][1].str())) {
        throw UnknownSettingError(fmt::format("{}: the scene has no {}", name, walked));
      }
      node = &(*node)[parts[i][1].str()];
    } else {
      const std::size_t index = std::stoul(parts[i][2].str());
      if (!node->is_array() || index >= node->size()) {
        throw UnknownSettingError(fmt::format("{}: {} has no element {}", name, walked, index));
      }
      walked += "[" + parts[i][2].str() + "]";
      node = &(*node)[index];
    }
  }
  if (!node->is_object()) throw UnknownSettingError(fmt::format("{}: {} is not an object", name, walked));
  (*node)[parts.back()[1].str()] = parsed;
  try {
    return parseScene(root.dump(), scene.baseDir, name + "=" + value);
  } catch (const SceneError& e) {
    // The reader calls a name that the scene does not have an unknown key: a usage mistake.
    const std::string unknown = fmt::format("{}={}: {} is an unknown key", name, value, name);
    for (const std::string& problem : e.problems()) {
      if (problem.rfind(unknown, 0) == 0) throw UnknownSettingError(name + ": " + problem.substr(name.size() + value.size() + 3));
    }
    throw;
  }
}

}  // namespace lightpack
