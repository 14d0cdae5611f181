// lightpack.Scene: a scene file (JSON or glTF) loaded with its assets, its lights, materials and
// camera edited as attributes, saved with the minimal diff; convert and read_image
// (docs/python.md#scenes).
#include "bindings.hpp"

#include "lightpack/file_io.hpp"
#include "lightpack/gltf.hpp"
#include "lightpack/image_io.hpp"
#include "lightpack/panorama.hpp"
#include "lightpack/scene_io.hpp"
#include "lightpack/spelling.hpp"
#include "lightpack/tone_mapping.hpp"

#include <fmt/format.h>
#include <glm/vector_relational.hpp>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>

namespace lightpack::python {

EditableScene::EditableScene(LoadedScene loaded, std::string fromPath)
    : rest(std::move(loaded.scene)), assets(std::make_shared<const SceneAssets>(std::move(loaded.assets))), path(std::move(fromPath)), warnings(std::move(loaded.warnings)) {
  for (const Light& light : rest.lights) lights.push_back(std::make_shared<Light>(light));
  for (const auto& [name, material] : rest.materials) materials[name] = std::make_shared<SceneMaterial>(material);
  camera = std::make_shared<Camera>(rest.camera);
  rest.lights.clear();
  rest.materials.clear();
  renewSerial();
}

std::shared_ptr<EditableScene> EditableScene::copy() const {
  auto out = std::make_shared<EditableScene>(*this);
  for (auto& light : out->lights) light = std::make_shared<Light>(*light);
  for (auto& entry : out->materials) entry.second = std::make_shared<SceneMaterial>(*entry.second);
  out->camera = std::make_shared<Camera>(*camera);
  return out;
}

void requireValid(const Scene& scene) {
  std::vector<std::string> problems;
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    for (const Problem& problem : validate(scene.lights[i], scene.lightFalloff)) problems.push_back(describe(static_cast<int>(i), problem));
  }
  for (const auto& [name, material] : scene.materials) {
    for (const Problem& problem : validate(material.material)) {
      problems.push_back(fmt::format("materials[\"{}\"]: {} {}", name, problem.field, problem.detail));
    }
  }
  for (const Problem& problem : validate(scene.camera)) problems.push_back("camera: " + problem.field + " " + problem.detail);
  const glm::vec3 a = scene.ambient;
  if (!(glm::all(glm::greaterThanEqual(a, glm::vec3(0))) && std::isfinite(a.x + a.y + a.z))) {
    problems.push_back(fmt::format("ambient ({}, {}, {}) must be finite and ≥ 0", a.x, a.y, a.z));
  }
  if (!problems.empty()) throw SceneError(problems);
}

double tidy(float value) { return std::stod(fmt::format("{}", value)); }

Scene EditableScene::assembled() const {
  Scene scene = rest;
  for (const auto& light : lights) scene.lights.push_back(*light);
  for (const auto& [name, material] : materials) scene.materials[name] = *material;
  scene.camera = *camera;
  return scene;
}

void EditableScene::renewSerial() {
  static std::atomic<std::uint64_t> next{1};
  serial = next++;
}

