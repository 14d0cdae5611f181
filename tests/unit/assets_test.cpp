// Built-in meshes (docs/scene-format.md), OBJ loading, texture decoding and the texture array, images.
#include "test_support.hpp"
#include "lightpack/error.hpp"
#include "lightpack/image_io.hpp"
#include "lightpack/mesh.hpp"
#include "lightpack/texture.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace lightpack {
namespace {

namespace fs = std::filesystem;
using test_support::errorOf;
const fs::path kExamples = fs::path(LIGHTPACK_SOURCE_DIR) / "examples";

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "lightpack-assets-test";
  fs::create_directories(dir);
  return dir / name;
}

// Every triangle faces outward: its geometric normal agrees with the stored vertex normals.
void expectOutwardWinding(const MeshData& m) {
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
    const glm::vec3 n = glm::cross(b - a, c - a);
    if (glm::length(n) < 1e-9f) continue;
    EXPECT_GT(glm::dot(n, m.normals[m.indices[t]]), 0) << "triangle " << t / 3;
  }
}

TEST(Meshes, PlaneIsTheUnitSquareInXZFacingUp) {
  const MeshData m = makePlane();
  for (const glm::vec3 p : m.positions) {
    EXPECT_EQ(std::abs(p.x), 0.5f);
    EXPECT_EQ(p.y, 0.0f);
    EXPECT_EQ(std::abs(p.z), 0.5f);
  }
  for (const glm::vec3 n : m.normals) EXPECT_EQ(n, glm::vec3(0, 1, 0));
  for (const glm::vec2 uv : m.uvs) EXPECT_TRUE((uv.x == 0 || uv.x == 1) && (uv.y == 0 || uv.y == 1));
  EXPECT_FALSE(m.closed);
  EXPECT_FALSE(isClosed(m));
  expectOutwardWinding(m);
}

TEST(Meshes, CubeAndSphereAreClosedAndWoundOutward) {
  const MeshData cube = makeCube(), sphere = makeSphere();
  EXPECT_TRUE(isClosed(cube));
  EXPECT_TRUE(isClosed(sphere));
  EXPECT_EQ(cube.indices.size(), 36u);
  expectOutwardWinding(cube);
  expectOutwardWinding(sphere);
  for (const glm::vec3 p : sphere.positions) EXPECT_NEAR(glm::length(p), 0.5f, 1e-6f);
  for (const glm::vec3 p : cube.positions) EXPECT_EQ(std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}), 0.5f);
}

TEST(Meshes, ObjWithoutNormalsGetsSmoothOnes) {
  const MeshData torus = loadObj(kExamples / "models/torus.obj");
  EXPECT_EQ(torus.indices.size(), 32u * 16u * 2u * 3u);  // quads triangulated
  EXPECT_TRUE(torus.closed);
  for (const glm::vec3 n : torus.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
  expectOutwardWinding(torus);
}

TEST(Meshes, ObjErrorsNameTheFile) {
  const fs::path empty = scratch("empty.obj");
  std::ofstream(empty) << "# nothing here\n";
  try {
    loadObj(empty);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("empty.obj: has no faces"), std::string::npos) << e.what();
  }
  EXPECT_THROW(loadObj(scratch("does-not-exist.obj")), Error);
}

TEST(Textures, DecodesPngWithRowZeroAtTheBottom) {
  const TextureData t = loadTexture(kExamples / "textures/checker.png");
  EXPECT_EQ(t.width, 256);
  EXPECT_EQ(t.height, 256);
  // checker.png: the square at the file's top-left (x, y) = (0, 0) is light (220); the file's
  // last row is row 0 here, and (0, 255) lies in a dark square (0 + 7 odd -> 90).
  EXPECT_EQ(t.rgba[(255 * 256 + 0) * 4], 220);
  EXPECT_EQ(t.rgba[0], 90);
}

