#include "sim/kinematic_tree.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace anticipate::sim {
namespace {

// Reads the observables off a placement, joints through the tree.
class PlacementProbe final : public WorldProbe {
 public:
  PlacementProbe(const KinematicTree& tree, const Placement& placement) : tree_(tree), p_(placement) {}
  double JointPosition(int j) const override {
    const JointSpec& js = tree_.World().joints[j];
    return tree_.JointPosition(j, p_.pose[js.parent], p_.pose[js.child]);
  }
  double JointVelocity(int j) const override {
    const JointSpec& js = tree_.World().joints[j];
    return tree_.JointVelocity(j, p_.pose[js.parent], p_.linear[js.parent], p_.angular[js.parent],
                               p_.pose[js.child].translation(), p_.linear[js.child], p_.angular[js.child]);
  }
  Vector3 BodyPosition(int b) const override { return p_.pose[b].translation(); }

 private:
  const KinematicTree& tree_;
  const Placement& p_;
};

}  // namespace

KinematicTree::KinematicTree(const HybridAutomaton& automaton, const WorldSpec& world) : world_(world) {
  if (!world.present) throw std::invalid_argument("scene '" + automaton.name + "' has no world: section");
  if (static_cast<int>(world.observables.size()) != automaton.StateDimension())
    throw std::invalid_argument("world: one observable per state variable expected");
  const std::size_t n = world.bodies.size();
  // A body is held in the location a transition attaches it into, and in the one a
  // transition detaches it out of.
  object_.assign(n, false);
  holds_.assign(automaton.locations.size(), {});
  for (const auto& t : automaton.transitions)
    for (const auto& a : t.reset.actions) {
      const int b = world.FindBody(a.object);
      if (b < 0) throw std::invalid_argument("world: no body '" + a.object + "'");
      object_[b] = true;
      auto& held = holds_[Attaches(a) ? t.to : t.from];
      if (std::find(held.begin(), held.end(), b) == held.end()) held.push_back(b);
    }
  // And in every location a transition that does not detach it leads to from one where
  // it is held (arm3dof's lift and lin_high are entered only from other with-ball motions).
  for (bool grew = true; grew;) {
    grew = false;
    for (const auto& t : automaton.transitions)
      for (int b : std::vector<int>(holds_[t.from])) {
        const bool detaches = std::any_of(t.reset.actions.begin(), t.reset.actions.end(), [&](const auto& a) {
          return !Attaches(a) && world.FindBody(a.object) == b;
        });
        auto& held = holds_[t.to];
        if (detaches || std::find(held.begin(), held.end(), b) != held.end()) continue;
        held.push_back(b);
        grew = true;
      }
  }
  for (const BodySpec& b : world.bodies) {
    Isometry pose = Isometry::Identity();
    pose.translation() = b.position;
    pose.linear() = Eigen::AngleAxisd(b.yaw, Vector3::UnitZ()).toRotationMatrix();
    pose0_.push_back(pose);
  }
  joint_of_child_.assign(n, -1);
  for (std::size_t j = 0; j < world.joints.size(); ++j) {
    const JointSpec& js = world.joints[j];
    joint_of_child_[js.child] = static_cast<int>(j);
    const Isometry& p0 = pose0_[js.parent];
    const Isometry& c0 = pose0_[js.child];
    rel0_.push_back(p0.inverse() * c0);
    axis_p_.push_back(p0.linear().transpose() * js.axis);
    anchor_p_.push_back(p0.inverse() * js.anchor);
  }
}

