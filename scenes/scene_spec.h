#pragma once
// A scene as plain data: what a scene file says, after the YAML layer has resolved
// names to indices and parameters to numbers. Build one in code (generators, tests)
// or read one from a file; either way Compile() (scenes/scene.h) checks it with the
// same Validate() (scenes/validate.h).
#include <map>
#include <string>

#include "learning/learner_config.h"
#include "sim/hybrid_automaton.h"
#include "sim/world.h"

namespace anticipate::scenes {

struct SceneSpec {
  std::string name;
  std::string description;
  sim::HybridAutomaton automaton;  // automaton.name is `name`
  sim::WorldSpec world;            // world.present is false without a `world:` section
  // The named learner configurations: "paper" (the paper's text and numbers) and
  // "default" (the configuration that solves reliably); both are required.
  std::map<std::string, learning::LearnerConfig> configs;
};

// A spec with the two presets and nothing else: the start for scenes built in code.
SceneSpec EmptySceneSpec(const std::string& name);

}  // namespace anticipate::scenes
