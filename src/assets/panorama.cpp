#include "lightpack/panorama.hpp"

#include "lightpack/error.hpp"
#include "lightpack/file_io.hpp"

#include <fmt/format.h>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <stb_image.h>
#if LIGHTPACK_HAS_EXR
#include <tinyexr.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <limits>
#include <numbers>

namespace lightpack {

namespace {
constexpr float kPi = std::numbers::pi_v<float>;
constexpr std::uintmax_t kMaxPanoramaBytes = (std::uintmax_t{1} << 31) - 1;  // stb_image counts in an int

// stb_image reads a truncated Radiance file as if the rest were zeros: walk its scanlines first
// (flat RGBE, or the new run-length form: per channel, runs "128 + n, value" and literals "n, n
// values") and say where the pixels end. `at` is the first byte after the header.
void checkHdrComplete(std::span<const unsigned char> bytes, std::size_t at, int width, int height, const std::string& name) {
  const std::size_t size = bytes.size();
  for (int row = 0; row < height; ++row) {
    const bool runLength = width >= 8 && width < 32768 && at + 4 <= size && bytes[at] == 2 && bytes[at + 1] == 2 &&
                           ((bytes[at + 2] << 8) | bytes[at + 3]) == width;
    if (!runLength) {  // flat: stb_image then reads every pixel flat from here, from the first row again
      if (size - std::min(at, size) < static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4) {
        throw Error(fmt::format("{}: corrupt or truncated Radiance HDR (the pixels end in row {} of {})", name, row + 1, height));
      }
      return;
    }
    at += 4;
    for (int channel = 0; channel < 4; ++channel) {
      for (int x = 0; x < width;) {
        if (at >= size) throw Error(fmt::format("{}: corrupt or truncated Radiance HDR (the pixels end in row {} of {})", name, row + 1, height));
        const int count = bytes[at++];
        const bool run = count > 128;
        const int n = run ? count - 128 : count;
        if (n == 0 || x + n > width) throw Error(fmt::format("{}: corrupt Radiance HDR (a run overflows row {})", name, row + 1));
        at += run ? 1 : static_cast<std::size_t>(n);
        x += n;
      }
    }
    if (at > size) throw Error(fmt::format("{}: corrupt or truncated Radiance HDR (the pixels end in row {} of {})", name, row + 1, height));
  }
}

// The first byte after the header: the blank line, then the resolution line.
std::size_t hdrPixelStart(std::span<const unsigned char> bytes) {
  std::size_t at = 0;
  bool blank = false;
  while (at < bytes.size() && !blank) {
    const std::size_t start = at;
    while (at < bytes.size() && bytes[at] != '\n') ++at;
    blank = at == start;
    ++at;
  }
  while (at < bytes.size() && bytes[at] != '\n') ++at;  // "-Y H +X W"
  return at + 1;
}

// stb_image's reason for its last failure ("unknown" where it set none).
std::string stbReason() {
  const char* reason = stbi_failure_reason();
  return reason ? reason : "unknown";
}

Image readHdr(std::span<const unsigned char> bytes, const std::string& name) {
  const int length = static_cast<int>(bytes.size());
  int w = 0, h = 0, channels = 0;
  if (!stbi_is_hdr_from_memory(bytes.data(), length)) {
    throw Error(fmt::format("{}: not a Radiance HDR file (it does not start with #?RADIANCE or #?RGBE)", name));
  }
  if (!stbi_info_from_memory(bytes.data(), length, &w, &h, &channels) || w < 1 || h < 1) {
    throw Error(fmt::format("{}: corrupt Radiance HDR header ({})", name, stbReason()));
  }
  if (w > kMaxPanoramaSide || h > kMaxPanoramaSide) {
    throw Error(fmt::format("{}: {}x{} is larger than {} on a side", name, w, h, kMaxPanoramaSide));
  }
  if (static_cast<double>(w) * h * 16 >= 2147483648.0) {  // stb_image's own limit on what it allocates
    throw Error(fmt::format("{}: {}x{} needs {:.1f} GiB of floats; stb_image reads at most 2 GiB (16384 x 8191)", name, w, h,
                            static_cast<double>(w) * h * 16 / (1u << 30)));
  }
  checkHdrComplete(bytes, hdrPixelStart(bytes), w, h, name);
  std::unique_ptr<float, void (*)(void*)> pixels(stbi_loadf_from_memory(bytes.data(), length, &w, &h, &channels, 4),
                                                stbi_image_free);
  if (!pixels) throw Error(fmt::format("{}: corrupt or truncated Radiance HDR ({})", name, stbReason()));
  Image image{w, h, std::vector<float>(pixels.get(), pixels.get() + static_cast<std::size_t>(w) * h * 4)};
  for (std::size_t p = 3; p < image.rgba.size(); p += 4) image.rgba[p] = 1;
  return image;
}

Image readExr(std::span<const unsigned char> bytes, const std::string& name) {
#if LIGHTPACK_HAS_EXR
  float* rgba = nullptr;
  int w = 0, h = 0;
  const char* message = nullptr;
  if (LoadEXRFromMemory(&rgba, &w, &h, bytes.data(), bytes.size(), &message) != TINYEXR_SUCCESS) {
    const std::string why = message ? message : "unknown error";
    FreeEXRErrorMessage(message);
    throw Error(fmt::format("{}: corrupt or truncated OpenEXR ({})", name, why));
  }
  std::unique_ptr<float, void (*)(void*)> owned(rgba, std::free);
  if (w > kMaxPanoramaSide || h > kMaxPanoramaSide) {
    throw Error(fmt::format("{}: {}x{} is larger than {} on a side", name, w, h, kMaxPanoramaSide));
  }
  return Image{w, h, std::vector<float>(rgba, rgba + static_cast<std::size_t>(w) * h * 4)};
#else
  (void)bytes;
  throw Error(fmt::format("{}: OpenEXR is not in this build (the web build has no zlib); use .hdr", name));
#endif
}

// 0 → 1 as `x` goes from `edge - width / 2` to `edge + width / 2` (smoothstep).
float soft(float x, float edge, float width) {
  const float t = glm::clamp((x - edge) / width + 0.5f, 0.0f, 1.0f);
  return t * t * (3 - 2 * t);
}
}  // namespace

glm::vec2 panoramaUv(glm::vec3 d) {
  return {0.5f + std::atan2(d.z, d.x) / (2 * kPi), std::acos(glm::clamp(d.y, -1.0f, 1.0f)) / kPi};
}

glm::vec3 panoramaDirection(glm::vec2 uv) {
  const float azimuth = (uv.x - 0.5f) * 2 * kPi, polar = uv.y * kPi;
  return {std::sin(polar) * std::cos(azimuth), std::cos(polar), std::sin(polar) * std::sin(azimuth)};
}

glm::vec3 samplePanorama(const Image& panorama, glm::vec3 d) {
  const glm::vec2 uv = panoramaUv(d);
  // Texel centres at (i + 0.5) / size, as a GL texture is sampled.
  const float x = uv.x * static_cast<float>(panorama.width) - 0.5f, y = uv.y * static_cast<float>(panorama.height) - 0.5f;
  const float x0 = std::floor(x), y0 = std::floor(y), fx = x - x0, fy = y - y0;
  auto texel = [&](float tx, float ty) {
    const int ix = ((static_cast<int>(tx) % panorama.width) + panorama.width) % panorama.width;  // wraps in u
    const int iy = std::clamp(static_cast<int>(ty), 0, panorama.height - 1);                     // clamps in v
    const float* p = panorama.pixel(ix, iy);
    return glm::vec3(p[0], p[1], p[2]);
  };
  return glm::mix(glm::mix(texel(x0, y0), texel(x0 + 1, y0), fx), glm::mix(texel(x0, y0 + 1), texel(x0 + 1, y0 + 1), fx), fy);
}

Image decodePanorama(std::span<const unsigned char> bytes, std::string extension, const std::string& name) {
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
  if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    throw Error(fmt::format("{}: larger than stb_image reads (2 GiB)", name));
  }
  if (extension == ".hdr") return readHdr(bytes, name);
  if (extension == ".exr") return readExr(bytes, name);
  throw Error(fmt::format("{}: an environment is a .hdr or .exr panorama, not \"{}\"", name, extension));
}

