#pragma once
// The subgoal policy: which x_s each subtask of a sequence aims at (paper Eq. 9 and
// the default's refinements), and whether the subtask is worth learning at all.
// Implementations (learning/subgoal_policy.cpp):
//   "whole_guard"  the paper: Eq. 9 over the whole guard, per subtask
//   "reachable"    Eq. 9 over guard ∩ {entry + what the location can move}, after a
//                  backward pass over each new sequence that sets every subtask's
//                  target from the end, so that Eq. 9's V_next already aims at this
//                  sequence
//   "sequence"     the default (config.subgoals.policy = sequence): all subgoals of the rest of
//                  the sequence at once, from the actual entry, by the sequence LP
//                  (learning/sequence_lp.h): consistent with what each location can
//                  reach and what later guards demand, centred in guards and next
//                  invariants; Eq. 9's V_next then ranks sampled candidates, and one
//                  that beats the LP's point wins if the LP can still realise the rest
//                  from it
// The two Eq. 9 policies veto a subgoal the linear model puts out of reach where
// config.subgoals.eq9.skip_unreachable; the sequence policy never does.
// A policy that plans all subgoals of a sequence at once does so in BeginSequence and
// hands them out in Choose. To add one: implement SubgoalPolicy, add it to the registry
// in subgoal_policy.cpp.
#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "learning/learner_config.h"
#include "learning/location_models.h"
#include "learning/route_feasibility.h"
#include "learning/subgoal_automaton.h"
#include "learning/td_learner.h"
#include "learning/value_store.h"

namespace anticipate::learning {

struct SubgoalDecision {
  bool found = false;   // false: no candidate (SubtaskOutcome::kNoCandidate); the rest is unset
  Vector target;        // x_s, inside the edge's guard (the final set's centre into sF)
  SubtaskGoal goal;     // where the subtask counts as done
  bool vetoed = false;  // the model puts `target` out of reach from the entry (kModelUnreachable)
  bool no_plan = false; // with !found: the sequence LP cannot realise the rest from this entry (kNoPlan)
};

class SubgoalPolicy {
 public:
  virtual ~SubgoalPolicy() = default;
  // A new execution of `edges` (SGA edges s0 -> .. -> sF) starts at `entry`. May set
  // targets in `values` ahead of execution. `rng`: the run's subgoal stream.
  virtual void BeginSequence(const std::vector<int>& /*edges*/, const Vector& /*entry*/, ValueStore& /*values*/,
                             sim::Rng& /*rng*/) {}
  // The subgoal for edges[index], whose subtask starts at `entry` now. Does not set
  // the target in `values` (the run does, also for a vetoed one).
  virtual SubgoalDecision Choose(const std::vector<int>& edges, int index, const Vector& entry, ValueStore& values,
                                 sim::Rng& rng) = 0;
  // The routes the model can realise from the task's entry, with their plans, as the
  // run's route check found them (config.upper.routes = model_feasible). A policy may take a route's
  // plan from there rather than solve the same LP again.
  virtual void KnowRoutes(std::shared_ptr<const FeasibilityReport> /*routes*/) {}
  // What the run has learned of each location's plant (not owned; the Run's, which
  // outlives the policy): a policy may size margins by the measured held-row drift.
  virtual void UseLocationModels(const LocationModels* /*models*/) {}
  // A stop request (not owned; Run::SetStopFlag): a policy that solves LPs passes it to
  // them (SequenceLpOptions::stop), so that a choice taking seconds ends at a stop.
  virtual void SetStopFlag(const std::atomic<bool>* /*stop*/) {}
};

// Makes the policy `name` for `automaton` and `sga` (kept by reference; both must
// outlive it). Throws std::invalid_argument for an unknown name.
std::unique_ptr<SubgoalPolicy> MakeSubgoalPolicy(const std::string& name, const sim::HybridAutomaton& automaton,
                                                 const SubgoalAutomaton& sga, const LearnerConfig& config);
std::vector<std::string> SubgoalPolicyNames();  // "whole_guard", "reachable", "sequence"

// Where the subtask of `edge` aiming at `target` ends: within the tolerance
// (config.trainer.reach_tolerance, or a variable's own) of `target` and inside the guard; into
// sF, inside the final set and within its half-widths in what the location cannot move.
SubtaskGoal GoalOf(const sim::HybridAutomaton& automaton, const SgaEdge& edge, const Vector& target,
                   const LearnerConfig& config);

}  // namespace anticipate::learning
