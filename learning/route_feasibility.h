#pragma once
// Which routes through the subgoal automaton the linear model can realise: every
// simple SGA path from s0 to sF (up to a count), each checked by the sequence LP
// from the task's initial state. A task none of whose routes passes is infeasible
// in the model, and the check says which guard blocks the most promising route.
#include <string>
#include <vector>

#include "learning/sequence_lp.h"
#include "learning/subgoal_automaton.h"

namespace anticipate::learning {

// The LP steps of an SGA state sequence (s0 ... sF).
std::vector<SequenceStep> StepsOf(const SubgoalAutomaton& sga, const std::vector<int>& sequence);

struct RouteCheck {
  std::vector<int> sequence;  // SGA states
  SequenceLpResult plan;
};

struct FeasibilityReport {
  double horizon = 0;                  // the options' horizon it was checked with, s
  bool feasible = false;
  int routes_checked = 0;
  bool truncated = false;              // more simple paths exist than were checked
  std::vector<RouteCheck> feasible_routes;  // shortest first, then in search order
  std::string blocked_by;              // infeasible: the reason of the route that got farthest
};

// Simple paths are enumerated shortest first (by length, then depth-first in edge
// order); at most `max_routes` are checked, so a truncated check still has the shortest.
FeasibilityReport CheckRoutes(const sim::HybridAutomaton& automaton, const SubgoalAutomaton& sga,
                              const SequenceLpOptions& options, int max_routes = 2000);

}  // namespace anticipate::learning
