#include "learning/planners.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "tests/paper_scenes.h"

namespace anticipate::learning {
namespace {

TEST(Planners, ShortestPathFollowsTheCheapestEdges) {
  const auto sga = testing::PaperArm2dofSga();
  std::vector<double> costs(sga.edges.size(), 1.0);
  EXPECT_EQ(sga.SequenceNames(ShortestPath(sga, costs)), "s0 s14 sF");
  costs[sga.FindEdge(sga.FindState("s14"), sga.final())] = 10.0;
  EXPECT_EQ(sga.SequenceNames(ShortestPath(sga, costs)), "s0 s12 s23 s34 sF");
  costs[0] = -1.0;
  EXPECT_THROW(ShortestPath(sga, costs), std::invalid_argument);
}

TEST(Planners, DirlCostFallsWithSuccessAndRisesWithFailure) {
  EXPECT_NEAR(ReachCost(0, 0), std::log(2.0), 1e-12);
  EXPECT_LT(ReachCost(5, 5), ReachCost(0, 0));
  EXPECT_GT(ReachCost(0, 5), ReachCost(0, 0));
  EXPECT_GE(ReachCost(100, 100), 0.0);
}

TEST(Planners, RandomSequencesAreSimplePathsToTheGoalAndSeeded) {
  const auto sga = testing::PaperArm2dofSga();
  sim::Rng a(3), b(3);
  std::set<std::string> seen;
  for (int i = 0; i < 50; ++i) {
    const auto seq = RandomSequence(sga, a);
    ASSERT_FALSE(seq.empty());
    EXPECT_EQ(seq, RandomSequence(sga, b));
    EXPECT_EQ(seq.front(), sga.start());
    EXPECT_EQ(seq.back(), sga.final());
    for (std::size_t k = 0; k + 1 < seq.size(); ++k) EXPECT_GE(sga.FindEdge(seq[k], seq[k + 1]), 0);
    seen.insert(sga.SequenceNames(seq));
  }
  EXPECT_GT(seen.size(), 3u);
}

}  // namespace
}  // namespace anticipate::learning
