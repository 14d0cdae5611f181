#include "lightpack/scene_io.hpp"

#include "lightpack/file_io.hpp"
#include "problem_list.hpp"

#include <fmt/format.h>
#include <glm/matrix.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

namespace lightpack {

using Json = nlohmann::ordered_json;

namespace {

std::string joinLines(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& line : lines) out += (out.empty() ? "" : "\n") + line;
  return out;
}

// Levenshtein distance, for "did you mean" on unknown keys.
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

const char* typeName(const Json& j) {
  switch (j.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::boolean: return "a boolean";
    case Json::value_t::string: return "a string";
    case Json::value_t::array: return "an array";
    case Json::value_t::object: return "an object";
    case Json::value_t::discarded: return "nothing";
    default: return "a number";
  }
}

// Reads one scene, collecting every problem instead of stopping at the first.
class Reader {
 public:
  explicit Reader(std::string_view fileName) : problems_(std::string(fileName)) {}

  void problem(const std::string& where, const std::string& message) { problems_.add(where, message); }
  const ProblemList& problems() const { return problems_; }

  // Reports keys of `object` that are not in `allowed`, with a suggestion when one is close.
  void onlyKeys(const Json& object, const std::string& where, std::initializer_list<const char*> allowed,
                const char* context = nullptr) {
    for (const auto& item : object.items()) {
      const std::string& key = item.key();
      if (std::any_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; })) continue;
      std::string suggestion;
      std::size_t best = 3;
      for (const char* a : allowed) {
        const std::size_t d = editDistance(key, a);
        if (d < best) best = d, suggestion = a;
      }
      std::string message = "is an unknown key";
      if (context) message += fmt::format(" ({})", context);
      if (!suggestion.empty()) message += fmt::format("; did you mean {}?", suggestion);
      problem(join(where, key), message);
    }
  }

  static std::string join(const std::string& where, const std::string& key) {
    return where.empty() ? key : where + "." + key;
  }

  bool isObject(const Json& j, const std::string& where) {
    if (j.is_object()) return true;
    problem(where, fmt::format("must be an object, not {}", typeName(j)));
    return false;
  }

  std::optional<float> number(const Json& j, const std::string& where) {
    if (!j.is_number()) {
      problem(where, fmt::format("must be a number, not {}", typeName(j)));
      return std::nullopt;
    }
    const double value = j.get<double>();
    const auto f = static_cast<float>(value);
    if (!std::isfinite(value) || !std::isfinite(f)) {
      problem(where, fmt::format("{} is not a finite 32-bit float", j.dump()));
      return std::nullopt;
    }
    return f;
  }

  template <int N>
  std::optional<glm::vec<N, float>> vector(const Json& j, const std::string& where) {
    if (!j.is_array() || j.size() != N) {
      problem(where, fmt::format("must be an array of {} numbers, not {}", N,
                                 j.is_array() ? fmt::format("{} values", j.size()) : typeName(j)));
      return std::nullopt;
    }
    glm::vec<N, float> v;
    bool ok = true;
    for (int i = 0; i < N; ++i) {
      const auto c = number(j[static_cast<std::size_t>(i)], fmt::format("{}[{}]", where, i));
      if (c) v[i] = *c; else ok = false;
    }
    return ok ? std::optional(v) : std::nullopt;
  }

  std::optional<std::string> string(const Json& j, const std::string& where) {
    if (j.is_string()) return j.get<std::string>();
    problem(where, fmt::format("must be a string, not {}", typeName(j)));
    return std::nullopt;
  }

  // Reads object[key] into `out` with `read` when present.
  template <class T, class Read>
  void optional(const Json& object, const std::string& where, const char* key, T& out, Read read) {
    const auto it = object.find(key);
    if (it == object.end()) return;
    if (auto value = read(*it, join(where, key))) out = *value;
  }

  void vec3(const Json& o, const std::string& w, const char* key, glm::vec3& out) {
    optional(o, w, key, out, [&](const Json& j, const std::string& p) { return vector<3>(j, p); });
  }
  void scalar(const Json& o, const std::string& w, const char* key, float& out) {
    optional(o, w, key, out, [&](const Json& j, const std::string& p) { return number(j, p); });
  }

 private:
  ProblemList problems_;
};

