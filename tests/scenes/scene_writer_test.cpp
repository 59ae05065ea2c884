// WriteSceneYaml writes a scene file that loads back to the identical spec.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "scenes/chain.h"
#include "scenes/scene_loader.h"

namespace anticipate::scenes {
namespace {

std::string Text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// Exact equality of every field (doubles bit for bit, up to the sign of zero).
void ExpectSameSpec(const SceneSpec& a, const SceneSpec& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.description, b.description);
  const auto &x = a.automaton, &y = b.automaton;
  EXPECT_EQ(x.name, y.name);
  ASSERT_EQ(x.variables.size(), y.variables.size());
  for (std::size_t i = 0; i < x.variables.size(); ++i) {
    EXPECT_EQ(x.variables[i].name, y.variables[i].name);
    EXPECT_EQ(x.variables[i].unit, y.variables[i].unit);
    EXPECT_EQ(x.variables[i].reach_tolerance, y.variables[i].reach_tolerance);
  }
  ASSERT_EQ(x.inputs.size(), y.inputs.size());
  for (std::size_t i = 0; i < x.inputs.size(); ++i) {
    EXPECT_EQ(x.inputs[i].name, y.inputs[i].name);
    EXPECT_EQ(x.inputs[i].unit, y.inputs[i].unit);
    EXPECT_EQ(x.inputs[i].max, y.inputs[i].max);
  }
  auto same_constraints = [](const std::vector<sim::LinearConstraint>& p, const std::vector<sim::LinearConstraint>& q) {
    ASSERT_EQ(p.size(), q.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
      EXPECT_EQ(p[i].a, q[i].a);
      EXPECT_EQ(p[i].lo, q[i].lo);
      EXPECT_EQ(p[i].hi, q[i].hi);
    }
  };
  ASSERT_EQ(x.locations.size(), y.locations.size());
  for (std::size_t i = 0; i < x.locations.size(); ++i) {
    const auto &p = x.locations[i], &q = y.locations[i];
    EXPECT_EQ(p.name, q.name);
    EXPECT_EQ(p.A, q.A);
    EXPECT_EQ(p.B, q.B);
    EXPECT_EQ(p.c, q.c);
    EXPECT_EQ(p.invariant.lo, q.invariant.lo);
    EXPECT_EQ(p.invariant.hi, q.invariant.hi);
    same_constraints(p.invariant_constraints, q.invariant_constraints);
  }
  ASSERT_EQ(x.transitions.size(), y.transitions.size());
  for (std::size_t i = 0; i < x.transitions.size(); ++i) {
    const auto &p = x.transitions[i], &q = y.transitions[i];
    EXPECT_EQ(p.from, q.from);
    EXPECT_EQ(p.to, q.to);
    same_constraints(p.guard_constraints, q.guard_constraints);
    EXPECT_EQ(p.reset.map, q.reset.map);
    EXPECT_EQ(p.reset.offset, q.reset.offset);
    ASSERT_EQ(p.reset.actions.size(), q.reset.actions.size());
    for (std::size_t k = 0; k < p.reset.actions.size(); ++k) {
      EXPECT_EQ(p.reset.actions[k].verb, q.reset.actions[k].verb);
      EXPECT_EQ(p.reset.actions[k].object, q.reset.actions[k].object);
    }
  }
  EXPECT_EQ(x.task.initial_location, y.task.initial_location);
  EXPECT_EQ(x.task.initial_state, y.task.initial_state);
  EXPECT_EQ(x.task.final_location, y.task.final_location);
  EXPECT_EQ(x.task.final_set.lo, y.task.final_set.lo);
  EXPECT_EQ(x.task.final_set.hi, y.task.final_set.hi);

  const auto &v = a.world, &w = b.world;
  EXPECT_EQ(v.present, w.present);
  EXPECT_EQ(v.gravity, w.gravity);
  EXPECT_EQ(v.time_step, w.time_step);
  EXPECT_EQ(v.table_size, w.table_size);
  EXPECT_EQ(v.table_top, w.table_top);
  EXPECT_EQ(v.table_colour, w.table_colour);
  ASSERT_EQ(v.bodies.size(), w.bodies.size());
  for (std::size_t i = 0; i < v.bodies.size(); ++i) {
    const auto &p = v.bodies[i], &q = w.bodies[i];
    EXPECT_EQ(p.name, q.name);
    EXPECT_EQ(p.shape, q.shape);
    EXPECT_EQ(p.size, q.size);
    EXPECT_EQ(p.mass, q.mass);
    EXPECT_EQ(p.position, q.position);
    EXPECT_EQ(p.yaw, q.yaw);
    EXPECT_EQ(p.colour, q.colour);
  }
  ASSERT_EQ(v.joints.size(), w.joints.size());
  for (std::size_t i = 0; i < v.joints.size(); ++i) {
    const auto &p = v.joints[i], &q = w.joints[i];
    EXPECT_EQ(p.name, q.name);
    EXPECT_EQ(p.type, q.type);
    EXPECT_EQ(p.parent, q.parent);
    EXPECT_EQ(p.child, q.child);
    EXPECT_EQ(p.anchor, q.anchor);
    EXPECT_EQ(p.axis, q.axis);
    EXPECT_EQ(p.lower, q.lower);
    EXPECT_EQ(p.upper, q.upper);
    EXPECT_EQ(p.motor.mode, q.motor.mode);
    EXPECT_EQ(p.motor.input, q.motor.input);
    EXPECT_EQ(p.motor.max_force, q.motor.max_force);
  }
  ASSERT_EQ(v.observables.size(), w.observables.size());
  for (std::size_t i = 0; i < v.observables.size(); ++i) {
    EXPECT_EQ(v.observables[i].kind, w.observables[i].kind);
    EXPECT_EQ(v.observables[i].index, w.observables[i].index);
  }
  EXPECT_EQ(v.gripper, w.gripper);
  EXPECT_EQ(v.camera_eye, w.camera_eye);
  EXPECT_EQ(v.camera_target, w.camera_target);
  EXPECT_EQ(v.camera_fov, w.camera_fov);

