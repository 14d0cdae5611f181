// Scene files (JSON, docs/scene-format.md): strict reading with every problem reported at its JSON path
// (or line and column for syntax errors), and a writer whose output reads back to the same scene.
#pragma once

#include "lightpack/error.hpp"
#include "lightpack/scene.hpp"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace lightpack {

/// A scene (or its assets) had problems. what() lists them all, one per line; each line starts
/// with the file name and names the place: "four-lights.json: lights[2].innerAngle 35° is ...".
class SceneError : public Error {
 public:
  explicit SceneError(std::vector<std::string> problems);
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::vector<std::string> problems_;
};

/// Largest scene file read (a guard against feeding lightpack something that is not a scene).
inline constexpr std::uintmax_t kMaxSceneFileBytes = 64u << 20;
/// The scene format this lightpack reads and writes: a file's "version" (absent: 1). A newer
/// file is refused with a message that says so, not misread.
inline constexpr int kSceneFormatVersion = 1;

/// A setting's path names nothing a scene has ("bogus", "lights[9].intensity"): a usage mistake,
/// unlike a value that breaks a rule (SceneError).
class UnknownSettingError : public Error {
 public:
  using Error::Error;
};

/// Reads and validates a scene file. Relative paths in it resolve against its folder.
/// Throws SceneError listing every problem found. Values that are valid but probably a mistake
/// (angles below 2°, colour components above 1) are appended to `warnings` when given.
Scene loadScene(const std::filesystem::path& path, std::vector<std::string>* warnings = nullptr);

/// Parses scene JSON text; `fileName` prefixes messages, `baseDir` becomes Scene::baseDir.
Scene parseScene(std::string_view json, const std::filesystem::path& baseDir, std::string_view fileName,
                 std::vector<std::string>* warnings = nullptr);

/// What the reader made of a scene file's text, without throwing for bad values: the scene as far
/// as it could be read (an object with a problem is left out), and every problem and warning.
struct SceneReading {
  Scene scene;
  std::vector<std::string> problems;  ///< "FILE: WHERE WHAT", as SceneError lists them
  std::vector<std::string> warnings;
};
/// parseScene's reading, for a caller that reports everything at once (`lightpack validate`).
/// Text that is not a JSON object still throws SceneError (there is nothing to read).
SceneReading readSceneLeniently(std::string_view json, const std::filesystem::path& baseDir, std::string_view fileName);

/// The scene as JSON text (2-space indented). parseScene(toJson(s)) == s.
std::string toJson(const Scene& scene);

/// Writes toJson(scene) atomically (temporary file, then rename).
void writeScene(const std::filesystem::path& path, const Scene& scene);

/// The file `originalJson` (which parsed to `original`) changed into `edited`: only the bytes of
/// what changed are touched (a changed field, an added or removed light, material or object);
/// every other line stays byte for byte as the author wrote it.
std::string updateSceneJson(std::string_view originalJson, const Scene& original, const Scene& edited);

/// `scene` with its relative paths (textures, mesh files) rewritten for a file in `newBaseDir`.
/// Throws lightpack::Error naming the path when one would leave that folder (paths must stay
/// inside their scene's folder).
Scene rebased(const Scene& scene, const std::filesystem::path& newBaseDir);

/// `scene` with one value changed: NAME is a JSON path ("ambient", "lights[1].intensity",
/// "lights[0].type", "camera.fovY"); VALUE is JSON ("2", "[1, 0, 0]", "\"spot\""), or
/// comma-separated numbers ("1,0,0"), or a bare word ("spot"). The result goes through the scene
/// reader, so an invalid value throws SceneError with the reader's message, each line starting
/// with "NAME=VALUE: "; a path that names nothing throws UnknownSettingError ("NAME: ...").
Scene applySetting(const Scene& scene, const std::string& name, const std::string& value);

/// Checks that `relative` (a path from a scene or glTF file) stays inside `baseDir`: no absolute
/// paths, no `..` escapes (also through symbolic links), no URI schemes. Returns the resolved path
/// or throws Error naming `where` (e.g. "materials.floor.texture").
std::filesystem::path resolveInside(const std::filesystem::path& baseDir, const std::string& relative,
                                    const std::string& where);

}  // namespace lightpack
