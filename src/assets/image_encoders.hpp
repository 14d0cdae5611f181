// The 8-bit image writers beside PNG (image_io.cpp): JPEG through libjpeg-turbo's TurboJPEG and
// WebP through libwebp, for thumbnails. Private to src/assets.
#pragma once

#include "lightpack/image_io.hpp"

#include <cstdint>
#include <filesystem>
#include <vector>

namespace lightpack::encoders {

/// The quality both lossy writers use (1–100): 90, where artefacts are hard to see in a thumbnail.
inline constexpr int kQuality = 90;

/// `image` as 8-bit RGBA: colour sRGB-encoded, alpha linear; where 0 < alpha < 1 the colour
/// (drawn premultiplied, over a transparent background) is divided by alpha first, as PNG and
/// WebP store straight alpha.
std::vector<std::uint8_t> srgb8(const Image& image);

/// JPEG (no alpha: the colour as drawn, over black) and WebP (with alpha); throw lightpack::Error
/// naming `path` when the library refuses, or in the web build, which has neither.
void writeJpeg(const std::filesystem::path& path, const Image& image);
void writeWebp(const std::filesystem::path& path, const Image& image);

}  // namespace lightpack::encoders
