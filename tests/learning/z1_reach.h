#pragma once
// TD from zero on z1's reach from l = 0.6 to 1.0 of the paper's 2-DOF arm (analytic):
// the untrained greedy rollout stands still (V = 0 commands nothing), training
// reaches, and the trained greedy rollout reaches. Shared by the tests of what V is
// made of and of how TD changes it.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "learning/subtask_trainer.h"
#include "learning/td_learner.h"
#include "learning/value_function.h"
#include "sim/analytic_plant.h"
#include "tests/paper_scenes.h"

namespace anticipate::testing {

inline void ExpectTdFromZeroReachesZ1(const learning::LearnerConfig& config, std::uint64_t seed,
                                      const std::string& label) {
  using namespace learning;
  const auto& scene = CachedArm2dof();
  sim::AnalyticPlant plant(scene.automaton);
  ValueFunction value(scene.automaton, 0, config, seed);
  const Vector target = V({1.0, 0, 1.1, 0});
  const Vector entry = V({0.6, 0, 1.1, 0});
  value.SetTarget(target);
  const SubtaskGoal goal{target, scene.automaton.locations[0].InvariantSet(),
                         Vector::Constant(4, config.trainer.reach_tolerance)};
  TrialOptions greedy;
  greedy.learn = false;
  greedy.max_seconds = config.trainer.trial_seconds;
  const TrialResult before = RunTrial(plant, value, goal, entry, config, greedy);
  EXPECT_NE(before.end, sim::RolloutEnd::kReached) << label;
  EXPECT_EQ(before.state, entry) << label;
  sim::Rng rng(7);
  SimBudget budget(1e5);
  const TrainingResult trained = TrainSubtask(plant, value, goal, entry, config, rng, budget);
  EXPECT_TRUE(trained.reached) << label << ": " << trained.trials << " trials, ended at l = " << trained.rollout.state[0];
  EXPECT_GT(trained.trials, 0) << label;
  EXPECT_GT(trained.samples, 0) << label;
  EXPECT_EQ(RunTrial(plant, value, goal, entry, config, greedy).end, sim::RolloutEnd::kReached) << label;
}

}  // namespace anticipate::testing
