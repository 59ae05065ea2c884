#include "sim/simulator.h"

#include <cmath>

#include "sim/analytic_plant.h"

namespace anticipate::sim {

const char* ToString(SimulationStatus status) {
  switch (status) {
    case SimulationStatus::kTargetReached: return "target reached";
    case SimulationStatus::kInvariantLeft: return "invariant left";
    case SimulationStatus::kTimeOut: return "time out";
  }
  return "?";
}

SimulationResult Simulate(const HybridAutomaton& ha, int location, const Vector& x0,
                          const ControlLaw& control, const StatePredicate& target, int transition,
                          const SimulationOptions& options, const StepObserver& observer) {
  const Location& z = ha.locations.at(location);
  const Polytope invariant = z.InvariantSet();
  const Vector limits = ha.InputLimits();
  SimulationResult result;
  result.location = location;
  double t = 0;
  Vector x = x0;
  auto finish = [&](SimulationStatus status, double time, const Vector& state) {
    result.status = status;
    result.time = time;
    result.state = state;
    if (status == SimulationStatus::kTargetReached && transition >= 0) {
      result.state = ha.transitions.at(transition).reset.Apply(state);
      result.location = ha.transitions.at(transition).to;
    }
    return result;
  };
  if (target(x)) return finish(SimulationStatus::kTargetReached, 0.0, x);
  const long max_steps = static_cast<long>(std::ceil(options.max_time / options.time_step - 1e-9));
  for (long k = 0; k < max_steps; ++k) {
    const Vector u = control(t, x).cwiseMax(-limits).cwiseMin(limits);
    if (observer) observer(t, location, x, u);
    const double h = std::min(options.time_step, options.max_time - t);
    const Vector next = Rk4Step(z, x, u, h);
    ++result.steps;
    const bool entered = target(next);
    const bool left = !invariant.Contains(next, 1e-12);
    if (entered || left) {
      // Bisection on the step length with u held: the first event within the step.
      auto event = [&](const Vector& y) { return target(y) || !invariant.Contains(y, 1e-12); };
      double a = 0, b = h;
      while (b - a > options.event_tolerance) {
        const double mid = 0.5 * (a + b);
        (event(Rk4Step(z, x, u, mid)) ? b : a) = mid;
      }
      const Vector at = Rk4Step(z, x, u, b);
      const SimulationStatus status =
          target(at) ? SimulationStatus::kTargetReached : SimulationStatus::kInvariantLeft;
      if (observer) observer(t + b, location, at, u);
      return finish(status, t + b, at);
    }
    x = next;
    t += h;
  }
  if (observer) observer(t, location, x, Vector::Zero(ha.InputDimension()));
  return finish(SimulationStatus::kTimeOut, t, x);
}

StatePredicate InGuard(const HybridAutomaton& ha, int transition) {
  return [guard = ha.Guard(transition)](const Vector& x) { return guard.Contains(x); };
}

}  // namespace anticipate::sim