Image loadPanorama(const std::filesystem::path& path) {
  const std::string name = path.string();
  const std::string extension = path.extension().string();
  if (std::string lower = extension; std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); }),
      lower != ".hdr" && lower != ".exr") {
    throw Error(fmt::format("{}: an environment is a .hdr or .exr panorama, not \"{}\"", name, extension));
  }
  return decodePanorama(readBytesCapped({path, kMaxPanoramaBytes, "environment", name}), extension, name);
}

Image neutralPanorama(int width) {
  const int height = std::max(width / 2, 1);
  Image image{width, height, std::vector<float>(static_cast<std::size_t>(width) * height * 4, 1.0f)};
  const float degree = kPi / 180;
  const float keyAzimuth = 45 * degree, keyElevation = 30 * degree;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const glm::vec3 d = panoramaDirection({(static_cast<float>(x) + 0.5f) / static_cast<float>(width),
                                             (static_cast<float>(y) + 0.5f) / static_cast<float>(height)});
      const float elevation = std::asin(glm::clamp(d.y, -1.0f, 1.0f));
      const float azimuth = std::atan2(d.z, d.x);
      // Floor below, a bright band at the horizon fading into the sky above.
      const float band = 0.8f + (0.35f - 0.8f) * soft(elevation, 15 * degree, 20 * degree);
      float value = 0.12f + (band - 0.12f) * soft(elevation, 0, 4 * degree);
      // The overhead box light: within 25° of +Y.
      value += (3.0f - value) * soft(elevation, 65 * degree, 4 * degree);
      // The key panel, warm: 20° wide, 15° high, about (45°, 30°).
      const float da = std::remainder(azimuth - keyAzimuth, 2 * kPi), de = elevation - keyElevation;
      const float panel = (1 - soft(std::abs(da), 10 * degree, 4 * degree)) * (1 - soft(std::abs(de), 7.5f * degree, 4 * degree));
      const glm::vec3 c = glm::mix(glm::vec3(value), 2.5f * glm::vec3(1.0f, 0.93f, 0.82f), panel);
      float* p = image.pixel(x, y);
      p[0] = c.r, p[1] = c.g, p[2] = c.b;
    }
  }
  return image;
}

}  // namespace lightpack
