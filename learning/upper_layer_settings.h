#pragma once
// The upper layer's settings (Alg. 1 and Sec. 5's SGA rewards); read by the upper
// layers (learning/upper_layer.h) and the Run's route check.
#include <string>
#include <vector>

#include "learning/setting.h"

namespace anticipate::learning {

// The upper layers (planners) `planner` may name; the registry uses the same names.
const std::vector<std::string>& PlannerNames();
// The route filters `routes` may name.
const std::vector<std::string>& RouteFilterNames();

struct UpperLayerSettings {
  std::string planner = "value_iteration";
  double initial_reward = -0.1;
  double failure_penalty = 1.0;
  bool repeated_failures = false;
  std::string routes = "all";

  template <class V>
  void Serialize(V& v) {
    v.Visit("planner", planner, "upper layer: value_iteration (Alg. 1), random (a random simple SGA path) or dirl (shortest path, cost -log p)", "planner");
    v.Visit("initial_reward", initial_reward, "SGA transition reward before any learning (Sec. 5); < 0", "initial_reward");
    v.Visit("failure_penalty", failure_penalty, "subtracted from the Eq. 8 reward when a subtask misses its subgoal", "failure_penalty");
    v.Visit("repeated_failures", repeated_failures, "the Eq. 8 failure penalty grows with an edge's consecutive failures, and a route's with its failures", "repeated_failures");
    v.Visit("routes", routes, "which SGA routes are planned: all, or model_feasible (only those the linear model can realise, by the sequence LP; if there is none, the run ends at once: infeasible in the model). Flat alias model_routes = true/false");
  }
  void Validate() const;  // learning/upper_layer.cpp
};

}  // namespace anticipate::learning
