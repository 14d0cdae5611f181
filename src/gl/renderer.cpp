#include "lightpack/gl/renderer.hpp"

#include "lightpack/error.hpp"

#include <fmt/format.h>

#include <cstring>
#include <functional>

namespace lightpack::gl {

RendererKind rendererKindFor(const std::string& name, std::size_t lightCount) {
  if (name == "forward") return RendererKind::Forward;
  if (name == "clustered") return RendererKind::Clustered;
  if (name == "bruteforce") return RendererKind::BruteForce;
  if (name == "auto") {
    return lightCount <= static_cast<std::size_t>(kDefaultMaxLights) ? RendererKind::Forward : RendererKind::Clustered;
  }
  throw Error(fmt::format("unknown renderer \"{}\" (forward, clustered, bruteforce or auto)", name));
}

const char* toString(RendererKind kind) {
  switch (kind) {
    case RendererKind::Forward: return "forward";
    case RendererKind::Clustered: return "clustered";
    case RendererKind::BruteForce: return "bruteforce";
  }
  return "?";
}

Image readImage(const Framebuffer& framebuffer) {
  const glm::ivec2 size = framebuffer.size();
  const std::vector<float> pixels = framebuffer.readRgba();
  Image image{size.x, size.y, std::vector<float>(pixels.size())};
  const std::size_t row = static_cast<std::size_t>(size.x) * 4;
  for (int y = 0; y < size.y; ++y) {
    std::memcpy(image.pixel(0, y), &pixels[static_cast<std::size_t>(size.y - 1 - y) * row], row * sizeof(float));
  }
  return image;
}

namespace {
Image offscreen(glm::ivec2 size, const std::function<void()>& draw) {
  Framebuffer target(size);
  target.bind();
  draw();
  glFinish();
  Image image = readImage(target);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return image;
}
}  // namespace

Image Renderer::render(const Camera& camera, glm::ivec2 size) {
  return offscreen(size, [&] { draw(camera, size); });
}

Image Renderer::renderLightCounts(const Camera& camera, glm::ivec2 size) {
  return offscreen(size, [&] { drawLightCounts(camera, size); });
}

}  // namespace lightpack::gl
