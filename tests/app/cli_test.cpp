// The command-line program as a user runs it.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace {

struct CommandRun {
  int code;
  std::string output;  // stdout and stderr
};

CommandRun Anticipate(const std::string& args) {
  const std::string command = std::string(ANTICIPATE_BINARY) + " " + args + " 2>&1";
  CommandRun run{-1, ""};
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return run;
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe)) run.output += buffer.data();
  const int status = pclose(pipe);
  run.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

const std::string kScenes = std::string(ANTICIPATE_SOURCE_DIR) + "/scenes/";

TEST(Cli, PlanPrintsTable1AndTheShortestSequence) {
  const CommandRun run = Anticipate("plan " + kScenes + "paper_arm2dof.yaml");
  ASSERT_EQ(run.code, 0) << run.output;
  for (const char* row : {"s0        -0.20   1", "s12       -0.30   -", "s14       -0.10   2", "s21       -0.20   -",
                          "s23       -0.20   -", "s32       -0.30   -", "s34       -0.10   -", "s41       -0.20   -",
                          "s43       -0.20   -", "sF         0.00   3"})
    EXPECT_NE(run.output.find(row), std::string::npos) << row << "\n" << run.output;
  EXPECT_NE(run.output.find("sequence: s0 s14 sF"), std::string::npos) << run.output;
}

TEST(Cli, CheckPrintsTheSubgoalAutomaton) {
  const CommandRun run = Anticipate("check " + kScenes + "paper_arm2dof.yaml");
  ASSERT_EQ(run.code, 0) << run.output;
  EXPECT_NE(run.output.find("states: s0 s12 s14 s21 s23 s32 s34 s41 s43 sF"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("s14 -> s41 s43 sF"), std::string::npos);
}

TEST(Cli, BadInputGivesAClearErrorAndNonZeroExit) {
  CommandRun run = Anticipate("check " + std::string(ANTICIPATE_SOURCE_DIR) + "/tests/scenes/bad/inverted_box.yaml");
  EXPECT_NE(run.code, 0);
  EXPECT_NE(run.output.find("inverted_box.yaml:7: invariant.x: inverted interval [1, 0]"), std::string::npos)
      << run.output;
  run = Anticipate("plan --frobnicate " + kScenes + "paper_arm2dof.yaml");
  EXPECT_EQ(run.code, 2);
  EXPECT_NE(run.output.find("frobnicate"), std::string::npos) << run.output;
  run = Anticipate("fly");
  EXPECT_EQ(run.code, 2);
  run = Anticipate("plan");
  EXPECT_EQ(run.code, 2);
  EXPECT_NE(run.output.find("missing the SCENE argument"), std::string::npos) << run.output;
}

TEST(Cli, EveryCommandHasHelp) {
  for (const char* command : {"check", "plan", "solve"}) {
    const CommandRun run = Anticipate(std::string(command) + " --help");
    EXPECT_EQ(run.code, 0) << command << "\n" << run.output;
    EXPECT_NE(run.output.find("usage: anticipate"), std::string::npos) << run.output;
  }
}

}  // namespace
