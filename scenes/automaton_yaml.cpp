// The automaton sections of a scene file: variables, inputs, invariant, locations,
// transitions and task.
#include <cmath>

#include "scenes/scene_yaml.h"

namespace anticipate::scenes {
namespace {

using sim::Vector;

void Check(const Field& root, const SceneSpec& spec, ScenePart part) { root.context().Check(Validate(spec, part)); }

void ReadVariables(const Field& list, sim::HybridAutomaton& ha) {
  for (const Field& item : list.Items(SceneLimits::kVariables)) {
    item.Keys({"name", "unit", "reach_tolerance"});
    sim::StateVariable v{item.Required("name").String(), "", 0.0};
    if (item.Child("unit").Present()) v.unit = item.Child("unit").String();
    if (item.Child("reach_tolerance").Present()) {
      v.reach_tolerance = item.Child("reach_tolerance").Number();
      // 0 in the spec means "the learner's"; written out, it must be positive.
      if (v.reach_tolerance == 0) item.Child("reach_tolerance").Fail("must be > 0, got 0");
    }
    ha.variables.push_back(v);
  }
}

void ReadInputs(const Field& list, sim::HybridAutomaton& ha) {
  for (const Field& item : list.Items(SceneLimits::kInputs)) {
    item.Keys({"name", "unit", "max"});
    sim::Input u{item.Required("name").String(), "", 0};
    if (item.Child("unit").Present()) u.unit = item.Child("unit").String();
    u.max = item.Required("max").Number();
    ha.inputs.push_back(u);
  }
}

// A vector of one value per variable: a list in variable order, or a mapping by name.
Vector ReadVector(const Field& f) {
  const YamlContext& ctx = f.context();
  const int n = static_cast<int>(ctx.variables.size());
  Vector x = Vector::Constant(n, std::nan(""));
  if (f.IsList()) {
    const auto items = f.Items();
    if (static_cast<int>(items.size()) != n)
      f.Fail("expected " + std::to_string(n) + " values (one per variable), got " + std::to_string(items.size()));
    for (int i = 0; i < n; ++i) x[i] = items[i].Number();
    return x;
  }
  for (const auto& [key, value] : f.Entries()) x[value.Variable(key)] = value.Number();
  for (int i = 0; i < n; ++i)
    if (std::isnan(x[i])) f.Fail("missing a value for variable '" + ctx.VariableName(i) + "'");
  return x;
}

sim::Box ReadBox(const Field& f) {
  const YamlContext& ctx = f.context();
  const int n = static_cast<int>(ctx.variables.size());
  sim::Box box{Vector::Constant(n, std::nan("")), Vector::Constant(n, std::nan(""))};
  for (const auto& [key, value] : f.Entries()) {
    const int d = value.Variable(key);
    const auto pair = value.Items();
    if (pair.size() != 2) value.Fail("expected [lo, hi], got " + std::to_string(pair.size()) + " values");
    box.lo[d] = pair[0].Number();
    box.hi[d] = pair[1].Number();
  }
  for (int i = 0; i < n; ++i)
    if (std::isnan(box.lo[i])) f.Fail("missing an interval for variable '" + ctx.VariableName(i) + "'");
  return box;
}

// {terms: {var: coef, ...}} or {variable: name}, with {lo, hi} or {equals, tolerance}.
sim::LinearConstraint ReadConstraint(const Field& f) {
  f.Keys({"variable", "terms", "lo", "hi", "equals", "tolerance"});
  const int n = static_cast<int>(f.context().variables.size());
  sim::LinearConstraint c{Vector::Zero(n), -INFINITY, INFINITY};
  const bool by_var = f.Child("variable").Present(), by_terms = f.Child("terms").Present();
  if (by_var == by_terms) f.Fail("give exactly one of 'variable' or 'terms'");
  if (by_var) {
    c.a[f.Child("variable").Variable(f.Child("variable").String())] = 1.0;
  } else {
    for (const auto& [key, value] : f.Child("terms").Entries()) c.a[value.Variable(key)] = value.Number();
  }
  if (f.Child("equals").Present()) {
    if (f.Child("lo").Present() || f.Child("hi").Present()) f.Fail("give either 'equals' or 'lo'/'hi', not both");
    const double value = f.Child("equals").Number();
    const double tol = f.Required("tolerance").Number();
    // The spec keeps only lo/hi, so the shorthand's own rule is checked here.
    if (tol <= 0) f.Child("tolerance").Fail("tolerance must be > 0, got " + Str(tol));
    c.lo = value - tol;
    c.hi = value + tol;
  } else {
    if (f.Child("tolerance").Present()) f.Child("tolerance").Fail("'tolerance' goes with 'equals'");
    if (!f.Child("lo").Present() && !f.Child("hi").Present()) f.Fail("give 'lo', 'hi' or 'equals'");
    if (f.Child("lo").Present()) c.lo = f.Child("lo").Number();
    if (f.Child("hi").Present()) c.hi = f.Child("hi").Number();
  }
  return c;
}

std::vector<sim::LinearConstraint> ReadConstraints(const Field& f) {
  std::vector<sim::LinearConstraint> out;
  for (const Field& item : f.Items(SceneLimits::kConstraints)) out.push_back(ReadConstraint(item));
  return out;
}

// One row of a flow or reset: "name" (coefficient 1) or {name: coef, ..., const: c},
// where names are variables or (for flows) inputs.
void ReadLinearRow(const Field& f, bool allow_inputs, int row, sim::Matrix& A, sim::Matrix* B, Vector& c) {
  const YamlContext& ctx = f.context();
  auto term = [&](const Field& where, const std::string& name, double coef) {
    if (name == "const") {
      c[row] += coef;
    } else if (ctx.variables.count(name)) {
      A(row, ctx.variables.at(name)) += coef;
    } else if (allow_inputs && ctx.inputs.count(name)) {
      (*B)(row, ctx.inputs.at(name)) += coef;
    } else {
      where.Fail(std::string("unknown ") + (allow_inputs ? "variable or input" : "variable") + " '" + name + "'");
    }
  };
  if (!f.IsMap()) {
    const std::string s = f.String();
    if (ctx.variables.count(s) || ctx.inputs.count(s)) term(f, s, 1.0);
    else c[row] += f.Number();
    return;
  }
  for (const auto& [key, value] : f.Entries()) term(value, key, value.Number());
}

void ReadLocations(const Field& list, const sim::Box* common, sim::HybridAutomaton& ha) {
  const int n = ha.StateDimension(), m = ha.InputDimension();
  for (const Field& item : list.Items(SceneLimits::kLocations)) {
    item.Keys({"name", "description", "flow", "invariant", "constraints"});
    sim::Location z;
    z.name = item.Required("name").String();
    if (item.Child("description").Present()) item.Child("description").String();  // text only: a map or list is refused
    z.A = sim::Matrix::Zero(n, n);
    z.B = sim::Matrix::Zero(n, m);
    z.c = Vector::Zero(n);
    for (const auto& [key, value] : item.Required("flow").Entries())
      ReadLinearRow(value, true, value.Variable(key), z.A, &z.B, z.c);
    if (item.Child("invariant").Present()) z.invariant = ReadBox(item.Child("invariant"));
    else if (common) z.invariant = *common;
    else item.Fail("missing field 'invariant' (and no top-level 'invariant' to inherit)");
    if (item.Child("constraints").Present()) z.invariant_constraints = ReadConstraints(item.Child("constraints"));
    ha.locations.push_back(std::move(z));
  }
}

int LocationIndex(const Field& f, const sim::HybridAutomaton& ha) {
  const std::string name = f.String();
  const int z = ha.FindLocation(name);
  if (z < 0) f.Fail("unknown location '" + name + "'");
  return z;
}

void ReadTransitions(const Field& list, sim::HybridAutomaton& ha) {
  const int n = ha.StateDimension();
  for (const Field& item : list.Items(SceneLimits::kTransitions)) {
    item.Keys({"from", "to", "guard", "reset"});
    sim::Transition t;
    t.from = LocationIndex(item.Required("from"), ha);
    t.to = LocationIndex(item.Required("to"), ha);
    if (item.Child("guard").Present()) t.guard_constraints = ReadConstraints(item.Child("guard"));
    t.reset.map = sim::Matrix::Identity(n, n);
    t.reset.offset = Vector::Zero(n);
    if (item.Child("reset").Present()) {
      const Field reset = item.Child("reset");
      reset.Keys({"assign", "actions"});
      if (reset.Child("assign").Present())
        for (const auto& [key, value] : reset.Child("assign").Entries()) {
          const int row = value.Variable(key);
          t.reset.map.row(row).setZero();
          t.reset.offset[row] = 0;
          ReadLinearRow(value, false, row, t.reset.map, nullptr, t.reset.offset);
        }
      if (reset.Child("actions").Present())
        for (const Field& action : reset.Child("actions").Items()) {
          const auto entries = action.Entries();
          if (entries.size() != 1) action.Fail("an action is one 'verb: object' pair");
          const auto& [verb, object] = entries[0];
          sim::WorldAction::Verb v;
          if (!sim::ParseVerb(verb, v)) action.Fail("unknown action '" + verb + "' (expected attach or detach)");
          t.reset.actions.push_back({v, object.String()});
        }
    }
    ha.transitions.push_back(std::move(t));
  }
}

void ReadTask(const Field& task, sim::HybridAutomaton& ha) {
  task.Keys({"initial", "final"});
  const Field initial = task.Required("initial");
  initial.Keys({"location", "state"});
  ha.task.initial_location = LocationIndex(initial.Required("location"), ha);
  ha.task.initial_state = ReadVector(initial.Required("state"));
  const Field final = task.Required("final");
  final.Keys({"location", "state", "tolerance", "box"});
  ha.task.final_location = LocationIndex(final.Required("location"), ha);
  if (final.Child("box").Present()) {
    if (final.Child("state").Present() || final.Child("tolerance").Present())
      final.Fail("give either 'box' or 'state' with 'tolerance'");
    ha.task.final_set = ReadBox(final.Child("box"));
  } else {
    const Vector xf = ReadVector(final.Required("state"));
    const Field tol_field = final.Required("tolerance");
    const Vector tol = tol_field.IsMap() || tol_field.IsList() ? ReadVector(tol_field)
                                                               : Vector::Constant(xf.size(), tol_field.Number());
    // The spec keeps only the box, so the shorthand's own rule is checked here.
    if ((tol.array() <= 0).any()) tol_field.Fail("tolerances must be > 0, got " + Str(tol));
    ha.task.final_set = {xf - tol, xf + tol};
  }
}

}  // namespace

void ReadAutomaton(const Field& root, SceneSpec& spec) {
  sim::HybridAutomaton& ha = spec.automaton;
  YamlContext& ctx = root.context();
  ha.name = spec.name;
  ReadVariables(root.Required("variables"), ha);
  Check(root, spec, ScenePart::kVariables);
  for (std::size_t i = 0; i < ha.variables.size(); ++i) ctx.variables[ha.variables[i].name] = static_cast<int>(i);
  ReadInputs(root.Required("inputs"), ha);
  Check(root, spec, ScenePart::kInputs);
  for (std::size_t i = 0; i < ha.inputs.size(); ++i) ctx.inputs[ha.inputs[i].name] = static_cast<int>(i);
  sim::Box common;
  const bool has_common = root.Child("invariant").Present();
  if (has_common) {
    common = ReadBox(root.Child("invariant"));
    ctx.Check(ValidateBox(common, ha.variables, "invariant"));
  }
  ReadLocations(root.Required("locations"), has_common ? &common : nullptr, ha);
  Check(root, spec, ScenePart::kLocations);
  if (root.Child("transitions").Present()) ReadTransitions(root.Child("transitions"), ha);
  Check(root, spec, ScenePart::kTransitions);
  ReadTask(root.Required("task"), ha);
  Check(root, spec, ScenePart::kTask);
}

}  // namespace anticipate::scenes
