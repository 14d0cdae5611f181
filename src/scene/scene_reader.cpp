// Reading scene files (docs/scene-format.md): strict, every problem at its JSON path, and
// warnings for values that are valid but probably a mistake.
#include "json_fields.hpp"
#include "lightpack/file_io.hpp"
#include "lightpack/scene_io.hpp"
#include "scene_json.hpp"

#include <fmt/format.h>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

namespace lightpack {

namespace {

std::string joinLines(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& line : lines) out += (out.empty() ? "" : "\n") + line;
  return out;
}

// Valid, but probably not meant: angles that look like radians, colours that look like 0-255.
void warnAboutLikelyMistakes(JsonFields& r, const std::string& where, const Light& light) {
  for (const Problem& p : likelyMistakes(light)) r.warning(where + "." + p.field, p.detail);
}

void readCamera(JsonFields& r, const Json& j, Camera& camera) {
  const std::string where = "camera";
  if (!r.isObject(j, where)) return;
  std::string type = toString(Camera::Type::Perspective);
  r.text(j, where, "type", type);
  r.text(j, where, "name", camera.name);
  const std::optional<Camera::Type> named = enumNamed<Camera::Type>(type);
  if (named == Camera::Type::Perspective) {
    camera.type = Camera::Type::Perspective;
    r.onlyKeys(j, where, "a perspective camera", {"type", "name", "position", "target", "up", "fovY", "near", "far"},
               {{"height", "perspective cameras take fovY; orthographic ones take height"}});
  } else if (named == Camera::Type::Orthographic) {
    camera.type = Camera::Type::Orthographic;
    r.onlyKeys(j, where, "an orthographic camera", {"type", "name", "position", "target", "up", "height", "near", "far"},
               {{"fovY", "orthographic cameras take height; perspective ones take fovY"}});
  } else {
    r.problem("camera.type", fmt::format("\"{}\" must be {}", type, quotedEnumNames<Camera::Type>()));
  }
  r.vec3(j, where, "position", camera.position);
  r.vec3(j, where, "target", camera.target);
  r.vec3(j, where, "up", camera.up);
  r.scalar(j, where, "fovY", camera.fovY);
  r.scalar(j, where, "height", camera.height);
  r.scalar(j, where, "near", camera.near);
  r.scalar(j, where, "far", camera.far);
  for (const Problem& p : validate(camera)) r.problem("camera." + p.field, p.detail);
}

constexpr const char* kNotAPointLight = "point lights have no direction or cone; use a spot light";
constexpr const char* kNotADirectional = "directional lights have no position or cone; use a point or spot light";

// The light's type, and the keys a light of that type takes; false (reported) when it has none.
bool readLightType(JsonFields& r, const Json& j, const std::string& where, Light& light) {
  const auto typeIt = j.find("type");
  if (typeIt == j.end()) {
    r.problem(where, fmt::format("has no type ({})", quotedEnumNames<LightType>()));
    return false;
  }
  const auto type = r.readString(*typeIt, where + ".type");
  if (!type) return false;
  const std::optional<LightType> named = enumNamed<LightType>(*type);
  if (!named) {
    r.problem(where + ".type", fmt::format("\"{}\" must be {}", *type, quotedEnumNames<LightType>()));
    return false;
  }
  if (*named == LightType::Directional) {
    light = Light::directional({0, -1, 0});
    // attenuation and range are read so that validation can say why they do not apply.
    r.onlyKeys(j, where, "a directional light", {"type", "direction", "color", "intensity", "attenuation", "range", "shadow", "name"},
               {{"position", kNotADirectional}, {"outerAngle", kNotADirectional}, {"innerAngle", kNotADirectional}});
  } else if (*named == LightType::Point) {
    light = Light::point({0, 0, 0});
    r.onlyKeys(j, where, "a point light", {"type", "position", "color", "intensity", "attenuation", "range", "shadow", "name"},
               {{"direction", kNotAPointLight}, {"outerAngle", kNotAPointLight}, {"innerAngle", kNotAPointLight}});
  } else {
    light = Light::spot({0, 0, 0}, {0, -1, 0});
    r.onlyKeys(j, where, "a spot light", {"type", "position", "direction", "color", "intensity", "attenuation",
                                          "range", "outerAngle", "innerAngle", "shadow", "name"});
  }
  const bool needsPosition = light.type != LightType::Directional;
  const bool needsDirection = light.type != LightType::Point;
  if (needsPosition && !j.contains("position")) r.problem(where, fmt::format("({} light) has no position", *type));
  if (needsDirection && !j.contains("direction")) r.problem(where, fmt::format("({} light) has no direction", *type));
  if (light.type == LightType::Spot && !j.contains("outerAngle")) r.problem(where, "(spot light) has no outerAngle");
  return true;
}

void readLight(JsonFields& r, const Json& j, const std::string& where, LightFalloff falloff, std::vector<Light>& lights) {
  if (!r.isObject(j, where)) return;
  Light light;
  if (!readLightType(r, j, where, light)) return;
  const std::size_t before = r.problems().size();
  r.text(j, where, "name", light.name);
  r.vec3(j, where, "position", light.position);
  r.vec3(j, where, "direction", light.direction);
  r.vec3(j, where, "color", light.color);
  r.scalar(j, where, "intensity", light.intensity);
  glm::vec3 attenuation{1, 0, 0};
  r.vec3(j, where, "attenuation", attenuation);
  light.attenuation = {attenuation.x, attenuation.y, attenuation.z};
  r.optional(j, where, "range", light.range, &JsonFields::readNumber);
  r.scalar(j, where, "outerAngle", light.outerAngle);
  r.optional(j, where, "innerAngle", light.innerAngle, &JsonFields::readNumber);
  scene_json::readShadow(r, j, where, light.shadow);
  if (r.problems().size() == before) {
    for (const Problem& p : validate(light, falloff)) r.problem(where + "." + p.field, p.detail);
    warnAboutLikelyMistakes(r, where, light);
  }
  lights.push_back(light);
}

}  // namespace

