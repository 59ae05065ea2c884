#pragma once
// The one interface every plant implements: the analytic plant (the automaton's own
// flows) and the physics plant. The learner sees plants only through this; extras
// that only a physics backend has are reached through the optional PhysicsWorld
// capability (Plant::Physics()), never by a downcast.
#include <memory>
#include <vector>

#include "sim/polytope.h"
#include "sim/world.h"

namespace anticipate::sim {

// What a plant backed by a physics world reports beyond the Plant contract: its
// clock, its bodies and grasps, and bare stepping for benchmarks.
class PhysicsWorld {
 public:
  virtual ~PhysicsWorld() = default;
  // Fixed physics steps taken by Plant::Step since construction (StepRaw not counted).
  virtual long PhysicsSteps() const = 0;
  // s of physics simulated by Plant::Step since construction.
  virtual double PhysicsTime() const = 0;
  // One pose per WorldSpec body, world frame, as the physics has them now.
  virtual std::vector<BodyPose> Poses() const = 0;
  // Whether a grasp holds `body` (a WorldSpec body index).
  virtual bool Holding(int body) const = 0;
  // For benchmarks: `steps` bare physics steps of WorldSpec::time_step, with no motor
  // commands, servo or bookkeeping around them (the plant's overhead is the rest).
  virtual void StepRaw(int steps) = 0;
};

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
  // A new plant of the same automaton and world, as if just constructed: nothing of
  // this plant's history (contact caches, solver warm starts, servo references, its
  // clock) carries over, so a trial run on it depends only on where it starts. Null
  // where a backend cannot make one. The result is independent of this plant and may
  // run on another thread.
  virtual std::unique_ptr<Plant> Fresh() const { return nullptr; }
  // The physics capability, or null for a plant without a physics world. Owned by
  // the plant, valid as long as it.
  virtual PhysicsWorld* Physics() { return nullptr; }
  virtual const PhysicsWorld* Physics() const { return nullptr; }
};

}  // namespace anticipate::sim
