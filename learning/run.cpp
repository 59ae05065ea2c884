#include "learning/run.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "learning/route_feasibility.h"
#include "learning/value_iteration.h"

namespace anticipate::learning {

const char* ToString(SolveStatus status) {
  switch (status) {
    case SolveStatus::kSolved: return "solved";
    case SolveStatus::kIterationBudget: return "not solved: iteration budget spent";
    case SolveStatus::kTimeBudget: return "not solved: simulated-time budget spent";
    case SolveStatus::kNoSequence: return "not solved: no SGA sequence reaches sF";
    case SolveStatus::kInfeasible: return "not solved: infeasible in the model";
    case SolveStatus::kNonFinite: return "not solved: the state became non-finite";
  }
  return "?";
}

sim::Rng MakeStream(std::uint64_t seed, RngPurpose purpose) {
  // SplitMix64 (Steele et al. 2014) of seed and purpose: nearby seeds and purposes
  // give unrelated mt19937_64 seeds.
  auto mix = [](std::uint64_t z) {
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  };
  return sim::Rng(mix(mix(seed) ^ static_cast<std::uint64_t>(purpose)));
}

namespace {

template <class T>
std::shared_ptr<const T> Required(std::shared_ptr<const T> p, const char* what) {
  if (!p) throw std::invalid_argument(std::string("Run: no ") + what);
  return p;
}

}  // namespace

Run::Run(std::shared_ptr<const sim::HybridAutomaton> automaton, std::shared_ptr<const SubgoalAutomaton> sga,
         LearnerConfig config, std::uint64_t seed, std::unique_ptr<sim::Plant> plant,
         std::shared_ptr<const FeasibilityReport> routes)
    : automaton_(Required(std::move(automaton), "automaton")),
      sga_(Required(std::move(sga), "subgoal automaton")),
      config_(std::move(config)),
      plant_(std::move(plant)),
      values_(*automaton_, *sga_, config_, MakeStream(seed, RngPurpose::kFeatures)()),
      planner_rng_(MakeStream(seed, RngPurpose::kPlanner)),
      subgoal_rng_(MakeStream(seed, RngPurpose::kSubgoals)),
      start_rng_(MakeStream(seed, RngPurpose::kTrialStarts)),
      budget_(config_.budget.max_sim_seconds),
      tried_(sga_->edges.size(), false),
      failed_(sga_->edges.size(), false),
      entries_(sga_->edges.size()) {
  config_.Validate();
  if (!plant_) throw std::invalid_argument("Run: no plant");
  upper_ = MakeUpperLayer(config_.upper.planner);
  subgoals_ = MakeSubgoalPolicy(config_.subgoals.policy, *automaton_, *sga_, config_);
  models_ = std::make_unique<LocationModels>(*automaton_);
  subgoals_->UseLocationModels(models_.get());
  steps_before_ = plant_->Steps();
  done_ = config_.budget.max_iterations <= 0;
  failures_.assign(sga_->edges.size(), 0);
  if ((config_.upper.routes == "model_feasible")) {
    // Which routes the model can realise at all, before any trial: a task none of
    // whose routes it can ends here, honestly, instead of spending its budget.
    if (!routes || routes->horizon != config_.trainer.trial_seconds) {
      SequenceLpOptions options;
      options.horizon = config_.trainer.trial_seconds;
      routes = std::make_shared<const FeasibilityReport>(CheckRoutes(*automaton_, *sga_, options));
    }
    subgoals_->KnowRoutes(routes);
    const FeasibilityReport& report = *routes;
    for (const auto& r : report.feasible_routes) routes_.push_back(r.sequence);
    route_failures_.assign(routes_.size(), 0);
    failed_under_.assign(routes_.size(), {});
    if (!report.feasible) {
      done_ = true;
      result_.status = SolveStatus::kInfeasible;
      result_.infeasible_reason = report.blocked_by;
      result_.final_state = automaton_->task.initial_state;
      result_.final_location = automaton_->task.initial_location;
      UpdateTotals();
    }
  }
}

const IterationRecord& Run::Iterate() {
  if (done_) throw std::logic_error("Run::Iterate: the run is done");
  if (stop_ && stop_->load()) throw sim::Stopped();
  const sim::HybridAutomaton& ha = *automaton_;
  const SubgoalAutomaton& sga = *sga_;
  sim::Plant& plant = *plant_;
  const int iteration = result_.iterations + 1;
  IterationRecord record;
  record.iteration = iteration;
  // Eq. 8 for every edge that has been executed: c = V(entry), low if it failed.
  record.rewards.assign(sga.edges.size(), config_.upper.initial_reward);
  for (std::size_t e = 0; e < sga.edges.size(); ++e)
    if (tried_[e])
      record.rewards[e] = values_.ValueFor(static_cast<int>(e)).Value(entries_[e]) -
                          (!failed_[e]                    ? 0.0
                           : config_.upper.repeated_failures ? config_.upper.failure_penalty * failures_[e]
                                                       : config_.upper.failure_penalty);
  record.values = RunValueIteration(sga, record.rewards).values;  // the table is printed for every planner
  int route = -1;
  if ((config_.upper.routes == "model_feasible")) {
    // Among the routes the model can realise, leaving out those that failed under
    // exactly these rewards (nothing learned since: they would fail the same way).
    std::vector<std::vector<int>> candidates;
    std::vector<double> penalties;
    std::vector<int> index;
    for (int pass = 0; pass < 2 && candidates.empty(); ++pass)
      for (std::size_t r = 0; r < routes_.size(); ++r) {
        if (pass == 0 && failed_under_[r] == record.rewards) continue;
        candidates.push_back(routes_[r]);
        penalties.push_back(config_.upper.repeated_failures ? config_.upper.failure_penalty * route_failures_[r] : 0.0);
        index.push_back(static_cast<int>(r));
      }
    record.sequence = upper_->PlanAmong(sga, record.rewards, candidates, penalties, planner_rng_);
    for (std::size_t c = 0; c < candidates.size(); ++c)
      if (candidates[c] == record.sequence) route = index[c];
  } else {
    record.sequence = upper_->Plan(sga, record.rewards, planner_rng_);
  }
  if (iteration == 1) result_.first_sequence = record.sequence;
  result_.iterations = iteration;
  result_.sequence = record.sequence;
  if (record.sequence.empty()) {
    result_.status = SolveStatus::kNoSequence;
    if (result_.final_state.size() == 0) {  // nothing ran: the task still stands where it starts
      result_.final_state = automaton_->task.initial_state;
      result_.final_location = automaton_->task.initial_location;
    }
    done_ = true;
    result_.trace.push_back(std::move(record));
    UpdateTotals();
    return result_.trace.back();
  }
  std::vector<int> edges;
  for (std::size_t i = 0; i + 1 < record.sequence.size(); ++i)
    edges.push_back(sga.FindEdge(record.sequence[i], record.sequence[i + 1]));

  subgoals_->BeginSequence(edges, ha.task.initial_state, values_, subgoal_rng_);

  // Forward: subgoal, then Alg. 2 for each subtask, executing as it goes.
  plant.SetState(ha.task.initial_location, ha.task.initial_state);
  Vector entry = ha.task.initial_state;
  std::vector<sim::TrajectoryPoint> trajectory;
  double t = 0;
  bool solved = false;
  std::string non_finite;  // where the state became non-finite, if it did
  Vector end_state;        // then: the last finite state (the plant holds NaN)
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const int edge = edges[i];
    const SgaEdge& e = sga.edges[edge];
    SubtaskRecord sub;
    sub.edge = edge;
    sub.entry = entry;
    tried_[edge] = true;
    entries_[edge] = entry;
    failed_[edge] = true;
    const SubgoalDecision decision = subgoals_->Choose(edges, static_cast<int>(i), entry, values_, subgoal_rng_);
    auto give_up = [&](SubtaskOutcome outcome) {
      upper_->Record(edge, false);
      sub.outcome = outcome;
      sub.end = entry;
      record.subtasks.push_back(sub);
    };
    if (!decision.found) {
      give_up(decision.no_plan ? SubtaskOutcome::kNoPlan : SubtaskOutcome::kNoCandidate);
      break;
    }
    ValueFunction& value = values_.ValueFor(edge);
    value.SetTarget(decision.target);  // weights are kept: what was learned warm-starts the new target
    value.LayOver(entry);
    sub.target = decision.target;
    record.subgoals[e.to] = decision.target;
    if (decision.vetoed) {
      give_up(SubtaskOutcome::kModelUnreachable);
      break;
    }
    // What any subtask in this location refit of the drive holds for every one there
    // (TrainSubtask refits from its greedy rollouts, the last of which the execution repeats).
    value.SetInputScale(std::min(value.InputScale(), models_->InputScale(e.location)));
    int trial_index = 0;
    TrialObserver observer;
    if (on_trial_)
      observer = [&](const std::vector<sim::TrajectoryPoint>& points) { on_trial_(iteration, edge, trial_index++, points); };
    TrainingWatch watch;
    watch.stop = stop_;
    if (on_progress_) {
      RunProgress progress;
      progress.iteration = iteration;
      progress.max_iterations = config_.budget.max_iterations;
      progress.subtask = static_cast<int>(i);
      progress.subtasks = static_cast<int>(edges.size());
      progress.edge = edge;
      const long steps_at_start = plant.Steps() - steps_before_ + other_steps_;
      watch.on_progress = [&, progress, steps_at_start](int trials, long steps) mutable {
        progress.trials = trials;
        progress.steps = steps_at_start + steps;
        progress.sim_seconds = budget_.spent();
        on_progress_(progress);
      };
      watch.on_progress(0, 0);
    }
    const TrainingResult training =
        TrainSubtask(plant, value, decision.goal, entry, config_, start_rng_, budget_, observer, trial_threads_, watch);
    other_steps_ += training.other_plant_steps;
    other_physics_steps_ += training.other_plant_physics_steps;
    const auto diverged = [&](const std::string& where, long step, const Vector& from) {
      std::ostringstream reason;
      reason << "at step " << step << " of " << where << " in location " << ha.locations[e.location].name
             << ", iteration " << iteration << ", from the state (";
      for (int d = 0; d < from.size(); ++d) reason << (d ? ", " : "") << from[d];
      reason << ")";
      non_finite = reason.str();
      sub.trials = training.trials;
      sub.samples = training.samples;
      sub.steps = training.steps;
      sub.seconds = training.seconds;
      give_up(SubtaskOutcome::kNonFinite);
      record.subtasks.back().end = from;
      end_state = from;
    };
    if (training.non_finite) {
      diverged("a trial or rollout of training", training.non_finite_step, training.non_finite_from);
      break;
    }
    // The execution: one greedy rollout from the entry, recorded.
    TrialOptions execute;
    execute.learn = false;
    execute.max_seconds = config_.trainer.trial_seconds;
    execute.time_offset = t;
    execute.record = &trajectory;
    execute.stop = stop_;
    const TrialResult run = RunTrial(plant, value, decision.goal, entry, config_, execute);
    if (run.end == sim::RolloutEnd::kNonFinite) {
      budget_.Charge(run.seconds);
      diverged("the execution", run.steps, run.state);
      record.subtasks.back().steps += run.steps;
      record.subtasks.back().seconds += run.seconds;
      break;
    }
    sub.input_scale = value.InputScale();
    sub.refits = training.refits;
    models_->CutInputScale(e.location, value.InputScale());
    models_->ObserveDrift(e.location, training.rollout.constant_drift);
    models_->ObserveDrift(e.location, run.constant_drift);
    sub.held_drift = models_->HeldDrift()[e.location];
    budget_.Charge(run.seconds);
    t += run.seconds;
    sub.trials = training.trials;
    sub.curve = training.curve;
    sub.samples = training.samples;
    sub.restored = training.restored;
    sub.steps = training.steps + run.steps;
    sub.seconds = training.seconds + run.seconds;
    sub.execution_steps = run.steps;
    sub.execution_seconds = run.seconds;
    sub.sample_seconds = training.sample_seconds;
    sub.end = run.state;
    sub.outcome = OutcomeOf(run.end);
    record.subtasks.push_back(sub);
    const bool reached = run.end == sim::RolloutEnd::kReached;
    upper_->Record(edge, reached);
    if (!reached) break;
    failed_[edge] = false;
    failures_[edge] = 0;
    if (e.transition < 0) {
      solved = true;
      break;
    }
    if (!plant.Take(e.transition)) {
      record.subtasks.back().outcome = SubtaskOutcome::kPlantRefused;
      failed_[edge] = true;
      break;
    }
    entry = plant.State();
  }
  if (!solved && !record.subtasks.empty()) ++failures_[record.subtasks.back().edge];  // the edge that failed
  if (!solved && route >= 0) {
    ++route_failures_[route];
    failed_under_[route] = record.rewards;
  }
  result_.final_state = non_finite.empty() ? plant.State() : end_state;
  result_.final_location = plant.Location();
  result_.subgoals = record.subgoals;
  result_.trajectory = std::move(trajectory);
  result_.trace.push_back(std::move(record));
  if (!non_finite.empty()) {
    result_.status = SolveStatus::kNonFinite;
    result_.infeasible_reason = non_finite;
    done_ = true;
  } else if (solved) {
    result_.status = SolveStatus::kSolved;
    result_.solved = true;
    done_ = true;
  } else if (budget_.Spent()) {
    result_.status = SolveStatus::kTimeBudget;
    done_ = true;
  } else if (iteration >= config_.budget.max_iterations) {
    result_.status = SolveStatus::kIterationBudget;
    done_ = true;
  }
  UpdateTotals();
  return result_.trace.back();
}

