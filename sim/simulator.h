#pragma once
// Steps one location of an automaton under a control law until a target is entered,
// the invariant is left, or time runs out; localises the event time by bisection.
#include <functional>

#include "sim/hybrid_automaton.h"

namespace anticipate::sim {

using ControlLaw = std::function<Vector(double t, const Vector& x)>;
using StatePredicate = std::function<bool(const Vector& x)>;
// Called after every accepted step (and once at t = 0) with time, location, state and
// the input applied over the step that follows.
using StepObserver = std::function<void(double t, int location, const Vector& x, const Vector& u)>;

struct SimulationOptions {
  double time_step = 0.01;         // s, fixed RK4 step
  double max_time = 10.0;          // s, then kTimeOut
  double event_tolerance = 1e-9;   // s, width of the bisection bracket for an event time
};

enum class SimulationStatus { kTargetReached, kInvariantLeft, kTimeOut };
const char* ToString(SimulationStatus status);

struct SimulationResult {
  SimulationStatus status = SimulationStatus::kTimeOut;
  double time = 0;   // s, event time (or max_time)
  Vector state;      // at `time`; after the reset if a transition was taken
  int location = -1; // after the transition, if one was taken
  long steps = 0;    // RK4 steps, bisection steps not counted
};

// Runs `location` from x0. `target` says when the discrete input fires (for instance:
// the state is in a guard, or at a subgoal). When it does and `transition` >= 0, that
// transition's reset is applied. The invariant (box and constraints) is checked too.
SimulationResult Simulate(const HybridAutomaton& automaton, int location, const Vector& x0,
                          const ControlLaw& control, const StatePredicate& target, int transition,
                          const SimulationOptions& options, const StepObserver& observer = {});

// Predicate "x is in the guard of `transition`". Copies the guard.
StatePredicate InGuard(const HybridAutomaton& automaton, int transition);

}  // namespace anticipate::sim
