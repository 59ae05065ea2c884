// config.trainer.batches = parallel: a batch's trials learn from the batch's starting weights on
// plants of their own, so the result must not depend on how many threads ran them,
// nor on what the plants ran before.
#include <gtest/gtest.h>

#include <cctype>
#include <memory>
#include <string>
#include <tuple>

#include "experiment/execute.h"
#include "learning/subtask_trainer.h"
#include "learning/td_learner.h"
#include "learning/value_function.h"
#include "scenes/scene_loader.h"
#include "sim/plants.h"
#include "tests/paper_scenes.h"

namespace anticipate::learning {
namespace {

using testing::CachedArm2dof;
using testing::V;

bool Same(const Vector& a, const Vector& b) { return a.size() == b.size() && (a.array() == b.array()).all(); }

void ExpectSameTrial(const TrialResult& a, const TrialResult& b) {
  EXPECT_EQ(a.end, b.end);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.seconds, b.seconds);
  EXPECT_EQ(a.mean_abs_td, b.mean_abs_td);
  EXPECT_TRUE(Same(a.state, b.state));
}

void ExpectSameTraining(const TrainingResult& a, const TrainingResult& b) {
  EXPECT_EQ(a.reached, b.reached);
  EXPECT_EQ(a.trials, b.trials);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.samples, b.samples);
  EXPECT_EQ(a.seconds, b.seconds);
  EXPECT_EQ(a.restored, b.restored);
  ExpectSameTrial(a.rollout, b.rollout);
  ASSERT_EQ(a.curve.size(), b.curve.size());
  for (std::size_t i = 0; i < a.curve.size(); ++i) {
    EXPECT_EQ(a.curve[i].trials, b.curve[i].trials);
    EXPECT_EQ(a.curve[i].samples, b.curve[i].samples);
    EXPECT_EQ(a.curve[i].reached, b.curve[i].reached);
    EXPECT_EQ(a.curve[i].distance, b.curve[i].distance);
    EXPECT_EQ(a.curve[i].mean_abs_td, b.curve[i].mean_abs_td);
  }
}

// A subtask of the 2-DOF arm: z1 (linear motion, nothing held) or z3 (rotation with
// the ball held: a grasp constraint in Bullet), short trials, random starts.
struct Subtask {
  int location;
  Vector entry, target;
  SubtaskGoal goal;
};

Subtask MakeSubtask(int location) {
  const auto& ha = CachedArm2dof().automaton;
  Subtask s;
  s.location = location;
  if (location == 0) {
    s.entry = V({0.8, 0, 1.1, 0});
    s.target = V({1.0, 0, 1.1, 0});
    s.goal = {s.target, ha.locations[0].InvariantSet(), Vector::Constant(4, 0.002)};
  } else {
    s.entry = V({0.8, 0, 0.8, 0});
    s.target = V({0.8, 1.0, 0.8, 1.0});
    s.goal = {s.target, ha.Guard(5), Vector::Constant(4, 0.002)};
  }
  return s;
}

LearnerConfig BatchConfig(bool parallel) {
  LearnerConfig config = CachedArm2dof().Config("default");
  config.trainer.batches = (parallel) ? "parallel" : "sequential";
  config.trainer.trials = 4;
  config.trainer.max_trials = 8;
  config.trainer.trial_seconds = 1.5;
  config.trainer.early_stopping = false;
  config.trainer.until_reached = true;
  config.trainer.random_starts = true;
  config.trainer.keep_best = true;
  // Plain TD: on the analytic plant (the model itself) deviation_td learns nothing, and
  // these checks need weights that move. DeviationTd.* checks that rule on its own.
  config.value.model_prior.deviation_td = false;
  // No noise: several checks rebuild the trainer's trials by hand, without the noise
  // seeds it draws. ExploringTrials* below turns exploration on.
  config.td.exploration.sigma = 0.0;
  return config;
}

struct Trained {
  TrainingResult result;
  Vector weights;
  std::vector<std::vector<TrajectoryPoint>> trajectories;
};

