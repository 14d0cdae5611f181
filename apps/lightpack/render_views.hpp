// The pictures `lightpack render` draws of one scene: its camera, a glTF file's other cameras
// (--camera all|N|NAME) and turntables around them (--turntable N); docs/command-line.md#views.
#pragma once

#include "lightpack/scene.hpp"

#include <optional>
#include <string>
#include <vector>

namespace lightpack::cli {

/// What --camera and --turntable (or a manifest line's "camera" and "turntable") ask for.
struct ViewRequest {
  std::string camera;         ///< "": the scene's camera; "all"; an index "N"; a camera's name
  int turntable = 0;          ///< N > 1: N views, each camera turned by 1/N of a circle more
  std::optional<int> step;    ///< with turntable: that one view (a manifest line's [K, N])
  bool many() const { return camera == "all" || (turntable > 1 && !step); }
};

/// One picture of a scene.
struct View {
  Camera camera;
  int index = 0;           ///< {view} in an output pattern: 0, 1, ... over the scene's views
  std::string cameraName;  ///< {camera}: the glTF camera's name (what a file name cannot hold as "_"), else its index
};

/// The views `request` picks from `scene`; throws lightpack::Error naming the cameras there are
/// when none matches ("--camera 3: the scene has 2 cameras: 0 "front", 1 "top"").
std::vector<View> viewsOf(const Scene& scene, const ViewRequest& request);

/// `camera` turned by `step` / `steps` of a circle about the vertical (+Y) axis through its
/// target, counter-clockwise seen from above; its up vector turns with it.
Camera turned(const Camera& camera, int step, int steps);

/// `cameras` as messages and `lightpack info` list them: `0 "front", 1 "corner"`.
std::string cameraList(const std::vector<Camera>& cameras);

/// `text` with every `key` replaced by `value` (the output patterns' placeholders).
std::string replacedAll(std::string text, const std::string& key, const std::string& value);

/// A file's path as the file system compares it (absolute, "." and ".." resolved): two outputs
/// with one place are one file.
std::string placeOf(const std::string& path);

/// Whether `pattern` names the view ({view} or {camera}), as several views of a scene need.
bool namesViews(const std::string& pattern);
/// `pattern` with {view} and {camera} replaced.
std::string withView(const std::string& pattern, const View& view);

}  // namespace lightpack::cli
