// The CPU reference over numpy arrays (docs/python.md#the-cpu-reference): the lights' factors and
// the shaded colour at many points in one call, the functions the shaders are tested against
// (include/lightpack/shading.hpp, pbr.hpp), element by element.
#include "bindings.hpp"

#include "lightpack/packing.hpp"
#include "lightpack/pbr.hpp"
#include "lightpack/shading.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <vector>

namespace lightpack::python {

namespace {

using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;
using Shape = std::vector<py::ssize_t>;

Shape shapeOf(const FloatArray& array) { return Shape(array.shape(), array.shape() + array.ndim()); }

// The shape of an array of points (... × 3) without its last axis; an InputError naming `what` otherwise.
Shape pointsShape(const FloatArray& points, const char* what) {
  const Shape shape = shapeOf(points);
  if (shape.empty() || shape.back() != 3) throw Error(fmt::format("{} must have shape (..., 3); got ({})", what, fmt::join(shape, ", ")));
  return Shape(shape.begin(), shape.end() - 1);
}

glm::vec3 pointAt(const float* data, py::ssize_t i) { return {data[3 * i], data[3 * i + 1], data[3 * i + 2]}; }

// f(d) of one light at each distance (docs/lighting-model.md#one-loop-for-every-light).
FloatArray distanceFactors(const Light& light, const FloatArray& distances, const std::string& falloff) {
  const LightFalloff chosen = named<LightFalloff>(falloff, "falloff");
  const PackedLight packed = pack(light, 0, chosen);
  FloatArray out(shapeOf(distances));
  const float* d = distances.data();
  float* f = out.mutable_data();
  for (py::ssize_t i = 0; i < distances.size(); ++i) {
    if (!(d[i] >= 0) || !std::isfinite(d[i])) throw Error(fmt::format("distances[{}] is {}: distances are finite and ≥ 0", i, d[i]));
    f[i] = distanceFactor(packed, d[i], chosen);
  }
  return out;
}

// The spot factor (`spot`) or the whole weight k (distance × spot) of one light at each point.
FloatArray pointFactors(const Light& light, const FloatArray& points, const std::string& falloff, bool spotOnly) {
  const LightFalloff chosen = named<LightFalloff>(falloff, "falloff");
  const PackedLight packed = pack(light, 0, chosen);
  FloatArray out(pointsShape(points, "points"));
  const float* p = points.data();
  float* k = out.mutable_data();
  for (py::ssize_t i = 0; i < out.size(); ++i) {
    glm::vec3 L;
    const float weight = lightFactor(packed, pointAt(p, i), chosen, L);
    k[i] = spotOnly ? spotFactor(packed, L, chosen) : weight;
  }
  return out;
}

std::vector<PackedLight> packAll(const std::vector<std::shared_ptr<Light>>& lights, LightFalloff falloff) {
  std::vector<PackedLight> out;
  for (std::size_t i = 0; i < lights.size(); ++i) out.push_back(pack(*lights[i], static_cast<int>(i), falloff));
  return out;
}

// One fragment's linear colour under the material's own model.
glm::vec3 shadeOne(glm::vec3 P, glm::vec3 N, glm::vec3 eye, const Material& material, glm::vec3 ambient,
                   const std::vector<PackedLight>& lights, LightFalloff falloff) {
  switch (material.model) {
    case ShadingModel::BlinnPhong: return shade(SurfacePoint{P, N, glm::vec3(1)}, eye, material, ambient, lights, falloff);
    case ShadingModel::Pbr: return shadePbr(P, N, eye, untexturedSurface(material), ambient, lights, falloff);
    case ShadingModel::Unlit: break;
  }
  return shadeUnlit(material, glm::vec3(1));
}

FloatArray shadedColors(const FloatArray& points, const FloatArray& normals, const Vec3& eye, const SceneMaterial& material,
                        const std::vector<std::shared_ptr<Light>>& lights, const Vec3& ambient, const std::string& falloff) {
  const Shape shape = pointsShape(points, "points");
  const bool oneNormal = normals.ndim() == 1;
  if (pointsShape(normals, "normals") != shape && !oneNormal) {
    throw Error("normals must have the shape of points, or be one normal (3,)");
  }
  requireLights(lights);
  for (const Problem& problem : validate(material.material)) throw Error("material: " + problem.field + " " + problem.detail);
  const LightFalloff chosen = named<LightFalloff>(falloff, "falloff");
  const std::vector<PackedLight> packed = packAll(lights, chosen);
  FloatArray out(shapeOf(points));
  const float *p = points.data(), *n = normals.data();
  float* rgb = out.mutable_data();
  for (py::ssize_t i = 0; i < points.size() / 3; ++i) {
    const glm::vec3 c = shadeOne(pointAt(p, i), pointAt(n, oneNormal ? 0 : i), toGlm(eye), material.material, toGlm(ambient),
                                 packed, chosen);
    rgb[3 * i] = c.r, rgb[3 * i + 1] = c.g, rgb[3 * i + 2] = c.b;
  }
  return out;
}

}  // namespace

void addReference(py::module_& module) {
  const char* lecture = "constant-linear-quadratic";
  module.def("distance_factor", &distanceFactors, py::arg("light").none(false), py::arg("distances"), py::kw_only(),
             py::arg("falloff") = lecture,
             "The light's distance factor at each distance (any shape): the lecture's min(1, 1 / (d (d A2 + A1) + A0)) "
             "rebased to 0 at its range, or glTF's 1 / d² windowed by it.");
  module.def("spot_factor", [](const Light& l, const FloatArray& p, const std::string& f) { return pointFactors(l, p, f, true); },
             py::arg("light").none(false), py::arg("points"), py::kw_only(), py::arg("falloff") = lecture,
             "The spot factor at each point (points: ... × 3; the result: ...): 1 inside the inner cone, 0 outside "
             "the outer, linear in cosine between (squared for glTF); 1 for a light that is not a spot.");
  module.def("light_factor", [](const Light& l, const FloatArray& p, const std::string& f) { return pointFactors(l, p, f, false); },
             py::arg("light").none(false), py::arg("points"), py::kw_only(), py::arg("falloff") = lecture,
             "The weight k = distance factor × spot factor of the light at each point.");
  module.def("shade", &shadedColors, py::arg("points"), py::arg("normals"), py::arg("eye"), py::arg("material").none(false), py::arg("lights"),
             py::kw_only(), py::arg("ambient") = Vec3{0, 0, 0}, py::arg("falloff") = lecture,
             "The linear colour (... × 3) of an untextured surface at each point, seen from `eye`, under `lights` and "
             "a constant `ambient`: Blinn-Phong, PBR or unlit as the material says (docs/lighting-model.md).");
}

}  // namespace lightpack::python
