#pragma once
// The physics plant: the scene's world as Bullet rigid bodies, joints driven by
// motors from the automaton's inputs, grasps as fixed constraints made and removed
// by the transitions' attach/detach actions. The state x is read off the world
// through the scene's observables. Bullet stays behind this header (pimpl).
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "sim/hybrid_automaton.h"
#include "sim/plant.h"
#include "sim/world.h"

namespace anticipate::sim {

// A plain pose of one body, world frame (m).
struct BodyPose {
  Vector3 position;
  Eigen::Quaterniond orientation;
};

class BulletPlant final : public Plant {
 public:
  // Builds a fresh world. Keeps references to both arguments, which must outlive the
  // plant. Throws std::invalid_argument when the world is missing or inconsistent.
  BulletPlant(const HybridAutomaton& automaton, const WorldSpec& world);
  ~BulletPlant() override;
  BulletPlant(const BulletPlant&) = delete;
  BulletPlant& operator=(const BulletPlant&) = delete;

  // Places every body as x says (joints from joint observables, observed bodies from
  // theirs), zero velocities but those observed, and the grasps the location holds.
  void SetState(int location, const Vector& x) override;
  // Runs as many fixed physics steps as keep the physics clock at the requested time.
  void Step(const Vector& u, double dt) override;
  Vector State() const override;
  int Location() const override { return location_; }
  bool Take(int transition) override;
  long Steps() const override { return steps_; }

  // For benchmarks: `steps` bare stepSimulation calls on this world, no motor
  // commands, servo or bookkeeping around them (the plant's overhead is the rest).
  void StepRaw(int steps);

  long PhysicsSteps() const;
  double PhysicsTime() const;                 // s of physics since construction
  std::vector<BodyPose> Poses() const;        // per WorldSpec body
  bool Holding(int body) const;               // a grasp constraint holds `body`

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  const HybridAutomaton& automaton_;
  int location_ = 0;
  long steps_ = 0;
};

}  // namespace anticipate::sim
