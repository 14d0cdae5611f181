// Move-only RAII owners of OpenGL object names (the Magnum habit): each frees its name exactly
// once, copies are impossible, a moved-from object owns nothing. Construct them with a current
// context (without one, construction throws lightpack::Error rather than letting libepoxy
// abort); `NoCreate` makes an empty one before a context exists. An object destroyed after its
// context (or while another is current) cannot free its name: it logs that once and goes.
#pragma once

#include "lightpack/image_io.hpp"

#include "lightpack/gl/gl_api.hpp"
#include "lightpack/gl/texel_layout.hpp"

#include <glm/vec2.hpp>

#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace lightpack::gl {

struct NoCreateT {};
inline constexpr NoCreateT NoCreate{};

namespace detail {
void noteCreated();
void noteDeleted();

/// The serial of the lightpack Context current on this thread; throws lightpack::Error naming
/// `what` ("a buffer", "a Program") when there is none.
std::uint64_t requireContext(const char* what);
/// Whether `context` (a serial from requireContext) is still current, so a name made in it can
/// be deleted; if not, logs once (per kind) that `what` outlived its context.
bool stillCurrent(std::uint64_t context, const char* what);

template <class Traits>
class Name {
 public:
  Name() : context_(requireContext(Traits::kWhat)), id_(Traits::create()) { if (id_) noteCreated(); }
  explicit Name(NoCreateT) {}
  ~Name() { reset(); }
  Name(const Name&) = delete;
  Name& operator=(const Name&) = delete;
  Name(Name&& other) noexcept : context_(other.context_), id_(std::exchange(other.id_, 0)) {}
  Name& operator=(Name&& other) noexcept {
    if (this != &other) {
      reset();
      context_ = other.context_;
      id_ = std::exchange(other.id_, 0);
    }
    return *this;
  }
  GLuint id() const { return id_; }
  explicit operator bool() const { return id_ != 0; }

 private:
  void reset() {
    if (id_) {
      if (stillCurrent(context_, Traits::kWhat)) Traits::destroy(id_);
      noteDeleted();
      id_ = 0;
    }
  }
  std::uint64_t context_ = 0;
  GLuint id_ = 0;
};

struct BufferTraits {
  static constexpr const char* kWhat = "a buffer";
  static GLuint create() { GLuint id = 0; glGenBuffers(1, &id); return id; }
  static void destroy(GLuint id) { glDeleteBuffers(1, &id); }
};
struct VertexArrayTraits {
  static constexpr const char* kWhat = "a vertex array";
  static GLuint create() { GLuint id = 0; glGenVertexArrays(1, &id); return id; }
  static void destroy(GLuint id) { glDeleteVertexArrays(1, &id); }
};
struct TextureTraits {
  static constexpr const char* kWhat = "a texture";
  static GLuint create() { GLuint id = 0; glGenTextures(1, &id); return id; }
  static void destroy(GLuint id) { glDeleteTextures(1, &id); }
};
struct FramebufferTraits {
  static constexpr const char* kWhat = "a framebuffer";
  static GLuint create() { GLuint id = 0; glGenFramebuffers(1, &id); return id; }
  static void destroy(GLuint id) { glDeleteFramebuffers(1, &id); }
};
struct SamplerTraits {
  static constexpr const char* kWhat = "a sampler";
  static GLuint create() { GLuint id = 0; glGenSamplers(1, &id); return id; }
  static void destroy(GLuint id) { glDeleteSamplers(1, &id); }
};
struct RenderbufferTraits {
  static constexpr const char* kWhat = "a renderbuffer";
  static GLuint create() { GLuint id = 0; glGenRenderbuffers(1, &id); return id; }
  static void destroy(GLuint id) { glDeleteRenderbuffers(1, &id); }
};
}  // namespace detail

/// A buffer object. `upload` replaces its contents (glBufferData).
class Buffer {
 public:
  Buffer() = default;
  explicit Buffer(NoCreateT) : name_(NoCreate) {}
  GLuint id() const { return name_.id(); }
  void upload(GLenum target, std::span<const std::byte> bytes, GLenum usage = GL_STATIC_DRAW);
  template <class T>
  void upload(GLenum target, std::span<const T> values, GLenum usage = GL_STATIC_DRAW) {
    upload(target, std::as_bytes(values), usage);
  }
  std::size_t size() const { return size_; }

 private:
  detail::Name<detail::BufferTraits> name_;
  std::size_t size_ = 0;
};

class VertexArray {
 public:
  VertexArray() = default;
  explicit VertexArray(NoCreateT) : name_(NoCreate) {}
  GLuint id() const { return name_.id(); }
  void bind() const { glBindVertexArray(name_.id()); }

 private:
  detail::Name<detail::VertexArrayTraits> name_;
};

/// A 2D array texture (the lecture's `texture(tex, vec3(uv, layer))`), RGBA8 or sRGB8_A8,
/// mipmapped, repeating.
class Texture2DArray {
 public:
  Texture2DArray() = default;
  explicit Texture2DArray(NoCreateT) : name_(NoCreate) {}
  /// `rgba` holds layers × height × width texels, 4 bytes each; row 0 is sampled at v = 0.
  /// `mips`: levels 1, 2, ... down to 1×1 as lightpack::mipLevels makes them; empty: the GL
  /// makes them (glGenerateMipmap).
  Texture2DArray(glm::ivec2 size, int layers, std::span<const unsigned char> rgba, bool srgb,
                 std::span<const std::vector<std::uint8_t>> mips = {});
  GLuint id() const { return name_.id(); }
  void bind(int unit) const;
  glm::ivec2 size() const { return size_; }
  int layers() const { return layers_; }

