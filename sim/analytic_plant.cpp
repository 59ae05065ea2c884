#include "sim/analytic_plant.h"

#include <stdexcept>

namespace anticipate::sim {

Vector Rk4Step(const Location& z, const Vector& x, const Vector& u, double dt) {
  const Vector k1 = z.Flow(x, u);
  const Vector k2 = z.Flow(x + 0.5 * dt * k1, u);
  const Vector k3 = z.Flow(x + 0.5 * dt * k2, u);
  const Vector k4 = z.Flow(x + dt * k3, u);
  return x + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

AnalyticPlant::AnalyticPlant(const HybridAutomaton& automaton)
    : automaton_(automaton), limits_(automaton.InputLimits()) {
  SetState(automaton.task.initial_location, automaton.task.initial_state);
}

void AnalyticPlant::SetState(int location, const Vector& x) {
  if (location < 0 || location >= static_cast<int>(automaton_.locations.size()))
    throw std::out_of_range("AnalyticPlant: no location " + std::to_string(location));
  location_ = location;
  x_ = x;
}

void AnalyticPlant::Step(const Vector& u, double dt) {
  x_ = Rk4Step(automaton_.locations[location_], x_, u.cwiseMax(-limits_).cwiseMin(limits_), dt);
  ++steps_;
}

bool AnalyticPlant::Take(int transition) {
  const Transition& t = automaton_.transitions.at(transition);
  if (t.from != location_ || !automaton_.Guard(transition).Contains(x_, 1e-9)) return false;
  x_ = t.reset.Apply(x_);
  location_ = t.to;
  return true;
}

}  // namespace anticipate::sim
