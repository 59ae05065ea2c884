// The arm3dof family (scenes/family_arm3dof.cpp, scenes/arm3dof.yaml): generation,
// validation, round trip, the model check per route class, the wall in the model and
// in the physics, and the crosscheck of the new robot on both backends.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "learning/route_feasibility.h"
#include "learning/sequence_lp.h"
#include "scenes/families.h"
#include "scenes/feasibility.h"
#include "scenes/scene.h"
#include "scenes/scene_loader.h"
#include "scenes/validate.h"
#include "sim/crosscheck.h"
#include "sim/plants.h"

namespace anticipate::scenes {
namespace {

using sim::Vector;

const Family& Arm3dof() { return FindFamily("arm3dof"); }

std::shared_ptr<const Scene> Instance(int k, Split split = Split::kTest) {
  return Compile(Arm3dof().Generate(k, split, {}).spec, "arm3dof:" + std::to_string(k));
}

double Drawn(const FamilyInstance& inst, const std::string& name) {
  for (const auto& [n, v] : inst.drawn)
    if (n == name) return v;
  ADD_FAILURE() << "no drawn parameter " << name;
  return 0;
}

int Location(const Scene& scene, const std::string& name) {
  for (std::size_t z = 0; z < scene.automaton.locations.size(); ++z)
    if (scene.automaton.locations[z].name == name) return static_cast<int>(z);
  ADD_FAILURE() << "no location " << name;
  return -1;
}

// The SGA state sequence named by `names` ("s0 ... sF").
std::vector<int> Sequence(const Scene& scene, const std::vector<std::string>& names) {
  std::vector<int> out;
  for (const auto& n : names) {
    out.push_back(scene.sga.FindState(n));
    EXPECT_GE(out.back(), 0) << n;
  }
  return out;
}

learning::SequenceLpResult Plan(const Scene& scene, const std::vector<std::string>& names) {
  learning::SequenceLpOptions options;
  options.horizon = scene.Config("default").trainer.trial_seconds;
  return learning::PlanSequenceLp(scene.automaton, learning::StepsOf(scene.sga, Sequence(scene, names)),
                                  scene.automaton.task.initial_state, options);
}

TEST(FamilyArm3dof, DeterministicPerInstanceAndSplitAndSplitsDiffer) {
  for (int k = 0; k < 8; ++k) {
    const auto a = Arm3dof().Generate(k, Split::kTest, {});
    const auto b = Arm3dof().Generate(k, Split::kTest, {});
    const auto train = Arm3dof().Generate(k, Split::kTrain, {});
    EXPECT_EQ(WriteSceneYaml(a.spec), WriteSceneYaml(b.spec)) << k;
    EXPECT_EQ(a.drawn, b.drawn);
    EXPECT_NE(a.drawn, train.drawn) << k;
    EXPECT_EQ(a.route_class, train.route_class);  // stratified by index in both splits
  }
}

TEST(FamilyArm3dof, InstancesValidateAndRoundTripThroughTheWriter) {
  for (Split split : {Split::kTrain, Split::kTest})
    for (int k = 0; k < 8; ++k) {
      const SceneSpec spec = Arm3dof().Generate(k, split, {}).spec;
      EXPECT_TRUE(Validate(spec).empty()) << k;
      const std::string text = WriteSceneYaml(spec);
      EXPECT_EQ(WriteSceneYaml(LoadSceneSpecFromString(text)), text) << k;
      EXPECT_NO_THROW(Compile(spec, "x"));
    }
  // The shipped file itself loads and keeps its h_B observable (the body z kind).
  const auto shipped = LoadScene(std::string(ANTICIPATE_SOURCE_DIR) + "/scenes/arm3dof.yaml");
  ASSERT_EQ(shipped->world.observables.size(), 6u);
  EXPECT_EQ(shipped->world.observables[5].kind, sim::ObservableSpec::Kind::kBodyZ);
  EXPECT_NE(WriteSceneYaml(shipped->spec).find("quantity: z"), std::string::npos);
}

TEST(FamilyArm3dof, ClassesPlaceStartAndGoalOnTheirSidesOfTheWall) {
  const auto classes = Arm3dof().route_classes();
  ASSERT_EQ(classes.size(), 4u);
  for (int k = 0; k < 40; ++k) {
    const auto inst = Arm3dof().Generate(k, Split::kTest, {});
    EXPECT_EQ(inst.route_class, classes[k % 4].name);
    const bool start_in = Drawn(inst, "r0") < 0.8, goal_in = Drawn(inst, "r1") < 0.8;
    EXPECT_EQ(start_in, k % 4 == 0 || k % 4 == 2) << k;
    EXPECT_EQ(goal_in, k % 4 == 0 || k % 4 == 3) << k;
    for (const char* r : {"r0", "r1"}) {  // never in the wall's band
      const double v = Drawn(inst, r);
      EXPECT_TRUE((v >= 0.55 && v <= 0.72) || (v >= 0.98 && v <= 1.15)) << k << " " << r << " " << v;
    }
    EXPECT_GE(std::abs(Drawn(inst, "a0")), 0.3);
    EXPECT_GE(std::abs(Drawn(inst, "a1")), 0.3);
  }
}

TEST(FamilyArm3dof, ModelCheckFeasiblePerClassAndCrossingsLift) {
  for (int k = 0; k < 8; ++k) {
    const auto scene = Instance(k);
    const ModelFeasibility f = CheckFeasibility(*scene, scene->Config("default"));
    ASSERT_TRUE(f.feasible) << k << ": " << f.summary;
    const bool crosses = k % 4 >= 2;
    for (const auto& route : f.routes)  // every feasible route of a crossing passes over the wall
      EXPECT_EQ(route.find("lin_high") != std::string::npos || !crosses, true) << k << ": " << route;
    if (!crosses) {
      EXPECT_EQ(f.routes.front().find("lift"), std::string::npos) << k << ": " << f.routes.front();
    }
  }
}

// Hand-worked, on a lift_outward instance (ball inside the wall, goal outside): the
// inside class's route (grab, rotate to 0, carry in lin_in, rotate, release) cannot
// bring the ball past l = 0.77, where lin_in ends, so it is infeasible; the route over
// the wall is feasible and lifts to h >= 0.15 before it carries the ball past it.
TEST(FamilyArm3dof, HandWorkedRouteWithoutLiftIsInfeasibleAcrossTheWall) {
  const int k = 2;
  const auto inst = Arm3dof().Generate(k, Split::kTest, {});
  ASSERT_EQ(inst.route_class, "lift_outward");
  const auto scene = Instance(k);
  const auto low = Plan(*scene, {"s0", "sfree_lin-free_rot", "sfree_rot-rot_in", "srot_in-lin_in", "slin_in-rot_in",
                                 "srot_in-free_rot", "sF"});
  EXPECT_FALSE(low.feasible);
  const auto over = Plan(*scene, {"s0", "sfree_lin-free_rot", "sfree_rot-rot_in", "srot_in-lin_in",
                                  "slin_in-lift_in", "slift_in-lin_high", "slin_high-lift_out", "slift_out-lin_out",
                                  "slin_out-rot_out", "srot_out-free_rot", "sF"});
  ASSERT_TRUE(over.feasible) << over.reason;
  ASSERT_EQ(over.subgoals.size(), 10u);
  const Vector& lifted = over.subgoals[4];  // end of lift_in: high enough for lin_high
  EXPECT_GE(lifted[2], 0.15 - 1e-6);
  EXPECT_LE(lifted[0], 0.77 + 1e-6);
  const Vector& carried = over.subgoals[5];  // end of lin_high: past the wall, still lifted
  EXPECT_GE(carried[0], 0.93 - 1e-6);
  EXPECT_GE(carried[2], 0.15 - 1e-6);
  const Vector& goal = over.subgoals.back();  // released at the goal on the table
  EXPECT_NEAR(goal[3], Drawn(inst, "r1"), 0.011);
  EXPECT_NEAR(goal[4], Drawn(inst, "a1"), 0.021);
  EXPECT_LE(goal[2], 0.011);
}

// The wall in the physics: a fixture the carried ball touches. Pushed outward at
// table height the ball stops at the wall; lifted, it passes over.
TEST(FamilyArm3dof, BulletBallHitsTheWallUnlessLifted) {
  const auto scene = LoadScene(std::string(ANTICIPATE_SOURCE_DIR) + "/scenes/arm3dof.yaml");
  Vector u = Vector::Zero(3);
  u[0] = 0.3;
  for (const double h : {0.0, 0.2}) {
    auto plant = sim::MakePlant("bullet", scene->automaton, scene->world);
    Vector x(6);
    x << 0.7, 0, h, 0.7, 0, h + 0.035;
    // lin_in's flow with the ball held, driven past its invariant on purpose.
    plant->SetState(Location(*scene, h == 0 ? "lin_in" : "lin_high"), x);
    EXPECT_NEAR(plant->State()[5], h + 0.035, 1e-6);  // h_B reads the ball's height
    for (int i = 0; i < 120; ++i) plant->Step(u, 1.0 / 120);
    const Vector end = plant->State();
    if (h == 0) {
      EXPECT_LT(end[3], 0.83) << "the ball went through the wall";
      EXPECT_LT(end[0], 0.85) << "the grasp let go: the held ball holds the arm back";
    } else {
      EXPECT_NEAR(end[0], 1.0, 0.02);
      EXPECT_NEAR(end[3], 1.0, 0.02) << "the lifted ball did not follow";
    }
  }
}

TEST(FamilyArm3dof, CrosscheckWithinOneCentimetreOrOneHundredthRadian) {
  const auto scene = Instance(2);
  const auto analytic = sim::MakePlant("analytic", scene->automaton, scene->world);
  const auto bullet = sim::MakePlant("bullet", scene->automaton, scene->world);
  sim::CrosscheckOptions options;
  options.time_step = 1.0 / 120;
  for (std::uint64_t seed : {1, 2, 3}) {
    const auto report = sim::Crosscheck(scene->automaton, *analytic, *bullet, seed, options);
    ASSERT_EQ(report.size(), scene->automaton.locations.size());
    for (const auto& d : report) {
      EXPECT_LE(d.max_divergence, 0.01) << scene->automaton.locations[d.location].name << " seed " << seed
                                        << " variable " << d.worst_variable;
      // lin_in and lin_out span 0.27 m of l: inputs up to 0.5 m/s can reach a face within 0.2 s.
      EXPECT_GT(d.seconds, 0.1) << scene->automaton.locations[d.location].name << " seed " << seed;
    }
  }
}

}  // namespace
}  // namespace anticipate::scenes
