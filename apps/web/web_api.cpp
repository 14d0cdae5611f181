// lightpack.js's JavaScript API (embind), what the pages in web/ call: one class per page. Each
// takes the page's settings as [[NAME, VALUE], ...] in URL order (the desktop tools' --set
// names), and answers in JSON; a call that fails returns its message (field "error", or the
// string itself for draw and set) instead of throwing into JavaScript.
#include "stage.hpp"

#include "explore/attenuation_model.hpp"
#include "explore/spotlight_model.hpp"
#include "ui/exit_codes.hpp"

#include "lightpack/gltf.hpp"
#include "lightpack/error.hpp"
#include "lightpack/packing.hpp"
#include "lightpack/scene_io.hpp"

#include <emscripten/bind.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace lightpack::web {

namespace {

using nlohmann::json;

json vec4(const glm::vec4& v) { return json::array({v.x, v.y, v.z, v.w}); }

json packedJson(const PackedLight& p) {
  return {{"position", vec4(p.position)}, {"color", vec4(p.color)}, {"spotDirection", vec4(p.spotDirection)},
          {"attenuation", vec4(p.attenuation)}};
}

json curvesJson(const std::vector<float>& xs, const std::vector<ui::Series>& curves) {
  json out = json::array();
  for (const ui::Series& c : curves) out.push_back({{"name", c.name}, {"dashed", c.dashed}, {"values", c.values}});
  return {{"xs", xs}, {"curves", out}};
}

// Applies [[NAME, VALUE], ...] to a default State with the model's apply(); the first bad
// setting's message goes to `error` (the others still apply).
template <class State, class Apply>
State stateFrom(const std::string& settingsJson, Apply apply, std::string& error) {
  State state;
  const json settings = json::parse(settingsJson, nullptr, /*allow_exceptions=*/false);
  if (!settings.is_array()) {
    error = "the settings must be [[NAME, VALUE], ...]";
    return state;
  }
  for (const auto& pair : settings) {
    try {
      apply(state, pair.at(0).get<std::string>(), pair.at(1).get<std::string>());
    } catch (const std::exception& e) {
      if (error.empty()) error = e.what();
    }
  }
  return state;
}

// A light the sliders made: shown when valid, else the last valid one stays and `error` says why.
void showIfValid(const Light& candidate, Light& shown, std::string& error) {
  const auto problems = validate(candidate);
  if (problems.empty()) shown = candidate;
  else if (error.empty()) error = describe(0, problems.front()) + " (not applied)";
}

json markersJson(const std::vector<ui::Marker>& markers) {
  json out = json::array();
  for (const ui::Marker& m : markers) out.push_back({{"x", m.x}, {"label", m.label}});
  return out;
}

json settingsJson(const std::vector<std::pair<std::string, std::string>>& settings) {
  json out = json::array();
  for (const auto& [name, value] : settings) out.push_back({name, value});
  return out;
}

std::string drawOn(Stage& stage, int width, int height) {
  try {
    stage.draw({width, height});
    return "";
  } catch (const std::exception& e) {
    return e.what();
  }
}

}  // namespace

/// What both explorer pages share: a stage lit by one light, drawing, and the scene as JSON.
class ExplorerPage {
 public:
  std::string draw(int width, int height) { return drawOn(stage_, width, height); }
  std::string sceneJson() const { return toJson(stage_.scene()); }

 protected:
  ExplorerPage(const std::string& selector, const Scene& scene) : stage_(selector), shown_(scene.lights.at(0)) {
    stage_.show(scene, builtinAssets(scene), "forward");
  }
  // Shows `candidate` when valid (else the last valid light stays, and `error` says why).
  void show(const Light& candidate, std::string& error) {
    showIfValid(candidate, shown_, error);
    stage_.setLights(std::span(&shown_, 1));
  }
  Stage stage_;
  Light shown_;
};

/// The attenuation explorer (attenuation.html).
class AttenuationPage : public ExplorerPage {
 public:
  explicit AttenuationPage(const std::string& selector)
      : ExplorerPage(selector, explore::attenuation::planeScene(explore::attenuation::lightOf({}))) {}

  std::string update(const std::string& settings) {
    namespace model = explore::attenuation;
    std::string error;
    const auto state = stateFrom<model::State>(settings, model::apply, error);
    show(model::lightOf(state), error);
    const std::vector<float> xs = ui::samples(0, std::max(state.maxDistance, 1e-3f), 257);
    json out = curvesJson(xs, model::curvesFor(shown_, xs));
    const model::Preset* preset = model::currentPreset(state);
    out.update({{"error", error}, {"settings", settingsJson(model::settingsOf(state))},
                {"preset", preset ? json(preset->range) : json()}, {"packed", packedJson(pack(shown_))},
                {"designMarkers", markersJson(model::designMarkers(state))}, {"designChanged", state.design && !model::currentDesign(state)},
                {"below256", model::fallsBelow(shown_, 1.0f / 256)}, {"below1024", model::fallsBelow(shown_, 1.0f / 1024)}});
    json presets = json::array();
    for (const model::Preset& p : model::presets()) presets.push_back({{"range", p.range}, {"terms", {p.a0, p.a1, p.a2}}});
    out["presets"] = presets;
    return out.dump();
  }
};

/// The spotlight explorer (spotlight.html).
class SpotlightPage : public ExplorerPage {
 public:
  explicit SpotlightPage(const std::string& selector)
      : ExplorerPage(selector, explore::spotlight::stageScene(explore::spotlight::lightOf({}))) {}

