#pragma once
// Is a task feasible in its model? The cheap check a benchmark reports per instance:
// every simple SGA route from s0 to sF (up to a count) through the sequence LP
// (learning/sequence_lp.h) from the task's initial state, with a subtask allowed
// the configuration's trial_seconds. Decided from the model alone, before any run.
#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "learning/learner_config.h"
#include "learning/route_feasibility.h"
#include "scenes/scene.h"

namespace anticipate::scenes {

struct ModelFeasibility {
  std::shared_ptr<const learning::FeasibilityReport> report;  // for runs of this scene (learning::Run)
  bool feasible = false;
  int routes_checked = 0;
  std::vector<std::string> routes;  // feasible routes ("s0 s14 s43 s34 sF"), shortest first
  std::string summary;              // one line: "feasible: 2 of 13 routes, shortest s0 ..." / "infeasible: ..."
};

// `stop` (not owned): once true, the check throws sim::Stopped between its LPs.
ModelFeasibility CheckFeasibility(const Scene& scene, const learning::LearnerConfig& config,
                                  const std::atomic<bool>* stop = nullptr);

}  // namespace anticipate::scenes
