#pragma once
// The parts of a scene file (internal to scenes/): each reads its sections into the
// spec, resolving names through the context, and checks the part it read with
// Validate(spec, part) so that errors come in file order.
#include "scenes/scene_spec.h"
#include "scenes/yaml_field.h"

namespace anticipate::scenes {

// variables, inputs, invariant, locations, transitions, task (scenes/automaton_yaml.cpp).
void ReadAutomaton(const Field& root, SceneSpec& spec);
// world: (scenes/world_yaml.cpp).
void ReadWorld(const Field& world, SceneSpec& spec);
// learning: {<shared settings>, paper: {...}, default: {...}} (scenes/config_yaml.cpp).
void ReadLearning(const Field& learning, SceneSpec& spec);

}  // namespace anticipate::scenes
