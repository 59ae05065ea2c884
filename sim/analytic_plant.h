#pragma once
// The analytic plant: a location's linear flow integrated with classical RK4.
#include "sim/hybrid_automaton.h"
#include "sim/plant.h"

namespace anticipate::sim {

// One RK4 step of xdot = A x + B u + c with u held constant.
Vector Rk4Step(const Location& location, const Vector& x, const Vector& u, double dt);

class AnalyticPlant final : public Plant {
 public:
  // Holds a reference: `automaton` must outlive the plant.
  explicit AnalyticPlant(const HybridAutomaton& automaton);

  void SetState(int location, const Vector& x) override;
  void Step(const Vector& u, double dt) override;
  Vector State() const override { return x_; }
  int Location() const override { return location_; }
  bool Take(int transition) override;
  long Steps() const override { return steps_; }
  std::unique_ptr<Plant> Fresh() const override { return std::make_unique<AnalyticPlant>(automaton_); }

 private:
  const HybridAutomaton& automaton_;
  Vector limits_;
  int location_ = 0;
  Vector x_;
  long steps_ = 0;
};

}  // namespace anticipate::sim
