#include "sim/bullet_plant.h"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace anticipate::sim {
namespace {

using Iso = Isometry;

btVector3 Bt(const Vector3& v) { return {v.x(), v.y(), v.z()}; }
Vector3 Eig(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

btTransform Bt(const Iso& t) {
  const Eigen::Quaterniond q(t.rotation());
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), Bt(Vector3(t.translation())));
}

Iso Eig(const btTransform& t) {
  const btQuaternion q = t.getRotation();
  Iso out = Iso::Identity();
  out.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).toRotationMatrix();
  out.translation() = Eig(t.getOrigin());
  return out;
}

// A rotation that takes the x axis onto `axis`.
Eigen::Matrix3d XOnto(const Vector3& axis) {
  return Eigen::Quaterniond::FromTwoVectors(Vector3::UnitX(), axis).toRotationMatrix();
}

constexpr int kTableGroup = 1, kObjectGroup = 2, kArmGroup = 4;
constexpr int kSolverIterations = 20;
// Velocity motors servo on the integral of their commands, so that joint positions
// follow the kinematic model instead of creeping under load: commanded velocity =
// u + kServoGain * (integral of u - q).
constexpr double kServoGain = 20.0;  // 1/s
constexpr double kFreeDamping = 0.5; // Bullet's damping fraction per second, for objects lying free

}  // namespace

struct BulletPlant::Impl final : WorldProbe {
  const WorldSpec& spec;
  const KinematicTree tree;  // placement from x, the zero poses and joint frames
  // Pools of 16 rather than 4096: about 60 KB per world instead of 4.3 MB.
  btDefaultCollisionConstructionInfo info;
  std::unique_ptr<btDefaultCollisionConfiguration> configuration;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver;
  std::unique_ptr<btDiscreteDynamicsWorld> world;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::unique_ptr<btRigidBody> table;
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  std::vector<std::unique_ptr<btTypedConstraint>> joints;
  std::vector<std::unique_ptr<btFixedConstraint>> grasps;  // per body; null if not held
  Vector input_limits;
  Vector force_input;                     // inputs of force motors during a Step
  std::vector<double> servo_ref;          // per joint: integral of its velocity commands
  double target_time = 0, physics_time = 0;
  long physics_steps = 0;

  Impl(const HybridAutomaton& automaton, const WorldSpec& s) : spec(s), tree(automaton, s) {
    info.m_defaultMaxPersistentManifoldPoolSize = 16;
    info.m_defaultMaxCollisionAlgorithmPoolSize = 16;
    configuration = std::make_unique<btDefaultCollisionConfiguration>(info);
    dispatcher = std::make_unique<btCollisionDispatcher>(configuration.get());
    broadphase = std::make_unique<btDbvtBroadphase>();
    solver = std::make_unique<btSequentialImpulseConstraintSolver>();
    world = std::make_unique<btDiscreteDynamicsWorld>(dispatcher.get(), broadphase.get(), solver.get(),
                                                      configuration.get());
    world->setGravity(Bt(spec.gravity));
    // A chain base -> turntable -> gripper -> ball needs more than the default 10
    // iterations to stay rigid (the ball lagged 8 mm behind at 0.5 rad/s with 10).
    world->getSolverInfo().m_numIterations = kSolverIterations;
  }

  ~Impl() {
    for (auto& g : grasps)
      if (g) world->removeConstraint(g.get());
    for (auto& j : joints) world->removeConstraint(j.get());
    for (auto& b : bodies) world->removeRigidBody(b.get());
    if (table) world->removeRigidBody(table.get());
  }

  Iso Pose(int b) const { return Eig(bodies[b]->getWorldTransform()); }

  void CleanPairs(btRigidBody* body) {
    if (body->getBroadphaseHandle())
      world->getBroadphase()->getOverlappingPairCache()->cleanProxyFromPairs(body->getBroadphaseHandle(),
                                                                            world->getDispatcher());
  }

  // WorldProbe: what the observables read.
  double JointPosition(int j) const override {
    const JointSpec& js = spec.joints[j];
    return tree.JointPosition(j, Pose(js.parent), Pose(js.child));
  }

  double JointVelocity(int j) const override {
    const JointSpec& js = spec.joints[j];
    const btRigidBody& p = *bodies[js.parent];
    const btRigidBody& c = *bodies[js.child];
    // A body's origin is its centre of mass (Bullet's shapes here are centred).
    return tree.JointVelocity(j, Pose(js.parent), Eig(p.getLinearVelocity()), Eig(p.getAngularVelocity()),
                              Eig(c.getWorldTransform().getOrigin()), Eig(c.getLinearVelocity()),
                              Eig(c.getAngularVelocity()));
  }

