#include "sim/kinematic_tree.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/observables.h"
#include "tests/paper_scenes.h"

namespace anticipate::sim {
namespace {

constexpr double kPi = std::numbers::pi;

const scenes::Scene& Arm2dof() { return testing::CachedArm2dof(); }
const scenes::Scene& Arm1dof() { return testing::CachedArm1dof(); }

using testing::V;

// Body and joint indices of paper_arm2dof.yaml and paper_arm1dof.yaml.
constexpr int kBase = 0, kTurntable = 1, kGripper = 2, kBall = 3;
constexpr int kYaw = 0;
constexpr int kCarriage = 1, kBall1 = 2;

// The smallest difference of two angles, in [0, pi].
double AngleGap(double a, double b) { return std::abs(std::remainder(a - b, 2 * kPi)); }

TEST(KinematicTree, JointsPlaceTheirChildrenParentFirst) {
  const KinematicTree tree(Arm2dof().automaton, Arm2dof().world);
  const double phi = 0.7, l = 0.9;
  const Placement p = tree.Place(0, V({l, phi, 1.1, -0.4}));
  EXPECT_TRUE(p.pose[kBase].isApprox(tree.ZeroPose(kBase)));
  // The turntable turns about the world z axis through the origin.
  EXPECT_LT((p.pose[kTurntable].translation() - Vector3(0.6 * std::cos(phi), 0.6 * std::sin(phi), 0.14)).norm(), 1e-12);
  EXPECT_TRUE(p.pose[kTurntable].linear().isApprox(Eigen::AngleAxisd(phi, Vector3::UnitZ()).toRotationMatrix(), 1e-12));
  // The gripper slides l along the turned x axis, and turns with the turntable.
  EXPECT_LT((p.pose[kGripper].translation() - Vector3(l * std::cos(phi), l * std::sin(phi), 0.07)).norm(), 1e-12);
  EXPECT_TRUE(p.pose[kGripper].linear().isApprox(p.pose[kTurntable].linear(), 1e-12));
  // No velocity observables: everything at rest.
  for (std::size_t b = 0; b < p.pose.size(); ++b) {
    EXPECT_EQ(p.linear[b], Vector3::Zero());
    EXPECT_EQ(p.angular[b], Vector3::Zero());
  }
}

TEST(KinematicTree, ObservedBodiesFollowTheirObservables) {
  const KinematicTree tree(Arm2dof().automaton, Arm2dof().world);
  const Placement p = tree.Place(0, V({0.8, 0.2, 1.05, -2.5}));
  const Vector3 ball = p.pose[kBall].translation();
  EXPECT_NEAR(ball.x(), 1.05 * std::cos(-2.5), 1e-12);
  EXPECT_NEAR(ball.y(), 1.05 * std::sin(-2.5), 1e-12);
  EXPECT_EQ(ball.z(), Arm2dof().world.bodies[kBall].position.z());  // height from the zero pose
}

TEST(KinematicTree, HeldBodiesMoveWithTheGripper) {
  const KinematicTree tree(Arm1dof().automaton, Arm1dof().world);
  ASSERT_EQ(tree.Held(0).size(), 0u);
  ASSERT_EQ(tree.Held(1), std::vector<int>{kBall1});
  const Placement free = tree.Place(0, V({0.5, 0.3, 0.5}));
  EXPECT_NEAR(free.linear[kCarriage].x(), 0.3, 1e-15);
  EXPECT_EQ(free.linear[kBall1], Vector3::Zero());
  const Placement held = tree.Place(1, V({0.5, 0.3, 0.5}));
  EXPECT_EQ(held.linear[kBall1], held.linear[kCarriage]);
  EXPECT_EQ(held.angular[kBall1], held.angular[kCarriage]);
}

TEST(KinematicTree, StateReadsBackOffThePlacement) {
  for (const scenes::Scene* scene : {&Arm2dof(), &Arm1dof()}) {
    const KinematicTree tree(scene->automaton, scene->world);
    Rng rng(3);
    for (int z = 0; z < static_cast<int>(scene->automaton.locations.size()); ++z)
      for (const Vector& x : SampleUniform(scene->automaton.locations[z].InvariantSet(), 20, rng))
        EXPECT_LT((tree.StateOf(tree.Place(z, x)) - x).lpNorm<Eigen::Infinity>(), 1e-12) << scene->name << " z" << z;
  }
}

// The revolute angle reads back over the whole circle (it used to read angle + 2 pi
// below -2 pi / 3, where Eigen's quaternion of the rotation has w < 0).
TEST(KinematicTree, RevoluteAngleAndAzimuthReadBackOverTheWholeCircle) {
  const KinematicTree tree(Arm2dof().automaton, Arm2dof().world);
  const int n = 720;
  for (int k = 0; k <= n; ++k) {
    const double angle = -kPi + 2 * kPi * k / n;
    const Placement p = tree.Place(0, V({0.8, angle, 1.0, angle}));
    const double phi = tree.JointPosition(kYaw, p.pose[kBase], p.pose[kTurntable]);
    const double phi_b = tree.StateOf(p)[3];
    EXPECT_GE(phi, -kPi);
    EXPECT_LE(phi, kPi);
    if (k == 0 || k == n) {  // -pi and pi are one rotation: either reading is right
      EXPECT_LT(AngleGap(phi, angle), 1e-9) << angle;
      EXPECT_LT(AngleGap(phi_b, angle), 1e-9) << angle;
    } else {
      EXPECT_NEAR(phi, angle, 1e-9);
      EXPECT_NEAR(phi_b, angle, 1e-9);
    }
  }
}

TEST(KinematicTree, PoseIsThePlacementsPoses) {
  const KinematicTree tree(Arm2dof().automaton, Arm2dof().world);
  const Vector x = V({0.9, -0.5, 0.9, -0.5});
  const Placement p = tree.Place(2, x);
  const auto poses = tree.Pose(2, x);
  ASSERT_EQ(poses.size(), p.pose.size());
  for (std::size_t b = 0; b < poses.size(); ++b) {
    EXPECT_EQ(poses[b].position, p.pose[b].translation());
    EXPECT_TRUE(poses[b].orientation.toRotationMatrix().isApprox(p.pose[b].linear(), 1e-15));
  }
}

TEST(KinematicTree, KeepsItsOwnCopyOfTheWorld) {
  auto world = std::make_unique<WorldSpec>(Arm2dof().world);
  const KinematicTree tree(Arm2dof().automaton, *world);
  world.reset();
  EXPECT_EQ(tree.Pose(0, V({0.8, 0, 1.1, 0})).size(), 4u);
}

TEST(KinematicTree, WithoutAWorldIsAClearError) {
  try {
    const KinematicTree tree(Arm2dof().automaton, WorldSpec{});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("has no world: section"), std::string::npos) << e.what();
  }
}

TEST(KinematicTree, LocationOutOfRangeThrows) {
  const KinematicTree tree(Arm2dof().automaton, Arm2dof().world);
  EXPECT_THROW(tree.Place(9, V({0.8, 0, 1.1, 0})), std::out_of_range);
}

TEST(ObservableKinds, OneRowPerKindInEnumOrder) {
  const auto kinds = ObservableKinds();
  ASSERT_EQ(kinds.size(), 7u);
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    EXPECT_EQ(static_cast<std::size_t>(kinds[i].kind), i);
    EXPECT_EQ(&KindInfo(kinds[i].kind), &kinds[i]);
    EXPECT_NE(kinds[i].read, nullptr);
    EXPECT_EQ(kinds[i].write_joint != nullptr, kinds[i].of_joint) << kinds[i].quantity;
    EXPECT_EQ(kinds[i].write_body != nullptr, !kinds[i].of_joint) << kinds[i].quantity;
  }
}

TEST(ObservableKinds, BodyKindsWriteWhatTheyRead) {
  struct Probe final : WorldProbe {
    Vector3 p;
    double JointPosition(int) const override { return 0; }
    double JointVelocity(int) const override { return 0; }
    Vector3 BodyPosition(int) const override { return p; }
  } probe;
  probe.p = Vector3(0.3, -0.4, 0.1);
  for (const auto& kind : ObservableKinds()) {
    if (kind.of_joint) continue;
    const double value = kind.kind == ObservableSpec::Kind::kBodyAzimuth ? 2.9 : 0.7;
    const Vector3 before = probe.p;
    kind.write_body(value, probe.p);
    EXPECT_NEAR(kind.read(probe, 0), value, 1e-15) << kind.quantity;
    // The planar kinds keep the height; z (a lifted ball) keeps x and y.
    if (kind.kind == ObservableSpec::Kind::kBodyZ) {
      EXPECT_EQ(probe.p.x(), before.x());
      EXPECT_EQ(probe.p.y(), before.y());
      probe.p.z() = 0.1;
    } else {
      EXPECT_EQ(probe.p.z(), 0.1) << kind.quantity;
    }
  }
}

}  // namespace
}  // namespace anticipate::sim
