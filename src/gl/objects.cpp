#include "lightpack/gl/objects.hpp"
#include "lightpack/gl/testing.hpp"

#include "lightpack/error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cstring>
#include <vector>

namespace lightpack::gl {

namespace {
std::atomic<int> live{0};

// Binds `texture` to `target` on the active unit for a scope, then puts back what was bound
// there: making or filling a texture never unbinds one a caller bound for drawing (a Framebuffer
// made, or a TexelTable filled, after ClusteredLights::bind).
class TextureScope {
 public:
  TextureScope(GLenum target, GLuint texture) : target_(target) {
    glGetIntegerv(target == GL_TEXTURE_2D ? GL_TEXTURE_BINDING_2D : GL_TEXTURE_BINDING_2D_ARRAY, &previous_);
    glBindTexture(target, texture);
  }
  ~TextureScope() { glBindTexture(target_, static_cast<GLuint>(previous_)); }
  TextureScope(const TextureScope&) = delete;
  TextureScope& operator=(const TextureScope&) = delete;

 private:
  GLenum target_;
  GLint previous_ = 0;
};
}  // namespace

int testing::liveObjectCount() { return live.load(); }
void detail::noteCreated() { ++live; }
void detail::noteDeleted() { --live; }

void Buffer::upload(GLenum target, std::span<const std::byte> bytes, GLenum usage) {
  glBindBuffer(target, id());
  glBufferData(target, static_cast<GLsizeiptr>(bytes.size()), bytes.data(), usage);
  size_ = bytes.size();
}

namespace {
struct TexelFormat {
  GLenum internal, format, type;
  std::size_t bytes;
};
TexelFormat texelFormat(GLenum internal) {
  switch (internal) {
    case GL_RGBA32F: return {GL_RGBA32F, GL_RGBA, GL_FLOAT, 16};
    case GL_RG32UI: return {GL_RG32UI, GL_RG_INTEGER, GL_UNSIGNED_INT, 8};
    case GL_R32UI: return {GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, 4};
    default: throw Error(fmt::format("a texel table holds GL_RGBA32F, GL_RG32UI or GL_R32UI texels, not 0x{:x}", internal));
  }
}
}  // namespace

TexelLayout nativeTexelLayout() {
#if defined(__EMSCRIPTEN__)
  return TexelLayout::Rows2D;
#else
  return TexelLayout::BufferTexture;
#endif
}

TexelTable::TexelTable(GLenum format, TexelLayout layout)
    : format_(format), layout_(layout), texelBytes_(texelFormat(format).bytes) {
#if defined(__EMSCRIPTEN__)
  if (layout == TexelLayout::BufferTexture) throw Error("WebGL 2 has no buffer textures: use TexelLayout::Rows2D");
#endif
}

GLenum TexelTable::target() const {
#if !defined(__EMSCRIPTEN__)
  if (layout_ == TexelLayout::BufferTexture) return GL_TEXTURE_BUFFER;
#endif
  return GL_TEXTURE_2D;
}

std::size_t TexelTable::maxTexels(TexelLayout layout) {
  GLint limit = 0;
#if !defined(__EMSCRIPTEN__)
  if (layout == TexelLayout::BufferTexture) {
    glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &limit);
    return static_cast<std::size_t>(limit);
  }
#else
  (void)layout;  // WebGL 2: rows of 2D textures only
#endif
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &limit);
  return static_cast<std::size_t>(kTexelTableWidth) * static_cast<std::size_t>(limit);
}

void TexelTable::upload(std::span<const std::byte> bytes) {
  static const std::byte zero[16] = {};
  if (bytes.empty()) bytes = std::span<const std::byte>(zero, texelBytes_);
  if (bytes.size() % texelBytes_ != 0) throw Error(fmt::format("a texel table upload of {} bytes is not whole texels", bytes.size()));
  bytes_ = bytes.size();
  if (layout_ == TexelLayout::Rows2D) return uploadRows(bytes);
#if !defined(__EMSCRIPTEN__)
  buffer_.upload(GL_TEXTURE_BUFFER, bytes, GL_STREAM_DRAW);
  glBindTexture(GL_TEXTURE_BUFFER, texture_.id());
  glTexBuffer(GL_TEXTURE_BUFFER, format_, buffer_.id());
  glBindTexture(GL_TEXTURE_BUFFER, 0);
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
#endif
}

bool TexelTable::update(std::size_t offset, std::span<const std::byte> bytes) {
  if (offset + bytes.size() > bytes_ || offset % texelBytes_ != 0 || bytes.size() % texelBytes_ != 0) return false;
  if (layout_ == TexelLayout::Rows2D) {
    writeRows(offset / texelBytes_, bytes);
    return true;
  }
#if !defined(__EMSCRIPTEN__)
  glBindBuffer(GL_TEXTURE_BUFFER, buffer_.id());
  glBufferSubData(GL_TEXTURE_BUFFER, static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(bytes.size()), bytes.data());
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
#endif
  return true;
}

