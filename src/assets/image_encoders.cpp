#include "assets/image_encoders.hpp"

#include "lightpack/error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>

#if LIGHTPACK_HAS_JPEG_WEBP
#include <turbojpeg.h>
#include <webp/encode.h>
#endif

namespace lightpack::encoders {

std::vector<std::uint8_t> srgb8(const Image& image) {
  std::vector<std::uint8_t> bytes(image.rgba.size());
  for (std::size_t p = 0; p < image.rgba.size(); p += 4) {
    const float alpha = std::clamp(std::isnan(image.rgba[p + 3]) ? 1.0f : image.rgba[p + 3], 0.0f, 1.0f);
    const float unpremultiply = alpha > 0 && alpha < 1 ? 1 / alpha : 1;
    for (std::size_t c = 0; c < 3; ++c) bytes[p + c] = linearToSrgb8(image.rgba[p + c] * unpremultiply);
    bytes[p + 3] = static_cast<std::uint8_t>(std::lround(alpha * 255));  // coverage, not a colour: linear
  }
  return bytes;
}

#if LIGHTPACK_HAS_JPEG_WEBP

namespace {

void writeBytes(const std::filesystem::path& path, const unsigned char* data, std::size_t size, const char* what) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out.flush()) throw Error(fmt::format("{}: could not write {}", path.string(), what));
}

}  // namespace

void writeJpeg(const std::filesystem::path& path, const Image& image) {
  std::vector<std::uint8_t> rgb(image.rgba.size() / 4 * 3);  // over black, as drawn (the alpha is dropped)
  for (std::size_t p = 0; p < rgb.size() / 3; ++p) {
    for (std::size_t c = 0; c < 3; ++c) rgb[p * 3 + c] = linearToSrgb8(image.rgba[p * 4 + c]);
  }
  const std::unique_ptr<void, int (*)(tjhandle)> encoder(tjInitCompress(), tjDestroy);
  unsigned char* jpeg = nullptr;
  unsigned long size = 0;
  if (!encoder || tjCompress2(encoder.get(), rgb.data(), image.width, image.width * 3, image.height, TJPF_RGB, &jpeg, &size,
                              TJSAMP_420, kQuality, TJFLAG_ACCURATEDCT) != 0) {
    const std::string why = encoder ? tjGetErrorStr2(encoder.get()) : "no encoder";
    tjFree(jpeg);
    throw Error(fmt::format("{}: could not write JPEG ({})", path.string(), why));
  }
  const std::unique_ptr<unsigned char, void (*)(unsigned char*)> owned(jpeg, tjFree);
  writeBytes(path, jpeg, size, "JPEG");
}

void writeWebp(const std::filesystem::path& path, const Image& image) {
  const std::vector<std::uint8_t> rgba = srgb8(image);
  std::uint8_t* webp = nullptr;
  const std::size_t size = WebPEncodeRGBA(rgba.data(), image.width, image.height, image.width * 4, static_cast<float>(kQuality), &webp);
  const std::unique_ptr<std::uint8_t, void (*)(void*)> owned(webp, WebPFree);
  if (size == 0) throw Error(fmt::format("{}: could not write WebP", path.string()));
  writeBytes(path, webp, size, "WebP");
}

#else  // the web build: neither library

void writeJpeg(const std::filesystem::path& path, const Image&) {
  throw Error(fmt::format("{}: this build of lightpack writes no JPEG (the web build); use .png", path.string()));
}
void writeWebp(const std::filesystem::path& path, const Image&) {
  throw Error(fmt::format("{}: this build of lightpack writes no WebP (the web build); use .png", path.string()));
}

#endif

}  // namespace lightpack::encoders