void readCamera(Reader& r, const Json& j, Camera& camera) {
  const std::string where = "camera";
  if (!r.isObject(j, where)) return;
  std::string type = "perspective";
  r.optional(j, where, "type", type, [&](const Json& v, const std::string& p) { return r.string(v, p); });
  if (type == "perspective") {
    camera.type = Camera::Type::Perspective;
    r.onlyKeys(j, where, {"type", "position", "target", "up", "fovY", "near", "far"},
               "perspective cameras take fovY; orthographic ones take height");
  } else if (type == "orthographic") {
    camera.type = Camera::Type::Orthographic;
    r.onlyKeys(j, where, {"type", "position", "target", "up", "height", "near", "far"},
               "orthographic cameras take height; perspective ones take fovY");
  } else {
    r.problem("camera.type", fmt::format("\"{}\" must be \"perspective\" or \"orthographic\"", type));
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

void readLight(Reader& r, const Json& j, const std::string& where, std::vector<Light>& lights) {
  if (!r.isObject(j, where)) return;
  const auto typeIt = j.find("type");
  if (typeIt == j.end()) {
    r.problem(where, "has no type (\"directional\", \"point\" or \"spot\")");
    return;
  }
  const auto type = r.string(*typeIt, where + ".type");
  if (!type) return;
  Light light;
  if (*type == "directional") {
    light = Light::directional({0, -1, 0});
    // attenuation and range are read so that validation can say why they do not apply.
    r.onlyKeys(j, where, {"type", "direction", "color", "intensity", "attenuation", "range"},
               "directional lights have direction, color and intensity");
  } else if (*type == "point") {
    light = Light::point({0, 0, 0});
    r.onlyKeys(j, where, {"type", "position", "color", "intensity", "attenuation", "range"},
               "point lights have no direction or cone; use a spot light");
  } else if (*type == "spot") {
    light = Light::spot({0, 0, 0}, {0, -1, 0});
    r.onlyKeys(j, where, {"type", "position", "direction", "color", "intensity", "attenuation", "range",
                          "outerAngle", "innerAngle"});
  } else {
    r.problem(where + ".type", fmt::format("\"{}\" must be \"directional\", \"point\" or \"spot\"", *type));
    return;
  }
  const bool needsPosition = light.type != LightType::Directional;
  const bool needsDirection = light.type != LightType::Point;
  if (needsPosition && !j.contains("position")) r.problem(where, fmt::format("({} light) has no position", *type));
  if (needsDirection && !j.contains("direction")) r.problem(where, fmt::format("({} light) has no direction", *type));
  if (light.type == LightType::Spot && !j.contains("outerAngle")) {
    r.problem(where, "(spot light) has no outerAngle");
  }

  const std::size_t before = r.problems().size();
  r.vec3(j, where, "position", light.position);
  r.vec3(j, where, "direction", light.direction);
  r.vec3(j, where, "color", light.color);
  r.scalar(j, where, "intensity", light.intensity);
  glm::vec3 attenuation{1, 0, 0};
  r.vec3(j, where, "attenuation", attenuation);
  light.attenuation = {attenuation.x, attenuation.y, attenuation.z};
  r.optional(j, where, "range", light.range, [&](const Json& v, const std::string& p) { return r.number(v, p); });
  r.scalar(j, where, "outerAngle", light.outerAngle);
  r.optional(j, where, "innerAngle", light.innerAngle, [&](const Json& v, const std::string& p) { return r.number(v, p); });
  if (r.problems().size() == before) {
    for (const Problem& p : validate(light)) r.problem(where + "." + p.field, p.detail);
  }
  lights.push_back(light);
}

void readMaterial(Reader& r, const Json& j, const std::string& where, SceneMaterial& m) {
  if (!r.isObject(j, where)) return;
  r.onlyKeys(j, where, {"baseColor", "texture", "specular", "shininess"});
  r.vec3(j, where, "baseColor", m.material.baseColor);
  r.vec3(j, where, "specular", m.material.specularColor);
  r.scalar(j, where, "shininess", m.material.shininess);
  r.optional(j, where, "texture", m.texture, [&](const Json& v, const std::string& p) { return r.string(v, p); });
  for (const Problem& p : validate(m.material)) r.problem(where + "." + p.field, p.detail);
}

void readObject(Reader& r, const Json& j, const std::string& where, SceneObject& o) {
  if (!r.isObject(j, where)) return;
  r.onlyKeys(j, where, {"mesh", "material", "position", "rotation", "scale", "matrix"});
  if (!j.contains("mesh")) r.problem(where, "has no mesh (\"plane\", \"cube\", \"sphere\" or a file)");
  r.optional(j, where, "mesh", o.mesh, [&](const Json& v, const std::string& p) { return r.string(v, p); });
  r.optional(j, where, "material", o.material, [&](const Json& v, const std::string& p) { return r.string(v, p); });
  r.vec3(j, where, "position", o.position);
  r.vec3(j, where, "rotation", o.rotation);
  r.vec3(j, where, "scale", o.scale);
  if (const auto it = j.find("matrix"); it != j.end()) {
    if (j.contains("position") || j.contains("rotation") || j.contains("scale")) {
      r.problem(where + ".matrix", "replaces position, rotation and scale; give one or the other");
    }
    if (!it->is_array() || it->size() != 16) {
      r.problem(where + ".matrix", "must be an array of 16 numbers (column-major)");
    } else {
      glm::mat4 m(1);
      bool ok = true;
      for (int i = 0; i < 16; ++i) {
        const auto v = r.number((*it)[static_cast<std::size_t>(i)], fmt::format("{}.matrix[{}]", where, i));
        if (v) m[i / 4][i % 4] = *v; else ok = false;
      }
      if (ok) o.matrix = m;
    }
  }
  // The normal matrix is the inverse transpose of the upper 3x3: it must exist.
  const float det = glm::determinant(glm::mat3(o.worldMatrix()));
  if (!std::isfinite(det) || std::abs(det) < 1e-12f) {
    r.problem(where + (o.matrix ? ".matrix" : ".scale"), "makes the object flat (its 3x3 part is singular)");
  }
}

std::pair<int, int> lineAndColumn(std::string_view text, std::size_t byte) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i + 1 < byte && i < text.size(); ++i) {
    if (text[i] == '\n') ++line, column = 1; else ++column;
  }
  return {line, column};
}

}  // namespace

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

