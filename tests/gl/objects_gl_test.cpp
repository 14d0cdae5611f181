// RAII GL objects: move-only, each name freed exactly once; the float target keeps values > 1.
#include "gl_test.hpp"

#include "lightpack/gl/testing.hpp"

#include "lightpack/error.hpp"
#include "lightpack/gl/objects.hpp"

#include <type_traits>

namespace lightpack::testing {
namespace {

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

TEST_F(GLTest, HeadlessContextIsOpenGL33CoreOrNewer) {
  const gl::ContextInfo& info = context().info();
  EXPECT_GE(info.major * 10 + info.minor, 33) << info.version;
  EXPECT_FALSE(info.renderer.empty());
  EXPECT_TRUE(info.platform == "EGL surfaceless" || info.platform == "EGL device") << info.platform;
}

}  // namespace
}  // namespace lightpack::testing
