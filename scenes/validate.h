#pragma once
// Every semantic check of a scene (ranges, dimensions, indices, non-empty guards,
// states inside invariants, joint rules, observed variables, ...), on the plain spec.
// Files and specs built in code get the same checks and the same messages; the YAML
// layer only turns an issue's field path into "file:line: path: message".
#include <cstddef>
#include <string>
#include <vector>

#include "scenes/scene_spec.h"

namespace anticipate::scenes {

// Limits on a scene's size and numbers. Scene files are untrusted input: within these
// limits any scene checks in well under a second, and no bound or coefficient is large
// enough to overflow the learner's quadratic costs and rewards (a bound of 1e308 made
// value iteration see non-finite rewards). docs/limits.md.
struct SceneLimits {
  static constexpr std::size_t kFileBytes = 1 << 20;  // a scene file, in bytes
  static constexpr std::size_t kVariables = 32;
  static constexpr std::size_t kInputs = 32;
  static constexpr std::size_t kLocations = 1000;     // `anticipate chain 1000` is the largest generated scene
  static constexpr std::size_t kTransitions = 2000;
  // Edges of the subgoal automaton: the sum over locations of (transitions in) x
  // (transitions out), which one hub location makes quadratic.
  static constexpr std::size_t kSubgoalEdges = 20000;
  static constexpr std::size_t kConstraints = 64;     // per polytope: a guard, a location's `constraints`
  static constexpr std::size_t kBodies = 64;
  static constexpr std::size_t kJoints = 64;
  // |value| of every finite bound (intervals, constraint lo/hi, input max) and every
  // flow, reset and constraint coefficient, in the scene's own units.
  static constexpr double kMagnitude = 1e6;
  // Lower ends, in physical terms: below them a number is no longer a measure of the
  // scene but a way to overflow something (an input bound of 1e-30 put costs of 1e30
  // into the sequence LP, which CLP aborts on).
  static constexpr double kInputMin = 1e-6;           // input `max`, the input's units
  static constexpr double kToleranceMin = 1e-9;       // a variable's reach_tolerance, its units
  // The world (SI units): a tabletop, not the solar system.
  static constexpr double kWorldTimeStepMin = 1e-5;   // s, world.time_step (upper end 0.1 s)
  static constexpr double kWorldTimeStepMax = 0.1;
  static constexpr double kPhysicsStepsPerControl = 1000;  // learning time_step / world.time_step
  static constexpr double kWorldExtent = 1e3;         // m: |position|, |anchor|, |camera|, |table top|
  static constexpr double kSizeMin = 1e-4;            // m: body and table sizes
  static constexpr double kSizeMax = 1e3;
  static constexpr double kMassMin = 1e-4;            // kg: a body's mass, unless 0 (static)
  static constexpr double kMassMax = 1e5;
  static constexpr double kGravityMax = 1e3;          // m/s^2, each component
  static constexpr double kFrictionMax = 100;         // Coulomb coefficient
  static constexpr double kForceMax = 1e7;            // N or N m: a motor's max_force
  static constexpr double kYawMax = 1e3;              // rad
  static constexpr double kJointLimitMax = 1e30;      // m or rad: the "no limit" default
};

struct ValidationIssue {
  std::string path;     // the field as a scene file spells it: "task.initial.state", "transitions[2].guard[0]"
  std::string message;  // what is wrong, with the value
};

// The parts of a spec, in the order they are checked. A part's checks assume that
// the parts before it are valid (a guard is only sampled once its location's
// invariant is a box of the right size).
enum class ScenePart { kVariables, kInputs, kLocations, kTransitions, kTask, kWorld, kLearning };

// The issues of one part (empty: valid), in field order.
std::vector<ValidationIssue> Validate(const SceneSpec& spec, ScenePart part);

// All parts in order, stopping after the first part that has issues.
std::vector<ValidationIssue> Validate(const SceneSpec& spec);

// Empty, or why `config` cannot be executed on `world`: its control step would take
// more than SceneLimits::kPhysicsStepsPerControl fixed physics steps. For scenes and
// for `--set time_step=...`.
std::string PhysicsBudgetIssue(const sim::WorldSpec& world, const learning::LearnerConfig& config);

// A box over the state variables: one finite, non-empty interval per variable;
// issues at "<path>.<variable name>".
std::vector<ValidationIssue> ValidateBox(const sim::Box& box, const std::vector<sim::StateVariable>& variables,
                                         const std::string& path);

}  // namespace anticipate::scenes
