#pragma once
// Alg. 2's driver for one subtask, as named stages (Box2D's solver stages): the
// training schedule around the TD trials of learning/td_learner.h.
//
//   Validate   a greedy rollout (no learning) from the entry: a point of the learning
//              curve and, with keep_best, a candidate for Restore;
//   Refit      model_refit: a failed greedy rollout cuts the location's input bound
//              (RefitInputScale); ValidateRefitting reruns the rollout at once with
//              the cut bound (up to kRefitRollouts times) and undoes a cut after which
//              the rerun got no further;
//   Batch      config.trainer.trials TD trials, one after another, or with parallel_batches
//              all from the batch's starting weights on plants of their own;
//   Restore    keep_best: where the last rollout missed and an earlier one reached,
//              the weights (and bound) of the best reaching one.
//
// Train runs them in Alg. 2's order: without td_learning only Validate (refitting)
// and Restore; with early_stopping or keep_best a Validate before the first batch
// (early_stopping ends there when it reaches); then Batch and Validate alternately,
// once, or with train_until_reached until a rollout reaches or max_trials is spent.
// Every trial and rollout is charged to the run's SimBudget; none starts once it is
// spent, or once one ended on a non-finite state (TrainingResult::non_finite).
#include <atomic>
#include <functional>

#include "learning/budget.h"
#include "learning/td_learner.h"

namespace anticipate::learning {

inline constexpr int kRefitRollouts = 4;
using TrialObserver = std::function<void(const std::vector<TrajectoryPoint>&)>;

// Only observes a training: a stop request (every trial and rollout throws
// sim::Stopped within a control step once *stop is true) and the counts after each
// trial and rollout; neither changes what is learned.
struct TrainingWatch {
  const std::atomic<bool>* stop = nullptr;                 // not owned
  std::function<void(int trials, long steps)> on_progress;  // learning trials and plant steps so far
};

class SubtaskTrainer {
 public:
  // Keeps references to every argument, which must outlive the trainer; `value` is
  // trained in place and `budget` charged. `rng` draws the random starts (the run's
  // trial-start stream). `on_trial`, where set, receives every trial's and rollout's
  // trajectory. `threads` (>= 1) trials of a parallel batch run at once; the result is
  // the same for any number.
  SubtaskTrainer(sim::Plant& plant, ValueFunction& value, const SubtaskGoal& goal, const Vector& entry,
                 const LearnerConfig& config, sim::Rng& rng, SimBudget& budget, TrialObserver on_trial = {},
                 int threads = 1, TrainingWatch watch = {});

  // The stages in order (above); call once.
  TrainingResult Train();

 private:
  void Validate();
  bool Refit(const TrialResult& failed);  // true if it cut the bound
  void ValidateRefitting();
  void Batch();
  void SequentialBatch();
  void ParallelBatch();
  TrainingResult Restore();
  // Totals, budget, observer, progress; `learning`: r is a learning trial not yet
  // counted in out_.trials.
  void Account(const TrialResult& r, bool learning);
  void Learned(const TrialResult& r);     // a learning trial's samples and TD error
  // No trial or rollout starts once the budget is spent or a state became non-finite.
  bool Halted() const { return budget_.Spent() || out_.non_finite; }

  sim::Plant& plant_;
  ValueFunction& value_;
  const SubtaskGoal& goal_;
  const Vector& entry_;
  const LearnerConfig& config_;
  SimBudget& budget_;
  TrialObserver on_trial_;
  int threads_;
  TrainingWatch watch_;
  std::vector<Vector> starts_;  // random_starts: uniform states reachable from the entry
  std::vector<std::uint64_t> exploration_seeds_;  // per learning trial (td.exploration.sigma > 0)
  // Learning trial `trial` (0-based, over the subtask): its start state, noise seed and
  // whether it explores; the same in a sequential and a parallel batch.
  TrialStart StartOf(int trial) const;
  TrialOptions learn_, greedy_;
  std::vector<TrajectoryPoint> recorded_;
  TrainingResult out_;
  double batch_td_ = 0;  // sum of |delta| over the current batch's steps
  long batch_steps_ = 0;
  // keep_best: the best greedy rollout so far and what it ran with.
  bool have_best_ = false;
  LearningPoint best_;
  Vector best_weights_;
  double best_scale_ = 1;
  TrialResult best_rollout_;
};

// One SubtaskTrainer's Train().
TrainingResult TrainSubtask(sim::Plant& plant, ValueFunction& value, const SubtaskGoal& goal, const Vector& entry,
                            const LearnerConfig& config, sim::Rng& rng, SimBudget& budget,
                            const TrialObserver& on_trial = {}, int threads = 1, const TrainingWatch& watch = {});

}  // namespace anticipate::learning
