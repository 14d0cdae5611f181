// Scene.lights (a LightList: a list of the scene's own Light objects) and Scene.materials (a
// MaterialMap: the materials by name), so that `scene.lights.append(...)` and
// `scene.materials["floor"].roughness = 0.2` change the scene (docs/python.md#scenes).
#include "bindings.hpp"

#include "lightpack/spelling.hpp"

#include <fmt/format.h>
#include <pybind11/stl.h>

#include <algorithm>

namespace lightpack::python {

namespace {

using Handle = std::shared_ptr<EditableScene>;
using LightPointer = std::shared_ptr<Light>;

struct LightList {
  Handle scene;
  std::vector<LightPointer>& lights() const { return scene->lights; }
  // Python's index (negative from the end) as a place in the list; IndexError outside it.
  std::size_t place(py::ssize_t wanted) const {
    const auto size = static_cast<py::ssize_t>(lights().size());
    const py::ssize_t index = wanted < 0 ? wanted + size : wanted;
    if (index < 0 || index >= size) throw py::index_error(fmt::format("light index {} is out of range for {} lights", wanted, size));
    return static_cast<std::size_t>(index);
  }
};

struct MaterialMap {
  Handle scene;
  // The material called `name`; KeyError naming the nearest one there is otherwise.
  std::shared_ptr<SceneMaterial> at(const std::string& name) const {
    const auto found = scene->materials.find(name);
    if (found != scene->materials.end()) return found->second;
    std::vector<std::string> names;
    for (const auto& entry : scene->materials) names.push_back(entry.first);
    const std::string near = closestName(name, names);
    throw py::key_error(fmt::format("no material \"{}\"{}", name, near.empty() ? "" : fmt::format(" (did you mean \"{}\"?)", near)));
  }
  py::list names() const {
    py::list out;
    for (const auto& entry : scene->materials) out.append(entry.first);
    return out;
  }
};

// Python's list methods over the scene's lights; the items are the scene's own Light objects.
void addListMethods(py::class_<LightList>& list) {
  list.def("append", [](const LightList& l, LightPointer light) { l.lights().push_back(std::move(light)); }, py::arg("light").none(false));
  list.def("extend", [](const LightList& l, const std::vector<LightPointer>& more) {
    requireLights(more);
    l.lights().insert(l.lights().end(), more.begin(), more.end());
  }, py::arg("lights"));
  list.def("insert", [](const LightList& l, py::ssize_t i, LightPointer light) {
    const auto size = static_cast<py::ssize_t>(l.lights().size());  // clamped, as list.insert does
    const py::ssize_t at = std::clamp(i < 0 ? i + size : i, py::ssize_t{0}, size);
    l.lights().insert(l.lights().begin() + at, std::move(light));
  }, py::arg("index"), py::arg("light").none(false));
  list.def("pop", [](const LightList& l, py::ssize_t i) {
    const std::size_t at = l.place(i);
    LightPointer light = l.lights()[at];
    l.lights().erase(l.lights().begin() + static_cast<std::ptrdiff_t>(at));
    return light;
  }, py::arg("index") = -1);
  list.def("index", [](const LightList& l, const Light& light) {
    for (std::size_t i = 0; i < l.lights().size(); ++i) {
      if (*l.lights()[i] == light) return i;
    }
    throw py::value_error("the light is not in the scene's lights");
  }, py::arg("light"));
  list.def("remove", [](const LightList& l, const Light& light) {
    auto& lights = l.lights();
    const auto found = std::find_if(lights.begin(), lights.end(), [&](const LightPointer& p) { return *p == light; });
    if (found == lights.end()) throw py::value_error("the light is not in the scene's lights");
    lights.erase(found);
  }, py::arg("light"));
  list.def("clear", [](const LightList& l) { l.lights().clear(); });
}

void addLightList(py::module_& module) {
  py::class_<LightList> list(module, "LightList", "The scene's lights: a list whose items are the scene's own Light objects");
  list.def("__len__", [](const LightList& l) { return l.lights().size(); });
  list.def("__getitem__", [](const LightList& l, py::ssize_t i) { return l.lights()[l.place(i)]; });
  list.def("__getitem__", [](const LightList& l, const py::slice& slice) {
    const py::list all = py::cast(l.lights());
    return py::list(all[slice]);  // a new list, made while `all` is alive
  });
  list.def("__setitem__", [](const LightList& l, py::ssize_t i, LightPointer light) { l.lights()[l.place(i)] = std::move(light); },
           py::arg("index"), py::arg("light").none(false));
  list.def("__delitem__", [](const LightList& l, py::ssize_t i) { l.lights().erase(l.lights().begin() + static_cast<std::ptrdiff_t>(l.place(i))); });
  list.def("__iter__", [](const LightList& l) { return py::iter(py::cast(l.lights())); }, "Over a snapshot of the list");
  list.def("__contains__", [](const LightList& l, const Light& light) {
    return std::any_of(l.lights().begin(), l.lights().end(), [&](const LightPointer& p) { return *p == light; });
  });
  list.def("__eq__", [](const LightList& l, const py::object& other) {
    if (py::isinstance<LightList>(other)) return other.cast<const LightList&>().scene == l.scene || py::list(py::cast(l.lights())).equal(py::list(other));
    const py::list mine = py::cast(l.lights());
    return mine.equal(other);
  });
  addListMethods(list);
  list.def("__repr__", [](const LightList& l) { return py::repr(py::cast(l.lights())).cast<std::string>(); });
}

void addMaterialMap(py::module_& module) {
  py::class_<MaterialMap> map(module, "MaterialMap", "The scene's materials by name; edit a material's attributes in place");
  map.def("__len__", [](const MaterialMap& m) { return m.scene->materials.size(); });
  map.def("__getitem__", &MaterialMap::at);
  map.def("__contains__", [](const MaterialMap& m, const py::object& name) {
    return py::isinstance<py::str>(name) && m.scene->materials.count(name.cast<std::string>()) > 0;
  });
  map.def("__iter__", [](const MaterialMap& m) { return py::iter(m.names()); });
  map.def("keys", &MaterialMap::names);
  map.def("values", [](const MaterialMap& m) {
    py::list out;
    for (const auto& entry : m.scene->materials) out.append(entry.second);
    return out;
  });
  map.def("get", [](const MaterialMap& m, const std::string& name, const py::object& otherwise) -> py::object {
    const auto found = m.scene->materials.find(name);
    return found == m.scene->materials.end() ? otherwise : py::cast(found->second);
  }, py::arg("name"), py::arg("default") = py::none());
  map.def("items", [](const MaterialMap& m) {
    py::list out;
    for (const auto& [name, material] : m.scene->materials) out.append(py::make_tuple(name, material));
    return out;
  });
  map.def("__repr__", [](const MaterialMap& m) { return fmt::format("<lightpack.MaterialMap {}>", py::repr(m.names()).cast<std::string>()); });
}

}  // namespace

void addCollections(py::module_& module) {
  addLightList(module);
  addMaterialMap(module);
}

void addSceneCollections(py::class_<EditableScene, Handle>& scene) {
  scene.def_property("lights", [](const Handle& s) { return LightList{s}; },
                     [](EditableScene& s, const std::vector<LightPointer>& lights) {
                       requireLights(lights);
                       s.lights = lights;
                     },
                     "The scene's lights (a LightList); assign a list of Light to replace them");
  scene.def_property_readonly("materials", [](const Handle& s) { return MaterialMap{s}; }, "The scene's materials by name");
}

}  // namespace lightpack::python
