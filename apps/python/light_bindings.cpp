// lightpack.Light: the light value type (include/lightpack/light.hpp) with Python's names,
// validate and pack (docs/python.md#the-light-model).
#include "bindings.hpp"

#include "lightpack/light.hpp"
#include "lightpack/packing.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <optional>
#include <sstream>

namespace lightpack::python {

namespace {

using Attenuation3 = std::array<float, 3>;

// What every kind of light takes by keyword.
void setCommon(Light& light, const Vec3& color, float intensity, bool shadow, const std::string& name) {
  light.color = toGlm(color);
  light.intensity = intensity;
  if (shadow) light.shadow = ShadowSettings{};
  light.name = name;
}

std::shared_ptr<Light> pointLight(const Vec3& position, const Vec3& color, float intensity, const Attenuation3& attenuation,
                                  std::optional<float> range, bool shadow, const std::string& name) {
  auto light = std::make_shared<Light>(Light::point(toGlm(position)));
  setCommon(*light, color, intensity, shadow, name);
  light->attenuation = {attenuation[0], attenuation[1], attenuation[2]};
  light->range = range;
  return light;
}

std::shared_ptr<Light> spotLight(const Vec3& position, const Vec3& direction, float outerAngle, std::optional<float> innerAngle,
                                 const Vec3& color, float intensity, const Attenuation3& attenuation,
                                 std::optional<float> range, bool shadow, const std::string& name) {
  auto light = pointLight(position, color, intensity, attenuation, range, shadow, name);
  light->type = LightType::Spot;
  light->direction = toGlm(direction);
  light->outerAngle = outerAngle;
  light->innerAngle = innerAngle;
  return light;
}

std::shared_ptr<Light> directionalLight(const Vec3& direction, const Vec3& color, float intensity, bool shadow,
                                        const std::string& name) {
  auto light = std::make_shared<Light>(Light::directional(toGlm(direction)));
  setCommon(*light, color, intensity, shadow, name);
  return light;
}

std::string reprOf(const Light& light) {
  std::ostringstream text;
  text << "<lightpack.Light " << light << (light.name.empty() ? "" : " '" + light.name + "'") << ">";
  return text.str();
}

// The light's problems as validate() words them: "innerAngle 35° is larger than outerAngle 30°".
std::vector<std::string> problemsOf(const Light& light, const std::string& falloff) {
  std::vector<std::string> out;
  for (const Problem& problem : validate(light, named<LightFalloff>(falloff, "falloff"))) {
    out.push_back(problem.field + " " + problem.detail);
  }
  return out;
}

// The lights' vec4s as the shader receives them: N × 4 × 4, rows position, color,
// spotDirection, attenuation (docs/light-layouts.md).
py::array_t<float> packed(const std::vector<std::shared_ptr<Light>>& lights, const std::string& falloff) {
  requireLights(lights);
  const LightFalloff chosen = named<LightFalloff>(falloff, "falloff");
  py::array_t<float> out({static_cast<py::ssize_t>(lights.size()), py::ssize_t{4}, py::ssize_t{4}});
  auto cells = out.mutable_unchecked<3>();
  for (std::size_t i = 0; i < lights.size(); ++i) {
    const PackedLight light = pack(*lights[i], static_cast<int>(i), chosen);
    for (int row = 0; row < kLightArrayCount; ++row) {
      const glm::vec4& v = field(light, static_cast<LightArray>(row));
      for (int c = 0; c < 4; ++c) cells(static_cast<py::ssize_t>(i), row, c) = v[c];
    }
  }
  return out;
}

void addConstructors(py::class_<Light, std::shared_ptr<Light>>& light) {
  const Attenuation3 none{1, 0, 0};
  const Vec3 white{1, 1, 1};
  light.def_static("point", &pointLight, py::arg("position"), py::kw_only(), py::arg("color") = white,
                   py::arg("intensity") = 1.0f, py::arg("attenuation") = none, py::arg("range") = py::none(),
                   py::arg("shadow") = false, py::arg("name") = "",
                   "A point light at `position`. attenuation = (A0, A1, A2) of f = min(1, 1 / (A2 d² + A1 d + A0)); "
                   "range: where f is rebased to reach 0.");
  light.def_static("spot", &spotLight, py::arg("position"), py::arg("direction"), py::kw_only(), py::arg("outer_angle") = 45.0f,
                   py::arg("inner_angle") = py::none(), py::arg("color") = white, py::arg("intensity") = 1.0f,
                   py::arg("attenuation") = none, py::arg("range") = py::none(), py::arg("shadow") = false,
                   py::arg("name") = "",
                   "A spotlight at `position` shining along `direction`; half-angles in degrees, inner_angle None: a hard edge.");
  light.def_static("directional", &directionalLight, py::arg("direction"), py::kw_only(), py::arg("color") = white,
                   py::arg("intensity") = 1.0f, py::arg("shadow") = false, py::arg("name") = "",
                   "A directional light (the sun) whose rays travel along `direction`.");
}

void addProperties(py::class_<Light, std::shared_ptr<Light>>& light) {
  light.def_property("type", [](const Light& l) { return std::string(toString(l.type)); },
                     [](Light& l, const std::string& type) { l.type = named<LightType>(type, "type"); },
                     "\"point\", \"spot\" or \"directional\"");
  vectorProperty(light, "position", &Light::position, "World position (positional lights)");
  vectorProperty(light, "direction", &Light::direction, "The way the light travels (spot, directional)");
  vectorProperty(light, "color", &Light::color, "Linear RGB, each ≥ 0");
  floatProperty(light, "intensity", &Light::intensity, "Scales color; ≥ 0");
  light.def_property("attenuation", [](const Light& l) { return py::make_tuple(tidy(l.attenuation.constant), tidy(l.attenuation.linear), tidy(l.attenuation.quadratic)); },
                     [](Light& l, const Attenuation3& a) { l.attenuation = {a[0], a[1], a[2]}; },
                     "(A0, A1, A2) of f = min(1, 1 / (A2 d² + A1 d + A0))");
  floatProperty(light, "range", &Light::range, "Where a positional light reaches 0 (None: no range)");
  floatProperty(light, "outer_angle", &Light::outerAngle, "Spot half-angle, degrees, in (0, 90]");
  floatProperty(light, "inner_angle", &Light::innerAngle, "Where the spot's fade begins, degrees (None: a hard edge)");
  light.def_property("shadow", [](const Light& l) { return l.shadow.has_value(); },
                     [](Light& l, bool on) {
                       if (!on) l.shadow.reset();
                       else if (!l.shadow) l.shadow = ShadowSettings{};
                     },
                     "Whether the light casts shadows (a scene file's settings are kept while it does)");
  light.def_readwrite("name", &Light::name);
}

}  // namespace

void addLights(py::module_& module) {
  py::class_<Light, std::shared_ptr<Light>> light(module, "Light",
                                                  "One light, as scene files and the lecture describe it (docs/lighting-model.md). "
                                                  "Make one with Light.point, Light.spot or Light.directional.");
  addConstructors(light);
  addProperties(light);
  light.def("copy", [](const Light& l) { return std::make_shared<Light>(l); }, "An independent copy");
  light.def("__repr__", &reprOf);
  light.def("__eq__", [](const Light& a, const Light& b) { return a == b; }, py::is_operator());
  light.def("__copy__", [](const Light& l) { return std::make_shared<Light>(l); });
  light.def("__deepcopy__", [](const Light& l, const py::object&) { return std::make_shared<Light>(l); });
  module.def("validate", &problemsOf, py::arg("light").none(false), py::kw_only(), py::arg("falloff") = "constant-linear-quadratic",
             "Every rule of docs/lighting-model.md#validation the light breaks, as sentences; [] when it is valid.");
  module.def("pack", &packed, py::arg("lights"), py::kw_only(), py::arg("falloff") = "constant-linear-quadratic",
             "The lights as the shader receives them: an N × 4 × 4 float32 array, rows position, color, "
             "spotDirection, attenuation (docs/light-layouts.md). Raises InputError for an invalid light.");
}

}  // namespace lightpack::python
