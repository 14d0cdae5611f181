// lightpack explore attenuation: the lecture's attenuation explorer. Sliders for A0, A1, A2, the
// light's colour, intensity, height and range; the plot of f(d) = min(1, 1 / (d (d A2 + A1) + A0))
// with the clamp visible and the range-rebased curve; where the light falls below 1/256 and
// 1/1024; presets by range; a lit plane through the library's renderer; the packed vec4s.
#include "ui/exit_codes.hpp"
#include "explore/explorers.hpp"
#include "ui/plot.hpp"
#include "ui/tool_window.hpp"

#include "lightpack/clustering.hpp"
#include "lightpack/error.hpp"
#include "lightpack/gl/renderer.hpp"
#include "lightpack/packing.hpp"
#include "lightpack/shading.hpp"

#include <fmt/format.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <memory>

namespace lightpack::explore {

namespace {

// The widely used constant / linear / quadratic table by range (Ogre3D's point light
// attenuation table, as LearnOpenGL reprints it). "Range" is the distance the table's authors
// chose for each row; the readouts show where each row really falls below 1/256 and 1/1024.
struct Preset {
  const char* range;
  float a0, a1, a2;
};
constexpr Preset kPresets[] = {
    {"7", 1, 0.7f, 1.8f},         {"13", 1, 0.35f, 0.44f},      {"20", 1, 0.22f, 0.20f},
    {"32", 1, 0.14f, 0.07f},      {"50", 1, 0.09f, 0.032f},     {"65", 1, 0.07f, 0.017f},
    {"100", 1, 0.045f, 0.0075f},  {"160", 1, 0.027f, 0.0028f},  {"200", 1, 0.022f, 0.0019f},
    {"325", 1, 0.014f, 0.0007f},  {"600", 1, 0.007f, 0.0002f},  {"3250", 1, 0.0014f, 0.000007f}};

struct State {
  float a0 = 1, a1 = 0.09f, a2 = 0.032f;  // the "50" preset
  glm::vec3 color{1, 0.9f, 0.75f};
  float intensity = 1;
  float height = 1.0f;
  float range = 0;  // 0: no range
  float maxDistance = 60;
};

Light lightOf(const State& s) {
  Light light = Light::point({0, s.height, 0}).withColor(s.color).withIntensity(s.intensity).withAttenuation(s.a0, s.a1, s.a2);
  if (s.range > 0) light.range = s.range;
  return light;
}

// The preset whose terms the state has, or nullptr.
const Preset* currentPreset(const State& s) {
  for (const Preset& p : kPresets) {
    if (p.a0 == s.a0 && p.a1 == s.a1 && p.a2 == s.a2) return &p;
  }
  return nullptr;
}

// A preset's terms, and a plot that reaches its range (so the curve never hugs the axis).
void usePreset(State& s, const Preset& p) {
  s.a0 = p.a0, s.a1 = p.a1, s.a2 = p.a2;
  s.maxDistance = std::stof(p.range);
}

void apply(State& s, const std::string& name, const std::string& value) {
  if (name == "A0") s.a0 = ui::parseFloat(name, value);
  else if (name == "A1") s.a1 = ui::parseFloat(name, value);
  else if (name == "A2") s.a2 = ui::parseFloat(name, value);
  else if (name == "color") s.color = ui::parseVec3(name, value);
  else if (name == "intensity") s.intensity = ui::parseFloat(name, value);
  else if (name == "height") s.height = ui::parseFloat(name, value);
  else if (name == "range") s.range = ui::parseFloat(name, value);
  else if (name == "maxDistance") s.maxDistance = ui::parseFloat(name, value);
  else if (name == "preset") {
    for (const Preset& p : kPresets) {
      if (value == p.range) {
        usePreset(s, p);
        return;
      }
    }
    throw ui::UsageError(fmt::format("--set preset={}: presets are 7, 13, 20, 32, 50, 65, 100, 160, 200, 325, 600, 3250", value));
  } else {
    throw ui::UsageError(fmt::format("--set {}: unknown control (A0, A1, A2, color, intensity, height, range, "
                                      "maxDistance, preset)", name));
  }
  if (!(s.maxDistance > 0)) throw ui::UsageError("--set maxDistance must be greater than 0");
}

// The curves of the plot, from the CPU reference: the plain factor f(d) first (no colour), and
// beside the lecture's the glTF falloff of the same range (KHR_lights_punctual: 1 / d² with its
// range window, no clamp), as the shader computes each.
std::vector<ui::Curve> curvesFor(const Light& light, const std::vector<float>& distances) {
  ui::Curve f{"f", IM_COL32(255, 200, 80, 255), {}};
  ui::Curve unclamped{"unclamped", IM_COL32(150, 150, 150, 255), {}, true};
  ui::Curve rebased{"rebased", IM_COL32(90, 200, 255, 255), {}};
  ui::Curve gltf{"gltf", IM_COL32(230, 110, 230, 255), {}, true};
  const PackedLight packed = pack(light);
  const Light inverseSquare = Light::point(light.position).withIntensity(light.intensity);
  Light windowed = inverseSquare;
  windowed.range = light.range;
  const PackedLight packedGltf = pack(windowed, 0, LightFalloff::Gltf);
  const Attenuation& a = light.attenuation;
  for (float d : distances) {
    f.values.push_back(attenuationAt(a, d));
    unclamped.values.push_back(1.0f / std::max(d * (d * a.quadratic + a.linear) + a.constant, 1e-30f));
    rebased.values.push_back(distanceFactor(packed, d));
    gltf.values.push_back(distanceFactor(packedGltf, d, LightFalloff::Gltf));
  }
  std::vector<ui::Curve> curves{f, unclamped};
  if (light.range) curves.push_back(rebased);
  curves.push_back(gltf);
  return curves;
}

// Where the light as the shader applies it (rebased when it has a range) times its brightest
// channel falls below `fraction`: closed form without a range, bisection within it.
float fallsBelow(const Light& light, float fraction) {
  if (!light.range) return distanceWhereBelow(light, fraction);
  const PackedLight packed = pack(light);
  const glm::vec3 radiance = light.color * light.intensity;
  const float brightest = std::max({radiance.x, radiance.y, radiance.z});
  if (brightest * distanceFactor(packed, 0) < fraction) return 0;
  float lo = 0, hi = *light.range;  // the rebased factor is 0 at the range, and decreasing
  for (int i = 0; i < 60; ++i) {
    const float mid = (lo + hi) / 2;
    (brightest * distanceFactor(packed, mid) < fraction ? hi : lo) = mid;
  }
  return hi;
}

Scene planeScene(const Light& light) {
  Scene scene;
  scene.camera.position = {0, 7, 11};
  scene.camera.target = {0, 0, 0};
  scene.camera.fovY = 45;
  scene.ambient = glm::vec3(0.02f);
  scene.materials["floor"] = SceneMaterial{.material = blinnPhong(glm::vec3(0.85f), glm::vec3(0.25f), 32)};
  SceneObject plane;
  plane.mesh = "plane";
  plane.material = "floor";
  plane.scale = {30, 1, 30};
  scene.objects.push_back(plane);
  scene.lights = {light};
  return scene;
}

}  // namespace

int runAttenuationExplorer(const ui::ScriptOptions& script) {
  State state;
  for (const auto& [name, value] : ui::parseSets(script.sets)) apply(state, name, value);
  Light shown = requireValidStart(lightOf(state));

  const std::vector<float> distances = ui::samples(0, state.maxDistance, 257);
  if (!script.plotCsv.empty()) ui::writeCsv(script.plotCsv, "distance", distances, curvesFor(shown, distances));

  ui::ToolWindow window("lightpack: attenuation explorer", {1280, 720}, script);
  ExplorerStage stage(planeScene(shown));
  constexpr float kPanel = 460;

  while (window.beginFrame()) {
    const glm::ivec2 size = window.framebufferSize();
    ui::beginSidePanel("Attenuation", kPanel, size);
    ImGui::TextWrapped("f = min(1, 1 / (d (d A2 + A1) + A0)): Horner's rule, clamped to at most 1. "
                       "gltf: KHR_lights_punctual's 1 / d² with its range window, for comparison.");
    const Preset* preset = currentPreset(state);
    const std::string label = preset ? fmt::format("range {}", preset->range) : "custom";
    if (ImGui::BeginCombo("preset", label.c_str())) {
      for (const Preset& p : kPresets) {
        if (ImGui::Selectable(fmt::format("range {} : ({:g}, {:g}, {:g})", p.range, p.a0, p.a1, p.a2).c_str(), &p == preset)) {
          usePreset(state, p);
        }
      }
      ImGui::EndCombo();
    }
    ImGui::SliderFloat("A0 constant", &state.a0, 0.0f, 10.0f, "%.4g", ImGuiSliderFlags_Logarithmic);
    ImGui::SliderFloat("A1 linear", &state.a1, 0.0f, 2.0f, "%.4g", ImGuiSliderFlags_Logarithmic);
    ImGui::SliderFloat("A2 quadratic", &state.a2, 0.0f, 2.0f, "%.5g", ImGuiSliderFlags_Logarithmic);
    ImGui::ColorEdit3("color", &state.color.x);
    ImGui::SliderFloat("intensity", &state.intensity, 0.0f, 20.0f, "%.3g");
    ImGui::SliderFloat("height", &state.height, 0.05f, 10.0f, "%.3g");
    ImGui::SliderFloat("range (0 = none)", &state.range, 0.0f, 200.0f, "%.3g");
    ImGui::SliderFloat("plot to", &state.maxDistance, 1.0f, 500.0f, "%.3g", ImGuiSliderFlags_Logarithmic);

    showIfValid(lightOf(state), shown);

    const std::vector<float> xs = ui::samples(0, std::max(state.maxDistance, 1e-3f), 257);
    ui::plot("f(d)", xs, curvesFor(shown, xs), 1.5f, {}, {kPanel - 20, 220}, "distance");
    const float below256 = fallsBelow(shown, 1.0f / 256), below1024 = fallsBelow(shown, 1.0f / 1024);
    ImGui::Text("f x max(color x intensity) < 1/256  beyond d = %.4g", below256);
    ImGui::Text("f x max(color x intensity) < 1/1024 beyond d = %.4g", below1024);
    ImGui::Separator();
    ui::showPackedLight(pack(shown));
    ImGui::End();

    stage.finishFrame(window, shown, kPanel, script);
  }
  return ui::kSuccess;
}

}  // namespace lightpack::explore
