#include "scenes/scene_loader.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "sim/expression.h"

namespace anticipate::scenes {
namespace {

using sim::Vector;

// A YAML node with where it came from, for messages "file:line: field: problem".
class Field {
 public:
  Field(YAML::Node node, std::string path, const std::string* origin, int line)
      : node_(std::move(node)), path_(std::move(path)), origin_(origin), line_(line) {
    if (node_ && node_.Mark().line >= 0) line_ = node_.Mark().line + 1;
  }

  [[noreturn]] void Fail(const std::string& problem) const {
    std::ostringstream out;
    out << *origin_ << ":" << line_ << ": " << (path_.empty() ? "(top level)" : path_) << ": " << problem;
    throw SceneError(out.str());
  }

  bool Present() const { return node_ && !node_.IsNull(); }
  bool IsList() const { return node_ && node_.IsSequence(); }
  bool IsMap() const { return node_ && node_.IsMap(); }
  const std::string& path() const { return path_; }

  Field Child(const std::string& key) const {
    return Field(node_ ? node_[key] : YAML::Node(), Join(key), origin_, line_);
  }
  Field Required(const std::string& key) const {
    RequireMap();
    Field child = Child(key);
    if (!child.Present()) Fail("missing field '" + key + "'");
    return child;
  }
  void RequireMap() const {
    if (!node_.IsMap()) Fail("expected a mapping, got " + Describe());
  }
  // Every key must be in `allowed`.
  void Keys(std::initializer_list<const char*> allowed) const {
    RequireMap();
    for (const auto& item : node_) {
      const std::string key = item.first.as<std::string>();
      bool ok = false;
      for (const char* a : allowed) ok = ok || key == a;
      if (!ok) {
        std::string list;
        for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
        Field(item.first, Join(key), origin_, line_).Fail("unknown key '" + key + "' (expected one of: " + list + ")");
      }
    }
  }
  std::vector<Field> Items() const {
    if (!node_.IsSequence()) Fail("expected a list, got " + Describe());
    std::vector<Field> items;
    for (std::size_t i = 0; i < node_.size(); ++i)
      items.emplace_back(node_[i], path_ + "[" + std::to_string(i) + "]", origin_, line_);
    return items;
  }
  std::vector<std::pair<std::string, Field>> Entries() const {
    RequireMap();
    std::vector<std::pair<std::string, Field>> entries;
    for (const auto& item : node_) {
      const std::string key = item.first.as<std::string>();
      entries.emplace_back(key, Field(item.second, Join(key), origin_, line_));
    }
    return entries;
  }
  std::string String() const {
    if (!node_.IsScalar()) Fail("expected a string, got " + Describe());
    return node_.Scalar();
  }
  bool Bool() const {
    if (!node_.IsScalar()) Fail("expected true or false, got " + Describe());
    const std::string& s = node_.Scalar();
    if (s == "true") return true;
    if (s == "false") return false;
    Fail("expected true or false, got '" + s + "'");
  }
  // A number, or an expression of numbers, pi and the scene's parameters.
  double Number(const std::map<std::string, double>& parameters) const {
    if (!node_.IsScalar()) Fail("expected a number, got " + Describe());
    const std::string& s = node_.Scalar();
    const std::string lower = Lower(s);
    if (lower == ".nan" || lower == "nan" || lower == ".inf" || lower == "-.inf" || lower == "inf")
      Fail("value '" + s + "' is not a finite number");
    try {
      return sim::EvaluateExpression(s, parameters);
    } catch (const sim::ExpressionError& e) {
      Fail(std::string("value '") + s + "': " + e.what());
    }
  }
  int Integer(int lo, int hi) const {
    const double v = Number({});
    if (v != std::floor(v) || v < lo || v > hi)
      Fail("value '" + node_.Scalar() + "' must be an integer in " + std::to_string(lo) + ".." + std::to_string(hi));
    return static_cast<int>(v);
  }

