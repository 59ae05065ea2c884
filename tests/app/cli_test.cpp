// The command-line program as a user runs it.
#include <gtest/gtest.h>

#include "tests/app/command_line.h"

#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace {

using anticipate::testing::Anticipate;
using anticipate::testing::CommandRun;
using anticipate::testing::ReadFile;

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

TEST(Cli, AnInvalidCombinationOfSettingsIsRefusedWithExit2) {
  // measured_margins acts only under sequence_subgoals (off in the paper's preset).
  const CommandRun run = Anticipate("solve " + kScenes + "paper_arm1dof.yaml --config paper --set measured_margins=true -q");
  EXPECT_EQ(run.code, 2) << run.output;
  EXPECT_NE(run.output.find("'measured_margins' (subgoals.sequence.measured_margins) acts only where "
                            "'subgoals.policy' = sequence"),
            std::string::npos)
      << run.output;
  // By its path, and with the policy named: the same refusal, and the named choice lifts it.
  const CommandRun path = Anticipate("solve " + kScenes + "paper_arm1dof.yaml --config paper --set "
                                     "subgoals.sequence.measured_margins=true -q");
  EXPECT_EQ(path.code, 2) << path.output;
  EXPECT_NE(path.output.find("'subgoals.sequence.measured_margins' acts only where 'subgoals.policy' = sequence"),
            std::string::npos)
      << path.output;
  // Turning the switch off takes what is nested under it along (a solve, not a refusal).
  const CommandRun off = Anticipate("solve " + kScenes + "paper_arm1dof.yaml --backend analytic --set model_prior=false "
                                    "--set max_iterations=1 --set trials=1 --set max_trials=1 -q");
  EXPECT_TRUE(off.code == 0 || off.code == 3) << off.output;
}

TEST(Cli, EveryCommandHasHelp) {
  for (const char* command : {"check", "plan", "solve"}) {
    const CommandRun run = Anticipate(std::string(command) + " --help");
    EXPECT_EQ(run.code, 0) << command << "\n" << run.output;
    EXPECT_NE(run.output.find("usage: anticipate"), std::string::npos) << run.output;
  }
}

}  // namespace

namespace {


TEST(Cli, SolveWritesIdenticalFilesForTheSameSeed) {
  const std::string dir = ::testing::TempDir() + "/anticipate_solve_";
  for (const char* run : {"a", "b"}) anticipate::testing::RemovedAtExit(dir + run);
  const CommandRun a = Anticipate("solve " + kScenes + "paper_arm2dof.yaml --seed 5 -q --out " + dir + "a");
  const CommandRun b = Anticipate("solve " + kScenes + "paper_arm2dof.yaml --seed 5 -q --out " + dir + "b");
  ASSERT_EQ(a.code, 0) << a.output;
  ASSERT_EQ(b.code, 0) << b.output;
  EXPECT_NE(a.output.find("SOLVED: solved; seed 5, config default, backend bullet"), std::string::npos) << a.output;
  for (const char* file : {"/trace.jsonl", "/trajectory.csv"}) {
    const std::string fa = ReadFile(dir + "a" + file);
    EXPECT_FALSE(fa.empty()) << file;
    EXPECT_EQ(fa, ReadFile(dir + "b" + file)) << file;
  }
  const std::string summary = ReadFile(dir + "a/summary.json");
  for (const char* key : {"\"solved\": true", "\"status\"", "\"seed\": 5", "\"config\": \"default\"", "\"backend\"",
                          "\"iterations\"", "\"physics_steps\"", "\"bodies\"", "\"first_sequence\"", "\"sequence\"", "\"subgoals\"", "\"final_state\"",
                          "\"final_error\"", "\"sim_steps\"", "\"sim_seconds\"", "\"wall_seconds\"", "\"trace_hash\""})
    EXPECT_NE(summary.find(key), std::string::npos) << key << "\n" << summary;
  const auto hash_of = [](const std::string& s) { return s.substr(s.find("\"trace_hash\""), 32); };
  EXPECT_EQ(hash_of(summary), hash_of(ReadFile(dir + "b/summary.json")));
  EXPECT_TRUE(ReadFile(dir + "a/summary.json.tmp").empty());  // no temporary left behind
}

TEST(Cli, SolveRejectsBadOptions) {
  CommandRun run = Anticipate("solve " + kScenes + "paper_arm2dof.yaml --config fancy");
  EXPECT_NE(run.code, 0);
  EXPECT_NE(run.output.find("unknown configuration 'fancy'"), std::string::npos) << run.output;
  run = Anticipate("solve " + kScenes + "paper_arm2dof.yaml --backend warp");
  EXPECT_EQ(run.code, 2);
  EXPECT_NE(run.output.find("unknown --backend 'warp'"), std::string::npos) << run.output;
  run = Anticipate("solve " + kScenes + "paper_arm2dof.yaml --seed -4");
  EXPECT_EQ(run.code, 2);
  run = Anticipate("solve " + kScenes + "paper_arm2dof.yaml --seed many");
  EXPECT_EQ(run.code, 2);
}

}  // namespace

