// An environment light's prefiltered maps on the GPU (docs/environment.md#prefiltering): the
// panorama resampled into a radiance cube, GGX-prefiltered specular mips (roughness 0 at the
// largest, 1 at the smallest), a Lambertian irradiance cube, and the split-sum GGX table.
// Built once, by draws, when made; the renderers' PBR and Blinn-Phong programs read them.
#pragma once

#include "lightpack/gl/objects.hpp"
#include "lightpack/gl/program.hpp"
#include "lightpack/image_io.hpp"

#include <glm/vec3.hpp>

#include <array>
#include <vector>

namespace lightpack::gl {

/// How an environment is prefiltered. The defaults are the Khronos sample renderer's.
struct EnvironmentFilter {
  int faceSize = 256;            ///< the specular cube's largest level, texels on a side
  int levels = 5;                ///< specular levels: faceSize down to faceSize / 2^(levels − 1)
  int specularSamples = 1024;    ///< GGX importance samples per texel
  int irradianceSize = 32;       ///< the irradiance cube's side
  int irradianceSamples = 2048;  ///< cosine samples per texel
};

/// The prefiltered maps as plain floats (RGBA, each face's rows as GL stores them, faces in GL's
/// order): what a cache keeps on disk so that a later run uploads instead of filtering.
struct PrefilteredEnvironment {
  EnvironmentFilter filter;
  std::vector<std::vector<float>> specular;  ///< per level: 6 faces of side² RGBA texels
  std::vector<float> irradiance;             ///< 6 faces of irradianceSize² RGBA texels
};

class EnvironmentMaps {
 public:
  /// Prefilters `panorama` (linear RGB, row 0 at the top). Throws lightpack::Error for sizes this
  /// GL cannot hold or a filter it cannot draw.
  EnvironmentMaps(const Image& panorama, const EnvironmentFilter& filter = {});
  /// Uploads maps prefiltered before (download()); throws lightpack::Error when their sizes do
  /// not match their filter.
  explicit EnvironmentMaps(const PrefilteredEnvironment& prefiltered);
  /// The maps as floats (waits for the GPU).
  PrefilteredEnvironment download() const;

  /// Binds the specular cube, the irradiance cube and the table to units `first` … `first` + 2
  /// and sets the lp_env* uniforms of shaders/lightpack/environment.glsl on `program`.
  void bind(Program& program, int first, float intensity, float rotationDegrees) const;
  /// Unbinds the three units again.
  static void unbind(int first);

  int levels() const { return filter_.levels; }
  /// The environment's mean radiance (the irradiance cube's mean texel): Background::Color.
  glm::vec3 meanRadiance() const { return meanRadiance_; }
  const EnvironmentFilter& filter() const { return filter_; }
  /// Milliseconds the prefiltering took, until the GPU had drawn it.
  double prefilterMs() const { return prefilterMs_; }
  /// One face of a level as linear RGBA (row 0 at the top of the face as GL stores it: t = 0
  /// first); `irradiance` reads the irradiance cube, else the specular one. For tests.
  Image readFace(bool irradiance, int face, int level) const;

 private:
  EnvironmentFilter filter_;
  detail::Name<detail::TextureTraits> specular_, irradiance_, lut_;
  double prefilterMs_ = 0;
  glm::vec3 meanRadiance_{0};
};

/// The mean RGB of `irradiance` (PrefilteredEnvironment::irradiance: six faces of RGBA texels).
glm::vec3 meanOfFaces(const std::vector<float>& irradiance);

}  // namespace lightpack::gl