void scene_json::readShadow(JsonFields& r, const Json& object, const std::string& where,
                            std::optional<ShadowSettings>& shadow) {
  const auto it = object.find("shadow");
  if (it == object.end()) return;
  const std::string at = JsonFields::join(where, "shadow");
  if (it->is_boolean()) {
    shadow = it->get<bool>() ? std::optional(ShadowSettings{}) : std::nullopt;
    return;
  }
  if (!it->is_object()) {
    r.problem(at, fmt::format("must be true, false or an object of resolution, normalOffset and bias (not {})",
                              jsonTypeName(*it)));
    return;
  }
  r.onlyKeys(*it, at, "a shadow", {"resolution", "normalOffset", "bias"});
  ShadowSettings settings;
  float resolution = static_cast<float>(settings.resolution);
  r.scalar(*it, at, "resolution", resolution);
  if (resolution != std::floor(resolution)) r.problem(at + ".resolution", fmt::format("{:g} is not a whole number", resolution));
  settings.resolution = static_cast<int>(std::clamp(resolution, -1.0f, 1e6f));
  r.scalar(*it, at, "normalOffset", settings.normalOffset);
  r.scalar(*it, at, "bias", settings.bias);
  shadow = settings;
}

namespace {

void readMatrix(JsonFields& r, const Json& j, const std::string& where, SceneObject& o) {
  const auto it = j.find("matrix");
  if (it == j.end()) return;
  if (j.contains("position") || j.contains("rotation") || j.contains("scale")) {
    r.problem(where + ".matrix", "replaces position, rotation and scale; give one or the other");
  }
  if (!it->is_array() || it->size() != 16) {
    r.problem(where + ".matrix", "must be an array of 16 numbers (column-major)");
    return;
  }
  glm::mat4 m(1);
  bool ok = true;
  for (int i = 0; i < 16; ++i) {
    const auto v = r.readNumber((*it)[static_cast<std::size_t>(i)], fmt::format("{}.matrix[{}]", where, i));
    if (v) m[i / 4][i % 4] = *v; else ok = false;
  }
  if (ok) o.matrix = m;
}

void readObject(JsonFields& r, const Json& j, const std::string& where, SceneObject& o) {
  if (!r.isObject(j, where)) return;
  r.onlyKeys(j, where, "an object", {"mesh", "material", "name", "position", "rotation", "scale", "matrix"});
  if (!j.contains("mesh")) r.problem(where, "has no mesh (\"plane\", \"cube\", \"sphere\" or a file)");
  r.text(j, where, "mesh", o.mesh);
  r.text(j, where, "material", o.material);
  r.text(j, where, "name", o.name);
  r.vec3(j, where, "position", o.position);
  r.vec3(j, where, "rotation", o.rotation);
  r.vec3(j, where, "scale", o.scale);
  readMatrix(r, j, where, o);
  // The normal matrix is the inverse transpose of the upper 3x3: it must exist.
  const float det = glm::determinant(glm::mat3(o.worldMatrix()));
  const std::string field = where + (o.matrix ? ".matrix" : ".scale");
  if (!std::isfinite(det)) {
    // Not singular: its determinant overflows a float (a scale of 1e20 on two axes, say).
    r.problem(field, "is too large: its 3x3 part's determinant overflows a 32-bit float (keep the object's extent "
                     "within about 1e12 on each axis)");
  } else if (std::abs(det) < 1e-12f) {
    r.problem(field, "makes the object flat (its 3x3 part is singular)");
  }
}

// A name close to a built-in mesh's ("Sphere", "spere") that is no file is a typo, not a file
// nobody has.
void checkMeshName(JsonFields& r, const std::string& mesh, const std::string& where, const std::filesystem::path& baseDir) {
  if (mesh.empty() || isBuiltinMesh(mesh)) return;
  const std::vector<std::string> builtins = builtinMeshNames();
  std::error_code ec;
  if (const std::string builtin = closestName(mesh, builtins); !builtin.empty() && !std::filesystem::exists(baseDir / mesh, ec)) {
    r.problem(where, fmt::format("\"{}\" is not a built-in mesh or a file; did you mean \"{}\"?", mesh, builtin));
    return;
  }
  try {
    resolveInside(baseDir, mesh, where);
  } catch (const Error& e) {
    r.problem("", e.what());
  }
}

void checkTexturePaths(JsonFields& r, const SceneMaterial& m, const std::string& where, const std::filesystem::path& baseDir) {
  for (const auto& [key, path] : texturePaths(m)) {
    if (path->empty()) continue;
    try {
      resolveInside(baseDir, *path, where + "." + key);
    } catch (const Error& e) {
      r.problem("", e.what());
    }
  }
}

// "version": 1 up to kSceneFormatVersion; false for a newer one (then nothing else is read).
bool readFormatVersion(JsonFields& r, const Json& root) {
  float version = kSceneFormatVersion;
  r.scalar(root, "", "version", version);
  if (version != std::floor(version) || version < 1) {
    r.problem("version", fmt::format("{:g} must be a whole number from 1 (absent: 1)", version));
  } else if (version > kSceneFormatVersion) {
    r.problem("version", fmt::format("{:g}: the file is in a newer scene format than this lightpack reads ({}); "
                                     "a newer lightpack reads it", version, kSceneFormatVersion));
    return false;
  }
  return true;
}

std::pair<int, int> lineAndColumn(std::string_view text, std::size_t byte) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i + 1 < byte && i < text.size(); ++i) {
    if (text[i] == '\n') ++line, column = 1; else ++column;
  }
  return {line, column};
}

