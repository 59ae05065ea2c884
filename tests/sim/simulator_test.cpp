#include "sim/simulator.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/analytic_plant.h"

namespace anticipate::sim {
namespace {

// One location, x' = u on [0, 2], a guard at x in [1, 1.5].
HybridAutomaton Line() {
  HybridAutomaton ha;
  ha.variables = {{"x", "m"}};
  ha.inputs = {{"u", "m/s", 1.0}};
  Location a{"a", Matrix::Zero(1, 1), Matrix::Ones(1, 1), Vector::Zero(1), {Vector::Zero(1), Vector::Constant(1, 2.0)}, {}};
  ha.locations = {a, a};
  ha.locations[1].name = "b";
  Transition t;
  t.from = 0;
  t.to = 1;
  t.guard_constraints = {{Vector::Ones(1), 1.0, 1.5}};
  t.reset = {Matrix::Constant(1, 1, 2.0), Vector::Constant(1, -1.0), {}};  // x+ = 2x - 1
  ha.transitions = {t};
  ha.task = {0, Vector::Zero(1), 1, {Vector::Zero(1), Vector::Ones(1)}};
  Validate(ha);
  return ha;
}

TEST(Simulator, EventTimeOfConstantVelocityMatchesExactTime) {
  const HybridAutomaton ha = Line();
  SimulationOptions options;
  options.time_step = 0.03;  // no step lands on the crossing
  options.event_tolerance = 1e-10;
  const auto control = [](double, const Vector&) { return Vector::Constant(1, 0.7); };
  const auto r = Simulate(ha, 0, Vector::Constant(1, 0.1), control, InGuard(ha, 0), 0, options);
  ASSERT_EQ(r.status, SimulationStatus::kTargetReached);
  const double exact = (1.0 - 0.1) / 0.7;
  EXPECT_NEAR(r.time, exact, 1e-9);
  EXPECT_EQ(r.location, 1);
  EXPECT_NEAR(r.state[0], 2 * 1.0 - 1, 1e-8);  // the reset was applied
}

TEST(Simulator, InvariantExitAndTimeOut) {
  const HybridAutomaton ha = Line();
  SimulationOptions options;
  options.max_time = 10;
  const auto back = [](double, const Vector&) { return Vector::Constant(1, -1.0); };
  const auto never = [](const Vector&) { return false; };
  auto r = Simulate(ha, 0, Vector::Constant(1, 0.25), back, never, -1, options);
  EXPECT_EQ(r.status, SimulationStatus::kInvariantLeft);
  EXPECT_NEAR(r.time, 0.25, 1e-8);
  const auto still = [](double, const Vector&) { return Vector::Zero(1); };
  r = Simulate(ha, 0, Vector::Constant(1, 0.25), still, never, -1, options);
  EXPECT_EQ(r.status, SimulationStatus::kTimeOut);
  EXPECT_NEAR(r.time, 10.0, 1e-9);
  EXPECT_EQ(r.steps, 1000);
}

TEST(Simulator, InputsAreClampedToTheirLimits) {
  const HybridAutomaton ha = Line();
  const auto fast = [](double, const Vector&) { return Vector::Constant(1, 5.0); };
  const auto r = Simulate(ha, 0, Vector::Zero(1), fast, InGuard(ha, 0), 0, {});
  EXPECT_NEAR(r.time, 1.0, 1e-8);  // at |u| = 1, not 5
}

TEST(Rk4, FourthOrderConvergenceOnALinearFlow) {
  // x' = A x with a rotation-plus-decay A; exact solution by the matrix exponential.
  Location z{"z", (Matrix(2, 2) << -0.3, 1.0, -1.0, -0.3).finished(), Matrix::Zero(2, 1), Vector::Zero(2), {}, {}};
  const Vector x0 = (Vector(2) << 1.0, 0.0).finished();
  const double T = 2.0;
  const double decay = std::exp(-0.3 * T);
  const Vector exact = (Vector(2) << decay * std::cos(T), -decay * std::sin(T)).finished();
  double previous = 0;
  for (int k = 0; k < 4; ++k) {
    const int steps = 10 << k;
    Vector x = x0;
    for (int i = 0; i < steps; ++i) x = Rk4Step(z, x, Vector::Zero(1), T / steps);
    const double error = (x - exact).norm();
    if (k > 0) {
      EXPECT_NEAR(std::log2(previous / error), 4.0, 0.15) << "steps " << steps;
    }
    previous = error;
  }
}

TEST(AnalyticPlant, StepsTakesGuardedTransitionsOnly) {
  const HybridAutomaton ha = Line();
  AnalyticPlant plant(ha);
  EXPECT_EQ(plant.Location(), 0);
  EXPECT_FALSE(plant.Take(0));  // x = 0 is not in [1, 1.5]
  for (int i = 0; i < 120; ++i) plant.Step(Vector::Constant(1, 3.0), 0.01);  // clamped to 1
  EXPECT_NEAR(plant.State()[0], 1.2, 1e-12);
  EXPECT_EQ(plant.Steps(), 120);
  EXPECT_TRUE(plant.Take(0));
  EXPECT_EQ(plant.Location(), 1);
  EXPECT_NEAR(plant.State()[0], 1.4, 1e-12);
}

}  // namespace
}  // namespace anticipate::sim
