// learning/location_models.h: the one measurement of held-row drift and the one owner
// of what a run learned of each location's plant.
#include "learning/location_models.h"

#include <gtest/gtest.h>

#include <cmath>

namespace anticipate::learning {
namespace {

// A turntable (phi) carrying an object (phi_B): the model moves both with u and holds
// phi - phi_B in [-0.05, 0.05]; a second location holds nothing.
sim::HybridAutomaton Turntable() {
  sim::HybridAutomaton ha;
  ha.name = "turntable";
  ha.variables = {{"phi", "rad"}, {"phi_B", "rad"}};
  ha.inputs = {{"u", "rad/s", 1.0}};
  const double pi = 3.141592653589793;
  const sim::Box box{Vector::Constant(2, -pi), Vector::Constant(2, pi)};
  ha.locations = {{"carry", Matrix::Zero(2, 2), (Matrix(2, 1) << 1, 1).finished(), Vector::Zero(2), box,
                   {{(Vector(2) << 1, -1).finished(), -0.05, 0.05}}},
                  {"free", Matrix::Zero(2, 2), (Matrix(2, 1) << 1, 0).finished(), Vector::Zero(2), box, {}}};
  ha.task = {0, Vector::Zero(2), 0, {Vector::Constant(2, -0.1), Vector::Constant(2, 0.1)}};
  sim::Validate(ha);
  return ha;
}

TEST(HeldRowMeter, MeasuresFromTheFirstStateItSeesAndOnlyHeldRows) {
  const auto ha = Turntable();
  HeldRowMeter meter(WatchRows(ha.locations[0]));
  ASSERT_EQ(meter.rows().held, (std::vector<int>{0}));
  EXPECT_FALSE(meter.Started());
  meter.See((Vector(2) << 0.3, 0.29).finished());  // a.x(0) = 0.01: the row starts off-centre
  meter.See((Vector(2) << 0.5, 0.47).finished());  // a.x - a.x(0) = 0.02
  meter.See((Vector(2) << 0.6, 0.595).finished());
  EXPECT_NEAR(meter.ConstraintDrift()[0], 0.02, 1e-12);
  EXPECT_NEAR(meter.Toward()[0], 0.02, 1e-12);
  EXPECT_NEAR(meter.Start()[0], 0.01, 1e-12);
  // With a goal, the coordinates are rows too; phi moves (not held), phi_B is moved too.
  HeldRowMeter with_goal(WatchRows(ha.locations[0], Vector::Zero(2), Vector::Constant(2, 0.01)));
  EXPECT_EQ(with_goal.rows().a.size(), 3u);
  EXPECT_EQ(with_goal.rows().constraints, 1u);
  EXPECT_EQ(with_goal.ConstraintDrift().size(), 1u);
}

TEST(HeldRowMeter, AJumpOfTheObservationIsNoDrift) {
  // The hand's angle wraps from +pi to -pi two steps before the object's: a.x jumps by
  // 2 pi and back. The meter takes both jumps out and sees the trail only.
  const auto ha = Turntable();
  const double pi = 3.141592653589793;
  HeldRowMeter meter(WatchRows(ha.locations[0]));
  double phi = 3.0, trail = 0.0;
  for (int k = 0; k < 40; ++k) {
    trail = std::min(0.03, trail + 0.002);
    double hand = phi + 0.01 * k, object = hand - trail;
    if (hand > pi) hand -= 2 * pi;
    if (object > pi) object -= 2 * pi;
    meter.See((Vector(2) << hand, object).finished());
  }
  EXPECT_NEAR(meter.ConstraintDrift()[0], 0.03 - 0.002, 1e-9);  // the trail since the first state
}

TEST(HeldRowMeter, ADivergedStateMeasuresNothing) {
  const auto ha = Turntable();
  HeldRowMeter meter(WatchRows(ha.locations[0]));
  meter.See(Vector::Zero(2));
  meter.See((Vector(2) << 0.1, 0.09).finished());
  meter.See(Vector::Constant(2, std::nan("")));
  EXPECT_NEAR(meter.ConstraintDrift()[0], 0.01, 1e-12);
}

TEST(LocationModels, KeepsTheSmallestScaleAndTheLargestDriftPerLocation) {
  const auto ha = Turntable();
  LocationModels models(ha);
  EXPECT_EQ(models.InputScale(0), 1.0);
  models.CutInputScale(0, 0.5);
  models.CutInputScale(0, 0.8);  // a refit only ever cuts
  EXPECT_EQ(models.InputScale(0), 0.5);
  EXPECT_EQ(models.InputScale(1), 1.0);
  EXPECT_EQ(models.DriftVersion(), 0);
  EXPECT_TRUE(models.HeldDrift()[0].empty());
  EXPECT_TRUE(models.ObserveDrift(0, {0.02}));
  EXPECT_FALSE(models.ObserveDrift(0, {0.01}));  // smaller: nothing learned
  EXPECT_EQ(models.DriftVersion(), 1);
  EXPECT_TRUE(models.ObserveDrift(0, {0.03}));
  EXPECT_EQ(models.HeldDrift()[0], (std::vector<double>{0.03}));
  EXPECT_EQ(models.DriftVersion(), 2);
  EXPECT_TRUE(models.HeldDrift()[1].empty());
  EXPECT_EQ(&models.Model(1), &ha.locations[1]);
}

}  // namespace
}  // namespace anticipate::learning