Scene parseScene(std::string_view text, const std::filesystem::path& baseDir, std::string_view fileName) {
  Reader r(fileName);
  Json root;
  try {
    root = Json::parse(text.begin(), text.end());
  } catch (const Json::out_of_range& e) {  // number overflow while parsing (1e999)
    std::string message = e.what();
    message = message.substr(message.find(']') + 2);
    throw SceneError({fmt::format("{}: {}", fileName, message)});
  } catch (const Json::parse_error& e) {
    const auto [line, column] = lineAndColumn(text, e.byte);
    std::string message = e.what();
    if (const auto colon = message.find(": ", message.find("parse error")); colon != std::string::npos) {
      message = message.substr(colon + 2);
    }
    throw SceneError({fmt::format("{}:{}:{}: {}", fileName, line, column, message)});
  }
  Scene scene;
  scene.baseDir = baseDir;
  if (!root.is_object()) throw SceneError({fmt::format("{}: the scene must be a JSON object", fileName)});
  r.onlyKeys(root, "", {"camera", "ambient", "lights", "materials", "objects"});
  if (const auto it = root.find("camera"); it != root.end()) readCamera(r, *it, scene.camera);
  r.vec3(root, "", "ambient", scene.ambient);
  if (scene.ambient.x < 0 || scene.ambient.y < 0 || scene.ambient.z < 0) r.problem("ambient", "has a negative component");

  if (const auto it = root.find("lights"); it != root.end()) {
    if (!it->is_array()) r.problem("lights", fmt::format("must be an array, not {}", typeName(*it)));
    else for (std::size_t i = 0; i < it->size(); ++i) readLight(r, (*it)[i], fmt::format("lights[{}]", i), scene.lights);
  }
  if (const auto it = root.find("materials"); it != root.end() && r.isObject(*it, "materials")) {
    for (const auto& [name, value] : it->items()) {
      SceneMaterial material;
      const std::string where = "materials." + name;
      readMaterial(r, value, where, material);
      if (!material.texture.empty()) {
        try {
          resolveInside(baseDir, material.texture, where + ".texture");
        } catch (const Error& e) {
          r.problem("", e.what());
        }
      }
      scene.materials[name] = material;
    }
  }
  if (const auto it = root.find("objects"); it != root.end()) {
    if (!it->is_array()) {
      r.problem("objects", fmt::format("must be an array, not {}", typeName(*it)));
    } else {
      for (std::size_t i = 0; i < it->size(); ++i) {
        SceneObject object;
        const std::string where = fmt::format("objects[{}]", i);
        readObject(r, (*it)[i], where, object);
        if (!object.material.empty() && !scene.materials.contains(object.material)) {
          r.problem(where + ".material", fmt::format("\"{}\" is not in materials", object.material));
        }
        if (!object.mesh.empty() && !isBuiltinMesh(object.mesh)) {
          try {
            resolveInside(baseDir, object.mesh, where + ".mesh");
          } catch (const Error& e) {
            r.problem("", e.what());
          }
        }
        scene.objects.push_back(object);
      }
    }
  }
  r.problems().throwIfAny();
  return scene;
}

