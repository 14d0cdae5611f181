#include "lightpack/material.hpp"

#include <fmt/format.h>

#include <cmath>

namespace lightpack {

namespace {

bool finite(glm::vec3 c) { return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z); }

void checkColor(std::vector<Problem>& problems, const char* field, glm::vec3 c) {
  if (!finite(c)) {
    problems.push_back({field, fmt::format("({:g}, {:g}, {:g}) is not finite", c.x, c.y, c.z)});
  } else if (c.x < 0 || c.y < 0 || c.z < 0) {
    problems.push_back({field, fmt::format("({:g}, {:g}, {:g}) has a negative component", c.x, c.y, c.z)});
  }
}

void checkUnit(std::vector<Problem>& problems, const char* field, float v) {
  if (!std::isfinite(v)) problems.push_back({field, fmt::format("{:g} is not finite", v)});
  else if (v < 0 || v > 1) problems.push_back({field, fmt::format("{:g} is outside [0, 1]", v)});
}

}  // namespace

std::vector<Problem> validate(const Material& m) {
  std::vector<Problem> problems;
  checkColor(problems, "baseColor", m.baseColor);
  checkUnit(problems, "alpha", m.alpha);
  if (!std::isfinite(m.alphaCutoff) || m.alphaCutoff < 0) {
    problems.push_back({"alphaCutoff", fmt::format("{:g} must be a number ≥ 0", m.alphaCutoff)});
  }
  if (m.model == ShadingModel::Unlit) return problems;  // the base colour and alpha are all it has
  if (m.model == ShadingModel::BlinnPhong) {
    checkColor(problems, "specular", m.specularColor);
    if (!std::isfinite(m.shininess)) {
      problems.push_back({"shininess", fmt::format("{:g} is not finite", m.shininess)});
    } else if (m.shininess <= 0) {
      problems.push_back({"shininess", fmt::format("{:g} must be greater than 0 (pow(0, 0) is undefined)",
                                                   m.shininess)});
    }
    return problems;
  }
  checkUnit(problems, "metallic", m.metallic);
  checkUnit(problems, "roughness", m.roughness);
  checkColor(problems, "emissive", m.emissive);
  if (!std::isfinite(m.normalScale)) problems.push_back({"normalScale", fmt::format("{:g} is not finite", m.normalScale)});
  checkUnit(problems, "occlusionStrength", m.occlusionStrength);
  if (!std::isfinite(m.ior) || !(m.ior >= 1 || m.ior == 0)) {
    problems.push_back({"ior", fmt::format("{:g} must be ≥ 1, or 0 (KHR_materials_ior)", m.ior)});
  }
  checkUnit(problems, "specularWeight", m.specularWeight);
  checkColor(problems, "specularColor", m.specularTint);
  checkUnit(problems, "clearcoat", m.clearcoat);
  checkUnit(problems, "clearcoatRoughness", m.clearcoatRoughness);
  if (!std::isfinite(m.clearcoatNormalScale)) {
    problems.push_back({"clearcoatNormalScale", fmt::format("{:g} is not finite", m.clearcoatNormalScale)});
  }
  return problems;
}

glm::vec3 dielectricF0(const Material& m) {
  const float r = (m.ior - 1) / (m.ior + 1);
  return r * r * m.specularTint;
}

}  // namespace lightpack
