// Thumbnails as lightpack render writes them: JPEG and WebP (decoded here with TurboJPEG and
// libwebp, independent of the writers' code path), and transparent backgrounds.
#include "run_lightpack.hpp"

#include "lightpack/image_io.hpp"

#include <gtest/gtest.h>
#include <turbojpeg.h>
#include <webp/decode.h>

#include <cmath>
#include <memory>

namespace lightpack {
namespace {

using clitest::freshDir;
using clitest::lightpack;
using clitest::readBytes;
using clitest::RunResult;
namespace fs = std::filesystem;

struct Decoded {
  int width = 0, height = 0, channels = 0;
  std::vector<unsigned char> bytes;
  int at(int x, int y, int c) const { return bytes[(static_cast<std::size_t>(y) * width + x) * channels + c]; }
};

Decoded decodeJpeg(const std::string& data) {
  Decoded out;
  const std::unique_ptr<void, int (*)(tjhandle)> decoder(tjInitDecompress(), tjDestroy);
  int subsampling = 0, colorspace = 0;
  const auto* bytes = reinterpret_cast<const unsigned char*>(data.data());
  if (tjDecompressHeader3(decoder.get(), bytes, data.size(), &out.width, &out.height, &subsampling, &colorspace) != 0) return {};
  out.channels = 3;
  out.bytes.resize(static_cast<std::size_t>(out.width) * out.height * 3);
  if (tjDecompress2(decoder.get(), bytes, data.size(), out.bytes.data(), out.width, 0, out.height, TJPF_RGB, 0) != 0) return {};
  return out;
}

Decoded decodeWebp(const std::string& data) {
  Decoded out;
  out.channels = 4;
  uint8_t* pixels = WebPDecodeRGBA(reinterpret_cast<const uint8_t*>(data.data()), data.size(), &out.width, &out.height);
  if (!pixels) return {};
  out.bytes.assign(pixels, pixels + static_cast<std::size_t>(out.width) * out.height * 4);
  WebPFree(pixels);
  return out;
}

// Mean absolute difference of the colour channels, in 0..255, between a decoded image and a PNG.
double meanDifference(const Decoded& decoded, const Image& png) {
  double sum = 0;
  for (int y = 0; y < png.height; ++y) {
    for (int x = 0; x < png.width; ++x) {
      for (int c = 0; c < 3; ++c) sum += std::abs(decoded.at(x, y, c) - png.pixel(x, y)[c] * 255.0);
    }
  }
  return sum / (3.0 * png.width * png.height);
}

TEST(Thumbnails, JpegAndWebpHoldThePicturesPngHolds) {
  const fs::path dir = freshDir("thumbnails");
  for (const char* name : {"a.png", "a.jpg", "a.webp"}) {
    const RunResult run = lightpack({"render", "examples/four-lights.json", "-o", (dir / name).string(), "--size", "160x90"});
    ASSERT_EQ(run.exitCode, 0) << run.output;
  }
  const Image png = readPng8(dir / "a.png");
  const Decoded jpeg = decodeJpeg(readBytes(dir / "a.jpg")), webp = decodeWebp(readBytes(dir / "a.webp"));
  ASSERT_EQ(jpeg.width, 160);
  ASSERT_EQ(webp.height, 90);
  // Lossy at quality 90: close to the PNG on average, far from anything else.
  EXPECT_LT(meanDifference(jpeg, png), 3.0);
  EXPECT_LT(meanDifference(webp, png), 3.0);
  EXPECT_EQ(webp.at(80, 45, 3), 255);  // opaque
  const RunResult tooWide = lightpack({"render", "examples/sun.json", "-o", (dir / "w.webp").string(), "--size", "16384x8"});
  EXPECT_EQ(tooWide.exitCode, 2) << tooWide.output;
  EXPECT_NE(tooWide.output.find("a WebP is at most 16383 pixels on a side"), std::string::npos) << tooWide.output;
  const RunResult unknown = lightpack({"render", "examples/sun.json", "-o", (dir / "a.gif").string()});
  EXPECT_NE(unknown.output.find("(use .png, .jpg, .webp, .exr or .pfm)"), std::string::npos) << unknown.output;
}

TEST(Thumbnails, BackgroundNoneIsTransparentWithOrWithoutAnEnvironment) {
  const fs::path dir = freshDir("thumbnails-transparent");
  for (const char* scene : {"examples/four-lights.json", "examples/environment.json"}) {  // no environment; a panorama
    const fs::path png = dir / (fs::path(scene).stem().string() + ".png"), webp = dir / (fs::path(scene).stem().string() + ".webp");
    for (const fs::path& out : {png, webp}) {
      const RunResult run = lightpack({"render", scene, "-o", out.string(), "--size", "160x90", "--background", "none",
                                       "--camera", "0"});
      ASSERT_EQ(run.exitCode, 0) << run.output;
    }
    const Image image = readPng8(png);
    EXPECT_EQ(image.pixel(0, 0)[3], 0.0f) << scene << ": the sky is transparent";
    EXPECT_EQ(image.pixel(80, 60)[3], 1.0f) << scene << ": what is drawn is opaque";
    const Decoded decoded = decodeWebp(readBytes(webp));
    EXPECT_EQ(decoded.at(0, 0, 3), 0) << scene;
    EXPECT_EQ(decoded.at(80, 60, 3), 255) << scene;
  }
  const RunResult opaque = lightpack({"render", "examples/four-lights.json", "-o", (dir / "o.png").string(), "--size", "160x90"});
  ASSERT_EQ(opaque.exitCode, 0) << opaque.output;
  EXPECT_EQ(readPng8(dir / "o.png").pixel(0, 0)[3], 1.0f);  // the default: opaque
}

// An edge pixel drawn over a transparent background holds colour × coverage (premultiplied);
// PNG and WebP store straight alpha, so it is written as colour / coverage: a half-covered
// pixel of linear 0.25 premultiplied is linear 0.5, sRGB 188.
TEST(Thumbnails, PartlyCoveredPixelsAreWrittenWithStraightAlpha) {
  const fs::path dir = freshDir("thumbnails-alpha");
  Image image{2, 1, {0.25f, 0.25f, 0.25f, 0.5f, 0.25f, 0.25f, 0.25f, 1.0f}};
  writeImage(dir / "edge.png", image);
  const Image back = readPng8(dir / "edge.png");
  EXPECT_EQ(std::lround(back.pixel(0, 0)[0] * 255), 188);
  EXPECT_EQ(std::lround(back.pixel(0, 0)[3] * 255), 128);
  EXPECT_EQ(std::lround(back.pixel(1, 0)[0] * 255), linearToSrgb8(0.25f));  // opaque: as it is
}

}  // namespace
}  // namespace lightpack
