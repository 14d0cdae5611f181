// Draws a float image (a renderer's RGBA32F target) into part of the bound framebuffer: the way
// the windowed tools show a renderer's picture, and the way light counts become a heat map.
#pragma once

#include "lightpack/gl/multisample.hpp"
#include "lightpack/gl/objects.hpp"
#include "lightpack/gl/program.hpp"
#include "lightpack/tone_mapping.hpp"

#include <glm/vec4.hpp>

#include <optional>

namespace lightpack::gl {

class ImagePresenter {
 public:
  ImagePresenter() = default;

  /// Draws the linear RGBA `texture` into `rect` (x, y, width, height, origin bottom-left) of
  /// the bound framebuffer: scaled by 2^exposureEV, tone-mapped, clamped to [0, 1] and
  /// sRGB-encoded, as a PNG from lightpack render.
  void drawImage(GLuint texture, glm::ivec4 rect, float exposureEV = 0, ToneMapper mapper = ToneMapper::None);
  /// The same mapping as drawImage (exposed, tone-mapped, clamped to [0, 1]) left linear, for a
  /// float target that averages passes (the web pages' samples, SceneView).
  void drawMapped(GLuint texture, glm::ivec4 rect, float exposureEV, ToneMapper mapper);
  /// The heat map of a light-count texture (R = lights evaluated) into `rect`, on the ramp of
  /// shaders/lightpack/heat_map.glsl: sRGB-encoded for a window, or `linear` for a float target.
  void drawHeatMap(GLuint counts, glm::ivec4 rect, float maxCount, bool linear = false);
  /// The heat map's ramp itself into `rect`, 0 lights at its left edge to `maxCount` at its
  /// right: the colour bar of a legend.
  void drawHeatMapRamp(glm::ivec4 rect, float maxCount, bool linear = false);
  /// Resolves the multisample `source` into `rect` for 8-bit output: each sample exposed,
  /// tone-mapped and clamped to [0, 1], then the samples averaged, then sRGB-encoded (or, with
  /// `linearOutput`, left linear for a float target that the PNG writer encodes).
  void resolveForDisplay(const MultisampleTarget& source, glm::ivec4 rect, float exposureEV, ToneMapper mapper,
                         bool linearOutput = false);
  /// The plain average of each pixel's samples, RGBA as the shader wrote them (EXR, PFM).
  void resolveLinear(const MultisampleTarget& source, glm::ivec4 rect);

 private:
  void draw(Program& program, GLuint texture, glm::ivec4 rect, GLenum target = GL_TEXTURE_2D);
  void drawSamples(Program& program, const MultisampleTarget& source, glm::ivec4 rect);
  // Compiled when first used.
  std::optional<Program> image_, mapped_, heatMap_, linearHeatMap_, ramp_, linearRamp_, display_, displayLinear_, average_;
  VertexArray empty_;
};

}  // namespace lightpack::gl
