#include "learning/subgoal_policy.h"

#include <algorithm>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>

#include <cmath>

#include "learning/linear_model.h"
#include "learning/receding_plan.h"
#include "learning/sequence_lp.h"
#include "learning/subgoal_selection.h"

namespace anticipate::learning {

SubtaskGoal GoalOf(const sim::HybridAutomaton& ha, const SgaEdge& e, const Vector& target, const LearnerConfig& config) {
  SubtaskGoal goal;
  goal.target = target;
  goal.tolerance = Vector::Constant(target.size(), config.trainer.reach_tolerance);
  for (int d = 0; d < goal.tolerance.size(); ++d)
    if (ha.variables[d].reach_tolerance > 0) goal.tolerance[d] = ha.variables[d].reach_tolerance;
  if (config.value.model_prior.enabled && config.value.model_prior.moving_targets) {
    // A moving target passes through its tolerance window: at least one control step
    // of its motion wide, so a sampled trajectory cannot step over it.
    const sim::Location& z = ha.locations[e.location];
    const Vector motion = z.A * target + z.B * HoldingInput(z, target, ha.InputLimits()) + z.c;
    goal.tolerance = goal.tolerance.cwiseMax(0.55 * config.td.time_step * motion.cwiseAbs());
  }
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
      : ha_(ha), sga_(sga), config_(config), vetoes_(config.subgoals.eq9.skip_unreachable) {}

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
                                               config_.subgoals.samples, config_.subgoals.refine_steps, rng);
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
    if (vetoes_) {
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
  // subgoals.eq9.skip_unreachable: an Eq. 9 policy's own veto. The sequence policy,
  // falling back to the reachable rule, does not take it (subgoals.eq9 acts only
  // under the Eq. 9 policies).
  bool vetoes_;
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

// The guard with every finite constraint shrunk by `fraction` of its half-width.
sim::Polytope Shrunk(sim::Polytope set, double fraction) {
  for (auto& c : set.constraints) {
    const double half = 0.5 * (c.hi - c.lo);
    if (!std::isfinite(half) || half > 1e6) continue;
    c.lo += fraction * half;
    c.hi -= fraction * half;
  }
  return set;
}

// Where the LP has no plan for the sequence (a route the upper layer chose without
// the model check, config.upper.routes = model_feasible off), it falls back to the reachable policy.
class SequencePolicy : public ReachablePolicy {
 public:
  SequencePolicy(const sim::HybridAutomaton& ha, const SubgoalAutomaton& sga, const LearnerConfig& config)
      : ReachablePolicy(ha, sga, config),
        plan_([this](const std::vector<SequenceStep>& steps, const Vector& entry, const std::optional<Vector>& first_end,
                     const std::optional<Vector>& last_end) { return Plan(steps, entry, first_end, last_end); }) {
    vetoes_ = false;
    options_.horizon = config.trainer.trial_seconds;
  }
  // plan_ solves through this object: a copy would plan with the original's options.
  SequencePolicy(const SequencePolicy&) = delete;
  SequencePolicy& operator=(const SequencePolicy&) = delete;

  void SetStopFlag(const std::atomic<bool>* stop) override { options_.stop = stop; }

  // The whole sequence's plan from the task's entry: every target set ahead, so that
  // Eq. 9's V_next below already aims at this sequence.
  void BeginSequence(const std::vector<int>& edges, const Vector& entry, ValueStore& values, sim::Rng& rng) override {
    SyncMeasured();
    edges_ = edges;
    const SequenceLpResult* known = KnownPlan(edges, entry);
    if (known) plan_.Adopt(StepsOf(edges), entry, *known);
    const SequenceLpResult plan = known ? *known : plan_.Begin(StepsOf(edges), entry);
    if (!plan.feasible) return ReachablePolicy::BeginSequence(edges, entry, values, rng);
    for (std::size_t i = 0; i < edges.size(); ++i) values.ValueFor(edges[i]).SetTarget(plan.subgoals[i]);
  }

  SubgoalDecision Choose(const std::vector<int>& edges, int index, const Vector& entry, ValueStore& values,
                         sim::Rng& rng) override {
    SyncMeasured();
    SubgoalDecision d;
    if (edges != edges_) {  // no BeginSequence for these edges: nothing planned yet
      edges_ = edges;
      plan_.Reset(StepsOf(edges));
    }
    const SequenceLpResult plan = plan_.Rest(index, entry);  // from where we actually are
    if (!plan.feasible) {
      if ((config_.upper.routes == "model_feasible")) {  // the route was feasible from the start: this entry lost it
        d.no_plan = true;
        return d;
      }
      return ReachablePolicy::Choose(edges, index, entry, values, rng);
    }
    const int edge = edges[index];
    const SgaEdge& e = sga_.edges[edge];
    Vector best = plan.subgoals[0];
    const int next = index + 1 < static_cast<int>(edges.size()) ? edges[index + 1] : -1;
    if (e.transition >= 0 && next >= 0 && config_.subgoals.sequence.candidates > 0) {
      // Eq. 9 among plans: the learned V of the next subtask ranks candidates of the
      // guard (kept half the plan's margin inside it) that the location can reach.
      const sim::Transition& t = ha_.transitions[e.transition];
      const ValueFunction& v_next = values.ValueFor(next);
      const auto objective = [&](const Vector& x) { return v_next.Value(t.reset.Apply(x)); };
      std::vector<Vector> candidates =
          sim::SampleUniform(Shrunk(ha_.Guard(e.transition), 0.5 * plan.margin), entry,
                             ReachableBasis(ha_.locations[e.location]), config_.subgoals.sequence.candidates, rng);
      std::vector<std::pair<double, int>> ranked;
      for (std::size_t c = 0; c < candidates.size(); ++c) ranked.emplace_back(objective(candidates[c]), static_cast<int>(c));
      std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
      const double at_plan = objective(best);
      // Only candidates no farther from rest than the plan's point (for flows with
      // A != 0): V_next prefers arriving with the next subtask's velocity already, which
      // a law aiming at a resting point cannot deliver (and which, with moving_targets,
      // the plan's own point already accounts for).
      const sim::Location& z = ha_.locations[e.location];
      const auto drift = [&](const Vector& x) { return (z.A * x + z.c).lpNorm<Eigen::Infinity>(); };
      const double plan_drift = drift(best);
      // A candidate keeps the measured margins where the plan's own point keeps them:
      // Plan's fallback without them is for a route that cannot have them, not for a
      // candidate that would give them up (a grasp 5 mrad off a ball that lags 4.6 mrad
      // once carried leaves the next invariant in its first step).
      std::optional<bool> plan_keeps_margins;
      for (const auto& [value, c] : ranked) {
        if (value <= at_plan) break;
        if (drift(candidates[c]) > plan_drift + 1e-3) continue;
        if (!plan_keeps_margins)
          plan_keeps_margins = options_.invariant_deviation.empty() || RestFeasible(index, entry, best, true);
        if (RestFeasible(index, entry, candidates[c], *plan_keeps_margins)) {
          best = candidates[c];
          break;
        }
      }
    }
    d.found = true;
    d.target = best;
    d.goal = GoalOf(ha_, e, best, config_);
    if (e.transition < 0) {
      // Into sF: what the location moves ends within half the final set's half-width,
      // not on its face (a carriage still rolling at the edge of the velocity band).
      const Vector half = 0.5 * (ha_.task.final_set.hi - ha_.task.final_set.lo);
      for (int dim : MovableCoordinates(ha_.locations[e.location]))
        d.goal.tolerance[dim] = std::min(d.goal.tolerance[dim], 0.5 * half[dim]);
    }
    return d;
  }

  void KnowRoutes(std::shared_ptr<const FeasibilityReport> routes) override {
    routes_ = std::move(routes);
    route_of_.clear();
    if (!routes_) return;
    for (std::size_t r = 0; r < routes_->feasible_routes.size(); ++r)
      route_of_.emplace(routes_->feasible_routes[r].sequence, static_cast<int>(r));
  }

  void UseLocationModels(const LocationModels* models) override { models_ = models; }

 private:
  // The LP's margins from what the run measured (measured_margins), and no plan solved
  // before reused as it stands once they grew.
  void SyncMeasured() {
    if (!models_ || !config_.subgoals.sequence.measured_margins || models_->DriftVersion() == drift_seen_) return;
    drift_seen_ = models_->DriftVersion();
    options_.invariant_deviation = models_->HeldDrift();
    plan_.OptionsChanged();
  }

  // The LP with the measured margins; where they leave no plan, without them (a margin
  // the guard cannot give is a preference, not a reason to give up the route).
  SequenceLpResult Plan(const std::vector<SequenceStep>& steps, const Vector& entry,
                        const std::optional<Vector>& first_end, const std::optional<Vector>& last_end) const {
    SequenceLpResult plan = PlanSequenceLp(ha_, steps, entry, options_, first_end, last_end);
    if (plan.feasible || options_.invariant_deviation.empty() || strict_) return plan;
    SequenceLpOptions plain = options_;
    plain.invariant_deviation.clear();
    return PlanSequenceLp(ha_, steps, entry, plain, first_end, last_end);
  }

  // Whether the rest from steps()[index], that step ending at `end`, has a plan; with
  // `strict`, one with the measured margins (Plan without its fallback).
  bool RestFeasible(int index, const Vector& entry, const Vector& end, bool strict) {
    struct Restore {
      bool& flag;
      ~Restore() { flag = false; }  // also where the LP throws (a stop request)
    } restore{strict_};
    strict_ = strict;
    return plan_.Rest(index, entry, end).feasible;
  }

  // The route check's plan of `edges` from `entry` where it is the LP Begin would solve:
  // the check's options (horizon) and entry (the task's), no measured deviation yet.
  const SequenceLpResult* KnownPlan(const std::vector<int>& edges, const Vector& entry) const {
    if (!routes_ || edges.empty() || routes_->horizon != options_.horizon) return nullptr;
    const Vector& start = ha_.task.initial_state;
    if (entry.size() != start.size() || !(entry.array() == start.array()).all()) return nullptr;
    for (const auto& location : options_.invariant_deviation)
      for (double d : location)
        if (d != 0.0) return nullptr;
    std::vector<int> states = {sga_.edges[edges[0]].from};
    for (int edge : edges) states.push_back(sga_.edges[edge].to);
    const auto found = route_of_.find(states);
    return found == route_of_.end() ? nullptr : &routes_->feasible_routes[found->second].plan;
  }

  std::vector<SequenceStep> StepsOf(const std::vector<int>& edges) const {
    std::vector<SequenceStep> steps;
    for (int edge : edges) steps.push_back({sga_.edges[edge].location, sga_.edges[edge].transition});
    return steps;
  }

  SequenceLpOptions options_;
  const LocationModels* models_ = nullptr;  // the run's (UseLocationModels)
  long drift_seen_ = 0;                     // models_->DriftVersion() options_ holds
  RecedingPlan plan_;       // the sequence LP of edges_, from each actual entry
  bool strict_ = false;     // Plan without its fallback (no plan without the measured margins)
  std::vector<int> edges_;  // the sequence plan_ plans
  std::shared_ptr<const FeasibilityReport> routes_;  // the run's route check, if any
  std::map<std::vector<int>, int> route_of_;         // its feasible routes by SGA states
};

using Factory = std::function<std::unique_ptr<SubgoalPolicy>(const sim::HybridAutomaton&, const SubgoalAutomaton&,
                                                             const LearnerConfig&)>;
const std::vector<std::pair<std::string, Factory>>& Registry() {
  static const std::vector<std::pair<std::string, Factory>> registry = {
      {"whole_guard", [](const auto& ha, const auto& sga, const auto& c) { return std::make_unique<WholeGuardPolicy>(ha, sga, c); }},
      {"reachable", [](const auto& ha, const auto& sga, const auto& c) { return std::make_unique<ReachablePolicy>(ha, sga, c); }},
      {"sequence", [](const auto& ha, const auto& sga, const auto& c) { return std::make_unique<SequencePolicy>(ha, sga, c); }},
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

void SubgoalSettings::Validate() const {
  RequireChoice("subgoals.policy", policy, SubgoalPolicyNames());
  RequireSetting(samples >= 1 && samples <= 10000000, "subgoals.samples", samples, "1..1e7");
  RequireSetting(refine_steps >= 0 && refine_steps <= 60, "subgoals.refine_steps", refine_steps, "0..60");
  RequireSetting(sequence.candidates >= 0 && sequence.candidates <= 100000, "subgoals.sequence.candidates",
                 sequence.candidates, "0..1e5");
}

}  // namespace anticipate::learning
