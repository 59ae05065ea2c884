#pragma once
// A physics world described as plain data (the scene file's `world:` section): rigid
// bodies, joints with motors, a table, and how each state variable of the automaton
// is read off the world. No physics-engine types here; sim/bullet_plant builds it.
#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace anticipate::sim {

using Vector3 = Eigen::Vector3d;

// A plain pose of one body, world frame (m): what plants report and the renderer draws.
struct BodyPose {
  Vector3 position;
  Eigen::Quaterniond orientation;
};

struct BodySpec {
  enum class Shape { kBox, kCylinder, kSphere };
  std::string name;
  Shape shape = Shape::kBox;
  Vector3 size = Vector3::Constant(0.1);  // m: box full extents; cylinder (radius, height, -); sphere (radius, -, -)
  double mass = 1.0;                      // kg; 0 = static
  Vector3 position = Vector3::Zero();     // m, world frame, with every joint at 0
  double yaw = 0.0;                       // rad about world z, with every joint at 0
  Vector3 colour = Vector3(0.7, 0.7, 0.7);  // RGB in [0, 1], for the renderer
  double friction = 0.8;     // Coulomb coefficient (Bullet combines two bodies' by product)
  double restitution = 0.0;  // bounciness in [0, 1]
};

struct MotorSpec {
  enum class Mode { kVelocity, kForce };
  Mode mode = Mode::kVelocity;
  int input = -1;          // index of the automaton's input that drives it
  double max_force = 100;  // N (prismatic) or N m (revolute): velocity motors' limit
  // Velocity motors: joint velocity per unit of command (1: the command is the
  // velocity, as the automaton's flows say). Another value is a drive whose
  // calibration the model does not know (a model wrong on purpose).
  double gain = 1;
  // Velocity motors: a dead band of the drive (input units): a command c moves the
  // joint at gain x (|c| - deadband) sign c, and not at all while |c| <= deadband.
  // The model knows nothing of it (the deadband2dof family draws it).
  double deadband = 0;
};

struct JointSpec {
  enum class Type { kRevolute, kPrismatic };
  std::string name;
  Type type = Type::kRevolute;
  int parent = -1;  // body index
  int child = -1;   // body index
  Vector3 anchor = Vector3::Zero();  // m, world frame at joint 0 (revolute: a point on the axis)
  Vector3 axis = Vector3::UnitZ();   // world frame at joint 0, unit length
  double lower = -1e30, upper = 1e30;  // limits: m or rad
  MotorSpec motor;
  // Viscous damping of the child body: Bullet's fraction of its velocity removed per
  // second, in [0, 1). The model knows nothing of it (physics2dof varies it).
  double damping = 0.0;
  // Coulomb friction of a force-driven joint (N or N m): the drive must exceed it to
  // start the joint (stiction) and loses it while the joint moves. The model knows
  // nothing of it (the friction1dof family draws it).
  double friction = 0.0;
};

// How one state variable is read off (and set in) the world.
struct ObservableSpec {
  enum class Kind { kJointPosition, kJointVelocity, kBodyRadius, kBodyAzimuth, kBodyX, kBodyY, kBodyZ };
  Kind kind = Kind::kJointPosition;
  int index = -1;  // joint or body index
};

struct WorldSpec {
  bool present = false;
  Vector3 gravity = Vector3(0, 0, -9.81);  // m/s^2
  double time_step = 1.0 / 240.0;          // s, the fixed physics step
  Vector3 table_size = Vector3(3, 3, 0.05);  // m, full extents of the static table
  double table_top = 0.0;                    // m, height of the table's top face
  double table_friction = 0.8;               // Coulomb coefficient of the table's top
  Vector3 table_colour = Vector3(0.55, 0.45, 0.35);
  std::vector<BodySpec> bodies;
  std::vector<JointSpec> joints;
  std::vector<ObservableSpec> observables;  // one per state variable, in variable order
  int gripper = -1;                         // body that grasps
  // Camera for the renderer: eye and target in m, vertical field of view in degrees.
  Vector3 camera_eye = Vector3(0.6, -2.2, 1.8);
  Vector3 camera_target = Vector3(0.5, 0.3, 0.0);
  double camera_fov = 45.0;

  int FindBody(const std::string& name) const;
  int FindJoint(const std::string& name) const;
};

}  // namespace anticipate::sim