TEST(Textures, ACorruptChunkTypeIsEscapedNotEchoed) {
  // The PNG signature, then a chunk whose type holds control bytes and whose length runs past
  // the end: the message shows the type as \x03\x01AB, so nothing reaches the terminal raw.
  const fs::path path = scratch("control-chunk.png");
  const unsigned char bytes[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0x10, 0, 0x03, 0x01, 'A', 'B',
                                 0, 0, 0, 0};
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes), sizeof bytes);
  try {
    loadTexture(path);
    FAIL() << "a corrupt PNG loaded";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("chunk \"\\x03\\x01AB\" of 4096 bytes runs past the end"), std::string::npos) << message;
    for (const char c : message) EXPECT_TRUE(c >= 0x20 || c == '\n') << "a control byte in: " << message;
  }
}

TEST(Textures, ArrayHasAWhiteLayerZeroAndCommonSize) {
  const TextureData a{4, 2, std::vector<std::uint8_t>(4 * 2 * 4, 10)};
  const TextureData b{2, 8, std::vector<std::uint8_t>(2 * 8 * 4, 200)};
  const TextureArrayData array = buildTextureArray({a, b});
  EXPECT_EQ(array.width, 4);
  EXPECT_EQ(array.height, 8);
  EXPECT_EQ(array.layers, 3);
  EXPECT_EQ(array.rgba.size(), 4u * 8u * 3u * 4u);
  EXPECT_EQ(array.rgba[0], 255);                 // layer 0: white
  EXPECT_EQ(array.rgba[4 * 8 * 4], 10);          // layer 1: a, resized; a flat colour stays flat
  EXPECT_EQ(array.rgba[2 * 4 * 8 * 4 + 5], 200); // layer 2: b
  const TextureArrayData none = buildTextureArray({});
  EXPECT_EQ(none.layers, 1);
  EXPECT_EQ(none.width, 1);
}

// mipLevels, by hand: each texel the mean of the 2×2 above it (colour in linear light for sRGB).
TEST(Textures, MipLevelsAverageTwoByTwo) {
  TextureArrayData array{5, 3, 2, std::vector<std::uint8_t>(5 * 3 * 2 * 4, 0)};
  const auto texel = [&](int layer, int x, int y) { return array.rgba.data() + ((layer * 3 + y) * 5 + x) * 4; };
  // Layer 1, rows 0-1, columns 0-1: red 0, 255, 0, 255; alpha 10, 20, 30, 40; green 40 everywhere.
  const std::uint8_t reds[4] = {0, 255, 0, 255}, alphas[4] = {10, 20, 30, 40};
  for (int i = 0; i < 4; ++i) {
    std::uint8_t* t = texel(1, i % 2, i / 2);
    t[0] = reds[i], t[1] = 40, t[3] = alphas[i];
  }
  texel(1, 4, 0)[0] = 99;  // column 4 of an odd width reaches no texel of level 1 (5 -> 2)
  const auto data = mipLevels(array, /*srgb=*/false);
  ASSERT_EQ(data.size(), 2u);                 // 5x3 -> 2x1 -> 1x1
  ASSERT_EQ(data[0].size(), 2u * 1u * 2u * 4u);
  ASSERT_EQ(data[1].size(), 1u * 1u * 2u * 4u);
  const std::uint8_t* l1 = data[0].data() + 2 * 4;  // layer 1, texel (0, 0)
  EXPECT_EQ(l1[0], 128);   // (0 + 255 + 0 + 255 + 2) / 4
  EXPECT_EQ(l1[1], 40);
  EXPECT_EQ(l1[3], 25);    // (10 + 20 + 30 + 40 + 2) / 4
  EXPECT_EQ(l1[4], 0) << "texel (1, 0) covers columns 2-3 only";
  EXPECT_EQ(data[0][0], 0) << "layer 0 stays black";
  // sRGB: red is averaged in linear light, 0.5, which encodes as 188 (1.055 · 0.5^(1/2.4) − 0.055
  // = 0.7354, × 255 = 187.5); alpha (25) as it is.
  const auto colour = mipLevels(array, /*srgb=*/true);
  EXPECT_EQ(colour[0][2 * 4], 188);
  EXPECT_EQ(colour[0][2 * 4 + 3], 25);
  // A flat colour keeps its byte at every level, for every byte.
  for (int b = 0; b < 256; ++b) {
    const TextureArrayData flat{2, 2, 1, std::vector<std::uint8_t>(16, static_cast<std::uint8_t>(b))};
    EXPECT_EQ(mipLevels(flat, true)[0][0], b);
  }
  EXPECT_TRUE(mipLevels(TextureArrayData{1, 1, 1, {1, 2, 3, 4}}, true).empty()) << "1x1 has no level below";
}

