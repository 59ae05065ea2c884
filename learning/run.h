#pragma once
// One solve of a task (paper Alg. 3, corrected as docs/design.md says): the upper layer
// picks a sequence; per subtask, the subgoal policy (Eq. 9) picks the subgoal and
// Alg. 2 learns to reach it; Eq. 8 feeds the learned values back as SGA rewards;
// repeat until the final set is reached or a budget is spent.
//
// A Run owns everything one solve needs: the plant, the value store, the upper layer,
// the subgoal policy, the budget (iterations, simulated seconds) and the random
// streams. It shares the automaton and the SGA (immutable) with its caller.
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "learning/learner_config.h"
#include "learning/location_models.h"
#include "learning/outcomes.h"
#include "learning/route_feasibility.h"
#include "learning/subgoal_automaton.h"
#include "learning/budget.h"
#include "learning/subtask_trainer.h"
#include "learning/td_learner.h"
#include "learning/subgoal_policy.h"
#include "learning/upper_layer.h"
#include "learning/value_store.h"
#include "sim/plant.h"
#include "sim/trajectory.h"

namespace anticipate::learning {

// kNonFinite: the plant's state became non-finite; the run ended there (the reason
// names the step and the location; nothing non-finite is recorded).
enum class SolveStatus { kSolved, kIterationBudget, kTimeBudget, kNoSequence, kInfeasible, kNonFinite };
const char* ToString(SolveStatus status);

struct SubtaskRecord {
  int edge = -1;
  SubtaskOutcome outcome = SubtaskOutcome::kTimeOut;
  int trials = 0;
  long steps = 0;
  double seconds = 0;  // simulated, training and execution
  // Of `steps`: `samples` (learning trials) + validation (greedy rollouts of training,
  // the rest) + execution_steps (the recorded execution). Not in the trace.
  long execution_steps = 0;
  double execution_seconds = 0;
  double sample_seconds = 0;         // simulated seconds of the learning trials
  Vector entry;
  Vector target;       // empty where no subgoal was found
  Vector end;
  std::vector<LearningPoint> curve;  // greedy rollouts of training (TrainingResult::curve)
  long samples = 0;                  // TD samples of training
  bool restored = false;             // keep_best put back earlier weights
  double input_scale = 1;            // model_refit: Eq. 7's bound scale the execution ran with
  int refits = 0;                    // model_refit: greedy rollouts and the execution of this subtask that cut it
  // The location's held-row drift measured so far, this subtask's included
  // (LocationModels::HeldDrift: per invariant constraint, its units; empty: none yet).
  std::vector<double> held_drift;
};

struct IterationRecord {
  int iteration = 0;                  // 1-based
  std::vector<double> rewards;        // c per SGA edge (Eq. 8), as given to the upper layer
  std::vector<double> values;         // W per SGA state by value iteration on `rewards`, for every planner
  std::vector<int> sequence;          // SGA states
  std::map<int, Vector> subgoals;     // SGA state -> x_s chosen in this iteration
  std::vector<SubtaskRecord> subtasks;
};

struct SolveResult {
  SolveStatus status = SolveStatus::kIterationBudget;
  bool solved = false;
  int iterations = 0;
  std::vector<int> first_sequence;
  std::vector<int> sequence;          // of the last iteration
  std::map<int, Vector> subgoals;     // of the last iteration
  Vector final_state;                 // where the last execution ended
  int final_location = -1;
  double final_error = 0;             // |x - x_F|_inf against the final set's centre
  std::string infeasible_reason;      // kInfeasible: which route got farthest and which guard blocks it; kNonFinite: where
  // One accounting (docs/outputs.md): every control step is one plant step of
  // time_step s and is of one kind, learning (a TD trial: a sample), validation (a
  // greedy rollout of training) or execution (the recorded rollout of a subtask);
  // sim_steps = td_samples + validation_steps + execution_steps, and likewise for
  // seconds. The trajectory is the last iteration's execution: last_execution_steps
  // steps, one row each plus one end row per executed subtask that took a step.
  long sim_steps = 0;                 // plant steps, all trials and rollouts
  long td_samples = 0;                // TD samples: control steps of learning trials (no rollouts)
  double sim_seconds = 0;             // simulated seconds, all trials and rollouts
  double td_seconds = 0;              // of the learning trials
  long validation_steps = 0;          // greedy rollouts of training
  double validation_seconds = 0;
  long execution_steps = 0;           // executions, every iteration
  double execution_seconds = 0;
  long last_execution_steps = 0;      // the last iteration's execution (the trajectory)
  double last_execution_seconds = 0;
  std::vector<IterationRecord> trace;
  std::vector<sim::TrajectoryPoint> trajectory;  // the last iteration's execution
};

// Where a run is, for a progress line: reported when a subtask starts and after each
// of its trials and rollouts.
struct RunProgress {
  int iteration = 0;         // 1-based, the one running
  int max_iterations = 0;    // config.budget.max_iterations
  int subtask = 0;           // 0-based index in the iteration's sequence
  int subtasks = 0;          // subtasks of the sequence
  int edge = -1;             // SGA edge of the subtask
  int trials = 0;            // its learning trials so far
  long steps = 0;            // plant steps of the run so far, all trials and rollouts
  double sim_seconds = 0;    // simulated seconds of the run so far
};

// The random streams of a run, one per purpose, each derived from (seed, purpose), so
// that a change in how often one consumer draws does not shift another's draws.
enum class RngPurpose : std::uint64_t { kPlanner = 1, kSubgoals = 2, kTrialStarts = 3, kFeatures = 4 };
sim::Rng MakeStream(std::uint64_t seed, RngPurpose purpose);

class Run {
 public:
  // `automaton` and `sga` (built from it) are shared and never changed; they may be
  // aliasing pointers into an object owning both. The run owns `plant`, which must
  // simulate `automaton`. The planner is made by name (config.upper.planner) from the
  // upper-layer registry, the subgoal policy from config (SubgoalPolicyName).
  // Throws std::invalid_argument on an invalid config. With config.upper.routes = model_feasible the
  // routes are checked here, unless `routes` (the same automaton's report for a
  // horizon of config.trainer.trial_seconds, shared by the runs of a sweep) is given.
  Run(std::shared_ptr<const sim::HybridAutomaton> automaton, std::shared_ptr<const SubgoalAutomaton> sga,
      LearnerConfig config, std::uint64_t seed, std::unique_ptr<sim::Plant> plant,
      std::shared_ptr<const FeasibilityReport> routes = nullptr);

