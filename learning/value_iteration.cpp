#include "learning/value_iteration.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace anticipate::learning {

namespace {

constexpr double kNone = -std::numeric_limits<double>::infinity();
constexpr double kTie = 1e-12;

// The best edge out of `s` under values `w` (ties to the first in edge order), and its
// value in `best`; -1 where no successor has a value.
int BestEdge(const SubgoalAutomaton& sga, const std::vector<double>& rewards, const std::vector<double>& w, int s,
             double& best) {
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
}

// Jacobi sweeps over `states` (all of them, or one strongly connected component whose
// successors outside are settled) until no value moves by more than the threshold.
// Returns the sweeps made, or -1 if `max_sweeps` were not enough.
int Sweep(const SubgoalAutomaton& sga, const std::vector<double>& rewards, const std::vector<int>& states,
          double threshold, int max_sweeps, std::vector<double>& values) {
  std::vector<double> next(states.size());
  for (int sweeps = 1; sweeps <= max_sweeps; ++sweeps) {
    double delta = 0.0;
    for (std::size_t k = 0; k < states.size(); ++k) {
      const int s = states[k];
      double best;
      next[k] = values[s];
      if (s == sga.final() || BestEdge(sga, rewards, values, s, best) < 0) continue;
      next[k] = best;
      delta = std::max(delta, values[s] == kNone ? std::numeric_limits<double>::infinity() : std::abs(best - values[s]));
    }
    for (std::size_t k = 0; k < states.size(); ++k) values[states[k]] = next[k];
    if (delta <= threshold) return sweeps;
  }
  return -1;
}

// The SGA's strongly connected components, each after every component it has edges
// into (Tarjan's order), so that one pass over them settles every value that does not
// lie on a cycle. Iterative: a chain of a thousand states is no deep recursion.
std::vector<std::vector<int>> ComponentsSuccessorsFirst(const SubgoalAutomaton& sga) {
  const int n = static_cast<int>(sga.states.size());
  std::vector<int> index(n, -1), low(n, 0), stack;
  std::vector<bool> on_stack(n, false);
  std::vector<std::vector<int>> components;
  int counter = 0;
  std::vector<std::pair<int, std::size_t>> calls;  // (state, next out-edge to visit)
  for (int root = 0; root < n; ++root) {
    if (index[root] >= 0) continue;
    calls.push_back({root, 0});
    index[root] = low[root] = counter++;
    stack.push_back(root);
    on_stack[root] = true;
    while (!calls.empty()) {
      auto& [s, at] = calls.back();
      if (at < sga.out_edges[s].size()) {
        const int t = sga.edges[sga.out_edges[s][at++]].to;
        if (index[t] < 0) {
          index[t] = low[t] = counter++;
          stack.push_back(t);
          on_stack[t] = true;
          calls.push_back({t, 0});
        } else if (on_stack[t]) {
          low[s] = std::min(low[s], index[t]);
        }
        continue;
      }
      const int done = s;
      calls.pop_back();
      if (!calls.empty()) low[calls.back().first] = std::min(low[calls.back().first], low[done]);
      if (low[done] == index[done]) {
        components.emplace_back();
        for (int t = -1; t != done;) {
          t = stack.back();
          stack.pop_back();
          on_stack[t] = false;
          components.back().push_back(t);
        }
        std::sort(components.back().begin(), components.back().end());  // sweep in state order
      }
    }
  }
  return components;
}

}  // namespace

ValueIterationResult RunValueIteration(const SubgoalAutomaton& sga, const std::vector<double>& rewards,
                                       const ValueIterationOptions& options) {
  if (rewards.size() != sga.edges.size())
    throw std::invalid_argument("value iteration: one reward per SGA edge expected");
  for (double r : rewards)
    if (!std::isfinite(r)) throw std::invalid_argument("value iteration: non-finite reward");
  const int n = static_cast<int>(sga.states.size());
  const int max_sweeps = options.max_sweeps > 0 ? options.max_sweeps : 4 * n + 4;

  ValueIterationResult result;
  result.values.assign(n, kNone);
  result.values[sga.final()] = 0.0;
  result.policy.assign(n, -1);

  // Component by component, successors first: linear in the edges where the SGA has
  // no cycles (a chain's sweeps over every state would be quadratic), sweeps only
  // within a cycle's component. The fixed point is the one sweeps over all states
  // reach; where a component does not settle (a cycle of positive reward), or the
  // caller bounded the sweeps, all states are swept together, as Alg. 1 does.
  bool settled = options.max_sweeps <= 0;
  if (settled) {
    for (const auto& component : ComponentsSuccessorsFirst(sga)) {
      const int cap = 4 * static_cast<int>(component.size()) + 4;
      const int sweeps = Sweep(sga, rewards, component, options.threshold, cap, result.values);
      if (sweeps < 0) {
        settled = false;
        break;
      }
      result.sweeps = std::max(result.sweeps, sweeps);
    }
  }
  if (settled) {
    result.converged = true;
  } else {
    result.values.assign(n, kNone);
    result.values[sga.final()] = 0.0;
    std::vector<int> all(n);
    for (int s = 0; s < n; ++s) all[s] = s;
    const int sweeps = Sweep(sga, rewards, all, options.threshold, max_sweeps, result.values);
    result.converged = sweeps > 0;
    result.sweeps = result.converged ? sweeps : max_sweeps;
  }

  for (int s = 0; s < n; ++s) {
    double best;
    if (s != sga.final()) result.policy[s] = BestEdge(sga, rewards, result.values, s, best);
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
