#include "scenes/families.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "scenes/feasibility.h"
#include "scenes/scene_loader.h"

namespace anticipate::scenes {
namespace {

class EveryFamily : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryFamily, DeterministicPerInstanceAndSplitAndValid) {
  const Family& family = FindFamily(GetParam());
  for (Split split : {Split::kTrain, Split::kTest})
    for (int k : {0, 1, 2, 7}) {
      const FamilyInstance a = family.Generate(k, split, {}), b = family.Generate(k, split, {});
      EXPECT_EQ(WriteSceneYaml(a.spec), WriteSceneYaml(b.spec)) << a.Ref();
      EXPECT_EQ(a.drawn, b.drawn);
      EXPECT_EQ(a.route_class, b.route_class);
      EXPECT_NO_THROW(Compile(a.spec, a.Ref())) << a.Ref();
    }
}

TEST_P(EveryFamily, GeneratedFilesLoadBackToTheIdenticalScene) {
  const FamilyInstance instance = FindFamily(GetParam()).Generate(4, Split::kTest, {});
  const std::string text = WriteSceneYaml(instance.spec);
  const SceneSpec back = LoadSceneSpecFromString(text, "generated.yaml");
  EXPECT_EQ(WriteSceneYaml(back), text);
  const auto& a = instance.spec.automaton;
  const auto& b = back.automaton;
  EXPECT_EQ(a.task.initial_state, b.task.initial_state);  // bit for bit
  EXPECT_EQ(a.task.final_set.lo, b.task.final_set.lo);
  EXPECT_EQ(a.task.final_set.hi, b.task.final_set.hi);
  for (std::size_t z = 0; z < a.locations.size(); ++z) EXPECT_EQ(a.locations[z].B, b.locations[z].B);
  for (std::size_t t = 0; t < a.transitions.size(); ++t)
    for (std::size_t c = 0; c < a.transitions[t].guard_constraints.size(); ++c) {
      EXPECT_EQ(a.transitions[t].guard_constraints[c].lo, b.transitions[t].guard_constraints[c].lo);
      EXPECT_EQ(a.transitions[t].guard_constraints[c].hi, b.transitions[t].guard_constraints[c].hi);
    }
  for (std::size_t i = 0; i < instance.spec.world.bodies.size(); ++i) {
    EXPECT_EQ(instance.spec.world.bodies[i].mass, back.world.bodies[i].mass);
    EXPECT_EQ(instance.spec.world.bodies[i].position, back.world.bodies[i].position);
  }
}

TEST_P(EveryFamily, TrainAndTestShareNoInstanceAndEveryClassOccursInBoth) {
  const Family& family = FindFamily(GetParam());
  std::set<std::vector<std::pair<std::string, double>>> train, test;
  std::set<std::string> train_classes, test_classes;
  for (int k = 0; k < 30; ++k) {
    const auto a = family.Generate(k, Split::kTrain, {});
    const auto b = family.Generate(k, Split::kTest, {});
    train.insert(a.drawn);
    test.insert(b.drawn);
    train_classes.insert(a.route_class);
    test_classes.insert(b.route_class);
  }
  EXPECT_EQ(train.size(), 30u);  // no two instances of a split alike
  for (const auto& d : train) EXPECT_EQ(test.count(d), 0u);
  std::set<std::string> classes;
  for (const auto& c : family.route_classes()) classes.insert(c.name);
  EXPECT_EQ(train_classes, classes);
  EXPECT_EQ(test_classes, classes);
}

INSTANTIATE_TEST_SUITE_P(Registry, EveryFamily, ::testing::ValuesIn([] {
                           std::vector<std::string> names;
                           for (const auto& f : Families()) names.push_back(f->name());
                           return names;
                         }()),
                         [](const auto& info) { return info.param; });

// Hand-worked examples: what the model check must say for one instance per class.
ModelFeasibility CheckOf(const SceneSpec& spec) {
  const auto scene = Compile(spec, "example");
  return CheckFeasibility(*scene, scene->Config("default"));
}

SceneSpec Relocation(double l0, double r0, double a0, double r1, double a1) {
  SceneSpec spec = FindFamily("relocate2dof").Generate(0, Split::kTrain, {}).spec;
  auto& task = spec.automaton.task;
  task.initial_state << l0, 0, r0, a0;
  task.final_set.lo << r1 - 0.01, -0.02, r1 - 0.01, a1 - 0.02;
  task.final_set.hi << r1 + 0.01, 0.02, r1 + 0.01, a1 + 0.02;
  return spec;
}

TEST(RelocateFeasibility, EachClassHasItsRouteAndOnlyRoutesThatCanDoIt) {
  // On the axis: grab in z1 first (the paper's route is the shortest feasible one).
  const ModelFeasibility axis = CheckOf(Relocation(0.5, 1.0, 0.0, 0.8, 1.0));
  ASSERT_TRUE(axis.feasible) << axis.summary;
  EXPECT_EQ(axis.routes.front(), "s0 s12 s23 s34 sF");
  // Same radius: rotate to the ball, grab while rotating, rotate on, release.
  const ModelFeasibility rotate = CheckOf(Relocation(0.5, 0.9, 1.0, 0.9, -0.5));
  ASSERT_TRUE(rotate.feasible) << rotate.summary;
  EXPECT_EQ(rotate.routes.front(), "s0 s14 s43 s34 sF");
  // Another radius off the axis: the six-subtask route is the shortest; the five-subtask
  // one through s43 s34 cannot change the ball's radius (z3 and z4 only rotate).
  const ModelFeasibility carry = CheckOf(Relocation(0.5, 0.9, 1.0, 0.7, -0.5));
  ASSERT_TRUE(carry.feasible) << carry.summary;
  EXPECT_EQ(carry.routes.front(), "s0 s14 s43 s32 s23 s34 sF");
  for (const auto& r : carry.routes) EXPECT_NE(r, "s0 s14 s43 s34 sF");
  // A goal outside the reach of the prismatic joint (l <= 1.2) is infeasible, and says why.
  SceneSpec far = Relocation(0.5, 0.9, 1.0, 0.7, -0.5);
  far.automaton.task.final_set.lo[2] = 1.25;  // l_B in [1.25, 1.3]: the invariant is [0.5, 1.2]
  far.automaton.task.final_set.hi[2] = 1.3;
  far.automaton.task.final_set.lo[0] = 0.5;
  far.automaton.task.final_set.hi[0] = 1.2;
  far.automaton.locations[3].invariant.hi[2] = 1.3;  // keep the final set inside z4's box
  const ModelFeasibility none = CheckOf(far);
  EXPECT_FALSE(none.feasible);
  EXPECT_NE(none.summary.find("infeasible in the model"), std::string::npos) << none.summary;
}

TEST(CarriageFeasibility, ForwardAndBackwardCarriesAreFeasibleAndAGrabOutsideTheRailIsNot) {
  for (int k : {0, 1}) {  // forward, backward
    const FamilyInstance instance = FindFamily("carriage1dof").Generate(k, Split::kTest, {});
    const ModelFeasibility check = CheckOf(instance.spec);
    ASSERT_TRUE(check.feasible) << instance.Ref() << ": " << check.summary;
    EXPECT_EQ(check.routes.front(), "s0 s12 s21 sF");  // s0 sF cannot move the ball
  }
  // A ball the carriage cannot get to within a subtask's 10 s: force 1 N against 1000 kg.
  FamilyInstance heavy = FindFamily("carriage1dof").Generate(0, Split::kTest, {});
  for (auto& z : heavy.spec.automaton.locations) z.B(1, 0) = 1e-3;
  const ModelFeasibility check = CheckOf(heavy.spec);
  EXPECT_FALSE(check.feasible) << check.summary;
}

TEST(FamilyRefs, ParseAndReject) {
  const FamilyRef a = ParseFamilyRef("relocate2dof:test:12");
  EXPECT_EQ(a.family, "relocate2dof");
  EXPECT_EQ(a.split, Split::kTest);
  EXPECT_EQ(a.index, 12);
  EXPECT_EQ(ParseFamilyRef("carriage1dof:3").split, Split::kTrain);
  EXPECT_EQ(ParseFamilyRef("chain(size=16):test:0").options.at("size"), 16.0);
  EXPECT_TRUE(IsFamilyRef("chain:1"));
  EXPECT_FALSE(IsFamilyRef("scenes/paper_arm2dof.yaml"));
  EXPECT_THROW(ParseFamilyRef("relocate2dof:valid:1"), std::invalid_argument);
  EXPECT_THROW(ParseFamilyRef("relocate2dof:test:-1"), std::invalid_argument);
  EXPECT_THROW(ParseFamilyRef("relocate2dof:test:1x"), std::invalid_argument);
  EXPECT_THROW(ParseFamilyRef("chain(sides=3):1"), std::invalid_argument);
  EXPECT_THROW(ParseFamilyRef("nosuch:1"), std::invalid_argument);
  EXPECT_THROW(Generate(ParseFamilyRef("chain(size=1):0")), std::invalid_argument);
  EXPECT_NE(InstanceSeed("relocate2dof", Split::kTrain, 3), InstanceSeed("relocate2dof", Split::kTest, 3));
}

TEST(Physics2dof, TheDrivesGainIsDrawnOrFixedByTheOptionAndNothingElseChanges) {
  const FamilyInstance plain = Generate(ParseFamilyRef("physics2dof:test:3"));
  const FamilyInstance fast = Generate(ParseFamilyRef("physics2dof(motor_gain=2):test:3"));
  const FamilyInstance exact = Generate(ParseFamilyRef("physics2dof(motor_gain=1):test:3"));
  const double drawn = plain.spec.world.joints[0].motor.gain;
  EXPECT_GE(drawn, 0.5);
  EXPECT_LE(drawn, 3.0);
  EXPECT_NE(drawn, 1.0);
  for (const auto& j : plain.spec.world.joints) EXPECT_EQ(j.motor.gain, drawn);
  for (const auto& j : fast.spec.world.joints) EXPECT_EQ(j.motor.gain, 2.0);
  for (const auto& j : exact.spec.world.joints) EXPECT_EQ(j.motor.gain, 1.0);
  ASSERT_EQ(plain.drawn.size(), fast.drawn.size());
  for (std::size_t k = 0; k < plain.drawn.size(); ++k) {
    EXPECT_EQ(plain.drawn[k].first, fast.drawn[k].first);
    if (plain.drawn[k].first != "motor_gain") {
      EXPECT_EQ(plain.drawn[k].second, fast.drawn[k].second) << k;
    }
  }
  // Over the test split the draw spans its range: some drives slower, some faster.
  int slower = 0, faster = 0;
  for (int k = 0; k < 50; ++k) {
    const double g = Generate(ParseFamilyRef("physics2dof:test:" + std::to_string(k))).spec.world.joints[0].motor.gain;
    EXPECT_GE(g, 0.5);
    EXPECT_LE(g, 3.0);
    slower += g < 1;
    faster += g > 1.5;
  }
  EXPECT_GT(slower, 5);
  EXPECT_GT(faster, 10);
  EXPECT_EQ(fast.spec.name, "physics2dof_gain2_test_3");
  EXPECT_EQ(plain.spec.name, "physics2dof_test_3");
  // The gain survives a scene file, and the model is the paper's either way.
  const SceneSpec back = LoadSceneSpecFromString(WriteSceneYaml(fast.spec), "fast.yaml");
  for (const auto& j : back.world.joints) EXPECT_EQ(j.motor.gain, 2.0);
  EXPECT_EQ(WriteSceneYaml(exact.spec).find("gain:"), std::string::npos);
  for (std::size_t z = 0; z < plain.spec.automaton.locations.size(); ++z)
    EXPECT_EQ(plain.spec.automaton.locations[z].B, fast.spec.automaton.locations[z].B);
  for (const char* bad : {"physics2dof(motor_gain=-1):0", "physics2dof(motor_gain=101):0", "physics2dof(gain=2):0"})
    EXPECT_THROW(Generate(ParseFamilyRef(bad)), std::invalid_argument) << bad;
}

}  // namespace
}  // namespace anticipate::scenes
