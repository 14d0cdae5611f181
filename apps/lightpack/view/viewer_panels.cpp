// The viewer's panels: the light list and editor, the material editor, the environment, saving; and the light
// gizmos over the 3D view. Edits are validated before they are applied (the message shows inline
// instead); sliders clamp, never crash.
#include "view/viewer_state.hpp"

#include "ui/wording.hpp"

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/trigonometric.hpp>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <cmath>
#include <vector>

namespace lightpack::view {

namespace {

// The combo's items in the enum's order (its table's), so that an item's index is its value.
template <class Enum>
std::vector<const char*> comboItems() {
  std::vector<const char*> items;
  for (const EnumName<Enum>& row : namesOf(Enum{})) {
    if (!row.alias) items.push_back(row.name);
  }
  return items;
}

// The light's shadow: on or off, and its settings while on (docs/shadows.md#settings).
bool editShadow(Light& light) {
  bool changed = false;
  bool shadowed = light.shadow.has_value();
  if (ImGui::Checkbox("shadow", &shadowed)) {
    light.shadow = shadowed ? std::optional(ShadowSettings{}) : std::nullopt;
    changed = true;
  }
  if (!light.shadow) return changed;
  ShadowSettings& s = *light.shadow;
  changed |= ImGui::SliderInt("map texels", &s.resolution, kMinShadowResolution, 4096, "%d",
                              ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
  changed |= ImGui::SliderFloat("normal offset", &s.normalOffset, 0.0f, 8.0f, "%.2f texels", ImGuiSliderFlags_AlwaysClamp);
  changed |= ImGui::SliderFloat("bias", &s.bias, 0.0f, 8.0f, "%.2f texels", ImGuiSliderFlags_AlwaysClamp);
  return changed;
}

// Edits `light` with widgets; returns true when a widget changed it.
bool editLight(Light& light, LightFalloff falloff) {
  bool changed = false;
  int type = static_cast<int>(light.type);
  const std::vector<const char*> types = comboItems<LightType>();
  if (ImGui::Combo("type", &type, types.data(), static_cast<int>(types.size()))) {
    light.type = static_cast<LightType>(type);
    if (light.type == LightType::Directional) light.attenuation = {}, light.range.reset();
    changed = true;
  }
  if (light.isPositional()) changed |= ImGui::DragFloat3("position", &light.position.x, 0.05f);
  if (light.type != LightType::Point) changed |= ImGui::DragFloat3("direction", &light.direction.x, 0.01f);
  changed |= ImGui::ColorEdit3("color", &light.color.x, ImGuiColorEditFlags_Float | ImGuiColorEditFlags_HDR);
  changed |= ImGui::DragFloat("intensity", &light.intensity, 0.01f, 0.0f, 1000.0f);
  if (light.isPositional()) {
    if (falloff == LightFalloff::ConstantLinearQuadratic) {
      changed |= ImGui::DragFloat3("attenuation", &light.attenuation.constant, 0.001f, 0.0f, 100.0f, "%.4g");
    }
    bool ranged = light.range.has_value();
    if (ImGui::Checkbox("range", &ranged)) {
      light.range = ranged ? std::optional<float>(10.0f) : std::nullopt;
      changed = true;
    }
    if (light.range) {
      ImGui::SameLine();
      changed |= ImGui::DragFloat("##range", &*light.range, 0.05f, 0.01f, 10000.0f);
    }
  }
  changed |= editShadow(light);
  if (light.type == LightType::Spot) {
    changed |= ImGui::DragFloat("outerAngle", &light.outerAngle, 0.1f, 0.1f, 90.0f, "%.3g deg");
    bool fade = light.innerAngle.has_value();
    if (ImGui::Checkbox("fade", &fade)) {
      light.innerAngle = fade ? std::optional<float>(light.outerAngle * 0.75f) : std::nullopt;
      changed = true;
    }
    if (light.innerAngle) {
      ImGui::SameLine();
      changed |= ImGui::DragFloat("innerAngle", &*light.innerAngle, 0.1f, 0.0f, 90.0f, "%.3g deg");
    }
  }
  return changed;
}

// Edits `m` with widgets by its model; true when a widget changed it.
bool editMaterial(Material& m) {
  bool changed = false;
  int model = static_cast<int>(m.model);
  const std::vector<const char*> models = comboItems<ShadingModel>();
  if (ImGui::Combo("model", &model, models.data(), static_cast<int>(models.size()))) {
    m.model = static_cast<ShadingModel>(model);
    changed = true;
  }
  changed |= ImGui::ColorEdit3("base colour", &m.baseColor.x, ImGuiColorEditFlags_Float);
  if (m.model == ShadingModel::Pbr) {
    changed |= ImGui::SliderFloat("metallic", &m.metallic, 0.0f, 1.0f);
    changed |= ImGui::SliderFloat("roughness", &m.roughness, 0.0f, 1.0f);
    changed |= ImGui::SliderFloat("ior", &m.ior, 1.0f, 3.0f);  // KHR_materials_ior (0 is valid too, typed)
    changed |= ImGui::SliderFloat("specular weight", &m.specularWeight, 0.0f, 1.0f);
    changed |= ImGui::ColorEdit3("specular colour", &m.specularTint.x, ImGuiColorEditFlags_Float);
    changed |= ImGui::SliderFloat("clearcoat", &m.clearcoat, 0.0f, 1.0f);  // KHR_materials_clearcoat
    changed |= ImGui::SliderFloat("clearcoat roughness", &m.clearcoatRoughness, 0.0f, 1.0f);
  } else if (m.model == ShadingModel::BlinnPhong) {  // an unlit material has its base colour alone
    changed |= ImGui::ColorEdit3("specular", &m.specularColor.x, ImGuiColorEditFlags_Float);
    changed |= ImGui::DragFloat("shininess", &m.shininess, 0.5f, 0.5f, 4096.0f, "%.3g");
  }
  m.baseColor = glm::max(m.baseColor, glm::vec3(0));  // clamp, never invalid
  m.specularColor = glm::max(m.specularColor, glm::vec3(0));
  m.shininess = std::max(m.shininess, 0.5f);
  m.specularTint = glm::max(m.specularTint, glm::vec3(0));
  if (m.ior != 0) m.ior = std::max(m.ior, 1.0f);
  return changed;
}

void materialPanel(Viewer& v) {
  if (v.scene.materials.empty()) return;
  ImGui::Separator();
  if (ImGui::BeginCombo("material", v.material.empty() ? "(choose one to edit)" : v.material.c_str())) {
    for (const auto& entry : v.scene.materials) {
      if (ImGui::Selectable(entry.first.c_str(), entry.first == v.material)) v.material = entry.first;
    }
    ImGui::EndCombo();
  }
  if (const auto it = v.scene.materials.find(v.material); it != v.scene.materials.end()) {
    v.materialsChanged |= editMaterial(it->second.material);
  }
}

// KHR_materials_variants: which one is shown.
void variantPanel(Viewer& v) {
  if (v.scene.materialVariants.empty()) return;
  ImGui::Separator();
  if (ImGui::BeginCombo("material variant", v.variant.empty() ? "(the file's own)" : v.variant.c_str())) {
    if (ImGui::Selectable("(the file's own)", v.variant.empty())) v.showVariant("");
    for (const std::string& name : v.scene.materialVariants) {
      if (ImGui::Selectable(name.c_str(), name == v.variant)) v.showVariant(name);
    }
    ImGui::EndCombo();
  }
}

void lightPanel(Viewer& v) {
  ImGui::Text("%s%s", v.path().c_str(), v.dirty() ? " (unsaved changes)" : "");
  ImGui::Text("%s, %s renderer", ui::count(v.scene.lights.size(), "light").c_str(), gl::toString(v.kind));
  ImGui::DragFloat3("ambient", &v.scene.ambient.x, 0.001f, 0.0f, 10.0f);
  v.scene.ambient = glm::max(v.scene.ambient, glm::vec3(0));  // clamp, never invalid
  ImGui::Checkbox("solo selected", &v.solo);
  ImGui::SameLine();
  ImGui::Checkbox("light-count heat map", &v.heatMap);
  ImGui::Checkbox("shadow maps", &v.shadowMaps);
  if (v.shadowMaps && !v.shadowSummary.empty()) {
    ImGui::SameLine();
    ImGui::TextUnformatted(v.shadowSummary.c_str());
  }
  ImGui::Separator();
  for (std::size_t i = 0; i < v.scene.lights.size(); ++i) {
    const Light& l = v.scene.lights[i];
    const std::string label = fmt::format("{}: {} ({:.2g}, {:.2g}, {:.2g}) x {:.3g}", i, toString(l.type), l.color.x,
                                          l.color.y, l.color.z, l.intensity);
    if (ImGui::Selectable(label.c_str(), v.selected == static_cast<int>(i))) v.select(static_cast<int>(i));
  }
  if (ImGui::Button("add point light")) {
    Light added = Light::point(v.orbit.target + glm::vec3(0, 2, 0));
    if (v.scene.lightFalloff == LightFalloff::ConstantLinearQuadratic) added.withAttenuation(1, 0.09f, 0.032f);
    v.scene.lights.push_back(added);
    v.select(static_cast<int>(v.scene.lights.size()) - 1);
  }
  if (v.selected >= 0) {
    ImGui::SameLine();
    if (ImGui::Button("duplicate")) {
      v.scene.lights.push_back(v.scene.lights[static_cast<std::size_t>(v.selected)]);
      v.select(static_cast<int>(v.scene.lights.size()) - 1);
    }
    ImGui::SameLine();
    if (ImGui::Button("remove")) {
      v.scene.lights.erase(v.scene.lights.begin() + v.selected);
      v.select(-1);
    }
  }
  if (v.selected >= 0) {
    ImGui::Separator();
    ImGui::Text("light %d", v.selected);
    if (editLight(v.draft, v.scene.lightFalloff)) {
      // Applied only when valid; otherwise the message shows and the scene keeps its light.
      const auto problems = validate(v.draft, v.scene.lightFalloff);
      v.draftProblem = problems.empty() ? "" : describe(v.selected, problems.front());
      if (problems.empty()) v.scene.lights[static_cast<std::size_t>(v.selected)] = v.draft;
    }
    if (!v.draftProblem.empty()) ImGui::TextColored({1, 0.4f, 0.4f, 1}, "%s (not applied)", v.draftProblem.c_str());
  }
}

// The environment light (docs/environment.md): a panorama by name (relative to the scene's folder,
// or "neutral"; "none" takes it away), its intensity, rotation and background. A glTF file's
// default studio is edited as shown, never saved.
void environmentPanel(Viewer& v) {
  ImGui::Separator();
  std::optional<SceneEnvironment>& edited = v.scene.environment || !v.rigEnvironment ? v.scene.environment : v.rigEnvironment;
  ImGui::SetNextItemWidth(200);
  ImGui::InputText("##panorama", &v.environmentDraft);
  ImGui::SameLine();
  if (ImGui::Button("environment") && !v.environmentDraft.empty()) {
    if (v.environmentDraft == "none") {
      edited.reset();
    } else {
      SceneEnvironment next = edited.value_or(SceneEnvironment{});
      next.file = v.environmentDraft;
      edited = next;
    }
  }
  if (!edited) {
    ImGui::TextUnformatted("no environment: type a .hdr or .exr, or neutral");
    return;
  }
  ImGui::Text("%s", edited->file.c_str());
  ImGui::DragFloat("intensity##environment", &edited->intensity, 0.01f, 0.0f, 64.0f);
  edited->intensity = std::max(edited->intensity, 0.0f);  // clamp, never invalid
  ImGui::SliderFloat("rotation##environment", &edited->rotation, -180.0f, 180.0f, "%.0f deg");
  static const std::vector<const char*> backgrounds = comboItems<Background>();
  int background = static_cast<int>(edited->background);
  if (ImGui::Combo("background", &background, backgrounds.data(), static_cast<int>(backgrounds.size()))) {
    edited->background = static_cast<Background>(background);
  }
}

void savePanel(Viewer& v) {
  ImGui::Separator();
  if (ImGui::Button("save")) v.save(v.path());
  ImGui::SameLine();
  ImGui::SetNextItemWidth(200);
  ImGui::InputText("##saveas", &v.saveAsPath);
  ImGui::SameLine();
  if (ImGui::Button("save as") && !v.saveAsPath.empty()) v.save(v.saveAsPath);
  if (!v.status.empty()) ImGui::TextUnformatted(v.status.c_str());
}

}  // namespace

void drawGizmos(const Viewer& v, const Camera& camera, glm::ivec4 rect, glm::ivec2 window) {
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  const float aspect = static_cast<float>(rect.z) / static_cast<float>(std::max(rect.w, 1));
  const glm::mat4 viewProj = camera.projection(aspect) * camera.view();
  auto screen = [&](glm::vec3 p, ImVec2& out) {
    const glm::vec4 clip = viewProj * glm::vec4(p, 1);
    if (clip.w <= 1e-4f) return false;
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    out = {static_cast<float>(rect.x) + (ndc.x * 0.5f + 0.5f) * static_cast<float>(rect.z),
           static_cast<float>(window.y - rect.y - rect.w) + (0.5f - ndc.y * 0.5f) * static_cast<float>(rect.w)};
    return true;
  };
  for (std::size_t i = 0; i < v.scene.lights.size(); ++i) {
    const Light& l = v.scene.lights[i];
    const glm::vec3 c = glm::clamp(l.color, 0.0f, 1.0f);
    const ImU32 colour = ImGui::ColorConvertFloat4ToU32({c.x, c.y, c.z, 1});
    const bool chosen = static_cast<int>(i) == v.selected;
    if (l.type == LightType::Directional) {
      // An arrow along the sun's rays, ending at the orbit target.
      ImVec2 a, b;
      const glm::vec3 d = glm::normalize(l.direction);
      if (screen(v.orbit.target - 2.0f * d, a) && screen(v.orbit.target, b)) {
        draw->AddLine(a, b, colour, chosen ? 3.0f : 1.5f);
        draw->AddCircleFilled(b, 4, colour);
      }
      continue;
    }
    ImVec2 p;
    if (!screen(l.position, p)) continue;
    draw->AddCircleFilled(p, chosen ? 8.0f : 5.0f, colour);
    draw->AddCircle(p, chosen ? 10.0f : 6.0f, IM_COL32(255, 255, 255, 200));
    draw->AddText({p.x + 8, p.y - 8}, IM_COL32(255, 255, 255, 220), std::to_string(i).c_str());
    if (l.type == LightType::Spot) {
      // The cone: the axis, and the outer circle one unit along it.
      const glm::vec3 axis = glm::normalize(l.direction);
      const glm::vec3 side = glm::normalize(glm::cross(axis, std::abs(axis.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0)));
      const glm::vec3 up = glm::cross(side, axis);
      const float r = std::tan(glm::radians(std::min(l.outerAngle, 89.0f)));
      ImVec2 tip;
      if (screen(l.position + axis, tip)) draw->AddLine(p, tip, colour, 1.5f);
      ImVec2 previous{};
      for (int k = 0; k <= 32; ++k) {
        const float a = glm::two_pi<float>() * static_cast<float>(k) / 32;
        ImVec2 q;
        if (!screen(l.position + axis + r * (std::cos(a) * side + std::sin(a) * up), q)) continue;
        if (k > 0) draw->AddLine(previous, q, colour, 1.0f);
        if (k % 8 == 0) draw->AddLine(p, q, colour, 1.0f);
        previous = q;
      }
    }
  }
}

void viewerPanel(Viewer& v) {
  lightPanel(v);
  variantPanel(v);
  materialPanel(v);
  environmentPanel(v);
  savePanel(v);
}

}  // namespace lightpack::view
