// The environment light of `render` and `view` (docs/environment.md): the scene's panorama (or
// --environment's, or the built-in studio), prefiltered once per panorama and filter: in this
// process (the viewer switching back to one it had) and on disk, so that a later run uploads the
// maps instead of filtering them (docs/environment.md#the-cache).
#pragma once

#include "lightpack/gl/environment_maps.hpp"
#include "lightpack/scene.hpp"

#include <filesystem>
#include <memory>
#include <string>

namespace lightpack::ui {

/// The prefiltered maps of `environment` (its file relative to `baseDir`, or the neutral
/// studio), from this process's maps, the disk cache or the GPU; says which on standard output
/// ("environment prefiltered in N ms", "environment read from the cache in N ms"). Throws
/// lightpack::Error naming the file when it cannot be read.
std::shared_ptr<const gl::EnvironmentMaps> environmentMaps(const SceneEnvironment& environment,
                                                           const std::filesystem::path& baseDir,
                                                           const gl::EnvironmentFilter& filter = {});

/// The disk cache's folder: $LIGHTPACK_CACHE_DIR (empty: no disk cache), else
/// $XDG_CACHE_HOME/lightpack, else $HOME/.cache/lightpack; empty when none can be named.
std::filesystem::path cacheFolder();

}  // namespace lightpack::ui
