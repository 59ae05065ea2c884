#pragma once
// The physics plant: the scene's world as Bullet rigid bodies, joints driven by
// motors from the automaton's inputs, grasps as fixed constraints made and removed
// by the transitions' attach/detach actions. Bodies are placed by the kinematic tree
// (sim/kinematic_tree.h); the state x is read off the world through the observable
// table (sim/observables.h). Bullet stays behind this header (pimpl).
#include <memory>
#include <vector>

#include "sim/hybrid_automaton.h"
#include "sim/kinematic_tree.h"
#include "sim/plant.h"
#include "sim/world.h"

namespace anticipate::sim {

class BulletPlant final : public Plant, public PhysicsWorld {
 public:
  // Builds a fresh world. Keeps references to both arguments, which must outlive the
  // plant. Throws std::invalid_argument when the world is missing or inconsistent.
  BulletPlant(const HybridAutomaton& automaton, const WorldSpec& world);
  ~BulletPlant() override;
  BulletPlant(const BulletPlant&) = delete;
  BulletPlant& operator=(const BulletPlant&) = delete;

  // Places every body as x says (KinematicTree::Place): poses, velocities, and the
  // grasps the location holds.
  void SetState(int location, const Vector& x) override;
  // Runs as many fixed physics steps as keep the physics clock at the requested time.
  void Step(const Vector& u, double dt) override;
  Vector State() const override;
  int Location() const override { return location_; }
  bool Take(int transition) override;
  long Steps() const override { return steps_; }
  // A new world built from the same spec (the Bullet objects are not copied: a fresh
  // world has no persistent manifolds, pair cache or clock to inherit).
  std::unique_ptr<Plant> Fresh() const override;
  PhysicsWorld* Physics() override { return this; }
  const PhysicsWorld* Physics() const override { return this; }

  // PhysicsWorld.
  long PhysicsSteps() const override;
  double PhysicsTime() const override;
  std::vector<BodyPose> Poses() const override;
  bool Holding(int body) const override;
  void StepRaw(int steps) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  const HybridAutomaton& automaton_;
  int location_ = 0;
  long steps_ = 0;
};

}  // namespace anticipate::sim
