// A scene built in code gets the checks, field paths and messages a file gets.
#include "scenes/validate.h"

#include <gtest/gtest.h>

#include <cmath>

#include <fstream>
#include <sstream>
#include <string>

#include "scenes/scene_loader.h"

namespace anticipate::scenes {
namespace {

const std::string kDir = std::string(ANTICIPATE_SOURCE_DIR) + "/tests/scenes/";

std::string Text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// "path: message" of a file's error, without its "file:line: ".
std::string FileError(const std::string& origin, const std::string& text) {
  try {
    LoadSceneFromString(text, origin);
  } catch (const SceneError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(origin + ":", 0), 0u) << what;
    const std::size_t line_end = what.find(": ", origin.size() + 1);
    return what.substr(line_end + 2);
  }
  return "(no error)";
}

std::string BadFileError(const std::string& file) { return FileError(kDir + "bad/" + file, Text(kDir + "bad/" + file)); }

// "path: message" of a spec's error, without its "<origin>: ".
std::string SpecError(const SceneSpec& spec) {
  try {
    Compile(spec, "<code>");
  } catch (const SceneError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("<code>: ", 0), 0u) << what;
    return what.substr(8);
  }
  return "(no error)";
}

SceneSpec Tiny() { return LoadSceneSpecFromString(Text(kDir + "good_tiny.yaml"), "good_tiny.yaml"); }
SceneSpec Arm2dof() {
  const std::string path = std::string(ANTICIPATE_SOURCE_DIR) + "/scenes/paper_arm2dof.yaml";
  return LoadSceneSpecFromString(Text(path), path);
}

TEST(Validate, GoodScenesHaveNoIssues) {
  EXPECT_TRUE(Validate(Tiny()).empty());
  EXPECT_TRUE(Validate(Arm2dof()).empty());
}

TEST(Validate, InitialStateOutsideTheInvariantAsInTheFile) {
  SceneSpec spec = Tiny();
  spec.automaton.task.initial_state[0] = 1.5;
  const std::string file = BadFileError("task_outside_invariant.yaml");
  EXPECT_EQ(file, "task.initial.state: initial state (1.5, 0) is outside the invariant of 'a'");
  EXPECT_EQ(SpecError(spec), file);
  const auto issues = Validate(spec);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].path, "task.initial.state");
}

TEST(Validate, EmptyGuardAsInTheFile) {
  SceneSpec spec = Tiny();
  spec.automaton.transitions[0].guard_constraints[0].lo = 1.5 - 0.01;  // `equals: 1.5, tolerance: 0.01`
  spec.automaton.transitions[0].guard_constraints[0].hi = 1.5 + 0.01;
  const std::string file = BadFileError("empty_guard.yaml");
  EXPECT_EQ(file, "transitions[0]: the guard is empty within the invariant of 'a'");
  EXPECT_EQ(SpecError(spec), file);
}

// A file names a location that does not exist; a spec holds an index out of range.
// Same field; the message says what each holds.
TEST(Validate, TransitionToAnUnknownLocationNamesTheSameField) {
  SceneSpec spec = Tiny();
  spec.automaton.transitions[0].to = 2;
  EXPECT_EQ(BadFileError("transition_unknown_location.yaml"), "transitions[0].to: unknown location 'c'");
  EXPECT_EQ(SpecError(spec), "transitions[0].to: unknown location index 2 (there are 2)");
}

TEST(Validate, ActionOnAnUnknownBodyAsInTheFile) {
  SceneSpec spec = Arm2dof();
  spec.automaton.transitions[0].reset.actions[0].object = "cube";
  std::string text = Text(std::string(ANTICIPATE_SOURCE_DIR) + "/scenes/paper_arm2dof.yaml");
  text.replace(text.find("attach: ball"), 12, "attach: cube");
  const std::string file = FileError("arm.yaml", text);
  EXPECT_EQ(file, "world: transition 12 acts on unknown body 'cube'");
  EXPECT_EQ(SpecError(spec), file);
}

