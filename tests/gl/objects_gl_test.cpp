// RAII GL objects: move-only, each name freed exactly once; the float target keeps values > 1.
#include "gl_test.hpp"

#include "lightpack/gl/testing.hpp"

#include "lightpack/error.hpp"
#include "lightpack/texture.hpp"
#include "lightpack/gl/objects.hpp"
#include "lightpack/scene_assets.hpp"
#include "lightpack/gl/renderer.hpp"
#include "lightpack/gl/program.hpp"
#include "lightpack/gl/shader_library.hpp"

#include <glm/vec4.hpp>

#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include <type_traits>

namespace lightpack::testing {
namespace {

namespace fs = std::filesystem;

template <class T>
constexpr bool kMoveOnly = !std::is_copy_constructible_v<T> && !std::is_copy_assignable_v<T> &&
                           std::is_nothrow_move_constructible_v<T>;
static_assert(kMoveOnly<gl::Buffer> && kMoveOnly<gl::VertexArray> && kMoveOnly<gl::Texture2DArray> &&
              kMoveOnly<gl::testing::FloatTexture2D> && kMoveOnly<gl::Framebuffer>);

TEST_F(GLTest, ObjectsFreeTheirNamesExactlyOnce) {
  const int before = gl::testing::liveObjectCount();
  GLuint bufferId = 0, textureId = 0, vaoId = 0;
  {
    gl::Buffer buffer;
    const float data[] = {1, 2, 3};
    buffer.upload<float>(GL_ARRAY_BUFFER, data);
    bufferId = buffer.id();
    EXPECT_TRUE(glIsBuffer(bufferId));
    gl::Buffer moved = std::move(buffer);
    EXPECT_EQ(buffer.id(), 0u);
    EXPECT_EQ(moved.id(), bufferId);

    const unsigned char white[] = {255, 255, 255, 255};
    gl::Texture2DArray texture({1, 1}, 1, white, true);
    textureId = texture.id();
    EXPECT_TRUE(glIsTexture(textureId));

    gl::VertexArray vao;
    vao.bind();
    vaoId = vao.id();
    EXPECT_TRUE(glIsVertexArray(vaoId));
    glBindVertexArray(0);
    EXPECT_EQ(gl::testing::liveObjectCount(), before + 3);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
  }
  EXPECT_EQ(gl::testing::liveObjectCount(), before);
  EXPECT_FALSE(glIsBuffer(bufferId));
  EXPECT_FALSE(glIsTexture(textureId));
  EXPECT_FALSE(glIsVertexArray(vaoId));
}

TEST_F(GLTest, NoCreateMakesNothing) {
  const int before = gl::testing::liveObjectCount();
  gl::Buffer buffer(gl::NoCreate);
  gl::Framebuffer framebuffer(gl::NoCreate);
  EXPECT_EQ(buffer.id(), 0u);
  EXPECT_EQ(framebuffer.id(), 0u);
  EXPECT_EQ(gl::testing::liveObjectCount(), before);
}

TEST_F(GLTest, FloatFramebufferKeepsLinearValuesAboveOne) {
  gl::Framebuffer target({4, 3});
  target.bind();
  glClearColor(2.5f, -0.25f, 1e4f, 0.5f);
  glClear(GL_COLOR_BUFFER_BIT);
  const std::vector<float> pixels = target.readRgba();
  ASSERT_EQ(pixels.size(), 4u * 3u * 4u);
  EXPECT_EQ(pixels[0], 2.5f);
  EXPECT_EQ(pixels[1], -0.25f);
  EXPECT_EQ(pixels[2], 1e4f);
  EXPECT_EQ(pixels[47], 0.5f);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

TEST_F(GLTest, BadSizesAreErrors) {
  EXPECT_THROW(gl::Framebuffer({0, 10}), Error);
  EXPECT_THROW(gl::Framebuffer({1 << 20, 10}), Error);
  const unsigned char one[] = {0, 0, 0, 0};
  EXPECT_THROW(gl::Texture2DArray({2, 2}, 1, one, false), Error);
}

// Mip levels made on the CPU (software GLs: docs/loading.md) are the texture's levels.
TEST_F(GLTest, ArrayTextureTakesItsMipLevels) {
  TextureArrayData array{4, 2, 2, std::vector<std::uint8_t>(4 * 2 * 2 * 4)};
  for (std::size_t i = 0; i < array.rgba.size(); ++i) array.rgba[i] = static_cast<std::uint8_t>(i * 7);
  const auto mips = mipLevels(array, false);
  ASSERT_EQ(mips.size(), 2u);  // 4x2 -> 2x1 -> 1x1
  gl::Texture2DArray texture({4, 2}, 2, array.rgba, false, mips);
  glBindTexture(GL_TEXTURE_2D_ARRAY, texture.id());
  for (int level = 1; level <= 2; ++level) {
    std::vector<std::uint8_t> read(mips[static_cast<std::size_t>(level - 1)].size());
    glGetTexImage(GL_TEXTURE_2D_ARRAY, level, GL_RGBA, GL_UNSIGNED_BYTE, read.data());
    EXPECT_EQ(read, mips[static_cast<std::size_t>(level - 1)]) << "level " << level;
  }
  glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
  EXPECT_THROW(gl::Texture2DArray({4, 2}, 2, array.rgba, false, std::span(mips).first(1)), Error) << "a level short";
}

// Renderers given one ProgramCache share their programs (a batch of renders compiles once), and
// drawn in turn each keeps its own lights: a renderer whose program another fed gives it its
// lights again.
TEST_F(GLTest, RenderersSharingAProgramCacheKeepTheirOwnLights) {
  const LoadedScene loaded = loadSceneFile(fs::path(LIGHTPACK_SOURCE_DIR) / "examples/four-lights.json");
  Scene other = loaded.scene;
  for (Light& light : other.lights) light.color = {1, 1, 1};  // same programs, other lights
  const glm::ivec2 size{96, 54};
  const Image alone = gl::makeRenderer(gl::RendererKind::Forward, loaded.scene, loaded.assets)->render(loaded.scene.camera, size);
  const Image otherAlone = gl::makeRenderer(gl::RendererKind::Forward, other, loaded.assets)->render(other.camera, size);
  gl::RendererOptions options;
  options.programs = std::make_shared<gl::ProgramCache>();
  const auto a = gl::makeRenderer(gl::RendererKind::Forward, loaded.scene, loaded.assets, options);
  const auto b = gl::makeRenderer(gl::RendererKind::Forward, other, loaded.assets, options);
  EXPECT_EQ(a->render(loaded.scene.camera, size).rgba, alone.rgba);
  const std::size_t programs = options.programs->size();
  EXPECT_GT(programs, 0u);
  EXPECT_EQ(b->render(other.camera, size).rgba, otherAlone.rgba);
  EXPECT_EQ(options.programs->size(), programs) << "the second renderer compiled nothing";
  EXPECT_EQ(b->stats().programBuildMs, 0.0);
  EXPECT_EQ(a->render(loaded.scene.camera, size).rgba, alone.rgba) << "a's lights, after b fed the same program";
}

TEST_F(GLTest, HeadlessContextIsOpenGL33CoreOrNewer) {
  const gl::ContextInfo& info = context().info();
  EXPECT_GE(info.major * 10 + info.minor, 33) << info.version;
  EXPECT_FALSE(info.renderer.empty());
  EXPECT_TRUE(info.platform == "EGL surfaceless" || info.platform == "EGL device") << info.platform;
}


// Texel i of a table is read by LP_TEXEL_FETCH(table, i) (shaders/lightpack/texel_table.glsl), in
// both layouts: a table of 2,560 texels spans three rows of the 2D layout; each pixel of a 64 × 40
// target reads the texel of its own index from an R32UI and an RGBA32F table, after an update
// that crosses a row end.
TEST_F(GLTest, TexelTablesReadEveryTexelInBothLayouts) {
  constexpr int kWidth = 64, kHeight = 40, kTexels = kWidth * kHeight;
  static_assert(kTexels > 2 * gl::kTexelTableWidth);
  gl::ShaderLibrary shaders = gl::ShaderLibrary::withBuiltins();
  shaders.add("fullscreen.vert", "void main() {\n  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));\n"
                                 "  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);\n}\n");
  shaders.add("table.frag", "#include \"lightpack/texel_table.glsl\"\nuniform LP_UINT_TABLE ids;\nuniform LP_FLOAT_TABLE values;\n"
                            "out vec4 color;\nvoid main() {\n  int i = int(gl_FragCoord.y) * 64 + int(gl_FragCoord.x);\n"
                            "  color = vec4(float(LP_TEXEL_FETCH(ids, i).r), LP_TEXEL_FETCH(values, i).xy, 0.0);\n}\n");
  for (const gl::TexelLayout layout : {gl::TexelLayout::BufferTexture, gl::TexelLayout::Rows2D}) {
    SCOPED_TRACE(layout == gl::TexelLayout::Rows2D ? "rows of a 2D texture" : "buffer texture");
    std::vector<std::pair<std::string, std::string>> defines;
    if (layout == gl::TexelLayout::Rows2D) defines.emplace_back("LP_TEXEL_TABLES_2D", "1");
    gl::Program program(gl::ProgramSources{"fullscreen.vert", "table.frag", defines, &shaders, false});
    std::vector<std::uint32_t> ids(kTexels);
    std::vector<glm::vec4> values(kTexels);
    for (int i = 0; i < kTexels; ++i) {
      ids[i] = static_cast<std::uint32_t>(7 * i + 3);
      values[i] = glm::vec4(0.5f * static_cast<float>(i), -static_cast<float>(i), 0, 1);
    }
    gl::TexelTable idTable(GL_R32UI, layout), valueTable(GL_RGBA32F, layout);
    idTable.upload(std::as_bytes(std::span(ids)));
    valueTable.upload(std::as_bytes(std::span(values)));
    // Rewrite texels [1000, 2100): the first row's tail, the second row whole, the third's head.
    for (int i = 1000; i < 2100; ++i) ids[i] = static_cast<std::uint32_t>(100000 + i);
    ASSERT_TRUE(idTable.update(1000 * sizeof(std::uint32_t), std::as_bytes(std::span(ids).subspan(1000, 1100))));
    EXPECT_FALSE(idTable.update(kTexels * sizeof(std::uint32_t), std::as_bytes(std::span(ids).first(1))));

    gl::Framebuffer target({kWidth, kHeight});
    target.bind();
    idTable.bind(0);
    valueTable.bind(1);
    program.setUniform("ids", 0);
    program.setUniform("values", 1);
    program.updateUniforms();
    gl::VertexArray empty;
    empty.bind();
    glViewport(0, 0, kWidth, kHeight);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    const std::vector<float> pixels = target.readRgba();
    int wrong = 0;
    for (int i = 0; i < kTexels; ++i) {
      const float* p = &pixels[4 * static_cast<std::size_t>(i)];
      wrong += p[0] != static_cast<float>(ids[i]) || p[1] != values[i].x || p[2] != values[i].y;
    }
    EXPECT_EQ(wrong, 0) << "of " << kTexels << " texels";
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }
}

}  // namespace
}  // namespace lightpack::testing
