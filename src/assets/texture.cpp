#include "lightpack/file_io.hpp"
#include "lightpack/texture.hpp"

#include "lightpack/error.hpp"
#include "lightpack/parallel.hpp"
#include "base/printable.hpp"

#include <fmt/format.h>
#include <stb_image.h>
#include <stb_image_resize.h>
#if LIGHTPACK_HAS_JPEG_WEBP
#include <webp/decode.h>
#endif

#include <algorithm>
#include <cstring>
#include <fstream>
#include <memory>
#include <span>

namespace lightpack {

namespace {

// Every PNG chunk must lie inside the file. stb_image sizes its buffer from a chunk's declared
// length before reading it, so a 300-byte file declaring a 1.7 GB IDAT made it allocate 1.7 GB
// (found by fuzz/run.sh; kept in fuzz/regressions/texture/).
void checkPngChunks(std::span<const unsigned char> bytes, const std::string& name) {
  std::size_t at = 8;
  while (at + 12 <= bytes.size()) {
    const std::uint64_t length = (std::uint64_t(bytes[at]) << 24) | (std::uint64_t(bytes[at + 1]) << 16) |
                                 (std::uint64_t(bytes[at + 2]) << 8) | std::uint64_t(bytes[at + 3]);
    const std::string type(reinterpret_cast<const char*>(bytes.data() + at + 4), 4);
    if (at + 12 + length > bytes.size()) {
      throw Error(fmt::format("{}: corrupt PNG (chunk \"{}\" of {} bytes runs past the end of the file)", name,
                              printable(type), length));
    }
    if (type == "IEND") return;
    at += 12 + static_cast<std::size_t>(length);
  }
  throw Error(fmt::format("{}: corrupt PNG (it ends before its IEND chunk)", name));
}

}  // namespace

TextureData loadTexture(const std::filesystem::path& path) {
  const std::vector<unsigned char> bytes = readBytesCapped({path, kMaxTextureFileBytes, "texture file"});
  return decodeTexture(bytes.data(), bytes.size(), path.string());
}

namespace {

// RGBA rows as files store them, top first, as a texture: v = 0 is the bottom.
TextureData flippedRows(const std::uint8_t* top, int w, int h) {
  TextureData texture{w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * 4)};
  const std::size_t row = static_cast<std::size_t>(w) * 4;
  for (int y = 0; y < h; ++y) std::memcpy(&texture.rgba[static_cast<std::size_t>(h - 1 - y) * row], top + static_cast<std::size_t>(y) * row, row);
  return texture;
}

// A WebP image through libwebp (glTF's EXT_texture_webp), its size checked from its header first.
TextureData decodeWebP(std::span<const unsigned char> bytes, const std::string& name) {
#if LIGHTPACK_HAS_JPEG_WEBP
  WebPBitstreamFeatures features;
  if (WebPGetFeatures(bytes.data(), bytes.size(), &features) != VP8_STATUS_OK) throw Error(fmt::format("{}: corrupt WebP", name));
  if (features.has_animation) throw Error(fmt::format("{}: an animated WebP, which lightpack does not read", name));
  int w = features.width, h = features.height;
  if (w > kMaxTextureSide || h > kMaxTextureSide) {
    throw Error(fmt::format("{}: {}x{} is larger than {} on a side", name, w, h, kMaxTextureSide));
  }
  const std::unique_ptr<std::uint8_t, void (*)(void*)> pixels(WebPDecodeRGBA(bytes.data(), bytes.size(), &w, &h), WebPFree);
  if (!pixels) throw Error(fmt::format("{}: corrupt WebP", name));
  return flippedRows(pixels.get(), w, h);
#else
  (void)bytes;
  throw Error(fmt::format("{}: a WebP image, which the web build does not decode (use PNG or JPEG)", name));
#endif
}

}  // namespace

#if LIGHTPACK_HAS_JPEG_WEBP
bool decodesWebP() { return true; }
#else
bool decodesWebP() { return false; }
#endif

// A RIFF file of form "WEBP" (RFC 9649 §2.5).
bool isWebP(const unsigned char* bytes, std::size_t size) {
  return size >= 12 && std::memcmp(bytes, "RIFF", 4) == 0 && std::memcmp(bytes + 8, "WEBP", 4) == 0;
}

