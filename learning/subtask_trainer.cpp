#include "learning/subtask_trainer.h"

#include <cmath>

#include "learning/gain_actor.h"
#include "learning/linear_model.h"

namespace anticipate::learning {

namespace {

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

SubtaskTrainer::SubtaskTrainer(sim::Plant& plant, ValueFunction& value, const SubtaskGoal& goal, const Vector& entry,
                               const LearnerConfig& config, sim::Rng& rng, SimBudget& budget, TrialObserver on_trial,
                               int threads, TrainingWatch watch)
    : plant_(plant),
      value_(value),
      goal_(goal),
      entry_(entry),
      config_(config),
      budget_(budget),
      on_trial_(std::move(on_trial)),
      threads_(threads),
      watch_(std::move(watch)) {
  const sim::Location& z = value.automaton().locations[value.location()];
  if (config.trainer.random_starts)
    starts_ = sim::SampleUniform(z.InvariantSet(), entry, ReachableBasis(z), config.trainer.max_trials, rng);
  // One exploration seed per learning trial, drawn here in trial order: the same
  // noise for a trial whichever thread runs it (none drawn where nothing explores).
  if (config.td.exploration.sigma > 0 || GainActorExplores(config.td))
    for (int k = 0; k < std::max(config.trainer.trials, config.trainer.max_trials); ++k) exploration_seeds_.push_back(rng());
  learn_.max_seconds = config.trainer.trial_seconds;
  learn_.stop = watch_.stop;
  if (on_trial_) learn_.record = &recorded_;
  learn_.stall_seconds = config.trainer.stall_seconds;
  greedy_ = learn_;
  greedy_.learn = false;
  greedy_.stall_seconds = 0;  // a greedy rollout shows where V leads in P, however slowly
}

void SubtaskTrainer::Account(const TrialResult& r, bool learning) {
  if (on_trial_) {
    on_trial_(recorded_);
    recorded_.clear();
  }
  out_.steps += r.steps;
  out_.seconds += r.seconds;
  budget_.Charge(r.seconds);
  if (r.end == sim::RolloutEnd::kNonFinite && !out_.non_finite) {
    out_.non_finite = true;
    out_.non_finite_step = r.steps;
    out_.non_finite_from = r.state;
  }
  if (watch_.on_progress) watch_.on_progress(out_.trials + (learning ? 1 : 0), out_.steps);
}

void SubtaskTrainer::Learned(const TrialResult& r) {
  batch_td_ += r.mean_abs_td * r.steps;
  batch_steps_ += r.steps;
  out_.samples += r.steps;
  out_.sample_seconds += r.seconds;
}

void SubtaskTrainer::Validate() {
  out_.rollout = RunTrial(plant_, value_, goal_, entry_, config_, greedy_);
  Account(out_.rollout, false);
  out_.reached = out_.rollout.end == sim::RolloutEnd::kReached;
  LearningPoint p;
  p.trials = out_.trials;
  p.samples = out_.samples;
  p.reached = out_.reached;
  p.distance = goal_.Distance(out_.rollout.state);
  p.mean_abs_td = batch_steps_ ? batch_td_ / batch_steps_ : 0.0;
  batch_td_ = 0;
  batch_steps_ = 0;
  out_.curve.push_back(p);
  if (config_.trainer.keep_best && (!have_best_ || Better(p, best_))) {
    best_ = p;
    best_weights_ = value_.weights();
    best_scale_ = value_.InputScale();
    best_rollout_ = out_.rollout;
    have_best_ = true;
  }
}

// Learning trials do not refit: from random starts and with weights in flux, their
// failures are as often TD's as the drive's.
bool SubtaskTrainer::Refit(const TrialResult& failed) {
  if (!config_.trainer.model_refit || failed.end == sim::RolloutEnd::kReached) return false;
  const double scale = RefitInputScale(failed.response, value_.automaton().InputLimits(), value_.InputScale());
  if (!(scale < value_.InputScale())) return false;
  value_.SetInputScale(scale);
  ++out_.refits;
  return true;
}

// A cut that did not help (the rerun fails as early, with what failed moved as far) is
// undone: what moved was not the drive's doing (a released ball rolling on).
void SubtaskTrainer::ValidateRefitting() {
  Validate();
  for (int k = 0; k < kRefitRollouts && !out_.reached && !Halted(); ++k) {
    const double before = value_.InputScale();
    const TrialResult failed = out_.rollout;
    if (!Refit(failed)) break;
    Validate();
    if (!out_.reached && !Progressed(failed, out_.rollout)) {
      value_.SetInputScale(before);
      --out_.refits;
      break;
    }
  }
}

void SubtaskTrainer::Batch() {
  if ((config_.trainer.batches == "parallel"))
    ParallelBatch();
  else
    SequentialBatch();
}

TrialStart SubtaskTrainer::StartOf(int trial) const {
  TrialStart start;
  // The first trial of each batch, and every other one, from the entry itself.
  start.x0 = starts_.empty() || trial % 2 == 0 ? entry_ : starts_[trial % starts_.size()];
  start.exploration_seed = exploration_seeds_.empty() ? 0 : exploration_seeds_[trial % exploration_seeds_.size()];
  // td.exploration.alternate: only the odd trials (those from random starts, where
  // there are any) explore; the even ones follow Eq. 7 as the greedy rollouts do.
  start.explore = !config_.td.exploration.alternate || trial % 2 == 1;
  return start;
}

void SubtaskTrainer::SequentialBatch() {
  for (int j = 0; j < config_.trainer.trials && !Halted(); ++j, ++out_.trials) {
    const TrialStart start = StartOf(out_.trials);
    const TrialResult r = RunTrial(plant_, value_, goal_, start.x0, config_, ForTrial(learn_, start));
    Learned(r);
    Account(r, true);
  }
}

void SubtaskTrainer::ParallelBatch() {
  if (Halted()) return;
  std::vector<TrialStart> starts;
  for (int j = 0; j < config_.trainer.trials; ++j) starts.push_back(StartOf(out_.trials + j));
  std::vector<std::vector<TrajectoryPoint>> records;
  const std::vector<BatchTrial> batch =
      RunBatch(plant_, value_, goal_, starts, config_, learn_, threads_, on_trial_ ? &records : nullptr);
  // In trial order, whatever order the trials finished in: the same sums for any
  // thread count. The budget ends the batch where the sequential loop would.
  const Vector w0 = value_.weights();
  for (int j = 0; j < config_.trainer.trials && !Halted(); ++j, ++out_.trials) {
    const TrialResult& r = batch[j].result;
    value_.weights() += batch[j].weights - w0;
    Learned(r);
    if (on_trial_) recorded_ = std::move(records[j]);
    Account(r, true);
    if (batch[j].own_plant) {
      out_.other_plant_steps += r.steps;
      out_.other_plant_physics_steps += batch[j].physics_steps;
    }
  }
}

// Only a reaching rollout is restored over a missing one: among misses the nearer end
// is too noisy a measure to throw TD progress away for.
TrainingResult SubtaskTrainer::Restore() {
  if (config_.trainer.keep_best && have_best_ && best_.reached && !out_.curve.back().reached) {
    value_.weights() = best_weights_;
    value_.SetInputScale(best_scale_);
    out_.rollout = best_rollout_;
    out_.reached = best_.reached;
    out_.restored = true;
  }
  out_.input_scale = value_.InputScale();
  return out_;
}

TrainingResult SubtaskTrainer::Train() {
  if (!config_.trainer.td_learning) {  // the ablation: no TD, V as it stands (refit where switched on)
    ValidateRefitting();
    return Restore();
  }
  if (config_.trainer.early_stopping || config_.trainer.keep_best) {
    // Early stopping: where the value function already reaches (its model part, or
    // what an earlier iteration learned), training could only make it worse.
    ValidateRefitting();
    if ((out_.reached && config_.trainer.early_stopping) || out_.non_finite) return Restore();
  }
  for (;;) {
    Batch();
    if (out_.non_finite) return Restore();
    ValidateRefitting();
    if (out_.reached || !config_.trainer.until_reached || out_.trials + config_.trainer.trials > config_.trainer.max_trials || Halted())
      return Restore();
  }
}

TrainingResult TrainSubtask(sim::Plant& plant, ValueFunction& value, const SubtaskGoal& goal, const Vector& entry,
                            const LearnerConfig& config, sim::Rng& rng, SimBudget& budget,
                            const TrialObserver& on_trial, int threads, const TrainingWatch& watch) {
  return SubtaskTrainer(plant, value, goal, entry, config, rng, budget, on_trial, threads, watch).Train();
}

const std::vector<std::string>& BatchStrategyNames() {
  static const std::vector<std::string> names = {"sequential", "parallel"};
  return names;
}

void TrainerSettings::Validate() const {
  auto in = [](double v, double lo, double hi) { return v >= lo && v <= hi; };  // false for NaN
  RequireSetting(trials >= 1 && trials <= 1000000, "trainer.trials", trials, "1..1e6");
  RequireSetting(in(trial_seconds, 1e-3, 1e5), "trainer.trial_seconds", trial_seconds, "1e-3..1e5 s");
  RequireSetting(in(reach_tolerance, 1e-9, 1e6), "trainer.reach_tolerance", reach_tolerance, "1e-9..1e6 state units");
  RequireSetting(in(stall_seconds, 0, 1e5), "trainer.stall_seconds", stall_seconds, "0..1e5 s");
  RequireSetting(max_trials >= trials && max_trials <= 1000000, "trainer.max_trials", max_trials, "trainer.trials..1e6");
  RequireChoice("trainer.batches", batches, BatchStrategyNames());
}

}  // namespace anticipate::learning