// A fresh run of TrainSubtask: its own plant (after `warmup` trials of other
// subtasks when asked), V and trial-start stream seeded alike.
Trained Train(const std::string& backend, const Subtask& s, const LearnerConfig& config, int threads,
              bool warmup = false, double budget = 1e6) {
  const auto& scene = CachedArm2dof();
  auto plant = sim::MakePlant(backend, scene.automaton, scene.world);
  if (warmup) {  // a history: other trials on the same plant, learning or not
    const Subtask other = MakeSubtask(s.location == 0 ? 2 : 0);
    ValueFunction v(scene.automaton, other.location, config);
    v.SetTarget(other.target);
    TrialOptions o;
    o.max_seconds = 1.0;
    RunTrial(*plant, v, other.goal, other.entry, config, o);
    RunTrial(*plant, v, other.goal, other.entry, config, o);
  }
  ValueFunction value(scene.automaton, s.location, config);
  value.SetTarget(s.target);
  sim::Rng rng(7);
  SimBudget left(budget);
  Trained out;
  const TrialObserver observer = [&](const std::vector<TrajectoryPoint>& p) { out.trajectories.push_back(p); };
  out.result = TrainSubtask(*plant, value, s.goal, s.entry, config, rng, left, observer, threads);
  out.weights = value.weights();
  return out;
}

// The training `one` (one thread) made again with 2 and 3 trial threads: the same
// result, weights and trials observed, in trial order.
void ExpectSameWithTwoAndThreeThreads(const Trained& one, const std::string& backend, const Subtask& s,
                                      const LearnerConfig& config) {
  for (int threads : {2, 3}) {
    SCOPED_TRACE(threads);
    const Trained many = Train(backend, s, config, threads);
    ExpectSameTraining(one.result, many.result);
    EXPECT_TRUE(Same(one.weights, many.weights));
    ASSERT_EQ(one.trajectories.size(), many.trajectories.size());
    for (std::size_t i = 0; i < one.trajectories.size(); ++i) {
      ASSERT_EQ(one.trajectories[i].size(), many.trajectories[i].size());
      if (!one.trajectories[i].empty()) {
        EXPECT_TRUE(Same(one.trajectories[i].back().x, many.trajectories[i].back().x));
      }
    }
  }
}

class ParallelBatches : public ::testing::TestWithParam<std::tuple<std::string, int>> {};

// One batch training with `config` (keep_best off: it may put the initial weights
// back, leaving nothing learned to compare), then with 2 and 3 threads.
void ExpectTheSameForOneTwoAndThreeThreads(const std::string& backend, int location, LearnerConfig config) {
  const Subtask s = MakeSubtask(location);
  config.trainer.keep_best = false;
  const Trained one = Train(backend, s, config, 1);
  ASSERT_GT(one.result.trials, 0);
  ASSERT_GT(one.weights.norm(), 0.0);  // the trials learned something to compare
  ExpectSameWithTwoAndThreeThreads(one, backend, s, config);
}

TEST_P(ParallelBatches, SameResultForOneTwoAndThreeThreads) {
  const auto& [backend, location] = GetParam();
  ExpectTheSameForOneTwoAndThreeThreads(backend, location, BatchConfig(true));
}

// The same with random Fourier features (value.approximator = random_features): every
// weight moves on every TD step, and still no thread count changes a bit.
TEST_P(ParallelBatches, RandomFeaturesTrainTheSameForOneTwoAndThreeThreads) {
  const auto& [backend, location] = GetParam();
  LearnerConfig config = BatchConfig(true);
  config.value.approximator = "random_features";
  config.value.random_features.count = 128;
  ExpectTheSameForOneTwoAndThreeThreads(backend, location, config);
}

// The same with the eligibility trace and the stall rule (td.update = trace,
// trainer.stall_seconds): each trial keeps its own trace and its own stall clock.
TEST_P(ParallelBatches, TraceAndStallRuleTrainTheSameForOneTwoAndThreeThreads) {
  const auto& [backend, location] = GetParam();
  LearnerConfig config = BatchConfig(true);
  config.td.update = "trace";
  config.trainer.stall_seconds = 0.5;
  ExpectTheSameForOneTwoAndThreeThreads(backend, location, config);
}

