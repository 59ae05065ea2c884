#pragma once
// The hybrid automaton HA = (Z, V, X, U, inv, Theta, g, r, f) of the paper (Sec. 2.1)
// as plain data, plus the task (Sec. 2.2). A loaded automaton never changes while it
// runs; everything that changes lives in a plant or a learner.
#include <string>
#include <vector>

#include "sim/polytope.h"

namespace anticipate::sim {

struct StateVariable {
  std::string name;
  std::string unit;
  // How close a subgoal must be reached in this coordinate (state units); 0: the
  // learner's reach_tolerance.
  double reach_tolerance = 0.0;
};

// A continuous input with |u| <= max.
struct Input {
  std::string name;
  std::string unit;
  double max = 1.0;
};

// A location z with flow xdot = A x + B u + c and a box invariant.
struct Location {
  std::string name;
  Matrix A;  // n x n
  Matrix B;  // n x m
  Vector c;  // n
  Box invariant;
  // Extra linear constraints that hold throughout the location (for instance "the
  // ball is in the gripper": |l - l_B| <= 0.01). Part of the invariant.
  std::vector<LinearConstraint> invariant_constraints;

  Vector Flow(const Vector& x, const Vector& u) const { return A * x + B * u + c; }
  Polytope InvariantSet() const { return {invariant, invariant_constraints}; }
};

// A named action on a physics world, performed with a reset ("attach: ball").
struct WorldAction {
  enum class Verb { kAttach, kDetach };
  Verb verb = Verb::kAttach;
  std::string object;  // a body name of the scene's world
};

// "attach" / "detach", as scene files spell them.
const char* ToString(WorldAction::Verb verb);
// False (and `verb` unchanged) when `text` names no verb.
bool ParseVerb(const std::string& text, WorldAction::Verb& verb);

// x+ = map * x + offset, and actions for a physics world.
struct Reset {
  Matrix map;
  Vector offset;
  std::vector<WorldAction> actions;

  Vector Apply(const Vector& x) const { return map * x + offset; }
};

struct Transition {
  int from = -1;
  int to = -1;
  // Conjunction of linear constraints, intersected with the source invariant.
  std::vector<LinearConstraint> guard_constraints;
  Reset reset;
};

struct Task {
  int initial_location = -1;
  Vector initial_state;
  int final_location = -1;
  Box final_set;
};

struct HybridAutomaton {
  std::string name;
  std::vector<StateVariable> variables;
  std::vector<Input> inputs;
  std::vector<Location> locations;
  std::vector<Transition> transitions;
  Task task;

  int StateDimension() const { return static_cast<int>(variables.size()); }
  int InputDimension() const { return static_cast<int>(inputs.size()); }
  // The guard set g((z_i, z_j)): its constraints within the source invariant.
  Polytope Guard(int transition) const;
  Vector InputLimits() const;
  // Index of a location or variable by name; -1 if there is none.
  int FindLocation(const std::string& name) const;
  int FindVariable(const std::string& name) const;
  // Transition name as the paper writes it: "12" for z1 -> z2 when locations are
  // named z<i>; otherwise "<from>-<to>".
  std::string TransitionLabel(int transition) const;
};

// Checks dimensions and indices of an automaton alone. Scenes are checked by
// scenes::Validate (scenes/validate.h), which names field paths; this guards automata
// that tests build without a scene. Throws std::invalid_argument naming the problem.
void Validate(const HybridAutomaton& automaton);

}  // namespace anticipate::sim