namespace {

using Handle = std::shared_ptr<EditableScene>;

std::string readSceneText(const std::filesystem::path& path) {
  return readFileCapped({path, std::max(kMaxSceneFileBytes, kMaxGltfFileBytes), "scene file"});
}

Handle loadScene(const std::filesystem::path& path, const std::string& shading, const std::optional<std::string>& variant) {
  SceneLoadOptions options;
  options.gltfShading = named<ShadingModel>(shading, "shading");
  if (options.gltfShading == ShadingModel::Unlit) throw Error("shading \"unlit\" must be \"pbr\" or \"blinn-phong\" (unlit is a material's own choice)");
  auto scene = std::make_shared<EditableScene>(loadSceneFile(path, options), path.string());
  for (const std::string& warning : scene->warnings) warn(warning);
  if (variant) selectVariant(scene->rest, *variant);
  if (!isGltfPath(path)) {
    scene->savedText = readSceneText(path);
    scene->saved = scene->assembled();
  }
  return scene;
}

Handle sceneFromJson(const std::string& json, const std::filesystem::path& baseDir) {
  std::vector<std::string> warnings;
  Scene scene = parseScene(json, baseDir, "<json>", &warnings);
  SceneAssets assets = loadAssets(scene, "<json>");
  auto out = std::make_shared<EditableScene>(LoadedScene{std::move(scene), std::move(assets), std::move(warnings)}, "");
  for (const std::string& warning : out->warnings) warn(warning);
  out->savedText = json;
  out->saved = out->assembled();
  return out;
}

// Writes the scene: glTF by its extension, else scene JSON, changing only what was edited in
// the text it was read from (updateSceneJson), its paths rebased for another folder.
void saveScene(EditableScene& s, const std::filesystem::path& target, bool embed) {
  const Scene scene = s.assembled();
  requireValid(scene);  // a file lightpack would refuse to read is not written
  if (isGltfPath(target)) {
    for (const std::string& warning : writeGltf(scene, *s.assets, target, embed)) warn(warning);
    return;
  }
  if (lowercaseExtension(target) != ".json") {
    throw Error(fmt::format("{}: a scene saves as .json (a scene file), .gltf or .glb", target.string()));
  }
  if (isGltfPath(s.path)) {
    throw Error(fmt::format("{}: a glTF scene saves as .gltf or .glb (its meshes live in the glTF file)", target.string()));
  }
  checkFolderExists(target);
  const std::filesystem::path folder = target.parent_path().empty() ? "." : target.parent_path();
  const std::filesystem::path base = scene.baseDir.empty() ? "." : scene.baseDir;
  const Scene written = std::filesystem::equivalent(folder, base) ? scene : rebased(scene, folder);
  const std::string text = s.savedText.empty() ? toJson(written) : updateSceneJson(s.savedText, s.saved, written);
  writeText(target, text);
  if (!s.path.empty() && std::filesystem::weakly_canonical(target) == std::filesystem::weakly_canonical(s.path)) {
    s.savedText = text;
    s.saved = scene;
  }
}

std::string reprOf(const EditableScene& s) {
  const auto count = [](std::size_t n, const char* what) { return fmt::format("{} {}{}", n, what, n == 1 ? "" : "s"); };
  return fmt::format("<lightpack.Scene {}: {}, {}, {}>", s.path.empty() ? "(from JSON)" : "'" + s.path + "'",
                     count(s.lights.size(), "light"), count(s.rest.objects.size(), "object"), count(s.materials.size(), "material"));
}

// The environment's fields as Python properties; setting one on a scene without an environment
// is an InputError (set `environment` first).
SceneEnvironment& environmentOf(EditableScene& s) {
  if (!s.rest.environment) throw Error("the scene has no environment (set scene.environment = \"neutral\" or a panorama file first)");
  return *s.rest.environment;
}

void addEnvironment(py::class_<EditableScene, Handle>& scene) {
  scene.def_property(
      "environment", [](const EditableScene& s) { return s.rest.environment ? std::optional(s.rest.environment->file) : std::nullopt; },
      [](EditableScene& s, const std::optional<std::string>& file) {
        if (!file) return s.rest.environment.reset();
        if (!s.rest.environment) s.rest.environment = SceneEnvironment{};
        s.rest.environment->file = *file;
      },
      "The environment light: \"neutral\" (the built-in studio), a .hdr/.exr panorama relative to the scene's folder, or None");
  // Without an environment these read None; setting one then is an InputError.
  const auto read = [](const EditableScene& s, auto field) { return s.rest.environment ? py::cast(field(*s.rest.environment)) : py::none(); };
  scene.def_property("environment_intensity", [read](const EditableScene& s) { return read(s, [](auto& e) { return tidy(e.intensity); }); },
                     [](EditableScene& s, float value) {
                       if (!(value >= 0) || !std::isfinite(value)) throw Error(fmt::format("environment_intensity {} must be a number ≥ 0", value));
                       environmentOf(s).intensity = value;
                     }, "Scales the environment's radiance, ≥ 0 (None without an environment)");
  scene.def_property("environment_rotation", [read](const EditableScene& s) { return read(s, [](auto& e) { return tidy(e.rotation); }); },
                     [](EditableScene& s, float degrees) { environmentOf(s).rotation = degrees; }, "Degrees about +Y (None without an environment)");
  scene.def_property("background", [read](const EditableScene& s) { return read(s, [](auto& e) { return std::string(nameOf(e.background)); }); },
                     [](EditableScene& s, const std::string& name) { environmentOf(s).background = named<Background>(name, "background"); },
                     "\"none\", \"color\", \"sharp\" or \"blurred\" (None without an environment)");
}

void addScalars(py::class_<EditableScene, Handle>& scene) {
  scene.def_property("camera", [](const EditableScene& s) { return s.camera; },
                     [](EditableScene& s, const std::shared_ptr<Camera>& camera) {
                       if (!camera) throw py::type_error("camera is None, not a lightpack.Camera");
                       s.camera = camera;
                     });
  scene.def_property("ambient", [](const EditableScene& s) { return toTuple(s.rest.ambient); },
                     [](EditableScene& s, const Vec3& v) {
                       for (const float c : v) {
                         if (!(c >= 0) || !std::isfinite(c)) throw Error(fmt::format("ambient ({}, {}, {}) must be finite and ≥ 0", v[0], v[1], v[2]));
                       }
                       s.rest.ambient = toGlm(v);
                     }, "The constant ambient light, linear RGB, each ≥ 0");
  scene.def_property("exposure", [](const EditableScene& s) { return tidy(s.rest.exposure); },
                     [](EditableScene& s, float ev) {
                       if (const std::string problem = exposureProblem(ev); !problem.empty()) throw Error("exposure " + problem);
                       s.rest.exposure = ev;
                     }, "EV: 8-bit output is scaled by 2^EV");
  scene.def_property("tone_map", [](const EditableScene& s) { return std::string(toString(s.rest.toneMap)); },
                     [](EditableScene& s, const std::string& name) { s.rest.toneMap = named<ToneMapper>(name, "tone_map"); },
                     "\"none\", \"pbr-neutral\" or \"aces\" (8-bit output)");
  scene.def_property_readonly("light_falloff", [](const EditableScene& s) { return std::string(toString(s.rest.lightFalloff)); });
  scene.def_property_readonly("path", [](const EditableScene& s) { return s.path; });
  scene.def_property_readonly("warnings", [](const EditableScene& s) { return s.warnings; }, "What the load warned about");
  scene.def_property_readonly("cameras", [](const EditableScene& s) {
    std::vector<std::shared_ptr<Camera>> out;
    for (const Camera& camera : s.rest.cameras) out.push_back(std::make_shared<Camera>(camera));
    return out;
  }, "A glTF file's cameras, in node order, as copies (scene.camera = scene.cameras[1] renders from another); [] for a scene file");
  scene.def_property_readonly("variants", [](const EditableScene& s) { return s.rest.materialVariants; },
                              "KHR_materials_variants: the variants' names");
  scene.def_property_readonly("objects", [](const EditableScene& s) {
    py::list out;
    for (const SceneObject& o : s.rest.objects) out.append(py::dict(py::arg("name") = o.name, py::arg("mesh") = o.mesh, py::arg("material") = o.material));
    return out;
  }, "Each object's name, mesh and material (read-only)");
}

void addMethods(py::class_<EditableScene, Handle>& scene) {
  scene.def_static("load", &loadScene, py::arg("path"), py::kw_only(), py::arg("shading") = "pbr", py::arg("variant") = py::none(),
                   "Reads a scene file (.json) or glTF (.gltf, .glb) with its meshes and textures; warnings become "
                   "Python warnings. shading: how glTF materials import (\"pbr\" or \"blinn-phong\").");
  scene.def_static("from_json", &sceneFromJson, py::arg("text"), py::kw_only(), py::arg("base_dir") = ".",
                   "A scene from scene-file text; its files are relative to base_dir.");
  scene.def("save", &saveScene, py::arg("path"), py::kw_only(), py::arg("embed") = false,
            "Writes the scene: .json keeps every line it did not change as the file had it; .gltf/.glb as convert writes them.");
  scene.def("to_json", [](const EditableScene& s) {
    if (isGltfPath(s.path)) throw Error(s.path + ": a glTF scene has no scene-file text (its meshes live in the glTF file)");
    return toJson(s.assembled());
  }, "The scene as scene-file text (the writer's layout; save() keeps the file's own)");
  scene.def("copy", &EditableScene::copy, "A copy with lights, materials and a camera of its own");
  scene.def("__copy__", &EditableScene::copy);
  scene.def("__deepcopy__", [](const EditableScene& s, const py::object&) { return s.copy(); });
  scene.def("select_variant", [](EditableScene& s, const std::string& name) {
    selectVariant(s.rest, name);
    s.renewSerial();
  }, py::arg("name"), "Gives each object its material under a KHR_materials_variants variant");
  scene.def("__repr__", &reprOf);
}

}  // namespace

