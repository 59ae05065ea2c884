#pragma once
// The subtask trainer's settings (Alg. 2's schedule and its stages); read by
// learning/subtask_trainer.cpp.
#include <string>
#include <vector>

#include "learning/setting.h"

namespace anticipate::learning {

// The batch strategies `batches` may name.
const std::vector<std::string>& BatchStrategyNames();

struct TrainerSettings {
  int trials = 10;
  double trial_seconds = 10.0;
  double reach_tolerance = 0.01;
  double stall_seconds = 0;  // s; 0: off
  bool td_learning = true;
  bool random_starts = false;
  bool until_reached = false;
  int max_trials = 10;
  bool early_stopping = false;
  bool keep_best = false;
  bool model_refit = false;
  std::string batches = "sequential";

  template <class V>
  void Serialize(V& v) {
    v.Visit("trials", trials, "N: training trials per subtask (per batch with until_reached)", "trials");
    v.Visit("trial_seconds", trial_seconds, "P: length of one trial, s", "trial_seconds");
    v.Visit("reach_tolerance", reach_tolerance, "subgoal reached: max-norm distance to it at most this, state units", "reach_tolerance");
    v.Visit("stall_seconds", stall_seconds, "a learning trial ends once it has gone this long without coming one reach tolerance closer to its subgoal (max over coordinates) than it had been: a trial stalled short of the subgoal, resting or chattering, spends samples on what its first moments there taught; greedy rollouts still run P; 0: every trial runs P", "stall_seconds");
    v.Visit("td_learning", td_learning, "TD trials (Alg. 2) at all; false: every subtask runs V's greedy law as it stands (with the model prior: the model alone), an ablation, not a deviation", "td_learning");
    v.Visit("random_starts", random_starts, "trials after the first start from uniform states reachable from the entry", "random_starts");
    v.Visit("until_reached", until_reached, "greedy rollout after every batch of trials; stop at the first that reaches (or max_trials)", "train_until_reached");
    v.Visit("max_trials", max_trials, "training trials per subtask at most, with until_reached (and the random starts drawn); >= trials", "max_trials");
    v.Visit("early_stopping", early_stopping, "a greedy rollout before training too: a value function that already reaches is not trained", "early_stopping");
    v.Visit("keep_best", keep_best, "every greedy rollout (one before training too) validates the weights it ran with; where the last one misses and an earlier one reached, training ends with the best reaching weights", "keep_best");
    v.Visit("model_refit", model_refit, "a greedy rollout that fails refits, by least squares on its transitions, the inputs' realised gain and how what the model holds constant (a carried object's lag, a coordinate the location cannot move) moves with them; the location's input bound is cut until the refit model keeps that within half its room in the invariant or the subtask's tolerance", "model_refit");
    v.Visit("batches", batches, "how a batch's trials learn: sequential (each from the last's weights, the paper) or parallel (every trial learns online from the weights the batch started with, on a fresh plant of its own, so trials can run in parallel, `solve --threads`; the batch ends with the weights plus every trial's change, summed in trial order). Flat alias parallel_batches = true/false");
  }
  void Validate() const;  // learning/subtask_trainer.cpp
};

}  // namespace anticipate::learning