  Vector3 BodyPosition(int b) const override { return Eig(bodies[b]->getWorldTransform().getOrigin()); }

  void Attach(int b) {
    if (grasps[b]) return;
    btRigidBody& gripper = *bodies[spec.gripper];
    btRigidBody& object = *bodies[b];
    const btTransform in_gripper = gripper.getWorldTransform().inverse() * object.getWorldTransform();
    grasps[b] = std::make_unique<btFixedConstraint>(gripper, object, in_gripper, btTransform::getIdentity());
    for (int axis = 0; axis < 6; ++axis) {  // stiff: no error left to creep
      grasps[b]->setParam(BT_CONSTRAINT_STOP_ERP, 0.9, axis);
      grasps[b]->setParam(BT_CONSTRAINT_STOP_CFM, 0.0, axis);
    }
    world->addConstraint(grasps[b].get(), true);
    object.setIgnoreCollisionCheck(table.get(), true);  // carried, not dragged over the table
    object.setDamping(0.0, 0.0);                        // and not slowed by the air
    CleanPairs(&object);
  }

  void Detach(int b) {
    if (!grasps[b]) return;
    world->removeConstraint(grasps[b].get());
    grasps[b].reset();
    bodies[b]->setIgnoreCollisionCheck(table.get(), false);
    bodies[b]->setDamping(kFreeDamping, kFreeDamping);
    CleanPairs(bodies[b].get());
    bodies[b]->activate(true);
  }
};

