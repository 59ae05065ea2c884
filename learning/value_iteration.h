#pragma once
// Value iteration on the subgoal automaton (paper Alg. 1, corrected: a sweep's
// *largest* change is compared with the threshold, and the sweeps are bounded).
#include <vector>

#include "learning/subgoal_automaton.h"

namespace anticipate::learning {

struct ValueIterationOptions {
  double threshold = 1e-12;  // stop when a sweep changes no value by more than this
  int max_sweeps = 0;        // 0: 4 * |S| + 4 (enough for any automaton without a positive cycle)
};

struct ValueIterationResult {
  std::vector<double> values;  // W(s) per SGA state; -inf where sF cannot be reached
  std::vector<int> policy;     // chosen edge per state; -1 for sF and dead ends
  std::vector<int> sequence;   // SGA states from s0 to sF under the greedy policy; empty if none
  int sweeps = 0;              // the most sweeps a component of the SGA needed (all states': see below)
  bool converged = false;
};

// W(sF) = 0; W(s) = max over edges s -> s' of c(s, s') + W(s'). `rewards` holds
// c per edge (sga.edges order). Values start at -inf rather than the paper's 0: the
// fixed point is the same, and from -inf (Bellman-Ford) it is reached in at most |S|
// sweeps even where cheap cycles would make the paper's start from 0 crawl.
// Ties (within 1e-12) go to the edge that comes first in sga.edges, that is, to the
// successor state listed first (s0, guards in scene-file transition order, sF).
// Cost: linear in the edges where the SGA has no cycles (its strongly connected
// components are settled successors first); sweeps only within a component on a
// cycle. With options.max_sweeps, or where a component does not settle, all states
// are swept together as in Alg. 1 (the same fixed point where there is one).
ValueIterationResult RunValueIteration(const SubgoalAutomaton& sga, const std::vector<double>& rewards,
                                       const ValueIterationOptions& options = {});

}  // namespace anticipate::learning
