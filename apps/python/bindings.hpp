// The Python module's parts (docs/python.md): each file adds its classes and functions to the
// module; this header holds what they share.
#pragma once

#include "lightpack/enum_names.hpp"
#include "lightpack/error.hpp"
#include "lightpack/scene.hpp"
#include "lightpack/scene_assets.hpp"

#include <glm/vec3.hpp>
#include <pybind11/pybind11.h>

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <type_traits>
#include <string>
#include <vector>

namespace lightpack::python {

namespace py = pybind11;

/// Python writes a vector as any sequence of three numbers (a tuple, a list, a numpy array) and
/// reads it back as a tuple (toTuple).
using Vec3 = std::array<float, 3>;
inline glm::vec3 toGlm(const Vec3& v) { return {v[0], v[1], v[2]}; }
/// A float as Python shows it: the shortest decimal that reads back as the same float (0.03, not
/// 0.029999999329447746).
double tidy(float value);
inline py::tuple toTuple(glm::vec3 v) { return py::make_tuple(tidy(v.x), tidy(v.y), tidy(v.z)); }

/// A vector member of a class Python holds by shared pointer, as a property.
template <class Owner>
void vectorProperty(py::class_<Owner, std::shared_ptr<Owner>>& owner, const char* name, glm::vec3 Owner::*member,
                    const char* doc = "") {
  owner.def_property(name, [member](const Owner& o) { return toTuple(o.*member); },
                     [member](Owner& o, const Vec3& v) { o.*member = toGlm(v); }, doc);
}

/// A float member (or an optional one: None when unset) of a class Python holds by shared pointer, as a property.
template <class Owner, class Value>
void floatProperty(py::class_<Owner, std::shared_ptr<Owner>>& owner, const char* name, Value Owner::*member, const char* doc = "") {
  if constexpr (std::is_same_v<Value, float>) {
    owner.def_property(name, [member](const Owner& o) { return tidy(o.*member); }, [member](Owner& o, float v) { o.*member = v; }, doc);
  } else {
    owner.def_property(name, [member](const Owner& o) { return (o.*member) ? py::cast(tidy(*(o.*member))) : py::none(); },
                       [member](Owner& o, std::optional<float> v) { o.*member = v; }, doc);
  }
}

/// Sets the attributes `kwargs` names on `object` (a constructor's keywords); TypeError for a
/// name the class lacks.
template <class T>
std::shared_ptr<T> withAttributes(std::shared_ptr<T> object, const py::kwargs& kwargs, const char* className) {
  py::object self = py::cast(object);
  for (const auto& item : kwargs) {
    const std::string key = py::str(item.first);
    if (key.empty() || key[0] == '_' || !py::hasattr(self, key.c_str())) {
      throw py::type_error(std::string(className) + "() got an unexpected keyword argument '" + key + "'");
    }
    self.attr(key.c_str()) = item.second;
  }
  return object;
}

/// TypeError when an item of `lights` is None (pybind11 makes it an empty pointer).
inline void requireLights(const std::vector<std::shared_ptr<Light>>& lights) {
  for (std::size_t i = 0; i < lights.size(); ++i) {
    if (!lights[i]) throw py::type_error("lights[" + std::to_string(i) + "] is None, not a lightpack.Light");
  }
}

/// A scene as Python edits it. Lights, materials and the camera are held by shared pointers, so
/// that `scene.lights[0].intensity = 2` changes the scene's light (the Python object *is* that
/// light) and a light kept after the list changed stays valid. `rest` holds everything else;
/// assembled() puts the parts together for the renderer and the writers.
struct EditableScene {
  Scene rest;
  std::shared_ptr<const SceneAssets> assets;  ///< shared by its copies
  std::vector<std::shared_ptr<Light>> lights;
  std::map<std::string, std::shared_ptr<SceneMaterial>> materials;
  std::shared_ptr<Camera> camera;
  std::string path;                   ///< the file it was read from ("" when made from text)
  std::string savedText;              ///< a scene file's text as last read or saved (the minimal-diff save)
  Scene saved;                        ///< ... and the scene it held
  std::vector<std::string> warnings;  ///< the load's warnings
  /// Changes when what a renderer cannot update in place changes (objects, their materials'
  /// choice by variant, the falloff): a renderer made for another serial is made again.
  std::uint64_t serial = 0;

  EditableScene(LoadedScene loaded, std::string fromPath);
  /// A copy whose lights, materials and camera are its own (its assets and renderer serial are shared).
  std::shared_ptr<EditableScene> copy() const;
  Scene assembled() const;
  void renewSerial();
};

/// What a scene file may not hold, checked before a save or a render (Python's setters take any
/// value): every problem of the lights, materials, camera and ambient light, in one InputError.
void requireValid(const Scene& scene);

/// The module's error classes are Python's (lightpack/__init__.py): InputError for lightpack::Error,
/// ContextError for gl::ContextError.
void addErrorTranslation();
void addLights(py::module_& module);
void addReference(py::module_& module);
void addMaterials(py::module_& module);  ///< and cameras
/// LightList and MaterialMap: the scene's lights and materials as Python containers.
void addCollections(py::module_& module);
/// Scene.lights and Scene.materials.
void addSceneCollections(py::class_<EditableScene, std::shared_ptr<EditableScene>>& scene);
void addScenes(py::module_& module);
void addRendering(py::module_& module);

/// The enum value Python names as the scene format does ("gltf", "pbr-neutral"); an InputError
/// naming `what` and the names there are otherwise.
template <class Enum>
Enum named(const std::string& name, const char* what) {
  if (const std::optional<Enum> value = enumNamed<Enum>(name)) return *value;
  throw Error(std::string(what) + " \"" + name + "\" is not one of " + quotedEnumNames<Enum>());
}

/// Emits `message` as a Python UserWarning (shown once per place by default, filterable).
void warn(const std::string& message);

}  // namespace lightpack::python
