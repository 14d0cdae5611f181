// Replays every fuzz seed (fuzz/corpus/TARGET/) and every input a fuzzer once broke lightpack
// with (fuzz/regressions/TARGET/) through the same target bodies the fuzzers run. Under the
// ASan+UBSan preset this is a sanitizer run of all of them.
#include "targets.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

namespace lightpack {
namespace {

namespace fs = std::filesystem;

TEST(FuzzRegressions, EveryKeptInputRunsCleanly) {
  int replayed = 0;
  for (const char* folder : {"corpus", "regressions"}) {
    const fs::path root = fs::path(LIGHTPACK_SOURCE_DIR) / "fuzz" / folder;
    if (!fs::exists(root)) continue;
    for (const auto& targetDir : fs::directory_iterator(root)) {
      const auto target = fuzz::targetNamed(targetDir.path().filename().string());
      ASSERT_NE(target, nullptr) << "no fuzz target named " << targetDir.path().filename();
      for (const auto& input : fs::directory_iterator(targetDir.path())) {
        std::ifstream in(input.path(), std::ios::binary);
        const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        SCOPED_TRACE(input.path().string());
        target(bytes.data(), bytes.size());
        ++replayed;
      }
    }
  }
  EXPECT_GT(replayed, 20);
}

}  // namespace
}  // namespace lightpack