Placement KinematicTree::Place(int location, const Vector& x) const {
  if (location < 0 || location >= static_cast<int>(holds_.size()))
    throw std::out_of_range("KinematicTree: no location " + std::to_string(location));
  const WorldSpec& spec = world_;
  const auto& observables = spec.observables;
  // Joint coordinates and rates from their observables (0 where unobserved).
  std::vector<double> q(spec.joints.size(), 0.0), qd(spec.joints.size(), 0.0);
  for (std::size_t d = 0; d < observables.size(); ++d) {
    const ObservableKindInfo& kind = KindInfo(observables[d].kind);
    if (kind.of_joint) kind.write_joint(x[d], q[observables[d].index], qd[observables[d].index]);
  }
  // Parents first: a body is placed once its parent is, so n rounds place any tree.
  const std::size_t n = spec.bodies.size();
  std::vector<bool> placed(n, false);
  Placement out;
  auto& pose = out.pose;
  auto& lin = out.linear;
  auto& ang = out.angular;
  pose.resize(n);
  lin.assign(n, Vector3::Zero());
  ang.assign(n, Vector3::Zero());
  for (std::size_t round = 0; round <= n; ++round)
    for (std::size_t b = 0; b < n; ++b) {
      if (placed[b]) continue;
      const int j = joint_of_child_[b];
      if (j < 0) {
        pose[b] = pose0_[b];
        placed[b] = true;
        continue;
      }
      const JointSpec& js = spec.joints[j];
      if (!placed[js.parent]) continue;
      Isometry motion = Isometry::Identity();
      if (js.type == JointSpec::Type::kPrismatic) {
        motion.translation() = q[j] * axis_p_[j];
      } else {
        motion.translate(anchor_p_[j]);
        motion.rotate(Eigen::AngleAxisd(q[j], axis_p_[j]));
        motion.translate(-anchor_p_[j]);
      }
      pose[b] = pose[js.parent] * motion * rel0_[j];
      const Vector3 axis = pose[js.parent].linear() * axis_p_[j];
      const Vector3 r = pose[b].translation() - pose[js.parent].translation();
      ang[b] = ang[js.parent];
      lin[b] = lin[js.parent] + ang[js.parent].cross(r);
      if (js.type == JointSpec::Type::kPrismatic) {
        lin[b] += qd[j] * axis;
      } else {
        ang[b] += qd[j] * axis;
        lin[b] += qd[j] * axis.cross(pose[b].translation() - pose[js.parent] * anchor_p_[j]);
      }
      placed[b] = true;
    }
  // Bodies observed directly (the ball): their position from the observables.
  for (std::size_t d = 0; d < observables.size(); ++d) {
    const ObservableKindInfo& kind = KindInfo(observables[d].kind);
    if (kind.of_joint) continue;
    Vector3 p = pose[observables[d].index].translation();
    kind.write_body(x[d], p);
    pose[observables[d].index].translation() = p;
  }
  // Held bodies move rigidly with the gripper (their pose is what their observables
  // say: the location's invariant keeps them at the gripper).
  for (int b : holds_[location]) {
    const Vector3 r = pose[b].translation() - pose[spec.gripper].translation();
    lin[b] = Vector3(lin[spec.gripper] + ang[spec.gripper].cross(r));
    ang[b] = ang[spec.gripper];
  }
  return out;
}

std::vector<BodyPose> KinematicTree::Pose(int location, const Vector& x) const {
  const Placement placement = Place(location, x);
  std::vector<BodyPose> poses;
  poses.reserve(placement.pose.size());
  for (const Isometry& p : placement.pose) poses.push_back({p.translation(), Eigen::Quaterniond(p.rotation())});
  return poses;
}

double KinematicTree::JointPosition(int j, const Isometry& parent, const Isometry& child) const {
  const JointSpec& js = world_.joints[j];
  const Isometry m = parent.inverse() * child * rel0_[j].inverse();
  if (js.type == JointSpec::Type::kPrismatic) return m.translation().dot(axis_p_[j]);
  // q and -q are the same rotation; with w >= 0 the half angle is in [-pi/2, pi/2] and
  // the angle in [-pi, pi]. (Eigen returns w < 0 for some rotations beyond 2 pi / 3,
  // which read as angle +- 2 pi before this.)
  Eigen::Quaterniond q(m.rotation());
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  return 2.0 * std::atan2(q.vec().dot(axis_p_[j]), q.w());
}

double KinematicTree::JointVelocity(int j, const Isometry& parent, const Vector3& parent_linear,
                                    const Vector3& parent_angular, const Vector3& child_position,
                                    const Vector3& child_linear, const Vector3& child_angular) const {
  const Vector3 axis = parent.linear() * axis_p_[j];
  if (world_.joints[j].type == JointSpec::Type::kRevolute) return (child_angular - parent_angular).dot(axis);
  const Vector3 r = child_position - parent.translation();
  const Vector3 rel = child_linear - parent_linear - parent_angular.cross(r);
  return rel.dot(axis);
}

Vector KinematicTree::StateOf(const Placement& placement) const {
  return ReadObservables(world_.observables, PlacementProbe(*this, placement));
}

}  // namespace anticipate::sim
