// The one exception type lightpack throws at its API boundary: every error lightpack reports is
// a lightpack::Error. Kinds that callers tell apart derive from it: SceneError (scene_io.hpp:
// every problem of a file), gl::ContextError (gl/context.hpp: no usable OpenGL), and the tools'
// UsageError.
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
