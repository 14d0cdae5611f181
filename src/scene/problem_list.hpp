// The one way lightpack's readers (scene files, glTF) collect problems: every problem found,
// not only the first, each as "FILE: WHERE WHAT" with WHERE a JSON path, then one SceneError.
#pragma once

#include "lightpack/scene_io.hpp"

#include <fmt/format.h>

#include <string>
#include <utility>
#include <vector>

namespace lightpack {

class ProblemList {
 public:
  explicit ProblemList(std::string file) : file_(std::move(file)) {}

  /// "FILE: WHERE WHAT", or "FILE: WHAT" when `where` is empty.
  void add(const std::string& where, const std::string& what) {
    list_.push_back(fmt::format("{}: {}{}{}", file_, where, where.empty() ? "" : " ", what));
  }
  const std::vector<std::string>& all() const { return list_; }
  /// Appends another list's problems as they are (already "FILE: ...").
  void addAll(const ProblemList& other) { list_.insert(list_.end(), other.list_.begin(), other.list_.end()); }
  std::size_t size() const { return list_.size(); }
  bool empty() const { return list_.empty(); }
  const std::string& file() const { return file_; }

  /// Throws SceneError listing every problem so far; does nothing when there is none.
  void throwIfAny() const {
    if (!list_.empty()) throw SceneError(list_);
  }

 private:
  std::string file_;
  std::vector<std::string> list_;
};

}  // namespace lightpack
