#include "scenes/validate.h"

#include <cmath>
#include <sstream>

#include "learning/sequence_lp.h"
#include "scenes/message_text.h"
#include "sim/polytope.h"

namespace anticipate::scenes {

std::string Str(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

std::string Str(const sim::Vector& v) {
  std::ostringstream o;
  o << "(";
  for (int i = 0; i < v.size(); ++i) o << (i ? ", " : "") << v[i];
  o << ")";
  return o.str();
}

namespace {

using Issues = std::vector<ValidationIssue>;

bool SameGuard(const std::vector<sim::LinearConstraint>& a, const std::vector<sim::LinearConstraint>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].a != b[i].a || a[i].lo != b[i].lo || a[i].hi != b[i].hi) return false;
  return true;
}

std::string At(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }
bool Positive(double v) { return std::isfinite(v) && v > 0; }
// lo <= v <= hi, false for NaN.
bool Within(double v, double lo, double hi) { return v >= lo && v <= hi; }
std::string Range(double lo, double hi) { return "in [" + Str(lo) + ", " + Str(hi) + "]"; }
template <class M>
bool AllWithin(const M& m, double limit) { return m.allFinite() && (m.array().abs() <= limit).all(); }
bool Huge(double v) { return std::isfinite(v) && std::abs(v) > SceneLimits::kMagnitude; }
template <class M>
bool AnyHuge(const M& m) { return m.allFinite() && (m.array().abs() > SceneLimits::kMagnitude).any(); }
std::string TooLarge() { return "magnitude larger than the limit of " + Str(SceneLimits::kMagnitude); }
// A count over its limit: one issue, and the caller skips the per-item checks (some
// are quadratic in the count).
bool TooMany(std::size_t count, std::size_t limit, const char* what, const std::string& path, Issues& out) {
  if (count <= limit) return false;
  out.push_back({path, std::to_string(count) + " " + what + ", more than the " + std::to_string(limit) + " allowed"});
  return true;
}
bool InRange(int index, std::size_t size) { return index >= 0 && static_cast<std::size_t>(index) < size; }
std::string UnknownIndex(const char* what, int index, std::size_t size) {
  return std::string("unknown ") + what + " index " + std::to_string(index) + " (there are " + std::to_string(size) + ")";
}

// lo <= a.x <= hi over n variables.
void CheckConstraint(const sim::LinearConstraint& c, long n, const std::string& path, Issues& out) {
  if (c.a.size() != n) {
    out.push_back({path, "expected " + std::to_string(n) + " coefficients (one per variable), got " + std::to_string(c.a.size())});
    return;
  }
  if (!c.a.allFinite()) out.push_back({path + ".terms", "coefficients must be finite numbers"});
  else if (c.a.isZero()) out.push_back({path + ".terms", "all coefficients are zero"});
  else if (AnyHuge(c.a)) out.push_back({path + ".terms", "a coefficient has a " + TooLarge()});
  if (std::isnan(c.lo) || std::isnan(c.hi)) out.push_back({path, "bounds must be numbers"});
  else if (Huge(c.lo) || Huge(c.hi))
    out.push_back({path, "bounds lo = " + Str(c.lo) + ", hi = " + Str(c.hi) + ": " + TooLarge()});
  else if (std::isinf(c.lo) && std::isinf(c.hi) && c.lo < c.hi) out.push_back({path, "give 'lo', 'hi' or 'equals'"});
  else if (c.lo > c.hi) out.push_back({path, "inverted bounds lo = " + Str(c.lo) + " > hi = " + Str(c.hi)});
  else if (c.lo == c.hi) out.push_back({path, "empty bounds lo = hi = " + Str(c.lo) + "; use 'equals' with a 'tolerance'"});
}

void CheckVariables(const sim::HybridAutomaton& ha, Issues& out) {
  if (TooMany(ha.variables.size(), SceneLimits::kVariables, "variables", "variables", out)) return;
  for (std::size_t i = 0; i < ha.variables.size(); ++i) {
    const sim::StateVariable& v = ha.variables[i];
    // 0 means "the learner's reach_tolerance"; the YAML layer rejects an explicit 0.
    if (!(v.reach_tolerance == 0 || Within(v.reach_tolerance, SceneLimits::kToleranceMin, SceneLimits::kMagnitude)))
      out.push_back({At("variables", i) + ".reach_tolerance",
                     "must be " + Range(SceneLimits::kToleranceMin, SceneLimits::kMagnitude) + ", got " + Str(v.reach_tolerance)});
    for (std::size_t j = 0; j < i; ++j)
      if (ha.variables[j].name == v.name) {
        out.push_back({At("variables", i) + ".name", "duplicate variable '" + v.name + "'"});
        break;
      }
  }
  if (ha.variables.empty()) out.push_back({"variables", "at least one state variable is needed"});
}

void CheckInputs(const sim::HybridAutomaton& ha, Issues& out) {
  if (TooMany(ha.inputs.size(), SceneLimits::kInputs, "inputs", "inputs", out)) return;
  for (std::size_t i = 0; i < ha.inputs.size(); ++i) {
    const sim::Input& u = ha.inputs[i];
    if (!Positive(u.max)) out.push_back({At("inputs", i) + ".max", "input bound must be > 0, got " + Str(u.max)});
    else if (Huge(u.max)) out.push_back({At("inputs", i) + ".max", "input bound " + Str(u.max) + ": " + TooLarge()});
    else if (u.max < SceneLimits::kInputMin)
      out.push_back({At("inputs", i) + ".max", "input bound " + Str(u.max) + " is below the limit of " +
                                                   Str(SceneLimits::kInputMin)});
    bool duplicate = ha.FindVariable(u.name) >= 0;
    for (std::size_t j = 0; j < i; ++j) duplicate = duplicate || ha.inputs[j].name == u.name;
    if (duplicate) out.push_back({At("inputs", i) + ".name", "duplicate name '" + u.name + "'"});
  }
  if (ha.inputs.empty()) out.push_back({"inputs", "at least one input is needed"});
}

void CheckLocations(const sim::HybridAutomaton& ha, Issues& out) {
  const long n = ha.StateDimension(), m = ha.InputDimension();
  if (TooMany(ha.locations.size(), SceneLimits::kLocations, "locations", "locations", out)) return;
  for (std::size_t i = 0; i < ha.locations.size(); ++i) {
    const sim::Location& z = ha.locations[i];
    const std::string path = At("locations", i);
    for (std::size_t j = 0; j < i; ++j)
      if (ha.locations[j].name == z.name) {
        out.push_back({path + ".name", "duplicate location '" + z.name + "'"});
        break;
      }
    if (z.A.rows() != n || z.A.cols() != n || z.B.rows() != n || z.B.cols() != m || z.c.size() != n)
      out.push_back({path + ".flow", "flow of location '" + z.name + "' has wrong dimensions"});
    else if (!z.A.allFinite() || !z.B.allFinite() || !z.c.allFinite())
      out.push_back({path + ".flow", "flow of location '" + z.name + "' has a coefficient that is not a finite number"});
    else if (AnyHuge(z.A) || AnyHuge(z.B) || AnyHuge(z.c))
      out.push_back({path + ".flow", "flow of location '" + z.name + "' has a coefficient with a " + TooLarge()});
    const Issues box = ValidateBox(z.invariant, ha.variables, path + ".invariant");
    out.insert(out.end(), box.begin(), box.end());
    if (TooMany(z.invariant_constraints.size(), SceneLimits::kConstraints, "constraints", path + ".constraints", out))
      continue;
    for (std::size_t j = 0; j < z.invariant_constraints.size(); ++j)
      CheckConstraint(z.invariant_constraints[j], n, At(path + ".constraints", j), out);
  }
  if (ha.locations.empty()) out.push_back({"locations", "at least one location is needed"});
}

void CheckTransitions(const sim::HybridAutomaton& ha, Issues& out) {
  const long n = ha.StateDimension();
  const std::size_t nz = ha.locations.size();
  if (TooMany(ha.transitions.size(), SceneLimits::kTransitions, "transitions", "transitions", out)) return;
  // The subgoal automaton has an edge per pair (transition into z, transition out of
  // z), so a hub location makes it quadratic in the transitions.
  std::vector<std::size_t> into(nz, 0), out_of(nz, 0);
  for (const sim::Transition& t : ha.transitions)
    if (InRange(t.from, nz) && InRange(t.to, nz)) ++out_of[t.from], ++into[t.to];
  std::size_t edges = 0;
  for (std::size_t z = 0; z < nz; ++z) edges += into[z] * out_of[z];
  if (edges > SceneLimits::kSubgoalEdges) {
    out.push_back({"transitions", "the subgoal automaton would have " + std::to_string(edges) + " edges, more than the " +
                                      std::to_string(SceneLimits::kSubgoalEdges) + " allowed"});
    return;
  }
  for (std::size_t i = 0; i < ha.transitions.size(); ++i) {
    const sim::Transition& t = ha.transitions[i];
    const std::string path = At("transitions", i);
    const std::size_t before = out.size();
    if (!InRange(t.from, nz)) out.push_back({path + ".from", UnknownIndex("location", t.from, nz)});
    if (!InRange(t.to, nz)) out.push_back({path + ".to", UnknownIndex("location", t.to, nz)});
    if (out.size() != before) continue;
    if (t.from == t.to) out.push_back({path, "a transition from '" + ha.locations[t.from].name + "' to itself"});
    // Parallel transitions with other guards are the convex pieces of one guard.
    for (std::size_t j = 0; j < i; ++j)
      if (ha.transitions[j].from == t.from && ha.transitions[j].to == t.to &&
          SameGuard(ha.transitions[j].guard_constraints, t.guard_constraints)) {
        out.push_back({path, "duplicate transition"});
        break;
      }
    if (TooMany(t.guard_constraints.size(), SceneLimits::kConstraints, "constraints", path + ".guard", out)) continue;
    for (std::size_t j = 0; j < t.guard_constraints.size(); ++j)
      CheckConstraint(t.guard_constraints[j], n, At(path + ".guard", j), out);
    if (t.reset.map.rows() != n || t.reset.map.cols() != n || t.reset.offset.size() != n)
      out.push_back({path + ".reset", "reset has wrong dimensions"});
    else if (!t.reset.map.allFinite() || !t.reset.offset.allFinite())
      out.push_back({path + ".reset", "reset has a coefficient that is not a finite number"});
    else if (AnyHuge(t.reset.map) || AnyHuge(t.reset.offset))
      out.push_back({path + ".reset", "reset has a coefficient with a " + TooLarge()});
    if (out.size() != before) continue;
    // The guard, within the source invariant, must not be empty.
    if (!learning::PointIn(ha.Guard(static_cast<int>(i))))
      out.push_back({path, "the guard is empty within the invariant of '" + ha.locations[t.from].name + "'"});
  }
}

void CheckTask(const sim::HybridAutomaton& ha, Issues& out) {
  const sim::Task& task = ha.task;
  const long n = ha.StateDimension();
  const std::size_t nz = ha.locations.size();
  if (!InRange(task.initial_location, nz)) {
    out.push_back({"task.initial.location", UnknownIndex("location", task.initial_location, nz)});
  } else if (task.initial_state.size() != n) {
    out.push_back({"task.initial.state", "expected " + std::to_string(n) + " values (one per variable), got " +
                                             std::to_string(task.initial_state.size())});
  } else {
    const sim::Location& z0 = ha.locations[task.initial_location];
    if (!task.initial_state.allFinite() || !z0.InvariantSet().Contains(task.initial_state, 1e-12))
      out.push_back({"task.initial.state", "initial state " + Str(task.initial_state) +
                                               " is outside the invariant of '" + z0.name + "'"});
  }
  if (!InRange(task.final_location, nz)) {
    out.push_back({"task.final.location", UnknownIndex("location", task.final_location, nz)});
    return;
  }
  const Issues box = ValidateBox(task.final_set, ha.variables, "task.final.box");
  out.insert(out.end(), box.begin(), box.end());
  if (!box.empty()) return;
  const sim::Location& zf = ha.locations[task.final_location];
  if (!zf.InvariantSet().Contains(task.final_set.Center(), 1e-12))
    out.push_back({"task.final", "final state " + Str(task.final_set.Center()) + " is outside the invariant of '" +
                                     zf.name + "'"});
}

void CheckColour(const sim::Vector3& c, const std::string& path, Issues& out) {
  if (!c.allFinite() || (c.array() < 0).any() || (c.array() > 1).any())
    out.push_back({path, "colour components must be in [0, 1]"});
}

void CheckWorld(const SceneSpec& spec, Issues& out) {
  const sim::WorldSpec& w = spec.world;
  const sim::HybridAutomaton& ha = spec.automaton;
  if (!w.present) return;
  if (TooMany(w.bodies.size(), SceneLimits::kBodies, "bodies", "world.bodies", out)) return;
  if (TooMany(w.joints.size(), SceneLimits::kJoints, "joints", "world.joints", out)) return;
  if (!Within(w.time_step, SceneLimits::kWorldTimeStepMin, SceneLimits::kWorldTimeStepMax))
    out.push_back({"world.time_step", "must be " + Range(SceneLimits::kWorldTimeStepMin, SceneLimits::kWorldTimeStepMax) +
                                          " s, got " + Str(w.time_step)});
  if (!AllWithin(w.gravity, SceneLimits::kGravityMax))
    out.push_back({"world.gravity", "each component must be within +-" + Str(SceneLimits::kGravityMax) + " m/s^2, got " +
                                        Str(sim::Vector(w.gravity))});
  if (!w.table_size.allFinite() || (w.table_size.array() < SceneLimits::kSizeMin).any() ||
      (w.table_size.array() > SceneLimits::kSizeMax).any())
    out.push_back({"world.table.size", "sizes must be " + Range(SceneLimits::kSizeMin, SceneLimits::kSizeMax) + " m, got " +
                                           Str(sim::Vector(w.table_size))});
  if (!Within(w.table_top, -SceneLimits::kWorldExtent, SceneLimits::kWorldExtent))
    out.push_back({"world.table.top", "must be " + Range(-SceneLimits::kWorldExtent, SceneLimits::kWorldExtent) +
                                          " m, got " + Str(w.table_top)});
  CheckColour(w.table_colour, "world.table.colour", out);
  if (!Within(w.table_friction, 0, SceneLimits::kFrictionMax))
    out.push_back({"world.table.friction", "must be " + Range(0, SceneLimits::kFrictionMax) + ", got " + Str(w.table_friction)});
  for (std::size_t i = 0; i < w.bodies.size(); ++i) {
    const sim::BodySpec& b = w.bodies[i];
    const std::string path = At("world.bodies", i);
    if (w.FindBody(b.name) != static_cast<int>(i)) out.push_back({path + ".name", "duplicate body '" + b.name + "'"});
    const int want = b.shape == sim::BodySpec::Shape::kBox ? 3 : b.shape == sim::BodySpec::Shape::kCylinder ? 2 : 1;
    for (int k = 0; k < want; ++k)
      if (!Within(b.size[k], SceneLimits::kSizeMin, SceneLimits::kSizeMax))
        out.push_back({At(path + ".size", k),
                       "must be " + Range(SceneLimits::kSizeMin, SceneLimits::kSizeMax) + " m, got " + Str(b.size[k])});
    if (!(b.mass == 0 || Within(b.mass, SceneLimits::kMassMin, SceneLimits::kMassMax)))
      out.push_back({path + ".mass", "mass must be 0 (static) or " + Range(SceneLimits::kMassMin, SceneLimits::kMassMax) +
                                         " kg, got " + Str(b.mass)});
    if (!b.position.allFinite() || !std::isfinite(b.yaw)) out.push_back({path, "position and yaw must be finite numbers"});
    else if (!AllWithin(b.position, SceneLimits::kWorldExtent))
      out.push_back({path + ".position", "each coordinate must be within +-" + Str(SceneLimits::kWorldExtent) + " m, got " +
                                             Str(sim::Vector(b.position))});
    else if (!Within(b.yaw, -SceneLimits::kYawMax, SceneLimits::kYawMax))
      out.push_back({path + ".yaw", "must be " + Range(-SceneLimits::kYawMax, SceneLimits::kYawMax) + " rad, got " + Str(b.yaw)});
    CheckColour(b.colour, path + ".colour", out);
    if (!Within(b.friction, 0, SceneLimits::kFrictionMax))
      out.push_back({path + ".friction", "must be " + Range(0, SceneLimits::kFrictionMax) + ", got " + Str(b.friction)});
    if (!(b.restitution >= 0 && b.restitution <= 1))
      out.push_back({path + ".restitution", "must be in [0, 1], got " + Str(b.restitution)});
  }
  for (std::size_t i = 0; i < w.joints.size(); ++i) {
    const sim::JointSpec& j = w.joints[i];
    const std::string path = At("world.joints", i);
    if (w.FindJoint(j.name) != static_cast<int>(i)) out.push_back({path + ".name", "duplicate joint '" + j.name + "'"});
    const std::size_t before = out.size();
    if (!InRange(j.parent, w.bodies.size())) out.push_back({path + ".parent", UnknownIndex("body", j.parent, w.bodies.size())});
    if (!InRange(j.child, w.bodies.size())) out.push_back({path + ".child", UnknownIndex("body", j.child, w.bodies.size())});
    if (out.size() == before) {
      if (j.parent == j.child) out.push_back({path, "a joint needs two different bodies"});
      for (std::size_t k = 0; k < i; ++k)
        if (w.joints[k].child == j.child) {
          out.push_back({path + ".child", "body '" + w.bodies[j.child].name + "' already has a joint"});
          break;
        }
      if (!(w.bodies[j.child].mass > 0)) out.push_back({path + ".child", "the child of a joint must have mass > 0"});
    }
    if (!j.anchor.allFinite()) out.push_back({path + ".anchor", "must be finite numbers"});
    else if (!AllWithin(j.anchor, SceneLimits::kWorldExtent))
      out.push_back({path + ".anchor", "each coordinate must be within +-" + Str(SceneLimits::kWorldExtent) + " m, got " +
                                           Str(sim::Vector(j.anchor))});
    if (!j.axis.allFinite() || j.axis.norm() < 1e-12) out.push_back({path + ".axis", "the axis must not be zero"});
    if (std::isnan(j.lower) || std::isnan(j.upper) || j.lower >= j.upper)
      out.push_back({path + ".limits", "inverted or empty limits [" + Str(j.lower) + ", " + Str(j.upper) + "]"});
    else if (!Within(j.lower, -SceneLimits::kJointLimitMax, SceneLimits::kJointLimitMax) ||
             !Within(j.upper, -SceneLimits::kJointLimitMax, SceneLimits::kJointLimitMax))
      out.push_back({path + ".limits", "limits [" + Str(j.lower) + ", " + Str(j.upper) + "] must be within +-" +
                                           Str(SceneLimits::kJointLimitMax)});
    if (!InRange(j.motor.input, ha.inputs.size()))
      out.push_back({path + ".motor.input", UnknownIndex("input", j.motor.input, ha.inputs.size())});
    if (!(j.motor.max_force > 0 && j.motor.max_force <= SceneLimits::kForceMax))
      out.push_back({path + ".motor.max_force",
                     "must be in (0, " + Str(SceneLimits::kForceMax) + "] N or N m, got " + Str(j.motor.max_force)});
    if (!(j.motor.gain > 0 && j.motor.gain <= 100))
      out.push_back({path + ".motor.gain", "must be in (0, 100], got " + Str(j.motor.gain)});
    else if (j.motor.gain != 1 && j.motor.mode != sim::MotorSpec::Mode::kVelocity)
      out.push_back({path + ".motor.gain", "applies to velocity motors only (this one is a force motor)"});
    if (InRange(j.motor.input, ha.inputs.size())) {
      const double bound = ha.inputs[j.motor.input].max;
      if (!(j.motor.deadband >= 0 && j.motor.deadband < bound))
        out.push_back({path + ".motor.deadband", "must be in [0, " + Str(bound) + ") (below the bound of input '" +
                                                     ha.inputs[j.motor.input].name + "'), got " + Str(j.motor.deadband)});
      else if (j.motor.deadband != 0 && j.motor.mode != sim::MotorSpec::Mode::kVelocity)
        out.push_back({path + ".motor.deadband", "applies to velocity motors only (this one is a force motor)"});
    }
    if (!(j.damping >= 0 && j.damping < 1)) out.push_back({path + ".damping", "must be in [0, 1), got " + Str(j.damping)});
    if (!(j.friction >= 0 && j.friction <= SceneLimits::kForceMax))
      out.push_back({path + ".friction",
                     "must be in [0, " + Str(SceneLimits::kForceMax) + "] N or N m, got " + Str(j.friction)});
    else if (j.friction != 0 && j.motor.mode != sim::MotorSpec::Mode::kForce)
      out.push_back({path + ".friction", "applies to force motors only (a velocity motor's max_force bounds its drive)"});
  }
  if (!InRange(w.gripper, w.bodies.size())) out.push_back({"world.gripper", UnknownIndex("body", w.gripper, w.bodies.size())});
  // Every variable is observed, exactly once.
  if (w.observables.size() != ha.variables.size()) {
    out.push_back({"world.observe", "expected one observable per variable (" + std::to_string(ha.variables.size()) +
                                        "), got " + std::to_string(w.observables.size())});
  } else {
    for (std::size_t d = 0; d < w.observables.size(); ++d) {
      const sim::ObservableSpec& o = w.observables[d];
      const bool joint = o.kind == sim::ObservableSpec::Kind::kJointPosition ||
                         o.kind == sim::ObservableSpec::Kind::kJointVelocity;
      if (o.index < 0)
        out.push_back({"world.observe", "no observable for variable '" + ha.variables[d].name + "'"});
      else if (joint && !InRange(o.index, w.joints.size()))
        out.push_back({"world.observe." + ha.variables[d].name + ".joint", UnknownIndex("joint", o.index, w.joints.size())});
      else if (!joint && !InRange(o.index, w.bodies.size()))
        out.push_back({"world.observe." + ha.variables[d].name + ".body", UnknownIndex("body", o.index, w.bodies.size())});
    }
  }
  if (!w.camera_eye.allFinite() || !w.camera_target.allFinite())
    out.push_back({"world.camera", "eye and target must be finite numbers"});
  else if (!AllWithin(w.camera_eye, SceneLimits::kWorldExtent) || !AllWithin(w.camera_target, SceneLimits::kWorldExtent))
    out.push_back({"world.camera", "eye and target coordinates must be within +-" + Str(SceneLimits::kWorldExtent) + " m"});
  if (!Positive(w.camera_fov)) out.push_back({"world.camera.fov", "must be > 0, got " + Str(w.camera_fov)});
  else if (w.camera_fov >= 180) out.push_back({"world.camera.fov", "must be < 180 degrees"});
  // Bodies named by reset actions must exist.
  for (std::size_t t = 0; t < ha.transitions.size(); ++t)
    for (const auto& a : ha.transitions[t].reset.actions)
      if (w.FindBody(a.object) < 0)
        out.push_back({"world", "transition " + ha.TransitionLabel(static_cast<int>(t)) + " acts on unknown body '" +
                                    a.object + "'"});
}

void CheckLearning(const SceneSpec& spec, Issues& out) {
  for (const char* required : {"paper", "default"})
    if (!spec.configs.count(required))
      out.push_back({"learning", std::string("missing configuration '") + required + "'"});
  for (const auto& [name, config] : spec.configs) {
    try {
      config.Validate();
    } catch (const learning::SettingError& e) {
      out.push_back({"learning." + name + "." + e.setting(), e.what()});  // as a file's per-configuration section
      continue;
    } catch (const std::invalid_argument& e) {
      out.push_back({"learning." + name, e.what()});
      continue;
    }
    const std::string steps = PhysicsBudgetIssue(spec.world, config);
    // At the section's time_step (a file sets it for both configurations there).
    if (!steps.empty()) out.push_back({"learning.time_step", steps + " (configuration '" + name + "')"});
  }
}

}  // namespace

