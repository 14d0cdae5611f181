#include "stage.hpp"

#include "lightpack/error.hpp"
#include "lightpack/gl/gl_api.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

namespace lightpack::web {

Stage::Stage(const std::string& selector) : context_(gl::createCanvasContext(selector)) {}

void Stage::show(Scene scene, SceneAssets assets, const std::string& renderer) {
  renderer_.reset();  // the old renderer's GL objects go before the new one's are made
  scene_ = std::move(scene);
  assets_ = std::move(assets);
  renderer_ = gl::makeRenderer(gl::rendererKindFor(renderer, scene_.lights.size()), scene_, assets_);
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
  scene_ = edited;
}

void Stage::orbit(float yawDegrees, float pitchDegrees, float zoom) {
  Camera& camera = scene_.camera;
  const glm::vec3 up = glm::normalize(camera.up);
  glm::vec3 offset = camera.position - camera.target;
  const float distance = glm::length(offset);
  // Pitch: keep the direction at least 1° from straight up or down (the view would flip).
  const float elevation = std::asin(std::clamp(glm::dot(offset / distance, up), -1.0f, 1.0f));
  const float limit = glm::radians(89.0f);
  const float pitch = std::clamp(elevation + glm::radians(pitchDegrees), -limit, limit) - elevation;
  const glm::vec3 side = glm::normalize(glm::cross(up, offset));
  offset = glm::angleAxis(pitch, -side) * offset;
  offset = glm::angleAxis(glm::radians(yawDegrees), up) * offset;
  camera.position = camera.target + offset * std::clamp(zoom, 0.05f, 20.0f);
}

void Stage::draw(glm::ivec2 size) {
  if (!renderer_) throw Error("no scene is open");
  if (!target_ || target_->size() != size) target_.emplace(size);
  target_->bind();
  renderer_->draw(scene_.camera, size);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  presenter_.drawImage(target_->colorTexture(), {0, 0, size.x, size.y}, scene_.exposure, scene_.toneMap);
}

const char* Stage::rendererName() const { return renderer_ ? gl::toString(renderer_->kind()) : "none"; }

}  // namespace lightpack::web