 private:
  static std::string Lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
  }
  std::string Join(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  std::string Describe() const {
    if (!node_ || node_.IsNull()) return "nothing";
    if (node_.IsScalar()) return "'" + node_.Scalar() + "'";
    if (node_.IsSequence()) return "a list";
    return "a mapping";
  }

  YAML::Node node_;
  std::string path_;
  const std::string* origin_;
  int line_;
};

class Loader {
 public:
  explicit Loader(std::string origin) : origin_(std::move(origin)) {}

  Scene Load(const YAML::Node& root_node) {
    Field root(root_node, "", &origin_, 1);
    if (!root_node || root_node.IsNull()) root.Fail("the file is empty");
    root.Keys({"name", "description", "parameters", "variables", "inputs", "invariant", "locations",
               "transitions", "task", "learning", "world"});
    Scene scene;
    scene.name = root.Required("name").String();
    if (root.Child("description").Present()) scene.description = root.Child("description").String();
    if (root.Child("parameters").Present())
      for (const auto& [key, value] : root.Child("parameters").Entries()) {
        if (key == "pi") value.Fail("'pi' is built in and cannot be redefined");
        parameters_[key] = value.Number(parameters_);
      }
    auto& ha = scene.automaton;
    ha.name = scene.name;
    ParseVariables(root.Required("variables"), ha);
    ParseInputs(root.Required("inputs"), ha);
    sim::Box common;
    const bool has_common = root.Child("invariant").Present();
    if (has_common) common = ParseBox(root.Child("invariant"));
    ParseLocations(root.Required("locations"), has_common ? &common : nullptr, ha);
    if (root.Child("transitions").Present()) ParseTransitions(root.Child("transitions"), ha);
    ParseTask(root.Required("task"), ha);
    scene.paper_config = learning::PaperConfig();
    scene.default_config = learning::DefaultConfig();
    if (root.Child("learning").Present()) ParseLearning(root.Child("learning"), scene);
    if (root.Child("world").Present()) ParseWorld(root.Child("world"), scene);
    return scene;
  }

 private:
  int Variable(const Field& where, const std::string& name) const {
    const auto it = variables_.find(name);
    if (it == variables_.end()) where.Fail("unknown variable '" + name + "'");
    return it->second;
  }

  void ParseVariables(const Field& list, sim::HybridAutomaton& ha) {
    for (const Field& item : list.Items()) {
      item.Keys({"name", "unit", "reach_tolerance"});
      sim::StateVariable v{item.Required("name").String(), "", 0.0};
      if (item.Child("unit").Present()) v.unit = item.Child("unit").String();
      if (item.Child("reach_tolerance").Present()) {
        v.reach_tolerance = item.Child("reach_tolerance").Number(parameters_);
        if (v.reach_tolerance <= 0)
          item.Child("reach_tolerance").Fail("must be > 0, got " + Str(v.reach_tolerance));
      }
      if (variables_.count(v.name)) item.Child("name").Fail("duplicate variable '" + v.name + "'");
      variables_[v.name] = static_cast<int>(ha.variables.size());
      ha.variables.push_back(v);
    }
    if (ha.variables.empty()) list.Fail("at least one state variable is needed");
  }

  void ParseInputs(const Field& list, sim::HybridAutomaton& ha) {
    for (const Field& item : list.Items()) {
      item.Keys({"name", "unit", "max"});
      sim::Input u{item.Required("name").String(), "", 0};
      if (item.Child("unit").Present()) u.unit = item.Child("unit").String();
      u.max = item.Required("max").Number(parameters_);
      if (u.max <= 0) item.Child("max").Fail("input bound must be > 0, got " + Str(u.max));
      if (inputs_.count(u.name) || variables_.count(u.name))
        item.Child("name").Fail("duplicate name '" + u.name + "'");
      inputs_[u.name] = static_cast<int>(ha.inputs.size());
      ha.inputs.push_back(u);
    }
    if (ha.inputs.empty()) list.Fail("at least one input is needed");
  }

