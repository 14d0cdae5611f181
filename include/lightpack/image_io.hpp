// Images the renderer writes: PNG, JPEG and WebP (8-bit sRGB-encoded; JPEG and WebP lossy, at
// quality 90), EXR and PFM (the linear float values the shader computed, no tone mapping). Writes are atomic: a temporary file in the target's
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

/// `image` shrunk by `factor` on each side, each pixel the mean of the factor × factor pixels it
/// covers (a box filter: render --supersample). Sides must be multiples of `factor` (≥ 1).
Image boxDownsampled(const Image& image, int factor);

enum class ImageFormat { Png, Exr, Pfm, Jpeg, WebP };

/// PNG, JPEG and WebP hold 8-bit display values (exposed, tone-mapped, sRGB); EXR and PFM the
/// shader's linear floats.
constexpr bool isEightBit(ImageFormat format) {
  return format == ImageFormat::Png || format == ImageFormat::Jpeg || format == ImageFormat::WebP;
}

/// From the extension (.png, .jpg/.jpeg, .webp, .exr, .pfm, any case); throws lightpack::Error for anything else.
ImageFormat imageFormatFor(const std::filesystem::path& path);

/// The sRGB transfer function (IEC 61966-2-1) of a linear value, clamped to [0, 1], as 0..255.
std::uint8_t linearToSrgb8(float linear);

/// The largest PNG lightpack writes, in bytes of filtered rows ((4 w + 1) h): stb_image_write
/// counts them in an int, so 1.5 GiB leaves room for zlib's worst case (about 16384 × 24000).
inline constexpr double kMaxPngBytes = 1.5 * (1u << 30);

/// Why an image of `width` × `height` cannot be written as `format` ("" when it can).
std::string imageSizeProblem(ImageFormat format, int width, int height);

/// Writes `image` in the format its extension names. Throws lightpack::Error on failure and
/// leaves no file (and no temporary) behind.
void writeImage(const std::filesystem::path& path, const Image& image);

/// Reads a PFM (colour "PF" or grey "Pf") into linear RGBA, row 0 at the top.
Image readPfm(const std::filesystem::path& path);

/// Reads an 8-bit PNG into RGBA floats in 0..1 (still sRGB-encoded), row 0 at the top.
Image readPng8(const std::filesystem::path& path);

}  // namespace lightpack
