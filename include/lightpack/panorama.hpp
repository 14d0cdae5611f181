// Environment panoramas: equirectangular (latitude-longitude) HDR images that light a scene
// (docs/environment.md). Orientation, as the Khronos glTF sample renderer maps one at rotation 0:
// the top row is straight up (+Y), and a direction d = (x, y, z) is found at column
// u = 0.5 + atan2(z, x) / (2π) (u = 0 the left edge: +X is the centre column, +Z three quarters
// across) and row v = acos(y) / π from the top.
#pragma once

#include "lightpack/image_io.hpp"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <filesystem>
#include <span>
#include <string>

namespace lightpack {

/// The largest panorama side lightpack reads; a .hdr must also stay under 2 GiB of floats
/// (stb_image's limit: 16384 × 8191 at most).
inline constexpr int kMaxPanoramaSide = 16384;

/// (u, v) in [0, 1]² of unit direction `d`: u = 0.5 + atan2(z, x) / (2π), v = acos(y) / π (v = 0 the top).
glm::vec2 panoramaUv(glm::vec3 d);
/// The unit direction at (u, v): the inverse of panoramaUv.
glm::vec3 panoramaDirection(glm::vec2 uv);

/// The panorama's radiance (RGB) towards unit direction `d`, bilinear, wrapping in u.
glm::vec3 samplePanorama(const Image& panorama, glm::vec3 d);

/// Reads a Radiance .hdr (RGBE, through stb_image) or an OpenEXR .exr (through tinyexr) as linear
/// RGBA floats, row 0 at the top. Throws lightpack::Error naming the file for anything else, a
/// corrupt or truncated file, or a side over kMaxPanoramaSide.
Image loadPanorama(const std::filesystem::path& path);
/// The same from the bytes of a file: `extension` (".hdr" or ".exr", any case) picks the reader,
/// `name` is what messages call it.
Image decodePanorama(std::span<const unsigned char> bytes, std::string extension, const std::string& name);

/// The built-in "neutral" studio environment, made in code (docs/environment.md#input): a soft
/// overhead box light of radiance 3 within 25° of +Y, a warm key panel of 2.5 at azimuth 45° and
/// elevation 30° (20° × 15°), a horizon band of 0.8 fading into a grey sky of 0.35 above and a
/// darker floor of 0.12 below; every edge a smoothstep over 4°. `width` × width/2 pixels.
Image neutralPanorama(int width = 512);

}  // namespace lightpack