// A budget that runs out inside a batch: the batch's later trials are run but dropped
// where the sequential loop would not have started them, for any thread count.
TEST_P(ParallelBatches, ABudgetEndingInsideABatchEndsItAtTheSameTrialForAnyThreads) {
  const auto& [backend, location] = GetParam();
  const Subtask s = MakeSubtask(location);
  LearnerConfig config = BatchConfig(true);
  config.trainer.keep_best = false;
  const Trained whole = Train(backend, s, config, 1);
  ASSERT_GE(whole.result.trials, 2) << "needs a batch of at least two trials to cut";
  // Enough for the first trial of the first batch (and a little), not for the second.
  const double budget = whole.trajectories.size() > 0 && !whole.trajectories[0].empty()
                            ? whole.trajectories[0].back().t - whole.trajectories[0].front().t + 1e-3
                            : 0.0;
  ASSERT_GT(budget, 0.0);
  const Trained one = Train(backend, s, config, 1, false, budget);
  EXPECT_LT(one.result.trials, whole.result.trials);
  EXPECT_GE(one.result.trials, 1);
  for (int threads : {2, 3}) {
    SCOPED_TRACE(threads);
    const Trained many = Train(backend, s, config, threads, false, budget);
    ExpectSameTraining(one.result, many.result);
    EXPECT_TRUE(Same(one.weights, many.weights));
    EXPECT_EQ(one.trajectories.size(), many.trajectories.size());
  }
}

TEST_P(ParallelBatches, BatchTrialsIgnoreWhatThePlantRanBefore) {
  const auto& [backend, location] = GetParam();
  const auto& scene = CachedArm2dof();
  const Subtask s = MakeSubtask(location);
  const LearnerConfig config = BatchConfig(true);
  ValueFunction value(scene.automaton, s.location, config);
  value.SetTarget(s.target);
  TrialOptions learn;
  learn.max_seconds = config.trainer.trial_seconds;
  const std::vector<Vector> starts = {s.entry, s.entry, s.entry + 0.3 * (s.target - s.entry)};

  auto fresh = sim::MakePlant(backend, scene.automaton, scene.world);
  auto used = sim::MakePlant(backend, scene.automaton, scene.world);
  const Subtask other = MakeSubtask(location == 0 ? 2 : 0);
  ValueFunction v_other(scene.automaton, other.location, config);
  v_other.SetTarget(other.target);
  for (int k = 0; k < 3; ++k) RunTrial(*used, v_other, other.goal, other.entry, config, learn);
  RunBatch(*used, value, s.goal, StartsAt(starts), config, learn, 2);  // and a batch of its own before

  const std::vector<BatchTrial> a = RunBatch(*fresh, value, s.goal, StartsAt(starts), config, learn, 1);
  const std::vector<BatchTrial> b = RunBatch(*used, value, s.goal, StartsAt(starts), config, learn, 3);
  ASSERT_EQ(a.size(), starts.size());
  ASSERT_EQ(b.size(), starts.size());
  for (std::size_t j = 0; j < starts.size(); ++j) {
    SCOPED_TRACE(j);
    ExpectSameTrial(a[j].result, b[j].result);
    EXPECT_TRUE(Same(a[j].weights, b[j].weights));
    // A worker's trial is the trial on a brand-new plant with a copy of V.
    auto brand_new = sim::MakePlant(backend, scene.automaton, scene.world);
    ValueFunction copy = value;
    const TrialResult r = RunTrial(*brand_new, copy, s.goal, starts[j], config, learn);
    ExpectSameTrial(a[j].result, r);
    EXPECT_TRUE(Same(a[j].weights, copy.weights()));
  }
  // Two trials from the same start learned the same, from the same weights.
  EXPECT_TRUE(Same(a[0].weights, a[1].weights));
  EXPECT_FALSE(Same(a[0].weights, value.weights()));
}

