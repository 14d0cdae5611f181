// Program: a linked GLSL program that knows its uniforms (the lecture's Program, which "must
// handle uniform arrays").
//
//  - Sources come from a ShaderLibrary; `#include` is resolved and `#define`s are injected from
//    C++ (MAX_LIGHTS comes from the uniform arrays' capacity, never typed twice).
//  - Compile and link errors name the file and line the author wrote, the stage and the GLSL
//    version.
//  - Every active uniform is reflected; arrays answer to `name` and `name[0]`.
//  - Uniforms are resolved once at link time (slot(name) gives a UniformSlot; locations of
//    array elements are looked up then too); setUniform by name is a convenience over slots.
//  - setUniform checks the value's type and length against the reflection, caches the value
//    and marks what changed; updateUniforms() uploads only that (the lecture's deferred update).
#pragma once

#include "lightpack/dirty_range.hpp"
#include "lightpack/gl/objects.hpp"
#include "lightpack/gl/shader_library.hpp"

#include "lightpack/gl/gl_api.hpp"
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace lightpack::gl {

struct ProgramSources {
  std::string vertex;    ///< name of the vertex stage file in `library`
  std::string fragment;  ///< name of the fragment stage file in `library`
  std::vector<std::pair<std::string, std::string>> defines;
  /// Used for the stage files and their includes; nullptr: ShaderLibrary::builtin().
  const ShaderLibrary* library = nullptr;
  /// Warn when a declared uniform is set but optimized out (off for internal variants, such as
  /// debug views, that deliberately leave uniforms unused).
  bool warnUnused = true;
};

/// One active uniform of the default block.
struct UniformInfo {
  std::string name;       ///< without "[0]"
  GLenum type = 0;        ///< GL_FLOAT_VEC4, GL_SAMPLER_2D_ARRAY, ...
  int size = 1;           ///< array length (1 for a non-array)
  bool isArray = false;
  GLint location = -1;
  bool referencedByFragment = true;
};

/// A member of an active uniform block, with the offsets the linker chose.
struct UniformBlockMember {
  std::string name;
  GLenum type = 0;
  int size = 1;
  int offset = 0;
  int arrayStride = 0;
  int matrixStride = 0;
};

struct UniformBlockInfo {
  std::string name;
  GLuint index = 0;
  int dataSize = 0;
  std::vector<UniformBlockMember> members;
};

/// "vec4", "sampler2DArray", ... for messages.
const char* glslTypeName(GLenum type);

class Program;
namespace testing {
long uploadCalls(const Program& program);
}

/// A uniform of one Program, resolved once (Program::slot): setting through a slot is an index,
/// not a name lookup. An inactive slot (a uniform the compiler optimized out) ignores values.
class UniformSlot {
 public:
  UniformSlot() = default;
  bool active() const { return index_ >= 0; }
  friend bool operator==(const UniformSlot&, const UniformSlot&) = default;

 private:
  friend class Program;
  explicit UniformSlot(int index) : index_(index) {}
  int index_ = -1;
};

class Program {
 public:
  explicit Program(NoCreateT) {}
  explicit Program(const ProgramSources& sources);
  ~Program();
  Program(Program&& other) noexcept;
  Program& operator=(Program&& other) noexcept;
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  GLuint id() const { return id_; }
  /// Unique among the programs this process linked (GL reuses the names of deleted programs):
  /// what a reader that remembers what it gave each program (gl::UniformArrayLights) keys by.
  std::uint64_t serial() const { return serial_; }
  void use() const { glUseProgram(id_); }

  /// `name` or `name[0]`; nullptr if the program has no such active uniform.
  const UniformInfo* uniform(std::string_view name) const;
  std::span<const UniformInfo> uniforms() const { return uniforms_; }
  std::span<const UniformBlockInfo> uniformBlocks() const { return blocks_; }
  /// Vec4 slots the fragment stage's default-block uniforms take (the uniform budget's unit).
  int fragmentUniformVectors() const { return fragmentVectors_; }

  /// Resolves `name` (or `name[0]`) once. A name the sources never declared is an error; one
  /// declared but optimized out gives an inactive slot and a warning (once per name).
  UniformSlot slot(std::string_view name);

  // Typed setters. Each checks type and length against the reflection. Values are cached:
  // nothing reaches GL before updateUniforms(), and a value equal to the cached one is no change.
  void setUniform(UniformSlot slot, float value);
  void setUniform(UniformSlot slot, int value);
  void setUniform(UniformSlot slot, glm::ivec3 value);
  void setUniform(UniformSlot slot, glm::vec2 value);
  void setUniform(UniformSlot slot, glm::vec3 value);
  void setUniform(UniformSlot slot, glm::vec4 value);
  void setUniform(UniformSlot slot, const glm::mat3& value);
  void setUniform(UniformSlot slot, const glm::mat4& value);
  /// Elements [first, first + values.size()) of an array uniform.
  void setUniform(UniformSlot slot, std::span<const glm::vec4> values, int first = 0);
  void setUniform(UniformSlot slot, std::span<const float> values, int first = 0);
  void setUniform(UniformSlot slot, std::span<const glm::mat4> values, int first = 0);

  /// The by-name convenience: setUniform(slot(name), ...).
  template <class... Args>
  void setUniform(std::string_view name, Args&&... args) {
    setUniform(slot(name), std::forward<Args>(args)...);
  }

  /// Uploads what changed since the last call (binds the program). Returns the number of
  /// glUniform* calls it made.
  int updateUniforms();

  /// Which light reader (gl::UniformArrayLights) gave the program its light arrays last: a
  /// reader that finds another's mark gives them all again (programs shared by renderers).
  std::uint64_t lightFeeder() const { return lightFeeder_; }
  void setLightFeeder(std::uint64_t reader) { lightFeeder_ = reader; }

 private:
  friend long testing::uploadCalls(const Program& program);

  struct Cached {
    std::vector<std::byte> bytes;          // size × element size; starts at zero, as GL does
    std::optional<DirtyRange> dirty;       // elements to upload
    std::vector<GLint> elementLocations;   // arrays: the location of each element
  };

  void setRaw(UniformSlot slot, GLenum type, const void* data, int count, int first);
  void upload(const UniformInfo& uniform, Cached& cached);
  void reflect();
  void reflectBlocks(GLint maxNameLength);
  void release();

  std::uint64_t context_ = 0;  // the context it was made in (objects.hpp: requireContext)
  GLuint id_ = 0;
  std::uint64_t serial_ = 0;
  std::vector<UniformInfo> uniforms_;
  std::vector<Cached> cache_;
  std::map<std::string, int, std::less<>> indexOf_;  // uniform name -> index into uniforms_
  std::vector<UniformBlockInfo> blocks_;
  std::vector<std::string> declared_;   // uniform names found in the assembled sources
  std::vector<std::string> warnedAbout_;
  int fragmentVectors_ = 0;
  bool warnUnused_ = true;
  long uploadCalls_ = 0;
  std::uint64_t lightFeeder_ = 0;
};

}  // namespace lightpack::gl
