#include "learning/td_learner.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <memory>
#include <optional>
#include <thread>
#include <unordered_map>

#include "learning/linear_model.h"

namespace anticipate::learning {

bool SubtaskGoal::Reached(const Vector& x) const {
  return ((x - target).cwiseAbs().array() <= tolerance.array()).all() && set.Contains(x);
}

namespace {

// Residual-gradient step on the sparse gradient g = ((1 - dt/tau) phi(x) - phi(x_prev)) / dt,
// normalised by |g|^2 so that eta is the fraction of delta removed (Eq. 6).
class SparseUpdate {
 public:
  explicit SparseUpdate(int size) : acc_(size, 0.0) {}
  void Apply(Vector& w, double delta, double eta, double now_scale, const RbfFeatures* now, double prev_scale,
             const RbfFeatures& prev) {
    touched_.clear();
    auto add = [&](const RbfFeatures& f, double scale) {
      for (std::size_t k = 0; k < f.index.size(); ++k) {
        const int i = f.index[k];
        if (acc_[i] == 0.0) touched_.push_back(i);
        acc_[i] += scale * f.value[k];
      }
    };
    add(prev, prev_scale);
    if (now) add(*now, now_scale);
    double norm2 = 0;
    for (int i : touched_) norm2 += acc_[i] * acc_[i];
    if (norm2 > 1e-300) {
      const double step = -eta * delta / norm2;
      for (int i : touched_) w[i] += step * acc_[i];
    }
    for (int i : touched_) acc_[i] = 0.0;
  }