Json parseJson(std::string_view text, std::string_view fileName) {
  try {
    return Json::parse(text.begin(), text.end());
  } catch (const Json::exception& e) {
    throw SceneError({scene_json::jsonErrorMessage(text, fileName, e)});
  }
}

void readMaterials(JsonFields& r, const Json& root, Scene& scene) {
  const auto it = root.find("materials");
  if (it == root.end() || !r.isObject(*it, "materials")) return;
  for (const auto& [name, value] : it->items()) {
    SceneMaterial material;
    const std::string where = "materials." + name;
    const std::size_t before = r.problems().size();
    scene_json::readMaterial(r, value, where, material);
    checkTexturePaths(r, material, where, scene.baseDir);
    // A material with a problem stays (objects name it) without its textures, whose files a
    // lenient reading would otherwise check again.
    if (r.problems().size() != before) {
      for (const auto& slot : texturePaths(material)) slot.second->clear();
    }
    scene.materials[name] = material;
  }
}

void readObjects(JsonFields& r, const Json& root, Scene& scene) {
  const auto it = root.find("objects");
  if (it == root.end()) return;
  if (!it->is_array()) {
    r.problem("objects", fmt::format("must be an array, not {}", jsonTypeName(*it)));
    return;
  }
  for (std::size_t i = 0; i < it->size(); ++i) {
    SceneObject object;
    const std::string where = fmt::format("objects[{}]", i);
    const std::size_t before = r.problems().size();
    readObject(r, (*it)[i], where, object);
    if (!object.material.empty() && !scene.materials.contains(object.material)) {
      std::vector<std::string> names;
      for (const auto& [name, material] : scene.materials) names.push_back(name);
      const std::string closest = closestName(object.material, names);
      r.problem(where + ".material", fmt::format("\"{}\" is not in materials{}", object.material,
                                                 closest.empty() ? "" : fmt::format("; did you mean \"{}\"?", closest)));
    }
    checkMeshName(r, object.mesh, where + ".mesh", scene.baseDir);
    // An object with a problem is left out: what is read leniently (validate) checks the files
    // of the others, and the object's own problem is already said.
    if (r.problems().size() == before) scene.objects.push_back(object);
  }
}

}  // namespace