// Keeps the texture's storage while the number of rows stays the same.
void TexelTable::uploadRows(std::span<const std::byte> bytes) {
  const std::size_t texels = bytes.size() / texelBytes_;
  const int rows = static_cast<int>((texels + kTexelTableWidth - 1) / kTexelTableWidth);
  if (rows != rows_) {
    const TexelFormat f = texelFormat(format_);
    const TextureScope bound(GL_TEXTURE_2D, texture_.id());
    glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(f.internal), kTexelTableWidth, rows, 0, f.format, f.type, nullptr);
    // Integer textures are complete only without filtering or mipmaps; texelFetch ignores both.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    rows_ = rows;
  }
  writeRows(0, bytes);
}

// Texels [first, first + n) row by row: the first row's tail, whole rows, the last row's head.
void TexelTable::writeRows(std::size_t firstTexel, std::span<const std::byte> bytes) const {
  const TexelFormat f = texelFormat(format_);
  const std::size_t width = kTexelTableWidth;
  const TextureScope bound(GL_TEXTURE_2D, texture_.id());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  const auto sub = [&](std::size_t texel, std::size_t columns, std::size_t rows) {
    glTexSubImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(texel % width), static_cast<GLint>(texel / width),
                    static_cast<GLsizei>(columns), static_cast<GLsizei>(rows), f.format, f.type,
                    bytes.data() + (texel - firstTexel) * texelBytes_);
  };
  const std::size_t end = firstTexel + bytes.size() / texelBytes_;
  for (std::size_t texel = firstTexel; texel < end;) {
    if (texel % width == 0 && end - texel >= width) {  // whole rows at once
      const std::size_t rows = (end - texel) / width;
      sub(texel, width, rows);
      texel += rows * width;
    } else {  // a row's tail or head
      const std::size_t count = std::min(width - texel % width, end - texel);
      sub(texel, count, 1);
      texel += count;
    }
  }
}

Sampler::Sampler(GLenum wrapS, GLenum wrapT, GLenum magFilter, GLenum minFilter) {
  glSamplerParameteri(id(), GL_TEXTURE_WRAP_S, static_cast<GLint>(wrapS));
  glSamplerParameteri(id(), GL_TEXTURE_WRAP_T, static_cast<GLint>(wrapT));
  glSamplerParameteri(id(), GL_TEXTURE_MAG_FILTER, static_cast<GLint>(magFilter));
  glSamplerParameteri(id(), GL_TEXTURE_MIN_FILTER, static_cast<GLint>(minFilter));
}

void TexelTable::bind(int unit) const {
  glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
  glBindTexture(target(), texture_.id());
}

Texture2DArray::Texture2DArray(glm::ivec2 size, int layers, std::span<const unsigned char> rgba, bool srgb,
                               std::span<const std::vector<std::uint8_t>> mips)
    : size_(size), layers_(layers) {
  const auto bytesAt = [&](std::size_t level) {
    return static_cast<std::size_t>(std::max(1, size.x >> level)) * std::max(1, size.y >> level) * layers * 4;
  };
  if (size.x <= 0 || size.y <= 0 || layers <= 0 || rgba.size() != bytesAt(0)) {
    throw Error(fmt::format("Texture2DArray: {}x{}x{} layers needs {} bytes, got {}", size.x, size.y,
                            layers, bytesAt(0), rgba.size()));
  }
  const auto levels = static_cast<std::size_t>(std::bit_width(static_cast<unsigned>(std::max(size.x, size.y))));
  if (!mips.empty() && mips.size() + 1 != levels) {
    throw Error(fmt::format("Texture2DArray: {}x{} has {} mip levels below level 0, got {}", size.x, size.y, levels - 1, mips.size()));
  }
  for (std::size_t l = 0; l < mips.size(); ++l) {
    if (mips[l].size() != bytesAt(l + 1)) throw Error(fmt::format("Texture2DArray: mip level {} needs {} bytes, got {}", l + 1, bytesAt(l + 1), mips[l].size()));
  }
  const TextureScope bound(GL_TEXTURE_2D_ARRAY, id());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const GLenum format = srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8;
  if (mips.empty()) {
    glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, format, size.x, size.y, layers, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    glGenerateMipmap(GL_TEXTURE_2D_ARRAY);
  } else {
    // Every level's storage at once (GL 4.2, ARB_texture_storage, ES 3.0), then each level's
    // texels: level by level with glTexImage3D, llvmpipe took twice as long.
#if defined(__EMSCRIPTEN__)
    const bool storage = true;
#else
    const bool storage = epoxy_gl_version() >= 42 || epoxy_has_gl_extension("GL_ARB_texture_storage");
#endif
    if (storage) glTexStorage3D(GL_TEXTURE_2D_ARRAY, static_cast<GLsizei>(levels), format, size.x, size.y, layers);
    for (std::size_t l = 0; l < levels; ++l) {
      const auto level = static_cast<GLint>(l);
      const glm::ivec2 at{std::max(1, size.x >> level), std::max(1, size.y >> level)};
      const unsigned char* texels = l == 0 ? rgba.data() : mips[l - 1].data();
      if (storage) glTexSubImage3D(GL_TEXTURE_2D_ARRAY, level, 0, 0, 0, at.x, at.y, layers, GL_RGBA, GL_UNSIGNED_BYTE, texels);
      else glTexImage3D(GL_TEXTURE_2D_ARRAY, level, format, at.x, at.y, layers, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    }
  }
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_REPEAT);
}

