#pragma once
// The one plant-level rollout loop: step a sim::Plant in one location under a
// control law until a goal predicate holds, the invariant is left, or time runs out.
// The learner's trials (learning/td_learner.cpp) are rollouts with a per-step hook
// doing the TD update. A template, not std::function, because it is the hot loop.
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "sim/plant.h"
#include "sim/trajectory.h"

namespace anticipate::sim {

// How a rollout ended. The learner's trial outcomes are these too.
// kNonFinite: the plant's state after a step was not finite (a diverged physics
// world); the rollout stops before that state and records nothing of it.
// kStalled: the caller's on_step ended the rollout early (a learning trial that stopped
// getting closer to its subgoal).
enum class RolloutEnd { kReached, kLeftInvariant, kTimeOut, kNonFinite, kStalled };
const char* ToString(RolloutEnd end);  // "reached", "left invariant", "time out", "non-finite state", "stalled"

struct RolloutOptions {
  double time_step = 0.01;        // s, one plant Step each
  double max_seconds = 10;        // s, then kTimeOut
  double invariant_margin = 1e-9; // state units the state may be outside the invariant
  double time_offset = 0;         // s, added to recorded times
  std::vector<TrajectoryPoint>* record = nullptr;  // not owned; appended to
  // Not owned; read before every step. A caller's stop request (a signal, Ctrl-C in
  // Python) so that a long trial does not run to its end first.
  const std::atomic<bool>* stop = nullptr;
};

// Thrown by Rollout when options.stop reads true: the rollout is abandoned and so is
// whatever ran it (a trial, a solve, a sweep); nothing partial is to be used.
class Stopped : public std::runtime_error {
 public:
  Stopped() : std::runtime_error("stopped on request") {}
};

struct RolloutResult {
  RolloutEnd end = RolloutEnd::kTimeOut;
  double seconds = 0;  // simulated
  long steps = 0;      // plant steps
  Vector state;        // last state (before any reset); the last finite one after kNonFinite
};

// Starts `plant` in `location` at x0 (SetState) and steps it. `control(x)` returns the
// input for the next step; `reached(x)` says the goal holds; `invariant` is the
// location's invariant. After every step `on_step(x, u, next, reached, left)` is
// called (left: not reached and outside the invariant); where it returns a bool,
// false ends the rollout there (kStalled). A start where `reached` holds
// ends at once with zero steps and nothing recorded. With options.record, every
// state before a step is recorded with its input, plus the last state with u = 0.
// Throws Stopped before a step when *options.stop is true.
template <class Control, class Reached, class OnStep>
RolloutResult Rollout(Plant& plant, int location, const Vector& x0, const Polytope& invariant, int input_dimension,
                      Control&& control, Reached&& reached, OnStep&& on_step, const RolloutOptions& options) {
  RolloutResult result;
  plant.SetState(location, x0);
  Vector x = plant.State();
  result.state = x;
  if (reached(x)) {
    result.end = RolloutEnd::kReached;
    return result;
  }
  const double dt = options.time_step;
  const long max_steps = std::lround(std::ceil(options.max_seconds / dt - 1e-9));
  for (long k = 0; k < max_steps; ++k) {
    if (options.stop && options.stop->load(std::memory_order_relaxed)) throw Stopped();
    const Vector u = control(x);
    if (options.record) options.record->push_back({options.time_offset + k * dt, location, x, u});
    plant.Step(u, dt);
    const Vector next = plant.State();
    ++result.steps;
    result.seconds += dt;
    if (!next.allFinite()) {  // NaN would poison the learner and every output
      result.end = RolloutEnd::kNonFinite;
      break;
    }
    const bool at_goal = reached(next);
    const bool left = !at_goal && !invariant.Contains(next, options.invariant_margin);
    bool go_on = true;
    if constexpr (std::is_same_v<decltype(on_step(x, u, next, at_goal, left)), bool>) {
      go_on = on_step(x, u, next, at_goal, left);
    } else {
      on_step(x, u, next, at_goal, left);
    }
    x = next;
    if (at_goal || left) {
      result.end = at_goal ? RolloutEnd::kReached : RolloutEnd::kLeftInvariant;
      break;
    }
    if (!go_on) {
      result.end = RolloutEnd::kStalled;
      break;
    }
  }
  // (kNonFinite leaves x at the last finite state: that is what is recorded and returned.)
  if (options.record)
    options.record->push_back({options.time_offset + result.seconds, location, x, Vector::Zero(input_dimension)});
  result.state = x;
  return result;
}

// A rollout with no per-step hook.
template <class Control, class Reached>
RolloutResult Rollout(Plant& plant, int location, const Vector& x0, const Polytope& invariant, int input_dimension,
                      Control&& control, Reached&& reached, const RolloutOptions& options) {
  return Rollout(plant, location, x0, invariant, input_dimension, control, reached,
                 [](const Vector&, const Vector&, const Vector&, bool, bool) {}, options);
}

}  // namespace anticipate::sim
