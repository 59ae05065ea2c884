#pragma once
// The hierarchical learner (paper Alg. 3, corrected as DESIGN.md says): value
// iteration on the SGA picks a sequence; per subtask, Eq. 9 picks the subgoal and
// Alg. 2 learns to reach it; Eq. 8 feeds the learned values back as SGA rewards;
// repeat until the final set is reached or a budget is spent.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "learning/learner_config.h"
#include "learning/subgoal_automaton.h"
#include "learning/td_learner.h"
#include "learning/value_function.h"
#include "sim/plant.h"

namespace anticipate::learning {

enum class SolveStatus { kSolved, kIterationBudget, kTimeBudget, kNoSequence };
const char* ToString(SolveStatus status);

struct SubtaskRecord {
  int edge = -1;
  std::string outcome;  // "reached", "not reached: time out", "no candidate", ...
  int trials = 0;
  long steps = 0;
  double seconds = 0;
  Vector entry;
  Vector target;
  Vector end;
};

struct IterationRecord {
  int iteration = 0;                  // 1-based
  std::vector<double> rewards;        // c per SGA edge, as used by Alg. 1
  std::vector<double> values;         // W per SGA state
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
  long sim_steps = 0;                 // plant steps, all trials and rollouts
  double sim_seconds = 0;             // simulated seconds, all trials and rollouts
  std::vector<IterationRecord> trace;
  std::vector<TrajectoryPoint> trajectory;  // the last iteration's execution
};

class HierarchicalLearner {
 public:
  // Keeps references to `automaton` and `sga`; both must outlive the learner.
  HierarchicalLearner(const sim::HybridAutomaton& automaton, const SubgoalAutomaton& sga, LearnerConfig config,
                      std::uint64_t seed);

  // Runs Alg. 3 on `plant`. `on_iteration`, if set, is called after each iteration.
  SolveResult Solve(sim::Plant& plant, const std::function<void(const IterationRecord&)>& on_iteration = {});

  // Called with every trial and rollout of every subtask (iteration from 1, SGA edge,
  // trial index within the subtask, its trajectory). For --frames-all.
  using TrialCallback = std::function<void(int iteration, int edge, int trial, const std::vector<TrajectoryPoint>&)>;
  void SetTrialCallback(TrialCallback callback) { on_trial_ = std::move(callback); }

  // The value function learned for an SGA edge (null if none yet). For plots.
  const ValueFunction* ValueOf(int edge) const;

 private:
  int KeyOf(int edge) const { return config_.per_edge ? edge : sga_.edges[edge].to; }
  ValueFunction& ValueFor(int edge);
  SubtaskGoal GoalOf(int edge, const Vector& target) const;
  // Eq. 9 for the subgoal ending `edge`, with `next` the edge after it (-1 if none).
  bool ChooseSubgoal(int edge, int next, const Vector& origin, const Matrix& basis, Vector& subgoal);

  const sim::HybridAutomaton& automaton_;
  const SubgoalAutomaton& sga_;
  LearnerConfig config_;
  sim::Rng rng_;
  std::map<int, std::unique_ptr<ValueFunction>> values_;  // by key
  std::vector<bool> tried_;        // per edge: executed at least once
  std::vector<bool> failed_;       // per edge: the last execution missed its subgoal
  std::vector<Vector> entries_;    // per edge: entry state of the last execution
  std::vector<int> attempts_, successes_;  // per edge: executions, and those that reached (DiRL)
  TrialCallback on_trial_;
};

}  // namespace anticipate::learning