  // A vector of one value per variable: a list in variable order, or a mapping by name.
  Vector ParseVector(const Field& f) {
    const int n = static_cast<int>(variables_.size());
    Vector x = Vector::Constant(n, std::nan(""));
    if (f.IsList()) {
      const auto items = f.Items();
      if (static_cast<int>(items.size()) != n)
        f.Fail("expected " + std::to_string(n) + " values (one per variable), got " + std::to_string(items.size()));
      for (int i = 0; i < n; ++i) x[i] = items[i].Number(parameters_);
      return x;
    }
    for (const auto& [key, value] : f.Entries()) x[Variable(value, key)] = value.Number(parameters_);
    for (int i = 0; i < n; ++i)
      if (std::isnan(x[i])) f.Fail("missing a value for variable '" + Name(i) + "'");
    return x;
  }

  sim::Box ParseBox(const Field& f) {
    const int n = static_cast<int>(variables_.size());
    sim::Box box{Vector::Constant(n, std::nan("")), Vector::Constant(n, std::nan(""))};
    for (const auto& [key, value] : f.Entries()) {
      const int d = Variable(value, key);
      const auto pair = value.Items();
      if (pair.size() != 2) value.Fail("expected [lo, hi], got " + std::to_string(pair.size()) + " values");
      box.lo[d] = pair[0].Number(parameters_);
      box.hi[d] = pair[1].Number(parameters_);
      if (box.lo[d] > box.hi[d]) value.Fail("inverted interval [" + Str(box.lo[d]) + ", " + Str(box.hi[d]) + "]");
      if (box.lo[d] == box.hi[d]) value.Fail("empty interval [" + Str(box.lo[d]) + ", " + Str(box.hi[d]) + "]");
    }
    for (int i = 0; i < n; ++i)
      if (std::isnan(box.lo[i])) f.Fail("missing an interval for variable '" + Name(i) + "'");
    return box;
  }

  // {terms: {var: coef, ...}} or {variable: name}, with {lo, hi} or {equals, tolerance}.
  sim::LinearConstraint ParseConstraint(const Field& f) {
    f.Keys({"variable", "terms", "lo", "hi", "equals", "tolerance"});
    const int n = static_cast<int>(variables_.size());
    sim::LinearConstraint c{Vector::Zero(n), -INFINITY, INFINITY};
    const bool by_var = f.Child("variable").Present(), by_terms = f.Child("terms").Present();
    if (by_var == by_terms) f.Fail("give exactly one of 'variable' or 'terms'");
    if (by_var) {
      c.a[Variable(f.Child("variable"), f.Child("variable").String())] = 1.0;
    } else {
      for (const auto& [key, value] : f.Child("terms").Entries()) c.a[Variable(value, key)] = value.Number(parameters_);
      if (c.a.isZero()) f.Child("terms").Fail("all coefficients are zero");
    }
    const bool eq = f.Child("equals").Present();
    if (eq) {
      if (f.Child("lo").Present() || f.Child("hi").Present()) f.Fail("give either 'equals' or 'lo'/'hi', not both");
      const double value = f.Child("equals").Number(parameters_);
      const double tol = f.Required("tolerance").Number(parameters_);
      if (tol <= 0) f.Child("tolerance").Fail("tolerance must be > 0, got " + Str(tol));
      c.lo = value - tol;
      c.hi = value + tol;
    } else {
      if (f.Child("tolerance").Present()) f.Child("tolerance").Fail("'tolerance' goes with 'equals'");
      if (!f.Child("lo").Present() && !f.Child("hi").Present()) f.Fail("give 'lo', 'hi' or 'equals'");
      if (f.Child("lo").Present()) c.lo = f.Child("lo").Number(parameters_);
      if (f.Child("hi").Present()) c.hi = f.Child("hi").Number(parameters_);
      if (c.lo > c.hi) f.Fail("inverted bounds lo = " + Str(c.lo) + " > hi = " + Str(c.hi));
      if (c.lo == c.hi) f.Fail("empty bounds lo = hi = " + Str(c.lo) + "; use 'equals' with a 'tolerance'");
    }
    return c;
  }