  // One higher-layer iteration: plan, then choose, learn and execute each subtask of
  // the sequence until one fails or sF is reached. Must not be called once Done().
  const IterationRecord& Iterate();
  // Solved, no sequence, or a budget spent.
  bool Done() const { return done_; }
  // Iterates until Done(); `on_iteration`, if set, is called after each iteration.
  SolveResult Solve(const std::function<void(const IterationRecord&)>& on_iteration = {});
  // All iterations so far (status, totals, trace, last trajectory).
  const SolveResult& Result() const { return result_; }

  // Called with every trial and rollout of every subtask (iteration from 1, SGA edge,
  // trial index within the subtask, its trajectory). For --frames-all.
  using TrialCallback =
      std::function<void(int iteration, int edge, int trial, const std::vector<sim::TrajectoryPoint>&)>;
  void SetTrialCallback(TrialCallback callback) { on_trial_ = std::move(callback); }
  // How many learning trials of a batch run at once with config.trainer.batches = parallel (>= 1;
  // ignored without it). A resource, not a setting: the result is the same for any.
  void SetTrialThreads(int threads) { trial_threads_ = std::max(1, threads); }
  // A stop request (not owned): once *stop is true, Iterate() throws sim::Stopped
  // within one control step, and the run is not to be used further. Observing only:
  // the result is the same with or without it.
  void SetStopFlag(const std::atomic<bool>* stop) {
    stop_ = stop;
    subgoals_->SetStopFlag(stop);
  }
  using ProgressCallback = std::function<void(const RunProgress&)>;
  void SetProgressCallback(ProgressCallback callback) { on_progress_ = std::move(callback); }

  // The value function learned for an SGA edge (null if none yet). For plots.
  const ValueFunction* ValueOf(int edge) const { return values_.ValueOf(edge); }
  const ValueStore& values() const { return values_; }
  const LearnerConfig& config() const { return config_; }
  const SubgoalAutomaton& sga() const { return *sga_; }
  // The plant, owned by the run; valid while the run lives.
  sim::Plant& plant() { return *plant_; }
  // Fixed physics steps of trials that ran on plants of their own (parallel_batches):
  // plant().Physics() does not count them.
  long OtherPhysicsSteps() const { return other_physics_steps_; }

 private:
  void UpdateTotals();  // final_error, sim_steps, sim_seconds of result_

  std::shared_ptr<const sim::HybridAutomaton> automaton_;
  std::shared_ptr<const SubgoalAutomaton> sga_;
  LearnerConfig config_;
  std::unique_ptr<sim::Plant> plant_;
  ValueStore values_;
  std::unique_ptr<UpperLayer> upper_;
  std::unique_ptr<SubgoalPolicy> subgoals_;
  // One stream per purpose (MakeStream): the planner's sequences, Eq. 9 sampling and
  // tie-breaks, random trial starts.
  sim::Rng planner_rng_, subgoal_rng_, start_rng_;
  // Budget and progress.
  long steps_before_;
  SimBudget budget_;  // simulated seconds (config.budget.max_sim_seconds)
  bool done_ = false;
  SolveResult result_;
  // Eq. 8's record per edge.
  std::vector<bool> tried_;      // executed at least once
  std::vector<bool> failed_;     // the last execution missed its subgoal
  std::vector<int> failures_;    // consecutive failed executions (config.upper.repeated_failures)
  // What the run learned of each location's plant (the refit's bound scale, the held-row
  // drift): one owner, consulted by each new subtask's V and by the subgoal policy.
  std::unique_ptr<LocationModels> models_;
  std::vector<Vector> entries_;  // entry state of the last execution
  // config.upper.routes = model_feasible: the SGA sequences the linear model can realise, how often
  // each failed, and the rewards it last failed under (not planned again unchanged).
  std::vector<std::vector<int>> routes_;
  std::vector<int> route_failures_;
  std::vector<std::vector<double>> failed_under_;
  TrialCallback on_trial_;
  const std::atomic<bool>* stop_ = nullptr;
  ProgressCallback on_progress_;
  int trial_threads_ = 1;
  long other_steps_ = 0, other_physics_steps_ = 0;  // TrainingResult::other_plant_*, summed
};

}  // namespace anticipate::learning
