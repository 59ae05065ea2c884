// two_balls2dof: two balls on the paper's 2-DOF arm (scenes/two_balls2dof.yaml), each
// to its own goal, one held at a time; in the "ordered" classes one ball's goal is the
// other's start, so the blocking ball must move first.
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

struct Polar {
  double r = 0, a = 0;
};

// Far enough apart that neither the goal is the start (as relocate2dof) nor the release
// guard's 0.1 margin binds: 0.15 m in radius or 0.3 rad in angle.
bool Apart(const Polar& p, const Polar& q) { return std::abs(p.r - q.r) >= 0.15 || std::abs(p.a - q.a) >= 0.3; }

struct Placement {
  double l0 = 0;
  Polar a0, a1, b0, b1;  // ball A and B, start and goal
};

enum Class { kRotateBoth, kCarryBoth, kBFirst, kAFirst, kClasses };

// Start in z1 with the arm at (l0, 0); end in z4 with both balls at their goals and
// the arm at angle 0, at any radius (it lets go of the last ball where that ball's
// goal is, which depends on the order).
void Place(SceneSpec& spec, const Placement& p) {
  auto& task = spec.automaton.task;
  task.initial_state = Vector(6);
  task.initial_state << p.l0, 0, p.a0.r, p.a0.a, p.b0.r, p.b0.a;
  Vector centre(6), tol(6);
  centre << 0.85, 0, p.a1.r, p.a1.a, p.b1.r, p.b1.a;
  tol << 0.35, 0.02, 0.01, 0.02, 0.01, 0.02;  // l: the whole reach [0.5, 1.2]
  family_detail::SetFinal(spec, centre, tol);
  if (spec.world.present) {
    for (const auto& [body, at] : {std::pair{"ball_a", p.a0}, std::pair{"ball_b", p.b0}}) {
      auto& ball = spec.world.bodies[BodyIndex(spec, body)];
      ball.position = sim::Vector3(at.r * std::cos(at.a), at.r * std::sin(at.a), ball.position.z());
    }
  }
}

Placement Sample(Draw& draw, int cls) {
  Placement p;
  p.l0 = draw.Uniform(0.5, 1.2);
  auto any = [&] { return Polar{draw.Uniform(0.6, 1.1), draw.Uniform(-2.5, 2.5)}; };
  // Off the arm's start axis: the scene has no grab or release there (z1/z2, z1/z5).
  auto off_axis = [](const Polar& q) { return std::abs(q.a) >= 0.3; };
  for (int attempt = 0;; ++attempt) {
    if (attempt > 100000) throw std::logic_error("two_balls2dof: no placement found");
    p.a0 = any();
    p.b0 = any();
    p.a1 = any();
    p.b1 = any();
    if (cls == kRotateBoth) p.a1.r = p.a0.r, p.b1.r = p.b0.r;
    if (cls == kBFirst) p.a1 = p.b0;  // A's goal is where B starts
    if (cls == kAFirst) p.b1 = p.a0;  // B's goal is where A starts
    bool ok = off_axis(p.a0) && off_axis(p.a1) && off_axis(p.b0) && off_axis(p.b1) && Apart(p.a0, p.a1) && Apart(p.b0, p.b1) && Apart(p.a0, p.b0) && Apart(p.a1, p.b1);
    // The blocking pairs: only the ordered class's own one may coincide, never both (a cycle).
    ok = ok && (cls == kBFirst || Apart(p.a1, p.b0)) && (cls == kAFirst || Apart(p.b1, p.a0));
    if (cls == kRotateBoth)
      ok = ok && std::abs(p.a1.a - p.a0.a) >= 0.3 && std::abs(p.b1.a - p.b0.a) >= 0.3;
    if (cls == kCarryBoth) ok = ok && std::abs(p.a1.r - p.a0.r) >= 0.15 && std::abs(p.b1.r - p.b0.r) >= 0.15;
    if (ok) return p;
  }
}

