#include "lightpack/gl/clustered_lights.hpp"

#include <glm/matrix.hpp>

namespace lightpack::gl {

ClusteredLights::ClusteredLights(const ClusteredLightsOptions& options)
    : table_(options.falloff), texels_({options.clusters, options.bruteForce, options.layout}) {}

LightHandle ClusteredLights::add(const Light& light) {
  texels_.checkRoom(static_cast<std::size_t>(table_.size()) + 1);
  return table_.add(light);
}

void ClusteredLights::update(LightHandle handle, const Light& light) {
  if (!contains(handle)) throwStaleHandle("ClusteredLights", "update", handle, "these ClusteredLights");
  table_.update(handle, light);
}

void ClusteredLights::remove(LightHandle handle) {
  if (!contains(handle)) throwStaleHandle("ClusteredLights", "remove", handle, "these ClusteredLights");
  table_.remove(handle);
}

const Light& ClusteredLights::get(LightHandle handle) const {
  if (!contains(handle)) throwStaleHandle("ClusteredLights", "get", handle, "these ClusteredLights");
  return table_.get(handle);
}

void ClusteredLights::setLights(std::span<const Light> lights) {
  texels_.checkRoom(lights.size());
  table_.assign(lights);
}

void ClusteredLights::prepareFrame(const glm::mat4& view, const glm::mat4& projection, glm::ivec2 viewport) {
  prepareFrame(FrameView{view, projection, glm::vec3(glm::inverse(view)[3])}, viewport);
}

}  // namespace lightpack::gl
