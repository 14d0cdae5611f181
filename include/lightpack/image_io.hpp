// Images the renderer writes: PNG (8-bit sRGB-encoded), EXR and PFM (the linear float values
// the shader computed, no tone mapping). Writes are atomic: a temporary file in the target's
// folder is renamed over the target, so a failed write leaves no file behind.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace lightpack {

/// Linear RGBA floats, row 0 at the top.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<float> rgba;  ///< width × height × 4
  float* pixel(int x, int y) { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
  const float* pixel(int x, int y) const { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
};

enum class ImageFormat { Png, Exr, Pfm };

/// From the extension (.png, .exr, .pfm, any case); throws lightpack::Error for anything else.
ImageFormat imageFormatFor(const std::filesystem::path& path);

/// The sRGB transfer function (IEC 61966-2-1) of a linear value, clamped to [0, 1], as 0..255.
std::uint8_t linearToSrgb8(float linear);

/// Writes `image` in the format its extension names. Throws lightpack::Error on failure and
/// leaves no file (and no temporary) behind.
void writeImage(const std::filesystem::path& path, const Image& image);

/// Reads a PFM (colour "PF" or grey "Pf") into linear RGBA, row 0 at the top.
Image readPfm(const std::filesystem::path& path);

/// Reads an 8-bit PNG into RGBA floats in 0..1 (still sRGB-encoded), row 0 at the top.
Image readPng8(const std::filesystem::path& path);

}  // namespace lightpack
