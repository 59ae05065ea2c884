// Regression tests for the loader's hardening (issue 15): each class of input that
// once crashed, hung or gave a message without file, line or field. The same inputs
// seed the fuzz corpus (fuzz/regressions.py).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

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
  const auto scene = LoadSceneSpecFromString(With("max: 1}", "max: 1e-308}"));
  EXPECT_EQ(scene.automaton.inputs[0].max, 1e-308);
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
