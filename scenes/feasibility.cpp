#include "scenes/feasibility.h"

#include <sstream>

#include "learning/route_feasibility.h"

namespace anticipate::scenes {

ModelFeasibility CheckFeasibility(const Scene& scene, const learning::LearnerConfig& config,
                                  const std::atomic<bool>* stop) {
  learning::SequenceLpOptions options;
  options.horizon = config.trainer.trial_seconds;
  options.stop = stop;
  auto shared = std::make_shared<const learning::FeasibilityReport>(
      learning::CheckRoutes(scene.automaton, scene.sga, options));
  const learning::FeasibilityReport& report = *shared;
  ModelFeasibility out;
  out.report = shared;
  out.feasible = report.feasible;
  out.routes_checked = report.routes_checked;
  for (const auto& r : report.feasible_routes) out.routes.push_back(scene.sga.SequenceNames(r.sequence));
  std::ostringstream s;
  if (out.feasible)
    s << "feasible in the model: " << out.routes.size() << " of " << out.routes_checked << " routes, shortest "
      << out.routes.front();
  else
    s << "infeasible in the model: " << report.blocked_by << " (" << out.routes_checked << " routes checked)";
  if (report.truncated) s << " (route enumeration truncated)";
  out.summary = s.str();
  return out;
}

}  // namespace anticipate::scenes
