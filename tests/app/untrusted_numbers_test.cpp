// Issue 26 ("Hardening 2") from the command line: each reproducer is refused with
// file:line: field (exit 2 for options) or ends with an honest status, never a
// signal (exit >= 128), never NaN in an output, never a user's folder touched.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/app/command_line.h"

namespace {

namespace fs = std::filesystem;
using anticipate::testing::Anticipate;
using anticipate::testing::CommandRun;
using anticipate::testing::FreshFolder;
using anticipate::testing::RemovedAtExit;
using anticipate::testing::ReadFile;

const std::string kScenes = std::string(ANTICIPATE_SOURCE_DIR) + "/scenes/";
const std::string kTiny = std::string(ANTICIPATE_SOURCE_DIR) + "/tests/scenes/good_tiny.yaml";

// `path` with the first `from` replaced by `to`, written to a temporary scene file.
std::string SceneWith(const std::string& path, const std::string& from, const std::string& to, const std::string& name) {
  std::string text = ReadFile(path);
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  const std::string out = RemovedAtExit(::testing::TempDir() + "/anticipate_untrusted_" + name + "_" + std::to_string(getpid()) + ".yaml");
  std::ofstream(out) << text;
  return out;
}

#define EXPECT_HAS(run, text) EXPECT_NE((run).output.find(text), std::string::npos) << (run).output

TEST(UntrustedNumbers, ATinyInputBoundIsRefusedBySolveAndBenchNotAnAbort) {
  const std::string scene = SceneWith(kTiny, "max: 1}", "max: 1e-30}", "tiny_max");
  for (const std::string command : {"check ", "plan ", "solve --backend analytic -q ", "bench --no-scaling --backends analytic --seeds 1 --scenes "}) {
    const CommandRun run = Anticipate(command + scene);
    EXPECT_NE(run.code, 0) << command << run.output;
    EXPECT_LT(run.code, 128) << command << run.output;
    EXPECT_HAS(run, scene + ":6: inputs[0].max: input bound 1e-30 is below the limit of 1e-06");
  }
  fs::remove(scene);
}

TEST(UntrustedNumbers, SettingsOutOfRangeAndRepeatedSettingsExit2) {
  const std::string scene = kScenes + "paper_arm1dof.yaml";
  CommandRun run = Anticipate("solve " + scene + " --backend analytic -q --set trial_seconds=1e17");
  EXPECT_EQ(run.code, 2) << run.output;
  EXPECT_HAS(run, "learner setting 'trainer.trial_seconds' = 1e+17 is out of range");
  run = Anticipate("solve " + scene + " --backend analytic -q --set rbf_width=1e-300");
  EXPECT_EQ(run.code, 2) << run.output;
  EXPECT_HAS(run, "'value.rbf.width' = 1e-300 is out of range");
  run = Anticipate("solve " + scene + " --backend analytic -q --set time_step=1e-7");
  EXPECT_EQ(run.code, 2) << run.output;
  // Silently last-wins before; a repeated --seed was already refused.
  run = Anticipate("solve " + scene + " --backend analytic -q --set trials=5 --set trials=7");
  EXPECT_EQ(run.code, 2) << run.output;
  EXPECT_HAS(run, "--set 'trials=7': trials is already given (--set 'trials=5')");
  // A path and its flat name are one setting; the old pair that spells the subgoal
  // policy may both be given.
  run = Anticipate("solve " + scene + " --backend analytic -q --set trainer.trials=5 --set trials=7");
  EXPECT_EQ(run.code, 2) << run.output;
  EXPECT_HAS(run, "--set 'trials=7': trainer.trials is already given (--set 'trainer.trials=5')");
  run = Anticipate("solve " + scene + " --backend analytic -q --set max_iterations=1 --set sequence_subgoals=false "
                   "--set reachable_candidates=false");
  EXPECT_TRUE(run.code == 0 || run.code == 3) << run.output;
  run = Anticipate("bench --scenes " + scene + " --no-scaling --backends analytic --seeds 1 --grid trials=5 --grid trials=7");
  EXPECT_EQ(run.code, 2) << run.output;
  // More physics steps per control step than a run can take, through --set.
  const std::string fine = SceneWith(scene, "  time_step: 1/240", "  time_step: 1e-5", "fine_physics");
  run = Anticipate("solve " + fine + " -q --set time_step=0.1");
  EXPECT_EQ(run.code, 2) << run.output;
  EXPECT_HAS(run, "10000 physics steps of world.time_step = 1e-05 s per control step, more than the 1000 allowed");
  fs::remove(fine);
}

TEST(UntrustedNumbers, AggregateReadsRegularFilesOnlyAndSaysSo) {
  const auto start = std::chrono::steady_clock::now();
  CommandRun run = Anticipate("aggregate /dev/zero");  // read without end before
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(20));
  EXPECT_NE(run.code, 0);
  EXPECT_LT(run.code, 128);
  EXPECT_HAS(run, "/dev/zero: not a regular file");
  const std::string dir = FreshFolder("aggregate_dir");
  fs::create_directories(dir);
  run = Anticipate("aggregate " + dir);
  EXPECT_NE(run.code, 0);
  EXPECT_HAS(run, dir + ": is a folder, not a records file");
  const std::string empty = dir + "/runs.jsonl";
  std::ofstream(empty).flush();
  run = Anticipate("aggregate " + empty);
  EXPECT_EQ(run.code, 2) << run.output;
  EXPECT_HAS(run, empty + ": holds no run records");
  fs::remove_all(dir);
}

TEST(UntrustedNumbers, MessagesSayWhy) {
  // plan on a scene with no route: exit 1 and, now, a reason on stderr.
  const std::string stuck = SceneWith(kTiny, "  - from: a\n    to: b", "  - from: b\n    to: a", "no_route");
  CommandRun run = anticipate::testing::Shell(std::string(ANTICIPATE_BINARY) + " plan " + stuck + " 2>&1 >/dev/null");
  EXPECT_EQ(run.code, 1) << run.output;
  EXPECT_HAS(run, "no chain of transitions leads from the initial location 'a' to the final location 'b'");
  fs::remove(stuck);
  // --out below a file: a sentence, not "filesystem error: ...".
  const std::string file = fs::path(FreshFolder("out_file")).lexically_normal().string();
  std::ofstream(file) << "x\n";
  run = Anticipate("solve " + kScenes + "paper_arm1dof.yaml --backend analytic -q --out " + file + "/run");
  EXPECT_EQ(run.code, 2) << run.output;
  EXPECT_HAS(run, file + " is a file, not a folder, so no folder can be made below it");
  EXPECT_EQ(run.output.find("filesystem error"), std::string::npos) << run.output;
  fs::remove(file);
  // The summary line's std::fixed no longer leaks into the frames line.
  const std::string dir = FreshFolder("fps");
  run = Anticipate("solve " + kScenes + "paper_arm1dof.yaml --backend analytic -q --frames --fps 0.5 --size 32x24 --out " +
                   dir);
  EXPECT_EQ(run.code, 0) << run.output;
  EXPECT_HAS(run, " at 0.5 fps)");
  EXPECT_EQ(run.output.find(" at 0 fps"), std::string::npos) << run.output;
  fs::remove_all(dir);
}

}  // namespace
