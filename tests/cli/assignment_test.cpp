// lightpack assignment: the lecture's assignment checked on submissions made to break one rule
// each (tests/assignment/), so the verdict of every check is known before the run.
#include "run_lightpack.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <string>
#include <utility>
#include <vector>

namespace lightpack {
namespace {

using clitest::lightpack;
using clitest::RunResult;

// The report's line for one check ("  [ok] falloff: ..."), or "" when it has none.
std::string lineOf(const std::string& report, const std::string& check) {
  for (const char* mark : {"  [ok] ", "  [no] "}) {
    const std::size_t at = report.find(mark + check + ":");
    if (at != std::string::npos) return report.substr(at, report.find('\n', at) - at);
  }
  return "";
}

TEST(Assignment, TheFourLightExampleMeetsIt) {
  const RunResult run = lightpack({"assignment", "examples/four-lights.json"});
  EXPECT_EQ(run.exitCode, 0) << run.output;
  EXPECT_NE(run.output.find("examples/four-lights.json: meets the assignment"), std::string::npos) << run.output;
  for (const char* check : {"lights", "colours", "falloff", "visible", "placement"}) {
    EXPECT_EQ(lineOf(run.output, check).rfind("  [ok] ", 0), 0u) << check << "\n" << run.output;
  }
}

TEST(Assignment, ReportsTheValuesBehindEachCheck) {
  const RunResult run = lightpack({"assignment", "tests/assignment/meets.json"});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  // Light 0 at (-2.5, 1.5, -1.5) over the floor: nearest 1.5 away, f = 1 / (1 + 0.22·1.5 + 0.2·1.5²)
  // = 0.562; farthest the floor's corner (6, 0, 6), √130.75 = 11.4 away, f = 1 / 29.67 = 0.0337.
  EXPECT_NE(run.output.find("light 0: f 0.562 at its nearest surface (1.5 away), 0.0337 at its farthest (11.4)"),
            std::string::npos) << run.output;
  // (1, 0.15, 0.1): hue 60° × 0.05 / 0.9 = 3°; (0.15, 1, 0.2): 60° × (2 + 0.05 / 0.85) = 124°.
  EXPECT_NE(run.output.find("light 0 red (hue 3°), light 1 green (hue 124°)"), std::string::npos) << run.output;
}

struct BrokenRule {
  const char* file;
  const char* check;   // the one check that fails
  const char* reason;  // what its line says
};

class AssignmentFails : public testing::TestWithParam<BrokenRule> {};

TEST_P(AssignmentFails, OnTheOneRuleTheSubmissionBreaks) {
  const BrokenRule& rule = GetParam();
  const RunResult run = lightpack({"assignment", std::string("tests/assignment/") + rule.file});
  EXPECT_EQ(run.exitCode, 1) << run.output;
  EXPECT_NE(run.output.find("does not meet the assignment"), std::string::npos) << run.output;
  const std::string line = lineOf(run.output, rule.check);
  EXPECT_EQ(line.rfind("  [no] ", 0), 0u) << run.output;
  EXPECT_NE(line.find(rule.reason), std::string::npos) << line;
}

INSTANTIATE_TEST_SUITE_P(
    Submissions, AssignmentFails,
    testing::Values(BrokenRule{"three_lights.json", "lights", "3 lights (the assignment asks for at least 4)"},
                    // (1, 0.2, 0.15): hue 60° × 0.05 / 0.85 = 3.5°, 0.2° from light 0's 3.3°.
                    BrokenRule{"two_reds.json", "colours", "lights 0 and 2 are too alike: red (hue 3°) and red (hue 4°) are 0.2° apart"},
                    BrokenRule{"two_whites.json", "colours", "lights 0 and 2 both have no hue (white, grey and black count as one colour)"},
                    BrokenRule{"constant_attenuation.json", "falloff", "light 1 has constant attenuation (1, 0, 0"},
                    BrokenRule{"range_too_short.json", "falloff", "light 3: its range 1 ends before the nearest surface, 1.5 away"},
                    BrokenRule{"range_too_short.json", "visible", "too little of the picture lit: light 3 0.0 %"},
                    BrokenRule{"light_in_box.json", "placement", "light 3 is inside objects[3] (cube), a closed mesh the camera is outside of"},
                    // The same box in a closed room around everything: the room is fine, the box is not.
                    BrokenRule{"light_in_box_in_a_room.json", "placement", "light 3 is inside objects[4] (cube)"}),
    [](const testing::TestParamInfo<BrokenRule>& param) {
      std::string name = std::string(param.param.file) + "_" + param.param.check;
      for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
      return name;
    });

// Each broken submission breaks only its rule: the other checks pass.
TEST(Assignment, EveryOtherCheckPasses) {
  const std::pair<const char*, std::vector<const char*>> failing[] = {
      {"three_lights.json", {"lights"}}, {"two_reds.json", {"colours"}}, {"two_whites.json", {"colours"}},
      {"constant_attenuation.json", {"falloff"}}, {"range_too_short.json", {"falloff", "visible"}},
      {"light_in_box.json", {"placement"}}, {"light_in_box_in_a_room.json", {"placement"}}, {"in_a_room.json", {}}};
  for (const auto& [file, fails] : failing) {
    const RunResult run = lightpack({"assignment", std::string("tests/assignment/") + file});
    for (const char* check : {"lights", "colours", "falloff", "visible", "placement"}) {
      const bool expectFail = std::find_if(fails.begin(), fails.end(), [&](const char* f) { return std::string(f) == check; }) != fails.end();
      EXPECT_EQ(lineOf(run.output, check).rfind(expectFail ? "  [no] " : "  [ok] ", 0), 0u) << file << " " << check << "\n" << run.output;
    }
  }
}

TEST(Assignment, JsonForABatch) {
  const RunResult run = lightpack({"assignment", "--json", "tests/assignment/meets.json", "tests/assignment/three_lights.json",
                                   "tests/assignment/no_such_file.json"});
  EXPECT_EQ(run.exitCode, 1) << "one failing submission fails the batch\n" << run.output;
  const nlohmann::json reports = nlohmann::json::parse(run.output);
  ASSERT_EQ(reports.size(), 3u);
  EXPECT_EQ(reports[0]["file"], "tests/assignment/meets.json");
  EXPECT_EQ(reports[0]["meets"], true);
  EXPECT_EQ(reports[0]["checks"].size(), 5u);
  EXPECT_EQ(reports[1]["meets"], false);
  EXPECT_EQ(reports[1]["checks"][0]["check"], "lights");
  EXPECT_EQ(reports[1]["checks"][0]["passed"], false);
  EXPECT_EQ(reports[2]["meets"], false);
  EXPECT_NE(reports[2]["unreadable"].get<std::string>().find("no_such_file.json"), std::string::npos) << run.output;
}

TEST(Assignment, UsageErrors) {
  EXPECT_EQ(lightpack({"assignment"}).exitCode, 2);
  const RunResult size = lightpack({"assignment", "--size", "big", "examples/four-lights.json"});
  EXPECT_EQ(size.exitCode, 2) << size.output;
  EXPECT_NE(size.output.find("--size \"big\" must look like 1280x720"), std::string::npos) << size.output;
}

}  // namespace
}  // namespace lightpack