 private:
  std::vector<double> acc_;
  std::vector<int> touched_;
};

}  // namespace

TrialResult RunTrial(sim::Plant& plant, ValueFunction& value, const SubtaskGoal& goal, const Vector& x0,
                     const LearnerConfig& config, const TrialOptions& options) {
  const int z = value.location();
  const double dt = config.time_step;
  const double keep = 1.0 - dt / config.tau;
  const sim::Polytope invariant = value.automaton().locations[z].InvariantSet();
  SparseUpdate update(value.RbfSize());
  RbfFeatures prev_features, features;
  RbfFeatures* want = options.learn ? &features : nullptr;
  double td_sum = 0;
  double v_prev = 0;  // the learned part of V at the state before the step
  Vector gradient;
  // Constraints the model holds constant here (a orthogonal to what the location can
  // move): how far the plant moves them is the model's error, measured per step.
  const auto& constraints = value.automaton().locations[z].invariant_constraints;
  const Matrix basis = ReachableBasis(value.automaton().locations[z]);
  std::vector<int> constant;
  std::vector<double> start(constraints.size(), 0.0), drift(constraints.size(), 0.0);
  for (std::size_t k = 0; k < constraints.size(); ++k)
    if (HeldConstant(basis, constraints[k].a)) constant.push_back(static_cast<int>(k));
  bool started = false;  // measured from the first state the law sees (a plant may settle x0)
  std::optional<InputResponseFit> fit;
  if (config.model_refit)
    fit.emplace(value.automaton().locations[z], value.automaton().InputLimits(), value.InputScale(), goal.target,
                goal.tolerance);

  // dV/dx for the policy; the learned part of V and dV/dw for TD; current weights.
  const auto control = [&](const Vector& x) {
    if (!started) {
      for (int k : constant) start[k] = constraints[k].a.dot(x);
      started = true;
    }
    for (int k : constant) drift[k] = std::max(drift[k], std::abs(constraints[k].a.dot(x) - start[k]));
    value.Value(x, &gradient, options.learn ? &prev_features : nullptr, &v_prev);
    return value.ControlFromGradient(gradient);  // Eq. 7
  };
  const auto reached = [&](const Vector& x) { return goal.Reached(x); };
  const auto td_step = [&](const Vector& x, const Vector& u, const Vector& next, bool at_goal, bool left) {
    if (fit) fit->Add(x, u, next, dt);
    const double r = value.LearnedReward(x, u);
    double v_next = 0;  // V = 0 at the subgoal
    if (left) {
      // Stuck at the boundary: the discounted cost of staying there.
      v_next = config.tau * value.LearnedReward(next, Vector::Zero(u.size()));
    } else if (!at_goal) {
      v_next = value.LearnedValue(next, want);
    }
    const double delta = r + (keep * v_next - v_prev) / dt;  // Eq. 5
    td_sum += std::abs(delta);
    if (options.learn) {
      const bool terminal = at_goal || left;
      update.Apply(value.weights(), delta, config.eta, terminal ? 0.0 : keep / dt, terminal ? nullptr : &features,
                   -1.0 / dt, prev_features);  // Eq. 6
    }
  };
  sim::RolloutOptions rollout;
  rollout.time_step = dt;
  rollout.max_seconds = options.max_seconds;
  rollout.time_offset = options.time_offset;
  rollout.record = options.record;
  const sim::RolloutResult run = sim::Rollout(plant, z, x0, invariant, value.automaton().InputDimension(), control,
                                              reached, td_step, rollout);
  TrialResult result;
  result.end = run.end;
  result.seconds = run.seconds;
  result.steps = run.steps;
  result.state = run.state;
  result.mean_abs_td = result.steps ? td_sum / result.steps : 0.0;
  if (started)
    for (int k : constant) drift[k] = std::max(drift[k], std::abs(constraints[k].a.dot(run.state) - start[k]));
  result.constant_drift = std::move(drift);
  if (fit) result.response = fit->Result();
  return result;
}

std::vector<BatchTrial> RunBatch(sim::Plant& plant, const ValueFunction& value, const SubtaskGoal& goal,
                                 const std::vector<Vector>& starts, const LearnerConfig& config,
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
      TrialOptions o = options;
      o.record = records ? &(*records)[j] : nullptr;
      out[j].result = RunTrial(fresh ? *fresh : plant, own, goal, starts[j], config, o);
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

namespace {

double DistanceInTolerances(const SubtaskGoal& goal, const Vector& x) {
  if (x.size() != goal.target.size()) return INFINITY;
  const double d = ((x - goal.target).cwiseAbs().array() / goal.tolerance.array().max(1e-300)).maxCoeff();
  return std::isfinite(d) ? d : INFINITY;  // a diverged end is the worst, not incomparable
}

// After a cut bound, whether the rerun `after` of the failed rollout `before` got on:
// it lasted at least a fifth longer, or a held row that had moved past its room moved
// at least a tenth less.
bool Progressed(const TrialResult& before, const TrialResult& after) {
  if (after.steps >= 1.2 * before.steps + 1) return true;
  const InputResponse& a = before.response;
  const InputResponse& b = after.response;
  for (std::size_t k = 0; k < a.moved.size() && k < b.moved.size() && k < a.room.size(); ++k)
    if (a.moved[k] > a.room[k] && b.moved[k] < 0.9 * a.moved[k]) return true;
  return false;
}

// a is better than b: reaching beats missing, then the smaller distance.
bool Better(const LearningPoint& a, const LearningPoint& b) {
  if (a.reached != b.reached) return a.reached;
  return a.distance < b.distance;
}

}  // namespace

TrainingResult TrainSubtask(sim::Plant& plant, ValueFunction& value, const SubtaskGoal& goal, const Vector& entry,
                            const LearnerConfig& config, sim::Rng& rng, double& seconds_left,
                            const TrialObserver& on_trial, int threads) {
  TrainingResult out;
  std::vector<TrajectoryPoint> recorded;
  const sim::Location& z = value.automaton().locations[value.location()];
  std::vector<Vector> starts;
  if (config.random_starts)
    starts = sim::SampleUniform(z.InvariantSet(), entry, ReachableBasis(z), config.max_trials, rng);
  auto account = [&](const TrialResult& r) {
    if (on_trial) {
      on_trial(recorded);
      recorded.clear();
    }
    out.steps += r.steps;
    out.seconds += r.seconds;
    seconds_left -= r.seconds;
  };
  TrialOptions learn;
  learn.max_seconds = config.trial_seconds;
  if (on_trial) learn.record = &recorded;
  TrialOptions greedy = learn;
  greedy.learn = false;
  double batch_td = 0;  // sum of |delta| over the batch's steps
  long batch_steps = 0;
  LearningPoint best;
  Vector best_weights;
  double best_scale = 1;
  TrialResult best_rollout;
  bool have_best = false;
  // A greedy rollout from the entry: a point of the curve, and (keep_best) a candidate.
  const auto validate = [&]() {
    out.rollout = RunTrial(plant, value, goal, entry, config, greedy);
    account(out.rollout);
    out.reached = out.rollout.end == sim::RolloutEnd::kReached;
    LearningPoint p;
    p.trials = out.trials;
    p.samples = out.samples;
    p.reached = out.reached;
    p.distance = DistanceInTolerances(goal, out.rollout.state);
    p.mean_abs_td = batch_steps ? batch_td / batch_steps : 0.0;
    batch_td = 0;
    batch_steps = 0;
    out.curve.push_back(p);
    if (config.keep_best && (!have_best || Better(p, best))) {
      best = p;
      best_weights = value.weights();
      best_scale = value.InputScale();
      best_rollout = out.rollout;
      have_best = true;
    }
  };
  // Only a reaching rollout is restored over a missing one: among misses the nearer end
  // is too noisy a measure to throw TD progress away for.
  const auto finish = [&]() {
    if (config.keep_best && have_best && best.reached && !out.curve.back().reached) {
      value.weights() = best_weights;
      value.SetInputScale(best_scale);
      out.rollout = best_rollout;
      out.reached = best.reached;
      out.restored = true;
    }
    out.input_scale = value.InputScale();
    return out;
  };
  // model_refit: a greedy rollout that failed refits the bound; true if it cut it.
  // Learning trials do not: from random starts and with weights in flux, their failures
  // are as often TD's as the drive's (refit from them too, forced training on the
  // paper's 2-DOF task needed 41% more steps for the same 20/20).
  const auto refit = [&](const TrialResult& r) {
    if (!config.model_refit || r.end == sim::RolloutEnd::kReached) return false;
    const double scale = RefitInputScale(r.response, value.automaton().InputLimits(), value.InputScale());
    if (!(scale < value.InputScale())) return false;
    value.SetInputScale(scale);
    ++out.refits;
    return true;
  };
  // A greedy rollout, and again at once while its failure cuts the bound. A cut that
  // did not help (the rerun fails as early, with what failed moved as far) is undone:
  // what moved was not the drive's doing (a released ball rolling on).
  const auto validate_refitting = [&]() {
    validate();
    for (int k = 0; k < kRefitRollouts && !out.reached && seconds_left > 0; ++k) {
      const double before = value.InputScale();
      const TrialResult failed = out.rollout;
      if (!refit(failed)) break;
      validate();
      if (!out.reached && !Progressed(failed, out.rollout)) {
        value.SetInputScale(before);
        --out.refits;
        break;
      }
    }
  };
  if (!config.td_learning) {  // the ablation: no TD, V as it stands (refit where switched on)
    validate_refitting();
    return finish();
  }
  if (config.early_stopping || config.keep_best) {
    // Early stopping: where the value function already reaches (its model part, or
    // what an earlier iteration learned), training could only make it worse.
    validate_refitting();
    if (out.reached && config.early_stopping) return finish();
  }
  for (;;) {
    if (config.parallel_batches) {
      if (seconds_left > 0) {
        std::vector<Vector> x0s;
        for (int j = 0; j < config.trials; ++j) {
          const int k = out.trials + j;
          x0s.push_back(starts.empty() || k % 2 == 0 ? entry : starts[k % starts.size()]);
        }
        std::vector<std::vector<TrajectoryPoint>> records;
        const std::vector<BatchTrial> batch =
            RunBatch(plant, value, goal, x0s, config, learn, threads, on_trial ? &records : nullptr);
        // In trial order, whatever order the trials finished in: the same sums for any
        // thread count. The budget ends the batch where the sequential loop would.
        const Vector w0 = value.weights();
        for (int j = 0; j < config.trials && seconds_left > 0; ++j, ++out.trials) {
          const TrialResult& r = batch[j].result;
          value.weights() += batch[j].weights - w0;
          batch_td += r.mean_abs_td * r.steps;
          batch_steps += r.steps;
          out.samples += r.steps;
          if (on_trial) recorded = std::move(records[j]);
          account(r);
          if (batch[j].own_plant) {
            out.other_plant_steps += r.steps;
            out.other_plant_physics_steps += batch[j].physics_steps;
          }
        }
      }
    } else {
      for (int j = 0; j < config.trials && seconds_left > 0; ++j, ++out.trials) {
        // The first trial of each batch, and every other one, from the entry itself.
        const bool from_entry = starts.empty() || out.trials % 2 == 0;
        const Vector& x0 = from_entry ? entry : starts[out.trials % starts.size()];
        const TrialResult r = RunTrial(plant, value, goal, x0, config, learn);
        batch_td += r.mean_abs_td * r.steps;
        batch_steps += r.steps;
        out.samples += r.steps;
        account(r);
      }
    }
    validate_refitting();
    if (out.reached || !config.train_until_reached || out.trials + config.trials > config.max_trials ||
        seconds_left <= 0)
      return finish();
  }
}

}  // namespace anticipate::learning