namespace scene_json {

std::string jsonErrorMessage(std::string_view text, std::string_view fileName, const nlohmann::json::exception& e) {
  std::string message = e.what();
  if (const auto* parse = dynamic_cast<const nlohmann::json::parse_error*>(&e)) {
    const auto [line, column] = lineAndColumn(text, parse->byte);
    if (const auto colon = message.find(": ", message.find("parse error")); colon != std::string::npos) {
      message = message.substr(colon + 2);
    }
    return fmt::format("{}:{}:{}: {}", fileName, line, column, message);
  }
  // Number overflow while parsing (1e999) and the like: the text after "[json.exception.…] ".
  if (const auto bracket = message.find("] "); bracket != std::string::npos) message = message.substr(bracket + 2);
  return fmt::format("{}: {}", fileName, message);
}

// "environment": {"file": "studio.hdr" | "neutral", "intensity": 1, "rotation": 0}; null is none
// (what --set environment=null and the web viewer's "none" write).
void readEnvironment(JsonFields& r, const Json& object, const std::string& where, Scene& scene) {
  const std::string at = JsonFields::join(where, "environment");
  const auto it = object.find("environment");
  if (it == object.end() || it->is_null() || !r.isObject(*it, at)) return;
  r.onlyKeys(*it, at, "an environment", {"file", "intensity", "rotation", "background"});
  SceneEnvironment environment;
  if (!it->contains("file")) {
    r.problem(at, "has no \"file\" (a .hdr or .exr panorama, or \"neutral\")");
    return;
  }
  r.text(*it, at, "file", environment.file);
  r.scalar(*it, at, "intensity", environment.intensity);
  r.scalar(*it, at, "rotation", environment.rotation);
  if (!(environment.intensity >= 0) || !std::isfinite(environment.intensity)) {
    r.problem(at + ".intensity", fmt::format("{} must be a finite number ≥ 0", environment.intensity));
  }
  if (!std::isfinite(environment.rotation)) r.problem(at + ".rotation", "must be a finite number of degrees");
  std::string background = nameOf(environment.background);
  r.text(*it, at, "background", background);
  if (const auto named = enumNamed<Background>(background)) environment.background = *named;
  else r.problem(at + ".background", fmt::format("\"{}\" must be {}", background, quotedEnumNames<Background>()));
  if (environment.file != kNeutralEnvironment) {
    try {
      const std::filesystem::path path = resolveInside(scene.baseDir, environment.file, at + ".file");
      std::error_code ec;
      if (!std::filesystem::is_regular_file(path, ec)) {
        r.problem(at + ".file", fmt::format("\"{}\" is not a file (looked for {})", environment.file,
                                            std::filesystem::absolute(path, ec).string()));
      }
    } catch (const Error& e) {
      r.problem("", e.what());
    }
  }
  scene.environment = environment;
}

// lightFalloff, exposure, toneMap: how lights fall off and how 8-bit output is made.
void readRendering(JsonFields& r, const Json& object, const std::string& where, Scene& scene) {
  std::string falloff = toString(scene.lightFalloff), toneMap = toString(scene.toneMap);
  r.text(object, where, "lightFalloff", falloff);
  if (const auto named = enumNamed<LightFalloff>(falloff)) scene.lightFalloff = *named;
  else r.problem(JsonFields::join(where, "lightFalloff"), fmt::format("\"{}\" must be {} (\"lecture\" is read as the first)", falloff, quotedEnumNames<LightFalloff>()));
  r.scalar(object, where, "exposure", scene.exposure);
  if (const std::string problem = exposureProblem(scene.exposure); !problem.empty()) {
    r.problem(JsonFields::join(where, "exposure"), problem);
  }
  r.text(object, where, "toneMap", toneMap);
  if (const auto mapper = enumNamed<ToneMapper>(toneMap)) scene.toneMap = *mapper;
  else r.problem(JsonFields::join(where, "toneMap"), fmt::format("\"{}\" must be {}", toneMap, quotedEnumNames<ToneMapper>()));
}

}  // namespace scene_json

