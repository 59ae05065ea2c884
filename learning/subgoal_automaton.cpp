#include "learning/subgoal_automaton.h"

#include <algorithm>

namespace anticipate::learning {

int SubgoalAutomaton::FindState(const std::string& name) const {
  for (std::size_t i = 0; i < states.size(); ++i)
    if (states[i].name == name) return static_cast<int>(i);
  return -1;
}

int SubgoalAutomaton::FindEdge(int from, int to) const {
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
  for (std::size_t t = 0; t < ha.transitions.size(); ++t)
    sga.states.push_back({SgaState::Kind::kGuard, "s" + ha.TransitionLabel(static_cast<int>(t)),
                          static_cast<int>(t), ha.transitions[t].to});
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
