#include "learning/upper_layer.h"

#include <gtest/gtest.h>

#include <set>

#include "tests/learning/small_automata.h"
#include "tests/paper_scenes.h"

namespace anticipate::learning {
namespace {

// The contract every registered upper layer keeps, on the paper's 2-DOF SGA and on a chain.
struct Case {
  std::string planner;
  std::string automaton;  // "arm2dof" or "chain"
};

SubgoalAutomaton SgaOf(const std::string& name) {
  return name == "chain" ? BuildSubgoalAutomaton(testing::Chain(4)) : testing::PaperArm2dofSga();
}

bool IsPath(const SubgoalAutomaton& sga, const std::vector<int>& seq) {
  if (seq.size() < 2 || seq.front() != sga.start() || seq.back() != sga.final()) return false;
  for (std::size_t k = 0; k + 1 < seq.size(); ++k)
    if (sga.FindEdge(seq[k], seq[k + 1]) < 0) return false;
  return true;
}

class UpperLayerContract : public ::testing::TestWithParam<Case> {};

TEST_P(UpperLayerContract, PlansAPathOfExistingEdgesFromS0ToSF) {
  const SubgoalAutomaton sga = SgaOf(GetParam().automaton);
  auto layer = MakeUpperLayer(GetParam().planner);
  sim::Rng rng(5);
  std::vector<double> rewards(sga.edges.size(), -0.1);
  for (int round = 0; round < 20; ++round) {
    const auto seq = layer->Plan(sga, rewards, rng);
    EXPECT_TRUE(IsPath(sga, seq)) << sga.SequenceNames(seq);
    for (std::size_t k = 0; k + 1 < seq.size(); ++k) layer->Record(sga.FindEdge(seq[k], seq[k + 1]), round % 3 == 0);
    rewards[round % rewards.size()] -= 0.5;
  }
}

TEST_P(UpperLayerContract, IsDeterministicPerSeed) {
  const SubgoalAutomaton sga = SgaOf(GetParam().automaton);
  auto a = MakeUpperLayer(GetParam().planner), b = MakeUpperLayer(GetParam().planner);
  sim::Rng ra(11), rb(11);
  const std::vector<double> rewards(sga.edges.size(), -0.1);
  for (int round = 0; round < 10; ++round) {
    const auto sa = a->Plan(sga, rewards, ra);
    EXPECT_EQ(sa, b->Plan(sga, rewards, rb));
    a->Record(sga.FindEdge(sa[0], sa[1]), false);
    b->Record(sga.FindEdge(sa[0], sa[1]), false);
  }
}

TEST_P(UpperLayerContract, ReturnsNothingWhereSFCannotBeReached) {
  auto ha = testing::Chain(3);
  ha.transitions.pop_back();  // z2 -> z3 gone: the final location is cut off
  const SubgoalAutomaton sga = BuildSubgoalAutomaton(ha);
  sim::Rng rng(1);
  EXPECT_TRUE(MakeUpperLayer(GetParam().planner)->Plan(sga, std::vector<double>(sga.edges.size(), -0.1), rng).empty());
}

std::vector<Case> Cases() {
  std::vector<Case> cases;
  for (const auto& name : UpperLayerNames())
    for (const char* automaton : {"arm2dof", "chain"}) cases.push_back({name, automaton});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Registry, UpperLayerContract, ::testing::ValuesIn(Cases()),
                         [](const auto& info) { return info.param.planner + "_" + info.param.automaton; });

TEST(UpperLayer, RegistryNamesTheThreePlannersAndRejectsOthers) {
  EXPECT_EQ(UpperLayerNames(), (std::vector<std::string>{"value_iteration", "random", "dirl"}));
  EXPECT_EQ(UpperLayerNames(), PlannerNames());  // what a config may name is what the registry makes
  EXPECT_THROW(MakeUpperLayer("astar"), std::invalid_argument);
}

TEST(UpperLayer, ValueIterationFollowsTheRewards) {
  const SubgoalAutomaton sga = testing::PaperArm2dofSga();
  auto layer = MakeUpperLayer("value_iteration");
  sim::Rng rng(1);
  std::vector<double> rewards(sga.edges.size(), -0.1);
  EXPECT_EQ(sga.SequenceNames(layer->Plan(sga, rewards, rng)), "s0 s14 sF");
  rewards[sga.FindEdge(sga.FindState("s14"), sga.final())] = -5.0;
  EXPECT_EQ(sga.SequenceNames(layer->Plan(sga, rewards, rng)), "s0 s12 s23 s34 sF");
}

TEST(UpperLayer, DirlLearnsFromRecordAndIgnoresRewards) {
  const SubgoalAutomaton sga = testing::PaperArm2dofSga();
  auto layer = MakeUpperLayer("dirl");
  sim::Rng rng(1);
  std::vector<double> rewards(sga.edges.size(), -0.1);
  EXPECT_EQ(sga.SequenceNames(layer->Plan(sga, rewards, rng)), "s0 s14 sF");
  rewards[sga.FindEdge(sga.FindState("s14"), sga.final())] = -5.0;
  EXPECT_EQ(sga.SequenceNames(layer->Plan(sga, rewards, rng)), "s0 s14 sF");  // rewards are not its input
  for (int i = 0; i < 20; ++i) layer->Record(sga.FindEdge(sga.FindState("s14"), sga.final()), false);
  EXPECT_EQ(sga.SequenceNames(layer->Plan(sga, rewards, rng)), "s0 s12 s23 s34 sF");
  // A fresh layer has its own counters.
  EXPECT_EQ(sga.SequenceNames(MakeUpperLayer("dirl")->Plan(sga, rewards, rng)), "s0 s14 sF");
}

TEST(UpperLayer, RandomVisitsMoreThanOneSequence) {
  const SubgoalAutomaton sga = testing::PaperArm2dofSga();
  auto layer = MakeUpperLayer("random");
  sim::Rng rng(2);
  std::set<std::vector<int>> seen;
  for (int i = 0; i < 30; ++i) seen.insert(layer->Plan(sga, std::vector<double>(sga.edges.size(), -0.1), rng));
  EXPECT_GT(seen.size(), 1u);
}

}  // namespace
}  // namespace anticipate::learning
