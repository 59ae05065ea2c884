// A torque-driven turntable arm on a tilted table (scenes/tilted1dof.yaml): the model
// knows the inertias and nothing of gravity, so every pose but the downhill one needs
// a holding torque it does not predict.
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "scenes/family_generators.h"

namespace anticipate::scenes {

using family_detail::BaseSpec;
using family_detail::Draw;
using family_detail::VariableIndex;
using sim::Vector;

namespace {

class Tilted1dof final : public Family {
 public:
  std::string name() const override { return "tilted1dof"; }
  std::string description() const override {
    return "A torque-driven turntable arm (scenes/tilted1dof.yaml) grabs a block under its tip at p0, carries it to "
           "p1, releases it and holds still there, on a table tilted by alpha towards psi. The automaton's flows are "
           "w' = u / I with the inertias exact (block mass included) and no gravity: the world adds the torque "
           "-(m_arm L/2 + m_b r) g sin(alpha) sin(phi - psi), which feedback from the model leaves as a steady error at "
           "every guard and at rest, and which is a function of the state, not a gain. Feasibility is decided by the "
           "model (|u| <= 1 N m against at most 0.4 N m of gravity torque).";
  }
  std::vector<FamilyParameter> parameters() const override {
    return {{"alpha", "the table's tilt: uniform in [2, 5] degrees"},
            {"psi", "the downhill direction (azimuth): uniform in [-pi, pi] rad"},
            {"m_b", "block mass: uniform in [0.2, 0.6] kg (in the model's inertia)"},
            {"p0, p1", "block start and goal angle: uniform in [-2, 2] rad, |p1 - p0| >= 0.3 rad (rejection)"},
            {"forward", "p1 > p0"},
            {"backward", "p1 < p0"}};
  }
  std::vector<RouteClass> route_classes() const override {
    return {{"forward", "grab, turn forward, release, hold (s0 s12 s21 sF)"},
            {"backward", "grab, turn backward, release, hold (s0 s12 s21 sF)"}};
  }
  FamilyInstance Generate(int index, Split split, const std::map<std::string, double>& options) const override {
    family_detail::CheckIndex(index, name());
    if (!options.empty()) throw std::invalid_argument("tilted1dof takes no options");
    Draw draw(InstanceSeed(name(), split, index));
    const bool forward = index % 2 == 0;
    const double alpha = draw.Uniform(2.0, 5.0) * std::numbers::pi / 180.0;
    const double psi = draw.Uniform(-std::numbers::pi, std::numbers::pi);
    const double m_b = draw.Uniform(0.2, 0.6);
    double p0 = 0, p1 = 0;
    do {
      p0 = draw.Uniform(-2.0, 2.0);
      p1 = draw.Uniform(-2.0, 2.0);
    } while (std::abs(p1 - p0) < 0.3 || (p1 > p0) != forward);
    FamilyInstance out;
    out.spec = BaseSpec("tilted1dof");
    SceneSpec& s = out.spec;
    auto& ha = s.automaton;
    const int phi = VariableIndex(s, "phi"), w = VariableIndex(s, "w"), phi_b = VariableIndex(s, "phi_B");
    const int z1 = family_detail::LocationIndex(s, "z1"), z2 = family_detail::LocationIndex(s, "z2");
    auto& block = s.world.bodies[family_detail::BodyIndex(s, "block")];
    // The model's inertia with the block (a cube of side s at radius r): the bar's, as
    // the base file gives it, and the drawn block's.
    const double r = std::hypot(block.position.x(), block.position.y()), side = block.size.x();
    const double i_arm = 1.0 / ha.locations[z1].B(w, 0);
    ha.locations[z2].B(w, 0) = 1.0 / (i_arm + m_b * r * r + m_b * side * side / 6.0);
    for (auto& t : ha.transitions) {
      if (t.from == z1 && t.to == z2) family_detail::Recentre(t.guard_constraints, phi, p0);
      if (t.from == z2 && t.to == z1) family_detail::Recentre(t.guard_constraints, phi, p1);
    }
    ha.task.initial_state = Vector::Zero(3);
    ha.task.initial_state[phi_b] = p0;
    Vector centre = Vector::Zero(3), tol(3);
    centre[phi] = p1;
    centre[phi_b] = p1;
    tol << 0.02, 0.05, 0.02;  // the base scene's final tolerances (phi, w, phi_B)
    family_detail::SetFinal(s, centre, tol);
    block.mass = m_b;
    block.position.x() = r * std::cos(p0);
    block.position.y() = r * std::sin(p0);
    block.yaw = p0;
    const double g = s.world.gravity.norm();
    s.world.gravity = sim::Vector3(g * std::sin(alpha) * std::cos(psi), g * std::sin(alpha) * std::sin(psi),
                                   -g * std::cos(alpha));
    family_detail::Identify(out, name(), split, index, forward ? "forward" : "backward", name());
    out.drawn = {{"alpha", alpha}, {"psi", psi}, {"m_b", m_b}, {"p0", p0}, {"p1", p1}};
    std::ostringstream d;
    d << "tilted1dof " << ToString(split) << " instance " << index << " (" << out.route_class << "): block "
      << m_b << " kg from " << p0 << " rad to " << p1 << " rad, table tilted " << alpha * 180 / std::numbers::pi
      << " degrees towards " << psi << " rad (not in the model)";
    s.description = d.str();
    return out;
  }
};

}  // namespace

std::unique_ptr<Family> MakeTilted1dof() { return std::make_unique<Tilted1dof>(); }

}  // namespace anticipate::scenes
