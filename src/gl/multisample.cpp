#include "lightpack/gl/multisample.hpp"

#include "lightpack/error.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

namespace lightpack::gl {

#if defined(__EMSCRIPTEN__)
std::vector<int> supportedSampleCounts() { return {1}; }

MultisampleTarget::MultisampleTarget(glm::ivec2, int) : size_{0, 0}, samples_(1) {
  throw Error("multisampling needs desktop OpenGL (WebGL 2 has no multisample textures)");
}
void MultisampleTarget::bind() const {}
#else
namespace {
// The counts glGetInternalformativ (OpenGL 4.2, or ARB_internalformat_query) lists for `format`
// as a multisample texture (descending).
std::vector<int> countsFor(GLenum format) {
  GLint n = 0;
  glGetInternalformativ(GL_TEXTURE_2D_MULTISAMPLE, format, GL_NUM_SAMPLE_COUNTS, 1, &n);
  std::vector<GLint> counts(static_cast<std::size_t>(std::max(n, 0)));
  if (n > 0) glGetInternalformativ(GL_TEXTURE_2D_MULTISAMPLE, format, GL_SAMPLES, n, counts.data());
  return {counts.begin(), counts.end()};
}
}  // namespace

std::vector<int> supportedSampleCounts() {
  std::vector<int> supported{1};
  if (epoxy_gl_version() >= 42 || epoxy_has_gl_extension("GL_ARB_internalformat_query")) {
    const std::vector<int> depth = countsFor(GL_DEPTH_COMPONENT32F);
    for (int count : countsFor(GL_RGBA32F)) {
      if (count > 1 && std::find(depth.begin(), depth.end(), count) != depth.end()) supported.push_back(count);
    }
  } else {  // OpenGL 3.3 without the query: the powers of two up to both multisample texture limits
    GLint color = 0, depth = 0;
    glGetIntegerv(GL_MAX_COLOR_TEXTURE_SAMPLES, &color);
    glGetIntegerv(GL_MAX_DEPTH_TEXTURE_SAMPLES, &depth);
    for (int count = 2; count <= std::min(color, depth); count *= 2) supported.push_back(count);
  }
  std::sort(supported.begin(), supported.end());
  return supported;
}

MultisampleTarget::MultisampleTarget(glm::ivec2 size, int samples) : size_(size), samples_(samples) {
  GLint previous = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_2D_MULTISAMPLE, &previous);
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, color_.id());
  // Fixed sample locations: every pixel's samples sit in the same pattern, so that the coverage
  // of an edge is the same fraction wherever it crosses (and the tiles of a large image agree).
  glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, samples, GL_RGBA32F, size.x, size.y, GL_TRUE);
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, depth_.id());
  glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, samples, GL_DEPTH_COMPONENT32F, size.x, size.y, GL_TRUE);
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, static_cast<GLuint>(previous));
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D_MULTISAMPLE, color_.id(), 0);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D_MULTISAMPLE, depth_.id(), 0);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw Error(fmt::format("a {}x{} framebuffer of {} samples per pixel is incomplete (0x{:x})", size.x, size.y,
                            samples, status));
  }
}

void MultisampleTarget::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  glViewport(0, 0, size_.x, size_.y);
}
#endif

void checkSampleCount(int samples) {
  const std::vector<int> supported = supportedSampleCounts();
  if (std::find(supported.begin(), supported.end(), samples) == supported.end()) {
    throw Error(fmt::format("this GL offers {} samples per pixel, not {}", fmt::join(supported, ", "), samples));
  }
}

}  // namespace lightpack::gl
