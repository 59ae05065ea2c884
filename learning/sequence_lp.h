#pragma once
// Anticipation over a whole sequence of subtasks: a linear program over the subgoal
// states of a planned SGA sequence, posed on the automaton's linear model, that says
// whether the sequence can be realised from the actual entry at all, and where each
// subtask should end so that every later one stays possible.
//
// Each step i runs location z_i from its entry e_i (e_0 the given entry, e_i the
// reset of the previous end) to an end y_i in the guard of its transition (or in the
// final set). What z_i can do from e_i is modelled linearly:
// - integrator flows (A = 0): y = e + c t + B w with 0 <= t <= horizon and
//   |w_j| <= umax_j t (w the integrated input): exact for these flows;
// - other flows: a zero-order-hold transcription with `knots` steps over `horizon`
//   s, inputs within their bounds and the invariant held at every knot.
// Coordinates a location cannot move therefore keep what its entry gives them, and
// a later guard's demand on them reaches back to the subtask that still can move
// them. Guards, the next invariant's constraints and the final set are shrunk by a
// margin, a fraction s of each slab's half-width (every slab its own s), and each s is maximised (up to
// `margin_cap`) before the motion is minimised, so subgoals keep away from faces;
// for flows with A != 0 the drift A y + c at an end is kept small too (a double
// integrator arrives nearly at rest rather than sweeping through its subgoal).
// The solver is COIN-OR CLP.
#include <atomic>
#include <map>
#include <optional>
#include <utility>
#include <string>
#include <vector>

#include "sim/hybrid_automaton.h"

namespace anticipate::learning {

using sim::Vector;

struct SequenceStep {
  int location = -1;
  int transition = -1;  // taken at the end of the step; -1: the step ends in the final set
};

struct SequenceLpOptions {
  double horizon = 10.0;      // s a subtask may take (the learner's trial_seconds)
  int knots = 40;             // transcription steps for flows with A != 0
  double margin_cap = 1.0;    // largest margin sought, as a fraction of a slab's half-width (1: its middle)
  double margin_weight = 1e3; // objective weight of the margin against the motion
  double min_margin = 0.0;    // a plan with a smaller margin counts as infeasible
  double drift_weight = 100;  // objective weight of |A y + c| at ends of flows with A != 0 (state units / s)
  // Measured deviation of the plant from the model, per location and invariant
  // constraint (in a.x's units; index [location][constraint], missing = none): where a
  // next invariant's slab is entered, its margin is at least `deviation_factor` times
  // this (up to margin_cap), before margins are maximised as usual.
  std::vector<std::vector<double>> invariant_deviation;
  double deviation_factor = 2.0;
  // Not owned: read before each LP. Once true, PlanSequenceLp throws sim::Stopped, so
  // that a route check of many LPs (seconds on a 6-D task) ends at a stop request.
  const std::atomic<bool>* stop = nullptr;
};

struct SequenceLpResult {
  bool feasible = false;
  double margin = 0;              // the smallest s of the solution (fraction of half-widths)
  std::vector<double> step_margins;  // the smallest s per step (+inf where a step has none)
  std::vector<Vector> subgoals;   // y_i per step (before the step's reset)
  int blocking_step = -1;         // infeasible: the first step whose end no plan meets
  std::string reason;             // infeasible: which guard (or final set) blocks, in words
  bool solver_failed = false;     // not proven infeasible: the LP could not be solved (reason says why)
};

// Whether prefixes of the step lists planned so far have a plan (margins not
// demanded), keyed by (location, transition) per step. For many plans from one entry
// with one set of options (CheckRoutes): routes share prefixes, and a prefix's verdict
// does not depend on what follows it.
struct PrefixVerdicts {
  std::map<std::vector<std::pair<int, int>>, bool> feasible;
};

// Plans `steps` from `entry` (a state of steps[0].location). With `first_end`, the
// end of step 0 is fixed there (to test one Eq. 9 candidate: can the rest follow?).
// With `last_end`, the end of the last step is fixed there, with no margin sought for
// it (a window of a longer sequence that ends on a point of an earlier plan, from
// which that plan's rest still holds). With `prefixes` (and neither end fixed), an
// infeasible plan's blocking prefix is looked up there before it is solved, and found
// verdicts are added. Throws std::invalid_argument on a malformed step list.
SequenceLpResult PlanSequenceLp(const sim::HybridAutomaton& automaton, const std::vector<SequenceStep>& steps,
                                const Vector& entry, const SequenceLpOptions& options,
                                const std::optional<Vector>& first_end = std::nullopt,
                                const std::optional<Vector>& last_end = std::nullopt,
                                PrefixVerdicts* prefixes = nullptr);

// A point of `set`, or none when it is empty (an LP: exact where rejection sampling
// misses thin slabs such as "the ball is in the gripper" in many dimensions).
std::optional<Vector> PointIn(const sim::Polytope& set);

}  // namespace anticipate::learning
