// From the shader's linear values to an 8-bit picture: exposure, then a tone mapper, then (in
// the PNG writer and the windows' present pass) clamping and sRGB encoding. EXR and PFM output
// keep the linear values untouched. shaders/lightpack/tone_mapping.glsl is the same on the GPU
// (the windowed tools), checked against these functions by tests/gl.
#pragma once

#include "lightpack/image_io.hpp"

#include <glm/vec3.hpp>

#include "lightpack/enum_names.hpp"

#include <optional>
#include <string_view>

namespace lightpack {

enum class ToneMapper {
  None,        ///< clamp to [0, 1] (what lightpack did before tone mapping existed)
  PbrNeutral,  ///< Khronos PBR Neutral (github.com/KhronosGroup/ToneMapping, PBR_Neutral)
  Aces,        ///< Stephen Hill's fit of the ACES RRT + ODT (the Khronos sample renderer's ACES_HILL)
};

inline constexpr EnumName<ToneMapper> kToneMapperNames[] = {
    {ToneMapper::None, "none"}, {ToneMapper::PbrNeutral, "pbr-neutral"}, {ToneMapper::Aces, "aces"}};
constexpr std::span<const EnumName<ToneMapper>> namesOf(ToneMapper) { return kToneMapperNames; }
/// "none", "pbr-neutral", "aces".
inline const char* toString(ToneMapper mapper) { return nameOf(mapper); }
/// The mapper named `name`, or nullopt.
inline std::optional<ToneMapper> toneMapperFor(std::string_view name) { return enumNamed<ToneMapper>(name); }

/// Khronos PBR Neutral: colours whose largest channel stays below 0.76 (after a small offset
/// near black) pass through, brighter ones are compressed towards 1 and desaturated.
glm::vec3 toneMapPbrNeutral(glm::vec3 color);

/// Hill's ACES fit: input matrix (sRGB to ACES AP1 with the RRT's saturation), the rational
/// RRT + ODT fit a / b, the output matrix, then clamp to [0, 1].
glm::vec3 toneMapAcesHill(glm::vec3 color);

/// color × 2^exposureEV, then `mapper` (None: unchanged; the encoder clamps).
glm::vec3 toneMap(glm::vec3 color, float exposureEV, ToneMapper mapper);

/// toneMap() on every pixel's RGB (alpha is kept). Takes the image by value: pass std::move(image)
/// to map a large image in place.
Image toneMapped(Image linear, float exposureEV, ToneMapper mapper);

}  // namespace lightpack