TEST_P(ParallelBatches, TrainingIgnoresTheMainPlantsHistoryInItsTrials) {
  // Only the greedy rollouts run on the caller's plant; on the analytic plant (no
  // history) the whole result must match, on Bullet at least the learning trials do:
  // the first batch's weights before any rollout of the caller's plant could feed back.
  const auto& [backend, location] = GetParam();
  const Subtask s = MakeSubtask(location);
  LearnerConfig config = BatchConfig(true);
  config.trainer.until_reached = false;
  config.trainer.keep_best = false;
  const Trained clean = Train(backend, s, config, 2);
  const Trained used = Train(backend, s, config, 2, /*warmup=*/true);
  EXPECT_TRUE(Same(clean.weights, used.weights));
  EXPECT_EQ(clean.result.samples, used.result.samples);
  if (backend == "analytic") ExpectSameTraining(clean.result, used.result);
}

TEST_P(ParallelBatches, BatchEndsWithTheSumOfTheTrialsChangesInOrder) {
  const auto& [backend, location] = GetParam();
  const auto& scene = CachedArm2dof();
  const Subtask s = MakeSubtask(location);
  LearnerConfig config = BatchConfig(true);
  config.trainer.until_reached = false;
  config.trainer.keep_best = false;
  config.trainer.random_starts = false;  // every trial from the entry: the starts are known here
  const Trained trained = Train(backend, s, config, 3);
  ASSERT_EQ(trained.result.trials, config.trainer.trials);

  ValueFunction value(scene.automaton, s.location, config);
  value.SetTarget(s.target);
  TrialOptions learn;
  learn.max_seconds = config.trainer.trial_seconds;
  auto plant = sim::MakePlant(backend, scene.automaton, scene.world);
  const std::vector<BatchTrial> batch =
      RunBatch(*plant, value, s.goal, StartsAt(std::vector<Vector>(config.trainer.trials, s.entry)), config, learn, 1);
  Vector w = value.weights();
  const Vector w0 = w;
  for (const BatchTrial& t : batch) w += t.weights - w0;
  EXPECT_TRUE(Same(trained.weights, w));
  long samples = 0;
  for (const BatchTrial& t : batch) samples += t.result.steps;
  EXPECT_EQ(trained.result.samples, samples);
}

TEST_P(ParallelBatches, OffIsTheSequentialLoopWhateverTheThreads) {
  const auto& [backend, location] = GetParam();
  const auto& scene = CachedArm2dof();
  const Subtask s = MakeSubtask(location);
  LearnerConfig config = BatchConfig(false);
  config.trainer.until_reached = false;
  config.trainer.keep_best = false;
  config.trainer.random_starts = false;
  const Trained one = Train(backend, s, config, 1);
  const Trained three = Train(backend, s, config, 3);
  ExpectSameTraining(one.result, three.result);
  EXPECT_TRUE(Same(one.weights, three.weights));
  // Online and in order on the one plant: trial j learns from trial j-1's weights.
  auto plant = sim::MakePlant(backend, scene.automaton, scene.world);
  ValueFunction value(scene.automaton, s.location, config);
  value.SetTarget(s.target);
  TrialOptions learn;
  learn.max_seconds = config.trainer.trial_seconds;
  for (int j = 0; j < config.trainer.trials; ++j) RunTrial(*plant, value, s.goal, s.entry, config, learn);
  EXPECT_TRUE(Same(one.weights, value.weights()));
  // And the parallel batch is a different rule (trials from the same weights).
  config.trainer.batches = "parallel";
  EXPECT_FALSE(Same(one.weights, Train(backend, s, config, 1).weights));
}

// Exploring trials (td.exploration.sigma > 0) draw their noise from a seed of their
// own, drawn in trial order: the same batch for any thread count, and not the batch
// without noise.
TEST_P(ParallelBatches, ExploringTrialsAreTheSameForOneTwoAndThreeThreads) {
  const auto& [backend, location] = GetParam();
  const Subtask s = MakeSubtask(location);
  LearnerConfig config = BatchConfig(true);
  config.trainer.keep_best = false;
  const Trained calm = Train(backend, s, config, 1);
  config.td.exploration.sigma = 0.5;
  const Trained one = Train(backend, s, config, 1);
  ASSERT_GT(one.result.trials, 0);
  EXPECT_FALSE(Same(one.weights, calm.weights));
  ExpectSameWithTwoAndThreeThreads(one, backend, s, config);
  // The sequential loop explores with the same seeds: the same for any thread count too.
  config.trainer.batches = "sequential";
  const Trained sequential = Train(backend, s, config, 1);
  ExpectSameTraining(sequential.result, Train(backend, s, config, 3).result);
}