  std::vector<sim::LinearConstraint> ParseConstraints(const Field& f) {
    std::vector<sim::LinearConstraint> out;
    for (const Field& item : f.Items()) out.push_back(ParseConstraint(item));
    return out;
  }

  // One row of a flow or reset: "name" (coefficient 1) or {name: coef, ..., const: c},
  // where names are variables or (for flows) inputs.
  void ParseLinearRow(const Field& f, bool allow_inputs, int row, sim::Matrix& A, sim::Matrix* B, Vector& c) {
    auto term = [&](const Field& where, const std::string& name, double coef) {
      if (name == "const") {
        c[row] += coef;
      } else if (variables_.count(name)) {
        A(row, variables_.at(name)) += coef;
      } else if (allow_inputs && inputs_.count(name)) {
        (*B)(row, inputs_.at(name)) += coef;
      } else {
        where.Fail(std::string("unknown ") + (allow_inputs ? "variable or input" : "variable") + " '" + name + "'");
      }
    };
    if (!f.IsMap()) {
      const std::string s = f.String();
      if (variables_.count(s) || inputs_.count(s)) term(f, s, 1.0);
      else c[row] += f.Number(parameters_);
      return;
    }
    for (const auto& [key, value] : f.Entries()) term(value, key, value.Number(parameters_));
  }

  void ParseLocations(const Field& list, const sim::Box* common, sim::HybridAutomaton& ha) {
    const int n = static_cast<int>(variables_.size()), m = static_cast<int>(inputs_.size());
    for (const Field& item : list.Items()) {
      item.Keys({"name", "description", "flow", "invariant", "constraints"});
      sim::Location z;
      z.name = item.Required("name").String();
      if (ha.FindLocation(z.name) >= 0) item.Child("name").Fail("duplicate location '" + z.name + "'");
      z.A = sim::Matrix::Zero(n, n);
      z.B = sim::Matrix::Zero(n, m);
      z.c = Vector::Zero(n);
      const Field flow = item.Required("flow");
      for (const auto& [key, value] : flow.Entries()) ParseLinearRow(value, true, Variable(value, key), z.A, &z.B, z.c);
      if (item.Child("invariant").Present()) z.invariant = ParseBox(item.Child("invariant"));
      else if (common) z.invariant = *common;
      else item.Fail("missing field 'invariant' (and no top-level 'invariant' to inherit)");
      if (item.Child("constraints").Present()) z.invariant_constraints = ParseConstraints(item.Child("constraints"));
      ha.locations.push_back(std::move(z));
    }
    if (ha.locations.empty()) list.Fail("at least one location is needed");
  }

  int LocationIndex(const Field& f, const sim::HybridAutomaton& ha) const {
    const std::string name = f.String();
    const int z = ha.FindLocation(name);
    if (z < 0) f.Fail("unknown location '" + name + "'");
    return z;
  }

  void ParseTransitions(const Field& list, sim::HybridAutomaton& ha) {
    const int n = static_cast<int>(variables_.size());
    for (const Field& item : list.Items()) {
      item.Keys({"from", "to", "guard", "reset"});
      sim::Transition t;
      t.from = LocationIndex(item.Required("from"), ha);
      t.to = LocationIndex(item.Required("to"), ha);
      if (t.from == t.to) item.Fail("a transition from '" + ha.locations[t.from].name + "' to itself");
      for (const auto& other : ha.transitions)
        if (other.from == t.from && other.to == t.to) item.Fail("duplicate transition");
      if (item.Child("guard").Present()) t.guard_constraints = ParseConstraints(item.Child("guard"));
      t.reset.map = sim::Matrix::Identity(n, n);
      t.reset.offset = Vector::Zero(n);
      if (item.Child("reset").Present()) {
        const Field reset = item.Child("reset");
        reset.Keys({"assign", "actions"});
        if (reset.Child("assign").Present())
          for (const auto& [key, value] : reset.Child("assign").Entries()) {
            const int row = Variable(value, key);
            t.reset.map.row(row).setZero();
            t.reset.offset[row] = 0;
            ParseLinearRow(value, false, row, t.reset.map, nullptr, t.reset.offset);
          }
        if (reset.Child("actions").Present())
          for (const Field& action : reset.Child("actions").Items()) {
            const auto entries = action.Entries();
            if (entries.size() != 1) action.Fail("an action is one 'verb: object' pair");
            const auto& [verb, object] = entries[0];
            if (verb != "attach" && verb != "detach")
              action.Fail("unknown action '" + verb + "' (expected attach or detach)");
            t.reset.actions.push_back({verb, object.String()});
          }
      }
      // The guard, within the source invariant, must not be empty.
      ha.transitions.push_back(std::move(t));
      sim::Rng rng(1);
      if (sim::SampleUniform(ha.Guard(static_cast<int>(ha.transitions.size()) - 1), 1, rng).empty())
        item.Fail("the guard is empty within the invariant of '" + ha.locations[ha.transitions.back().from].name + "'");
    }
  }