BulletPlant::BulletPlant(const HybridAutomaton& automaton, const WorldSpec& spec)
    : impl_(std::make_unique<Impl>(automaton, spec)), automaton_(automaton) {
  Impl& w = *impl_;
  w.input_limits = automaton.InputLimits();
  w.force_input = Vector::Zero(automaton.InputDimension());

  // The table: a static box with its top face at table_top.
  w.shapes.push_back(std::make_unique<btBoxShape>(Bt(Vector3(0.5 * spec.table_size))));
  btRigidBody::btRigidBodyConstructionInfo table_info(0.0, nullptr, w.shapes.back().get());
  table_info.m_friction = spec.table_friction;
  w.table = std::make_unique<btRigidBody>(table_info);
  w.table->setWorldTransform(btTransform(btQuaternion::getIdentity(),
                                         btVector3(0, 0, spec.table_top - 0.5 * spec.table_size.z())));
  w.world->addRigidBody(w.table.get(), kTableGroup, kObjectGroup);

  for (std::size_t i = 0; i < spec.bodies.size(); ++i) {
    const BodySpec& b = spec.bodies[i];
    switch (b.shape) {
      case BodySpec::Shape::kBox: w.shapes.push_back(std::make_unique<btBoxShape>(Bt(Vector3(0.5 * b.size)))); break;
      case BodySpec::Shape::kCylinder:
        w.shapes.push_back(std::make_unique<btCylinderShapeZ>(btVector3(b.size[0], b.size[0], 0.5 * b.size[1])));
        break;
      case BodySpec::Shape::kSphere: w.shapes.push_back(std::make_unique<btSphereShape>(b.size[0])); break;
    }
    // Bodies acted on by resets are "objects": they touch the table; arm bodies touch nothing.
    const bool object = w.tree.IsObject(static_cast<int>(i));
    // Static bodies no joint connects are fixtures (a wall, a shelf): objects touch them
    // as they touch the table, so a carried ball that is not lifted hits them.
    bool jointed = false;
    for (const JointSpec& js : spec.joints)
      jointed = jointed || js.parent == static_cast<int>(i) || js.child == static_cast<int>(i);
    const bool fixture = !object && b.mass == 0 && !jointed;
    btVector3 inertia(0, 0, 0);
    if (b.mass > 0) w.shapes.back()->calculateLocalInertia(b.mass, inertia);
    btRigidBody::btRigidBodyConstructionInfo ci(b.mass, nullptr, w.shapes.back().get(), inertia);
    ci.m_friction = b.friction;
    ci.m_restitution = b.restitution;
    ci.m_rollingFriction = object ? 0.01 : 0.0;
    // A released object comes to rest within millimetres instead of rolling away.
    ci.m_linearDamping = object ? kFreeDamping : 0.0;
    ci.m_angularDamping = object ? kFreeDamping : 0.0;
    auto body = std::make_unique<btRigidBody>(ci);
    body->setWorldTransform(Bt(w.tree.ZeroPose(static_cast<int>(i))));
    body->setActivationState(DISABLE_DEACTIVATION);
    if (object) w.world->addRigidBody(body.get(), kObjectGroup, kTableGroup);
    else if (fixture) w.world->addRigidBody(body.get(), kTableGroup, kObjectGroup);
    else w.world->addRigidBody(body.get(), kArmGroup, 0);
    w.bodies.push_back(std::move(body));
  }
  w.grasps.resize(spec.bodies.size());

  for (std::size_t j = 0; j < spec.joints.size(); ++j) {
    const JointSpec& js = spec.joints[j];
    const Iso& p0 = w.tree.ZeroPose(js.parent);
    const Iso& c0 = w.tree.ZeroPose(js.child);
    btRigidBody& parent = *w.bodies[js.parent];
    btRigidBody& child = *w.bodies[js.child];
    if (js.type == JointSpec::Type::kRevolute) {
      // Child first: a hinge motor's target is body A's velocity relative to body B.
      auto hinge = std::make_unique<btHingeConstraint>(
          child, parent, Bt(Vector3(c0.inverse() * js.anchor)), Bt(Vector3(p0.inverse() * js.anchor)),
          Bt(Vector3(c0.linear().transpose() * js.axis)), Bt(Vector3(p0.linear().transpose() * js.axis)));
      if (js.upper - js.lower < 2 * M_PI - 1e-9) hinge->setLimit(js.lower, js.upper);
      w.joints.push_back(std::move(hinge));
    } else {
      Iso frame = Iso::Identity();
      frame.translation() = c0.translation();
      frame.linear() = XOnto(js.axis);
      // A 6-DoF constraint free along its x axis only: its motor tracks velocities far
      // better than btSliderConstraint's (measured: 6% short at 0.5 m/s, and drifting).
      auto slider = std::make_unique<btGeneric6DofSpring2Constraint>(parent, child, Bt(Iso(p0.inverse() * frame)),
                                                                     Bt(Iso(c0.inverse() * frame)));
      slider->setLinearLowerLimit(btVector3(js.lower, 0, 0));
      slider->setLinearUpperLimit(btVector3(js.upper, 0, 0));
      slider->setAngularLowerLimit(btVector3(0, 0, 0));
      slider->setAngularUpperLimit(btVector3(0, 0, 0));
      for (int axis = 0; axis < 6; ++axis) {  // stiff locked axes: the gripper must not lag
        slider->setParam(BT_CONSTRAINT_STOP_ERP, 0.9, axis);
        slider->setParam(BT_CONSTRAINT_STOP_CFM, 0.0, axis);
      }
      w.joints.push_back(std::move(slider));
    }
    w.world->addConstraint(w.joints.back().get(), true);
    if (js.damping > 0) child.setDamping(js.damping, js.damping);
    // Coulomb friction as a motor holding the joint still with at most that force: a
    // drive below it does not move the joint, one above it loses that much.
    if (js.friction > 0 && js.motor.mode == MotorSpec::Mode::kForce) {
      if (js.type == JointSpec::Type::kRevolute) {
        static_cast<btHingeConstraint*>(w.joints.back().get())->enableAngularMotor(true, 0.0, js.friction * spec.time_step);
      } else {
        auto* slider = static_cast<btGeneric6DofSpring2Constraint*>(w.joints.back().get());
        slider->enableMotor(0, true);
        slider->setTargetVelocity(0, 0.0);
        slider->setMaxMotorForce(0, js.friction);
      }
    }
  }
  SetState(automaton.task.initial_location, automaton.task.initial_state);
}

BulletPlant::~BulletPlant() = default;

void BulletPlant::SetState(int location, const Vector& x) {
  Impl& w = *impl_;
  const WorldSpec& spec = w.spec;
  if (location < 0 || location >= static_cast<int>(automaton_.locations.size()))
    throw std::out_of_range("BulletPlant: no location " + std::to_string(location));
  for (std::size_t b = 0; b < w.grasps.size(); ++b) w.Detach(static_cast<int>(b));
  const Placement placement = w.tree.Place(location, x);
  for (std::size_t b = 0; b < spec.bodies.size(); ++b) {
    btRigidBody& body = *w.bodies[b];
    body.setWorldTransform(Bt(placement.pose[b]));
    body.setInterpolationWorldTransform(body.getWorldTransform());
    body.setLinearVelocity(Bt(placement.linear[b]));
    body.setAngularVelocity(Bt(placement.angular[b]));
    body.clearForces();
    w.CleanPairs(&body);
  }
  for (int b : w.tree.Held(location)) w.Attach(b);  // held bodies move with the gripper
  w.servo_ref.resize(spec.joints.size());
  for (std::size_t j = 0; j < spec.joints.size(); ++j) w.servo_ref[j] = w.JointPosition(static_cast<int>(j));
  location_ = location;
  w.target_time = w.physics_time;
}

