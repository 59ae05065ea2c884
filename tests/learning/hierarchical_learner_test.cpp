#include "learning/hierarchical_learner.h"

#include <gtest/gtest.h>

#include <numbers>

#include "tests/paper_scenes.h"
#include "sim/analytic_plant.h"

namespace anticipate::learning {
namespace {

class Arm2dof : public ::testing::TestWithParam<int> {};

TEST_P(Arm2dof, DefaultConfigurationSolvesWithThePapersSequenceAndSubgoals) {
  const auto scene = testing::PaperArm2dof();
  const auto sga = BuildSubgoalAutomaton(scene.automaton);
  sim::AnalyticPlant plant(scene.automaton);
  HierarchicalLearner learner(scene.automaton, sga, scene.Config("default"), GetParam());
  const SolveResult r = learner.Solve(plant);
  ASSERT_TRUE(r.solved) << ToString(r.status);
  EXPECT_EQ(sga.SequenceNames(r.first_sequence), "s0 s14 sF");
  EXPECT_EQ(sga.SequenceNames(r.sequence), "s0 s12 s23 s34 sF");
  const double third = std::numbers::pi / 3;
  // x_s12 at l = 1.1 (the ball); x_s23 about (0.8, 0, 0.8, 0); x_s34 about (0.8, pi/3, 0.8, pi/3).
  const Vector s12 = r.subgoals.at(sga.FindState("s12"));
  const Vector s23 = r.subgoals.at(sga.FindState("s23"));
  const Vector s34 = r.subgoals.at(sga.FindState("s34"));
  EXPECT_NEAR(s12[0], 1.1, 0.01);
  EXPECT_NEAR((s23 - (Vector(4) << 0.8, 0, 0.8, 0).finished()).lpNorm<Eigen::Infinity>(), 0, 0.01);
  EXPECT_NEAR((s34 - (Vector(4) << 0.8, third, 0.8, third).finished()).lpNorm<Eigen::Infinity>(), 0, 0.01);
  EXPECT_TRUE(scene.automaton.task.final_set.Contains(r.final_state));
  EXPECT_EQ(r.final_location, 3);
  EXPECT_LE(r.iterations, scene.Config("default").max_iterations);
}

INSTANTIATE_TEST_SUITE_P(Seeds, Arm2dof, ::testing::Values(1, 2));

TEST(HierarchicalLearner, PaperConfigurationEndsWithAnHonestStatusWithinBudget) {
  const auto scene = testing::PaperArm2dof();
  const auto sga = BuildSubgoalAutomaton(scene.automaton);
  sim::AnalyticPlant plant(scene.automaton);
  LearnerConfig config = scene.Config("paper");
  config.max_iterations = 3;
  HierarchicalLearner learner(scene.automaton, sga, config, 1);
  const SolveResult r = learner.Solve(plant);
  EXPECT_EQ(sga.SequenceNames(r.first_sequence), "s0 s14 sF");
  if (!r.solved) {
    EXPECT_EQ(r.status, SolveStatus::kIterationBudget);
    EXPECT_EQ(r.iterations, 3);
  }
  EXPECT_EQ(r.trace.size(), static_cast<std::size_t>(r.iterations));
}

TEST(HierarchicalLearner, UnreachableGoalIsReportedNotSolved) {
  // The ball cannot be rotated if no transition grabs it: remove 12 and 43.
  auto scene = testing::PaperArm2dof();
  auto& ts = scene.automaton.transitions;
  ts.erase(ts.begin() + 7);  // 43
  ts.erase(ts.begin());      // 12
  const auto sga = BuildSubgoalAutomaton(scene.automaton);
  sim::AnalyticPlant plant(scene.automaton);
  LearnerConfig config = scene.Config("default");
  config.max_iterations = 4;
  HierarchicalLearner learner(scene.automaton, sga, config, 1);
  const SolveResult r = learner.Solve(plant);
  EXPECT_FALSE(r.solved);
  EXPECT_NE(r.status, SolveStatus::kSolved);
  EXPECT_GT(r.final_error, 0.5);
}

TEST(HierarchicalLearner, SameSeedSameTraceDifferentSeedDifferentTrace) {
  const auto scene = testing::PaperArm2dof();
  const auto sga = BuildSubgoalAutomaton(scene.automaton);
  auto run = [&](std::uint64_t seed) {
    sim::AnalyticPlant plant(scene.automaton);
    return HierarchicalLearner(scene.automaton, sga, scene.Config("default"), seed).Solve(plant);
  };
  const SolveResult a = run(3), b = run(3), c = run(4);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (std::size_t i = 0; i < a.trajectory.size(); ++i) {
    EXPECT_EQ(a.trajectory[i].x, b.trajectory[i].x);  // bit for bit
    EXPECT_EQ(a.trajectory[i].u, b.trajectory[i].u);
  }
  EXPECT_EQ(a.sim_steps, b.sim_steps);
  EXPECT_TRUE(a.sim_steps != c.sim_steps || a.final_state != c.final_state);
}

}  // namespace
}  // namespace anticipate::learning
