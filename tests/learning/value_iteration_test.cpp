#include "learning/value_iteration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "scenes/chain.h"
#include "scenes/scene.h"
#include "tests/paper_scenes.h"

namespace anticipate::learning {
namespace {

TEST(ValueIteration, ReproducesTable1FirstColumn) {
  const auto sga = testing::PaperArm2dofSga();
  const auto r = RunValueIteration(sga, std::vector<double>(sga.edges.size(), -0.1));
  EXPECT_TRUE(r.converged);
  const std::vector<std::pair<const char*, double>> table = {
      {"s0", -0.2}, {"s12", -0.3}, {"s23", -0.2}, {"s34", -0.1}, {"s41", -0.2},
      {"s14", -0.1}, {"s21", -0.2}, {"s32", -0.3}, {"s43", -0.2}, {"sF", 0.0}};
  for (const auto& [name, value] : table) EXPECT_NEAR(r.values[sga.FindState(name)], value, 1e-12) << name;
  EXPECT_EQ(sga.SequenceNames(r.sequence), "s0 s14 sF");
}

TEST(ValueIteration, LowRewardsSteerToTheLongRoute) {
  const auto sga = testing::PaperArm2dofSga();
  std::vector<double> rewards(sga.edges.size(), -0.1);
  rewards[sga.FindEdge(sga.FindState("s14"), sga.final())] = -6.0;  // the ball never moved
  const auto r = RunValueIteration(sga, rewards);
  EXPECT_EQ(sga.SequenceNames(r.sequence), "s0 s12 s23 s34 sF");
  EXPECT_NEAR(r.values[0], -0.4, 1e-12);
}

TEST(ValueIteration, TiesGoToTheFirstListedSuccessor) {
  // s0 -> s12 -> s21 -> s14 -> sF and s0 -> s14 -> sF cost the same if s0 -> s14 is
  // made expensive enough: -0.4 both ways; the first listed successor of s0 (s12) wins.
  const auto sga = testing::PaperArm2dofSga();
  std::vector<double> rewards(sga.edges.size(), -0.1);
  rewards[sga.FindEdge(0, sga.FindState("s14"))] = -0.3;
  rewards[sga.FindEdge(sga.FindState("s34"), sga.final())] = -0.3;
  const auto r = RunValueIteration(sga, rewards);
  EXPECT_NEAR(r.values[0], -0.4, 1e-12);
  EXPECT_EQ(sga.SequenceNames(r.sequence).substr(0, 6), "s0 s12");
}

TEST(ValueIteration, TerminatesOnCyclesAndReportsUnreachableGoal) {
  // A two-state cycle with no way to sF.
  SubgoalAutomaton sga;
  sga.states = {{SgaState::Kind::kStart, "s0", -1, 0}, {SgaState::Kind::kGuard, "a", 0, 0},
                {SgaState::Kind::kFinal, "sF", -1, 1}};
  sga.edges = {{0, 1, 0, 0}, {1, 0, 0, -1}};
  sga.out_edges = {{0}, {1}, {}};
  auto r = RunValueIteration(sga, {-1e-9, -1e-9});
  EXPECT_TRUE(r.sequence.empty());
  EXPECT_TRUE(std::isinf(r.values[0]));
  EXPECT_TRUE(r.converged);
  // Positive rewards around a cycle: bounded sweeps, no hang, no convergence claimed.
  sga.edges.push_back({1, 2, 0, -1});
  sga.out_edges = {{0}, {1, 2}, {}};
  r = RunValueIteration(sga, {1.0, 1.0, -1.0});
  EXPECT_FALSE(r.converged);
  EXPECT_LE(r.sweeps, 4 * 3 + 4);
  EXPECT_THROW(RunValueIteration(sga, {1.0}), std::invalid_argument);
  EXPECT_THROW(RunValueIteration(sga, {NAN, 1.0, 1.0}), std::invalid_argument);
}

TEST(ValueIteration, ComponentsGiveTheFixedPointOfSweepsOverAllStates) {
  // max_sweeps set: all states swept together (Alg. 1); unset: component by component.
  // Same values, policy and sequence, bit for bit, on the cyclic 2-DOF SGA and on a
  // chain's acyclic one (settled in one pass per state: 2 sweeps, the second a check).
  const auto chain = scenes::Compile(scenes::ChainSceneSpec(200), "chain200");
  const SubgoalAutomaton arm = testing::PaperArm2dofSga();
  for (const SubgoalAutomaton* sga : {&arm, &chain->sga}) {
    sim::Rng rng(7);
    std::uniform_real_distribution<double> reward(-2.0, -0.01);
    for (int round = 0; round < 20; ++round) {
      std::vector<double> rewards(sga->edges.size());
      for (double& r : rewards) r = round == 0 ? -0.1 : reward(rng);
      const auto components = RunValueIteration(*sga, rewards);
      ValueIterationOptions all;
      all.max_sweeps = 4 * static_cast<int>(sga->states.size()) + 4;
      const auto swept = RunValueIteration(*sga, rewards, all);
      ASSERT_TRUE(components.converged && swept.converged);
      for (std::size_t s = 0; s < swept.values.size(); ++s) EXPECT_EQ(components.values[s], swept.values[s]);
      EXPECT_EQ(components.policy, swept.policy);
      EXPECT_EQ(components.sequence, swept.sequence);
      if (sga == &chain->sga) {
        EXPECT_EQ(components.sweeps, 2);
      }
    }
  }
}

}  // namespace
}  // namespace anticipate::learning