TextureData decodeTexture(const unsigned char* data, std::size_t size, const std::string& name) {
  if (size > kMaxTextureFileBytes) throw Error(fmt::format("{}: larger than {} MiB", name, kMaxTextureFileBytes >> 20));
  const std::span<const unsigned char> bytes(data, size);

  // Only PNG, JPEG and WebP, by their signatures (stb_image would also take BMP, GIF, PSD, ...).
  const unsigned char png[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  const bool isPng = bytes.size() >= 8 && std::memcmp(bytes.data(), png, 8) == 0;
  const bool isJpeg = bytes.size() >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF;
  if (isWebP(data, size)) return decodeWebP(bytes, name);
  if (!isPng && !isJpeg) throw Error(fmt::format("{}: not a PNG, JPEG or WebP file", name));

  const int length = static_cast<int>(bytes.size());
  int w = 0, h = 0, channels = 0;
  if (isPng) checkPngChunks(bytes, name);
  if (isPng && bytes.size() >= 24) {
    // The size cap is checked on the IHDR chunk itself: stb_image refuses absurd sizes with an
    // unhelpful "unknown image type".
    auto be32 = [&](std::size_t at) {
      return (std::uint32_t(bytes[at]) << 24) | (std::uint32_t(bytes[at + 1]) << 16) |
             (std::uint32_t(bytes[at + 2]) << 8) | std::uint32_t(bytes[at + 3]);
    };
    const std::uint32_t pw = be32(16), ph = be32(20);
    if (pw > static_cast<std::uint32_t>(kMaxTextureSide) || ph > static_cast<std::uint32_t>(kMaxTextureSide)) {
      throw Error(fmt::format("{}: {}x{} is larger than {} on a side", name, pw, ph, kMaxTextureSide));
    }
  }
  if (!stbi_info_from_memory(data, length, &w, &h, &channels)) {
    throw Error(fmt::format("{}: corrupt {} ({})", name, isPng ? "PNG" : "JPEG", stbi_failure_reason()));
  }
  if (w > kMaxTextureSide || h > kMaxTextureSide) {
    throw Error(fmt::format("{}: {}x{} is larger than {} on a side", name, w, h, kMaxTextureSide));
  }
  std::unique_ptr<stbi_uc, void (*)(void*)> pixels(stbi_load_from_memory(data, length, &w, &h, &channels, 4),
                                                  stbi_image_free);
  if (!pixels) throw Error(fmt::format("{}: corrupt {} ({})", name, isPng ? "PNG" : "JPEG", stbi_failure_reason()));
  return flippedRows(pixels.get(), w, h);
}

TextureArrayData buildTextureArray(const std::vector<TextureData>& textures, bool srgb) {
  TextureArrayData array;
  for (const TextureData& t : textures) {
    array.width = std::max(array.width, std::min(t.width, kMaxLayerSide));
    array.height = std::max(array.height, std::min(t.height, kMaxLayerSide));
  }
  array.layers = static_cast<int>(textures.size()) + 1;
  const std::size_t layerBytes = static_cast<std::size_t>(array.width) * array.height * 4;
  array.rgba.assign(layerBytes * static_cast<std::size_t>(array.layers), 255);  // layer 0: white
  parallelFor(textures.size(), [&](std::size_t i) {  // stb_image_resize keeps no state between calls
    const TextureData& t = textures[i];
    std::uint8_t* layer = array.rgba.data() + layerBytes * (i + 1);
    if (t.width == array.width && t.height == array.height) {
      std::memcpy(layer, t.rgba.data(), layerBytes);
    } else if (!(srgb ? stbir_resize_uint8_srgb(t.rgba.data(), t.width, t.height, 0, layer, array.width, array.height,
                                                0, 4, 3 /* alpha channel */, 0)
                      : stbir_resize_uint8(t.rgba.data(), t.width, t.height, 0, layer, array.width, array.height, 0, 4))) {
      throw Error(fmt::format("texture {}: could not resize {}x{} to {}x{}", i, t.width, t.height, array.width,
                              array.height));
    }
  });
  return array;
}

}  // namespace lightpack
