#include "learning/upper_layer.h"
#include "learning/upper_layer_settings.h"

#include <cmath>
#include <functional>
#include <random>
#include <stdexcept>

#include "learning/planners.h"
#include "learning/value_iteration.h"

namespace anticipate::learning {

std::vector<int> UpperLayer::PlanAmong(const SubgoalAutomaton& sga, const std::vector<double>& rewards,
                                       const std::vector<std::vector<int>>& routes, const std::vector<double>& penalties,
                                       sim::Rng&) {
  int best = -1;
  double best_score = -INFINITY;
  for (std::size_t r = 0; r < routes.size(); ++r) {
    double score = -penalties[r];
    for (std::size_t i = 0; i + 1 < routes[r].size(); ++i) score += rewards[sga.FindEdge(routes[r][i], routes[r][i + 1])];
    if (best < 0 || score > best_score + 1e-12 ||
        (std::abs(score - best_score) <= 1e-12 && routes[r].size() < routes[best].size())) {
      best = static_cast<int>(r);
      best_score = score;
    }
  }
  return best < 0 ? std::vector<int>{} : routes[best];
}

namespace {

class ValueIterationLayer : public UpperLayer {
 public:
  std::vector<int> Plan(const SubgoalAutomaton& sga, const std::vector<double>& rewards, sim::Rng&) override {
    return RunValueIteration(sga, rewards).sequence;
  }
};

class RandomLayer : public UpperLayer {
 public:
  std::vector<int> Plan(const SubgoalAutomaton& sga, const std::vector<double>&, sim::Rng& rng) override {
    return RandomSequence(sga, rng);
  }
  std::vector<int> PlanAmong(const SubgoalAutomaton&, const std::vector<double>&,
                             const std::vector<std::vector<int>>& routes, const std::vector<double>&,
                             sim::Rng& rng) override {
    if (routes.empty()) return {};
    return routes[std::uniform_int_distribution<std::size_t>(0, routes.size() - 1)(rng)];
  }
};

// Counters per edge, sized on first use so one planner serves any SGA.
class DirlLayer : public UpperLayer {
 public:
  std::vector<int> Plan(const SubgoalAutomaton& sga, const std::vector<double>&, sim::Rng&) override {
    Resize(sga.edges.size());
    std::vector<double> costs(sga.edges.size());
    for (std::size_t e = 0; e < costs.size(); ++e) costs[e] = ReachCost(successes_[e], attempts_[e]);
    return ShortestPath(sga, costs);
  }
  // DiRL's objective among the routes: the smallest sum of -log p.
  std::vector<int> PlanAmong(const SubgoalAutomaton& sga, const std::vector<double>&,
                             const std::vector<std::vector<int>>& routes, const std::vector<double>&,
                             sim::Rng&) override {
    Resize(sga.edges.size());
    int best = -1;
    double best_cost = INFINITY;
    for (std::size_t r = 0; r < routes.size(); ++r) {
      double cost = 0;
      for (std::size_t i = 0; i + 1 < routes[r].size(); ++i) {
        const int e = sga.FindEdge(routes[r][i], routes[r][i + 1]);
        cost += ReachCost(successes_[e], attempts_[e]);
      }
      if (cost < best_cost - 1e-12) {
        best = static_cast<int>(r);
        best_cost = cost;
      }
    }
    return best < 0 ? std::vector<int>{} : routes[best];
  }
  void Record(int edge, bool reached) override {
    Resize(static_cast<std::size_t>(edge) + 1);
    ++attempts_[edge];
    if (reached) ++successes_[edge];
  }

 private:
  void Resize(std::size_t n) {
    if (attempts_.size() < n) {
      attempts_.resize(n, 0);
      successes_.resize(n, 0);
    }
  }
  std::vector<int> attempts_, successes_;  // per edge: executions, and those that reached
};

using Factory = std::function<std::unique_ptr<UpperLayer>()>;
const std::vector<std::pair<std::string, Factory>>& Registry() {
  static const std::vector<std::pair<std::string, Factory>> registry = {
      {"value_iteration", [] { return std::make_unique<ValueIterationLayer>(); }},
      {"random", [] { return std::make_unique<RandomLayer>(); }},
      {"dirl", [] { return std::make_unique<DirlLayer>(); }},
  };
  return registry;
}

}  // namespace

std::unique_ptr<UpperLayer> MakeUpperLayer(const std::string& name) {
  std::string known;
  for (const auto& [n, make] : Registry()) {
    if (n == name) return make();
    known += (known.empty() ? "" : ", ") + n;
  }
  throw std::invalid_argument("unknown planner '" + name + "' (" + known + ")");
}

std::vector<std::string> UpperLayerNames() {
  std::vector<std::string> names;
  for (const auto& entry : Registry()) names.push_back(entry.first);
  return names;
}

const std::vector<std::string>& PlannerNames() {
  static const std::vector<std::string> names = UpperLayerNames();  // what the registry makes
  return names;
}

const std::vector<std::string>& RouteFilterNames() {
  static const std::vector<std::string> names = {"all", "model_feasible"};
  return names;
}

void UpperLayerSettings::Validate() const {
  RequireChoice("upper.planner", planner, PlannerNames());
  RequireSetting(initial_reward >= -1e6 && initial_reward < 0, "upper.initial_reward", initial_reward, "-1e6 <= r < 0");
  RequireSetting(failure_penalty >= 0 && failure_penalty <= 1e6, "upper.failure_penalty", failure_penalty, "0..1e6");
  RequireChoice("upper.routes", routes, RouteFilterNames());
}

}  // namespace anticipate::learning