namespace {

TEST(Cli, FramesVideoPlotsAndRenderAgain) {
  const std::string dir = anticipate::testing::RemovedAtExit(::testing::TempDir() + "/anticipate_frames");
  CommandRun run = Anticipate("solve " + kScenes + "paper_arm1dof.yaml --seed 2 -q --out " + dir +
                              " --frames --fps 10 --size 160x120 --video --plots");
  ASSERT_EQ(run.code, 0) << run.output;
  EXPECT_NE(run.output.find("frames: "), std::string::npos) << run.output;
  const std::size_t at = run.output.find("frames: ") + 8;
  const int frames = std::stoi(run.output.substr(at));
  EXPECT_GT(frames, 5);
  char name[32];
  std::snprintf(name, sizeof name, "/frames/%06d.png", frames - 1);
  EXPECT_FALSE(ReadFile(dir + name).empty()) << name;
  std::snprintf(name, sizeof name, "/frames/%06d.png", frames);
  EXPECT_TRUE(ReadFile(dir + name).empty()) << "one frame too many";
  EXPECT_NE(run.output.find("video: wrote"), std::string::npos) << run.output;  // setup.sh installs ffmpeg
  EXPECT_FALSE(ReadFile(dir + "/video.mp4").empty());
  EXPECT_FALSE(ReadFile(dir + "/plots/states.png").empty()) << run.output;  // setup.sh installs gnuplot
  EXPECT_FALSE(ReadFile(dir + "/plots/v_s0_s12.dat").empty());
  const std::string first = ReadFile(dir + "/frames/000000.png");
  // Render again from the saved run: the same frames.
  run = Anticipate("render " + dir + " --fps 10 --size 160x120");
  ASSERT_EQ(run.code, 0) << run.output;
  EXPECT_NE(run.output.find("frames: " + std::to_string(frames) + " "), std::string::npos) << run.output;
  EXPECT_EQ(ReadFile(dir + "/frames/000000.png"), first);
}

TEST(Cli, FrameOptionsAreValidated) {
  CommandRun run = Anticipate("solve " + kScenes + "paper_arm1dof.yaml --frames");
  EXPECT_EQ(run.code, 2);
  EXPECT_NE(run.output.find("need --out DIR"), std::string::npos) << run.output;
  run = Anticipate("solve " + kScenes + "paper_arm1dof.yaml --out /tmp/x --frames --size 640by480");
  EXPECT_EQ(run.code, 2);
  EXPECT_NE(run.output.find("--size must be WIDTHxHEIGHT"), std::string::npos) << run.output;
  run = Anticipate("solve " + kScenes + "paper_arm1dof.yaml --out /tmp/x --frames --fps 0");
  EXPECT_EQ(run.code, 2);
  run = Anticipate("render /nonexistent-anticipate-dir");
  EXPECT_EQ(run.code, 1);
  EXPECT_NE(run.output.find("summary.json: cannot open"), std::string::npos) << run.output;
}

TEST(Cli, CrosscheckReportsEveryLocationWithinTolerance) {
  const CommandRun run = Anticipate("crosscheck " + kScenes + "paper_arm2dof.yaml --seed 4");
  ASSERT_EQ(run.code, 0) << run.output;
  for (const char* z : {"z1 ", "z2 ", "z3 ", "z4 "}) EXPECT_NE(run.output.find(z), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("within tolerance"), std::string::npos);
  const CommandRun strict = Anticipate("crosscheck " + kScenes + "paper_arm2dof.yaml --seed 4 --tolerance 1e-9");
  EXPECT_EQ(strict.code, 3) << strict.output;
  EXPECT_NE(strict.output.find("OUTSIDE tolerance"), std::string::npos);
}

TEST(Cli, SolveWithoutAWorldCannotUseBullet) {
  const CommandRun run =
      Anticipate("solve " + std::string(ANTICIPATE_SOURCE_DIR) + "/tests/scenes/good_tiny.yaml --backend bullet");
  EXPECT_EQ(run.code, 1);
  EXPECT_NE(run.output.find("has no world: section (--backend analytic"), std::string::npos) << run.output;
  const CommandRun analytic =
      Anticipate("solve " + std::string(ANTICIPATE_SOURCE_DIR) + "/tests/scenes/good_tiny.yaml --backend analytic -q");
  EXPECT_NE(analytic.output.find("SOLVED"), std::string::npos) << analytic.output;
  // Without --backend, a scene without a world runs on the one backend that can.
  const CommandRun chosen = Anticipate("solve " + std::string(ANTICIPATE_SOURCE_DIR) + "/tests/scenes/good_tiny.yaml");
  EXPECT_EQ(chosen.code, 0) << chosen.output;
  EXPECT_NE(chosen.output.find("has no world: section; using --backend analytic"), std::string::npos) << chosen.output;
  EXPECT_NE(chosen.output.find("backend analytic"), std::string::npos) << chosen.output;
}

}  // namespace

