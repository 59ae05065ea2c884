#include "learning/td_learner.h"

#include <gtest/gtest.h>

#include <numbers>

#include "learning/value_function.h"
#include "sim/analytic_plant.h"

namespace anticipate::learning {
namespace {

// One location: x' = u on [0, 1], |u| <= 0.5.
sim::HybridAutomaton Line() {
  sim::HybridAutomaton ha;
  ha.name = "line";
  ha.variables = {{"x", "m"}};
  ha.inputs = {{"u", "m/s", 0.5}};
  ha.locations = {{"a", Matrix::Zero(1, 1), Matrix::Ones(1, 1), Vector::Zero(1), {Vector::Zero(1), Vector::Ones(1)}, {}}};
  ha.task = {0, Vector::Constant(1, 0.1), 0, {Vector::Constant(1, 0.79), Vector::Constant(1, 0.81)}};
  sim::Validate(ha);
  return ha;
}

SubtaskGoal GoalAt(double x, double tol) {
  return {Vector::Constant(1, x), {{Vector::Zero(1), Vector::Ones(1)}, {}}, Vector::Constant(1, tol)};
}

TEST(ControlLaw, MatchesEq7AndSaturates) {
  const auto ha = Line();
  LearnerConfig config = PaperConfig();
  ValueFunction v(ha, 0, config);
  // With a given gradient g: u = (2/pi) umax atan(B' g / nu).
  for (double g : {-3.0, -0.004, 0.0, 0.001, 0.02, 50.0}) {
    const double u = v.ControlFromGradient(Vector::Constant(1, g))[0];
    EXPECT_NEAR(u, (2 / std::numbers::pi) * 0.5 * std::atan(g / config.nu), 1e-15);
    EXPECT_LT(std::abs(u), 0.5);
  }
  EXPECT_NEAR(v.ControlFromGradient(Vector::Constant(1, 1e9))[0], 0.5, 1e-9);
  EXPECT_NEAR(v.ControlFromGradient(Vector::Constant(1, -1e9))[0], -0.5, 1e-9);
}

TEST(Reward, IsTheQuadraticErrorPlusTheTanIntegral) {
  const auto ha = Line();
  ValueFunction v(ha, 0, PaperConfig());
  v.SetTarget(Vector::Constant(1, 0.8));
  // int_0^u nu tan(pi v / (2 umax)) dv by the midpoint rule.
  const double u = 0.3, nu = 0.01, umax = 0.5;
  double integral = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) integral += nu * std::tan(std::numbers::pi * ((i + 0.5) * u / n) / (2 * umax)) * u / n;
  EXPECT_NEAR(v.Reward(Vector::Constant(1, 0.5), Vector::Constant(1, u)), -0.09 - integral, 1e-9);
}

TEST(TdLearner, UpdateLowersTheTdErrorOnAFixedTrajectory) {
  // x' = 0: whatever the weights, the trajectory stays at x = 0.1, so the TD error
  // before and after learning is measured on the same states.
  auto ha = Line();
  ha.locations[0].B.setZero();
  LearnerConfig config = PaperConfig();
  ValueFunction v(ha, 0, config);
  v.SetTarget(Vector::Constant(1, 0.8));
  sim::AnalyticPlant plant(ha);
  const SubtaskGoal goal = GoalAt(0.8, 0.01);
  TrialOptions evaluate;
  evaluate.learn = false;
  evaluate.max_seconds = 1.0;
  const double before = RunTrial(plant, v, goal, Vector::Constant(1, 0.1), config, evaluate).mean_abs_td;
  TrialOptions learn = evaluate;
  learn.learn = true;
  RunTrial(plant, v, goal, Vector::Constant(1, 0.1), config, learn);
  const double after = RunTrial(plant, v, goal, Vector::Constant(1, 0.1), config, evaluate).mean_abs_td;
  EXPECT_GT(before, 0.0);
  EXPECT_LT(after, 0.5 * before);
  EXPECT_GT(v.weights().norm(), 0.0);
}

class SingleLocation : public ::testing::TestWithParam<bool> {};

TEST_P(SingleLocation, ReachingTaskIsLearned) {
  const auto ha = Line();
  LearnerConfig config = GetParam() ? DefaultConfig() : PaperConfig();
  config.trials = 30;
  config.max_trials = std::max(config.max_trials, config.trials);
  ValueFunction v(ha, 0, config);
  v.SetTarget(Vector::Constant(1, 0.8));
  sim::AnalyticPlant plant(ha);
  sim::Rng rng(3);
  double budget = 1e6;
  const SubtaskGoal goal = GoalAt(0.8, 0.01);
  // Before learning (paper: w = 0) the arm does not move.
  TrialOptions greedy;
  greedy.learn = false;
  if (!GetParam()) {
    EXPECT_NE(RunTrial(plant, v, goal, Vector::Constant(1, 0.1), config, greedy).end, sim::RolloutEnd::kReached);
  }
  const auto result = TrainSubtask(plant, v, goal, Vector::Constant(1, 0.1), config, rng, budget);
  EXPECT_TRUE(result.reached) << ToString(result.rollout.end) << " at " << result.rollout.state[0];
  EXPECT_NEAR(result.rollout.state[0], 0.8, 0.01);
  EXPECT_LT(result.rollout.seconds, 3.0);  // 0.7 m at 0.5 m/s is 1.4 s
}

INSTANTIATE_TEST_SUITE_P(PaperAndDefault, SingleLocation, ::testing::Bool(),
                         [](const auto& info) { return info.param ? "default" : "paper"; });

}  // namespace
}  // namespace anticipate::learning