Scene loadScene(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  const std::string name = path.string();
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    throw SceneError({fmt::format("{}: {}", name, fs::exists(path, ec) ? "is not a file" : "no such file")});
  }
  if (fs::file_size(path, ec) > kMaxSceneFileBytes) {
    throw SceneError({fmt::format("{}: larger than {} MiB; not a scene file", name, kMaxSceneFileBytes >> 20)});
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw SceneError({fmt::format("{}: cannot read", name)});
  return parseScene(text.str(), path.parent_path(), name);
}

namespace {

// The shortest decimal that reads back as the same float, so files stay readable ("0.1", and
// "5" rather than "5.0").
Json tidy(float value) {
  if (std::floor(value) == value && std::abs(value) < 1e9f) return static_cast<std::int64_t>(value);
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::strtod(std::string(buffer, result.ptr).c_str(), nullptr);
}
Json array(glm::vec3 v) { return Json::array({tidy(v.x), tidy(v.y), tidy(v.z)}); }
Json array(const Attenuation& a) { return array(glm::vec3(a.constant, a.linear, a.quadratic)); }

// Every field a light of this type has, as a scene file writes it.
Json lightJson(const Light& l) {
  Json j;
  j["type"] = toString(l.type);
  if (l.isPositional()) j["position"] = array(l.position);
  if (l.type != LightType::Point) j["direction"] = array(l.direction);
  j["color"] = array(l.color);
  j["intensity"] = tidy(l.intensity);
  if (l.isPositional()) {
    j["attenuation"] = array(l.attenuation);
    if (l.range) j["range"] = tidy(*l.range);
  }
  if (l.type == LightType::Spot) {
    j["outerAngle"] = tidy(l.outerAngle);
    if (l.innerAngle) j["innerAngle"] = tidy(*l.innerAngle);
  }
  return j;
}

// Writes into `j` only the fields in which `after` differs from `before` (same type).
void patchLight(Json& j, const Light& before, const Light& after) {
  auto set = [&](const char* key, bool changed, const Json& value) {
    if (changed) j[key] = value;
  };
  set("position", before.position != after.position, array(after.position));
  set("direction", before.direction != after.direction, array(after.direction));
  set("color", before.color != after.color, array(after.color));
  set("intensity", before.intensity != after.intensity, tidy(after.intensity));
  set("attenuation", before.attenuation != after.attenuation, array(after.attenuation));
  set("outerAngle", before.outerAngle != after.outerAngle, tidy(after.outerAngle));
  if (before.range != after.range) {
    if (after.range) j["range"] = tidy(*after.range); else j.erase("range");
  }
  if (before.innerAngle != after.innerAngle) {
    if (after.innerAngle) j["innerAngle"] = tidy(*after.innerAngle); else j.erase("innerAngle");
  }
}

}  // namespace