void addScenes(py::module_& module) {
  addCollections(module);
  py::class_<EditableScene, Handle> scene(module, "Scene", "A scene with its meshes and textures (docs/python.md#scenes)");
  addSceneCollections(scene);
  addScalars(scene);
  addEnvironment(scene);
  addMethods(scene);
  module.def("convert", [](const std::filesystem::path& source, const std::filesystem::path& output, const std::optional<std::string>& variant, bool embed) {
    if (!isGltfPath(output)) throw Error(fmt::format("output \"{}\" must end in .gltf or .glb", output.string()));
    LoadedScene loaded = loadSceneFile(source);
    if (variant) selectVariant(loaded.scene, *variant);
    return writeGltf(loaded.scene, loaded.assets, output, embed);
  }, py::arg("source"), py::arg("output"), py::kw_only(), py::arg("variant") = py::none(), py::arg("embed") = false,
  "lightpack convert: a scene as glTF 2.0; returns the warnings (what glTF cannot express).");
  module.def("read_image", [](const std::filesystem::path& path) {
    const std::string extension = lowercaseExtension(path);
    if (extension != ".png" && extension != ".pfm" && extension != ".exr" && extension != ".hdr") {
      throw Error(fmt::format("{}: read_image reads .png, .pfm, .exr and .hdr", path.string()));
    }
    const Image image = extension == ".png" ? readPng8(path) : extension == ".pfm" ? readPfm(path) : loadPanorama(path);
    py::array_t<float> out({image.height, image.width, 4});
    std::copy(image.rgba.begin(), image.rgba.end(), out.mutable_data());
    return out;
  }, py::arg("path"), "A .png (its 8-bit values / 255, still sRGB), or a .pfm, .exr or .hdr (linear), as H × W × 4 float32, top row first.");
}

}  // namespace lightpack::python
