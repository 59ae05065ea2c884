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
  // All simple paths, shortest first and in edge order within a length: by iterative
  // deepening, so that a truncated enumeration keeps the shortest routes (a depth-first
  // walk spends its budget on long detours first; arm3dof has thousands).
  const int n = static_cast<int>(sga.states.size());
  std::vector<int> to_final(n, n + 1);  // fewest edges from each state to sF: breadth first, backwards
  std::vector<std::vector<int>> in_edges(n);
  for (std::size_t e = 0; e < sga.edges.size(); ++e) in_edges[sga.edges[e].to].push_back(static_cast<int>(e));
  std::vector<int> queue = {sga.final()};
  to_final[sga.final()] = 0;
  for (std::size_t at = 0; at < queue.size(); ++at)
    for (int e : in_edges[queue[at]]) {
      const int from = sga.edges[e].from;
      if (to_final[from] > to_final[queue[at]] + 1) {
        to_final[from] = to_final[queue[at]] + 1;
        queue.push_back(from);
      }
    }
  std::vector<std::vector<int>> routes;
  std::vector<int> path = {sga.start()};
  std::vector<bool> on_path(n, false);
  on_path[sga.start()] = true;
  bool truncated = false;
  const std::size_t limit = static_cast<std::size_t>(std::max(1, max_routes));
  int length = 0;  // edges of the routes collected in this round
  std::function<void(int)> walk = [&](int s) {
    if (routes.size() >= limit) {
      truncated = true;
      return;
    }
    if (s == sga.final()) {
      if (static_cast<int>(path.size()) - 1 == length) routes.push_back(path);
      return;
    }
    for (int e : sga.out_edges[s]) {
      const int next = sga.edges[e].to;
      if (on_path[next] || static_cast<int>(path.size()) + to_final[next] > length) continue;
      on_path[next] = true;
      path.push_back(next);
      walk(next);
      path.pop_back();
      on_path[next] = false;
    }
  };
  for (length = 1; length < n && !truncated; ++length) walk(sga.start());

  FeasibilityReport report;
  report.horizon = options.horizon;
  report.truncated = truncated;
  int farthest = -1;
  PrefixVerdicts prefixes;  // routes share prefixes: one blocked prefix rules out every route through it
  for (const auto& route : routes) {
    ++report.routes_checked;
    RouteCheck check{route, PlanSequenceLp(ha, StepsOf(sga, route), ha.task.initial_state, options, std::nullopt,
                                           std::nullopt, &prefixes)};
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