void BulletPlant::Step(const Vector& u_in, double dt) {
  Impl& w = *impl_;
  Vector u = u_in.cwiseMax(-w.input_limits).cwiseMin(w.input_limits);
  // A location drives only the inputs its flow uses (z1 of the 2-DOF arm moves
  // linearly: its rotation motor holds still whatever u2 says).
  const Matrix& B = automaton_.locations[location_].B;
  for (int i = 0; i < u.size(); ++i)
    if (B.col(i).isZero()) u[i] = 0.0;
  const double h = w.spec.time_step;
  for (std::size_t j = 0; j < w.spec.joints.size(); ++j) {
    const JointSpec& js = w.spec.joints[j];
    if (js.motor.mode != MotorSpec::Mode::kVelocity) continue;
    // Correct the lag accumulated so far; then account for this step's command.
    const double asked = u[js.motor.input];
    const double past_band = std::max(0.0, std::abs(asked) - js.motor.deadband);
    const double command = js.motor.gain * std::copysign(past_band, asked);
    const double target = command + kServoGain * (w.servo_ref[j] - w.JointPosition(static_cast<int>(j)));
    w.servo_ref[j] = std::clamp(w.servo_ref[j] + command * dt, js.lower, js.upper);
    if (js.type == JointSpec::Type::kRevolute) {
      static_cast<btHingeConstraint*>(w.joints[j].get())->enableAngularMotor(true, target, js.motor.max_force * h);
    } else {
      auto* slider = static_cast<btGeneric6DofSpring2Constraint*>(w.joints[j].get());
      slider->enableMotor(0, true);
      slider->setTargetVelocity(0, -target);  // its motor drives A relative to B
      slider->setMaxMotorForce(0, js.motor.max_force);
    }
  }
  w.target_time += dt;
  while (w.physics_time + 0.5 * h < w.target_time) {
    for (std::size_t j = 0; j < w.spec.joints.size(); ++j) {
      const JointSpec& js = w.spec.joints[j];
      if (js.motor.mode != MotorSpec::Mode::kForce) continue;
      btRigidBody& parent = *w.bodies[js.parent];
      btRigidBody& child = *w.bodies[js.child];
      const Vector3 axis = w.Pose(js.parent).linear() * w.tree.AxisInParent(j);
      const double f = u[js.motor.input];
      if (js.type == JointSpec::Type::kPrismatic) {
        child.applyCentralForce(Bt(Vector3(f * axis)));
        if (parent.getInvMass() > 0) parent.applyCentralForce(Bt(Vector3(-f * axis)));
      } else {
        child.applyTorque(Bt(Vector3(f * axis)));
        if (parent.getInvMass() > 0) parent.applyTorque(Bt(Vector3(-f * axis)));
      }
    }
    w.world->stepSimulation(h, 0, h);  // one true fixed step
    w.physics_time += h;
    ++w.physics_steps;
  }
  ++steps_;
}

Vector BulletPlant::State() const { return ReadObservables(impl_->spec.observables, *impl_); }

bool BulletPlant::Take(int transition) {
  const Transition& t = automaton_.transitions.at(transition);
  const Vector x = State();
  if (t.from != location_ || !automaton_.Guard(transition).Contains(x, 1e-9)) return false;
  for (const auto& a : t.reset.actions) {
    const int b = impl_->spec.FindBody(a.object);
    if (a.verb == WorldAction::Verb::kAttach) impl_->Attach(b);
    else impl_->Detach(b);
  }
  location_ = t.to;
  if (!t.reset.map.isIdentity() || !t.reset.offset.isZero()) SetState(t.to, t.reset.Apply(x));
  return true;
}

void BulletPlant::StepRaw(int steps) {
  const double h = impl_->spec.time_step;
  for (int i = 0; i < steps; ++i) impl_->world->stepSimulation(h, 0, h);
}

std::unique_ptr<Plant> BulletPlant::Fresh() const {
  return std::make_unique<BulletPlant>(automaton_, impl_->spec);
}

long BulletPlant::PhysicsSteps() const { return impl_->physics_steps; }
double BulletPlant::PhysicsTime() const { return impl_->physics_time; }

std::vector<BodyPose> BulletPlant::Poses() const {
  std::vector<BodyPose> poses;
  for (std::size_t b = 0; b < impl_->bodies.size(); ++b) {
    const Iso p = impl_->Pose(static_cast<int>(b));
    poses.push_back({p.translation(), Eigen::Quaterniond(p.rotation())});
  }
  return poses;
}

bool BulletPlant::Holding(int body) const { return impl_->grasps.at(body) != nullptr; }

}  // namespace anticipate::sim