// The gain actor (td.policy = gain_actor): its weights follow V's, its noise comes
// from each trial's own seed, so the weights it learns are the same for any thread
// count, sequential or parallel.
TEST_P(ParallelBatches, GainActorTrainsTheSameForOneTwoAndThreeThreads) {
  const auto& [backend, location] = GetParam();
  const Subtask s = MakeSubtask(location);
  LearnerConfig config = BatchConfig(true);
  config.trainer.keep_best = false;
  SetSettings(config, {{"td_policy", "gain_actor"}, {"exit_value", "worst"}});
  const Trained one = Train(backend, s, config, 1);
  ASSERT_GT(one.result.trials, 0);
  const auto& ha = CachedArm2dof().automaton;
  ValueFunction shape(ha, s.location, config);
  ASSERT_GT(shape.ActorSize(), 0);
  ASSERT_EQ(one.weights.size(), shape.RbfSize() + shape.ActorSize());
  EXPECT_GT(one.weights.tail(shape.ActorSize()).norm(), 0.0);  // the actor learned
  ExpectSameWithTwoAndThreeThreads(one, backend, s, config);
  config.trainer.batches = "sequential";
  const Trained sequential = Train(backend, s, config, 1);
  EXPECT_TRUE(Same(sequential.weights, Train(backend, s, config, 3).weights));
}

INSTANTIATE_TEST_SUITE_P(Plants, ParallelBatches,
                         ::testing::Combine(::testing::Values("analytic", "bullet"), ::testing::Values(0, 2)),
                         [](const auto& info) {
                           return std::get<0>(info.param) + "_z" + std::to_string(std::get<1>(info.param) + 1);
                         });

// A whole run: the trace (and its hash) with parallel_batches is the same for 1, 2 and
// 3 trial threads. A small budget keeps Bullet's run short.
class ParallelRun : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {};

TEST_P(ParallelRun, TraceIsTheSameForOneTwoAndThreeThreads) {
  const auto& [backend, file] = GetParam();
  const auto scene = scenes::LoadScene(testing::ScenePath(file));
  experiment::RunSpec spec;
  spec.scene = testing::ScenePath(file);
  spec.backend = backend;
  spec.seed = 3;
  spec.overrides = {{"parallel_batches", "true"}, {"early_stopping", "false"}, {"trials", "4"},
                    {"max_trials", "12"},         {"trial_seconds", "4"},       {"max_iterations", "2"}};
  experiment::ExecuteOptions options;
  options.trial_threads = 1;
  const experiment::RunOutput one = experiment::Execute(scene, spec, options);
  ASSERT_GT(one.result().td_samples, 0);
  for (int threads : {2, 3}) {
    SCOPED_TRACE(threads);
    options.trial_threads = threads;
    const experiment::RunOutput many = experiment::Execute(scene, spec, options);
    EXPECT_EQ(one.trace_hash, many.trace_hash);
    EXPECT_EQ(one.trace_text, many.trace_text);
    EXPECT_EQ(one.trajectory_text, many.trajectory_text);
    EXPECT_EQ(one.result().sim_steps, many.result().sim_steps);
    EXPECT_EQ(one.record.physics_steps, many.record.physics_steps);
  }
  // Every step is counted, on the run's plant or on a trial's own.
  long steps = 0;
  for (const auto& it : one.result().trace)
    for (const auto& sub : it.subtasks) steps += sub.steps;
  EXPECT_EQ(one.result().sim_steps, steps);
}

INSTANTIATE_TEST_SUITE_P(Scenes, ParallelRun,
                         ::testing::Values(std::make_tuple("analytic", "paper_arm2dof.yaml"),
                                           std::make_tuple("bullet", "paper_arm1dof.yaml"),
                                           std::make_tuple("bullet", "paper_arm2dof.yaml")),
                         [](const auto& info) {
                           std::string name = std::get<0>(info.param) + "_" + std::get<1>(info.param);
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

}  // namespace
}  // namespace anticipate::learning