std::string PhysicsBudgetIssue(const sim::WorldSpec& world, const learning::LearnerConfig& config) {
  if (!world.present || !(world.time_step > 0)) return "";
  const double ratio = config.td.time_step / world.time_step;
  if (ratio <= SceneLimits::kPhysicsStepsPerControl) return "";
  return "time_step = " + Str(config.td.time_step) + " s is " + Str(ratio) + " physics steps of world.time_step = " +
         Str(world.time_step) + " s per control step, more than the " + Str(SceneLimits::kPhysicsStepsPerControl) +
         " allowed";
}

std::vector<ValidationIssue> ValidateBox(const sim::Box& box, const std::vector<sim::StateVariable>& variables,
                                         const std::string& path) {
  Issues out;
  const std::size_t n = variables.size();
  if (static_cast<std::size_t>(box.lo.size()) != n || static_cast<std::size_t>(box.hi.size()) != n) {
    out.push_back({path, "expected an interval for each of the " + std::to_string(n) + " variables"});
    return out;
  }
  for (std::size_t d = 0; d < n; ++d) {
    const double lo = box.lo[d], hi = box.hi[d];
    // The text only for an issue: a valid box is checked for every location.
    const auto text = [&] { return "[" + Str(lo) + ", " + Str(hi) + "]"; };
    const auto where = [&] { return path + "." + variables[d].name; };
    if (!std::isfinite(lo) || !std::isfinite(hi)) out.push_back({where(), "interval " + text() + " is not finite"});
    else if (lo > hi) out.push_back({where(), "inverted interval " + text()});
    else if (lo == hi) out.push_back({where(), "empty interval " + text()});
    else if (Huge(lo) || Huge(hi)) out.push_back({where(), "interval " + text() + ": " + TooLarge()});
  }
  return out;
}

std::vector<ValidationIssue> Validate(const SceneSpec& spec, ScenePart part) {
  Issues out;
  switch (part) {
    case ScenePart::kVariables: CheckVariables(spec.automaton, out); break;
    case ScenePart::kInputs: CheckInputs(spec.automaton, out); break;
    case ScenePart::kLocations: CheckLocations(spec.automaton, out); break;
    case ScenePart::kTransitions: CheckTransitions(spec.automaton, out); break;
    case ScenePart::kTask: CheckTask(spec.automaton, out); break;
    case ScenePart::kWorld: CheckWorld(spec, out); break;
    case ScenePart::kLearning: CheckLearning(spec, out); break;
  }
  return out;
}

std::vector<ValidationIssue> Validate(const SceneSpec& spec) {
  for (ScenePart part : {ScenePart::kVariables, ScenePart::kInputs, ScenePart::kLocations, ScenePart::kTransitions,
                         ScenePart::kTask, ScenePart::kWorld, ScenePart::kLearning}) {
    Issues issues = Validate(spec, part);
    if (!issues.empty()) return issues;
  }
  return {};
}

}  // namespace anticipate::scenes
