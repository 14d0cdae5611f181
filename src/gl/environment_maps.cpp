#include "lightpack/gl/environment_maps.hpp"

#include "lightpack/error.hpp"
#include "lightpack/ibl.hpp"

#if defined(__EMSCRIPTEN__)
#include <emscripten/html5.h>
#endif
#include <fmt/format.h>
#include <glm/mat3x3.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <vector>

namespace lightpack::gl {

namespace {

constexpr int kFaces = 6;

// Allocates `cube` as RGBA32F, `levels` levels from side² down, trilinear and clamped.
void allocateCube(GLuint cube, int side, int levels) {
  glBindTexture(GL_TEXTURE_CUBE_MAP, cube);
  for (int level = 0; level < levels; ++level) {
    const int s = std::max(side >> level, 1);
    for (int face = 0; face < kFaces; ++face) {
      glTexImage2D(static_cast<GLenum>(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face), level, GL_RGBA32F, s, s, 0, GL_RGBA, GL_FLOAT, nullptr);
    }
  }
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, levels > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R}) {
    glTexParameteri(GL_TEXTURE_CUBE_MAP, wrap, GL_CLAMP_TO_EDGE);
  }
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_BASE_LEVEL, 0);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAX_LEVEL, levels - 1);
}

// The panorama as a trilinear RGBA32F texture, wrapping in u and clamped in v; rows top first.
void uploadPanorama(GLuint texture, const Image& panorama) {
  glBindTexture(GL_TEXTURE_2D, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, panorama.width, panorama.height, 0, GL_RGBA, GL_FLOAT, panorama.rgba.data());
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

// The split-sum table as an RG32F texture, bilinear and clamped (row = roughness, column = N·V).
void uploadLut(GLuint texture) {
  const std::span<const glm::vec2> table = shippedGgxLut();
  glBindTexture(GL_TEXTURE_2D, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RG32F, kGgxLutSize, kGgxLutSize, 0, GL_RG, GL_FLOAT, table.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

// One pass of shaders/environment_filter.frag: `program` drawn into each face of `cube`'s `level`.
class FaceDrawer {
 public:
  void draw(Program& program, GLuint cube, int level, int side) {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
    glViewport(0, 0, side, side);
    program.setUniform("size", static_cast<float>(side));
    for (int face = 0; face < kFaces; ++face) {
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, static_cast<GLenum>(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face), cube, level);
      if (const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER); status != GL_FRAMEBUFFER_COMPLETE) {
        throw Error(fmt::format("an environment cube face of {}² cannot be drawn into (0x{:x})", side, status));
      }
      program.setUniform("face", face);
      program.updateUniforms();
      empty_.bind();
      glDrawArrays(GL_TRIANGLES, 0, 3);
    }
  }

 private:
  detail::Name<detail::FramebufferTraits> fbo_;
  VertexArray empty_;
};

// The state the prefiltering changes, restored however it ends (an incomplete face throws).
class FilterState {
 public:
  FilterState() {
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &framebuffer_);
    glGetIntegerv(GL_VIEWPORT, viewport_);
    depthTest_ = glIsEnabled(GL_DEPTH_TEST);
    blend_ = glIsEnabled(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
  }
  ~FilterState() {
    glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glUseProgram(0);
    glBindVertexArray(0);
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(framebuffer_));
    glViewport(viewport_[0], viewport_[1], viewport_[2], viewport_[3]);
    if (depthTest_) glEnable(GL_DEPTH_TEST);
    if (blend_) glEnable(GL_BLEND);
  }
  FilterState(const FilterState&) = delete;
  FilterState& operator=(const FilterState&) = delete;

 private:
  GLint framebuffer_ = 0, viewport_[4] = {0, 0, 0, 0};
  GLboolean depthTest_ = GL_FALSE, blend_ = GL_FALSE;
};

Program filterProgram(const char* define) {
  return Program(ProgramSources{"present.vert", "environment_filter.frag", {{define, "1"}}});
}

// WebGL 2 filters float textures only with OES_texture_float_linear; the maps are read filtered.
void checkFloatFiltering() {
#if defined(__EMSCRIPTEN__)
  if (!emscripten_webgl_enable_extension(emscripten_webgl_get_current_context(), "OES_texture_float_linear")) {
    throw Error("this browser's WebGL 2 lacks OES_texture_float_linear, which the environment light needs "
                "(its float cube maps are read filtered)");
  }
#endif
}