  ASSERT_EQ(a.configs.size(), b.configs.size());
  for (const auto& [name, config] : a.configs) {
    ASSERT_TRUE(b.configs.count(name)) << name;
    const auto s = learning::Settings(config), t = learning::Settings(b.configs.at(name));
    ASSERT_EQ(s.size(), t.size());
    for (std::size_t i = 0; i < s.size(); ++i) EXPECT_EQ(s[i].value, t[i].value) << name << " " << s[i].name;
    EXPECT_EQ(config.name, b.configs.at(name).name);
  }
}

class WriteSceneYamlRoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(WriteSceneYamlRoundTrip, WriteLoadWriteIsIdentical) {
  const std::string path = std::string(ANTICIPATE_SOURCE_DIR) + "/" + GetParam();
  const SceneSpec original = LoadSceneSpecFromString(Text(path), path);
  const std::string first = WriteSceneYaml(original);
  const SceneSpec reloaded = LoadSceneSpecFromString(first, "written.yaml");
  EXPECT_EQ(WriteSceneYaml(reloaded), first);
  ExpectSameSpec(original, reloaded);
  // And it compiles to the same subgoal automaton.
  EXPECT_EQ(Compile(original, "a")->sga.states.size(), Compile(reloaded, "b")->sga.states.size());
}

INSTANTIATE_TEST_SUITE_P(Scenes, WriteSceneYamlRoundTrip,
                         ::testing::Values("scenes/paper_arm2dof.yaml", "scenes/paper_arm1dof.yaml",
                                           "scenes/two_balls2dof.yaml", "tests/scenes/good_tiny.yaml"),
                         [](const auto& info) {
                           std::string name = info.param;
                           name = name.substr(name.rfind('/') + 1);
                           return name.substr(0, name.find('.'));
                         });

TEST(WriteSceneYaml, KeepsLearnerSettingsThatDifferFromThePresets) {
  const std::string base = Text(std::string(ANTICIPATE_SOURCE_DIR) + "/tests/scenes/good_tiny.yaml");
  const SceneSpec spec = LoadSceneSpecFromString(base + "learning: {trials: 7, time_step: 1/120, paper: {planner: dirl}}\n");
  const std::string text = WriteSceneYaml(spec);
  EXPECT_NE(text.find("planner: dirl"), std::string::npos) << text;
  const SceneSpec back = LoadSceneSpecFromString(text);
  EXPECT_EQ(back.configs.at("paper").trainer.trials, 7);
  EXPECT_EQ(back.configs.at("default").td.time_step, 1.0 / 120.0);
  EXPECT_EQ(back.configs.at("paper").upper.planner, "dirl");
  ExpectSameSpec(spec, back);
}

// The chain spec is the scene the former generated text described.
TEST(ChainSceneSpec, EqualsTheSceneOfTheFormerText) {
  for (int n : {2, 5, 32}) {
    std::ostringstream y;
    y << "name: chain" << n << "\nvariables: [{name: x, unit: m}]\ninputs: [{name: u, unit: m/s, max: 1}]\n"
      << "invariant: {x: [-0.5, " << n << "]}\nlocations:\n";
    for (int i = 1; i <= n; ++i) y << "  - {name: z" << i << ", flow: {x: u}}\n";
    y << "transitions:\n";
    for (int i = 1; i < n; ++i)
      y << "  - {from: z" << i << ", to: z" << i + 1 << ", guard: [{variable: x, equals: " << i << ", tolerance: 0.01}]}\n";
    y << "task:\n  initial: {location: z1, state: [0]}\n  final: {location: z" << n << ", state: [" << n - 0.5
      << "], tolerance: 0.01}\n";
    SceneSpec former = LoadSceneSpecFromString(y.str(), "former");
    const SceneSpec spec = ChainSceneSpec(n);
    former.description = spec.description;  // the former text said it in a comment
    ExpectSameSpec(spec, former);
    ExpectSameSpec(spec, LoadSceneSpecFromString(WriteSceneYaml(spec), "written"));
    EXPECT_EQ(Compile(spec, "chain")->sga.states.size(), static_cast<std::size_t>(n + 1));
  }
  EXPECT_THROW(ChainSceneSpec(1), std::invalid_argument);
}

}  // namespace
}  // namespace anticipate::scenes
