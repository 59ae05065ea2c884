// The run options' stop flag and progress callback (issue 25): watching changes
// nothing, a request ends the run (and a sweep) with sim::Stopped, and the steps add
// up by kind (docs/outputs.md).
#include <gtest/gtest.h>

#include <atomic>

#include "experiment/execute.h"
#include "experiment/executor.h"
#include "scenes/scene_ref.h"
#include "sim/simulator.h"

namespace anticipate::experiment {
namespace {

const std::string kScene = std::string(ANTICIPATE_SOURCE_DIR) + "/scenes/paper_arm2dof.yaml";

RunSpec Forced(int seed) {
  RunSpec spec;
  spec.scene = kScene;
  spec.backend = "analytic";
  spec.seed = static_cast<std::uint64_t>(seed);
  spec.overrides = {{"early_stopping", "false"}};  // TD trials, validation rollouts and executions
  return spec;
}

TEST(Stop, WatchingARunChangesNothingAndItsStepsAddUp) {
  const auto scene = scenes::LoadSceneRef(kScene);
  const RunOutput plain = Execute(scene, Forced(3));
  std::atomic<bool> stop{false};
  ExecuteOptions watched;
  watched.stop = &stop;
  int calls = 0;
  long last_steps = 0;
  watched.on_progress = [&](const learning::RunProgress& p) {
    ++calls;
    EXPECT_GE(p.steps, last_steps);
    last_steps = p.steps;
  };
  const RunOutput seen = Execute(scene, Forced(3), watched);
  EXPECT_EQ(seen.trace_hash, plain.trace_hash);
  EXPECT_GT(calls, 10);
  const learning::SolveResult& r = seen.result();
  EXPECT_GT(r.td_samples, 0);
  EXPECT_GT(r.validation_steps, 0);
  EXPECT_EQ(r.sim_steps, r.td_samples + r.validation_steps + r.execution_steps);
  EXPECT_NEAR(r.sim_seconds, r.td_seconds + r.validation_seconds + r.execution_seconds, 1e-6);
  long subtask_steps = 0;
  for (const auto& it : r.trace)
    for (const auto& sub : it.subtasks) subtask_steps += sub.steps;
  EXPECT_EQ(subtask_steps, r.sim_steps);
  // The trajectory: one row per step of the last execution, and its subtasks' ends.
  EXPECT_EQ(r.trajectory.size(), static_cast<std::size_t>(r.last_execution_steps) + r.trace.back().subtasks.size());
}

TEST(Stop, ARequestEndsARunAndASweepWithStopped) {
  const auto scene = scenes::LoadSceneRef(kScene);
  std::atomic<bool> stop{false};
  ExecuteOptions options;
  options.stop = &stop;
  options.on_progress = [&](const learning::RunProgress& p) {
    if (p.trials >= 3) stop = true;
  };
  EXPECT_THROW(Execute(scene, Forced(1), options), sim::Stopped);
  // A sweep: no error records, no further runs, the exception out of Run.
  stop = false;
  int started = 0, sunk = 0;
  const RunFunction run = [&](const RunSpec& spec) {
    ++started;
    ExecuteOptions o;
    o.stop = &stop;
    if (spec.seed == 2) o.on_progress = [&](const learning::RunProgress&) { stop = true; };
    return Execute(scene, spec, o).record;
  };
  std::vector<RunSpec> specs = {Forced(1), Forced(2), Forced(3), Forced(4)};
  EXPECT_THROW(ThreadExecutor(1).Run(specs, run, [&](const RunRecord& r) {
    EXPECT_FALSE(r.failed());
    ++sunk;
  }),
               sim::Stopped);
  EXPECT_EQ(started, 2);
  EXPECT_EQ(sunk, 1);
}

}  // namespace
}  // namespace anticipate::experiment
