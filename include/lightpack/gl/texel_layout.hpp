// How lightpack's texel tables (the clustered path's lights and cluster lists) are stored on the
// GPU; objects.hpp has the table itself. No GL headers here, so that renderer options can name it.
#pragma once

namespace lightpack::gl {

/// A buffer texture (samplerBuffer: OpenGL 3.3, the desktop) or rows of a 2D texture (sampler2D at
/// (i mod width, i / width): WebGL 2, which has no buffer textures). Each target keeps its faster
/// one; `lightpack bench --texel-layout buffer,rows2d` measures both (docs/clustered.md#texel-tables).
enum class TexelLayout { BufferTexture, Rows2D };

/// BufferTexture on desktop OpenGL, Rows2D in the web build (where shaders get LP_TEXEL_TABLES_2D).
TexelLayout nativeTexelLayout();

/// Row length of the Rows2D layout as a power of two: 2^10 = 1024 texels a row, a whole number of
/// lights (4 texels each). Every program the shader library assembles gets it as LP_TEXEL_ROW_BITS
/// (shaders/lightpack/texel_table.glsl; tests/gl/objects_gl_test.cpp reads texels across row ends
/// through that file).
inline constexpr int kTexelTableRowBits = 10;
inline constexpr int kTexelTableWidth = 1 << kTexelTableRowBits;

}  // namespace lightpack::gl
