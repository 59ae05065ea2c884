#include "sim/bullet_plant.h"

#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <numbers>

#include "scenes/scene_loader.h"
#include "sim/analytic_plant.h"
#include "sim/crosscheck.h"

namespace anticipate::sim {
namespace {

const scenes::Scene& Arm2dof() {
  static const scenes::Scene scene = *scenes::LoadScene(std::string(ANTICIPATE_SOURCE_DIR) + "/scenes/paper_arm2dof.yaml");
  return scene;
}
const scenes::Scene& Arm1dof() {
  static const scenes::Scene scene = *scenes::LoadScene(std::string(ANTICIPATE_SOURCE_DIR) + "/scenes/paper_arm1dof.yaml");
  return scene;
}

Vector V(std::initializer_list<double> values) {
  Vector v(values.size());
  int i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

void Drive(Plant& plant, const Vector& u, double seconds, double dt = 1.0 / 120) {
  for (int k = 0; k < std::lround(seconds / dt); ++k) plant.Step(u, dt);
}

constexpr int kBall = 3;  // body index in paper_arm2dof.yaml

TEST(BulletPlant, MotorsTrackCommandedJointVelocities) {
  BulletPlant plant(Arm2dof().automaton, Arm2dof().world);
  plant.SetState(0, V({0.6, 0, 1.1, 0}));
  Drive(plant, V({0.4, 0}), 0.5);  // z1: linear only
  EXPECT_NEAR(plant.State()[0], 0.8, 2e-3);
  EXPECT_NEAR(plant.State()[1], 0.0, 1e-9);
  plant.SetState(3, V({0.8, 0.5, 1.1, 0}));
  Drive(plant, V({0, -0.6}), 0.5);  // z4: rotation only
  EXPECT_NEAR(plant.State()[1], 0.2, 2e-3);
  EXPECT_NEAR(plant.State()[0], 0.8, 2e-3);
}

TEST(BulletPlant, LocationDrivesOnlyTheInputsItsFlowUses) {
  BulletPlant plant(Arm2dof().automaton, Arm2dof().world);
  plant.SetState(0, V({0.8, 0, 1.1, 0}));
  Drive(plant, V({0, 1.0}), 0.5);  // u2 in z1 (linear motion) does nothing
  EXPECT_NEAR(plant.State()[1], 0.0, 1e-9);
}

TEST(BulletPlant, JointLimitsHoldTheInvariant) {
  BulletPlant plant(Arm2dof().automaton, Arm2dof().world);
  plant.SetState(0, V({1.0, 0, 0.6, 0}));
  Drive(plant, V({1.0, 0}), 1.0);
  EXPECT_LE(plant.State()[0], 1.2 + 2e-3);
  EXPECT_GT(plant.State()[0], 1.19);
  Drive(plant, V({-1.0, 0}), 1.5);
  EXPECT_GE(plant.State()[0], 0.5 - 2e-3);
}

TEST(BulletPlant, AttachCarriesTheBallAndDetachLeavesIt) {
  BulletPlant plant(Arm2dof().automaton, Arm2dof().world);
  plant.SetState(0, V({1.1, 0, 1.1, 0}));
  ASSERT_TRUE(plant.Take(0));  // 12: grab
  EXPECT_TRUE(plant.Holding(kBall));
  Drive(plant, V({-0.3, 0}), 1.0);
  Vector x = plant.State();
  EXPECT_NEAR(x[0], 0.8, 3e-3);
  EXPECT_NEAR(x[2], x[0], 1e-3);  // the ball followed the gripper
  ASSERT_TRUE(plant.Take(3));      // 23: rotate with the ball
  Drive(plant, V({0, 0.5}), std::numbers::pi / 3 / 0.5);
  Drive(plant, V({0, 0}), 0.3);
  x = plant.State();
  EXPECT_NEAR(x[1], std::numbers::pi / 3, 5e-3);
  EXPECT_NEAR(x[3], x[1], 5e-3);
  ASSERT_TRUE(plant.Take(5));  // 34: release
  EXPECT_FALSE(plant.Holding(kBall));
  const Vector released = plant.State();
  Drive(plant, V({0, -0.5}), 2.0);  // the arm rotates back; the ball stays
  x = plant.State();
  EXPECT_NEAR(x[1], std::numbers::pi / 3 - 1.0, 5e-3);
  EXPECT_NEAR(x[2], released[2], 2e-3);
  EXPECT_NEAR(x[3], released[3], 2e-3);
  const double resting = Arm2dof().world.table_top + Arm2dof().world.bodies[kBall].size[0];
  EXPECT_NEAR(plant.Poses()[kBall].position.z(), resting, 1e-3);  // on the table
}

TEST(BulletPlant, NoGraspWhereTheGuardDoesNotHold) {
  BulletPlant plant(Arm2dof().automaton, Arm2dof().world);
  plant.SetState(0, V({0.8, 0, 1.1, 0}));
  EXPECT_FALSE(plant.Take(0));
  EXPECT_FALSE(plant.Holding(kBall));
  EXPECT_EQ(plant.Location(), 0);
  EXPECT_FALSE(plant.Take(4));  // 32 does not leave z1
}

TEST(BulletPlant, CarriedBallsMassEntersTheDynamics) {
  BulletPlant plant(Arm1dof().automaton, Arm1dof().world);
  plant.SetState(0, V({0.5, 0, 0.3}));
  Drive(plant, V({0.5}), 0.5);
  EXPECT_NEAR(plant.State()[1], 0.25, 1e-3);  // xdd = u / m_a
  plant.SetState(1, V({0.5, 0.2, 0.5}));
  Drive(plant, V({0.5}), 0.5);
  EXPECT_NEAR(plant.State()[1], 0.2 + 0.25 / 1.5, 1e-3);  // xdd = u / (m_a + m_b)
}

TEST(BulletPlant, SameInputsSameStatesBitForBit) {
  auto run = [] {
    BulletPlant plant(Arm2dof().automaton, Arm2dof().world);
    Rng rng(9);
    std::vector<Vector> states;
    plant.SetState(1, V({1.0, 0, 1.0, 0}));
    for (int k = 0; k < 300; ++k) {
      plant.Step(V({std::uniform_real_distribution<double>(-1, 1)(rng), 0}), 0.01);
      states.push_back(plant.State());
    }
    return states;
  };
  EXPECT_EQ(run(), run());
}

TEST(BulletPlant, WithoutAWorldIsAClearError) {
  const WorldSpec none;
  try {
    BulletPlant plant(Arm2dof().automaton, none);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no world: section"), std::string::npos);
  }
}

TEST(Crosscheck, PaperScenesStayWithinOneCentimetreOrOneHundredthRadian) {
  for (const scenes::Scene* scene : {&Arm2dof(), &Arm1dof()}) {
    AnalyticPlant analytic(scene->automaton);
    BulletPlant bullet(scene->automaton, scene->world);
    CrosscheckOptions options;
    options.time_step = 1.0 / 120;
    for (std::uint64_t seed : {1, 2, 3}) {
      const auto report = Crosscheck(scene->automaton, analytic, bullet, seed, options);
      ASSERT_EQ(report.size(), scene->automaton.locations.size());
      for (const auto& d : report) {
        EXPECT_LE(d.max_divergence, 0.01) << scene->name << " location " << d.location << " seed " << seed;
        EXPECT_GT(d.seconds, 0.2);
      }
    }
  }
}

// The contract every plant keeps, run against both.
using PlantFactory = std::function<std::unique_ptr<Plant>()>;
class PlantContract : public ::testing::TestWithParam<std::pair<const char*, PlantFactory>> {};

TEST_P(PlantContract, SetStateReadsBack) {
  auto plant = GetParam().second();
  for (const Vector& x : {V({0.7, 0.3, 1.0, -0.2}), V({1.1, -1.0, 0.6, 2.0})}) {
    plant->SetState(3, x);
    EXPECT_EQ(plant->Location(), 3);
    EXPECT_LT((plant->State() - x).lpNorm<Eigen::Infinity>(), 1e-9);
  }
}

TEST_P(PlantContract, StepFollowsTheLocationsFlow) {
  auto plant = GetParam().second();
  plant->SetState(1, V({1.0, 0, 1.005, 0}));  // z2: l and l_B move together
  const long before = plant->Steps();
  Drive(*plant, V({-0.5, 0.7}), 0.4);
  EXPECT_EQ(plant->Steps() - before, 48);
  const Vector x = plant->State();
  EXPECT_NEAR(x[0], 0.8, 3e-3);
  EXPECT_NEAR(x[2], 0.805, 3e-3);
  EXPECT_NEAR(x[1], 0.0, 1e-6);
}

TEST_P(PlantContract, InputsAreClampedToTheirLimits) {
  auto plant = GetParam().second();
  plant->SetState(0, V({0.6, 0, 1.1, 0}));
  Drive(*plant, V({5.0, 0}), 0.25);  // |u1| <= 1
  EXPECT_NEAR(plant->State()[0], 0.85, 3e-3);
}

TEST_P(PlantContract, TakeChecksTheGuardAndSwitchesLocation) {
  auto plant = GetParam().second();
  plant->SetState(3, V({0.8, 0.3, 0.8, 0.3}));
  EXPECT_FALSE(plant->Take(6));  // 41 needs phi = 0
  EXPECT_EQ(plant->Location(), 3);
  EXPECT_TRUE(plant->Take(7));   // 43: the gripper is at the ball
  EXPECT_EQ(plant->Location(), 2);
  EXPECT_FALSE(plant->Take(0));  // 12 does not leave z3
}

INSTANTIATE_TEST_SUITE_P(
    BothPlants, PlantContract,
    ::testing::Values(std::make_pair("analytic", PlantFactory([] { return std::make_unique<AnalyticPlant>(Arm2dof().automaton); })),
                      std::make_pair("bullet", PlantFactory([] {
                                       return std::make_unique<BulletPlant>(Arm2dof().automaton, Arm2dof().world);
                                     }))),
    [](const auto& info) { return std::string(info.param.first); });

}  // namespace
}  // namespace anticipate::sim