class TwoBalls2dof final : public Family {
 public:
  std::string name() const override { return "two_balls2dof"; }
  std::string description() const override {
    return "Two balls, A (red) and B (green), on the paper's 2-DOF arm (scenes/two_balls2dof.yaml): x = (l, phi, l_A, "
           "phi_A, l_B, phi_B); z1/z4 move free (linear/rotational), z2/z3 with A, z5/z6 with B, one ball held at a "
           "time; grabs and releases per ball as the paper's while rotating (43/34, 46/64; the on-axis 12/21 are left "
           "out, so no ball lies within 0.3 rad of angle 0), and a ball may be released only at least 0.1 (m or "
           "rad) from the other one (four parallel half-space transitions per release, SGA states s34_1 ... s34_4); "
           "the free switch z1 -> z4 is listed twice (s14_1, s14_2), once per ball, as a simple route uses a state "
           "once. "
           "Each ball goes to its own goal; the arm ends in z4 at angle 0 without a ball, at any radius. Classes are "
           "stratified by instance index (k mod 4). Feasible in the model by construction (starts and goals inside "
           "the invariant, pairwise apart except the one blocking pair of an ordered class, which has a route that "
           "moves the blocking ball first); the model check says so per instance. In the ordered classes no route "
           "that gives the blocked ball its final release before the blocking ball has moved is feasible. In Bullet "
           "the balls collide with the table only, so 'occupied' is the model's release guard.";
  }
  std::vector<FamilyParameter> parameters() const override {
    return {{"rA0, rA1, rB0, rB1", "ball start and goal radii: uniform in [0.6, 1.1] m"},
            {"aA0, aA1, aB0, aB1", "ball start and goal angles: uniform in [-2.5, 2.5] rad, |angle| >= 0.3 rad"},
            {"separation", "each goal apart from its start, the starts apart and the goals apart: at least 0.15 m "
                           "(radius) or 0.3 rad (angle), by rejection; a goal apart from the other ball's start too, "
                           "except the blocking pair of an ordered class"},
            {"l0", "arm start radius: uniform in [0.5, 1.2] m, at angle 0"},
            {"release_margin", "0.1 m or 0.1 rad between a released ball and the other (fixed, in the scene)"},
            {"rotate_both", "rA1 = rA0, rB1 = rB0, both angles change by >= 0.3 rad"},
            {"carry_both", "|rA1 - rA0| >= 0.15 m and |rB1 - rB0| >= 0.15 m"},
            {"b_first", "A's goal = B's start"},
            {"a_first", "B's goal = A's start"}};
  }
  std::vector<RouteClass> route_classes() const override {
    return {{"rotate_both", "both goals at their ball's radius: rotate to each ball, grab while rotating, rotate, "
                            "release, back to 0, adjust the radius, rotate to the other ball, ..., return (e.g. s0 s14_1 s43 s34_k "
                            "s41 s14_2 s46 s64_k sF, or B first)"},
            {"carry_both", "both balls to other radii: per ball rotate, grab, rotate back to 0, carry, rotate, "
                           "release (e.g. s0 s14_1 s43 s32 s23 s34_k s41 s14_2 s46 s65 s56 s64_k sF)"},
            {"b_first", "A's goal is occupied by B: B must be moved first (e.g. s0 s14_1 s46 ... s64_k s41 s14_2 "
                        "s43 ... s34_k sF); A first is infeasible"},
            {"a_first", "B's goal is occupied by A: A must be moved first (e.g. s0 s14_1 s43 ... s34_k s41 s14_2 "
                        "s46 ... s64_k sF); B first is infeasible"}};
  }
  FamilyInstance Generate(int index, Split split, const std::map<std::string, double>& options) const override {
    family_detail::CheckIndex(index, name());
    if (!options.empty()) throw std::invalid_argument("two_balls2dof takes no options");
    Draw draw(InstanceSeed(name(), split, index));
    const int cls = index % kClasses;
    const Placement p = Sample(draw, cls);
    FamilyInstance out;
    out.spec = BaseSpec("two_balls2dof");
    Place(out.spec, p);
    family_detail::Identify(out, name(), split, index, route_classes()[cls].name, name());
    out.drawn = {{"l0", p.l0},     {"rA0", p.a0.r}, {"aA0", p.a0.a}, {"rA1", p.a1.r}, {"aA1", p.a1.a},
                 {"rB0", p.b0.r}, {"aB0", p.b0.a}, {"rB1", p.b1.r}, {"aB1", p.b1.a}};
    std::ostringstream d;
    d << "two_balls2dof " << ToString(split) << " instance " << index << " (" << out.route_class << "): ball A from ("
      << p.a0.r << " m, " << p.a0.a << " rad) to (" << p.a1.r << " m, " << p.a1.a << " rad), ball B from (" << p.b0.r
      << " m, " << p.b0.a << " rad) to (" << p.b1.r << " m, " << p.b1.a << " rad), arm from " << p.l0 << " m";
    out.spec.description = d.str();
    return out;
  }
};

}  // namespace

std::unique_ptr<Family> MakeTwoBalls2dof() { return std::make_unique<TwoBalls2dof>(); }

}  // namespace anticipate::scenes
