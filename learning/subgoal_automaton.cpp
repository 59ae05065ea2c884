#include "learning/subgoal_automaton.h"

#include <algorithm>
#include <map>

namespace anticipate::learning {

int SubgoalAutomaton::FindState(const std::string& name) const {
  for (std::size_t i = 0; i < states.size(); ++i)
    if (states[i].name == name) return static_cast<int>(i);
  return -1;
}

int SubgoalAutomaton::FindEdge(int from, int to) const {
  // A state's own edges where out_edges is built: planning looks up every edge of a
  // sequence, and a scan of all edges each time is quadratic in a chain's length.
  if (out_edges.size() == states.size() && from >= 0 && from < static_cast<int>(states.size())) {
    for (int e : out_edges[from])
      if (edges[e].to == to) return e;
    return -1;
  }
  for (std::size_t i = 0; i < edges.size(); ++i)
    if (edges[i].from == from && edges[i].to == to) return static_cast<int>(i);
  return -1;
}

std::string SubgoalAutomaton::SequenceNames(const std::vector<int>& sequence) const {
  std::string text;
  for (int s : sequence) text += (text.empty() ? "" : " ") + states.at(s).name;
  return text;
}

SubgoalAutomaton BuildSubgoalAutomaton(const sim::HybridAutomaton& ha) {
  SubgoalAutomaton sga;
  sga.states.push_back({SgaState::Kind::kStart, "s0", -1, ha.task.initial_location});
  // Parallel transitions (the convex pieces of one guard) share a label; they are
  // numbered in transition order ("s21_1", "s21_2") so every state has its own name.
  std::map<std::string, int> count, seen;
  for (std::size_t t = 0; t < ha.transitions.size(); ++t) ++count[ha.TransitionLabel(static_cast<int>(t))];
  for (std::size_t t = 0; t < ha.transitions.size(); ++t) {
    const std::string label = ha.TransitionLabel(static_cast<int>(t));
    std::string name = "s";
    name += label;
    if (count[label] > 1) {
      name.push_back('_');
      name.append(std::to_string(++seen[label]));
    }
    sga.states.push_back({SgaState::Kind::kGuard, name, static_cast<int>(t), ha.transitions[t].to});
  }
  sga.states.push_back({SgaState::Kind::kFinal, "sF", -1, ha.task.final_location});
  const int final_state = sga.final();

  for (int s = 0; s < final_state; ++s) {
    const int z = sga.states[s].location;
    for (int s2 = 1; s2 < final_state; ++s2) {
      const int t = sga.states[s2].transition;
      if (ha.transitions[t].from == z) sga.edges.push_back({s, s2, z, t});
    }
    if (z == ha.task.final_location) sga.edges.push_back({s, final_state, z, -1});
  }
  sga.out_edges.assign(sga.states.size(), {});
  for (std::size_t e = 0; e < sga.edges.size(); ++e)
    sga.out_edges[sga.edges[e].from].push_back(static_cast<int>(e));
  return sga;
}

}  // namespace anticipate::learning
