#include "scenes/scene_loader.h"

#include <gtest/gtest.h>

#include <numbers>
#include <string>

namespace anticipate::scenes {
namespace {

const std::string kDir = std::string(ANTICIPATE_SOURCE_DIR) + "/tests/scenes/";

std::string ErrorOf(const std::string& file) {
  try {
    LoadScene(kDir + file);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(no error)";
}

struct BadCase {
  const char* file;
  const char* message;  // must appear in the error, which starts with file:line
};

class MalformedScene : public ::testing::TestWithParam<BadCase> {};

TEST_P(MalformedScene, ErrorNamesFileLineFieldAndValue) {
  const BadCase& c = GetParam();
  const std::string error = ErrorOf(std::string("bad/") + c.file);
  EXPECT_NE(error.find(kDir + "bad/" + c.file + ":"), std::string::npos) << error;
  EXPECT_NE(error.find(c.message), std::string::npos) << error;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, MalformedScene,
    ::testing::Values(
        BadCase{"unknown_key.yaml", ":11: locations[0].colour: unknown key 'colour'"},
        BadCase{"missing_field.yaml", ":1: (top level): missing field 'inputs'"},
        BadCase{"wrong_type.yaml", ":6: inputs[0].max: value 'fast'"},
        BadCase{"wrong_dimension.yaml", ":18: task.initial.state: expected 2 values (one per variable), got 3"},
        BadCase{"empty_box.yaml", ":7: invariant.y: empty interval [0.3, 0.3]"},
        BadCase{"inverted_box.yaml", ":7: invariant.x: inverted interval [1, 0]"},
        BadCase{"guard_unknown_variable.yaml", ":16: transitions[0].guard[0].variable: unknown variable 'z'"},
        BadCase{"transition_unknown_location.yaml", ":15: transitions[0].to: unknown location 'c'"},
        BadCase{"task_outside_invariant.yaml", ":18: task.initial.state: initial state (1.5, 0) is outside the invariant of 'a'"},
        BadCase{"non_finite.yaml", ":16: transitions[0].guard[0].tolerance: value '.nan' is not a finite number"},
        BadCase{"not_yaml.yaml", ": not valid YAML"},
        BadCase{"empty_guard.yaml", ":14: transitions[0]: the guard is empty within the invariant of 'a'"},
        BadCase{"flow_unknown_input.yaml", ":12: locations[1].flow.y: value 'w'"}),
    [](const auto& info) {
      std::string name = info.param.file;
      return name.substr(0, name.find('.'));
    });

TEST(SceneLoader, MissingFileIsAnError) {
  EXPECT_NE(ErrorOf("no_such_scene.yaml").find("cannot open"), std::string::npos);
}

TEST(SceneLoader, InlineErrorsAndLearningSettings) {
  const std::string base = R"(
name: t
variables: [{name: x}]
inputs: [{name: u, max: 1}]
invariant: {x: [0, 1]}
locations: [{name: a, flow: {x: u}}]
task:
  initial: {location: a, state: [0]}
  final: {location: a, state: [1], tolerance: 0.1}
)";
  const auto scene = LoadSceneFromString(base + "learning: {trials: 7, paper: {tau: 2}}\n");
  EXPECT_EQ(scene->Config("paper").trainer.trials, 7);
  EXPECT_EQ(scene->Config("default").trainer.trials, 7);
  EXPECT_DOUBLE_EQ(scene->Config("paper").td.tau, 2.0);
  EXPECT_DOUBLE_EQ(scene->Config("default").td.tau, learning::DefaultConfig().td.tau);
  try {
    LoadSceneFromString(base + "learning: {eta: -1}\n", "x.yaml");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("x.yaml:10: learning.eta: learner setting 'td.eta' = -1 is out of range"),
              std::string::npos)
        << e.what();
  }
  // A switch that acts only under another, written on where that one is off: refused
  // at its own line, naming both; left out, it follows the switch it needs.
  try {
    LoadSceneFromString(base + "learning:\n  default:\n    sequence_subgoals: false\n    measured_margins: true\n",
                        "m.yaml");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("m.yaml:13: learning.default.measured_margins: default configuration: "
                                         "learner setting 'measured_margins' (subgoals.sequence.measured_margins) acts "
                                         "only where 'subgoals.policy' = sequence"),
              std::string::npos)
        << e.what();
  }
  // The same by the settings' tree, and a setting written twice (path and flat name).
  try {
    LoadSceneFromString(base + "learning:\n  default:\n    subgoals: {policy: reachable, sequence: {measured_margins: true}}\n",
                        "t.yaml");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("t.yaml:12: learning.default.subgoals.sequence.measured_margins: default "
                                         "configuration: learner setting 'subgoals.sequence.measured_margins' acts only "
                                         "where 'subgoals.policy' = sequence"),
              std::string::npos)
        << e.what();
  }
  try {
    LoadSceneFromString(base + "learning:\n  trainer: {trials: 4}\n  trials: 5\n", "d.yaml");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("d.yaml:12: learning.trials: sets learner setting 'trainer.trials' a second time"),
              std::string::npos)
        << e.what();
  }
  try {
    LoadSceneFromString(base + "learning:\n  trainer: {trails: 4}\n", "k.yaml");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("k.yaml:11: learning.trainer.trails: unknown key 'trails'"), std::string::npos)
        << e.what();
  }
  // Paths and flat names, nested or not, mean the same configuration.
  const auto tree = LoadSceneFromString(base + "learning:\n  default: {trainer: {trials: 30}, value: {rbf: {centres: 6}}, "
                                               "subgoals: {policy: reachable}, upper: {routes: all}}\n");
  const auto flat = LoadSceneFromString(base + "learning:\n  default: {trials: 30, rbf_centres: 6, sequence_subgoals: false, "
                                               "model_routes: false}\n");
  EXPECT_EQ(learning::Settings(tree->Config("default")).size(), learning::Settings(flat->Config("default")).size());
  for (std::size_t i = 0; i < learning::Settings(tree->Config("default")).size(); ++i)
    EXPECT_EQ(learning::Settings(tree->Config("default"))[i].value, learning::Settings(flat->Config("default"))[i].value)
        << learning::Settings(tree->Config("default"))[i].name;
  EXPECT_EQ(tree->Config("default").trainer.trials, 30);
  EXPECT_EQ(tree->Config("default").subgoals.policy, "reachable");
  EXPECT_FALSE(tree->Config("default").subgoals.sequence.measured_margins);  // off with the policy it lives in
  EXPECT_FALSE(LoadSceneFromString(base + "learning: {default: {model_prior: false}}\n")->Config("default").value.model_prior.moving_targets);
  EXPECT_THROW(LoadSceneFromString(base + "learning: {trials: 2.5}\n"), SceneError);
  EXPECT_THROW(LoadSceneFromString(base + "learning: {model_prior: maybe}\n"), SceneError);
  EXPECT_THROW(LoadSceneFromString(""), SceneError);
}