  std::string update(const std::string& settings) {
    namespace model = explore::spotlight;
    std::string error;
    auto state = stateFrom<model::State>(settings, model::apply, error);
    state.innerAngle = std::min(state.innerAngle, state.outerAngle);  // as the desktop's slider keeps it
    show(model::lightOf(state), error);
    const std::vector<float> xs = ui::samples(0, 90, 361);  // every quarter degree
    json out = curvesJson(xs, model::curvesFor(shown_, xs));
    const PackedLight packed = pack(shown_);
    out.update({{"error", error}, {"settings", settingsJson(model::settingsOf(state))}, {"packed", packedJson(packed)},
                {"inner", shown_.effectiveInnerAngle()}, {"outer", shown_.outerAngle},
                {"cosInner", packed.color.w}, {"cosOuter", packed.spotDirection.w},
                {"designMarkers", markersJson(model::designMarkers(state))}, {"designChanged", state.design && !model::currentDesign(state)}});
    return out.dump();
  }
};

/// The scene viewer (viewer.html): scene files the page wrote into the module's file system.
class ViewerPage {
 public:
  explicit ViewerPage(const std::string& selector) : stage_(selector) {}

  /// Opens a scene JSON or glTF file; answers {"error"} or {"scene", "renderer", "warnings",
  /// "environmentPrefilterMs"}.
  std::string open(const std::string& path, const std::string& renderer) {
    try {
      LoadedScene loaded = loadSceneFile(path);
      const bool studioByDefault = isUnlit(loaded.scene) && isGltfPath(path);  // as `lightpack view` lights it
      if (studioByDefault) {  // (docs/environment.md)
        loaded.scene.environment = SceneEnvironment{kNeutralEnvironment};
        loaded.warnings.push_back("the file has no lights: lit by the neutral studio environment, as glTF viewers light it");
      } else if (isUnlit(loaded.scene)) {
        addDefaultLights(loaded.scene);
        loaded.warnings.push_back("the scene has no lights: lit by the default rig, a key and a fill light");
      }
      stage_.show(std::move(loaded.scene), std::move(loaded.assets), renderer);
      if (!stage_.environmentProblem().empty()) {
        loaded.warnings.push_back(stage_.environmentProblem());
        if (studioByDefault) {  // no studio: the default rig, rather than a black picture
          Scene rigged = stage_.scene();
          rigged.environment.reset();
          addDefaultLights(rigged);
          stage_.update(rigged);
          loaded.warnings.push_back("lit by the default rig instead, a key and a fill light");
        }
      }
      return json{{"error", ""}, {"warnings", loaded.warnings}, {"renderer", stage_.rendererName()},
                  {"environmentPrefilterMs", stage_.lastPrefilterMs()},
                  {"scene", json::parse(toJson(stage_.scene()))}}.dump();
    } catch (const std::exception& e) {
      return json{{"error", e.what()}}.dump();
    }
  }
  /// NAME=VALUE on the open scene (the scene format's paths: "lights[1].intensity",
  /// "camera.position"); "" or the message.
  std::string set(const std::string& name, const std::string& value) {
    try {
      stage_.update(applySetting(stage_.scene(), name, value));
      return "";
    } catch (const std::exception& e) {
      return e.what();
    }
  }
  void orbit(float yawDegrees, float pitchDegrees, float zoom) {
    if (stage_.hasScene()) stage_.orbit(yawDegrees, pitchDegrees, zoom);
  }
  std::string draw(int width, int height) { return drawOn(stage_, width, height); }
  std::string sceneJson() const { return stage_.hasScene() ? toJson(stage_.scene()) : ""; }
  /// Why the environment is not shown (after an edit of it), or "": a note, not an error.
  std::string environmentProblem() const { return stage_.environmentProblem(); }
  /// After the page replaced the environment's file: read it again.
  void reloadEnvironment() {
    if (stage_.hasScene()) stage_.reloadEnvironment();
  }
  /// Samples per pixel (1 or 4); "" or the message.
  std::string setSamples(int samples) {
    try {
      stage_.setSamples(samples);
      return "";
    } catch (const std::exception& e) {
      return e.what();
    }
  }

 private:
  Stage stage_;
};

EMSCRIPTEN_BINDINGS(lightpack) {
  using emscripten::class_;
  using emscripten::base;
  class_<ExplorerPage>("ExplorerPage")
      .function("draw", &ExplorerPage::draw)
      .function("sceneJson", &ExplorerPage::sceneJson);
  class_<AttenuationPage, base<ExplorerPage>>("AttenuationPage")
      .constructor<std::string>()
      .function("update", &AttenuationPage::update);
  class_<SpotlightPage, base<ExplorerPage>>("SpotlightPage")
      .constructor<std::string>()
      .function("update", &SpotlightPage::update);
  class_<ViewerPage>("ViewerPage")
      .constructor<std::string>()
      .function("open", &ViewerPage::open)
      .function("set", &ViewerPage::set)
      .function("orbit", &ViewerPage::orbit)
      .function("draw", &ViewerPage::draw)
      .function("setSamples", &ViewerPage::setSamples)
      .function("environmentProblem", &ViewerPage::environmentProblem)
      .function("reloadEnvironment", &ViewerPage::reloadEnvironment)
      .function("sceneJson", &ViewerPage::sceneJson);
}

}  // namespace lightpack::web
