#include "learning/route_feasibility.h"

#include <algorithm>
#include <functional>

namespace anticipate::learning {

std::vector<SequenceStep> StepsOf(const SubgoalAutomaton& sga, const std::vector<int>& sequence) {
  std::vector<SequenceStep> steps;
  for (std::size_t i = 0; i + 1 < sequence.size(); ++i) {
    const int e = sga.FindEdge(sequence[i], sequence[i + 1]);
    if (e < 0) return {};
    steps.push_back({sga.edges[e].location, sga.edges[e].transition});
  }
  return steps;
}

FeasibilityReport CheckRoutes(const sim::HybridAutomaton& ha, const SubgoalAutomaton& sga,
                              const SequenceLpOptions& options, int max_routes) {
  // Simple paths by length (iterative deepening, edge order within a length), so that
  // when there are more than `max_routes` the shortest are the ones checked.
  std::vector<std::vector<int>> routes;
  std::vector<int> path = {sga.start()};
  std::vector<bool> on_path(sga.states.size(), false);
  on_path[sga.start()] = true;
  bool truncated = false;
  const std::size_t limit = static_cast<std::size_t>(std::max(1, max_routes));
  std::size_t length = 0;  // states on the paths collected in this round
  std::function<void(int)> walk = [&](int s) {
    if (routes.size() >= limit) {
      truncated = true;
      return;
    }
    if (s == sga.final()) {
      if (path.size() == length) routes.push_back(path);
      return;
    }
    if (path.size() >= length) return;
    for (int e : sga.out_edges[s]) {
      const int next = sga.edges[e].to;
      if (on_path[next]) continue;
      on_path[next] = true;
      path.push_back(next);
      walk(next);
      path.pop_back();
      on_path[next] = false;
    }
  };
  for (length = 1; length <= sga.states.size() && !truncated; ++length) walk(sga.start());

  FeasibilityReport report;
  report.truncated = truncated;
  int farthest = -1;
  for (const auto& route : routes) {
    ++report.routes_checked;
    RouteCheck check{route, PlanSequenceLp(ha, StepsOf(sga, route), ha.task.initial_state, options)};
    if (check.plan.feasible) {
      report.feasible_routes.push_back(std::move(check));
    } else if (check.plan.blocking_step > farthest) {
      farthest = check.plan.blocking_step;
      report.blocked_by = sga.SequenceNames(route) + ": " + check.plan.reason;
    }
  }
  report.feasible = !report.feasible_routes.empty();
  if (routes.empty()) report.blocked_by = "no SGA sequence reaches sF";
  return report;
}

}  // namespace anticipate::learning
