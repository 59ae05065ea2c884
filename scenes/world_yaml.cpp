// The `world:` section of a scene file: bodies, joints, the gripper, what each
// variable observes, the table and the camera.
#include <initializer_list>

#include "scenes/scene_yaml.h"

namespace anticipate::scenes {
namespace {

sim::Vector3 Read3(const Field& f) {
  const auto items = f.Items();
  if (items.size() != 3) f.Fail("expected 3 numbers, got " + std::to_string(items.size()));
  return {items[0].Number(), items[1].Number(), items[2].Number()};
}

int BodyIndex(const Field& field, const sim::WorldSpec& w) {
  const std::string name = field.String();
  const int i = w.FindBody(name);
  if (i < 0) field.Fail("unknown body '" + name + "'");
  return i;
}

sim::BodySpec ReadBody(const Field& b) {
  b.Keys({"name", "shape", "size", "mass", "position", "yaw", "colour", "friction", "restitution"});
  sim::BodySpec body;
  body.name = b.Required("name").String();
  const std::string shape = b.Required("shape").String();
  if (shape == "box") body.shape = sim::BodySpec::Shape::kBox;
  else if (shape == "cylinder") body.shape = sim::BodySpec::Shape::kCylinder;
  else if (shape == "sphere") body.shape = sim::BodySpec::Shape::kSphere;
  else b.Child("shape").Fail("unknown shape '" + shape + "' (expected box, cylinder or sphere)");
  const auto size = b.Required("size").Items();
  const std::size_t want = body.shape == sim::BodySpec::Shape::kBox ? 3 : body.shape == sim::BodySpec::Shape::kCylinder ? 2 : 1;
  if (size.size() != want)
    b.Child("size").Fail("a " + shape + " takes " + std::to_string(want) + " sizes, got " + std::to_string(size.size()));
  for (std::size_t i = 0; i < want; ++i) body.size[i] = size[i].Number();
  body.mass = b.Required("mass").Number();
  if (b.Child("position").Present()) body.position = Read3(b.Child("position"));
  if (b.Child("yaw").Present()) body.yaw = b.Child("yaw").Number();
  if (b.Child("colour").Present()) body.colour = Read3(b.Child("colour"));
  if (b.Child("friction").Present()) body.friction = b.Child("friction").Number();
  if (b.Child("restitution").Present()) body.restitution = b.Child("restitution").Number();
  return body;
}

sim::JointSpec ReadJoint(const Field& j, const sim::WorldSpec& w) {
  const YamlContext& ctx = j.context();
  j.Keys({"name", "type", "parent", "child", "anchor", "axis", "limits", "motor", "damping", "friction"});
  sim::JointSpec joint;
  joint.name = j.Required("name").String();
  const std::string type = j.Required("type").String();
  if (type == "revolute") joint.type = sim::JointSpec::Type::kRevolute;
  else if (type == "prismatic") joint.type = sim::JointSpec::Type::kPrismatic;
  else j.Child("type").Fail("unknown joint type '" + type + "' (expected revolute or prismatic)");
  joint.parent = BodyIndex(j.Required("parent"), w);
  joint.child = BodyIndex(j.Required("child"), w);
  if (j.Child("anchor").Present()) joint.anchor = Read3(j.Child("anchor"));
  joint.axis = Read3(j.Required("axis"));
  // The spec holds a unit axis; a zero one is left for Validate to name.
  if (joint.axis.norm() >= 1e-12) joint.axis.normalize();
  if (j.Child("limits").Present()) {
    const auto lim = j.Child("limits").Items();
    if (lim.size() != 2) j.Child("limits").Fail("expected [lower, upper]");
    joint.lower = lim[0].Number();
    joint.upper = lim[1].Number();
  }
  const Field m = j.Required("motor");
  m.Keys({"mode", "input", "max_force", "gain", "deadband"});
  const std::string mode = m.Required("mode").String();
  if (mode == "velocity") joint.motor.mode = sim::MotorSpec::Mode::kVelocity;
  else if (mode == "force") joint.motor.mode = sim::MotorSpec::Mode::kForce;
  else m.Child("mode").Fail("unknown motor mode '" + mode + "' (expected velocity or force)");
  const std::string input = m.Required("input").String();
  if (!ctx.inputs.count(input)) m.Child("input").Fail("unknown input '" + input + "'");
  joint.motor.input = ctx.inputs.at(input);
  if (m.Child("max_force").Present()) joint.motor.max_force = m.Child("max_force").Number();
  if (m.Child("gain").Present()) joint.motor.gain = m.Child("gain").Number();
  if (m.Child("deadband").Present()) joint.motor.deadband = m.Child("deadband").Number();
  if (j.Child("damping").Present()) joint.damping = j.Child("damping").Number();
  if (j.Child("friction").Present()) joint.friction = j.Child("friction").Number();
  return joint;
}

sim::ObservableSpec ReadObservable(const Field& o, const sim::WorldSpec& w) {
  o.Keys({"joint", "body", "quantity"});
  const std::string q = o.Required("quantity").String();
  sim::ObservableSpec spec;
  if (o.Child("joint").Present() == o.Child("body").Present()) o.Fail("give exactly one of 'joint' or 'body'");
  if (o.Child("joint").Present()) {
    const std::string jn = o.Child("joint").String();
    spec.index = w.FindJoint(jn);
    if (spec.index < 0) o.Child("joint").Fail("unknown joint '" + jn + "'");
    if (q == "position") spec.kind = sim::ObservableSpec::Kind::kJointPosition;
    else if (q == "velocity") spec.kind = sim::ObservableSpec::Kind::kJointVelocity;
    else o.Child("quantity").Fail("unknown joint quantity '" + q + "' (expected position or velocity)");
  } else {
    spec.index = BodyIndex(o.Child("body"), w);
    if (q == "radius") spec.kind = sim::ObservableSpec::Kind::kBodyRadius;
    else if (q == "azimuth") spec.kind = sim::ObservableSpec::Kind::kBodyAzimuth;
    else if (q == "x") spec.kind = sim::ObservableSpec::Kind::kBodyX;
    else if (q == "y") spec.kind = sim::ObservableSpec::Kind::kBodyY;
    else if (q == "z") spec.kind = sim::ObservableSpec::Kind::kBodyZ;
    else o.Child("quantity").Fail("unknown body quantity '" + q + "' (expected radius, azimuth, x, y or z)");
  }
  return spec;
}

// The world's first issue among the fields under `prefixes`, if there is one.
void CheckReadSoFar(const Field& f, const SceneSpec& scene, std::initializer_list<const char*> prefixes) {
  for (const ValidationIssue& issue : Validate(scene, ScenePart::kWorld))
    for (const char* prefix : prefixes)
      if (issue.path.rfind(prefix, 0) == 0) f.context().Check({issue});
}

}  // namespace

void ReadWorld(const Field& f, SceneSpec& scene) {
  f.Keys({"gravity", "time_step", "table", "bodies", "joints", "gripper", "observe", "camera"});
  sim::WorldSpec& w = scene.world;
  w.present = true;
  if (f.Child("gravity").Present()) w.gravity = Read3(f.Child("gravity"));
  if (f.Child("time_step").Present()) w.time_step = f.Child("time_step").Number();
  if (f.Child("table").Present()) {
    const Field t = f.Child("table");
    t.Keys({"size", "top", "colour", "friction"});
    if (t.Child("size").Present()) w.table_size = Read3(t.Child("size"));
    if (t.Child("top").Present()) w.table_top = t.Child("top").Number();
    if (t.Child("colour").Present()) w.table_colour = Read3(t.Child("colour"));
    if (t.Child("friction").Present()) w.table_friction = t.Child("friction").Number();
  }
  // Names resolve to bodies and joints, so what is wrong with those (a duplicated
  // name above all) is reported before anything that refers to them.
  for (const Field& b : f.Required("bodies").Items(SceneLimits::kBodies)) w.bodies.push_back(ReadBody(b));
  CheckReadSoFar(f, scene, {"world.time_step", "world.table", "world.bodies"});
  if (f.Child("joints").Present())
    for (const Field& j : f.Child("joints").Items(SceneLimits::kJoints)) w.joints.push_back(ReadJoint(j, w));
  CheckReadSoFar(f, scene, {"world.joints"});
  w.gripper = BodyIndex(f.Required("gripper"), w);
  // Every variable is observed, exactly once: index -1 marks one Validate reports.
  w.observables.assign(scene.automaton.variables.size(), {});
  for (const auto& [name, o] : f.Required("observe").Entries()) w.observables[o.Variable(name)] = ReadObservable(o, w);
  if (f.Child("camera").Present()) {
    const Field c = f.Child("camera");
    c.Keys({"eye", "target", "fov"});
    if (c.Child("eye").Present()) w.camera_eye = Read3(c.Child("eye"));
    if (c.Child("target").Present()) w.camera_target = Read3(c.Child("target"));
    if (c.Child("fov").Present()) w.camera_fov = c.Child("fov").Number();
  }
  f.context().Check(Validate(scene, ScenePart::kWorld));
}

}  // namespace anticipate::scenes
