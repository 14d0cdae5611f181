#include "lightpack/image_io.hpp"

#include "assets/image_encoders.hpp"

#include "lightpack/error.hpp"
#include "lightpack/file_io.hpp"

#include <fmt/format.h>
#include <stb_image.h>
#include <stb_image_write.h>
#if LIGHTPACK_HAS_EXR
#include <tinyexr.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>

namespace lightpack {

Image boxDownsampled(const Image& image, int factor) {
  if (factor < 1 || image.width % factor != 0 || image.height % factor != 0) {
    throw Error(fmt::format("a {}x{} image cannot shrink by {} (its sides must be multiples of it)", image.width,
                            image.height, factor));
  }
  Image small{image.width / factor, image.height / factor, {}};
  small.rgba.assign(static_cast<std::size_t>(small.width) * small.height * 4, 0.0f);
  const float weight = 1.0f / static_cast<float>(factor * factor);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      float* out = small.pixel(x / factor, y / factor);
      const float* in = image.pixel(x, y);
      for (int c = 0; c < 4; ++c) out[c] += in[c] * weight;
    }
  }
  return small;
}

ImageFormat imageFormatFor(const std::filesystem::path& path) {
  const std::string ext = lowercaseExtension(path);
  if (ext == ".png") return ImageFormat::Png;
  if (ext == ".exr") return ImageFormat::Exr;
  if (ext == ".pfm") return ImageFormat::Pfm;
  if (ext == ".jpg" || ext == ".jpeg") return ImageFormat::Jpeg;
  if (ext == ".webp") return ImageFormat::WebP;
  throw Error(fmt::format("{}: unknown image format \"{}\" (use .png, .jpg, .webp, .exr or .pfm)", path.string(), ext));
}

std::uint8_t linearToSrgb8(float linear) {
  const float c = std::clamp(std::isnan(linear) ? 0.0f : linear, 0.0f, 1.0f);
  const float encoded = c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
  return static_cast<std::uint8_t>(std::lround(encoded * 255.0f));
}

std::string imageSizeProblem(ImageFormat format, int width, int height) {
  // The formats' own limits: JPEG's 16-bit sides, WebP's 14-bit ones.
  const int largest = format == ImageFormat::Jpeg ? 65535 : format == ImageFormat::WebP ? 16383 : 0;
  if (largest && (width > largest || height > largest)) {
    return fmt::format("a {} is at most {} pixels on a side; {}x{} is not (use .png, .exr or .pfm)",
                       format == ImageFormat::Jpeg ? "JPEG" : "WebP", largest, width, height);
  }
  const double pngBytes = (4.0 * width + 1) * height;
  if (format == ImageFormat::Png && pngBytes > kMaxPngBytes) {
    return fmt::format("a {}x{} PNG would hold {:.2f} GiB of pixels; lightpack writes PNGs up to {:.1f} GiB "
                       "(use .exr or .pfm)", width, height, pngBytes / (1u << 30), kMaxPngBytes / (1u << 30));
  }
  return "";
}

