// Families on the paper's 2-DOF arm (Sec. 5): relocating the ball (relocate2dof) and
// the paper's task in other physics (physics2dof).
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "scenes/family_generators.h"

namespace anticipate::scenes {

using family_detail::BaseSpec;
using family_detail::BodyIndex;
using family_detail::Draw;
using family_detail::JointIndex;
using sim::Vector;

namespace {

// Ball start (r0, a0) and goal (r1, a1) in polar coordinates, arm start radius l0.
struct Placement {
  double l0, r0, a0, r1, a1;
};

// The paper's task with the ball moved: start in z1 with the arm at (l0, 0), end in
// z4 with the ball at (r1, a1) released and the arm back at angle 0 (at radius r1,
// where it let go: z4 cannot change the radius).
void Place(SceneSpec& spec, const Placement& p) {
  auto& task = spec.automaton.task;
  task.initial_state = Vector(4);
  task.initial_state << p.l0, 0, p.r0, p.a0;
  Vector centre(4), tol(4);
  centre << p.r1, 0, p.r1, p.a1;
  tol << 0.01, 0.02, 0.01, 0.02;  // the paper scene's final tolerances
  family_detail::SetFinal(spec, centre, tol);
  if (spec.world.present) {
    auto& ball = spec.world.bodies[BodyIndex(spec, "ball")];
    ball.position = sim::Vector3(p.r0 * std::cos(p.a0), p.r0 * std::sin(p.a0), ball.position.z());
  }
}

// relocate2dof's draw of a placement of class `cls` (0 grab_on_axis, 1 rotate_only,
// 2 rotate_grab_carry), shared with deadband2dof.
Placement DrawPlacement(Draw& draw, int cls) {
  Placement p{};
  p.l0 = draw.Uniform(0.5, 1.2);
  for (int attempt = 0;; ++attempt) {
    if (attempt > 10000) throw std::logic_error("relocate2dof: no placement found");
    p.r0 = draw.Uniform(0.6, 1.1);
    p.a0 = cls == 0 ? 0.0 : draw.Uniform(-2.5, 2.5);
    p.r1 = cls == 1 ? p.r0 : draw.Uniform(0.6, 1.1);
    p.a1 = draw.Uniform(-2.5, 2.5);
    const bool apart = std::abs(p.r1 - p.r0) >= 0.15 || std::abs(p.a1 - p.a0) >= 0.3;
    const bool ok = cls == 0 ? apart
                    : cls == 1 ? std::abs(p.a0) >= 0.3 && std::abs(p.a1 - p.a0) >= 0.3
                               : std::abs(p.a0) >= 0.3 && std::abs(p.r1 - p.r0) >= 0.15;
    if (ok) return p;
  }
}

const std::vector<RouteClass> kRelocateRoutes = {
    {"grab_on_axis", "the ball lies on the arm's start axis: grab in z1, carry, rotate, release, return "
                     "(s0 s12 s23 s34 sF, the paper's route)"},
    {"rotate_only", "the goal has the ball's radius: rotate to the ball, grab while rotating, rotate, "
                    "release, return (s0 s14 s43 s34 sF)"},
    {"rotate_grab_carry", "off-axis ball to another radius: rotate, grab while rotating, rotate back to 0, "
                          "carry, rotate, release, return (s0 s14 s43 s32 s23 s34 sF)"}};

class Relocate2dof final : public Family {
 public:
  std::string name() const override { return "relocate2dof"; }
  std::string description() const override {
    return "The paper's 2-DOF arm (scenes/paper_arm2dof.yaml, automaton and world unchanged) moves the ball from a "
           "random start to a random goal on the table and returns to angle 0. Classes are stratified by instance "
           "index (k mod 3), so every class occurs in both splits. Every instance is feasible in the model by "
           "construction (start and goal inside the invariant, one of the class routes realises it); the model check "
           "says so per instance.";
  }
  std::vector<FamilyParameter> parameters() const override {
    return {{"r0, r1", "ball start and goal radius: uniform in [0.6, 1.1] m"},
            {"a0, a1", "ball start and goal angle: uniform in [-2.5, 2.5] rad"},
            {"separation", "the goal at least 0.15 m (radius) or 0.3 rad (angle) from the start (rejection)"},
            {"l0", "arm start radius: uniform in [0.5, 1.2] m, at angle 0"},
            {"grab_on_axis", "a0 = 0"},
            {"rotate_only", "r1 = r0, |a0| >= 0.3 rad, |a1 - a0| >= 0.3 rad"},
            {"rotate_grab_carry", "|a0| >= 0.3 rad, |r1 - r0| >= 0.15 m"}};
  }
  std::vector<RouteClass> route_classes() const override { return kRelocateRoutes; }
  FamilyInstance Generate(int index, Split split, const std::map<std::string, double>& options) const override {
    family_detail::CheckIndex(index, name());
    if (!options.empty()) throw std::invalid_argument("relocate2dof takes no options");
    Draw draw(InstanceSeed(name(), split, index));
    const int cls = index % 3;
    const Placement p = DrawPlacement(draw, cls);
    FamilyInstance out;
    out.spec = BaseSpec("paper_arm2dof");
    Place(out.spec, p);
    family_detail::Identify(out, name(), split, index, route_classes()[cls].name, name());
    out.drawn = {{"l0", p.l0}, {"r0", p.r0}, {"a0", p.a0}, {"r1", p.r1}, {"a1", p.a1}};
    std::ostringstream d;
    d << "relocate2dof " << ToString(split) << " instance " << index << " (" << out.route_class << "): ball from ("
      << p.r0 << " m, " << p.a0 << " rad) to (" << p.r1 << " m, " << p.a1 << " rad), arm from " << p.l0 << " m";
    out.spec.description = d.str();
    return out;
  }
};

class Physics2dof final : public Family {
 public:
  std::string name() const override { return "physics2dof"; }
  std::string description() const override {
    return "The paper's 2-DOF task with the automaton unchanged and the Bullet world varied: a heavier or lighter "
           "ball, weaker or stronger motors, drives that run faster or slower than commanded, joint damping and "
           "friction. The model is wrong on purpose (it knows none of this); the family measures what learning adds "
           "on the Bullet backend. On the analytic backend "
           "every instance is the paper's task. Feasible in the model: always (the paper's route).";
  }
  std::vector<FamilyParameter> parameters() const override {
    return {{"ball_mass", "log-uniform in [0.05, 3] kg"},
            {"max_force", "both motors' force limit: log-uniform in [5, 500] N or N m"},
            {"joint_damping", "both joints' damping: uniform in [0, 0.5] (Bullet's fraction of velocity per s)"},
            {"friction", "ball and table friction: uniform in [0.2, 1.0]"},
            {"restitution", "ball restitution: uniform in [0, 0.3]"},
            {"motor_gain", "both velocity motors run at motor_gain x the commanded velocity, a drive calibration "
                           "the model does not know: log-uniform in [0.5, 3]; the option motor_gain=G (0 < G <= 100) "
                           "fixes it instead (0, the default: drawn), the draws above are the same either way"}};
  }
  std::map<std::string, double> default_options() const override { return {{"motor_gain", 0}}; }
  std::vector<RouteClass> route_classes() const override {
    return {{"paper", "the paper's route s0 s12 s23 s34 sF"}};
  }
  FamilyInstance Generate(int index, Split split, const std::map<std::string, double>& options) const override {
    family_detail::CheckIndex(index, name());
    auto all = default_options();
    for (const auto& [k, v] : options) {
      if (!all.count(k)) throw std::invalid_argument("physics2dof: unknown option '" + k + "' (motor_gain)");
      all[k] = v;
    }
    const double fixed_gain = all["motor_gain"];
    if (!(fixed_gain == 0 || (fixed_gain > 0 && fixed_gain <= 100)))
      throw std::invalid_argument("physics2dof: option motor_gain = " + std::to_string(fixed_gain) +
                                  " is not 0 (drawn) or in (0, 100]");
    Draw draw(InstanceSeed(name(), split, index));
    const double mass = draw.LogUniform(0.05, 3.0), force = draw.LogUniform(5, 500);
    const double damping = draw.Uniform(0, 0.5), friction = draw.Uniform(0.2, 1.0), restitution = draw.Uniform(0, 0.3);
    const double drawn_gain = draw.LogUniform(0.5, 3.0);  // drawn last: the others do not depend on the option
    const double gain = fixed_gain > 0 ? fixed_gain : drawn_gain;
    FamilyInstance out;
    out.spec = BaseSpec("paper_arm2dof");
    auto& w = out.spec.world;
    auto& ball = w.bodies[BodyIndex(out.spec, "ball")];
    ball.mass = mass;
    ball.friction = friction;
    ball.restitution = restitution;
    w.table_friction = friction;
    for (const char* joint : {"base_yaw", "reach"}) {
      auto& j = w.joints[JointIndex(out.spec, joint)];
      j.motor.max_force = force;
      j.motor.gain = gain;
      j.damping = damping;
    }
    std::ostringstream stem;
    stem << name();
    if (fixed_gain > 0) stem << "_gain" << fixed_gain;
    family_detail::Identify(out, name(), split, index, "paper", stem.str());
    out.drawn = {{"ball_mass", mass}, {"max_force", force}, {"joint_damping", damping}, {"friction", friction},
                 {"restitution", restitution}, {"motor_gain", gain}};
    std::ostringstream d;
    d << "physics2dof " << ToString(split) << " instance " << index << ": ball " << mass << " kg, motors " << force
      << ", joint damping " << damping << ", friction " << friction << ", restitution " << restitution;
    d << ", motor gain " << gain << " (unknown to the model)";
    out.spec.description = d.str();
    return out;
  }
};

// The relocation tasks with drives that have a dead band the model does not know: a
// velocity command c moves a joint at (|c| - d) sign c, and not at all while
// |c| <= d. Feedback from the model asks ever smaller speeds near a subgoal and stops
// short of it once they fall inside the band; a gain cannot express that (the loss is
// an offset, not a factor).
class Deadband2dof final : public Family {
 public:
  std::string name() const override { return "deadband2dof"; }
  std::string description() const override {
    return "relocate2dof (its distributions, its own stream) with a dead band on each velocity drive, which the "
           "automaton does not know: its flows say l' = u1, phi' = u2, the Bullet world moves a joint at "
           "(|u| - d) sign u and not at all while |u| <= d (d drawn per drive). The model's own feedback stalls short "
           "of each subgoal where the speed it asks falls inside the band; what the drive must be asked there has to "
           "be learned. Feasible in the model as relocate2dof is (the bound 1 keeps at least 0.8 beyond the band).";
  }
  std::vector<FamilyParameter> parameters() const override {
    return {{"r0, r1, a0, a1, l0", "ball start and goal, arm start: relocate2dof's distributions and classes"},
            {"d_reach", "the reach drive's dead band: uniform in [0.05, 0.2] m/s (the bound: 1 m/s)"},
            {"d_yaw", "the base drive's dead band: uniform in [0.05, 0.2] rad/s (the bound: 1 rad/s)"}};
  }
  std::vector<RouteClass> route_classes() const override { return kRelocateRoutes; }
  FamilyInstance Generate(int index, Split split, const std::map<std::string, double>& options) const override {
    family_detail::CheckIndex(index, name());
    if (!options.empty()) throw std::invalid_argument("deadband2dof takes no options");
    Draw draw(InstanceSeed(name(), split, index));
    const int cls = index % 3;
    const Placement p = DrawPlacement(draw, cls);
    const double d_reach = draw.Uniform(0.05, 0.2), d_yaw = draw.Uniform(0.05, 0.2);
    FamilyInstance out;
    out.spec = BaseSpec("paper_arm2dof");
    Place(out.spec, p);
    if (out.spec.world.present) {
      out.spec.world.joints[JointIndex(out.spec, "reach")].motor.deadband = d_reach;
      out.spec.world.joints[JointIndex(out.spec, "base_yaw")].motor.deadband = d_yaw;
    }
    family_detail::Identify(out, name(), split, index, kRelocateRoutes[cls].name, name());
    out.drawn = {{"l0", p.l0}, {"r0", p.r0}, {"a0", p.a0}, {"r1", p.r1}, {"a1", p.a1}, {"d_reach", d_reach},
                 {"d_yaw", d_yaw}};
    std::ostringstream d;
    d << "deadband2dof " << ToString(split) << " instance " << index << " (" << out.route_class << "): ball from ("
      << p.r0 << " m, " << p.a0 << " rad) to (" << p.r1 << " m, " << p.a1 << " rad), arm from " << p.l0
      << " m, drive dead bands " << d_reach << " m/s and " << d_yaw << " rad/s (not in the model)";
    out.spec.description = d.str();
    return out;
  }
};

}  // namespace

std::unique_ptr<Family> MakeRelocate2dof() { return std::make_unique<Relocate2dof>(); }
std::unique_ptr<Family> MakePhysics2dof() { return std::make_unique<Physics2dof>(); }
std::unique_ptr<Family> MakeDeadband2dof() { return std::make_unique<Deadband2dof>(); }

}  // namespace anticipate::scenes