TEST(SceneLoader, PaperArm2dofReadsAsDesignSays) {
  const auto scene = LoadScene(std::string(ANTICIPATE_SOURCE_DIR) + "/scenes/paper_arm2dof.yaml");
  const auto& ha = scene->automaton;
  ASSERT_EQ(ha.StateDimension(), 4);
  ASSERT_EQ(ha.locations.size(), 4u);
  ASSERT_EQ(ha.transitions.size(), 8u);
  // z2 moves l and l_B together; z3 moves phi and phi_B together; z4 only phi.
  EXPECT_EQ(ha.locations[1].B.col(0), (sim::Vector(4) << 1, 0, 1, 0).finished());
  EXPECT_EQ(ha.locations[2].B.col(1), (sim::Vector(4) << 0, 1, 0, 1).finished());
  EXPECT_EQ(ha.locations[3].B.col(1), (sim::Vector(4) << 0, 1, 0, 0).finished());
  EXPECT_EQ(ha.task.initial_state, (sim::Vector(4) << 0.5, 0, 1.1, 0).finished());
  EXPECT_NEAR(ha.task.final_set.Center()[3], std::numbers::pi / 3, 1e-12);
  EXPECT_EQ(ha.transitions[0].reset.actions.size(), 1u);
  EXPECT_EQ(ha.transitions[0].reset.actions[0].verb, sim::WorldAction::Verb::kAttach);
  // g12: the gripper at the ball in both coordinates.
  const auto g12 = ha.Guard(0);
  EXPECT_TRUE(g12.Contains((sim::Vector(4) << 1.1, 0, 1.105, 0.005).finished()));
  EXPECT_FALSE(g12.Contains((sim::Vector(4) << 1.1, 0.1, 1.1, 0).finished()));
}

TEST(SceneLoader, PaperArm1dofHasTheMassesInItsFlows) {
  const auto scene = LoadScene(std::string(ANTICIPATE_SOURCE_DIR) + "/scenes/paper_arm1dof.yaml");
  const auto& ha = scene->automaton;
  EXPECT_DOUBLE_EQ(ha.locations[0].B(1, 0), 1.0);
  EXPECT_DOUBLE_EQ(ha.locations[1].B(1, 0), 1.0 / 1.5);
  EXPECT_DOUBLE_EQ(ha.locations[1].A(2, 1), 1.0);  // the carried ball moves with the arm
}

}  // namespace
}  // namespace anticipate::scenes
