#include "lightpack/file_io.hpp"

#include "lightpack/error.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <fstream>

namespace lightpack {

namespace {

// Why a write to `path` cannot even start, or "" when its folder exists.
std::string folderProblem(const std::filesystem::path& path) {
  const std::filesystem::path folder = path.parent_path();
  std::error_code ec;
  if (folder.empty() || std::filesystem::is_directory(folder, ec)) return "";
  if (std::filesystem::exists(folder, ec)) return fmt::format("{} is not a folder", folder.string());
  return fmt::format("the folder {} does not exist", folder.string());
}

// Reads `file` whole into a string or a byte vector, with the messages readFileCapped documents.
template <class Bytes>
Bytes readCapped(const FileToRead& file) {
  namespace fs = std::filesystem;
  const std::string name = file.name.empty() ? file.path.string() : file.name;
  std::error_code ec;
  if (!fs::exists(file.path, ec)) {
    const fs::path absolute = fs::absolute(file.path, ec).lexically_normal();
    const std::string where = file.path.is_absolute() ? "" : fmt::format(" ({})", absolute.string());
    throw Error(fmt::format("{}: no such {}{}", name, file.kind, where));
  }
  if (!fs::is_regular_file(file.path, ec)) throw Error(fmt::format("{}: is not a file", name));
  const std::uintmax_t size = fs::file_size(file.path, ec);
  if (ec) throw Error(fmt::format("{}: cannot read ({})", name, ec.message()));
  if (size > file.maxBytes) {
    throw Error(fmt::format("{}: larger than {} MiB (the most lightpack reads as a {})", name, file.maxBytes >> 20, file.kind));
  }
  Bytes bytes(static_cast<std::size_t>(size), 0);
  std::ifstream in(file.path, std::ios::binary);
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!in) throw Error(fmt::format("{}: cannot read", name));
  return bytes;
}

}  // namespace

std::string readFileCapped(const FileToRead& file) { return readCapped<std::string>(file); }

std::vector<unsigned char> readBytesCapped(const FileToRead& file) { return readCapped<std::vector<unsigned char>>(file); }

void checkFolderExists(const std::filesystem::path& path) {
  if (const std::string problem = folderProblem(path); !problem.empty()) {
    throw Error(fmt::format("{}: could not write: {}", path.string(), problem));
  }
}

void writeAtomically(const std::filesystem::path& path,
                     const std::function<bool(const std::filesystem::path& temporary)>& write) {
  checkFolderExists(path);
  std::filesystem::path temporary = path;
  temporary.replace_filename(fmt::format(".{}.partial-{}{}", path.stem().string(), ::getpid(),
                                         path.extension().string()));
  std::error_code ignored;
  try {
    if (!write(temporary)) throw Error(fmt::format("{}: could not write", path.string()));
    std::error_code ec;
    std::filesystem::rename(temporary, path, ec);
    if (ec) throw Error(fmt::format("{}: could not write ({})", path.string(), ec.message()));
  } catch (const Error& e) {
    std::filesystem::remove(temporary, ignored);
    // A message about the temporary would name a file the user never asked for.
    std::string message = e.what();
    for (std::size_t at; (at = message.find(temporary.string())) != std::string::npos;) {
      message.replace(at, temporary.string().size(), path.string());
    }
    throw Error(message);
  } catch (...) {
    std::filesystem::remove(temporary, ignored);
    throw;
  }
}

void writeText(const std::filesystem::path& path, const std::string& bytes) {
  writeAtomically(path, [&](const std::filesystem::path& temporary) {
    std::ofstream out(temporary, std::ios::binary);
    out << bytes;
    return static_cast<bool>(out.flush());
  });
}

std::string lowercaseExtension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace lightpack