  void ParseTask(const Field& task, sim::HybridAutomaton& ha) {
    task.Keys({"initial", "final"});
    const Field initial = task.Required("initial");
    initial.Keys({"location", "state"});
    ha.task.initial_location = LocationIndex(initial.Required("location"), ha);
    ha.task.initial_state = ParseVector(initial.Required("state"));
    const sim::Polytope inv0 = ha.locations[ha.task.initial_location].InvariantSet();
    if (!inv0.Contains(ha.task.initial_state, 1e-12))
      initial.Child("state").Fail("initial state " + Str(ha.task.initial_state) + " is outside the invariant of '" +
                                  ha.locations[ha.task.initial_location].name + "'");
    const Field final = task.Required("final");
    final.Keys({"location", "state", "tolerance", "box"});
    ha.task.final_location = LocationIndex(final.Required("location"), ha);
    if (final.Child("box").Present()) {
      if (final.Child("state").Present() || final.Child("tolerance").Present())
        final.Fail("give either 'box' or 'state' with 'tolerance'");
      ha.task.final_set = ParseBox(final.Child("box"));
    } else {
      const Vector xf = ParseVector(final.Required("state"));
      const Field tol_field = final.Required("tolerance");
      Vector tol;
      if (tol_field.IsMap() || tol_field.IsList()) {
        tol = ParseVector(tol_field);
      } else {
        tol = Vector::Constant(xf.size(), tol_field.Number(parameters_));
      }
      if ((tol.array() <= 0).any()) tol_field.Fail("tolerances must be > 0, got " + Str(tol));
      ha.task.final_set = {xf - tol, xf + tol};
    }
    const sim::Polytope invf = ha.locations[ha.task.final_location].InvariantSet();
    if (!invf.Contains(ha.task.final_set.Center(), 1e-12))
      final.Fail("final state " + Str(ha.task.final_set.Center()) + " is outside the invariant of '" +
                 ha.locations[ha.task.final_location].name + "'");
  }


  sim::Vector3 Parse3(const Field& f) {
    const auto items = f.Items();
    if (items.size() != 3) f.Fail("expected 3 numbers, got " + std::to_string(items.size()));
    return {items[0].Number(parameters_), items[1].Number(parameters_), items[2].Number(parameters_)};
  }

  sim::Vector3 ParseColour(const Field& f) {
    const sim::Vector3 c = Parse3(f);
    if ((c.array() < 0).any() || (c.array() > 1).any()) f.Fail("colour components must be in [0, 1]");
    return c;
  }

  double Positive(const Field& f) {
    const double v = f.Number(parameters_);
    if (v <= 0) f.Fail("must be > 0, got " + Str(v));
    return v;
  }

