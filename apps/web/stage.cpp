#include "stage.hpp"

#include "ui/environment_light.hpp"

#include "lightpack/error.hpp"
#include "lightpack/orbit.hpp"
#include "lightpack/gl/gl_api.hpp"

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cstdlib>
#include <cmath>

namespace lightpack::web {

Stage::Stage(const std::string& selector) : context_(gl::createCanvasContext(selector)) {
  view_.setSamples(kDefaultSamples);
  setenv("LIGHTPACK_CACHE_DIR", "", 1);  // no disk cache in a page: its file system is memory
}

void Stage::setSamples(int samples) { view_.setSamples(samples); }

void Stage::show(Scene scene, SceneAssets assets, const std::string& renderer) {
  renderer_.reset();  // the old renderer's GL objects go before the new one's are made
  lastPrefilterMs_ = 0;
  shownPath_.clear();
  scene_ = std::move(scene);
  assets_ = std::move(assets);
  renderer_ = gl::makeRenderer(gl::rendererKindFor(renderer, scene_.lights.size()), scene_, assets_);
  applyEnvironment();
}

void Stage::applyEnvironment() {
  environmentProblem_.clear();
  if (!scene_.environment) return renderer_->setEnvironment(nullptr);
  const SceneEnvironment& wanted = *scene_.environment;
  const std::string path = wanted.file == kNeutralEnvironment ? wanted.file : (scene_.baseDir / wanted.file).string();
  if (path != shownPath_ || !shownMaps_) {  // read and filtered only when the panorama changes, not its sliders
    try {
      // Keyed by the panorama's contents (ui::environmentMaps): the same file in a fresh folder,
      // or the scene's panorama opened again, is not filtered again while this page keeps it.
      shownMaps_ = ui::environmentMaps(wanted, scene_.baseDir);
      shownPath_ = path;
      lastPrefilterMs_ = shownMaps_->prefilterMs();
      std::erase(recentMaps_, shownMaps_);
      recentMaps_.push_back(shownMaps_);
      if (recentMaps_.size() > kKeptEnvironments) recentMaps_.erase(recentMaps_.begin());
    } catch (const Error& e) {  // the scene still shows, with its other lights (and keeps the key)
      shownMaps_.reset();
      shownPath_.clear();
      environmentProblem_ = fmt::format("the environment is not shown: {}", e.what());
      return renderer_->setEnvironment(nullptr);
    }
  }
  renderer_->setEnvironment(shownMaps_, wanted.intensity, wanted.rotation, wanted.background);
}

void Stage::reloadEnvironment() {
  shownPath_.clear();
  if (renderer_) applyEnvironment();
}

void Stage::setLights(std::span<const Light> lights) {
  if (!renderer_) throw Error("no scene is open");
  renderer_->setLights(lights);
  scene_.lights.assign(lights.begin(), lights.end());
}

void Stage::update(const Scene& edited) {
  if (!renderer_) throw Error("no scene is open");
  if (edited.lights != scene_.lights) renderer_->setLights(edited.lights);
  if (edited.ambient != scene_.ambient) renderer_->setAmbient(edited.ambient);
  const bool environmentChanged = edited.environment != scene_.environment;
  scene_ = edited;
  if (environmentChanged) applyEnvironment();
}

void Stage::orbit(float yawDegrees, float pitchDegrees, float zoom) {
  Orbit orbit = Orbit::from(scene_.camera);
  orbit.turn(glm::radians(yawDegrees), glm::radians(pitchDegrees));
  orbit.zoom(std::clamp(zoom, 0.05f, 20.0f));
  scene_.camera = orbit.apply(scene_.camera);
}

void Stage::draw(glm::ivec2 size) {
  if (!renderer_) throw Error("no scene is open");
  view_.draw(*renderer_, scene_.camera, {0, 0, size.x, size.y}, scene_.exposure, scene_.toneMap);
}

const char* Stage::rendererName() const { return renderer_ ? gl::toString(renderer_->kind()) : "none"; }

}  // namespace lightpack::web
