#pragma once
// The subgoal automaton SGA = (S, A, h) of paper Sec. 2.3: one state per guard
// (transition) of the hybrid automaton, plus s0 and sF. An edge s -> s' is the
// subtask "from the entry into a location, reach the guard of s'".
#include <string>
#include <vector>

#include "sim/hybrid_automaton.h"

namespace anticipate::learning {

struct SgaState {
  enum class Kind { kStart, kGuard, kFinal };
  Kind kind = Kind::kGuard;
  std::string name;     // "s0", "s12", "sF"
  int transition = -1;  // the automaton's transition, for kGuard
  int location = -1;    // the location the system is in once this state is reached
};

struct SgaEdge {
  int from = -1;        // SGA state
  int to = -1;          // SGA state
  int location = -1;    // where the subtask runs: states[from].location
  int transition = -1;  // taken when the subtask ends: states[to].transition (-1 into sF)
};

struct SubgoalAutomaton {
  std::vector<SgaState> states;  // s0 first, then guards in transition order, sF last
  std::vector<SgaEdge> edges;    // sorted by (from, to)
  std::vector<std::vector<int>> out_edges;  // edge indices per state, in edge order

  int start() const { return 0; }
  int final() const { return static_cast<int>(states.size()) - 1; }
  int FindState(const std::string& name) const;  // -1 if none
  int FindEdge(int from, int to) const;          // -1 if none; through out_edges where it is built
  // State names joined by spaces ("s0 s14 sF"); "" for an empty sequence.
  std::string SequenceNames(const std::vector<int>& sequence) const;
};

// Edges: s_ij -> s_jk for every transition (z_j, z_k); s_ij -> sF if z_j is the
// final location; s0 -> s_{z0,k} for every transition out of the initial location;
// s0 -> sF if the initial location is the final one. States are named s<i><j> for
// locations named z<i>, z<j>; otherwise s<from>-<to>; parallel transitions (one label)
// get _1, _2, ... in transition order.
SubgoalAutomaton BuildSubgoalAutomaton(const sim::HybridAutomaton& automaton);

}  // namespace anticipate::learning