  void ParseWorld(const Field& f, Scene& scene) {
    f.Keys({"gravity", "time_step", "table", "bodies", "joints", "gripper", "observe", "camera"});
    sim::WorldSpec& w = scene.world;
    w.present = true;
    if (f.Child("gravity").Present()) w.gravity = Parse3(f.Child("gravity"));
    if (f.Child("time_step").Present()) {
      w.time_step = Positive(f.Child("time_step"));
      if (w.time_step > 0.1) f.Child("time_step").Fail("must be <= 0.1 s, got " + Str(w.time_step));
    }
    if (f.Child("table").Present()) {
      const Field t = f.Child("table");
      t.Keys({"size", "top", "colour"});
      if (t.Child("size").Present()) w.table_size = Parse3(t.Child("size"));
      if ((w.table_size.array() <= 0).any()) t.Child("size").Fail("sizes must be > 0");
      if (t.Child("top").Present()) w.table_top = t.Child("top").Number(parameters_);
      if (t.Child("colour").Present()) w.table_colour = ParseColour(t.Child("colour"));
    }
    for (const Field& b : f.Required("bodies").Items()) {
      b.Keys({"name", "shape", "size", "mass", "position", "yaw", "colour"});
      sim::BodySpec body;
      body.name = b.Required("name").String();
      if (w.FindBody(body.name) >= 0) b.Child("name").Fail("duplicate body '" + body.name + "'");
      const std::string shape = b.Required("shape").String();
      if (shape == "box") body.shape = sim::BodySpec::Shape::kBox;
      else if (shape == "cylinder") body.shape = sim::BodySpec::Shape::kCylinder;
      else if (shape == "sphere") body.shape = sim::BodySpec::Shape::kSphere;
      else b.Child("shape").Fail("unknown shape '" + shape + "' (expected box, cylinder or sphere)");
      const auto size = b.Required("size").Items();
      const std::size_t want = body.shape == sim::BodySpec::Shape::kBox ? 3 : body.shape == sim::BodySpec::Shape::kCylinder ? 2 : 1;
      if (size.size() != want)
        b.Child("size").Fail("a " + shape + " takes " + std::to_string(want) + " sizes, got " + std::to_string(size.size()));
      for (std::size_t i = 0; i < want; ++i) body.size[i] = Positive(size[i]);
      body.mass = b.Required("mass").Number(parameters_);
      if (body.mass < 0) b.Child("mass").Fail("mass must be >= 0 (0: static), got " + Str(body.mass));
      if (b.Child("position").Present()) body.position = Parse3(b.Child("position"));
      if (b.Child("yaw").Present()) body.yaw = b.Child("yaw").Number(parameters_);
      if (b.Child("colour").Present()) body.colour = ParseColour(b.Child("colour"));
      w.bodies.push_back(body);
    }
    auto body_index = [&](const Field& field) {
      const std::string name = field.String();
      const int i = w.FindBody(name);
      if (i < 0) field.Fail("unknown body '" + name + "'");
      return i;
    };
    if (f.Child("joints").Present())
      for (const Field& j : f.Child("joints").Items()) {
        j.Keys({"name", "type", "parent", "child", "anchor", "axis", "limits", "motor"});
        sim::JointSpec joint;
        joint.name = j.Required("name").String();
        if (w.FindJoint(joint.name) >= 0) j.Child("name").Fail("duplicate joint '" + joint.name + "'");
        const std::string type = j.Required("type").String();
        if (type == "revolute") joint.type = sim::JointSpec::Type::kRevolute;
        else if (type == "prismatic") joint.type = sim::JointSpec::Type::kPrismatic;
        else j.Child("type").Fail("unknown joint type '" + type + "' (expected revolute or prismatic)");
        joint.parent = body_index(j.Required("parent"));
        joint.child = body_index(j.Required("child"));
        if (joint.parent == joint.child) j.Fail("a joint needs two different bodies");
        for (const auto& other : w.joints)
          if (other.child == joint.child) j.Child("child").Fail("body '" + w.bodies[joint.child].name + "' already has a joint");
        if (w.bodies[joint.child].mass <= 0) j.Child("child").Fail("the child of a joint must have mass > 0");
        if (j.Child("anchor").Present()) joint.anchor = Parse3(j.Child("anchor"));
        joint.axis = Parse3(j.Required("axis"));
        if (joint.axis.norm() < 1e-12) j.Child("axis").Fail("the axis must not be zero");
        joint.axis.normalize();
        if (j.Child("limits").Present()) {
          const auto lim = j.Child("limits").Items();
          if (lim.size() != 2) j.Child("limits").Fail("expected [lower, upper]");
          joint.lower = lim[0].Number(parameters_);
          joint.upper = lim[1].Number(parameters_);
          if (joint.lower >= joint.upper) j.Child("limits").Fail("inverted or empty limits [" + Str(joint.lower) + ", " + Str(joint.upper) + "]");
        }
        const Field m = j.Required("motor");
        m.Keys({"mode", "input", "max_force"});
        const std::string mode = m.Required("mode").String();
        if (mode == "velocity") joint.motor.mode = sim::MotorSpec::Mode::kVelocity;
        else if (mode == "force") joint.motor.mode = sim::MotorSpec::Mode::kForce;
        else m.Child("mode").Fail("unknown motor mode '" + mode + "' (expected velocity or force)");
        const std::string input = m.Required("input").String();
        if (!inputs_.count(input)) m.Child("input").Fail("unknown input '" + input + "'");
        joint.motor.input = inputs_.at(input);
        if (m.Child("max_force").Present()) joint.motor.max_force = Positive(m.Child("max_force"));
        w.joints.push_back(joint);
      }
    w.gripper = body_index(f.Required("gripper"));
    // Every variable is observed, exactly once.
    w.observables.assign(variables_.size(), {});
    std::vector<bool> seen(variables_.size(), false);
    for (const auto& [name, o] : f.Required("observe").Entries()) {
      const int d = Variable(o, name);
      seen[d] = true;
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
        spec.index = body_index(o.Child("body"));
        if (q == "radius") spec.kind = sim::ObservableSpec::Kind::kBodyRadius;
        else if (q == "azimuth") spec.kind = sim::ObservableSpec::Kind::kBodyAzimuth;
        else if (q == "x") spec.kind = sim::ObservableSpec::Kind::kBodyX;
        else if (q == "y") spec.kind = sim::ObservableSpec::Kind::kBodyY;
        else o.Child("quantity").Fail("unknown body quantity '" + q + "' (expected radius, azimuth, x or y)");
      }
      w.observables[d] = spec;
    }
    for (std::size_t d = 0; d < seen.size(); ++d)
      if (!seen[d]) f.Child("observe").Fail("no observable for variable '" + Name(static_cast<int>(d)) + "'");
    if (f.Child("camera").Present()) {
      const Field c = f.Child("camera");
      c.Keys({"eye", "target", "fov"});
      if (c.Child("eye").Present()) w.camera_eye = Parse3(c.Child("eye"));
      if (c.Child("target").Present()) w.camera_target = Parse3(c.Child("target"));
      if (c.Child("fov").Present()) {
        w.camera_fov = Positive(c.Child("fov"));
        if (w.camera_fov >= 180) c.Child("fov").Fail("must be < 180 degrees");
      }
    }
    // Bodies named by reset actions must exist.
    for (std::size_t t = 0; t < scene.automaton.transitions.size(); ++t)
      for (const auto& a : scene.automaton.transitions[t].reset.actions)
        if (w.FindBody(a.object) < 0)
          f.Fail("transition " + scene.automaton.TransitionLabel(static_cast<int>(t)) + " acts on unknown body '" + a.object + "'");
  }

