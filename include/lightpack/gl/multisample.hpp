// Multisample anti-aliasing (MSAA): a float target with several samples per pixel, and the sample
// counts this GL offers. The picture is resolved by gl::ImagePresenter::resolve, which can
// tone-map each sample before the average (docs/anti-aliasing.md says why 8-bit output needs it).
// Desktop GL only: WebGL 2 has no multisample textures, so the web build offers 1 sample.
#pragma once

#include "lightpack/gl/objects.hpp"

#include <glm/vec2.hpp>

#include <vector>

namespace lightpack::gl {

/// The samples per pixel this GL can render into a float target with depth, ascending; always
/// starts with 1 (no multisampling). llvmpipe offers 1 and 4.
std::vector<int> supportedSampleCounts();

/// Throws lightpack::Error when `samples` is not one of supportedSampleCounts(), naming them.
void checkSampleCount(int samples);

/// An RGBA32F colour and a 32-bit float depth, each a multisample texture of `samples` samples
/// per pixel (the depth one is read by the clustered renderer's depth bounds, sample by sample).
class MultisampleTarget {
 public:
  MultisampleTarget(glm::ivec2 size, int samples);
  void bind() const;
  glm::ivec2 size() const { return size_; }
  int samples() const { return samples_; }
  GLuint colorTexture() const { return color_.id(); }

 private:
  detail::Name<detail::FramebufferTraits> fbo_;
  detail::Name<detail::TextureTraits> color_;
  detail::Name<detail::TextureTraits> depth_;
  glm::ivec2 size_;
  int samples_;
};

}  // namespace lightpack::gl
