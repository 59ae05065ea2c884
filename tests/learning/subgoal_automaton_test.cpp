#include "learning/subgoal_automaton.h"

#include <gtest/gtest.h>

#include "tests/paper_scenes.h"

namespace anticipate::learning {
namespace {


std::vector<std::string> Names(const SubgoalAutomaton& sga) {
  std::vector<std::string> names;
  for (const auto& s : sga.states) names.push_back(s.name);
  return names;
}

std::vector<std::string> Successors(const SubgoalAutomaton& sga, const std::string& state) {
  std::vector<std::string> out;
  for (int e : sga.out_edges[sga.FindState(state)]) out.push_back(sga.states[sga.edges[e].to].name);
  return out;
}

TEST(SubgoalAutomaton, PaperArm2dofStatesAndEdges) {
  const auto sga = BuildSubgoalAutomaton(scenes::LoadScene(testing::ScenePath("paper_arm2dof.yaml"))->automaton);
  using V = std::vector<std::string>;
  EXPECT_EQ(Names(sga), (V{"s0", "s12", "s14", "s21", "s23", "s32", "s34", "s41", "s43", "sF"}));
  EXPECT_EQ(Successors(sga, "s0"), (V{"s12", "s14"}));
  EXPECT_EQ(Successors(sga, "s14"), (V{"s41", "s43", "sF"}));
  EXPECT_EQ(Successors(sga, "s34"), (V{"s41", "s43", "sF"}));
  EXPECT_EQ(Successors(sga, "s23"), (V{"s32", "s34"}));
  EXPECT_TRUE(Successors(sga, "sF").empty());
  EXPECT_EQ(sga.edges.size(), 20u);
  // The subtask s23 -> s34 runs in z3 and ends with transition 34.
  const int e = sga.FindEdge(sga.FindState("s23"), sga.FindState("s34"));
  ASSERT_GE(e, 0);
  EXPECT_EQ(sga.edges[e].location, 2);
  EXPECT_EQ(sga.edges[e].transition, 5);
  EXPECT_EQ(sga.SequenceNames({0, 1, 4, 6, 9}), "s0 s12 s23 s34 sF");
  EXPECT_EQ(sga.SequenceNames({}), "");
}

TEST(SubgoalAutomaton, InitialLocationEqualToFinalGivesStartToFinalEdge) {
  const auto sga = BuildSubgoalAutomaton(scenes::LoadScene(testing::ScenePath("paper_arm1dof.yaml"))->automaton);
  using V = std::vector<std::string>;
  EXPECT_EQ(Names(sga), (V{"s0", "s12", "s21", "sF"}));
  EXPECT_EQ(Successors(sga, "s0"), (V{"s12", "sF"}));
  EXPECT_EQ(Successors(sga, "s12"), (V{"s21"}));
  EXPECT_EQ(Successors(sga, "s21"), (V{"s12", "sF"}));
}

}  // namespace
}  // namespace anticipate::learning