  void ParseConfig(const Field& f, learning::LearnerConfig& c) {
    f.Keys({"paper", "default", "initial_reward", "max_iterations", "max_sim_seconds", "failure_penalty", "subgoal_samples",
            "subgoal_refine_steps", "trials", "trial_seconds", "time_step", "tau", "eta", "nu", "rbf_centres",
            "rbf_width", "rbf_cutoff", "rbf_normalised", "reach_tolerance", "model_prior", "unremovable_weight",
            "random_starts", "train_until_reached", "max_trials", "reachable_candidates", "skip_unreachable", "per_edge", "early_stopping", "planner"});
    auto num = [&](const char* key, double& out) {
      if (f.Child(key).Present()) out = f.Child(key).Number(parameters_);
    };
    auto integer = [&](const char* key, int& out) {
      if (f.Child(key).Present()) out = f.Child(key).Integer(0, 10000000);
    };
    auto flag = [&](const char* key, bool& out) {
      if (f.Child(key).Present()) out = f.Child(key).Bool();
    };
    if (f.path() != "learning" && (f.Child("paper").Present() || f.Child("default").Present()))
      f.Fail("configurations do not nest");
    num("initial_reward", c.initial_reward);
    integer("max_iterations", c.max_iterations);
    num("max_sim_seconds", c.max_sim_seconds);
    num("failure_penalty", c.failure_penalty);
    integer("subgoal_samples", c.subgoal_samples);
    integer("subgoal_refine_steps", c.subgoal_refine_steps);
    integer("trials", c.trials);
    num("trial_seconds", c.trial_seconds);
    num("time_step", c.time_step);
    num("tau", c.tau);
    num("eta", c.eta);
    num("nu", c.nu);
    integer("rbf_centres", c.rbf_centres);
    num("rbf_width", c.rbf_width);
    num("rbf_cutoff", c.rbf_cutoff);
    flag("rbf_normalised", c.rbf_normalised);
    num("reach_tolerance", c.reach_tolerance);
    flag("model_prior", c.model_prior);
    num("unremovable_weight", c.unremovable_weight);
    flag("random_starts", c.random_starts);
    flag("train_until_reached", c.train_until_reached);
    integer("max_trials", c.max_trials);
    flag("reachable_candidates", c.reachable_candidates);
    flag("per_edge", c.per_edge);
    flag("skip_unreachable", c.skip_unreachable);
    flag("early_stopping", c.early_stopping);
    if (f.Child("planner").Present()) c.planner = f.Child("planner").String();
    if (c.max_trials < c.trials) c.max_trials = c.trials;
    try {
      c.Validate();
    } catch (const std::invalid_argument& e) {
      f.Fail(e.what());
    }
  }

