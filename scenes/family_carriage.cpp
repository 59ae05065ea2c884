// The paper's 1-DOF carriage (Sec. 2.4) with other masses and ball positions, and the
// chain of locations (scenes/chain.h) as a family with a size option.
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "scenes/chain.h"
#include "scenes/embedded_scenes.h"
#include "scenes/family_generators.h"
#include "scenes/scene_loader.h"

namespace anticipate::scenes {

using family_detail::BaseSpec;
using family_detail::Draw;
using family_detail::VariableIndex;
using sim::Vector;

namespace {

// The carriage's draws, shared by carriage1dof and friction1dof (whose stream goes
// on to draw the joint's friction): masses, ball start and goal by route class.
struct CarriageDraw {
  double m_a = 0, m_b = 0, p0 = 0, p1 = 0;
  bool forward = true;
};

CarriageDraw DrawCarriage(Draw& draw, int index) {
  CarriageDraw c;
  c.forward = index % 2 == 0;
  c.m_a = draw.Uniform(0.5, 3.0);
  c.m_b = draw.Uniform(0.2, 2.0);
  do {
    c.p0 = draw.Uniform(0.1, 0.9);
    c.p1 = draw.Uniform(0.1, 0.9);
  } while (std::abs(c.p1 - c.p0) < 0.15 || (c.p1 > c.p0) != c.forward);
  return c;
}

// The paper's 1-DOF scene with the drawn masses, ball start and goal.
FamilyInstance CarriageInstance(const CarriageDraw& c, const std::string& family, Split split, int index) {
  FamilyInstance out;
  out.spec = BaseSpec("paper_arm1dof");
  SceneSpec& s = out.spec;
  auto& ha = s.automaton;
  const int x = VariableIndex(s, "x"), v = VariableIndex(s, "v"), xb = VariableIndex(s, "x_B");
  const int z1 = family_detail::LocationIndex(s, "z1"), z2 = family_detail::LocationIndex(s, "z2");
  ha.locations[z1].B(v, 0) = 1.0 / c.m_a;
  ha.locations[z2].B(v, 0) = 1.0 / (c.m_a + c.m_b);
  for (auto& t : ha.transitions) {
    if (t.from == z1 && t.to == z2) family_detail::Recentre(t.guard_constraints, x, c.p0);
    if (t.from == z2 && t.to == z1) family_detail::Recentre(t.guard_constraints, x, c.p1);
  }
  ha.task.initial_state = Vector::Zero(3);
  ha.task.initial_state[xb] = c.p0;
  Vector centre = Vector::Zero(3), tol(3);
  centre[x] = c.p1;
  centre[xb] = c.p1;
  tol << 0.02, 0.05, 0.02;  // the paper scene's final tolerances (x, v, x_B)
  family_detail::SetFinal(s, centre, tol);
  if (s.world.present) {
    s.world.bodies[family_detail::BodyIndex(s, "carriage")].mass = c.m_a;
    auto& ball = s.world.bodies[family_detail::BodyIndex(s, "ball")];
    ball.mass = c.m_b;
    ball.position.x() = c.p0;
  }
  family_detail::Identify(out, family, split, index, c.forward ? "forward" : "backward", family);
  out.drawn = {{"m_a", c.m_a}, {"m_b", c.m_b}, {"p0", c.p0}, {"p1", c.p1}};
  return out;
}

const std::vector<FamilyParameter> kCarriageParameters = {
    {"m_a", "carriage mass: uniform in [0.5, 3] kg"},
    {"m_b", "ball mass: uniform in [0.2, 2] kg"},
    {"p0, p1", "ball start and goal: uniform in [0.1, 0.9] m, |p0 - p1| >= 0.15 m (rejection)"},
    {"forward", "p1 > p0"},
    {"backward", "p1 < p0"}};

const std::vector<RouteClass> kCarriageRoutes = {
    {"forward", "grab, carry forward, release, rest (s0 s12 s21 sF)"},
    {"backward", "grab, carry backward, release, rest (s0 s12 s21 sF)"}};

class Carriage1dof final : public Family {
 public:
  std::string name() const override { return "carriage1dof"; }
  std::string description() const override {
    return "The paper's 1-DOF carriage (scenes/paper_arm1dof.yaml): a force |u| <= 1 N pushes a carriage of mass m_a "
           "from rest at x = 0 to the ball (mass m_b) at p0, carries it to p1, releases it there and comes to rest. "
           "The flows' gains 1/m_a and 1/(m_a + m_b) and the world's masses follow the draw. Classes by index (k mod "
           "2). Feasibility is decided per instance by the sequence LP on the model (the input bound against the "
           "distance and the 10 s a subtask may take).";
  }
  std::vector<FamilyParameter> parameters() const override { return kCarriageParameters; }
  std::vector<RouteClass> route_classes() const override { return kCarriageRoutes; }
  FamilyInstance Generate(int index, Split split, const std::map<std::string, double>& options) const override {
    family_detail::CheckIndex(index, name());
    if (!options.empty()) throw std::invalid_argument("carriage1dof takes no options");
    Draw draw(InstanceSeed(name(), split, index));
    const CarriageDraw c = DrawCarriage(draw, index);
    FamilyInstance out = CarriageInstance(c, name(), split, index);
    std::ostringstream d;
    d << "carriage1dof " << ToString(split) << " instance " << index << " (" << out.route_class << "): m_a " << c.m_a
      << " kg, m_b " << c.m_b << " kg, ball from " << c.p0 << " m to " << c.p1 << " m";
    out.spec.description = d.str();
    return out;
  }
};

// The carriage on a rail with Coulomb friction and stiction the model does not know:
// the model says x'' = u/m, the physics x'' = (u - F_c sign v)/m while moving and no
// motion while |u| <= F_c. A gain cannot express that (the loss is an offset, not a
// factor), so feedback from the model stalls short of every guard.
class Friction1dof final : public Family {
 public:
  std::string name() const override { return "friction1dof"; }
  std::string description() const override {
    return "carriage1dof (its distributions, its own stream) on a rail with Coulomb friction F_c on the carriage's joint, which the "
           "automaton does not know: its flows say x'' = u/m, the Bullet world moves the carriage only while |u| > F_c "
           "and then by (u - F_c sign v)/m. The model's own feedback stalls short of each guard where the force it asks "
           "falls below F_c; what the drive must add there has to be learned. Feasibility is decided by the model, "
           "as for every family (the drive of 1 N keeps at least 0.6 N beyond the friction).";
  }
  std::vector<FamilyParameter> parameters() const override {
    std::vector<FamilyParameter> p = kCarriageParameters;
    p.insert(p.begin() + 3, {"F_c", "the slide joint's Coulomb friction: uniform in [0.1, 0.4] N (the drive: |u| <= 1 N)"});
    return p;
  }
  std::vector<RouteClass> route_classes() const override { return kCarriageRoutes; }
  FamilyInstance Generate(int index, Split split, const std::map<std::string, double>& options) const override {
    family_detail::CheckIndex(index, name());
    if (!options.empty()) throw std::invalid_argument("friction1dof takes no options");
    Draw draw(InstanceSeed(name(), split, index));
    const CarriageDraw c = DrawCarriage(draw, index);
    const double friction = draw.Uniform(0.1, 0.4);
    FamilyInstance out = CarriageInstance(c, name(), split, index);
    if (out.spec.world.present) out.spec.world.joints[family_detail::JointIndex(out.spec, "slide")].friction = friction;
    out.drawn.push_back({"F_c", friction});
    std::ostringstream d;
    d << "friction1dof " << ToString(split) << " instance " << index << " (" << out.route_class << "): m_a " << c.m_a
      << " kg, m_b " << c.m_b << " kg, ball from " << c.p0 << " m to " << c.p1 << " m, rail friction " << friction
      << " N (not in the model)";
    out.spec.description = d.str();
    return out;
  }
};

class ChainFamily final : public Family {
 public:
  std::string name() const override { return "chain"; }
  std::string description() const override {
    return "A chain of `size` locations z1 ... zn along one axis (scenes/chain.h): the guard of z_i -> z_{i+1} sits "
           "near x = i and the task runs from x = 0 in z1 to near x = n - 0.5 in zn. Its SGA is a chain, so cost grows "
           "with the size alone. Always feasible in the model.";
  }
  std::vector<FamilyParameter> parameters() const override {
    return {{"size", "option, default 8: number of locations, 2..1000"},
            {"guard shift", "each guard at x = i + uniform in [-0.3, 0.3]"},
            {"goal", "x = n - 0.5 + uniform in [-0.2, 0.2]"}};
  }
  std::vector<RouteClass> route_classes() const override { return {{"chain", "s0 s12 s23 ... sF"}}; }
  std::map<std::string, double> default_options() const override { return {{"size", 8}}; }
  FamilyInstance Generate(int index, Split split, const std::map<std::string, double>& options) const override {
    family_detail::CheckIndex(index, name());
    auto all = default_options();
    for (const auto& [k, v] : options) {
      if (!all.count(k)) throw std::invalid_argument("chain: unknown option '" + k + "' (size)");
      all[k] = v;
    }
    const double size = all["size"];
    if (!(size >= 2 && size <= 1000) || size != std::floor(size))
      throw std::invalid_argument("chain: option size = " + std::to_string(size) + " is not an integer in 2..1000");
    const int n = static_cast<int>(size);
    Draw draw(InstanceSeed(name(), split, index));
    FamilyInstance out;
    out.spec = ChainSceneSpec(n);
    auto& ha = out.spec.automaton;
    for (auto& t : ha.transitions) {
      auto& c = t.guard_constraints.at(0);
      const double shift = draw.Uniform(-0.3, 0.3);
      c.lo += shift;
      c.hi += shift;
    }
    const double goal = n - 0.5 + draw.Uniform(-0.2, 0.2);
    Vector centre = Vector::Constant(1, goal), tol = Vector::Constant(1, 0.01);
    family_detail::SetFinal(out.spec, centre, tol);
    family_detail::Identify(out, name(), split, index, "chain", name() + std::to_string(n));
    out.drawn = {{"size", size}, {"goal", goal}};
    out.spec.description = "chain family, " + std::to_string(n) + " locations, " + ToString(split) + " instance " +
                           std::to_string(index);
    return out;
  }
};

}  // namespace

std::unique_ptr<Family> MakeCarriage1dof() { return std::make_unique<Carriage1dof>(); }
std::unique_ptr<Family> MakeFriction1dof() { return std::make_unique<Friction1dof>(); }
std::unique_ptr<Family> MakeChainFamily() { return std::make_unique<ChainFamily>(); }

namespace family_detail {

double Draw::LogUniform(double lo, double hi) { return std::exp(Uniform(std::log(lo), std::log(hi))); }

SceneSpec BaseSpec(const std::string& name) {
  return LoadSceneSpecFromString(EmbeddedSceneText(name), "scenes/" + name + ".yaml");
}

namespace {
template <class List>
int IndexByName(const List& list, const std::string& name, const char* what) {
  for (std::size_t i = 0; i < list.size(); ++i)
    if (list[i].name == name) return static_cast<int>(i);
  throw std::logic_error(std::string("family base scene has no ") + what + " '" + name + "'");
}
}  // namespace

int VariableIndex(const SceneSpec& s, const std::string& name) { return IndexByName(s.automaton.variables, name, "variable"); }
int BodyIndex(const SceneSpec& s, const std::string& name) { return IndexByName(s.world.bodies, name, "body"); }
int JointIndex(const SceneSpec& s, const std::string& name) { return IndexByName(s.world.joints, name, "joint"); }
int LocationIndex(const SceneSpec& s, const std::string& name) { return IndexByName(s.automaton.locations, name, "location"); }

void SetFinal(SceneSpec& spec, const Vector& centre, const Vector& tolerance) {
  spec.automaton.task.final_set.lo = centre - tolerance;
  spec.automaton.task.final_set.hi = centre + tolerance;
}

void Identify(FamilyInstance& out, const std::string& family, Split split, int index, const std::string& route_class,
              const std::string& stem) {
  out.family = family;
  out.split = split;
  out.index = index;
  out.route_class = route_class;
  out.spec.name = stem + "_" + ToString(split) + "_" + std::to_string(index);
  out.spec.automaton.name = out.spec.name;
}

void Recentre(std::vector<sim::LinearConstraint>& constraints, int d, double centre) {
  for (auto& c : constraints) {
    bool only_d = c.a[d] != 0.0;
    for (int k = 0; k < c.a.size(); ++k)
      if (k != d && c.a[k] != 0.0) only_d = false;
    if (!only_d) continue;
    const double half = 0.5 * (c.hi - c.lo) / std::abs(c.a[d]);
    c.lo = c.a[d] * centre - half * std::abs(c.a[d]);
    c.hi = c.a[d] * centre + half * std::abs(c.a[d]);
    return;
  }
  throw std::logic_error("family base scene: a guard has no constraint on variable " + std::to_string(d) + " alone");
}

void CheckIndex(int index, const std::string& family) {
  if (index < 0) throw std::invalid_argument(family + ": instance index must be >= 0, got " + std::to_string(index));
}

}  // namespace family_detail
}  // namespace anticipate::scenes
