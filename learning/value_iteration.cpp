#include "learning/value_iteration.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace anticipate::learning {

ValueIterationResult RunValueIteration(const SubgoalAutomaton& sga, const std::vector<double>& rewards,
                                       const ValueIterationOptions& options) {
  if (rewards.size() != sga.edges.size())
    throw std::invalid_argument("value iteration: one reward per SGA edge expected");
  for (double r : rewards)
    if (!std::isfinite(r)) throw std::invalid_argument("value iteration: non-finite reward");
  constexpr double kNone = -std::numeric_limits<double>::infinity();
  constexpr double kTie = 1e-12;
  const int n = static_cast<int>(sga.states.size());
  const int max_sweeps = options.max_sweeps > 0 ? options.max_sweeps : 4 * n + 4;

  ValueIterationResult result;
  result.values.assign(n, kNone);
  result.values[sga.final()] = 0.0;
  result.policy.assign(n, -1);

  auto best_edge = [&](const std::vector<double>& w, int s, double& best) {
    int chosen = -1;
    best = kNone;
    for (int e : sga.out_edges[s]) {
      const double next = w[sga.edges[e].to];
      if (next == kNone) continue;
      const double q = rewards[e] + next;
      if (chosen < 0 || q > best + kTie) {
        best = q;
        chosen = e;
      }
    }
    return chosen;
  };

  while (result.sweeps < max_sweeps) {
    std::vector<double> next = result.values;
    double delta = 0.0;
    for (int s = 0; s < n; ++s) {
      if (s == sga.final()) continue;
      double best;
      if (best_edge(result.values, s, best) < 0) continue;
      const double old = result.values[s];
      next[s] = best;
      delta = std::max(delta, old == kNone ? std::numeric_limits<double>::infinity() : std::abs(best - old));
    }
    result.values = std::move(next);
    ++result.sweeps;
    if (delta <= options.threshold) {
      result.converged = true;
      break;
    }
  }

  for (int s = 0; s < n; ++s) {
    double best;
    if (s != sga.final()) result.policy[s] = best_edge(result.values, s, best);
  }
  // Follow the greedy policy; a revisit means no path (possible only without convergence).
  std::vector<bool> seen(n, false);
  for (int s = sga.start(); s >= 0 && !seen[s];) {
    seen[s] = true;
    result.sequence.push_back(s);
    if (s == sga.final()) return result;
    s = result.policy[s] >= 0 ? sga.edges[result.policy[s]].to : -1;
  }
  result.sequence.clear();
  return result;
}

}  // namespace anticipate::learning
