#include "learning/value_store.h"

namespace anticipate::learning {

ValueStore::ValueStore(const sim::HybridAutomaton& automaton, const SubgoalAutomaton& sga, const LearnerConfig& config,
                       std::uint64_t seed)
    : automaton_(automaton), sga_(sga), config_(config), per_edge_(config.value.per_edge), seed_(seed) {}

ValueFunction& ValueStore::ValueFor(int edge) {
  auto& slot = values_[KeyOf(edge)];
  if (!slot) {
    const auto key = static_cast<std::uint64_t>(KeyOf(edge));
    slot = std::make_unique<ValueFunction>(automaton_, sga_.edges.at(edge).location, config_,
                                           seed_ ^ (0x9e3779b97f4a7c15ULL * (key + 1)));
  }
  return *slot;
}

const ValueFunction* ValueStore::ValueOf(int edge) const {
  const auto it = values_.find(KeyOf(edge));
  return it == values_.end() ? nullptr : it->second.get();
}

}  // namespace anticipate::learning
