// Textures on the CPU: PNG, JPEG and WebP files (only those), decoded by stb_image and libwebp (not
// in the web build) with a size cap,
// and the scene's texture array: every texture a layer, all at one size.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace lightpack {

/// 8-bit RGBA, sRGB-encoded, row 0 at v = 0 (the bottom of the image, OpenGL's convention).
struct TextureData {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;
};

inline constexpr int kMaxTextureSide = 8192;
inline constexpr std::uintmax_t kMaxTextureFileBytes = 64u << 20;
/// Layers of the texture array are at most this large on a side (bigger ones are scaled down).
inline constexpr int kMaxLayerSide = 2048;

/// Decodes a PNG, JPEG or WebP file. Throws lightpack::Error naming the file and the problem (not
/// PNG/JPEG/WebP, corrupt, larger than kMaxTextureSide or kMaxTextureFileBytes).
TextureData loadTexture(const std::filesystem::path& path);

/// True where this build decodes WebP (not the web build).
bool decodesWebP();
/// True for the bytes of a WebP file (a RIFF file of form "WEBP").
bool isWebP(const unsigned char* bytes, std::size_t size);

/// Decodes PNG, JPEG or WebP bytes (a glTF image, say); `name` is used in messages. Same checks and
/// orientation as loadTexture.
TextureData decodeTexture(const unsigned char* bytes, std::size_t size, const std::string& name);

/// Layers for a 2D array texture: layer 0 is white (untextured materials), then `textures` in
/// order, each resized to the largest width and height among them: in linear light for sRGB
/// colour (`srgb`), as plain numbers for data (normals, metallic-roughness, occlusion).
struct TextureArrayData {
  int width = 1;
  int height = 1;
  int layers = 1;
  std::vector<std::uint8_t> rgba;  ///< layers × height × width × 4
};
/// (The layers are resized on every core: lightpack/parallel.hpp.)
TextureArrayData buildTextureArray(const std::vector<TextureData>& textures, bool srgb = true);

/// The mip levels 1, 2, ... of every layer of `array`, down to 1×1: level l is
/// max(1, width >> l) × max(1, height >> l) × layers × 4 bytes, each texel the mean of the 2×2
/// texels of the level above it (an odd size's last row or column reaches no texel below; a side
/// of 1 stays 1), in linear light for the colour
/// channels of an sRGB array (`srgb`), as plain numbers otherwise; alpha always as is. Made on
/// every core, for GLs that make them slowly themselves (docs/loading.md).
std::vector<std::vector<std::uint8_t>> mipLevels(const TextureArrayData& array, bool srgb);

}  // namespace lightpack
