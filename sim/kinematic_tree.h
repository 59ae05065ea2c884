#pragma once
// Where every body of a scene's world is, given a location and a state x: the
// kinematic placement that any backend and the renderer share. Pure Eigen, no physics
// engine: BulletPlant::SetState places its bodies with it, and frames are posed with
// it without building a physics world.
//
// Placement, in this order:
//   1. joint coordinates q and rates qd from the joint observables (0 where unobserved);
//   2. bodies parent-first: a joint's child is its parent's pose times the joint's
//      motion (rotation about, or translation along, its axis) times the child's pose
//      relative to the parent at joint 0; a body that is no joint's child stays at its
//      zero pose (BodySpec::position, yaw);
//   3. bodies observed directly (radius, azimuth, x, y, z) moved to what x says;
//   4. bodies the location holds take the gripper's velocity (rigidly carried).
#include <Eigen/Geometry>
#include <vector>

#include "sim/hybrid_automaton.h"
#include "sim/observables.h"
#include "sim/world.h"

namespace anticipate::sim {

using Isometry = Eigen::Isometry3d;

// Whether a world action grasps its object (else it releases it).
inline bool Attaches(const WorldAction& action) { return action.verb == WorldAction::Verb::kAttach; }

// Every body placed: world-frame poses (m), linear velocities of the body origins
// (m/s) and angular velocities (rad/s), per WorldSpec body.
struct Placement {
  std::vector<Isometry> pose;
  std::vector<Vector3> linear, angular;
};

class KinematicTree {
 public:
  // Copies what it needs of both arguments (the world spec and, per location, the
  // bodies it holds), so a tree may outlive them and be copied with a scene. Throws
  // std::invalid_argument when the world is missing, has not one observable per state
  // variable, or a world action names no body.
  KinematicTree(const HybridAutomaton& automaton, const WorldSpec& world);

  // Every body placed for (location, x): poses and velocities. x in state units.
  Placement Place(int location, const Vector& x) const;
  // The poses alone, as the renderer and reports take them.
  std::vector<BodyPose> Pose(int location, const Vector& x) const;

  // Bodies held by the gripper in `location`: those a transition into it attaches or
  // a transition out of it detaches, and those held where a transition into it starts
  // that does not detach them.
  const std::vector<int>& Held(int location) const { return holds_.at(location); }
  // Bodies some world action touches ("objects", as opposed to the arm's own bodies).
  bool IsObject(int body) const { return object_.at(body); }

  // Joint j's coordinate (rad or m) read off its parent's and child's world poses;
  // a revolute joint's angle in [-pi, pi].
  double JointPosition(int j, const Isometry& parent, const Isometry& child) const;
  // Joint j's rate (rad/s or m/s) from its parent's pose, both bodies' origins (m) and
  // velocities (linear m/s of the origin, angular rad/s), world frame.
  double JointVelocity(int j, const Isometry& parent, const Vector3& parent_linear, const Vector3& parent_angular,
                       const Vector3& child_position, const Vector3& child_linear,
                       const Vector3& child_angular) const;
  // The state x read back off a placement through the observables (the inverse of
  // Place for every x whose bodies the observables determine).
  Vector StateOf(const Placement& placement) const;

  const WorldSpec& World() const { return world_; }
  // Body poses with every joint at 0.
  const Isometry& ZeroPose(int body) const { return pose0_[body]; }
  // Joint j's axis and anchor (m) in its parent's frame.
  const Vector3& AxisInParent(int j) const { return axis_p_[j]; }
  const Vector3& AnchorInParent(int j) const { return anchor_p_[j]; }

 private:
  WorldSpec world_;
  std::vector<std::vector<int>> holds_;  // per location
  std::vector<bool> object_;             // per body
  std::vector<Isometry> pose0_;          // per body, every joint at 0
  std::vector<Isometry> rel0_;           // per joint: parent0^-1 * child0
  std::vector<Vector3> axis_p_, anchor_p_;  // per joint, parent frame at joint 0
  std::vector<int> joint_of_child_;      // per body: the joint it is the child of, or -1
};

}  // namespace anticipate::sim
