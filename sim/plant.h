#pragma once
// The one interface every plant implements: the analytic plant (the automaton's own
// flows) and the physics plant. The learner sees plants only through this.
#include "sim/polytope.h"

namespace anticipate::sim {

class Plant {
 public:
  virtual ~Plant() = default;
  // Starts afresh in `location` at continuous state x (state units of the automaton).
  virtual void SetState(int location, const Vector& x) = 0;
  // Advances dt seconds with the input u held constant. u is in input units and is
  // clamped to the input limits by the plant.
  virtual void Step(const Vector& u, double dt) = 0;
  // The continuous state x, read off the plant.
  virtual Vector State() const = 0;
  virtual int Location() const = 0;
  // Takes a transition out of the current location: applies its reset (and world
  // actions). Returns false, changing nothing, where its guard does not hold.
  virtual bool Take(int transition) = 0;
  // Number of Step calls since construction.
  virtual long Steps() const = 0;
};

}  // namespace anticipate::sim
