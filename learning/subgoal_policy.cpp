#include "learning/subgoal_policy.h"

#include <algorithm>
#include <functional>
#include <stdexcept>

#include "learning/linear_model.h"
#include "learning/subgoal_selection.h"

namespace anticipate::learning {

SubtaskGoal GoalOf(const sim::HybridAutomaton& ha, const SgaEdge& e, const Vector& target, const LearnerConfig& config) {
  SubtaskGoal goal;
  goal.target = target;
  goal.tolerance = Vector::Constant(target.size(), config.reach_tolerance);
  for (int d = 0; d < goal.tolerance.size(); ++d)
    if (ha.variables[d].reach_tolerance > 0) goal.tolerance[d] = ha.variables[d].reach_tolerance;
  if (e.transition >= 0) {
    goal.set = ha.Guard(e.transition);
  } else {  // into sF: in the final set, and as close as a subgoal in what the location moves
    const Vector half = 0.5 * (ha.task.final_set.hi - ha.task.final_set.lo);
    const std::vector<int> movable = MovableCoordinates(ha.locations[e.location]);
    for (int d = 0; d < half.size(); ++d) {
      const bool moves = std::find(movable.begin(), movable.end(), d) != movable.end();
      goal.tolerance[d] = moves ? std::min(goal.tolerance[d], half[d]) : half[d];
    }
    goal.set = ha.locations[e.location].InvariantSet();
    goal.set.box.lo = goal.set.box.lo.cwiseMax(ha.task.final_set.lo);
    goal.set.box.hi = goal.set.box.hi.cwiseMin(ha.task.final_set.hi);
  }
  return goal;
}

namespace {

// Eq. 9 over guard ∩ {origin + basis w}, and the veto; the two policies differ in the
// candidate set and the backward pass.
class Eq9Policy : public SubgoalPolicy {
 public:
  Eq9Policy(const sim::HybridAutomaton& ha, const SubgoalAutomaton& sga, const LearnerConfig& config)
      : ha_(ha), sga_(sga), config_(config) {}

 protected:
  // Eq. 9 for the subgoal ending `edge`, with `next` the edge after it (-1 if none).
  bool Select(int edge, int next, const Vector& origin, const Matrix& basis, ValueStore& values, sim::Rng& rng,
              Vector& subgoal) const {
    const SgaEdge& e = sga_.edges[edge];
    if (e.transition < 0) {  // into sF: x_sF := x_F
      subgoal = ha_.task.final_set.Center();
      return true;
    }
    const sim::Transition& t = ha_.transitions[e.transition];
    const ValueFunction* v_next = next >= 0 ? &values.ValueFor(next) : nullptr;
    const auto objective = [&](const Vector& x) { return v_next ? v_next->Value(t.reset.Apply(x)) : 0.0; };
    const SubgoalChoice choice = SelectSubgoal(ha_.Guard(e.transition), origin, basis, objective,
                                               config_.subgoal_samples, config_.subgoal_refine_steps, rng);
    if (choice.found) subgoal = choice.state;
    return choice.found;
  }

  SubgoalDecision Decide(const std::vector<int>& edges, int index, const Vector& entry, const Vector& origin,
                         const Matrix& basis, ValueStore& values, sim::Rng& rng) const {
    const int edge = edges[index];
    const int next = index + 1 < static_cast<int>(edges.size()) ? edges[index + 1] : -1;
    SubgoalDecision d;
    d.found = Select(edge, next, origin, basis, values, rng, d.target);
    if (!d.found) return d;
    const SgaEdge& e = sga_.edges[edge];
    d.goal = GoalOf(ha_, e, d.target, config_);
    if (config_.skip_unreachable) {
      // Out of reach: the part of target - entry outside what the location can move
      // exceeds the tolerance (exact for the linear model's flows).
      const Matrix reach = ReachableBasis(ha_.locations[e.location]);
      const Vector offset = d.target - entry;
      const Vector stuck = offset - reach * (reach.transpose() * offset);
      d.vetoed = (stuck.cwiseAbs().array() > d.goal.tolerance.array()).any();
    }
    return d;
  }

  Matrix Everywhere() const { return Matrix::Identity(ha_.StateDimension(), ha_.StateDimension()); }

  const sim::HybridAutomaton& ha_;
  const SubgoalAutomaton& sga_;
  LearnerConfig config_;
};

class WholeGuardPolicy : public Eq9Policy {
 public:
  using Eq9Policy::Eq9Policy;
  SubgoalDecision Choose(const std::vector<int>& edges, int index, const Vector& entry, ValueStore& values,
                         sim::Rng& rng) override {
    return Decide(edges, index, entry, Vector::Zero(ha_.StateDimension()), Everywhere(), values, rng);
  }
};

class ReachablePolicy : public Eq9Policy {
 public:
  using Eq9Policy::Eq9Policy;
  // From the end of the sequence backwards, over whole guards.
  void BeginSequence(const std::vector<int>& edges, const Vector&, ValueStore& values, sim::Rng& rng) override {
    const Vector origin = Vector::Zero(ha_.StateDimension());
    const Matrix everywhere = Everywhere();
    for (int i = static_cast<int>(edges.size()) - 1; i >= 0; --i) {
      Vector target;
      const int next = i + 1 < static_cast<int>(edges.size()) ? edges[i + 1] : -1;
      if (Select(edges[i], next, origin, everywhere, values, rng, target)) values.ValueFor(edges[i]).SetTarget(target);
    }
  }
  SubgoalDecision Choose(const std::vector<int>& edges, int index, const Vector& entry, ValueStore& values,
                         sim::Rng& rng) override {
    const Matrix basis = ReachableBasis(ha_.locations[sga_.edges[edges[index]].location]);
    return Decide(edges, index, entry, entry, basis, values, rng);
  }
};

using Factory = std::function<std::unique_ptr<SubgoalPolicy>(const sim::HybridAutomaton&, const SubgoalAutomaton&,
                                                             const LearnerConfig&)>;
const std::vector<std::pair<std::string, Factory>>& Registry() {
  static const std::vector<std::pair<std::string, Factory>> registry = {
      {"whole_guard", [](const auto& ha, const auto& sga, const auto& c) { return std::make_unique<WholeGuardPolicy>(ha, sga, c); }},
      {"reachable", [](const auto& ha, const auto& sga, const auto& c) { return std::make_unique<ReachablePolicy>(ha, sga, c); }},
  };
  return registry;
}

}  // namespace

std::unique_ptr<SubgoalPolicy> MakeSubgoalPolicy(const std::string& name, const sim::HybridAutomaton& automaton,
                                                 const SubgoalAutomaton& sga, const LearnerConfig& config) {
  std::string known;
  for (const auto& [n, make] : Registry()) {
    if (n == name) return make(automaton, sga, config);
    known += (known.empty() ? "" : ", ") + n;
  }
  throw std::invalid_argument("unknown subgoal policy '" + name + "' (" + known + ")");
}

std::vector<std::string> SubgoalPolicyNames() {
  std::vector<std::string> names;
  for (const auto& entry : Registry()) names.push_back(entry.first);
  return names;
}

std::string SubgoalPolicyName(const LearnerConfig& config) {
  return config.reachable_candidates ? "reachable" : "whole_guard";
}

}  // namespace anticipate::learning