SceneError::SceneError(std::vector<std::string> problems)
    : Error(joinLines(problems)), problems_(std::move(problems)) {}

std::filesystem::path resolveInside(const std::filesystem::path& baseDir, const std::string& relative,
                                    const std::string& where) {
  namespace fs = std::filesystem;
  static const std::regex scheme(R"(^[A-Za-z][A-Za-z0-9+.\-]*:)");
  if (relative.empty()) throw Error(fmt::format("{} is empty", where));
  if (std::regex_search(relative, scheme)) {
    throw Error(fmt::format("{} \"{}\" is a URI; only paths relative to the scene's folder are allowed", where, relative));
  }
  const fs::path path(relative);
  if (path.is_absolute() || relative.front() == '/' || relative.front() == '\\') {
    throw Error(fmt::format("{} \"{}\" is absolute; paths must be relative to the scene's folder", where, relative));
  }
  const fs::path normal = path.lexically_normal();
  if (!normal.empty() && *normal.begin() == "..") {
    throw Error(fmt::format("{} \"{}\" leaves the scene's folder", where, relative));
  }
  // Symbolic links may still point outside: compare the canonical forms where they exist.
  std::error_code ec;
  const fs::path base = fs::weakly_canonical(baseDir.empty() ? fs::path(".") : baseDir, ec);
  const fs::path full = fs::weakly_canonical(base / normal, ec);
  const auto [b, f] = std::mismatch(base.begin(), base.end(), full.begin(), full.end());
  if (b != base.end()) throw Error(fmt::format("{} \"{}\" leads outside the scene's folder", where, relative));
  return baseDir / normal;  // as the user wrote it, for messages
}

SceneReading readSceneLeniently(std::string_view text, const std::filesystem::path& baseDir, std::string_view fileName) {
  const Json root = parseJson(text, fileName);
  if (!root.is_object()) throw SceneError({fmt::format("{}: the scene must be a JSON object", fileName)});
  JsonFields r{std::string(fileName)};
  SceneReading reading;
  Scene& scene = reading.scene;
  scene.baseDir = baseDir;
  r.onlyKeys(root, "", "a scene", {"camera", "ambient", "lightFalloff", "exposure", "toneMap", "environment", "lights",
                                   "materials", "objects", "version"});
  if (!readFormatVersion(r, root)) {
    reading.problems = r.problems().all();
    return reading;  // a newer format: its other keys may mean something else
  }
  scene_json::readRendering(r, root, "", scene);
  if (const auto it = root.find("camera"); it != root.end()) readCamera(r, *it, scene.camera);
  r.vec3(root, "", "ambient", scene.ambient);
  if (scene.ambient.x < 0 || scene.ambient.y < 0 || scene.ambient.z < 0) r.problem("ambient", "has a negative component");
  if (const auto it = root.find("lights"); it != root.end()) {
    if (!it->is_array()) r.problem("lights", fmt::format("must be an array, not {}", jsonTypeName(*it)));
    else for (std::size_t i = 0; i < it->size(); ++i) readLight(r, (*it)[i], fmt::format("lights[{}]", i), scene.lightFalloff, scene.lights);
  }
  scene_json::readEnvironment(r, root, "", scene);
  readMaterials(r, root, scene);
  readObjects(r, root, scene);
  reading.problems = r.problems().all();
  reading.warnings = r.warnings();
  return reading;
}

Scene parseScene(std::string_view text, const std::filesystem::path& baseDir, std::string_view fileName,
                 std::vector<std::string>* warnings) {
  SceneReading reading = readSceneLeniently(text, baseDir, fileName);
  if (!reading.problems.empty()) throw SceneError(reading.problems);
  if (warnings) warnings->insert(warnings->end(), reading.warnings.begin(), reading.warnings.end());
  return std::move(reading.scene);
}

Scene loadScene(const std::filesystem::path& path, std::vector<std::string>* warnings) {
  std::string text;
  try {
    text = readFileCapped({path, kMaxSceneFileBytes, "scene file"});
  } catch (const Error& e) {
    throw SceneError({e.what()});
  }
  return parseScene(text, path.parent_path(), path.string(), warnings);
}

}  // namespace lightpack
