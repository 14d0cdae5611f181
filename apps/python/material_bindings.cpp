// lightpack.Camera and lightpack.Material: a scene's camera and one material's factors, with
// Python's names (docs/python.md#scenes). Each Python object is the scene's own (a shared
// pointer), so editing its attributes edits the scene.
#include "bindings.hpp"

#include "lightpack/material.hpp"

#include <fmt/format.h>
#include <pybind11/stl.h>

namespace lightpack::python {

namespace {

std::shared_ptr<Camera> makeCamera(const Vec3& position, const Vec3& target, const Vec3& up, float fovY, float nearPlane,
                                   float farPlane) {
  auto camera = std::make_shared<Camera>();
  camera->position = toGlm(position), camera->target = toGlm(target), camera->up = toGlm(up);
  camera->fovY = fovY, camera->near = nearPlane, camera->far = farPlane;
  return camera;
}

void addCamera(py::module_& module) {
  py::class_<Camera, std::shared_ptr<Camera>> camera(module, "Camera", "A perspective or orthographic camera (docs/scene-format.md#camera)");
  camera.def(py::init(&makeCamera), py::kw_only(), py::arg("position") = Vec3{0, 4, 8}, py::arg("target") = Vec3{0, 0, 0},
             py::arg("up") = Vec3{0, 1, 0}, py::arg("fov_y") = 45.0f, py::arg("near") = 0.1f, py::arg("far") = 100.0f);
  camera.def_property("type", [](const Camera& c) { return std::string(toString(c.type)); },
                      [](Camera& c, const std::string& type) { c.type = named<Camera::Type>(type, "camera type"); },
                      "\"perspective\" or \"orthographic\"");
  vectorProperty(camera, "position", &Camera::position);
  vectorProperty(camera, "target", &Camera::target);
  vectorProperty(camera, "up", &Camera::up);
  camera.def_readwrite("fov_y", &Camera::fovY, "Perspective: the full vertical field of view, degrees");
  camera.def_readwrite("height", &Camera::height, "Orthographic: the visible height, world units");
  camera.def_readwrite("near", &Camera::near);
  camera.def_readwrite("far", &Camera::far);
  camera.def_readwrite("name", &Camera::name);
  camera.def("copy", [](const Camera& c) { return std::make_shared<Camera>(c); }, "An independent copy");
  camera.def("__repr__", [](const Camera& c) {
    return fmt::format("<lightpack.Camera {} at ({:g}, {:g}, {:g}) looking at ({:g}, {:g}, {:g})>", toString(c.type), c.position.x,
                       c.position.y, c.position.z, c.target.x, c.target.y, c.target.z);
  });
}

std::shared_ptr<SceneMaterial> makeMaterial(const std::string& model, const Vec3& baseColor, float metallic, float roughness,
                                            const Vec3& specularColor, float shininess) {
  auto material = std::make_shared<SceneMaterial>();
  Material& m = material->material;
  m.model = named<ShadingModel>(model, "model");
  m.baseColor = toGlm(baseColor), m.metallic = metallic, m.roughness = roughness;
  m.specularColor = toGlm(specularColor), m.shininess = shininess;
  return material;
}

// Material's scalar factors, by their Python name.
void addFactors(py::class_<SceneMaterial, std::shared_ptr<SceneMaterial>>& material) {
  const auto scalar = [&](const char* name, float Material::*member, const char* doc) {
    material.def_property(name, [member](const SceneMaterial& m) { return m.material.*member; },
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
  material.def(py::init(&makeMaterial), py::kw_only(), py::arg("model") = "blinn-phong", py::arg("base_color") = Vec3{1, 1, 1},
               py::arg("metallic") = 0.0f, py::arg("roughness") = 0.5f, py::arg("specular_color") = Vec3{0, 0, 0},
               py::arg("shininess") = 32.0f);
  material.def_property("model", [](const SceneMaterial& m) { return std::string(toString(m.material.model)); },
                        [](SceneMaterial& m, const std::string& model) { m.material.model = named<ShadingModel>(model, "model"); },
                        "\"blinn-phong\", \"pbr\" or \"unlit\"");
  addFactors(material);
  material.def_property_readonly("texture", [](const SceneMaterial& m) { return m.texture; }, "The base colour texture (\"\": none)");
  material.def("copy", [](const SceneMaterial& m) { return std::make_shared<SceneMaterial>(m); }, "An independent copy");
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
