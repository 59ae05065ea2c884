#include "python/env.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "learning/run.h"
#include "learning/subgoal_selection.h"
#include "learning/value_function.h"
#include "sim/analytic_plant.h"
#include "sim/plants.h"
#include "scenes/snapshot.h"

namespace anticipate::python {
namespace {

constexpr double kInvariantMargin = 1e-9;  // as sim::RolloutOptions: state units outside the invariant

std::string VectorText(const Vector& v) {
  std::string s = "[";
  for (int i = 0; i < v.size(); ++i) s += (i ? ", " : "") + std::to_string(v[i]);
  return s + "]";
}

}  // namespace

Env::Env(std::shared_ptr<const scenes::Scene> scene, const EnvOptions& options)
    : scene_(std::move(scene)), options_(options), rng_(learning::MakeStream(options.seed, learning::RngPurpose::kTrialStarts)) {
  if (!scene_) throw std::invalid_argument("Env: no scene");
  const sim::HybridAutomaton& ha = scene_->automaton;
  const learning::LearnerConfig& config = scene_->Config(options_.config);
  if (options_.invariant_exit != "model" && options_.invariant_exit != "observed")
    throw std::invalid_argument("Env: invariant_exit must be 'model' or 'observed', got '" + options_.invariant_exit + "'");
  model_exit_ = options_.invariant_exit == "model";
  plant_ = sim::MakePlant(options_.backend, ha, scene_->world);
  limits_ = ha.InputLimits();
  nu_ = config.td.nu;
  distance_reward_ = config.td.reward == "distance";
  dt_ = options_.time_step > 0 ? options_.time_step : config.td.time_step;
  if (!(options_.time_step >= 0) || !std::isfinite(options_.time_step))
    throw std::invalid_argument("Env: time_step must be > 0 s, got " + std::to_string(options_.time_step));
  if (!(options_.time_limit >= 0) || !std::isfinite(options_.time_limit))
    throw std::invalid_argument("Env: time_limit must be > 0 s, got " + std::to_string(options_.time_limit));
  if (options_.width < 16 || options_.height < 16 || options_.width > 8192 || options_.height > 8192)
    throw std::invalid_argument("Env: render size must be 16..8192 pixels each way, got " +
                                std::to_string(options_.width) + "x" + std::to_string(options_.height));
  const int locations = static_cast<int>(ha.locations.size());
  if (options_.location < -1 || options_.location >= locations)
    throw std::invalid_argument("Env: location " + std::to_string(options_.location) + " is not one of the scene's " +
                                std::to_string(locations) + " locations (0.." + std::to_string(locations - 1) + ")");
  if (subtask()) {
    const int z = options_.location;
    const sim::Box& inv = ha.locations[z].invariant;
    state_lo_ = inv.lo;
    state_hi_ = inv.hi;
    transition_ = options_.transition;
    if (transition_ < 0) {
      for (std::size_t t = 0; t < ha.transitions.size(); ++t)
        if (ha.transitions[t].from == z) {
          transition_ = static_cast<int>(t);
          break;
        }
      if (transition_ < 0 && z != ha.task.final_location)
        throw std::invalid_argument("Env: location " + ha.locations[z].name +
                                    " has no outgoing transition and is not the final location");
    } else if (transition_ >= static_cast<int>(ha.transitions.size()) || ha.transitions[transition_].from != z) {
      throw std::invalid_argument("Env: transition " + std::to_string(transition_) + " does not leave location " +
                                  ha.locations[z].name);
    }
    random_start_ = options_.random_start.value_or(true);
    if (!random_start_ && z != ha.task.initial_location)
      throw std::invalid_argument("Env: random_start=False starts at the task's initial state, which is not in location " +
                                  ha.locations[z].name + " (pass a state to reset instead)");
    time_limit_ = options_.time_limit > 0 ? options_.time_limit : config.trainer.trial_seconds;
  } else {
    if (options_.transition >= 0) throw std::invalid_argument("Env: transition needs a location (the subtask variant)");
    state_lo_ = ha.locations[0].invariant.lo;
    state_hi_ = ha.locations[0].invariant.hi;
    for (const auto& z : ha.locations) {
      state_lo_ = state_lo_.cwiseMin(z.invariant.lo);
      state_hi_ = state_hi_.cwiseMax(z.invariant.hi);
    }
    random_start_ = options_.random_start.value_or(false);
    time_limit_ = options_.time_limit > 0 ? options_.time_limit : config.trainer.trial_seconds * locations;
  }
  max_steps_ = std::max<long>(1, std::lround(std::ceil(time_limit_ / dt_ - 1e-9)));
  if (options_.target) {
    target_ = *options_.target;
    if (target_.size() != ha.StateDimension() || !target_.allFinite())
      throw std::invalid_argument("Env: target must be " + std::to_string(ha.StateDimension()) +
                                  " finite numbers, got " + VectorText(target_));
  } else if (transition_ >= 0) {
    // The guard point nearest its bounding box's centre, by Eq. 9's seeded search.
    const sim::Polytope guard = ha.Guard(transition_);
    const Vector centre = guard.box.Center();
    const int n = ha.StateDimension();
    sim::Rng rng = learning::MakeStream(options_.seed, learning::RngPurpose::kSubgoals);
    const learning::SubgoalChoice choice = learning::SelectSubgoal(
        guard, Vector::Zero(n), sim::Matrix::Identity(n, n), [&](const Vector& x) { return -(x - centre).squaredNorm(); },
        config.subgoals.samples, config.subgoals.refine_steps, rng);
    if (!choice.found) throw std::invalid_argument("Env: the guard of transition " + ha.TransitionLabel(transition_) + " is empty");
    target_ = choice.state;
  } else {
    target_ = ha.task.final_set.Center();
  }
}

int Env::ActionDimension() const { return scene_->automaton.InputDimension() + (subtask() ? 0 : 1); }

Vector Env::ActionLow() const {
  Vector lo(ActionDimension());
  lo.head(limits_.size()) = -limits_;
  if (!subtask()) lo[limits_.size()] = 0;
  return lo;
}

Vector Env::ActionHigh() const {
  Vector hi(ActionDimension());
  hi.head(limits_.size()) = limits_;
  if (!subtask()) hi[limits_.size()] = static_cast<double>(scene_->automaton.transitions.size());
  return hi;
}

void Env::Reset(std::optional<std::uint64_t> seed, std::optional<int> location, std::optional<Vector> state) {
  const sim::HybridAutomaton& ha = scene_->automaton;
  if (seed) rng_ = learning::MakeStream(*seed, learning::RngPurpose::kTrialStarts);
  int z = subtask() ? options_.location : ha.task.initial_location;
  if (location) {
    if (*location < 0 || *location >= static_cast<int>(ha.locations.size()))
      throw std::invalid_argument("reset: location " + std::to_string(*location) + " is not a location of the scene");
    if (subtask() && *location != options_.location)
      throw std::invalid_argument("reset: this subtask runs in location " + std::to_string(options_.location) +
                                  ", not " + std::to_string(*location));
    z = *location;
  }
  Vector x;
  if (state) {
    x = *state;
    if (x.size() != ha.StateDimension() || !x.allFinite())
      throw std::invalid_argument("reset: state must be " + std::to_string(ha.StateDimension()) +
                                  " finite numbers, got " + VectorText(x));
    const sim::Location& loc = ha.locations[z];
    for (int i = 0; i < x.size(); ++i)
      if (!(x[i] >= loc.invariant.lo[i] - kInvariantMargin && x[i] <= loc.invariant.hi[i] + kInvariantMargin))
        throw std::invalid_argument("reset: state[" + std::to_string(i) + "] (" + ha.variables[i].name + ") = " +
                                    std::to_string(x[i]) + " is outside location " + loc.name + "'s invariant [" +
                                    std::to_string(loc.invariant.lo[i]) + ", " + std::to_string(loc.invariant.hi[i]) + "]");
    for (std::size_t c = 0; c < loc.invariant_constraints.size(); ++c)
      if (loc.invariant_constraints[c].Violation(x) > kInvariantMargin)
        throw std::invalid_argument("reset: state " + VectorText(x) + " violates constraint " + std::to_string(c) +
                                    " of location " + loc.name + "'s invariant (a.x = " +
                                    std::to_string(loc.invariant_constraints[c].a.dot(x)) + ", bounds [" +
                                    std::to_string(loc.invariant_constraints[c].lo) + ", " +
                                    std::to_string(loc.invariant_constraints[c].hi) + "])");
  } else if (random_start_ || z != ha.task.initial_location) {
    const std::vector<Vector> drawn = sim::SampleUniform(ha.locations[z].InvariantSet(), 1, rng_);
    if (drawn.empty()) throw std::runtime_error("reset: no point found in the invariant of " + ha.locations[z].name);
    x = drawn.front();
  } else {
    x = ha.task.initial_state;
  }
  // A fresh plant per episode: a reused Bullet world keeps solver caches (warm starts)
  // that perturb the next episode in the last bits, and reset(seed) must repeat exactly.
  plant_ = sim::MakePlant(options_.backend, ha, scene_->world);
  plant_->SetState(z, x);
  steps_ = 0;
  started_ = true;
  ended_ = false;
}

bool Env::Reached(int location, const Vector& x) const {
  const sim::HybridAutomaton& ha = scene_->automaton;
  if (subtask() && transition_ >= 0) return ha.Guard(transition_).Contains(x, kInvariantMargin);
  return location == ha.task.final_location && ha.task.final_set.Contains(x);
}

StepResult Env::Step(const Vector& action) {
  if (!started_) throw std::logic_error("step() before reset(): call reset() first");
  if (ended_) throw std::logic_error("step() after the episode ended (terminated or truncated): call reset()");
  const sim::HybridAutomaton& ha = scene_->automaton;
  const int m = ha.InputDimension();
  if (action.size() != ActionDimension())
    throw std::invalid_argument("step: action must have " + std::to_string(ActionDimension()) + " components (" +
                                std::to_string(m) + " inputs" + (subtask() ? "" : " and the transition choice") +
                                "), got " + std::to_string(action.size()));
  if (!action.allFinite()) throw std::invalid_argument("step: action has a non-finite component: " + VectorText(action));
  // Out-of-range values are clipped (documented): the plant clamps inputs anyway.
  const Vector u = action.head(m).cwiseMax(-limits_).cwiseMin(limits_);
  StepResult r;
  if (!subtask()) {
    const double k = std::clamp(std::round(action[m]), 0.0, static_cast<double>(ha.transitions.size()));
    const int t = static_cast<int>(k) - 1;
    if (t >= 0 && plant_->Take(t)) r.transition = t;  // Take refuses where the guard does not hold
  }
  const Vector x = plant_->State();
  const int z = plant_->Location();
  r.reward = dt_ * learning::Reward(x, u, target_, limits_, nu_, distance_reward_);  // the integral of r over the step
  plant_->Step(u, dt_);
  ++steps_;
  r.x = plant_->State();
  r.location = plant_->Location();
  r.success = Reached(r.location, r.x);
  if (!r.success) {
    const sim::Location& loc = ha.locations[r.location];
    const auto inside = [&](const Vector& y) {  // Polytope::Contains without copying the set
      double worst = loc.invariant.Violation(y);
      for (const auto& c : loc.invariant_constraints) worst = std::max(worst, c.Violation(y));
      return worst <= kInvariantMargin;
    };
    const bool outside = !inside(r.x);
    // The model's step from the observed start state (exactly the analytic plant's step).
    r.held = !outside && model_exit_ && r.location == z && !inside(sim::Rk4Step(ha.locations[z], x, u, dt_));
    r.left_invariant = outside || r.held;
  }
  r.terminated = r.success || r.left_invariant;
  r.truncated = !r.terminated && steps_ >= max_steps_;
  ended_ = r.terminated || r.truncated;
  return r;
}

render::Image Env::Render() {
  if (!scene_->world.present)
    throw std::runtime_error("render: scene '" + scene_->name + "' has no world: section, nothing to draw");
  if (!renderer_) renderer_ = std::make_unique<render::Renderer>(options_.width, options_.height);
  std::vector<sim::BodyPose> poses;
  if (const sim::PhysicsWorld* physics = plant_->Physics()) {
    poses = physics->Poses();
  } else {
    if (!tree_) tree_ = std::make_unique<sim::KinematicTree>(scene_->automaton, scene_->world);
    poses = tree_->Pose(plant_->Location(), plant_->State());
  }
  return renderer_->Render(scenes::SceneSnapshot(*scene_, poses, plant_->Location()));
}

double PlantStepRate(const scenes::Scene& scene, const std::string& backend, double time_step, long steps) {
  if (steps <= 0) throw std::invalid_argument("steps must be > 0, got " + std::to_string(steps));
  const sim::HybridAutomaton& ha = scene.automaton;
  auto plant = sim::MakePlant(backend, ha, scene.world);
  const double dt = time_step > 0 ? time_step : scene.Config("default").td.time_step;
  const Vector u = Vector::Zero(ha.InputDimension());
  plant->SetState(ha.task.initial_location, ha.task.initial_state);
  const auto start = std::chrono::steady_clock::now();
  for (long k = 0; k < steps; ++k) plant->Step(u, dt);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return wall > 0 ? steps / wall : 0.0;
}

}  // namespace anticipate::python
