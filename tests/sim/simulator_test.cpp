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

// Rollouts on the analytic plant of Line(), dt = 0.01.
RolloutOptions Options(double max_seconds, std::vector<TrajectoryPoint>* record = nullptr) {
  RolloutOptions options;
  options.time_step = 0.01;
  options.max_seconds = max_seconds;
  options.record = record;
  return options;
}

TEST(Rollout, StopsAtTheFirstStateInTheGoalAndRecordsEveryStep) {
  const HybridAutomaton ha = Line();
  AnalyticPlant plant(ha);
  const Polytope guard = ha.Guard(0);
  std::vector<TrajectoryPoint> record;
  int hooked = 0;
  const auto r = Rollout(
      plant, 0, Vector::Constant(1, 0.1025), ha.locations[0].InvariantSet(), 1,
      [](const Vector&) { return Vector::Constant(1, 0.5); }, [&](const Vector& x) { return guard.Contains(x); },
      [&](const Vector& x, const Vector& u, const Vector& next, bool reached, bool left) {
        EXPECT_NEAR(next[0] - x[0], 0.01 * u[0], 1e-12);
        EXPECT_FALSE(left);
        ++hooked;
        if (reached) {
          EXPECT_GE(next[0], 1.0);
        }
      },
      Options(10, &record));
  EXPECT_EQ(r.end, RolloutEnd::kReached);
  EXPECT_EQ(r.steps, 180);  // 0.1025 + 0.005 k >= 1 first at k = 180
  EXPECT_EQ(hooked, r.steps);
  EXPECT_NEAR(r.seconds, 1.8, 1e-9);
  EXPECT_NEAR(r.state[0], 1.0025, 1e-9);
  ASSERT_EQ(record.size(), static_cast<std::size_t>(r.steps + 1));
  EXPECT_EQ(record.front().x[0], 0.1025);
  EXPECT_EQ(record.front().u[0], 0.5);
  EXPECT_NEAR(record.back().t, 1.8, 1e-9);
  EXPECT_EQ(record.back().u[0], 0.0);
  EXPECT_EQ(plant.Steps(), r.steps);
}

TEST(Rollout, InvariantExitTimeOutAndAStartInTheGoal) {
  const HybridAutomaton ha = Line();
  AnalyticPlant plant(ha);
  const Polytope invariant = ha.locations[0].InvariantSet();
  const auto never = [](const Vector&) { return false; };
  auto r = Rollout(plant, 0, Vector::Constant(1, 0.255), invariant, 1, [](const Vector&) { return Vector::Constant(1, -1.0); },
                   never, Options(10));
  EXPECT_EQ(r.end, RolloutEnd::kLeftInvariant);
  EXPECT_EQ(r.steps, 26);  // 0.255 - 0.01 k < 0 first at k = 26
  r = Rollout(plant, 0, Vector::Constant(1, 0.25), invariant, 1, [](const Vector&) { return Vector::Zero(1); }, never,
              Options(10));
  EXPECT_EQ(r.end, RolloutEnd::kTimeOut);
  EXPECT_EQ(r.steps, 1000);
  EXPECT_NEAR(r.seconds, 10.0, 1e-9);
  std::vector<TrajectoryPoint> record;
  r = Rollout(plant, 0, Vector::Constant(1, 0.25), invariant, 1, [](const Vector&) { return Vector::Zero(1); },
              [](const Vector&) { return true; }, Options(10, &record));
  EXPECT_EQ(r.end, RolloutEnd::kReached);
  EXPECT_EQ(r.steps, 0);
  EXPECT_TRUE(record.empty());
  EXPECT_STREQ(ToString(RolloutEnd::kReached), "reached");
  EXPECT_STREQ(ToString(RolloutEnd::kLeftInvariant), "left invariant");
  EXPECT_STREQ(ToString(RolloutEnd::kTimeOut), "time out");
}

TEST(Rollout, InputsAreClampedToTheirLimitsByThePlant) {
  const HybridAutomaton ha = Line();
  AnalyticPlant plant(ha);
  const Polytope guard = ha.Guard(0);
  const auto r = Rollout(plant, 0, Vector::Zero(1), ha.locations[0].InvariantSet(), 1,
                         [](const Vector&) { return Vector::Constant(1, 5.0); },
                         [&](const Vector& x) { return guard.Contains(x); }, Options(10));
  EXPECT_NEAR(r.seconds, 1.0, 1e-9);  // at |u| = 1, not 5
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

// A plant whose state turns NaN from its `bad`-th step on (a diverged physics world).
class NanAfter : public Plant {
 public:
  NanAfter(const HybridAutomaton& ha, long bad) : inner_(ha), bad_(bad) {}
  void SetState(int location, const Vector& x) override { inner_.SetState(location, x); }
  void Step(const Vector& u, double dt) override { inner_.Step(u, dt); }
  Vector State() const override {
    Vector x = inner_.State();
    if (inner_.Steps() >= bad_) x[0] = std::nan("");
    return x;
  }
  int Location() const override { return inner_.Location(); }
  bool Take(int transition) override { return inner_.Take(transition); }
  long Steps() const override { return inner_.Steps(); }

 private:
  AnalyticPlant inner_;
  long bad_;
};

TEST(Rollout, ANonFiniteStateEndsItBeforeThatStateIsRecordedOrLearnedFrom) {
  const HybridAutomaton ha = Line();
  NanAfter plant(ha, 7);
  std::vector<TrajectoryPoint> record;
  int hooked = 0;
  const auto r = Rollout(
      plant, 0, Vector::Constant(1, 0.1), ha.locations[0].InvariantSet(), 1,
      [](const Vector&) { return Vector::Constant(1, 0.5); }, [](const Vector&) { return false; },
      [&](const Vector& x, const Vector&, const Vector& next, bool, bool) {
        EXPECT_TRUE(x.allFinite() && next.allFinite());
        ++hooked;
      },
      Options(10, &record));
  EXPECT_EQ(r.end, RolloutEnd::kNonFinite);
  EXPECT_STREQ(ToString(r.end), "non-finite state");
  EXPECT_EQ(r.steps, 7);
  EXPECT_EQ(hooked, 6);  // the 7th step's state is not handed to the learner
  EXPECT_TRUE(r.state.allFinite());
  EXPECT_NEAR(r.state[0], 0.1 + 6 * 0.005, 1e-12);  // the last finite state
  ASSERT_EQ(record.size(), 8u);  // the 7 states before each step, and the last finite one
  for (const auto& p : record) EXPECT_TRUE(p.x.allFinite());
}

}  // namespace
}  // namespace anticipate::sim