TEST(Validate, LearnerSettingOutOfRangeAsInTheFile) {
  SceneSpec spec = Tiny();
  spec.configs.at("default").td.eta = -1;
  // Written at its place in the tree, the file's message is the spec's.
  const std::string file = FileError("x.yaml", Text(kDir + "good_tiny.yaml") + "learning: {default: {td: {eta: -1}}}\n");
  EXPECT_EQ(file, "learning.default.td.eta: learner setting 'td.eta' = -1 is out of range (0 < eta <= 10)");
  EXPECT_EQ(SpecError(spec), file);
  // By its flat name, at that key, saying how it was written.
  EXPECT_EQ(FileError("x.yaml", Text(kDir + "good_tiny.yaml") + "learning: {default: {eta: -1}}\n"),
            "learning.default.eta: learner setting 'td.eta' = -1 is out of range (0 < eta <= 10) (written as 'eta')");
}

TEST(Validate, InvertedIntervalAndJointRulesAsInTheFile) {
  SceneSpec spec = Tiny();
  spec.automaton.locations[1].invariant.lo[0] = 1;
  spec.automaton.locations[1].invariant.hi[0] = 0;
  std::string text = Text(kDir + "good_tiny.yaml");
  text.replace(text.find("    flow: {y: u}"), 16, "    flow: {y: u}\n    invariant: {x: [1, 0], y: [0, 1]}");
  EXPECT_EQ(FileError("x.yaml", text), "locations[1].invariant.x: inverted interval [1, 0]");
  EXPECT_EQ(SpecError(spec), "locations[1].invariant.x: inverted interval [1, 0]");

  SceneSpec arm = Arm2dof();
  arm.world.joints[1].parent = 0;
  arm.world.joints[1].child = arm.world.joints[0].child;
  EXPECT_EQ(SpecError(arm), "world.joints[1].child: body 'turntable' already has a joint");
  arm = Arm2dof();
  arm.world.bodies[3].mass = -1;
  EXPECT_EQ(SpecError(arm), "world.bodies[3].mass: mass must be 0 (static) or in [0.0001, 100000] kg, got -1");
  arm = Arm2dof();
  arm.world.observables[2].index = -1;
  EXPECT_EQ(SpecError(arm), "world.observe: no observable for variable 'l_B'");
  arm = Arm2dof();
  arm.world.joints[0].motor.gain = 0;
  EXPECT_EQ(SpecError(arm), "world.joints[0].motor.gain: must be in (0, 100], got 0");
  arm.world.joints[0].motor.gain = NAN;
  EXPECT_EQ(SpecError(arm), "world.joints[0].motor.gain: must be in (0, 100], got nan");
  arm = Arm2dof();
  arm.world.joints[0].motor.mode = sim::MotorSpec::Mode::kForce;
  arm.world.joints[0].motor.gain = 2;
  EXPECT_EQ(SpecError(arm), "world.joints[0].motor.gain: applies to velocity motors only (this one is a force motor)");
  arm = Arm2dof();
  arm.world.joints[0].friction = 0.3;
  EXPECT_EQ(SpecError(arm),
            "world.joints[0].friction: applies to force motors only (a velocity motor's max_force bounds its drive)");
  arm.world.joints[0].motor.mode = sim::MotorSpec::Mode::kForce;
  EXPECT_EQ(SpecError(arm), "(no error)");
  arm.world.joints[0].friction = -0.1;
  EXPECT_EQ(SpecError(arm), "world.joints[0].friction: must be in [0, 1e+07] N or N m, got -0.1");
  arm.world.joints[0].friction = NAN;
  EXPECT_EQ(SpecError(arm), "world.joints[0].friction: must be in [0, 1e+07] N or N m, got nan");
  arm = Arm2dof();
  arm.world.joints[0].motor.deadband = 1;  // the input's bound: the drive could never move
  EXPECT_EQ(SpecError(arm), "world.joints[0].motor.deadband: must be in [0, 1) (below the bound of input 'u2'), got 1");
  arm.world.joints[0].motor.deadband = -0.1;
  EXPECT_EQ(SpecError(arm), "world.joints[0].motor.deadband: must be in [0, 1) (below the bound of input 'u2'), got -0.1");
  arm.world.joints[0].motor.deadband = 0.2;
  EXPECT_EQ(SpecError(arm), "(no error)");
  arm.world.joints[0].motor.mode = sim::MotorSpec::Mode::kForce;
  EXPECT_EQ(SpecError(arm), "world.joints[0].motor.deadband: applies to velocity motors only (this one is a force motor)");
  // In a file, both keys are read and named with their line.
  std::string carriage = Text(std::string(ANTICIPATE_SOURCE_DIR) + "/scenes/paper_arm1dof.yaml");
  carriage.replace(carriage.find("motor: {mode: force, input: u}"), 30, "motor: {mode: force, input: u}\n      friction: -1");
  EXPECT_EQ(FileError("c.yaml", carriage), "world.joints[0].friction: must be in [0, 1e+07] N or N m, got -1");
  std::string arm_text = Text(std::string(ANTICIPATE_SOURCE_DIR) + "/scenes/paper_arm2dof.yaml");
  arm_text.replace(arm_text.find("max_force: 500}"), 15, "max_force: 500, deadband: 1.5}");
  EXPECT_EQ(FileError("a.yaml", arm_text),
            "world.joints[0].motor.deadband: must be in [0, 1) (below the bound of input 'u2'), got 1.5");
}