namespace {

TEST(Cli, BenchQuickIsASmokeTestWithTablesAndFiles) {
  const std::string dir = anticipate::testing::RemovedAtExit(::testing::TempDir() + "/anticipate_bench");
  // Exactly what `bench --quick` runs: both paper scenes, both backends, three planners, scaling.
  const CommandRun run = Anticipate("bench --quick --scenes " + kScenes + "paper_arm2dof.yaml," + kScenes +
                                    "paper_arm1dof.yaml --out " + dir);
  ASSERT_EQ(run.code, 0) << run.output;
  for (const char* row : {"paper_arm2dof           bullet   default value_iteration -                    2/2",
                          "paper_arm2dof           analytic default value_iteration -                    2/2",
                          "paper_arm1dof           bullet   default value_iteration -                    2/2"})
    EXPECT_NE(run.output.find(row), std::string::npos) << row << "\n" << run.output;
  EXPECT_NE(run.output.find(" dirl "), std::string::npos);
  EXPECT_NE(run.output.find(" random "), std::string::npos);
  EXPECT_NE(run.output.find("locations=4"), std::string::npos) << run.output;
  const std::string csv = ReadFile(dir + "/bench.csv");
  EXPECT_EQ(csv.substr(0, 30), "scene,backend,config,planner,v");
  EXPECT_NE(ReadFile(dir + "/bench.json").find("\"rows\""), std::string::npos);
  EXPECT_EQ(Anticipate("bench --seeds 0").code, 2);
  EXPECT_EQ(Anticipate("bench --backends warp").code, 2);
}

TEST(Cli, ChainScenesAreValidScenes) {
  const std::string path = anticipate::testing::RemovedAtExit(::testing::TempDir() + "/anticipate_chain5.yaml");
  const CommandRun chain = Anticipate("chain 5 > " + path);
  ASSERT_EQ(chain.code, 0) << chain.output;
  const CommandRun check = Anticipate("check " + path);
  ASSERT_EQ(check.code, 0) << check.output;
  EXPECT_NE(check.output.find("states: s0 s12 s23 s34 s45 sF"), std::string::npos) << check.output;
  EXPECT_EQ(Anticipate("chain 1").code, 2);
}

}  // namespace
