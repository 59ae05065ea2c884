#include "learning/upper_layer.h"

#include <functional>
#include <stdexcept>

#include "learning/planners.h"
#include "learning/value_iteration.h"

namespace anticipate::learning {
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

}  // namespace anticipate::learning