void Texture2DArray::bind(int unit) const {
  glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
  glBindTexture(GL_TEXTURE_2D_ARRAY, id());
}

FloatTexture2D::FloatTexture2D(glm::ivec2 size, std::span<const float> rgba) {
  if (rgba.size() != static_cast<std::size_t>(size.x) * size.y * 4) {
    throw Error("FloatTexture2D: data size does not match width x height x 4");
  }
  const TextureScope bound(GL_TEXTURE_2D, id());
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, size.x, size.y, 0, GL_RGBA, GL_FLOAT, rgba.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

void FloatTexture2D::bind(int unit) const {
  glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
  glBindTexture(GL_TEXTURE_2D, id());
}

DepthArray::DepthArray(int side, int layers) : side_(side), layers_(layers) {
  GLint maxSide = 0, maxLayers = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSide);
  glGetIntegerv(GL_MAX_ARRAY_TEXTURE_LAYERS, &maxLayers);
  if (side < 1 || side > maxSide || layers < 1 || layers > maxLayers) {
    throw Error(fmt::format("a depth array of {} layers of {}² texels is more than this GL holds ({} layers of {}²)",
                            layers, side, maxLayers, maxSide));
  }
  const TextureScope bound(GL_TEXTURE_2D_ARRAY, texture_.id());
  glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_DEPTH_COMPONENT32F, side, side, layers, 0, GL_DEPTH_COMPONENT, GL_FLOAT,
               nullptr);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, texture_.id(), 0, 0);
  const GLenum none = GL_NONE;
  glDrawBuffers(1, &none);  // glDrawBuffer is not in OpenGL ES
  glReadBuffer(GL_NONE);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE) throw Error(fmt::format("a depth array's framebuffer is incomplete (0x{:x})", status));
}

void DepthArray::drawInto(int layer) const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, texture_.id(), 0, layer);
  glClear(GL_DEPTH_BUFFER_BIT);  // to GL's default clear depth, 1: nothing in lightpack changes it
}

void DepthArray::bind(int unit) const {
  glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
  glBindTexture(GL_TEXTURE_2D_ARRAY, texture_.id());
}

std::vector<float> DepthArray::readLayer(int layer) const {
  GLint previous = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previous);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_.id());
  glFramebufferTextureLayer(GL_READ_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, texture_.id(), 0, layer);
  std::vector<float> depth(static_cast<std::size_t>(side_) * static_cast<std::size_t>(side_));
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, side_, side_, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(previous));
  return depth;
}

Framebuffer::Framebuffer(glm::ivec2 size) : size_(size) {
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
  if (size.x < 1 || size.y < 1 || size.x > maxSize || size.y > maxSize) {
    throw Error(fmt::format("framebuffer size {}x{} is outside 1..{} (GL_MAX_RENDERBUFFER_SIZE)", size.x,
                            size.y, maxSize));
  }
  const TextureScope bound(GL_TEXTURE_2D, color_.id());
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, size.x, size.y, 0, GL_RGBA, GL_FLOAT, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_.id());
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, size.x, size.y);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_.id(), 0);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_.id());
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw Error(fmt::format("RGBA32F framebuffer {}x{} is incomplete (0x{:x})", size.x, size.y, status));
  }
}

void Framebuffer::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  glViewport(0, 0, size_.x, size_.y);
}

Image Framebuffer::readImage() const {
  const std::vector<float> pixels = readRgba();
  Image image{size_.x, size_.y, std::vector<float>(pixels.size())};
  const std::size_t row = static_cast<std::size_t>(size_.x) * 4;
  for (int y = 0; y < size_.y; ++y) {
    std::memcpy(image.pixel(0, y), &pixels[static_cast<std::size_t>(size_.y - 1 - y) * row], row * sizeof(float));
  }
  return image;
}

std::vector<float> Framebuffer::readRgba() const {
  std::vector<float> pixels;
  readRgba(pixels);
  return pixels;
}

void Framebuffer::readRgba(std::vector<float>& pixels) const {
  pixels.resize(static_cast<std::size_t>(size_.x) * size_.y * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_.id());
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, size_.x, size_.y, GL_RGBA, GL_FLOAT, pixels.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
}

}  // namespace lightpack::gl
