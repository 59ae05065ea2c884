// `solve --threads N`: trial threads are a resource, so the files of a run are the
// same for any N (with parallel_batches on and TD training forced); without the
// switch --threads says it changes nothing.
#include <gtest/gtest.h>

#include <string>

#include "tests/app/command_line.h"

namespace {

using anticipate::testing::Anticipate;
using anticipate::testing::CommandRun;
using anticipate::testing::ReadFile;

const std::string kScenes = std::string(ANTICIPATE_SOURCE_DIR) + "/scenes/";

TEST(SolveThreads, TheRunsFilesAreTheSameForOneAndThreeThreads) {
  const std::string dir = ::testing::TempDir() + "/anticipate_threads_";
  for (const char* run : {"1", "3"}) anticipate::testing::RemovedAtExit(dir + run);
  const std::string args = "solve " + kScenes + "paper_arm1dof.yaml --backend bullet --seed 2 -q " +
                           "--set early_stopping=false --set max_iterations=2 --set parallel_batches=true --out " + dir;
  const CommandRun one = Anticipate(args + "1 --threads 1");
  const CommandRun three = Anticipate(args + "3 --threads 3");
  ASSERT_NE(one.code, 2) << one.output;
  EXPECT_EQ(one.code, three.code);
  for (const char* file : {"/trace.jsonl", "/trajectory.csv"}) {
    const std::string a = ReadFile(dir + "1" + file);
    EXPECT_FALSE(a.empty()) << file;
    EXPECT_EQ(a, ReadFile(dir + "3" + file)) << file;
  }
  EXPECT_NE(ReadFile(dir + "1/trace.jsonl").find("\"batches\":\"parallel\""), std::string::npos);
  const auto hash_of = [](const std::string& s) { return s.substr(s.find("trace "), 22); };
  EXPECT_EQ(hash_of(one.output), hash_of(three.output));
}

TEST(SolveThreads, RejectsLessThanOne) {
  const CommandRun run = Anticipate("solve " + kScenes + "paper_arm1dof.yaml --threads 0");
  EXPECT_EQ(run.code, 2);
  EXPECT_NE(run.output.find("--threads must be in 1..256"), std::string::npos) << run.output;
  const CommandRun many = Anticipate("solve " + kScenes + "paper_arm1dof.yaml --threads 257");
  EXPECT_EQ(many.code, 2) << many.output;
}

TEST(SolveThreads, SaysThatThreadsChangeNothingWithoutParallelBatches) {
  const CommandRun run = Anticipate("solve " + kScenes + "paper_arm1dof.yaml --backend analytic -q --threads 2");
  EXPECT_EQ(run.code, 0) << run.output;
  EXPECT_NE(run.output.find("--threads 2 has no effect without parallel_batches"), std::string::npos) << run.output;
  const CommandRun on =
      Anticipate("solve " + kScenes + "paper_arm1dof.yaml --backend analytic -q --threads 2 --set parallel_batches=true");
  EXPECT_EQ(on.code, 0) << on.output;
  EXPECT_EQ(on.output.find("has no effect"), std::string::npos) << on.output;
}

}  // namespace
