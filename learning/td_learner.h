#pragma once
// Continuous-time TD learning within one location (paper Sec. 3.2, Alg. 2, after
// Doya 2000): Euler-discretised TD error (Eq. 5), residual-gradient weight update
// (Eq. 6), value-gradient policy (Eq. 7). Runs on any sim::Plant.
#include <atomic>
#include <cstdint>
#include <functional>
#include <vector>

#include "learning/model_refit.h"
#include "learning/value_function.h"
#include "sim/plant.h"
#include "sim/simulator.h"
#include "sim/trajectory.h"

namespace anticipate::learning {

// Where a subtask ends: within `tolerance` of the target x_s in every coordinate and inside
// `set` (the guard of the transition it leads to, or the final set).
struct SubtaskGoal {
  Vector target;
  sim::Polytope set;
  Vector tolerance;  // per coordinate, state units

  bool Reached(const Vector& x) const;
  // max over coordinates of |x - target| / tolerance; infinite for a non-finite or
  // mis-sized x (the worst, not incomparable).
  double Distance(const Vector& x) const;
};

using sim::TrajectoryPoint;

// What td.exit may name: stay, worst.
const std::vector<std::string>& ExitValueNames();

struct TrialResult {
  sim::RolloutEnd end = sim::RolloutEnd::kTimeOut;  // a trial ends as the rollout it is
  double seconds = 0;  // simulated
  long steps = 0;
  Vector state;        // last state (before any reset)
  double mean_abs_td = 0;  // mean |delta| over the trial
  // Per invariant constraint a.x in [lo, hi] of the location (in its order): the
  // largest |a.x(t) - a.x(0)| over the trial where the linear model says a.x stays
  // constant (a carried object's lag, in a.x's units); 0 for the others.
  std::vector<double> constant_drift;
  // With config.trainer.model_refit: the least-squares fit of the trial's transitions
  // (learning/model_refit.h); empty otherwise.
  InputResponse response;
};

struct TrialOptions {
  bool learn = true;
  double max_seconds = 10;
  // > 0: the trial ends (sim::RolloutEnd::kStalled) once it has gone this long, s,
  // without coming a whole goal.tolerance closer to goal.target (max over coordinates,
  // in tolerances) than it had been.
  double stall_seconds = 0;
  double time_offset = 0;                    // added to recorded times
  std::vector<TrajectoryPoint>* record = nullptr;  // not owned; appended to
  const std::atomic<bool>* stop = nullptr;         // not owned; sim::RolloutOptions::stop
  // Seeds this trial's exploration noise (learning trials, config.td.exploration.sigma > 0).
  std::uint64_t exploration_seed = 0;
  // false: this learning trial follows Eq. 7 without the noise (td.exploration.alternate).
  bool explore = true;
};

// One trial from x0 in V's location: a sim::Rollout with the control law of V until
// the goal is reached, the invariant is left or time runs out, updating V's weights
// after every step when options.learn.
TrialResult RunTrial(sim::Plant& plant, ValueFunction& value, const SubtaskGoal& goal, const Vector& x0,
                     const LearnerConfig& config, const TrialOptions& options);

// One point of a subtask's learning curve: a greedy rollout from the entry after
// `trials` learning trials.
struct LearningPoint {
  int trials = 0;           // learning trials before this rollout
  long samples = 0;         // TD samples (control steps of those trials)
  bool reached = false;     // the rollout reached the subgoal
  double distance = 0;      // its end's distance to x_s: max over coordinates of |x - x_s| / tolerance
  double mean_abs_td = 0;   // mean |delta| per step over the batch of trials before it (0: none)
};

struct TrainingResult {
  bool reached = false;   // by the final greedy rollout from the entry (or the kept one)
  int trials = 0;         // learning trials run
  long steps = 0;         // plant steps, learning and rollouts
  long samples = 0;       // TD samples: control steps of learning trials
  double seconds = 0;     // simulated seconds, learning and rollouts
  double sample_seconds = 0;  // of `seconds`, those of learning trials (the samples')
  TrialResult rollout;    // the final greedy rollout (no learning) from the entry (or the kept one)
  std::vector<LearningPoint> curve;  // one point per greedy rollout, in order
  bool restored = false;  // config.trainer.keep_best put back weights of an earlier, better rollout
  double input_scale = 1;  // config.trainer.model_refit: the input-bound scale V ended with (ValueFunction::InputScale)
  int refits = 0;         // greedy rollouts whose refit cut the bound
  // Of `steps`, those taken on plants of their own (config.trainer.batches = parallel), which the
  // caller's plant does not count; and their fixed physics steps (0 without physics).
  long other_plant_steps = 0;
  long other_plant_physics_steps = 0;
  // A trial or rollout whose state became non-finite: training stopped there.
  // non_finite_step: its step (1-based) within that trial; non_finite_from: the last finite state.
  bool non_finite = false;
  long non_finite_step = 0;
  Vector non_finite_from;
};

// Alg. 2's schedule around these trials (validation, refit, batches, restore) is
// learning/subtask_trainer.h.

// Where and how one learning trial of a batch starts: its start state, and what of
// TrialOptions differs from trial to trial (the exploration noise's seed and whether it
// explores at all, td.exploration.alternate).
struct TrialStart {
  Vector x0;
  std::uint64_t exploration_seed = 0;
  bool explore = true;
};
// Starts at each of `states`, with TrialStart's defaults for the rest.
std::vector<TrialStart> StartsAt(const std::vector<Vector>& states);
// `options` with `start`'s per-trial fields (its noise seed, whether it explores).
TrialOptions ForTrial(TrialOptions options, const TrialStart& start);

// One batch of config.trainer.batches = parallel: trial j of `starts` learns from `value`'s
// weights on a plant of its own (plant.Fresh(), or `plant` itself where that is null,
// in order), `threads` at a time, with `options` and its own TrialStart. Returns each
// trial's result and final weights, in the order of `starts`; `value` is not changed.
// `records`, where not null, receives each trial's trajectory (resized to starts.size()).
struct BatchTrial {
  TrialResult result;
  Vector weights;
  bool own_plant = false;   // ran on a fresh plant, not on the caller's
  long physics_steps = 0;   // that plant's fixed physics steps (0 without physics)
};
std::vector<BatchTrial> RunBatch(sim::Plant& plant, const ValueFunction& value, const SubtaskGoal& goal,
                                 const std::vector<TrialStart>& starts, const LearnerConfig& config,
                                 const TrialOptions& options, int threads,
                                 std::vector<std::vector<TrajectoryPoint>>* records = nullptr);

}  // namespace anticipate::learning
