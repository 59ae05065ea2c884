#pragma once
// The upper layer: picks the SGA sequence a higher-layer iteration executes, from the
// Eq. 8 rewards, and may learn from what the lower layer achieved on each edge.
// Implementations (learning/upper_layer.cpp), each owning its own state:
//   "value_iteration"  the paper's Alg. 1 (greedy policy of value iteration on the rewards)
//   "random"           a random simple SGA path (ignores the rewards)
//   "dirl"             DiRL-style (Jothimurugan et al., NeurIPS 2021): shortest path with
//                      edge cost -log p, p estimated from Record()
// To add one: implement UpperLayer and add a line to the registry in upper_layer.cpp.
#include <memory>
#include <string>
#include <vector>

#include "learning/subgoal_automaton.h"
#include "sim/polytope.h"

namespace anticipate::learning {

class UpperLayer {
 public:
  virtual ~UpperLayer() = default;
  // A sequence of SGA states s0 .. sF along existing edges, or empty if there is none.
  // `rewards`: c per SGA edge (sga.edges order). `rng`: the run's planner stream, the
  // only randomness a planner may use (not kept).
  virtual std::vector<int> Plan(const SubgoalAutomaton& sga, const std::vector<double>& rewards, sim::Rng& rng) = 0;
  // Like Plan, but choosing among `routes` only (SGA sequences the linear model can
  // realise, config.upper.routes = model_feasible; not empty); `penalties` per route (its repeated
  // failures). The default is value iteration's objective restricted to the routes:
  // the route with the largest sum of rewards less its penalty; ties to the shorter,
  // then to the earlier route.
  virtual std::vector<int> PlanAmong(const SubgoalAutomaton& sga, const std::vector<double>& rewards,
                                     const std::vector<std::vector<int>>& routes, const std::vector<double>& penalties,
                                     sim::Rng& rng);
  // The lower layer attempted `edge`; `reached`: its execution reached the subgoal.
  virtual void Record(int /*edge*/, bool /*reached*/) {}
};

// The registry. Throws std::invalid_argument for an unknown name, listing the known ones.
std::unique_ptr<UpperLayer> MakeUpperLayer(const std::string& name);
// The registered names, in registry order ("value_iteration", "random", "dirl").
std::vector<std::string> UpperLayerNames();

}  // namespace anticipate::learning