 private:
  detail::Name<detail::TextureTraits> name_;
  glm::ivec2 size_{0, 0};
  int layers_ = 0;
};

/// A 2D RGBA32F texture of float data, nearest filtering: pictures made on the CPU (debug
/// views), and positions and normals for shaders under test. `rgba` is width × height × 4
/// floats, row 0 at the bottom (GL order).
class FloatTexture2D {
 public:
  FloatTexture2D(glm::ivec2 size, std::span<const float> rgba);
  GLuint id() const { return name_.id(); }
  void bind(int unit) const;

 private:
  detail::Name<detail::TextureTraits> name_;
};

/// A sampler object (GL 3.3 core): wrap modes and filters that override a texture's own while
/// bound to a unit, so that one texture array serves materials sampled differently.
class Sampler {
 public:
  Sampler(GLenum wrapS, GLenum wrapT, GLenum magFilter, GLenum minFilter);
  explicit Sampler(NoCreateT) : name_(NoCreate) {}
  GLuint id() const { return name_.id(); }
  void bind(int unit) const { glBindSampler(static_cast<GLuint>(unit), name_.id()); }

 private:
  detail::Name<detail::SamplerTraits> name_;
};

/// Texels that shaders read by index (texel_table.glsl's LP_TEXEL_FETCH), in one texel format:
/// GL_RGBA32F (lights), GL_RG32UI (cluster ranges) or GL_R32UI (light indices).
class TexelTable {
 public:
  explicit TexelTable(GLenum format, TexelLayout layout = nativeTexelLayout());
  explicit TexelTable(NoCreateT) : buffer_(NoCreate), texture_(NoCreate) {}
  /// Replaces the contents, a whole number of texels (never empty: at least one texel is kept).
  void upload(std::span<const std::byte> bytes);
  /// Rewrites bytes [offset, offset + bytes.size()) in place, whole texels; returns false (and
  /// writes nothing) when the range is outside the last upload.
  bool update(std::size_t offset, std::span<const std::byte> bytes);
  void bind(int unit) const;
  std::size_t size() const { return bytes_; }
  GLuint textureId() const { return texture_.id(); }
  /// GL_TEXTURE_BUFFER or GL_TEXTURE_2D.
  GLenum target() const;
  /// The most texels a table of `layout` holds on the current GL (GL_MAX_TEXTURE_BUFFER_SIZE, or
  /// kTexelTableWidth × GL_MAX_TEXTURE_SIZE).
  static std::size_t maxTexels(TexelLayout layout = nativeTexelLayout());

 private:
  void uploadRows(std::span<const std::byte> bytes);
  void writeRows(std::size_t firstTexel, std::span<const std::byte> bytes) const;
  GLenum format_ = GL_RGBA32F;
  TexelLayout layout_ = TexelLayout::BufferTexture;
  std::size_t texelBytes_ = 16;
  std::size_t bytes_ = 0;
  int rows_ = 0;
  Buffer buffer_;  // BufferTexture: the texels; Rows2D: unused
  detail::Name<detail::TextureTraits> texture_;
};

/// A 2D array of 32-bit float depth layers that shaders read as a sampler2DArrayShadow (hardware
/// comparison, bilinear: each lookup is a 2×2 percentage-closer filter), with a framebuffer that
/// draws into one layer at a time: shadow maps (docs/shadows.md).
class DepthArray {
 public:
  explicit DepthArray(NoCreateT) : texture_(NoCreate), fbo_(NoCreate) {}
  /// Throws lightpack::Error when this GL cannot hold `layers` layers of `side`² texels.
  DepthArray(int side, int layers);
  /// Binds layer `layer`'s framebuffer (depth only) and clears it to 1.
  void drawInto(int layer) const;
  void bind(int unit) const;
  /// One layer's depths, row 0 at the bottom (GL order): side² floats in [0, 1].
  std::vector<float> readLayer(int layer) const;
  int side() const { return side_; }
  int layers() const { return layers_; }

 private:
  detail::Name<detail::TextureTraits> texture_;
  detail::Name<detail::FramebufferTraits> fbo_;
  int side_ = 0;
  int layers_ = 0;
};

/// An offscreen target: an RGBA32F colour texture (linear values, no clamping; sample it to show
/// it) and a 24-bit depth buffer.
class Framebuffer {
 public:
  explicit Framebuffer(NoCreateT) : fbo_(NoCreate), color_(NoCreate), depth_(NoCreate) {}
  explicit Framebuffer(glm::ivec2 size);
  void bind() const;
  glm::ivec2 size() const { return size_; }
  /// The colour texture as an Image: linear RGBA floats, row 0 at the top (as image files
  /// store it). Waits for drawing to finish.
  Image readImage() const;
  /// width × height × 4 floats, row 0 at the bottom (GL order).
  std::vector<float> readRgba() const;
  /// The same into `pixels` (resized), so that a loop reading many frames reuses one buffer.
  void readRgba(std::vector<float>& pixels) const;
  GLuint id() const { return fbo_.id(); }
  GLuint colorTexture() const { return color_.id(); }

 private:
  detail::Name<detail::FramebufferTraits> fbo_;
  detail::Name<detail::TextureTraits> color_;
  detail::Name<detail::RenderbufferTraits> depth_;
  glm::ivec2 size_{0, 0};
};

}  // namespace lightpack::gl
