#include "learning/value_store.h"

#include <gtest/gtest.h>

#include "tests/paper_scenes.h"

namespace anticipate::learning {
namespace {

// Two distinct SGA edges into the same state (exist in the paper's 2-DOF SGA).
std::pair<int, int> TwoEdgesIntoOneState(const SubgoalAutomaton& sga) {
  for (std::size_t a = 0; a < sga.edges.size(); ++a)
    for (std::size_t b = a + 1; b < sga.edges.size(); ++b)
      if (sga.edges[a].to == sga.edges[b].to) return {static_cast<int>(a), static_cast<int>(b)};
  return {-1, -1};
}

TEST(ValueStore, MakesOnFirstUseInTheEdgesLocationAndKeepsWeights) {
  const auto scene = testing::PaperArm2dof();
  const auto sga = BuildSubgoalAutomaton(scene.automaton);
  ValueStore store(scene.automaton, sga, scene.Config("default"));
  EXPECT_EQ(store.ValueOf(0), nullptr);
  EXPECT_EQ(store.Size(), 0);
  for (std::size_t e = 0; e < sga.edges.size(); ++e) {
    ValueFunction& v = store.ValueFor(static_cast<int>(e));
    EXPECT_EQ(v.location(), sga.edges[e].location);
    EXPECT_EQ(store.ValueOf(static_cast<int>(e)), &v);
  }
  ValueFunction& v = store.ValueFor(1);
  v.weights().setConstant(0.25);
  EXPECT_EQ(store.ValueFor(1).weights()[0], 0.25);  // the same object, not a fresh one
}

TEST(ValueStore, SharesPerStateUnlessPerEdge) {
  const auto scene = testing::PaperArm2dof();
  const auto sga = BuildSubgoalAutomaton(scene.automaton);
  const auto [a, b] = TwoEdgesIntoOneState(sga);
  ASSERT_GE(a, 0);
  LearnerConfig config = scene.Config("default");
  config.value.per_edge = false;
  ValueStore shared(scene.automaton, sga, config);
  EXPECT_EQ(&shared.ValueFor(a), &shared.ValueFor(b));
  EXPECT_EQ(shared.KeyOf(a), sga.edges[a].to);
  EXPECT_EQ(shared.Size(), 1);
  config.value.per_edge = true;
  ValueStore separate(scene.automaton, sga, config);
  EXPECT_NE(&separate.ValueFor(a), &separate.ValueFor(b));
  EXPECT_EQ(separate.KeyOf(a), a);
  EXPECT_EQ(separate.Size(), 2);
}

}  // namespace
}  // namespace anticipate::learning