std::string updateSceneJson(std::string_view originalJson, const Scene& original, const Scene& edited) {
  Json root = Json::parse(originalJson.begin(), originalJson.end());
  if (original.ambient != edited.ambient) root["ambient"] = array(edited.ambient);
  if (original.lights != edited.lights) {
    Json& lights = root["lights"];
    if (!lights.is_array()) lights = Json::array();
    for (std::size_t i = 0; i < edited.lights.size(); ++i) {
      const Light& after = edited.lights[i];
      if (i >= original.lights.size() || i >= lights.size()) {
        lights.push_back(lightJson(after));
      } else if (original.lights[i].type != after.type) {
        lights[i] = lightJson(after);
      } else if (original.lights[i] != after) {
        patchLight(lights[i], original.lights[i], after);
      }
    }
    while (lights.size() > edited.lights.size()) lights.erase(lights.size() - 1);
  }
  return root.dump(2) + "\n";
}

std::string toJson(const Scene& scene) {
  Json root;
  const Camera& c = scene.camera;
  Json camera;
  camera["type"] = c.type == Camera::Type::Perspective ? "perspective" : "orthographic";
  camera["position"] = array(c.position);
  camera["target"] = array(c.target);
  camera["up"] = array(c.up);
  if (c.type == Camera::Type::Perspective) camera["fovY"] = tidy(c.fovY); else camera["height"] = tidy(c.height);
  camera["near"] = tidy(c.near);
  camera["far"] = tidy(c.far);
  root["camera"] = camera;
  root["ambient"] = array(scene.ambient);
  root["lights"] = Json::array();
  for (const Light& l : scene.lights) root["lights"].push_back(lightJson(l));
  root["materials"] = Json::object();
  for (const auto& [name, m] : scene.materials) {
    Json j;
    j["baseColor"] = array(m.material.baseColor);
    if (!m.texture.empty()) j["texture"] = m.texture;
    j["specular"] = array(m.material.specularColor);
    j["shininess"] = tidy(m.material.shininess);
    root["materials"][name] = j;
  }
  root["objects"] = Json::array();
  for (const SceneObject& o : scene.objects) {
    Json j;
    j["mesh"] = o.mesh;
    if (!o.material.empty()) j["material"] = o.material;
    if (o.matrix) {
      j["matrix"] = Json::array();
      for (int i = 0; i < 16; ++i) j["matrix"].push_back(tidy((*o.matrix)[i / 4][i % 4]));
    } else {
      j["position"] = array(o.position);
      j["rotation"] = array(o.rotation);
      j["scale"] = array(o.scale);
    }
    root["objects"].push_back(j);
  }
  return root.dump(2) + "\n";
}

void writeScene(const std::filesystem::path& path, const Scene& scene) { writeText(path, toJson(scene)); }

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
        throw SceneError({fmt::format("{}: \"{}\" is neither JSON nor a list of numbers", name, value)});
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
    throw SceneError({fmt::format("{}: not a path like lights[0].intensity", name)});
  }
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    if (parts[i][1].length() > 0) {
      walked += (walked.empty() ? "" : ".") + parts[i][1].str();
      if (!node->is_object() || !node->contains(parts[i][1].str())) {
        throw SceneError({fmt::format("{}: the scene has no {}", name, walked)});
      }
      node = &(*node)[parts[i][1].str()];
    } else {
      const std::size_t index = std::stoul(parts[i][2].str());
      if (!node->is_array() || index >= node->size()) {
        throw SceneError({fmt::format("{}: {} has no element {}", name, walked, index)});
      }
      walked += "[" + parts[i][2].str() + "]";
      node = &(*node)[index];
    }
  }
  if (!node->is_object()) throw SceneError({fmt::format("{}: {} is not an object", name, walked)});
  (*node)[parts.back()[1].str()] = parsed;
  Scene edited = parseScene(root.dump(), scene.baseDir, name + "=" + value);
  return edited;
}

}  // namespace lightpack
