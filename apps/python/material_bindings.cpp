// lightpack.Camera and lightpack.Material: a scene's camera and one material's factors, with
// Python's names (docs/python.md#scenes). Each Python object is the scene's own (a shared
// pointer), so editing its attributes edits the scene.
#include "bindings.hpp"

#include "lightpack/material.hpp"

#include <fmt/format.h>
#include <pybind11/stl.h>

namespace lightpack::python {

namespace {


void addCamera(py::module_& module) {
  py::class_<Camera, std::shared_ptr<Camera>> camera(module, "Camera", "A perspective or orthographic camera (docs/scene-format.md#camera)");
  camera.def(py::init([](const py::kwargs& attributes) { return withAttributes(std::make_shared<Camera>(), attributes, "Camera"); }),
             "Camera(**attributes): the scene format's defaults (position (0, 4, 8), target (0, 0, 0), fov_y 45, "
             "near 0.1, far 100), then any attribute by keyword");
  camera.def_property("type", [](const Camera& c) { return std::string(toString(c.type)); },
                      [](Camera& c, const std::string& type) { c.type = named<Camera::Type>(type, "camera type"); },
                      "\"perspective\" or \"orthographic\"");
  vectorProperty(camera, "position", &Camera::position);
  vectorProperty(camera, "target", &Camera::target);
  vectorProperty(camera, "up", &Camera::up);
  floatProperty(camera, "fov_y", &Camera::fovY, "Perspective: the full vertical field of view, degrees");
  floatProperty(camera, "height", &Camera::height, "Orthographic: the visible height, world units");
  floatProperty(camera, "near", &Camera::near);
  floatProperty(camera, "far", &Camera::far);
  camera.def_readwrite("name", &Camera::name);
  camera.def("copy", [](const Camera& c) { return std::make_shared<Camera>(c); }, "An independent copy");
  camera.def("__copy__", [](const Camera& c) { return std::make_shared<Camera>(c); });
  camera.def("__deepcopy__", [](const Camera& c, const py::object&) { return std::make_shared<Camera>(c); });
  camera.def("__eq__", [](const Camera& a, const Camera& b) { return a == b; }, py::is_operator());
  camera.def("__repr__", [](const Camera& c) {
    return fmt::format("<lightpack.Camera {} at ({:g}, {:g}, {:g}) looking at ({:g}, {:g}, {:g})>", toString(c.type), c.position.x,
                       c.position.y, c.position.z, c.target.x, c.target.y, c.target.z);
  });
}


// Material's scalar factors, by their Python name.
void addFactors(py::class_<SceneMaterial, std::shared_ptr<SceneMaterial>>& material) {
  const auto scalar = [&](const char* name, float Material::*member, const char* doc) {
    material.def_property(name, [member](const SceneMaterial& m) { return tidy(m.material.*member); },
                          [member](SceneMaterial& m, float value) { m.material.*member = value; }, doc);
  };
  scalar("shininess", &Material::shininess, "Blinn-Phong's exponent, > 0");
  scalar("metallic", &Material::metallic, "PBR, in [0, 1]");
  scalar("roughness", &Material::roughness, "PBR, perceptual, in [0, 1]");
  scalar("alpha", &Material::alpha, "The base colour's alpha factor, in [0, 1]");
  scalar("ior", &Material::ior, "KHR_materials_ior: ≥ 1, or 0");
  scalar("specular_weight", &Material::specularWeight, "KHR_materials_specular's specularFactor, in [0, 1]");
  scalar("clearcoat", &Material::clearcoat, "KHR_materials_clearcoat's factor, in [0, 1]");
  scalar("clearcoat_roughness", &Material::clearcoatRoughness, "KHR_materials_clearcoat's roughness, in [0, 1]");
  const auto vector = [&](const char* name, glm::vec3 Material::*member, const char* doc) {
    material.def_property(name, [member](const SceneMaterial& m) { return toTuple(m.material.*member); },
                          [member](SceneMaterial& m, const Vec3& v) { m.material.*member = toGlm(v); }, doc);
  };
  vector("base_color", &Material::baseColor, "Linear RGB; multiplies the base colour texture");
  vector("specular_color", &Material::specularColor, "Blinn-Phong's highlight colour");
  vector("emissive", &Material::emissive, "PBR: linear, added as it is");
  vector("specular_tint", &Material::specularTint, "KHR_materials_specular's specularColorFactor");
}

void addMaterial(py::module_& module) {
  py::class_<SceneMaterial, std::shared_ptr<SceneMaterial>> material(
      module, "Material", "One material's factors (docs/scene-format.md#materials); its textures stay as the file gave them");
  material.def(py::init([](const py::kwargs& attributes) { return withAttributes(std::make_shared<SceneMaterial>(), attributes, "Material"); }),
               "Material(**attributes): the scene format's defaults (blinn-phong, base_color (1, 1, 1), shininess 32, "
               "roughness 0.5), then any attribute by keyword");
  material.def_property("model", [](const SceneMaterial& m) { return std::string(toString(m.material.model)); },
                        [](SceneMaterial& m, const std::string& model) { m.material.model = named<ShadingModel>(model, "model"); },
                        "\"blinn-phong\", \"pbr\" or \"unlit\"");
  addFactors(material);
  material.def_property_readonly("texture", [](const SceneMaterial& m) { return m.texture; }, "The base colour texture (\"\": none)");
  material.def("copy", [](const SceneMaterial& m) { return std::make_shared<SceneMaterial>(m); }, "An independent copy");
  material.def("__copy__", [](const SceneMaterial& m) { return std::make_shared<SceneMaterial>(m); });
  material.def("__deepcopy__", [](const SceneMaterial& m, const py::object&) { return std::make_shared<SceneMaterial>(m); });
  material.def("__eq__", [](const SceneMaterial& a, const SceneMaterial& b) { return a == b; }, py::is_operator());
  material.def("__repr__", [](const SceneMaterial& m) {
    const glm::vec3 c = m.material.baseColor;
    return fmt::format("<lightpack.Material {} base_color ({:g}, {:g}, {:g})>", toString(m.material.model), c.r, c.g, c.b);
  });
}

}  // namespace

void addMaterials(py::module_& module) {
  addCamera(module);
  addMaterial(module);
}

}  // namespace lightpack::python
