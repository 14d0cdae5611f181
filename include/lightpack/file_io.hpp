// Files as lightpack writes them: atomically (a temporary file in the target's folder, renamed
// over the target, so a failed write never leaves a partial file), with messages that name the
// file the user asked for, never the temporary.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace lightpack {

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
