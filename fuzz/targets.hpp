// The fuzz targets' bodies, shared by the libFuzzer executables (fuzz/main_*.cpp) and by the
// regression test that replays every kept input (tests/unit/fuzz_regression_test.cpp).
// Each returns normally for any input; a crash, a hang, a sanitizer report or a trapped
// invariant is a bug.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace lightpack::fuzz {

void sceneJson(const std::uint8_t* data, std::size_t size);  ///< parseScene on arbitrary text
void obj(const std::uint8_t* data, std::size_t size);        ///< parseObj on arbitrary text
void gltf(const std::uint8_t* data, std::size_t size);       ///< glTF JSON or GLB (first byte picks)
void texture(const std::uint8_t* data, std::size_t size);    ///< decodeTexture on arbitrary bytes
void lights(const std::uint8_t* data, std::size_t size);     ///< arbitrary floats -> validate, pack, shade
void panorama(const std::uint8_t* data, std::size_t size);   ///< decodePanorama: .hdr or .exr (first byte picks)

/// By name ("scene_json", "obj", "gltf", "texture", "lights", "panorama"); nullptr for an unknown name.
using Target = void (*)(const std::uint8_t*, std::size_t);
Target targetNamed(const std::string& name);

}  // namespace lightpack::fuzz
