// The one exception type lightpack throws at its API boundary.
#pragma once

#include <stdexcept>
#include <string>

namespace lightpack {

/// A checked error: bad input to an API call, a file or a tool. The message names the thing
/// and the place (a light index, a file and line, a JSON path).
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace lightpack