// What only code can get wrong (files cannot express it) is caught too.
TEST(Validate, DimensionsOfSpecsBuiltInCode) {
  SceneSpec spec = Tiny();
  spec.automaton.locations[0].B = sim::Matrix::Zero(2, 2);
  EXPECT_EQ(SpecError(spec), "locations[0].flow: flow of location 'a' has wrong dimensions");
  spec = Tiny();
  spec.automaton.task.initial_state = sim::Vector::Zero(3);
  EXPECT_EQ(SpecError(spec), "task.initial.state: expected 2 values (one per variable), got 3");
  spec = Tiny();
  spec.configs.erase("paper");
  EXPECT_EQ(SpecError(spec), "learning: missing configuration 'paper'");
}

TEST(Validate, FileMessagesKeepFileAndLine) {
  try {
    LoadScene(kDir + "bad/task_outside_invariant.yaml");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()), kDir + "bad/task_outside_invariant.yaml:18: task.initial.state: initial state "
                                            "(1.5, 0) is outside the invariant of 'a'");
  }
}

// A transition listed twice is a mistake; one with another guard between the same
// locations is a convex piece of a non-convex guard, and allowed.
TEST(Validate, ParallelTransitionsNeedOtherGuards) {
  SceneSpec spec = Arm2dof();
  auto& transitions = spec.automaton.transitions;
  transitions.push_back(transitions[6]);  // z4 -> z1 at phi = 0, again
  EXPECT_EQ(SpecError(spec), "transitions[8]: duplicate transition");
  transitions.back().guard_constraints[0].hi = 0.005;
  EXPECT_EQ(SpecError(spec), "(no error)");
  EXPECT_EQ(Compile(spec, "<code>")->sga.FindState("s41_2"), 9);
}

// The guard emptiness check is exact: "release A" within the thin with-ball slabs of
// six dimensions is not empty (rejection samples of the box found no point of such a
// guard, so validation used to reject it).
TEST(Validate, ThinGuardsAreNotEmpty) {
  const std::string path = std::string(ANTICIPATE_SOURCE_DIR) + "/scenes/two_balls2dof.yaml";
  EXPECT_TRUE(Validate(LoadSceneSpecFromString(Text(path), path)).empty());
  SceneSpec spec = Arm2dof();
  spec.automaton.transitions[2].guard_constraints.push_back({sim::Vector::Unit(4, 0), 1.3, 1.4});  // l beyond reach
  EXPECT_EQ(SpecError(spec), "transitions[2]: the guard is empty within the invariant of 'z2'");
}

}  // namespace
}  // namespace anticipate::scenes