void checkFilter(const Image& panorama, const EnvironmentFilter& f) {
  checkFloatFiltering();
  GLint maxCube = 0, maxTexture = 0;
  glGetIntegerv(GL_MAX_CUBE_MAP_TEXTURE_SIZE, &maxCube);
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTexture);
  if (f.faceSize < 1 || f.faceSize > maxCube || f.irradianceSize < 1 || f.irradianceSize > maxCube) {
    throw Error(fmt::format("environment faces of {}² (irradiance {}²) are outside 1..{} (GL_MAX_CUBE_MAP_TEXTURE_SIZE)",
                            f.faceSize, f.irradianceSize, maxCube));
  }
  if (f.levels < 1 || (f.faceSize >> (f.levels - 1)) < 1 || f.specularSamples < 1 || f.irradianceSamples < 1) {
    throw Error(fmt::format("{} specular levels do not fit faces of {}², or a sample count is below 1", f.levels, f.faceSize));
  }
  if (panorama.width < 1 || panorama.height < 1 || panorama.width > maxTexture || panorama.height > maxTexture) {
    throw Error(fmt::format("a {}x{} panorama is outside 1..{} on a side (GL_MAX_TEXTURE_SIZE)", panorama.width,
                            panorama.height, maxTexture));
  }
}

}  // namespace

EnvironmentMaps::EnvironmentMaps(const Image& panorama, const EnvironmentFilter& filter) : filter_(filter) {
  checkFilter(panorama, filter);
  const auto start = std::chrono::steady_clock::now();
  const FilterState state;
#ifdef GL_TEXTURE_CUBE_MAP_SEAMLESS
  glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);  // filtering across face edges (always on in OpenGL ES 3)
#endif
  FaceDrawer faces;
  // 1. The panorama resampled into a radiance cube with every mip (the filters' sources).
  detail::Name<detail::TextureTraits> source, radiance;
  uploadPanorama(source.id(), panorama);
  const int radianceLevels = static_cast<int>(std::floor(std::log2(filter.faceSize))) + 1;
  allocateCube(radiance.id(), filter.faceSize, radianceLevels);
  Program resample = filterProgram("LP_FROM_PANORAMA");
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, source.id());
  resample.setUniform("panorama", 0);
  // The panorama mip whose texels are about a face texel's angle (π/2 / faceSize against 2π / width).
  resample.setUniform("panoramaLod", std::max(0.0f, std::log2(static_cast<float>(panorama.width) / (4.0f * static_cast<float>(filter.faceSize)))));
  faces.draw(resample, radiance.id(), 0, filter.faceSize);
  glBindTexture(GL_TEXTURE_CUBE_MAP, radiance.id());
  glGenerateMipmap(GL_TEXTURE_CUBE_MAP);
  // 2. Specular levels: roughness level / (levels − 1); level 0 (a mirror) is the radiance copied.
  allocateCube(specular_.id(), filter.faceSize, filter.levels);
  Program ggx = filterProgram("LP_GGX");
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_CUBE_MAP, radiance.id());
  ggx.setUniform("radiance", 0);
  ggx.setUniform("sourceSize", static_cast<float>(filter.faceSize));
  for (int level = 0; level < filter.levels; ++level) {
    const float roughness = filter.levels > 1 ? static_cast<float>(level) / static_cast<float>(filter.levels - 1) : 0.0f;
    ggx.setUniform("roughness", roughness);
    ggx.setUniform("samples", filter.specularSamples);
    faces.draw(ggx, specular_.id(), level, std::max(filter.faceSize >> level, 1));
  }
  // 3. Irradiance.
  allocateCube(irradiance_.id(), filter.irradianceSize, 1);
  Program lambert = filterProgram("LP_LAMBERT");
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_CUBE_MAP, radiance.id());
  lambert.setUniform("radiance", 0);
  lambert.setUniform("sourceSize", static_cast<float>(filter.faceSize));
  lambert.setUniform("samples", filter.irradianceSamples);
  faces.draw(lambert, irradiance_.id(), 0, filter.irradianceSize);
  uploadLut(lut_.id());
  std::vector<float> irradiance;
  for (int face = 0; face < kFaces; ++face) {
    const Image image = readFace(true, face, 0);
    irradiance.insert(irradiance.end(), image.rgba.begin(), image.rgba.end());
  }
  meanRadiance_ = meanOfFaces(irradiance);
  prefilterMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

