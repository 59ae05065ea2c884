#pragma once
// Loads a scene file (YAML; schema in scenes/README.md): the hybrid automaton, the
// task and the learner's settings. Validates everything; a bad file throws a
// SceneError whose message names the file, the line, the field and the value.
#include <stdexcept>
#include <string>

#include "learning/learner_config.h"
#include "sim/hybrid_automaton.h"
#include "sim/world.h"

namespace anticipate::scenes {

class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A loaded scene. Never changes while runs use it; many runs may share one.
struct Scene {
  std::string path;  // as given to LoadScene
  std::string name;
  std::string description;
  sim::HybridAutomaton automaton;
  sim::WorldSpec world;  // world.present is false without a `world:` section
  learning::LearnerConfig paper_config;    // the paper's text and numbers
  learning::LearnerConfig default_config;  // the configuration that solves reliably

  const learning::LearnerConfig& Config(const std::string& which) const;  // "paper" | "default"
};

Scene LoadScene(const std::string& path);
// `origin` names the text in messages (a file name, or "<inline>").
Scene LoadSceneFromString(const std::string& text, const std::string& origin = "<inline>");

}  // namespace anticipate::scenes
