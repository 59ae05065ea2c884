#pragma once
// Upper-layer planners to compare with the paper's value iteration (Alg. 1):
// a random simple path through the SGA, and a DiRL-style planner (Jothimurugan et al.,
// NeurIPS 2021): the shortest path with edge cost -log p, p the edge's estimated
// probability of being realised by the lower layer.
#include <vector>

#include "learning/subgoal_automaton.h"
#include "sim/polytope.h"

namespace anticipate::learning {

// A uniformly random walk from s0 that never revisits a state, restarted on dead
// ends, until it reaches sF (at most 1000 walks). Empty if none was found.
std::vector<int> RandomSequence(const SubgoalAutomaton& sga, sim::Rng& rng);

// Dijkstra from s0 to sF on non-negative edge costs (sga.edges order). Ties go to the
// edge listed first. Empty if sF cannot be reached.
std::vector<int> ShortestPath(const SubgoalAutomaton& sga, const std::vector<double>& costs);

// DiRL's edge cost from the lower layer's record: -log((successes + 1) / (attempts + 2)).
double ReachCost(int successes, int attempts);

}  // namespace anticipate::learning
