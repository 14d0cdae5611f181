#include "lightpack/gl/objects.hpp"
#include "lightpack/gl/testing.hpp"

#include "lightpack/error.hpp"

#include <fmt/format.h>

#include <atomic>
#include <cstring>
#include <vector>

namespace lightpack::gl {

namespace {
std::atomic<int> live{0};
}

int testing::liveObjectCount() { return live.load(); }
void detail::noteCreated() { ++live; }
void detail::noteDeleted() { --live; }

void Buffer::upload(GLenum target, std::span<const std::byte> bytes, GLenum usage) {
  glBindBuffer(target, id());
  glBufferData(target, static_cast<GLsizeiptr>(bytes.size()), bytes.data(), usage);
  size_ = bytes.size();
}

void TextureBuffer::upload(std::span<const std::byte> bytes) {
  static const std::byte zero[16] = {};
  if (bytes.empty()) bytes = std::span<const std::byte>(zero, sizeof zero);
  buffer_.upload(GL_TEXTURE_BUFFER, bytes, GL_STREAM_DRAW);
  glBindTexture(GL_TEXTURE_BUFFER, texture_.id());
  glTexBuffer(GL_TEXTURE_BUFFER, format_, buffer_.id());
  glBindTexture(GL_TEXTURE_BUFFER, 0);
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
}

bool TextureBuffer::update(std::size_t offset, std::span<const std::byte> bytes) {
  if (offset + bytes.size() > buffer_.size()) return false;
  glBindBuffer(GL_TEXTURE_BUFFER, buffer_.id());
  glBufferSubData(GL_TEXTURE_BUFFER, static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(bytes.size()), bytes.data());
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
  return true;
}

Sampler::Sampler(GLenum wrapS, GLenum wrapT, GLenum magFilter, GLenum minFilter) {
  glSamplerParameteri(id(), GL_TEXTURE_WRAP_S, static_cast<GLint>(wrapS));
  glSamplerParameteri(id(), GL_TEXTURE_WRAP_T, static_cast<GLint>(wrapT));
  glSamplerParameteri(id(), GL_TEXTURE_MAG_FILTER, static_cast<GLint>(magFilter));
  glSamplerParameteri(id(), GL_TEXTURE_MIN_FILTER, static_cast<GLint>(minFilter));
}

void TextureBuffer::bind(int unit) const {
  glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
  glBindTexture(GL_TEXTURE_BUFFER, texture_.id());
}

Texture2DArray::Texture2DArray(glm::ivec2 size, int layers, std::span<const unsigned char> rgba, bool srgb)
    : size_(size), layers_(layers) {
  const std::size_t expected = static_cast<std::size_t>(size.x) * size.y * layers * 4;
  if (size.x <= 0 || size.y <= 0 || layers <= 0 || rgba.size() != expected) {
    throw Error(fmt::format("Texture2DArray: {}x{}x{} layers needs {} bytes, got {}", size.x, size.y,
                            layers, expected, rgba.size()));
  }
  glBindTexture(GL_TEXTURE_2D_ARRAY, id());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8, size.x, size.y, layers, 0,
               GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  glGenerateMipmap(GL_TEXTURE_2D_ARRAY);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
}

void Texture2DArray::bind(int unit) const {
  glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
  glBindTexture(GL_TEXTURE_2D_ARRAY, id());
}

FloatTexture2D::FloatTexture2D(glm::ivec2 size, std::span<const float> rgba) {
  if (rgba.size() != static_cast<std::size_t>(size.x) * size.y * 4) {
    throw Error("FloatTexture2D: data size does not match width x height x 4");
  }
  glBindTexture(GL_TEXTURE_2D, id());
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, size.x, size.y, 0, GL_RGBA, GL_FLOAT, rgba.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindTexture(GL_TEXTURE_2D, 0);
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
  glBindTexture(GL_TEXTURE_2D_ARRAY, texture_.id());
  glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_DEPTH_COMPONENT32F, side, side, layers, 0, GL_DEPTH_COMPONENT, GL_FLOAT,
               nullptr);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, texture_.id(), 0, 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE) throw Error(fmt::format("a depth array's framebuffer is incomplete (0x{:x})", status));
}

void DepthArray::drawInto(int layer) const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, texture_.id(), 0, layer);
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT);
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
  glBindTexture(GL_TEXTURE_2D, color_.id());
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, size.x, size.y, 0, GL_RGBA, GL_FLOAT, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindTexture(GL_TEXTURE_2D, 0);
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
