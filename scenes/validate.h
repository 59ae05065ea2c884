#pragma once
// Every semantic check of a scene (ranges, dimensions, indices, non-empty guards,
// states inside invariants, joint rules, observed variables, ...), on the plain spec.
// Files and specs built in code get the same checks and the same messages; the YAML
// layer only turns an issue's field path into "file:line: path: message".
#include <string>
#include <vector>

#include "scenes/scene_spec.h"

namespace anticipate::scenes {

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

// A box over the state variables: one finite, non-empty interval per variable;
// issues at "<path>.<variable name>".
std::vector<ValidationIssue> ValidateBox(const sim::Box& box, const std::vector<sim::StateVariable>& variables,
                                         const std::string& path);

}  // namespace anticipate::scenes