  // learning: {<shared settings>, paper: {...}, default: {...}}; shared settings apply
  // to both configurations, the nested ones to one.
  void ParseLearning(const Field& f, Scene& scene) {
    ParseConfig(f, scene.paper_config);
    ParseConfig(f, scene.default_config);
    if (f.Child("paper").Present()) ParseConfig(f.Child("paper"), scene.paper_config);
    if (f.Child("default").Present()) ParseConfig(f.Child("default"), scene.default_config);
  }

  std::string Name(int i) const {
    for (const auto& [name, index] : variables_) if (index == i) return name;
    return "?";
  }
  static std::string Str(double v) { std::ostringstream o; o << v; return o.str(); }
  static std::string Str(const Vector& v) {
    std::ostringstream o;
    o << "(";
    for (int i = 0; i < v.size(); ++i) o << (i ? ", " : "") << v[i];
    o << ")";
    return o.str();
  }

  std::string origin_;
  std::map<std::string, double> parameters_;
  std::map<std::string, int> variables_;
  std::map<std::string, int> inputs_;
};

}  // namespace

Scene LoadSceneFromString(const std::string& text, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    std::ostringstream out;
    out << origin << ":" << e.mark.line + 1 << ": not valid YAML: " << e.msg;
    throw SceneError(out.str());
  }
  Scene scene = Loader(origin).Load(root);
  scene.path = origin;
  try {
    sim::Validate(scene.automaton);
  } catch (const std::invalid_argument& e) {
    throw SceneError(origin + ": " + e.what());
  }
  return scene;
}

Scene LoadScene(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw SceneError(path + ": cannot open the scene file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return LoadSceneFromString(buffer.str(), path);
}

const learning::LearnerConfig& Scene::Config(const std::string& which) const {
  if (which == "paper") return paper_config;
  if (which == "default") return default_config;
  throw std::invalid_argument("unknown configuration '" + which + "' (expected paper or default)");
}

}  // namespace anticipate::scenes
