#include "sim/bullet_plant.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/analytic_plant.h"
#include "sim/crosscheck.h"
#include "sim/kinematic_tree.h"
#include "sim/plants.h"
#include "scenes/scene_loader.h"
#include "tests/paper_scenes.h"

namespace anticipate::sim {
namespace {

const scenes::Scene& Arm2dof() { return testing::CachedArm2dof(); }
const scenes::Scene& Arm1dof() { return testing::CachedArm1dof(); }

using testing::V;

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

TEST(BulletPlant, AMotorGainScalesTheVelocityACommandGives) {
  // A drive the model does not know: the joint runs at gain x the command.
  WorldSpec world = Arm2dof().world;
  for (auto& j : world.joints) j.motor.gain = 2.0;
  BulletPlant plant(Arm2dof().automaton, world);
  plant.SetState(0, V({0.6, 0, 1.1, 0}));
  Drive(plant, V({0.2, 0}), 0.5);  // the model says 0.1 m; the drive makes it 0.2 m
  EXPECT_NEAR(plant.State()[0], 0.8, 2e-3);
  plant.SetState(3, V({0.8, 0.5, 1.1, 0}));
  Drive(plant, V({0, -0.3}), 0.5);
  EXPECT_NEAR(plant.State()[1], 0.2, 2e-3);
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

TEST(BulletPlant, JointFrictionHoldsBelowItAndSubtractsAboveIt) {
  WorldSpec world = Arm1dof().world;
  world.joints[world.FindJoint("slide")].friction = 0.3;  // N; m_a = 1 kg
  BulletPlant plant(Arm1dof().automaton, world);
  plant.SetState(0, V({0.5, 0, 0.3}));
  Drive(plant, V({0.25}), 0.5);  // below the friction: stiction holds it
  EXPECT_NEAR(plant.State()[0], 0.5, 1e-6);
  EXPECT_NEAR(plant.State()[1], 0.0, 1e-6);
  Drive(plant, V({0.8}), 0.5);  // above: xdd = (u - F_c) / m_a
  EXPECT_NEAR(plant.State()[1], 0.25, 2e-3);
  Drive(plant, V({0.0}), 0.5);  // coasting: F_c brakes it at 0.3 m/s^2
  EXPECT_NEAR(plant.State()[1], 0.1, 2e-3);
  Drive(plant, V({0.0}), 1.0);  // and it stays stopped
  EXPECT_NEAR(plant.State()[1], 0.0, 1e-3);
}

TEST(BulletPlant, RevoluteJointFrictionHoldsBelowItAndSubtractsAboveIt) {
  const auto scene = scenes::LoadScene(testing::ScenePath("tilted1dof.yaml"));  // a torque-driven bar, no tilt
  WorldSpec world = scene->world;
  world.joints[world.FindJoint("turn")].friction = 0.3;  // N m
  BulletPlant plant(scene->automaton, world);
  const double inertia = 1.0 / scene->automaton.locations[0].B(1, 0);
  plant.SetState(0, V({0.2, 0, 0.5}));
  Drive(plant, V({0.25}), 0.5);  // below the friction: the bar stays
  EXPECT_NEAR(plant.State()[0], 0.2, 1e-6);
  EXPECT_NEAR(plant.State()[1], 0.0, 1e-6);
  Drive(plant, V({0.8}), 0.25);  // above: w' = (u - F_c) / I
  EXPECT_NEAR(plant.State()[1], 0.5 / inertia * 0.25, 0.02 * 0.5 / inertia * 0.25);
}

TEST(BulletPlant, ADriveDeadBandSwallowsSmallCommandsAndShortensLargeOnes) {
  WorldSpec world = Arm2dof().world;
  world.joints[world.FindJoint("reach")].motor.deadband = 0.15;  // m/s
  BulletPlant plant(Arm2dof().automaton, world);
  plant.SetState(0, V({0.6, 0, 1.1, 0}));
  Drive(plant, V({0.1, 0}), 0.5);  // inside the band: the joint stays
  EXPECT_NEAR(plant.State()[0], 0.6, 1e-4);
  Drive(plant, V({0.4, 0}), 0.5);  // beyond it: at 0.4 - 0.15 m/s
  EXPECT_NEAR(plant.State()[0], 0.6 + 0.25 * 0.5, 2e-3);
  Drive(plant, V({-0.4, 0}), 0.5);  // symmetric
  EXPECT_NEAR(plant.State()[0], 0.6, 3e-3);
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
    const auto analytic = MakePlant("analytic", scene->automaton, scene->world);
    const auto bullet = MakePlant("bullet", scene->automaton, scene->world);
    CrosscheckOptions options;
    options.time_step = 1.0 / 120;
    for (std::uint64_t seed : {1, 2, 3}) {
      const auto report = Crosscheck(scene->automaton, *analytic, *bullet, seed, options);
      ASSERT_EQ(report.size(), scene->automaton.locations.size());
      for (const auto& d : report) {
        EXPECT_LE(d.max_divergence, 0.01) << scene->name << " location " << d.location << " seed " << seed;
        EXPECT_GT(d.seconds, 0.2);
      }
    }
  }
}

// The angle read off the physics over the whole circle: the turntable's hinge angle
// (it read angle + 2 pi below -2 pi / 3) and the ball's azimuth, free and carried.
TEST(BulletPlant, ArmAngleAndAzimuthReadBackOverTheWholeCircle) {
  BulletPlant plant(Arm2dof().automaton, Arm2dof().world);
  const int n = 360;
  for (int z : {0, 2}) {  // z1: the ball lies free; z3: the gripper holds it
    for (int k = 0; k <= n; ++k) {
      const double angle = -std::numbers::pi + 2 * std::numbers::pi * k / n;
      const Vector x = V({1.0, angle, z == 0 ? 0.7 : 1.0, angle});
      plant.SetState(z, x);
      const Vector back = plant.State();
      for (int d : {1, 3}) {
        EXPECT_GE(back[d], -std::numbers::pi);
        EXPECT_LE(back[d], std::numbers::pi);
        // -pi and pi are one rotation: at the ends either reading is right.
        const double gap = (k == 0 || k == n) ? std::abs(std::remainder(back[d] - angle, 2 * std::numbers::pi))
                                              : std::abs(back[d] - angle);
        EXPECT_LT(gap, 1e-9) << "z" << z + 1 << " variable " << d << " angle " << angle << " read " << back[d];
      }
      EXPECT_LT(std::abs(back[0] - 1.0), 1e-9);
    }
  }
}

TEST(BulletPlant, PosesAreTheKinematicTreesAfterSetState) {
  BulletPlant plant(Arm2dof().automaton, Arm2dof().world);
  const KinematicTree tree(Arm2dof().automaton, Arm2dof().world);
  Rng rng(5);
  for (int z = 0; z < 4; ++z)
    for (const Vector& x : SampleUniform(Arm2dof().automaton.locations[z].InvariantSet(), 10, rng)) {
      plant.SetState(z, x);
      const auto physics = plant.Poses(), kinematic = tree.Pose(z, x);
      for (std::size_t b = 0; b < physics.size(); ++b) {
        EXPECT_LT((physics[b].position - kinematic[b].position).norm(), 1e-12);
        EXPECT_LT(physics[b].orientation.angularDistance(kinematic[b].orientation), 1e-9);
      }
    }
}

TEST(BulletPlant, IsItsOwnPhysicsCapability) {
  BulletPlant plant(Arm2dof().automaton, Arm2dof().world);
  const Plant& as_plant = plant;
  ASSERT_EQ(as_plant.Physics(), static_cast<const PhysicsWorld*>(&plant));
  plant.Step(V({0.1, 0}), 0.05);
  EXPECT_EQ(as_plant.Physics()->PhysicsSteps(), 12);  // 0.05 s at 1/240 s
  EXPECT_NEAR(as_plant.Physics()->PhysicsTime(), 0.05, 1e-12);
  EXPECT_EQ(as_plant.Physics()->Poses().size(), Arm2dof().world.bodies.size());
  AnalyticPlant analytic(Arm2dof().automaton);
  EXPECT_EQ(static_cast<Plant&>(analytic).Physics(), nullptr);
}

}  // namespace
}  // namespace anticipate::sim
