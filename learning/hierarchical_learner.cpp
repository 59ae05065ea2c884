#include "learning/hierarchical_learner.h"

#include <algorithm>
#include <cmath>

#include "learning/linear_model.h"
#include "learning/planners.h"
#include "learning/subgoal_selection.h"
#include "learning/value_iteration.h"

namespace anticipate::learning {

const char* ToString(SolveStatus status) {
  switch (status) {
    case SolveStatus::kSolved: return "solved";
    case SolveStatus::kIterationBudget: return "not solved: iteration budget spent";
    case SolveStatus::kTimeBudget: return "not solved: simulated-time budget spent";
    case SolveStatus::kNoSequence: return "not solved: no SGA sequence reaches sF";
  }
  return "?";
}

HierarchicalLearner::HierarchicalLearner(const sim::HybridAutomaton& automaton, const SubgoalAutomaton& sga,
                                         LearnerConfig config, std::uint64_t seed)
    : automaton_(automaton),
      sga_(sga),
      config_(std::move(config)),
      rng_(seed),
      tried_(sga.edges.size(), false),
      failed_(sga.edges.size(), false),
      entries_(sga.edges.size()),
      attempts_(sga.edges.size(), 0),
      successes_(sga.edges.size(), 0) {
  config_.Validate();
}

ValueFunction& HierarchicalLearner::ValueFor(int edge) {
  auto& slot = values_[KeyOf(edge)];
  if (!slot) slot = std::make_unique<ValueFunction>(automaton_, sga_.edges[edge].location, config_);
  return *slot;
}

const ValueFunction* HierarchicalLearner::ValueOf(int edge) const {
  const auto it = values_.find(KeyOf(edge));
  return it == values_.end() ? nullptr : it->second.get();
}

SubtaskGoal HierarchicalLearner::GoalOf(int edge, const Vector& target) const {
  const SgaEdge& e = sga_.edges[edge];
  SubtaskGoal goal;
  goal.target = target;
  goal.tolerance = Vector::Constant(target.size(), config_.reach_tolerance);
  for (int d = 0; d < goal.tolerance.size(); ++d)
    if (automaton_.variables[d].reach_tolerance > 0) goal.tolerance[d] = automaton_.variables[d].reach_tolerance;
  if (e.transition >= 0) {
    goal.set = automaton_.Guard(e.transition);
  } else {  // into sF: in the final set, and as close as a subgoal in what the location moves
    const Vector half = 0.5 * (automaton_.task.final_set.hi - automaton_.task.final_set.lo);
    const std::vector<int> movable = MovableCoordinates(automaton_.locations[e.location]);
    for (int d = 0; d < half.size(); ++d) {
      const bool moves = std::find(movable.begin(), movable.end(), d) != movable.end();
      goal.tolerance[d] = moves ? std::min(goal.tolerance[d], half[d]) : half[d];
    }
    goal.set = automaton_.locations[e.location].InvariantSet();
    goal.set.box.lo = goal.set.box.lo.cwiseMax(automaton_.task.final_set.lo);
    goal.set.box.hi = goal.set.box.hi.cwiseMin(automaton_.task.final_set.hi);
  }
  return goal;
}

bool HierarchicalLearner::ChooseSubgoal(int edge, int next, const Vector& origin, const Matrix& basis,
                                        Vector& subgoal) {
  const SgaEdge& e = sga_.edges[edge];
  if (e.transition < 0) {  // into sF: x_sF := x_F
    subgoal = automaton_.task.final_set.Center();
    return true;
  }
  const sim::Transition& t = automaton_.transitions[e.transition];
  const ValueFunction* v_next = next >= 0 ? &ValueFor(next) : nullptr;
  const auto objective = [&](const Vector& x) { return v_next ? v_next->Value(t.reset.Apply(x)) : 0.0; };
  const SubgoalChoice choice = SelectSubgoal(automaton_.Guard(e.transition), origin, basis, objective,
                                             config_.subgoal_samples, config_.subgoal_refine_steps, rng_);
  if (choice.found) subgoal = choice.state;
  return choice.found;
}

SolveResult HierarchicalLearner::Solve(sim::Plant& plant,
                                       const std::function<void(const IterationRecord&)>& on_iteration) {
  SolveResult result;
  const int n = automaton_.StateDimension();
  const long steps_before = plant.Steps();
  double seconds_left = config_.max_sim_seconds;
  const Matrix everywhere = Matrix::Identity(n, n);

  for (int iteration = 1; iteration <= config_.max_iterations; ++iteration) {
    IterationRecord record;
    record.iteration = iteration;
    // Eq. 8 for every edge that has been executed: c = V(entry), low if it failed.
    record.rewards.assign(sga_.edges.size(), config_.initial_reward);
    for (std::size_t e = 0; e < sga_.edges.size(); ++e)
      if (tried_[e])
        record.rewards[e] = ValueFor(static_cast<int>(e)).Value(entries_[e]) - (failed_[e] ? config_.failure_penalty : 0.0);
    ValueIterationResult plan = RunValueIteration(sga_, record.rewards);
    if (config_.planner == "random") {
      plan.sequence = RandomSequence(sga_, rng_);
    } else if (config_.planner == "dirl") {
      std::vector<double> costs(sga_.edges.size());
      for (std::size_t e = 0; e < costs.size(); ++e) costs[e] = ReachCost(successes_[e], attempts_[e]);
      plan.sequence = ShortestPath(sga_, costs);
    }
    record.values = plan.values;  // the value-iteration table is printed for every planner
    record.sequence = plan.sequence;
    if (iteration == 1) result.first_sequence = plan.sequence;
    result.iterations = iteration;
    result.sequence = plan.sequence;
    if (plan.sequence.empty()) {
      result.status = SolveStatus::kNoSequence;
      result.trace.push_back(record);
      if (on_iteration) on_iteration(result.trace.back());
      break;
    }
    std::vector<int> edges;
    for (std::size_t i = 0; i + 1 < plan.sequence.size(); ++i)
      edges.push_back(sga_.FindEdge(plan.sequence[i], plan.sequence[i + 1]));

    // Subgoal targets from the end of the sequence backwards, over whole guards, so
    // that the value functions Eq. 9 consults below already aim at this sequence.
    if (config_.reachable_candidates) {
      for (int i = static_cast<int>(edges.size()) - 1; i >= 0; --i) {
        Vector target;
        if (ChooseSubgoal(edges[i], i + 1 < static_cast<int>(edges.size()) ? edges[i + 1] : -1,
                          Vector::Zero(n), everywhere, target))
          ValueFor(edges[i]).SetTarget(target);
      }
    }

    // Forward: Eq. 9 then Alg. 2 for each subtask, executing as it goes.
    plant.SetState(automaton_.task.initial_location, automaton_.task.initial_state);
    Vector entry = automaton_.task.initial_state;
    std::vector<TrajectoryPoint> trajectory;
    double t = 0;
    bool solved = false;
    for (std::size_t i = 0; i < edges.size(); ++i) {
      const int edge = edges[i];
      const SgaEdge& e = sga_.edges[edge];
      const sim::Location& z = automaton_.locations[e.location];
      const int next = i + 1 < edges.size() ? edges[i + 1] : -1;
      SubtaskRecord sub;
      sub.edge = edge;
      sub.entry = entry;
      tried_[edge] = true;
      entries_[edge] = entry;
      failed_[edge] = true;
      Vector target;
      const bool found = config_.reachable_candidates ? ChooseSubgoal(edge, next, entry, ReachableBasis(z), target)
                                                      : ChooseSubgoal(edge, next, Vector::Zero(n), everywhere, target);
      if (!found) {
        ++attempts_[edge];
        sub.outcome = "not reached: no reachable point in the guard";
        sub.end = entry;
        record.subtasks.push_back(sub);
        break;
      }
      ValueFunction& value = ValueFor(edge);
      value.SetTarget(target);  // weights are kept: what was learned warm-starts the new target
      sub.target = target;
      record.subgoals[e.to] = target;
      const SubtaskGoal goal = GoalOf(edge, target);
      if (config_.skip_unreachable) {
        const Matrix basis = ReachableBasis(z);
        const Vector offset = target - entry;
        const Vector stuck = offset - basis * (basis.transpose() * offset);
        if ((stuck.cwiseAbs().array() > goal.tolerance.array()).any()) {
          ++attempts_[edge];
          sub.outcome = "not reached: the model puts the subgoal out of reach";
          sub.end = entry;
          record.subtasks.push_back(sub);
          break;
        }
      }
      int trial_index = 0;
      TrialObserver observer;
      if (on_trial_)
        observer = [&](const std::vector<TrajectoryPoint>& points) { on_trial_(iteration, edge, trial_index++, points); };
      const TrainingResult training = TrainSubtask(plant, value, goal, entry, config_, rng_, seconds_left, observer);
      // The execution: one greedy rollout from the entry, recorded.
      TrialOptions execute;
      execute.learn = false;
      execute.max_seconds = config_.trial_seconds;
      execute.time_offset = t;
      execute.record = &trajectory;
      const TrialResult run = RunTrial(plant, value, goal, entry, config_, execute);
      seconds_left -= run.seconds;
      t += run.seconds;
      sub.trials = training.trials;
      sub.steps = training.steps + run.steps;
      sub.seconds = training.seconds + run.seconds;
      sub.end = run.state;
      const bool reached = run.end == TrialEnd::kReached;
      sub.outcome = reached ? "reached" : std::string("not reached: ") + ToString(run.end);
      record.subtasks.push_back(sub);
      ++attempts_[edge];
      if (!reached) break;
      ++successes_[edge];
      failed_[edge] = false;
      if (e.transition < 0) {
        solved = true;
        break;
      }
      if (!plant.Take(e.transition)) {
        record.subtasks.back().outcome = "not reached: the plant refused the transition";
        failed_[edge] = true;
        break;
      }
      entry = plant.State();
    }
    result.final_state = plant.State();
    result.final_location = plant.Location();
    result.subgoals = record.subgoals;
    result.trajectory = std::move(trajectory);
    result.trace.push_back(std::move(record));
    if (on_iteration) on_iteration(result.trace.back());
    if (solved) {
      result.status = SolveStatus::kSolved;
      result.solved = true;
      break;
    }
    if (seconds_left <= 0) {
      result.status = SolveStatus::kTimeBudget;
      break;
    }
  }
  result.final_error = (result.final_state - automaton_.task.final_set.Center()).lpNorm<Eigen::Infinity>();
  result.sim_steps = plant.Steps() - steps_before;
  result.sim_seconds = config_.max_sim_seconds - seconds_left;
  return result;
}

}  // namespace anticipate::learning
