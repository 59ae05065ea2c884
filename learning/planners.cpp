#include "learning/planners.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace anticipate::learning {

std::vector<int> RandomSequence(const SubgoalAutomaton& sga, sim::Rng& rng) {
  for (int walk = 0; walk < 1000; ++walk) {
    std::vector<int> sequence = {sga.start()};
    std::vector<bool> seen(sga.states.size(), false);
    seen[sga.start()] = true;
    for (;;) {
      const int s = sequence.back();
      if (s == sga.final()) return sequence;
      std::vector<int> options;
      for (int e : sga.out_edges[s])
        if (!seen[sga.edges[e].to]) options.push_back(sga.edges[e].to);
      if (options.empty()) break;
      const int next = options[std::uniform_int_distribution<int>(0, static_cast<int>(options.size()) - 1)(rng)];
      seen[next] = true;
      sequence.push_back(next);
    }
  }
  return {};
}

std::vector<int> ShortestPath(const SubgoalAutomaton& sga, const std::vector<double>& costs) {
  if (costs.size() != sga.edges.size()) throw std::invalid_argument("ShortestPath: one cost per SGA edge expected");
  const int n = static_cast<int>(sga.states.size());
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<int> via(n, -1);
  std::vector<bool> done(n, false);
  dist[sga.start()] = 0;
  for (int round = 0; round < n; ++round) {
    int u = -1;
    for (int s = 0; s < n; ++s)
      if (!done[s] && std::isfinite(dist[s]) && (u < 0 || dist[s] < dist[u])) u = s;
    if (u < 0) break;
    done[u] = true;
    for (int e : sga.out_edges[u]) {
      if (costs[e] < 0 || !std::isfinite(costs[e])) throw std::invalid_argument("ShortestPath: costs must be finite and >= 0");
      const int v = sga.edges[e].to;
      if (dist[u] + costs[e] < dist[v] - 1e-12) {
        dist[v] = dist[u] + costs[e];
        via[v] = e;
      }
    }
  }
  if (!std::isfinite(dist[sga.final()])) return {};
  std::vector<int> reversed = {sga.final()};
  for (int s = sga.final(); s != sga.start(); s = sga.edges[via[s]].from) reversed.push_back(sga.edges[via[s]].from);
  return {reversed.rbegin(), reversed.rend()};
}

double ReachCost(int successes, int attempts) {
  return -std::log((successes + 1.0) / (attempts + 2.0));
}

}  // namespace anticipate::learning
