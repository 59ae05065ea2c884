// What a new user types (issue 25): shipped scene names and chainN as in Python,
// "did you mean" for names, --version, and check's feasibility line.
#include <gtest/gtest.h>

#include <string>

#include "tests/app/command_line.h"

namespace {

using anticipate::testing::Anticipate;
using anticipate::testing::CommandRun;

TEST(CopyPaste, ShippedSceneNamesAndChainsWorkFromAnyFolder) {
  // From a folder without scenes/: the names are compiled in.
  const CommandRun named = anticipate::testing::Shell("cd / && " + std::string(ANTICIPATE_BINARY) +
                                                      " solve paper_arm1dof --backend analytic -q");
  EXPECT_EQ(named.code, 0) << named.output;
  EXPECT_NE(named.output.find("SOLVED"), std::string::npos) << named.output;
  const CommandRun chain = Anticipate("solve chain8 -q");
  EXPECT_EQ(chain.code, 0) << chain.output;
  EXPECT_NE(chain.output.find("backend analytic"), std::string::npos) << chain.output;
  EXPECT_NE(chain.output.find("1 iteration,"), std::string::npos) << chain.output;  // singular
  EXPECT_EQ(Anticipate("check two_balls2dof").code, 0);
}

TEST(CopyPaste, MisspeltNamesGetASuggestion) {
  CommandRun run = Anticipate("slove paper_arm2dof");
  EXPECT_EQ(run.code, 2);
  EXPECT_NE(run.output.find("unknown command 'slove'; did you mean 'solve'?"), std::string::npos) << run.output;
  run = Anticipate("check paper_arm2fod");
  EXPECT_EQ(run.code, 1);
  EXPECT_NE(run.output.find("did you mean 'paper_arm2dof'?"), std::string::npos) << run.output;
  run = Anticipate("check scenes/paper_arm2dfo.yaml");
  EXPECT_NE(run.output.find("did you mean 'paper_arm2dof'?"), std::string::npos) << run.output;
  // A family name, not a missing file.
  run = Anticipate("check relocate2dfo:test:3");
  EXPECT_EQ(run.code, 1);
  EXPECT_NE(run.output.find("unknown family 'relocate2dfo'; did you mean 'relocate2dof'?"), std::string::npos)
      << run.output;
  run = Anticipate("bench --family carriage1dfo --instances 1");
  EXPECT_NE(run.output.find("did you mean 'carriage1dof'?"), std::string::npos) << run.output;
  run = Anticipate("solve paper_arm1dof --backend analytic --set trails=3");
  EXPECT_EQ(run.code, 2);
  EXPECT_NE(run.output.find("unknown learner setting 'trails'"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("did you mean 'trials'"), std::string::npos) << run.output;
  run = Anticipate("solve paper_arm1dof --backend bulet");
  EXPECT_EQ(run.code, 2);
  EXPECT_NE(run.output.find("did you mean 'bullet'?"), std::string::npos) << run.output;
}

TEST(CopyPaste, VersionNamesTheCommitAndTheBuild) {
  const CommandRun run = Anticipate("--version");
  EXPECT_EQ(run.code, 0) << run.output;
  EXPECT_EQ(run.output.rfind("anticipate ", 0), 0u) << run.output;
  EXPECT_NE(run.output.find("(commit "), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("build: "), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("ANTICIPATE_MPI="), std::string::npos) << run.output;
}

TEST(CopyPaste, CheckSaysWhetherTheTaskIsFeasibleInTheModel) {
  const CommandRun feasible = Anticipate("check paper_arm2dof");
  EXPECT_EQ(feasible.code, 0) << feasible.output;
  EXPECT_NE(feasible.output.find("model: feasible in the model: "), std::string::npos) << feasible.output;
  EXPECT_NE(feasible.output.find("ok: "), std::string::npos) << feasible.output;
}

}  // namespace