namespace {

void writePng(const std::filesystem::path& path, const Image& image) {
  const std::vector<std::uint8_t> bytes = encoders::srgb8(image);
  if (!stbi_write_png(path.c_str(), image.width, image.height, 4, bytes.data(), image.width * 4)) {
    throw Error(fmt::format("{}: could not write PNG", path.string()));
  }
}

// PFM (Netpbm float): "PF", size, scale (-1 = little-endian), then RGB rows bottom to top.
void writePfm(const std::filesystem::path& path, const Image& image) {
  std::ofstream out(path, std::ios::binary);
  out << "PF\n" << image.width << " " << image.height << "\n-1.0\n";
  std::vector<float> row(static_cast<std::size_t>(image.width) * 3);
  for (int y = image.height - 1; y >= 0; --y) {
    for (int x = 0; x < image.width; ++x) std::memcpy(&row[static_cast<std::size_t>(x) * 3], image.pixel(x, y), 12);
    out.write(reinterpret_cast<const char*>(row.data()), static_cast<std::streamsize>(row.size() * sizeof(float)));
  }
  if (!out.flush()) throw Error(fmt::format("{}: could not write PFM", path.string()));
}

void writeExr(const std::filesystem::path& path, const Image& image) {
#if !LIGHTPACK_HAS_EXR  // the web build: tinyexr needs zlib, which it does not have
  (void)image;
  throw Error(fmt::format("{}: this build of lightpack writes no EXR (the web build); use .pfm or .png", path.string()));
#else
  const char* err = nullptr;
  if (SaveEXR(image.rgba.data(), image.width, image.height, 4, /*save_as_fp16=*/0, path.c_str(), &err) < 0) {
    const std::string why = err ? err : "unknown error";
    FreeEXRErrorMessage(err);
    throw Error(fmt::format("{}: could not write EXR ({})", path.string(), why));
  }
#endif
}

}  // namespace

void writeImage(const std::filesystem::path& path, const Image& image) {
  const ImageFormat format = imageFormatFor(path);
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
    throw Error(fmt::format("{}: image has no pixels or a wrong size", path.string()));
  }
  if (const std::string problem = imageSizeProblem(format, image.width, image.height); !problem.empty()) {
    throw Error(fmt::format("{}: {}", path.string(), problem));
  }
  writeAtomically(path, [&](const std::filesystem::path& temporary) {
    switch (format) {
      case ImageFormat::Png: writePng(temporary, image); break;
      case ImageFormat::Exr: writeExr(temporary, image); break;
      case ImageFormat::Pfm: writePfm(temporary, image); break;
      case ImageFormat::Jpeg: encoders::writeJpeg(temporary, image); break;
      case ImageFormat::WebP: encoders::writeWebp(temporary, image); break;
    }
    return true;
  });
}

Image readPfm(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string magic;
  Image image;
  float scale = 0;
  if (!(in >> magic >> image.width >> image.height >> scale) || (magic != "PF" && magic != "Pf") ||
      image.width <= 0 || image.height <= 0 || image.width > 65536 || image.height > 65536) {
    throw Error(fmt::format("{}: not a PFM file", path.string()));
  }
  in.get();  // the single whitespace after the scale
  if (scale > 0) throw Error(fmt::format("{}: big-endian PFM is not supported", path.string()));
  const int channels = magic == "PF" ? 3 : 1;
  std::vector<float> row(static_cast<std::size_t>(image.width) * channels);
  image.rgba.assign(static_cast<std::size_t>(image.width) * image.height * 4, 1.0f);
  for (int y = image.height - 1; y >= 0; --y) {
    if (!in.read(reinterpret_cast<char*>(row.data()), static_cast<std::streamsize>(row.size() * sizeof(float)))) {
      throw Error(fmt::format("{}: truncated PFM", path.string()));
    }
    for (int x = 0; x < image.width; ++x) {
      float* p = image.pixel(x, y);
      for (int c = 0; c < 3; ++c) p[c] = row[static_cast<std::size_t>(x) * channels + (channels == 3 ? c : 0)];
    }
  }
  return image;
}

Image readPng8(const std::filesystem::path& path) {
  int w = 0, h = 0, n = 0;
  std::unique_ptr<stbi_uc, void (*)(void*)> data(stbi_load(path.c_str(), &w, &h, &n, 4), stbi_image_free);
  if (!data) throw Error(fmt::format("{}: cannot read PNG ({})", path.string(), stbi_failure_reason()));
  Image image{w, h, std::vector<float>(static_cast<std::size_t>(w) * h * 4)};
  for (std::size_t i = 0; i < image.rgba.size(); ++i) image.rgba[i] = data.get()[i] / 255.0f;
  return image;
}

}  // namespace lightpack
