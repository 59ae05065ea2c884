// The 2-DOF arm with a lift and a wall across its axis (scenes/arm3dof.yaml): the ball
// moved on the table, inside or outside the wall, so that some routes must lift it
// over the wall and others need no lift.
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "scenes/family_generators.h"

namespace anticipate::scenes {

using family_detail::BaseSpec;
using family_detail::BodyIndex;
using family_detail::Draw;
using sim::Vector;

namespace {

// The ball's radius bands on either side of the wall: the scene's lin_in/lin_out
// bounds (0.77, 0.93 m) less a margin, so a grasp or release is never at a band face.
constexpr double kInnerLo = 0.55, kInnerHi = 0.72, kOuterLo = 0.98, kOuterHi = 1.15;
constexpr double kTableHeight = 0.035;  // the resting ball's centre (its radius)

struct Placement {
  double l0, r0, a0, r1, a1;
};

// Start in free_lin with the arm at (l0, 0, 0); end in free_rot with the ball at
// (r1, a1) on the table, released, and the arm back at angle 0 at radius r1 and table
// height (where it let go: free_rot changes neither).
void Place(SceneSpec& spec, const Placement& p) {
  auto& task = spec.automaton.task;
  task.initial_state = Vector(6);
  task.initial_state << p.l0, 0, 0, p.r0, p.a0, kTableHeight;
  Vector centre(6), tol(6);
  centre << p.r1, 0, 0, p.r1, p.a1, kTableHeight;
  tol << 0.01, 0.02, 0.01, 0.01, 0.02, 0.01;  // the base scene's final tolerances
  family_detail::SetFinal(spec, centre, tol);
  if (spec.world.present) {
    auto& ball = spec.world.bodies[BodyIndex(spec, "ball")];
    ball.position = sim::Vector3(p.r0 * std::cos(p.a0), p.r0 * std::sin(p.a0), kTableHeight);
  }
}

class Arm3dof final : public Family {
 public:
  std::string name() const override { return "arm3dof"; }
  std::string description() const override {
    return "The 2-DOF arm with a vertical lift (scenes/arm3dof.yaml: x = (l, phi, h, l_B, phi_B, h_B), ten "
           "locations, 24 transitions) and a wall across the arm's axis phi = 0 at 0.83-0.87 m, 0.12 m high. The "
           "carried ball may be in the wall's band only lifted over it (location lin_high, entered at h >= 0.15); every "
           "other with-ball motion is inside (l <= 0.77) or outside (l >= 0.93). The ball moves from a random "
           "start to a random goal, each inside or outside the wall, and the arm returns to angle 0. Classes are "
           "stratified by instance index (k mod 4), so every class occurs in both splits. Every instance is "
           "feasible in the model by construction (start and goal off the axis and outside the wall's band, one "
           "of the class routes realises it); the model check says so per instance, and no route that crosses "
           "the wall without lin_high is feasible.";
  }
  std::vector<FamilyParameter> parameters() const override {
    return {{"r0, r1", "ball start and goal radius: uniform in [0.55, 0.72] m (inside the wall) or [0.98, 1.15] m "
                       "(outside), by class"},
            {"a0, a1", "ball start and goal angle: uniform in [-2.5, 2.5] rad, |a0|, |a1| >= 0.3 rad"},
            {"separation", "same side: the goal at least 0.08 m (radius) or 0.3 rad (angle) from the start "
                           "(rejection)"},
            {"l0", "arm start radius: uniform in [0.5, 1.2] m, at angle 0 and table height"},
            {"wall", "fixed: a box 0.04 x 0.2 x 0.12 m centred at (0.85, 0) m"}};
  }
  std::vector<RouteClass> route_classes() const override {
    return {{"inside", "start and goal inside the wall, no lift: rotate, grab while rotating, rotate back to 0, "
                       "carry, rotate, release, return (s0 sfree_lin-free_rot sfree_rot-rot_in srot_in-lin_in "
                       "slin_in-rot_in srot_in-free_rot sF)"},
            {"outside", "start and goal outside the wall, no lift: as inside, through rot_out and lin_out"},
            {"lift_outward", "start inside, goal outside: grab while rotating, rotate back to 0, lift, carry over "
                             "the wall, lower, rotate, release, return (s0 sfree_lin-free_rot sfree_rot-rot_in "
                             "srot_in-lin_in slin_in-lift_in slift_in-lin_high slin_high-lift_out slift_out-lin_out "
                             "slin_out-rot_out srot_out-free_rot sF)"},
            {"lift_inward", "start outside, goal inside: the lift_outward route the other way round"}};
  }
  FamilyInstance Generate(int index, Split split, const std::map<std::string, double>& options) const override {
    family_detail::CheckIndex(index, name());
    if (!options.empty()) throw std::invalid_argument("arm3dof takes no options");
    Draw draw(InstanceSeed(name(), split, index));
    const int cls = index % 4;
    const bool start_in = cls == 0 || cls == 2, goal_in = cls == 0 || cls == 3;
    auto radius = [&](bool in) { return in ? draw.Uniform(kInnerLo, kInnerHi) : draw.Uniform(kOuterLo, kOuterHi); };
    // Off the axis, where the wall is: the ball is grabbed and released while rotating.
    auto angle = [&] {
      for (;;) {
        const double a = draw.Uniform(-2.5, 2.5);
        if (std::abs(a) >= 0.3) return a;
      }
    };
    Placement p{};
    p.l0 = draw.Uniform(0.5, 1.2);
    for (int attempt = 0;; ++attempt) {
      if (attempt > 10000) throw std::logic_error("arm3dof: no placement found");
      p.r0 = radius(start_in);
      p.a0 = angle();
      p.r1 = radius(goal_in);
      p.a1 = angle();
      if (start_in != goal_in || std::abs(p.r1 - p.r0) >= 0.08 || std::abs(p.a1 - p.a0) >= 0.3) break;
    }
    FamilyInstance out;
    out.spec = BaseSpec("arm3dof");
    Place(out.spec, p);
    family_detail::Identify(out, name(), split, index, route_classes()[cls].name, name());
    out.drawn = {{"l0", p.l0}, {"r0", p.r0}, {"a0", p.a0}, {"r1", p.r1}, {"a1", p.a1}};
    std::ostringstream d;
    d << "arm3dof " << ToString(split) << " instance " << index << " (" << out.route_class << "): ball from ("
      << p.r0 << " m, " << p.a0 << " rad) to (" << p.r1 << " m, " << p.a1 << " rad), arm from " << p.l0 << " m";
    out.spec.description = d.str();
    return out;
  }
};

}  // namespace

std::unique_ptr<Family> MakeArm3dof() { return std::make_unique<Arm3dof>(); }

}  // namespace anticipate::scenes
