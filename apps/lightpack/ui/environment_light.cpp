#include "ui/environment_light.hpp"

#include "lightpack/error.hpp"
#include "lightpack/file_io.hpp"
#include "lightpack/gl/context.hpp"
#include "lightpack/gl/shader_library.hpp"
#include "lightpack/panorama.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <mutex>

namespace lightpack::ui {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr char kMagic[8] = {'L', 'P', 'E', 'N', 'V', '0', '0', '1'};  // the cache file's format, version 1

// FNV-1a, 64 bits, over `bytes` continuing from `hash`.
std::uint64_t fnv1a(const void* bytes, std::size_t size, std::uint64_t hash = 14695981039346656037ull) {
  const auto* p = static_cast<const unsigned char*>(bytes);
  for (std::size_t i = 0; i < size; ++i) hash = (hash ^ p[i]) * 1099511628211ull;
  return hash;
}

// What the maps depend on: the format, the filter's shaders and sizes, and every texel of the
// panorama (a change to the filter's GLSL is a new key, without a version to bump by hand).
std::uint64_t keyOf(const Image& panorama, const gl::EnvironmentFilter& f) {
  const int header[] = {panorama.width, panorama.height, f.faceSize, f.levels, f.specularSamples, f.irradianceSize, f.irradianceSamples};
  std::uint64_t hash = fnv1a(kMagic, sizeof kMagic);
  for (const char* stage : {"present.vert", "environment_filter.frag"}) {
    if (const std::string* source = gl::ShaderLibrary::builtin().find(stage)) hash = fnv1a(source->data(), source->size(), hash);
  }
  hash = fnv1a(header, sizeof header, hash);
  return fnv1a(panorama.rgba.data(), panorama.rgba.size() * sizeof(float), hash);
}

double msSince(Clock::time_point start) { return std::chrono::duration<double, std::milli>(Clock::now() - start).count(); }

// A cache file: magic, key, the filter's five integers, the floats of every level and the
// irradiance, and the FNV-1a of those floats. nullopt for a missing, stale or corrupt file.
std::optional<gl::PrefilteredEnvironment> readCached(const fs::path& path, std::uint64_t key, const gl::EnvironmentFilter& f) {
  std::ifstream in(path, std::ios::binary);
  char magic[8];
  std::uint64_t storedKey = 0;
  int sizes[5];
  if (!in.read(magic, 8) || std::memcmp(magic, kMagic, 8) != 0 || !in.read(reinterpret_cast<char*>(&storedKey), 8) ||
      storedKey != key || !in.read(reinterpret_cast<char*>(sizes), sizeof sizes)) {
    return std::nullopt;
  }
  const int expected[5] = {f.faceSize, f.levels, f.specularSamples, f.irradianceSize, f.irradianceSamples};
  if (std::memcmp(sizes, expected, sizeof sizes) != 0) return std::nullopt;
  gl::PrefilteredEnvironment maps{f, {}, {}};
  std::uint64_t hash = fnv1a(nullptr, 0);
  const auto readFloats = [&](std::vector<float>& out, int side) {
    out.resize(static_cast<std::size_t>(6) * side * side * 4);
    if (!in.read(reinterpret_cast<char*>(out.data()), static_cast<std::streamsize>(out.size() * sizeof(float)))) return false;
    hash = fnv1a(out.data(), out.size() * sizeof(float), hash);
    return true;
  };
  maps.specular.resize(static_cast<std::size_t>(f.levels));
  for (int level = 0; level < f.levels; ++level) {
    if (!readFloats(maps.specular[static_cast<std::size_t>(level)], std::max(f.faceSize >> level, 1))) return std::nullopt;
  }
  if (!readFloats(maps.irradiance, f.irradianceSize)) return std::nullopt;
  std::uint64_t storedHash = 0;
  if (!in.read(reinterpret_cast<char*>(&storedHash), 8) || storedHash != hash || in.peek() != EOF) return std::nullopt;
  return maps;
}

void writeCached(const fs::path& path, std::uint64_t key, const gl::PrefilteredEnvironment& maps) {
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  if (ec) return;  // a cache that cannot be written only costs the next run its time
  try {
    writeAtomically(path, [&](const fs::path& temporary) {
      std::ofstream out(temporary, std::ios::binary);
      const gl::EnvironmentFilter& f = maps.filter;
      const int sizes[5] = {f.faceSize, f.levels, f.specularSamples, f.irradianceSize, f.irradianceSamples};
      out.write(kMagic, 8);
      out.write(reinterpret_cast<const char*>(&key), 8);
      out.write(reinterpret_cast<const char*>(sizes), sizeof sizes);
      std::uint64_t hash = fnv1a(nullptr, 0);
      const auto writeFloats = [&](const std::vector<float>& values) {
        out.write(reinterpret_cast<const char*>(values.data()), static_cast<std::streamsize>(values.size() * sizeof(float)));
        hash = fnv1a(values.data(), values.size() * sizeof(float), hash);
      };
      for (const auto& level : maps.specular) writeFloats(level);
      writeFloats(maps.irradiance);
      out.write(reinterpret_cast<const char*>(&hash), 8);
      return static_cast<bool>(out.flush());
    });
  } catch (const Error& e) {
    std::fprintf(stderr, "warning: the environment cache was not written: %s\n", e.what());
  }
}

}  // namespace

fs::path cacheFolder() {
  if (const char* own = std::getenv("LIGHTPACK_CACHE_DIR")) return own;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return fs::path(xdg) / "lightpack";
  if (const char* home = std::getenv("HOME"); home && *home) return fs::path(home) / ".cache" / "lightpack";
  return {};
}

std::shared_ptr<const gl::EnvironmentMaps> environmentMaps(const SceneEnvironment& environment, const fs::path& baseDir,
                                                           const gl::EnvironmentFilter& filter) {
  // The maps this process made, while something still holds them, by the context they live in
  // (one in the tools; the Python module's renderers have one each) and the panorama's key.
  // Renderers on several threads (the Python module's) ask at once: the map has a lock.
  static std::map<std::pair<std::uint64_t, std::uint64_t>, std::weak_ptr<const gl::EnvironmentMaps>> made;
  static std::mutex madeLock;
  const auto start = Clock::now();
  const Image panorama = environmentPanorama(environment, baseDir);
  const std::uint64_t key = keyOf(panorama, filter);
  const auto madeKey = std::make_pair(gl::currentContextSerial(), key);
  {
    const std::lock_guard<std::mutex> lock(madeLock);
    std::erase_if(made, [](const auto& entry) { return entry.second.expired(); });
    if (auto maps = made[madeKey].lock()) return maps;
  }
  const fs::path folder = cacheFolder();
  const fs::path file = folder.empty() ? fs::path() : folder / "environments" / fmt::format("{:016x}.bin", key);
  std::shared_ptr<const gl::EnvironmentMaps> maps;
  if (!file.empty()) {
    if (auto cached = readCached(file, key, filter)) {
      maps = std::make_shared<const gl::EnvironmentMaps>(*cached);
      std::printf("environment %s read from the cache in %.0f ms\n", environment.file.c_str(), msSince(start));
    }
  }
  if (!maps) {
    maps = std::make_shared<const gl::EnvironmentMaps>(panorama, filter);
    std::printf("environment %s prefiltered in %.0f ms\n", environment.file.c_str(), maps->prefilterMs());
    if (!file.empty()) writeCached(file, key, maps->download());
  }
  const std::lock_guard<std::mutex> lock(madeLock);
  made[madeKey] = maps;
  return maps;
}

}  // namespace lightpack::ui