EnvironmentMaps::EnvironmentMaps(const PrefilteredEnvironment& prefiltered) : filter_(prefiltered.filter) {
  checkFloatFiltering();
  const EnvironmentFilter& f = filter_;
  const auto facesOf = [](int side) { return static_cast<std::size_t>(kFaces) * side * side * 4; };
  bool sizesMatch = static_cast<int>(prefiltered.specular.size()) == f.levels &&
                    prefiltered.irradiance.size() == facesOf(f.irradianceSize);
  for (int level = 0; sizesMatch && level < f.levels; ++level) {
    sizesMatch = prefiltered.specular[static_cast<std::size_t>(level)].size() == facesOf(std::max(f.faceSize >> level, 1));
  }
  if (!sizesMatch) throw Error("prefiltered environment maps whose sizes do not match their filter");
  allocateCube(specular_.id(), f.faceSize, f.levels);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  const auto upload = [](int level, int side, const std::vector<float>& faces) {
    for (int face = 0; face < kFaces; ++face) {
      glTexSubImage2D(static_cast<GLenum>(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face), level, 0, 0, side, side, GL_RGBA, GL_FLOAT,
                      faces.data() + static_cast<std::size_t>(face) * side * side * 4);
    }
  };
  for (int level = 0; level < f.levels; ++level) upload(level, std::max(f.faceSize >> level, 1), prefiltered.specular[static_cast<std::size_t>(level)]);
  allocateCube(irradiance_.id(), f.irradianceSize, 1);
  upload(0, f.irradianceSize, prefiltered.irradiance);
  uploadLut(lut_.id());
  meanRadiance_ = meanOfFaces(prefiltered.irradiance);
  glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
  glBindTexture(GL_TEXTURE_2D, 0);
}

glm::vec3 meanOfFaces(const std::vector<float>& irradiance) {
  glm::dvec3 sum(0);
  for (std::size_t p = 0; p + 3 < irradiance.size(); p += 4) sum += glm::dvec3(irradiance[p], irradiance[p + 1], irradiance[p + 2]);
  return irradiance.empty() ? glm::vec3(0) : glm::vec3(sum / static_cast<double>(irradiance.size() / 4));
}

PrefilteredEnvironment EnvironmentMaps::download() const {
  PrefilteredEnvironment out{filter_, {}, {}};
  const auto faces = [&](bool irradiance, int level) {
    std::vector<float> all;
    for (int face = 0; face < kFaces; ++face) {
      const Image image = readFace(irradiance, face, level);
      all.insert(all.end(), image.rgba.begin(), image.rgba.end());
    }
    return all;
  };
  for (int level = 0; level < filter_.levels; ++level) out.specular.push_back(faces(false, level));
  out.irradiance = faces(true, 0);
  return out;
}

void EnvironmentMaps::bind(Program& program, int first, float intensity, float rotationDegrees) const {
#ifdef GL_TEXTURE_CUBE_MAP_SEAMLESS
  glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);  // the maps are read across face edges as they were filtered
#endif
  glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + first));
  glBindTexture(GL_TEXTURE_CUBE_MAP, specular_.id());
  glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + first + 1));
  glBindTexture(GL_TEXTURE_CUBE_MAP, irradiance_.id());
  glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + first + 2));
  glBindTexture(GL_TEXTURE_2D, lut_.id());
  glActiveTexture(GL_TEXTURE0);
  // The lecture's model reads the irradiance only: what a program does not use is not set.
  const auto set = [&](const char* name, const auto& value) {
    if (program.uniform(name)) program.setUniform(name, value);
  };
  set("lp_envSpecular", first);
  set("lp_envIrradiance", first + 1);
  set("lp_envGgxLut", first + 2);
  set("lp_envIntensity", intensity);
  set("lp_envLevels", static_cast<float>(filter_.levels));
  // environmentLookup (src/lights/ibl.cpp): the panorama is read at R_y(−rotation) · d.
  const float r = glm::radians(rotationDegrees), c = std::cos(r), s = std::sin(r);
  set("lp_envRotation", glm::mat3(c, 0, s, 0, 1, 0, -s, 0, c));
}

void EnvironmentMaps::unbind(int first) {
  for (int unit = first; unit < first + 3; ++unit) {
    glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
    glBindTexture(unit == first + 2 ? GL_TEXTURE_2D : GL_TEXTURE_CUBE_MAP, 0);
  }
  glActiveTexture(GL_TEXTURE0);
}

Image EnvironmentMaps::readFace(bool irradiance, int face, int level) const {
  const int side = std::max((irradiance ? filter_.irradianceSize : filter_.faceSize) >> level, 1);
  detail::Name<detail::FramebufferTraits> fbo;
  GLint previous = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previous);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo.id());
  glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, static_cast<GLenum>(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face),
                         irradiance ? irradiance_.id() : specular_.id(), level);
  Image image{side, side, std::vector<float>(static_cast<std::size_t>(side) * side * 4)};
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, side, side, GL_RGBA, GL_FLOAT, image.rgba.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(previous));
  return image;
}

}  // namespace lightpack::gl
