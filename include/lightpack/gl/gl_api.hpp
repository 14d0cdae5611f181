// The OpenGL API the GL layer is written against: OpenGL 3.3 core through libepoxy on the
// desktop, OpenGL ES 3.0 (WebGL 2) from emscripten's headers in the web build. lightpack's GL code
// keeps to what the two have in common (docs/web.md#one-gl-two-targets).
#pragma once

#if defined(__EMSCRIPTEN__)
#include <GLES3/gl3.h>
// Multisample textures are OpenGL ES 3.1: the web build never makes one (supportedSampleCounts()
// is {1} there), but the resolve pass names their target.
#define GL_TEXTURE_2D_MULTISAMPLE 0x9100
#else
#include <epoxy/gl.h>
#endif
