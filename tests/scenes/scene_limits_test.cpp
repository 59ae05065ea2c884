// Regression tests for the loader's hardening (issue 15): each class of input that
// once crashed, hung or gave a message without file, line or field. The same inputs
// seed the fuzz corpus (fuzz/regressions.py).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "scenes/families.h"
#include "scenes/scene_loader.h"
#include "scenes/validate.h"
#include "tests/app/command_line.h"

namespace anticipate::scenes {
namespace {

const std::string kTiny = std::string(ANTICIPATE_SOURCE_DIR) + "/tests/scenes/good_tiny.yaml";

std::string Tiny() { return testing::ReadFile(kTiny); }

// `text` with the first `from` replaced by `to` (which must be there).
std::string With(const std::string& from, const std::string& to, std::string text = Tiny()) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::string ErrorOf(const std::string& text) {
  try {
    LoadSceneFromString(text, "s.yaml");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(no error)";
}

#define EXPECT_ERROR(text, expected)                                     \
  do {                                                                   \
    const std::string error_ = ErrorOf(text);                            \
    EXPECT_NE(error_.find(expected), std::string::npos) << error_;      \
  } while (0)

TEST(SceneLimits, TheTinySceneLoads) { EXPECT_EQ(ErrorOf(Tiny()), "(no error)"); }

TEST(SceneLimits, DeepParenthesesAreAnErrorNotAStackOverflow) {
  const std::string deep = std::string(30000, '(') + "1" + std::string(30000, ')');
  EXPECT_ERROR(With("max: 1}", "max: " + deep + "}"), "s.yaml:6: inputs[0].max: ");
  EXPECT_ERROR(With("max: 1}", "max: " + std::string(150, '(') + "1" + std::string(150, ')') + "}"),
               "nested deeper than 100 levels");
}

TEST(SceneLimits, LongExpressionsAndFilesAreBounded) {
  std::string sum = "1";
  for (int i = 0; i < 2100; ++i) sum += "+1";
  EXPECT_ERROR(With("max: 1}", "max: " + sum + "}"), "s.yaml:6: inputs[0].max: ");
  EXPECT_ERROR(With("max: 1}", "max: " + sum + "}"), "longer than the 4096 allowed");
  // A file over the size limit is refused before it is parsed.
  const std::string big = Tiny() + "# " + std::string(SceneLimits::kFileBytes, 'x') + "\n";
  EXPECT_ERROR(big, "s.yaml: ");
  EXPECT_ERROR(big, "larger than the limit of 1048576 bytes");
}

TEST(SceneLimits, RepeatedKeysAreRejectedWithTheirLine) {
  EXPECT_ERROR(With("max: 1}", "max: 1, max: -5}"), "s.yaml:6: inputs[0].max: repeated key 'max'");
  EXPECT_ERROR(With("task:", "invariant: {x: [1, 0], y: [0, 1]}\ntask:"), "s.yaml:17: invariant: repeated key 'invariant'");
  EXPECT_ERROR(With("task:", "transitions: []\ntask:"), "s.yaml:17: transitions: repeated key 'transitions'");
  // Inside a mapping read by name (a flow row, a box) as well.
  EXPECT_ERROR(With("invariant: {x: [0, 1], y: [0, 1]}", "invariant: {x: [0, 1], y: [0, 1], x: [0, 2]}"),
               "s.yaml:7: invariant.x: repeated key 'x'");
}

TEST(SceneLimits, AListOrMappingAsAKeyNamesFileLineAndField) {
  EXPECT_ERROR(Tiny() + "? [a, b]\n: 1\n", "s.yaml:20: (top level): a key must be a plain name, got a list");
  EXPECT_ERROR(With("invariant: {x: [0, 1]", "invariant: {{x: 1}: [0, 1]"),
               "s.yaml:7: invariant: a key must be a plain name, got a mapping");
  EXPECT_ERROR(With("flow: {x: u}", "flow: {[x]: u}"), "s.yaml:10: locations[0].flow: a key must be a plain name");
}

TEST(SceneLimits, ANulInAKeyIsEscapedNotACutOffMessage) {
  const std::string error = ErrorOf(With("name: tiny", "name: tiny\n\"na\\0me\": 1"));
  EXPECT_EQ(error.find('\0'), std::string::npos);
  EXPECT_NE(error.find("s.yaml:2: na\\x00me: unknown key 'na\\x00me' (expected one of: name,"), std::string::npos)
      << error;
}

TEST(SceneLimits, NestingPastTheYamlReadersLimitNamesFileAndLine) {
  EXPECT_ERROR("name: " + std::string(3000, '[') + std::string(3000, ']') + "\n",
               "s.yaml:1: not valid YAML: nested deeper than");
  std::string block = "name:\n  ";
  for (int i = 0; i < 2100; ++i) block += "- ";
  const std::string error = ErrorOf(block + "x\n");
  EXPECT_NE(error.find("not valid YAML: nested deeper than"), std::string::npos) << error;
  EXPECT_EQ(error.find("bad file"), std::string::npos) << error;
}

TEST(SceneLimits, NumbersAreDecimalAndSubnormalsRead) {
  EXPECT_ERROR(With("max: 1}", "max: 0x10}"), "s.yaml:6: inputs[0].max: value '0x10'");
  // Read exactly (a flow coefficient has no lower limit; an input bound has: 1e-6).
  const auto scene = LoadSceneSpecFromString(With("flow: {x: u}", "flow: {x: {u: 1e-308}}"));
  EXPECT_EQ(scene.automaton.locations[0].B(0, 0), 1e-308);
  EXPECT_ERROR(With("max: 1}", "max: 1e-308}"), "s.yaml:6: inputs[0].max: input bound 1e-308 is below the limit of 1e-06");
  EXPECT_ERROR(With("max: 1}", "max: 1e-400}"), "s.yaml:6: inputs[0].max: input bound must be > 0, got 0");
}

TEST(SceneLimits, HugeBoundsFailCheckNamingTheField) {
  EXPECT_ERROR(With("max: 1}", "max: 1e308}"), "s.yaml:6: inputs[0].max: input bound 1e+308: magnitude larger than the limit of 1e+06");
  EXPECT_ERROR(With("x: [0, 1], y", "x: [-1e308, 1e308], y"), "s.yaml:7: invariant.x: interval [-1e+308, 1e+308]");
  EXPECT_ERROR(With("equals: 0.5, tolerance: 0.01", "lo: 0.4, hi: 1e7"), "s.yaml:16: transitions[0].guard[0]: bounds");
  EXPECT_ERROR(With("flow: {x: u}", "flow: {x: {u: 1e9}}"), "s.yaml:10: locations[0].flow: flow of location 'a' has a coefficient with a magnitude");
  // At the limit is fine.
  EXPECT_EQ(ErrorOf(With("max: 1}", "max: 1e6}")), "(no error)");
}

TEST(SceneLimits, CountsAreBoundedWithTheirField) {
  std::string variables;
  for (std::size_t i = 0; i <= SceneLimits::kVariables; ++i) variables += "  - {name: v" + std::to_string(i) + "}\n";
  EXPECT_ERROR(With("  - {name: y, unit: m}\n", "  - {name: y, unit: m}\n" + variables), "s.yaml:3: variables: 35 items, more than the 32 allowed");
  std::string inputs;
  for (std::size_t i = 0; i < SceneLimits::kInputs; ++i) inputs += "  - {name: w" + std::to_string(i) + ", max: 1}\n";
  EXPECT_ERROR(With("inputs:\n", "inputs:\n" + inputs), "s.yaml:6: inputs: 33 items, more than the 32 allowed");
  std::string locations;
  for (std::size_t i = 0; i < SceneLimits::kLocations; ++i) locations += "  - {name: l" + std::to_string(i) + ", flow: {x: u}}\n";
  EXPECT_ERROR(With("  - name: b\n", locations + "  - name: b\n"), "s.yaml:9: locations: 1002 items, more than the 1000 allowed");
  std::string guard;
  for (std::size_t i = 0; i <= SceneLimits::kConstraints; ++i) guard += "{variable: x, lo: 0.4, hi: 0.6}, ";
  EXPECT_ERROR(With("guard: [", "guard: [" + guard), "s.yaml:16: transitions[0].guard: 66 items, more than the 64 allowed");
}

TEST(SceneLimits, SpecsBuiltInCodeGetTheSameCountLimits) {
  SceneSpec spec = LoadSceneSpecFromString(Tiny());
  spec.automaton.inputs.resize(SceneLimits::kInputs + 1, spec.automaton.inputs[0]);
  const auto issues = Validate(spec);
  ASSERT_FALSE(issues.empty());
  EXPECT_EQ(issues[0].path, "inputs");
  EXPECT_NE(issues[0].message.find("33 inputs, more than the 32 allowed"), std::string::npos) << issues[0].message;
}

TEST(SceneLimits, OnlyRegularFilesAreRead) {
  const auto error_of = [](const std::string& path) {
    try {
      LoadScene(path);
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  const std::string dir = std::string(ANTICIPATE_SOURCE_DIR) + "/tests/scenes";
  EXPECT_EQ(error_of(dir), dir + ": is a directory, not a scene file");
  EXPECT_EQ(error_of("/dev/zero"), "/dev/zero: not a regular file");
  const std::filesystem::path big = std::filesystem::temp_directory_path() / "anticipate_limits_big.yaml";
  {
    std::ofstream out(big);
    out << Tiny() << "# " << std::string(SceneLimits::kFileBytes, 'x') << "\n";
  }
  EXPECT_NE(error_of(big.string()).find(big.string() + ": larger than the limit of 1048576 bytes"), std::string::npos);
  std::filesystem::remove(big);
  // And through the command line: a clear message and a failing exit, not bad_alloc.
  const auto run = testing::Anticipate("check /dev/zero");
  EXPECT_NE(run.code, 0);
  EXPECT_NE(run.output.find("/dev/zero: not a regular file"), std::string::npos) << run.output;
}

TEST(SceneLimits, AliasBombsAreRejectedQuickly) {
  std::string text = "a: &a [x, x, x, x, x, x, x, x, x]\n";
  for (char c = 'b'; c < 'j'; ++c) {
    text += std::string(1, c) + ": &" + c + " [";
    for (int k = 0; k < 9; ++k) text += std::string(k ? ", " : "") + "*" + static_cast<char>(c - 1);
    text += "]\n";
  }
  EXPECT_ERROR(text + Tiny(), "s.yaml:1: a: unknown key 'a'");
}

}  // namespace
}  // namespace anticipate::scenes

namespace anticipate::scenes {
namespace {

TEST(SceneLimits, UnusedInputsAreDroppedFromTheCompiledAutomaton) {
  std::string unused;
  for (int i = 0; i < 30; ++i) unused += "  - {name: w" + std::to_string(i) + ", max: 1}\n";
  const std::string text = With("inputs:\n", "inputs:\n" + unused);
  const auto scene = LoadSceneFromString(text);
  const auto plain = LoadSceneFromString(Tiny());
  // The run sees the scene without them, so its cost does not depend on them ...
  ASSERT_EQ(scene->automaton.InputDimension(), 1);
  EXPECT_EQ(scene->automaton.inputs[0].name, "u");
  for (std::size_t z = 0; z < scene->automaton.locations.size(); ++z)
    EXPECT_EQ(scene->automaton.locations[z].B, plain->automaton.locations[z].B);
  EXPECT_EQ(scene->sga.edges.size(), plain->sga.edges.size());
  // ... and the spec keeps them, so the file is written back as it was.
  EXPECT_EQ(scene->spec.automaton.InputDimension(), 31);
  EXPECT_NE(WriteSceneYaml(scene->spec).find("w29"), std::string::npos);
}

TEST(SceneLimits, InputsDrivingAMotorAreKeptAndReindexed) {
  const std::string path = std::string(ANTICIPATE_SOURCE_DIR) + "/scenes/paper_arm2dof.yaml";
  std::string text = testing::ReadFile(path);
  // An unused input before the used ones shifts their indices.
  text = With("  - {name: u1,", "  - {name: unused, max: 1}\n  - {name: u1,", text);
  const auto scene = LoadSceneFromString(text);
  const auto plain = LoadScene(path);
  ASSERT_EQ(scene->automaton.InputDimension(), plain->automaton.InputDimension());
  ASSERT_EQ(scene->world.joints.size(), plain->world.joints.size());
  for (std::size_t j = 0; j < scene->world.joints.size(); ++j)
    EXPECT_EQ(scene->world.joints[j].motor.input, plain->world.joints[j].motor.input);
  // A motor names an input the flows do not use: it stays.
  std::string motor_only = With("  - {name: u1,", "  - {name: spare, max: 1}\n  - {name: u1,", testing::ReadFile(path));
  motor_only = With("input: u1", "input: spare", motor_only);
  EXPECT_EQ(LoadSceneFromString(motor_only)->automaton.InputDimension(), plain->automaton.InputDimension() + 1);
}

}  // namespace
}  // namespace anticipate::scenes

namespace anticipate::scenes {
namespace {

TEST(SceneLimits, AHubLocationCannotMakeTheSubgoalAutomatonQuadratic) {
  // 150 guards each way between a and b: 150 x 150 subgoal edges through each.
  std::string transitions = "transitions:\n";
  for (int k = 0; k < 150; ++k) {
    const std::string guard = "guard: [{variable: x, lo: " + std::to_string(0.001 * k) + ", hi: " +
                              std::to_string(0.001 * k + 0.0005) + "}]}\n";
    transitions += "  - {from: a, to: b, " + guard + "  - {from: b, to: a, " + guard;
  }
  std::string text = Tiny();
  text = text.substr(0, text.find("transitions:")) + transitions + text.substr(text.find("task:"));
  EXPECT_ERROR(text, "transitions: the subgoal automaton would have 45000 edges, more than the 20000 allowed");
}

}  // namespace
}  // namespace anticipate::scenes

// Issue 26 ("Hardening 2"): numbers that passed because a field had an upper limit
// and no lower one, or no limit at all; tags and descriptions read as plain text.
namespace anticipate::scenes {
namespace {

const std::string kArm1 = std::string(ANTICIPATE_SOURCE_DIR) + "/scenes/paper_arm1dof.yaml";

// The 1-based line of the first `needle` in `text`.
int LineOf(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(std::min(at, text.size())), '\n'));
}

// The error of `text` with `from` replaced by `to` must begin "s.yaml:LINE: FIELD:"
// (LINE: where the last line of `to` is) and contain `expected`.
void ExpectRefused(const std::string& text, const std::string& from, const std::string& to, const std::string& field,
                   const std::string& expected) {
  const std::string changed = With(from, to, text);
  const std::string error = ErrorOf(changed);
  std::string last = to;
  while (!last.empty() && last.back() == '\n') last.pop_back();
  if (last.rfind('\n') != std::string::npos) last = last.substr(last.rfind('\n') + 1);
  const std::string where = "s.yaml:" + std::to_string(LineOf(changed, last)) + ": " + field + ": ";
  EXPECT_EQ(error.rfind(where, 0), 0u) << where << "\n" << error;
  EXPECT_NE(error.find(expected), std::string::npos) << expected << "\n" << error;
}

TEST(SceneLimits2, TinyInputBoundsAreRefusedNotHandedToTheLp) {
  // max: 1e-30 passed check and aborted solve inside CLP (exit 134).
  ExpectRefused(Tiny(), "max: 1}", "max: 1e-30}", "inputs[0].max", "input bound 1e-30 is below the limit of 1e-06");
  ExpectRefused(Tiny(), "max: 1}", "max: 1e-7}", "inputs[0].max", "below the limit");
  EXPECT_EQ(ErrorOf(With("max: 1}", "max: 1e-6}")), "(no error)");
}

TEST(SceneLimits2, LearnerSettingsHaveBothEndsAtTheirOwnLine) {
  const std::string arm = testing::ReadFile(kArm1);
  const std::string at = "  time_step: 1/120";
  // trial_seconds 1e17 overflowed the step count: 0 steps and "budget spent".
  ExpectRefused(arm, at, at + "\n  trial_seconds: 1e17", "learning.trial_seconds", "'trainer.trial_seconds' = 1e+17 is out of range");
  ExpectRefused(arm, at, "  time_step: 1e-300", "learning.time_step", "'td.time_step' = 1e-300 is out of range");
  ExpectRefused(arm, at, "  time_step: 1e-7", "learning.time_step", "'td.time_step' = 1e-07 is out of range");
  // rbf_width 1e-300 failed later as "value iteration: non-finite reward" with no field.
  ExpectRefused(arm, at, at + "\n  rbf_width: 1e-300", "learning.rbf_width", "'value.rbf.width' = 1e-300 is out of range");
  ExpectRefused(arm, at, at + "\n  tau: 1e300", "learning.tau", "'td.tau' = 1e+300 is out of range");
  ExpectRefused(arm, at, at + "\n  reach_tolerance: 1e-300", "learning.reach_tolerance", "out of range");
  // A trial of more than 1e6 control steps, even with both ends in range.
  ExpectRefused(arm, at, "  time_step: 1e-4\n  trial_seconds: 1000", "learning.trial_seconds", "at most 1e6 control steps");
}

TEST(SceneLimits2, WorldNumbersHaveBothEnds) {
  const std::string arm = testing::ReadFile(kArm1);
  // 8.3 million physics steps per control step: refused, not run for hours.
  ExpectRefused(arm, "  time_step: 1/240", "  time_step: 1e-9", "world.time_step", "must be in [1e-05, 0.1] s, got 1e-09");
  // A control step of 0.1 s on physics steps of 1e-5 s: 10000 per control step.
  ExpectRefused(With("  time_step: 1/240", "  time_step: 1e-5", arm), "  time_step: 1/120", "  time_step: 0.1",
                "learning.time_step",
                "time_step = 0.1 s is 10000 physics steps of world.time_step = 1e-05 s per control step, more than the "
                "1000 allowed (configuration 'default')");
  const std::string ball = "{name: ball, shape: sphere, size: [0.03], mass: m_b, position: [p0, 0, 0.03]";
  // A ball at y = -1e308 made the run write 1,200 rows of -nan.
  ExpectRefused(arm, ball, "{name: ball, shape: sphere, size: [0.03], mass: m_b, position: [p0, -1e308, 0.03]",
                "world.bodies[2].position", "within +-1000 m");
  ExpectRefused(arm, ball, "{name: ball, shape: sphere, size: [0.03], mass: 2e99, position: [p0, 0, 0.03]",
                "world.bodies[2].mass", "got 2e+99");
  ExpectRefused(arm, ball, "{name: ball, shape: sphere, size: [0.03], mass: 1e-9, position: [p0, 0, 0.03]",
                "world.bodies[2].mass", "got 1e-09");
  ExpectRefused(arm, ball, "{name: ball, shape: sphere, size: [5e298], mass: m_b, position: [p0, 0, 0.03]",
                "world.bodies[2].size[0]", "got 5e+298");
  ExpectRefused(arm, "gravity: [0, 0, -9.81]", "gravity: [0, 0, -1e300]", "world.gravity", "within +-1000 m/s^2");
  ExpectRefused(arm, "table: {size: [1.6, 0.6, 0.05], top: 0}", "table: {size: [1.6, 0.6, 0.05], top: 1e9}",
                "world.table.top", "got 1e+09");
  ExpectRefused(arm, "motor: {mode: force, input: u}", "motor: {mode: force, input: u, max_force: 1e300}",
                "world.joints[0].motor.max_force", "got 1e+300");
  ExpectRefused(arm, "camera: {eye: [0.5, -1.3, 0.8]", "camera: {eye: [0.5, -1e30, 0.8]", "world.camera", "within +-1000 m");
  ExpectRefused(arm, "reach_tolerance: 0.005}     # arm position", "reach_tolerance: 1e-300}     # arm position",
                "variables[0].reach_tolerance", "got 1e-300");
  // The shipped scene is inside every limit.
  EXPECT_EQ(ErrorOf(arm), "(no error)");
}

TEST(SceneLimits2, YamlTagsAndNonStringDescriptionsAreRefused) {
  // `to: !!null b` was read as `b`, `!!binary u` as `u`.
  ExpectRefused(Tiny(), "    to: b", "    to: !!null b", "transitions[0].to", "YAML tag '!!null' is not accepted");
  ExpectRefused(Tiny(), "flow: {x: u}", "flow: {x: !!binary u}", "locations[0].flow.x", "YAML tag '!!binary'");
  ExpectRefused(Tiny(), "max: 1}", "max: !!str 1}", "inputs[0].max", "YAML tag '!!str'");
  ExpectRefused(Tiny(), "name: tiny", "name: !custom tiny", "name", "YAML tag '!custom'");
  // Quoted and plain values are the core schema's own: still read.
  EXPECT_EQ(ErrorOf(With("name: tiny", "name: 'tiny'")), "(no error)");
  ExpectRefused(Tiny(), "  - name: a\n", "  - name: a\n    description: {text: x}\n", "locations[0].description",
                "expected a string, got a mapping");
  ExpectRefused(Tiny(), "  - name: a\n", "  - name: a\n    description: [x]\n", "locations[0].description",
                "expected a string, got a list");
  EXPECT_EQ(ErrorOf(With("  - name: a\n", "  - name: a\n    description: free motion\n")), "(no error)");
}

}  // namespace
}  // namespace anticipate::scenes

namespace anticipate::scenes {
namespace {

TEST(SceneLimits2, AFamilyOptionIsGivenOnce) {
  try {
    ParseFamilyRef("physics2dof(motor_gain=1,motor_gain=2):test:0");
    ADD_FAILURE() << "a repeated family option was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("option motor_gain is given twice"), std::string::npos) << e.what();
  }
  EXPECT_EQ(ParseFamilyRef("physics2dof(motor_gain=2):test:0").options.at("motor_gain"), 2);
}

}  // namespace
}  // namespace anticipate::scenes
