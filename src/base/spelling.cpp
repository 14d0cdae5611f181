#include "lightpack/spelling.hpp"

#include <algorithm>
#include <cctype>
#include <vector>

namespace lightpack {

namespace {

std::string lowercase(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

}  // namespace

std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string closestName(std::string_view name, std::span<const std::string> candidates) {
  constexpr std::size_t kMostEdits = 2;
  const std::string lower = lowercase(name);
  std::string best;
  std::size_t bestDistance = kMostEdits + 1;
  for (const std::string& candidate : candidates) {
    const std::size_t d = editDistance(lower, lowercase(candidate));
    if (d < bestDistance) bestDistance = d, best = candidate;
  }
  return best;
}

}  // namespace lightpack