TEST(Images, BoxDownsamplingAveragesEachBlock) {
  // A 4x2 image, factor 2: the left block holds 0, 1, 2, 3 (mean 1.5), the right 10, 10, 10, 14 (11).
  Image image{4, 2, std::vector<float>(32, 1.0f)};
  const float values[2][4] = {{0, 1, 10, 10}, {2, 3, 10, 14}};
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 4; ++x) image.pixel(x, y)[0] = values[y][x];
  }
  const Image small = boxDownsampled(image, 2);
  ASSERT_EQ(small.width, 2);
  ASSERT_EQ(small.height, 1);
  EXPECT_FLOAT_EQ(small.pixel(0, 0)[0], 1.5f);
  EXPECT_FLOAT_EQ(small.pixel(1, 0)[0], 11.0f);
  EXPECT_FLOAT_EQ(small.pixel(1, 0)[3], 1.0f);  // alpha averages too
  EXPECT_EQ(errorOf([&] { boxDownsampled(image, 3); }), "a 4x2 image cannot shrink by 3 (its sides must be multiples of it)");
}

TEST(Images, SrgbEncodingOfHandPickedValues) {
  EXPECT_EQ(linearToSrgb8(0.0f), 0);
  EXPECT_EQ(linearToSrgb8(1.0f), 255);
  EXPECT_EQ(linearToSrgb8(7.5f), 255);   // clamped: no tone mapping
  EXPECT_EQ(linearToSrgb8(-1.0f), 0);
  // 0.5 linear: 1.055 * 0.5^(1/2.4) - 0.055 = 0.735357 -> 187.5 -> 188
  EXPECT_EQ(linearToSrgb8(0.5f), 188);
  // 0.002 is on the linear segment: 12.92 * 0.002 = 0.02584 -> 6.59 -> 7
  EXPECT_EQ(linearToSrgb8(0.002f), 7);
}

TEST(Images, PfmRoundTripIsExactAndBottomUpOnDisk) {
  Image image{3, 2, {}};
  for (int i = 0; i < 24; ++i) image.rgba.push_back(i % 4 == 3 ? 1.0f : static_cast<float>(i) * 0.5f + 10.0f);
  const fs::path path = scratch("roundtrip.pfm");
  writeImage(path, image);
  const Image back = readPfm(path);
  EXPECT_EQ(back.rgba, image.rgba);
  // On disk the first row after the header is the image's bottom row (PFM's orientation).
  std::ifstream in(path, std::ios::binary);
  std::string header(std::string("PF\n3 2\n-1.0\n").size(), '\0');
  in.read(header.data(), static_cast<std::streamsize>(header.size()));
  EXPECT_EQ(header, "PF\n3 2\n-1.0\n");
  float first = 0;
  in.read(reinterpret_cast<char*>(&first), 4);
  EXPECT_EQ(first, image.pixel(0, 1)[0]);
}

TEST(Images, FailedWritesLeaveNothing) {
  const Image image{1, 1, {1, 1, 1, 1}};
  const fs::path dir = scratch("failed-writes");
  fs::remove_all(dir);
  fs::create_directories(dir);
  EXPECT_THROW(writeImage(dir / "no-such-folder" / "a.png", image), Error);
  EXPECT_THROW(writeImage(dir / "a.tga", image), Error);
  EXPECT_THROW(writeImage(dir / "a.png", Image{2, 2, {1, 1, 1, 1}}), Error);
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
}  // namespace lightpack
