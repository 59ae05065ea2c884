#pragma once
// The value functions of a run, one per key: per SGA edge with config.value.per_edge, else
// per SGA state the edge leads to (so subtasks ending at one subgoal share V).
// Created on first use; weights persist across iterations (warm starts).
#include <map>
#include <memory>

#include "learning/learner_config.h"
#include "learning/subgoal_automaton.h"
#include "learning/value_function.h"

namespace anticipate::learning {

class ValueStore {
 public:
  // Keeps references to `automaton` and `sga`; both must outlive the store (a Run
  // holds them by shared_ptr). `config` is copied. `seed` (the run's, through its
  // own stream) draws each value function's random features from (seed, key), so a
  // key's features do not depend on the order the keys are first used in.
  ValueStore(const sim::HybridAutomaton& automaton, const SubgoalAutomaton& sga, const LearnerConfig& config,
             std::uint64_t seed = 0);

  // The key `edge`'s value function is stored under.
  int KeyOf(int edge) const { return per_edge_ ? edge : sga_.edges[edge].to; }
  // V for `edge`, made (zero weights, no target) in the edge's location if absent.
  ValueFunction& ValueFor(int edge);
  // V for `edge`, or null if none was made yet.
  const ValueFunction* ValueOf(int edge) const;
  // Number of value functions made so far.
  int Size() const { return static_cast<int>(values_.size()); }

 private:
  const sim::HybridAutomaton& automaton_;
  const SubgoalAutomaton& sga_;
  LearnerConfig config_;
  bool per_edge_;
  std::uint64_t seed_;
  std::map<int, std::unique_ptr<ValueFunction>> values_;  // by key
};

}  // namespace anticipate::learning