void Run::UpdateTotals() {
  const Vector centre = automaton_->task.final_set.Center();
  // No execution yet (no sequence in the first iteration): no final state to measure.
  result_.final_error = result_.final_state.size() == centre.size()
                            ? (result_.final_state - centre).lpNorm<Eigen::Infinity>()
                            : 0.0;
  result_.sim_steps = plant_->Steps() - steps_before_ + other_steps_;
  result_.td_samples = 0;
  result_.execution_steps = 0;
  result_.execution_seconds = 0;
  result_.td_seconds = 0;
  for (const auto& it : result_.trace)
    for (const auto& sub : it.subtasks) {
      result_.td_samples += sub.samples;
      result_.td_seconds += sub.sample_seconds;
      result_.execution_steps += sub.execution_steps;
      result_.execution_seconds += sub.execution_seconds;
    }
  result_.validation_steps = result_.sim_steps - result_.td_samples - result_.execution_steps;
  result_.last_execution_steps = 0;
  result_.last_execution_seconds = 0;
  // The iteration the trajectory is of: the last that planned a sequence.
  for (auto it = result_.trace.rbegin(); it != result_.trace.rend(); ++it) {
    if (it->sequence.empty()) continue;
    for (const auto& sub : it->subtasks) {
      result_.last_execution_steps += sub.execution_steps;
      result_.last_execution_seconds += sub.execution_seconds;
    }
    break;
  }
  result_.sim_seconds = budget_.spent();
  result_.validation_seconds = std::max(0.0, result_.sim_seconds - result_.td_seconds - result_.execution_seconds);
}

SolveResult Run::Solve(const std::function<void(const IterationRecord&)>& on_iteration) {
  while (!done_) {
    const IterationRecord& record = Iterate();
    if (on_iteration) on_iteration(record);
  }
  return result_;
}

}  // namespace anticipate::learning
