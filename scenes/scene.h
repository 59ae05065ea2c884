#pragma once
// A compiled scene: a validated SceneSpec with what every run needs built once (the
// subgoal automaton). Immutable; runs share one through std::shared_ptr<const Scene>.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "learning/learner_config.h"
#include "learning/subgoal_automaton.h"
#include "scenes/scene_error.h"
#include "scenes/scene_spec.h"
#include "sim/hybrid_automaton.h"
#include "sim/world.h"

namespace anticipate::scenes {

struct Scene {
  std::string path;  // the origin given to Compile (a file name for LoadScene)
  std::string name;
  std::string description;
  // The spec's automaton and world, less the inputs no flow and no joint motor uses
  // (they would change nothing but the cost; the motors' input indices follow).
  sim::HybridAutomaton automaton;
  sim::WorldSpec world;  // world.present is false without a `world:` section
  learning::SubgoalAutomaton sga;  // BuildSubgoalAutomaton(automaton), built once
  std::map<std::string, learning::LearnerConfig> configs;  // "paper", "default"
  SceneSpec spec;  // what it was compiled from, for WriteSceneYaml

  // Throws std::invalid_argument naming `name` and the known ones.
  const learning::LearnerConfig& Config(const std::string& name) const;
  std::vector<std::string> ConfigNames() const;
};

// Validates `spec` (scenes/validate.h) and builds the scene. Throws SceneError
// "<origin>: path: message" for the first issue. `origin` names the spec in messages
// and becomes Scene::path.
std::shared_ptr<const Scene> Compile(SceneSpec spec, const std::string& origin);

}  // namespace anticipate::scenes
