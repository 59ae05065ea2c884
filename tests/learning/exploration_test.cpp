// td.exploration: Doya's low-pass filtered noise inside Eq. 7's saturation, in learning
// trials only, from each trial's own seed.
#include <gtest/gtest.h>

#include <cmath>

#include "learning/subtask_trainer.h"
#include "learning/td_learner.h"
#include "learning/value_function.h"
#include "sim/analytic_plant.h"
#include "tests/paper_scenes.h"

namespace anticipate::learning {
namespace {

using testing::CachedArm2dof;
using testing::V;

struct Observed {
  TrialResult result;
  std::vector<TrajectoryPoint> points;
  Vector weights;
};

// One trial of z1 (the arm's reach) towards l = 1.0 from l = 0.8 on the analytic plant,
// V from zero weights (the paper's preset: no model prior).
Observed Trial(double sigma, bool learn, std::uint64_t seed) {
  const auto& scene = CachedArm2dof();
  LearnerConfig config = scene.Config("paper");
  config.td.exploration.sigma = sigma;
  sim::AnalyticPlant plant(scene.automaton);
  ValueFunction value(scene.automaton, 0, config);
  const Vector target = V({1.0, 0, 1.1, 0});
  value.SetTarget(target);
  const SubtaskGoal goal{target, scene.automaton.locations[0].InvariantSet(), Vector::Constant(4, 0.002)};
  TrialOptions options;
  options.learn = learn;
  options.max_seconds = 2.0;
  options.exploration_seed = seed;
  Observed out;
  options.record = &out.points;
  out.result = RunTrial(plant, value, goal, V({0.8, 0, 1.1, 0}), config, options);
  out.weights = value.weights();
  return out;
}

bool SameInputs(const Observed& a, const Observed& b) {
  if (a.points.size() != b.points.size()) return false;
  for (std::size_t k = 0; k < a.points.size(); ++k)
    if (!(a.points[k].u.array() == b.points[k].u.array()).all()) return false;
  return true;
}

TEST(Exploration, LearningTrialsExploreAndGreedyRolloutsDoNot) {
  const Observed calm = Trial(0.0, true, 11);
  const Observed noisy = Trial(1.0, true, 11);
  EXPECT_FALSE(SameInputs(calm, noisy));
  EXPECT_FALSE((calm.weights.array() == noisy.weights.array()).all());
  // A greedy rollout (learn = false) never explores, whatever sigma says.
  EXPECT_TRUE(SameInputs(Trial(0.0, false, 11), Trial(1.0, false, 11)));
}

TEST(Exploration, TheSameSeedGivesTheSameTrialAndAnotherSeedAnother) {
  const Observed a = Trial(1.0, true, 11);
  EXPECT_TRUE(SameInputs(a, Trial(1.0, true, 11)));
  EXPECT_TRUE((a.weights.array() == Trial(1.0, true, 11).weights.array()).all());
  EXPECT_FALSE(SameInputs(a, Trial(1.0, true, 12)));
}

TEST(Exploration, NoiseStaysInsideTheInputBoundAndIsLowPass) {
  const auto& scene = CachedArm2dof();
  const Vector limits = scene.automaton.InputLimits();
  const Observed noisy = Trial(3.0, true, 5);
  const Observed calm = Trial(0.0, true, 5);
  ASSERT_GT(noisy.points.size(), 20u);
  // Mean |change of u2| per step, the last point (which has no input) left out.
  const auto mean_step = [](const Observed& r) {
    double sum = 0;
    for (std::size_t k = 1; k + 1 < r.points.size(); ++k) sum += std::abs(r.points[k].u[1] - r.points[k - 1].u[1]);
    return sum / static_cast<double>(r.points.size() - 2);
  };
  for (const auto& p : noisy.points)
    for (int i = 0; i < limits.size(); ++i) EXPECT_LE(std::abs(p.u[i]), limits[i]);
  // z1 does not move phi: its input u2 is the noise's alone (B's column is zero, so
  // dV/dx gives it nothing), and it moves, but smoothly: with tau_n = 0.5 s and
  // dt = 0.01 s a step changes n by about sqrt(2 dt / tau_n) = 0.2 of its spread, so
  // the mean step is well under the bound.
  ASSERT_GT(calm.points.size(), 2u);
  EXPECT_EQ(mean_step(calm), 0.0);
  EXPECT_GT(mean_step(noisy), 0.0);
  EXPECT_LT(mean_step(noisy), 0.25 * limits[1]);
}


// td.exploration.alternate: in one batch of a subtask, the 2nd and 4th learning trials
// explore and the 1st and 3rd follow Eq. 7 alone. z1's u2 (phi's drive, which its B
// does not reach) is the noise's alone, so it tells which trials explored.
TEST(Exploration, AlternateExploresEveryOtherLearningTrial) {
  const auto& scene = CachedArm2dof();
  const auto explored = [&](bool alternate) {
    LearnerConfig config = scene.Config("paper");
    config.td.exploration.sigma = 1.0;
    config.td.exploration.alternate = alternate;
    config.trainer.trials = 4;
    config.trainer.max_trials = 4;
    config.trainer.trial_seconds = 1.0;
    config.trainer.random_starts = false;
    config.trainer.early_stopping = false;  // the learning trials are the first recorded
    config.Validate();
    sim::AnalyticPlant plant(scene.automaton);
    ValueFunction value(scene.automaton, 0, config);
    const Vector target = V({1.0, 0, 1.1, 0});
    value.SetTarget(target);
    const SubtaskGoal goal{target, scene.automaton.locations[0].InvariantSet(), Vector::Constant(4, 0.002)};
    std::vector<bool> moved_u2;
    const TrialObserver observe = [&](const std::vector<TrajectoryPoint>& points) {
      bool moved = false;
      for (const TrajectoryPoint& p : points) moved = moved || (p.u.size() > 1 && p.u[1] != 0.0);
      moved_u2.push_back(moved);
    };
    sim::Rng rng(3);
    SimBudget budget(1e4);
    TrainSubtask(plant, value, goal, V({0.8, 0, 1.1, 0}), config, rng, budget, observe);
    moved_u2.resize(4);
    return moved_u2;
  };
  EXPECT_EQ(explored(true), (std::vector<bool>{false, true, false, true}));
  EXPECT_EQ(explored(false), (std::vector<bool>{true, true, true, true}));
}

}  // namespace
}  // namespace anticipate::learning
