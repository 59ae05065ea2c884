#include "learning/td_learner.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <memory>
#include <optional>
#include <thread>

#include "learning/gain_actor.h"
#include "learning/linear_model.h"
#include "learning/td_deviation.h"
#include "learning/td_update.h"

namespace anticipate::learning {

bool SubtaskGoal::Reached(const Vector& x) const {
  return ((x - target).cwiseAbs().array() <= tolerance.array()).all() && set.Contains(x);
}

double SubtaskGoal::Distance(const Vector& x) const {
  if (x.size() != target.size()) return INFINITY;
  const double d = ((x - target).cwiseAbs().array() / tolerance.array().max(1e-300)).maxCoeff();
  return std::isfinite(d) ? d : INFINITY;
}

const std::vector<std::string>& ExitValueNames() {
  static const std::vector<std::string> names = {"stay", "worst"};
  return names;
}

namespace {

// td.exit = worst: where V is taken to stay after a step that leaves the invariant, the
// invariant box's corner farthest from x_s (per coordinate, the bound farther from it);
// empty where a bound is not finite (then the exit itself, td.exit = stay).
Vector WorstCorner(const ValueFunction& value, const LearnerConfig& config) {
  if (config.td.exit != "worst" || !value.HasTarget()) return {};
  const sim::Box& box = value.automaton().locations[value.location()].invariant;
  const Vector& x_s = value.target();
  Vector corner(x_s.size());
  for (int k = 0; k < x_s.size(); ++k) {
    if (!std::isfinite(box.lo[k]) || !std::isfinite(box.hi[k])) return {};
    corner[k] = std::abs(box.lo[k] - x_s[k]) > std::abs(box.hi[k] - x_s[k]) ? box.lo[k] : box.hi[k];
  }
  return corner;
}

}  // namespace

TrialResult RunTrial(sim::Plant& plant, ValueFunction& value, const SubtaskGoal& goal, const Vector& x0,
                     const LearnerConfig& config, const TrialOptions& options) {
  const int z = value.location();
  const double dt = config.td.time_step;
  const double keep = 1.0 - dt / config.td.tau;
  const sim::Polytope invariant = value.automaton().locations[z].InvariantSet();
  const std::unique_ptr<TdUpdate> update = options.learn ? MakeTdUpdate(config, value.RbfSize()) : nullptr;
  RbfFeatures prev_features, features;
  RbfFeatures* want = options.learn ? &features : nullptr;
  double td_sum = 0;
  double v_prev = 0;  // the learned part of V at the state before the step
  Vector gradient;
  // What the model holds constant here (a orthogonal to what the location can move):
  // how far the plant moves it is the model's error, measured by one rule
  // (HeldRowMeter) for the margins (the invariant's rows) and the refit (and the goal's
  // coordinates).
  const sim::Location& location = value.automaton().locations[z];
  const bool refit = config.trainer.model_refit;
  HeldRowMeter meter(refit ? WatchRows(location, goal.target, goal.tolerance) : WatchRows(location));
  std::optional<InputResponseFit> fit;
  if (refit) fit.emplace(location, value.automaton().InputLimits(), value.InputScale(), meter.rows());

  // Exploration (learning trials only): per input, n(t) of unit variance, low-pass
  // filtered with tau_n, sampled exactly at the control steps (an Ornstein-Uhlenbeck
  // process), from the trial's own seed.
  const TdSettings::Exploration& explore = config.td.exploration;
  const bool exploring = options.learn && options.explore && explore.sigma > 0;
  std::optional<sim::Rng> noise_rng;  // seeded only where the trial explores
  std::normal_distribution<double> normal(0.0, 1.0);
  const double hold = std::exp(-dt / explore.time_constant);
  const double fresh = std::sqrt(1.0 - hold * hold);
  Vector noise, exploration;
  if (exploring) {
    noise_rng.emplace(options.exploration_seed);
    noise.resize(value.automaton().InputDimension());
    for (int i = 0; i < noise.size(); ++i) noise[i] = normal(*noise_rng);  // at rest from the start
  }

  // td.policy = gain_actor: Eq. 7 times the actor's learned gain (learning/gain_actor.h),
  // which learns on the trials that explore.
  std::optional<GainActor> actor;
  if (value.ActorSize() > 0)
    actor.emplace(config.td, value.automaton().InputDimension(), value.FeatureCount(), value.ActorOffset(),
                  options.learn && options.explore, options.exploration_seed);
  const Vector bounds = value.InputBounds();
  const Vector worst = WorstCorner(value, config);
  // dV/dx for the policy; the learned part of V and dV/dw for TD (and the actor);
  // current weights.
  const auto control = [&](const Vector& x) {
    meter.See(x);
    value.Value(x, &gradient, options.learn || actor ? &prev_features : nullptr, &v_prev);
    Vector u;
    if (!exploring) {
      u = value.ControlFromGradient(gradient);  // Eq. 7
    } else {
      exploration = explore.sigma * noise;
      for (int i = 0; i < noise.size(); ++i) noise[i] = hold * noise[i] + fresh * normal(*noise_rng);
      u = value.ControlFromGradient(gradient, &exploration);
    }
    if (actor) actor->Apply(value.weights(), prev_features, bounds, u);
    return u;
  };
  const auto reached = [&](const Vector& x) { return goal.Reached(x); };
  // value.model_prior.deviation_td: TD on the plant's deviation from the model.
  const std::optional<ModelDeviation> deviation = ModelDeviation::For(value, config);
  // Stalling (options.stall_seconds): the closest the trial has come to x_s, in
  // tolerances (max over coordinates), and how many steps ago it last came a whole
  // tolerance closer.
  double closest = goal.Distance(x0);
  long stalled_steps = 0;
  const long stall_steps = options.stall_seconds > 0 ? std::max(1L, std::lround(options.stall_seconds / dt)) : 0;
  const auto td_step = [&](const Vector& x, const Vector& u, const Vector& next, bool at_goal, bool left) -> bool {
    if (fit) fit->Add(x, u, next, dt);
    const double r = value.LearnedReward(x, u);
    double v_next = 0;  // V = 0 at the subgoal
    if (left) {
      // Stuck at the boundary: the discounted cost of staying there (td.exit = stay),
      // or at the invariant's worst corner (worst).
      v_next = config.td.tau * value.LearnedReward(worst.size() ? worst : next, Vector::Zero(u.size()));
    } else if (!at_goal) {
      v_next = value.LearnedValue(next, want);
    }
    double delta = r + (keep * v_next - v_prev) / dt;  // Eq. 5
    if (deviation) delta -= deviation->Error(x, u, r, at_goal, left, goal);  // what the model would err by
    td_sum += std::abs(delta);
    if (options.learn) {
      const bool terminal = at_goal || left;
      // The actor first: its rule reads phi(x(t - dt)), which a critic's step leaves as it is.
      if (actor) actor->Learn(value.weights(), delta, prev_features);
      update->Step(value.weights(), delta, prev_features, terminal ? nullptr : &features);  // Eq. 6 or a trace
    }
    if (stall_steps == 0) return true;
    const double d = goal.Distance(next);
    if (d <= closest - 1.0) {
      closest = d;
      stalled_steps = 0;
      return true;
    }
    return ++stalled_steps < stall_steps;
  };
  sim::RolloutOptions rollout;
  rollout.time_step = dt;
  rollout.max_seconds = options.max_seconds;
  rollout.time_offset = options.time_offset;
  rollout.record = options.record;
  rollout.stop = options.stop;
  const sim::RolloutResult run = sim::Rollout(plant, z, x0, invariant, value.automaton().InputDimension(), control,
                                              reached, td_step, rollout);
  TrialResult result;
  result.end = run.end;
  result.seconds = run.seconds;
  result.steps = run.steps;
  result.state = run.state;
  result.mean_abs_td = result.steps ? td_sum / result.steps : 0.0;
  if (meter.Started()) meter.See(run.state);
  result.constant_drift = meter.ConstraintDrift();
  if (fit) result.response = fit->Result(meter);
  return result;
}

std::vector<TrialStart> StartsAt(const std::vector<Vector>& states) {
  std::vector<TrialStart> starts(states.size());
  for (std::size_t j = 0; j < states.size(); ++j) starts[j].x0 = states[j];
  return starts;
}

TrialOptions ForTrial(TrialOptions options, const TrialStart& start) {
  options.exploration_seed = start.exploration_seed;
  options.explore = start.explore;
  return options;
}

std::vector<BatchTrial> RunBatch(sim::Plant& plant, const ValueFunction& value, const SubtaskGoal& goal,
                                 const std::vector<TrialStart>& starts, const LearnerConfig& config,
                                 const TrialOptions& options, int threads,
                                 std::vector<std::vector<TrajectoryPoint>>* records) {
  const int n = static_cast<int>(starts.size());
  std::vector<BatchTrial> out(n);
  if (records) records->assign(n, {});
  std::vector<std::exception_ptr> errors(n);
  // A plant that cannot make fresh ones runs the batch itself, in order (history and all).
  std::unique_ptr<sim::Plant> first = plant.Fresh();
  const bool separate = first != nullptr;
  const auto run = [&](int j) {
    try {
      ValueFunction own = value;  // the batch's starting weights, learned on alone
      std::unique_ptr<sim::Plant> fresh = j == 0 ? std::move(first) : separate ? plant.Fresh() : nullptr;
      // Stepping the caller's plant beside other workers would be a race, not a fallback.
      if (separate && !fresh) throw std::logic_error("Plant::Fresh returned no plant after it had returned one");
      TrialOptions o = ForTrial(options, starts[j]);
      o.record = records ? &(*records)[j] : nullptr;
      out[j].result = RunTrial(fresh ? *fresh : plant, own, goal, starts[j].x0, config, o);
      out[j].weights = std::move(own.weights());
      out[j].own_plant = fresh != nullptr;
      if (fresh && fresh->Physics()) out[j].physics_steps = fresh->Physics()->PhysicsSteps();
    } catch (...) {
      errors[j] = std::current_exception();
    }
  };
  const int workers = separate ? std::clamp(threads, 1, std::max(n, 1)) : 1;
  if (workers == 1) {
    for (int j = 0; j < n; ++j) run(j);
  } else {
    // Trials are taken in order by whichever worker is free; each writes only its slot.
    std::atomic<int> next{0};
    const auto work = [&] {
      for (int j; (j = next.fetch_add(1)) < n;) run(j);
    };
    std::vector<std::thread> pool;
    try {
      for (int t = 1; t < workers; ++t) pool.emplace_back(work);
    } catch (const std::system_error&) {
      // No more threads to be had (ulimit -u): the ones started and this one share the
      // trials; the result is the same for any number of workers.
    }
    work();
    for (auto& t : pool) t.join();
  }
  for (const auto& e : errors)  // the first trial's error, whatever thread saw one first
    if (e) std::rethrow_exception(e);
  return out;
}

}  // namespace anticipate::learning
