// Files as lightpack reads and writes them. Reads: whole, under a size cap stated in the
// message, with the file named as the user wrote it. Writes: atomically (a temporary file in the
// target's folder, renamed over the target, so a failed write never leaves a partial file), with
// messages that name the file the user asked for, never the temporary.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace lightpack {

/// What a read is of, for its messages: `kind` names the file ("texture file", "scene file"),
/// `name` is how the user wrote it (default: the path), `maxBytes` the cap.
struct FileToRead {
  std::filesystem::path path;
  std::uintmax_t maxBytes;
  std::string_view kind = "file";
  std::string name = {};
};

/// The whole file. Throws lightpack::Error naming it: "NAME: no such KIND" (with the absolute
/// path looked for, when NAME is relative), "NAME: is not a file", "NAME: larger than N MiB (the
/// most lightpack reads as a KIND)", "NAME: cannot read".
std::string readFileCapped(const FileToRead& file);
/// The same as bytes (for decoders that take unsigned char).
std::vector<unsigned char> readBytesCapped(const FileToRead& file);

/// Calls `write(temporary)` to fill a temporary file beside `path` (same folder, same
/// extension last, so encoders that look at the name still work), then renames it over `path`.
/// `write` reports failure by throwing lightpack::Error or returning false. On any failure the
/// temporary is removed and lightpack::Error names `path` (and says when its folder is missing).
void writeAtomically(const std::filesystem::path& path,
                     const std::function<bool(const std::filesystem::path& temporary)>& write);

/// Throws lightpack::Error ("PATH: could not write: the folder X does not exist") when `path`'s
/// folder is missing or not a folder: a command checks this before long work, not after it.
void checkFolderExists(const std::filesystem::path& path);

/// Writes `bytes` to `path` atomically.
void writeText(const std::filesystem::path& path, const std::string& bytes);

/// The extension of `path` in lower case, with its dot (".png"); empty when there is none.
std::string lowercaseExtension(const std::filesystem::path& path);

}  // namespace lightpack
