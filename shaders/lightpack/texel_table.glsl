// Tables of texels read by index (gl::TexelTable), in the layout of the target
// (docs/clustered.md#texel-tables):
//  - desktop OpenGL: buffer textures, texel i at texelFetch(table, i);
//  - WebGL 2 (LP_TEXEL_TABLES_2D, which the shader library defines there): rows of a 2D texture,
//    texel i at (i mod 2^LP_TEXEL_ROW_BITS, i / 2^LP_TEXEL_ROW_BITS).
// LP_TEXEL_FETCH(table, i) reads texel i either way; a light's four texels share a row, so
// LP_LIGHT_AT / LP_LIGHT_TEXEL address them from one computed position.
// LP_TEXEL_ROW_BITS is gl::kTexelTableRowBits (include/lightpack/gl/texel_layout.hpp), defined by
// the shader library in every program it assembles.

#ifdef LP_TEXEL_TABLES_2D
#define LP_FLOAT_TABLE sampler2D
#define LP_UINT_TABLE usampler2D
#define LP_TEXEL_POSITION ivec2
ivec2 lp_texelAt(int i) { return ivec2(i & ((1 << LP_TEXEL_ROW_BITS) - 1), i >> LP_TEXEL_ROW_BITS); }
#define LP_TEXEL_FETCH(table, i) texelFetch(table, lp_texelAt(i), 0)
#define LP_LIGHT_TEXEL(table, at, k) texelFetch(table, (at) + ivec2(k, 0), 0)
#else
#define LP_FLOAT_TABLE samplerBuffer
#define LP_UINT_TABLE usamplerBuffer
#define LP_TEXEL_POSITION int
int lp_texelAt(int i) { return i; }
#define LP_TEXEL_FETCH(table, i) texelFetch(table, i)
#define LP_LIGHT_TEXEL(table, at, k) texelFetch(table, (at) + (k))
#endif
