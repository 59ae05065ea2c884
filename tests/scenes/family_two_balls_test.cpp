#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "learning/route_feasibility.h"
#include "scenes/families.h"
#include "scenes/feasibility.h"
#include "scenes/scene.h"
#include "scenes/scene_loader.h"
#include "scenes/validate.h"
#include "sim/kinematic_tree.h"
#include "tests/paper_scenes.h"

namespace anticipate::scenes {
namespace {

const Family& TwoBalls() { return FindFamily("two_balls2dof"); }
FamilyInstance Instance(int k, Split split) { return TwoBalls().Generate(k, split, {}); }

// Which ball an SGA state releases: 'A' (s34_*), 'B' (s64_*), 0 otherwise.
char Releases(const std::string& state) {
  if (state.rfind("s34_", 0) == 0) return 'A';
  if (state.rfind("s64_", 0) == 0) return 'B';
  return 0;
}

std::vector<std::string> Words(const std::string& route) {
  std::vector<std::string> out;
  std::istringstream in(route);
  for (std::string s; in >> s;) out.push_back(s);
  return out;
}

TEST(TwoBalls2dof, DeterministicPerInstanceAndSplit) {
  for (int k = 0; k < 8; ++k)
    for (Split split : {Split::kTrain, Split::kTest}) {
      const FamilyInstance a = Instance(k, split), b = Instance(k, split);
      EXPECT_EQ(WriteSceneYaml(a.spec), WriteSceneYaml(b.spec)) << a.Ref();
      EXPECT_EQ(a.drawn, b.drawn) << a.Ref();
      EXPECT_EQ(a.route_class, TwoBalls().route_classes()[k % 4].name) << a.Ref();
    }
}

TEST(TwoBalls2dof, SpecsValidateCompileAndRoundTrip) {
  for (int k = 0; k < 12; ++k)
    for (Split split : {Split::kTrain, Split::kTest}) {
      const FamilyInstance inst = Instance(k, split);
      EXPECT_TRUE(Validate(inst.spec).empty()) << inst.Ref();
      const auto scene = Compile(inst.spec, inst.Ref());
      EXPECT_EQ(scene->automaton.StateDimension(), 6);
      // The balls lie where the task says they start.
      const auto& x0 = inst.spec.automaton.task.initial_state;
      const auto& a = scene->world.bodies[scene->world.FindBody("ball_a")].position;
      const auto& b = scene->world.bodies[scene->world.FindBody("ball_b")].position;
      EXPECT_NEAR(std::hypot(a.x(), a.y()), x0[2], 1e-9);
      EXPECT_NEAR(std::atan2(a.y(), a.x()), x0[3], 1e-9);
      EXPECT_NEAR(std::hypot(b.x(), b.y()), x0[4], 1e-9);
      EXPECT_NEAR(std::atan2(b.y(), b.x()), x0[5], 1e-9);
      // write, load, write: the same text
      const std::string text = WriteSceneYaml(inst.spec);
      EXPECT_EQ(WriteSceneYaml(LoadSceneSpecFromString(text, inst.Ref())), text) << inst.Ref();
    }
}

TEST(TwoBalls2dof, TrainAndTestShareNoInstance) {
  std::set<std::vector<double>> train;
  for (int k = 0; k < 40; ++k) {
    const auto& x = Instance(k, Split::kTrain).spec.automaton.task.initial_state;
    train.insert(std::vector<double>(x.data(), x.data() + x.size()));
  }
  for (int k = 0; k < 40; ++k) {
    const auto& x = Instance(k, Split::kTest).spec.automaton.task.initial_state;
    EXPECT_EQ(train.count(std::vector<double>(x.data(), x.data() + x.size())), 0u) << k;
  }
}

TEST(TwoBalls2dof, ParallelReleasePiecesHaveTheirOwnSgaStates) {
  const auto scene = LoadScene(testing::ScenePath("two_balls2dof.yaml"));
  std::set<std::string> names;
  for (const auto& s : scene->sga.states) names.insert(s.name);
  EXPECT_EQ(names.size(), scene->sga.states.size());  // unique
  EXPECT_EQ(scene->sga.states.size(), scene->automaton.transitions.size() + 2);
  for (const char* n : {"s14_1", "s14_2", "s23", "s32", "s34_1", "s34_4", "s41", "s43", "s46", "s56", "s65", "s64_1",
                        "s64_4"})
    EXPECT_EQ(names.count(n), 1u) << n;
  EXPECT_EQ(names.count("s34"), 0u);  // a repeated label is numbered in every copy
  // The kinematic tree holds each ball in its two with-ball locations, one at a time.
  const sim::KinematicTree tree(scene->automaton, scene->world);
  const int a = scene->world.FindBody("ball_a"), b = scene->world.FindBody("ball_b");
  const std::map<std::string, std::vector<int>> held = {{"z1", {}},  {"z2", {a}}, {"z3", {a}},
                                                        {"z4", {}},  {"z5", {b}}, {"z6", {b}}};
  for (int z = 0; z < static_cast<int>(scene->automaton.locations.size()); ++z)
    EXPECT_EQ(tree.Held(z), held.at(scene->automaton.locations[z].name)) << scene->automaton.locations[z].name;
}

TEST(TwoBalls2dof, EveryClassIsFeasibleInTheModel) {
  for (int k = 0; k < 4; ++k) {  // one per class (k mod 4); each check is about 1 s
    const FamilyInstance inst = Instance(k, Split::kTest);
    const auto scene = Compile(inst.spec, inst.Ref());
    const ModelFeasibility f = CheckFeasibility(*scene, scene->Config("default"));
    EXPECT_TRUE(f.feasible) << inst.Ref() << " " << inst.route_class << ": " << f.summary;
  }
}

// In b_first the blocked ball is A, in a_first B: every feasible route releases the
// blocking ball before it gives the blocked one its last release.
TEST(TwoBalls2dof, OrderedInstancesMoveTheBlockingBallFirst) {
  for (int k : {2, 3}) {
    const FamilyInstance inst = Instance(k, Split::kTest);
    const char blocked = inst.route_class == "b_first" ? 'A' : 'B';
    ASSERT_TRUE(inst.route_class == "b_first" || inst.route_class == "a_first") << inst.route_class;
    const auto scene = Compile(inst.spec, inst.Ref());
    const ModelFeasibility f = CheckFeasibility(*scene, scene->Config("default"));
    ASSERT_TRUE(f.feasible) << f.summary;
    for (const std::string& route : f.routes) {
      int first_blocking = -1, last_blocked = -1, i = 0;
      for (const std::string& s : Words(route)) {
        const char r = Releases(s);
        if (r == blocked) last_blocked = i;
        if (r != 0 && r != blocked && first_blocking < 0) first_blocking = i;
        ++i;
      }
      ASSERT_GE(first_blocking, 0) << route;
      EXPECT_LT(first_blocking, last_blocked) << inst.Ref() << ": " << route;
    }
  }
}

// Worked by hand: A at (0.8, 0.5) goes to (0.8, -1), where B lies; B goes to (0.8, 1.5);
// the arm starts at (0.8, 0), so nothing needs z1 and the second switch. Rotating only,
// B first: rotate to -1, grab B, rotate to 1.5, release (phi_B - phi_A = 1 >= 0.1: piece
// 3, "lo"), rotate to 0.5, grab A, rotate to -1, release (phi_A - phi_B = -2.5 <= -0.1:
// piece 4, "hi"), rotate to 0. A first releases A at (0.8, -1) with B still there:
// l_A - l_B = 0 and phi_A - phi_B = 0 meet none of the four pieces.
std::shared_ptr<const Scene> HandWorked() {
  SceneSpec spec = LoadScene(testing::ScenePath("two_balls2dof.yaml"))->spec;
  auto& task = spec.automaton.task;
  task.initial_state << 0.8, 0, 0.8, 0.5, 0.8, -1.0;  // (l, phi, l_A, phi_A, l_B, phi_B)
  task.final_set.lo << 0.5, -0.02, 0.79, -1.02, 0.79, 1.48;
  task.final_set.hi << 1.2, 0.02, 0.81, -0.98, 0.81, 1.52;
  return Compile(spec, "hand");
}

TEST(TwoBalls2dof, HandWorkedOrderedExample) {
  const auto scene = HandWorked();
  const auto& task = scene->automaton.task;
  const auto& sga = scene->sga;
  learning::SequenceLpOptions options;
  options.horizon = scene->Config("default").trainer.trial_seconds;
  auto feasible = [&](const std::string& route) {
    std::vector<int> seq;
    for (const std::string& s : Words(route)) {
      seq.push_back(sga.FindState(s));
      EXPECT_GE(seq.back(), 0) << s;
    }
    const auto steps = learning::StepsOf(sga, seq);
    EXPECT_EQ(steps.size() + 1, seq.size()) << route;
    return learning::PlanSequenceLp(scene->automaton, steps, task.initial_state, options).feasible;
  };
  EXPECT_TRUE(feasible("s0 s14_1 s46 s64_3 s43 s34_4 sF"));
  EXPECT_FALSE(feasible("s0 s14_1 s46 s64_4 s43 s34_4 sF"));  // B would have to end below A's angle
  EXPECT_FALSE(feasible("s0 s14_1 s46 s64_3 s43 s34_3 sF"));  // A would have to end above B's angle
  for (int a = 1; a <= 4; ++a)
    for (int b = 1; b <= 4; ++b) {
      const std::string wrong =
          "s0 s14_1 s43 s34_" + std::to_string(a) + " s46 s64_" + std::to_string(b) + " sF";
      EXPECT_FALSE(feasible(wrong)) << wrong;
    }
  // And the model check finds the B-first route among its shortest feasible ones.
  const ModelFeasibility f = CheckFeasibility(*scene, scene->Config("default"));
  ASSERT_TRUE(f.feasible) << f.summary;
  EXPECT_EQ(f.routes.front(), "s0 s14_1 s46 s64_3 s43 s34_4 sF") << f.summary;
}

// With more simple routes than the check may take, the ones it takes are the shortest.
TEST(TwoBalls2dof, TruncatedRouteCheckKeepsTheShortest) {
  const auto scene = HandWorked();  // 132 routes of up to 7 states, 1124 in all
  learning::SequenceLpOptions options;
  const auto few = learning::CheckRoutes(scene->automaton, scene->sga, options, 140);
  EXPECT_TRUE(few.truncated);
  EXPECT_EQ(few.routes_checked, 140);
  const auto all = learning::CheckRoutes(scene->automaton, scene->sga, options, 2000);
  ASSERT_TRUE(all.feasible) << all.blocked_by;
  ASSERT_TRUE(few.feasible) << few.blocked_by;
  EXPECT_EQ(few.feasible_routes.front().sequence, all.feasible_routes.front().sequence);
}

}  // namespace
}  // namespace anticipate::scenes
