#include "scenes/scene.h"

#include <stdexcept>

#include "scenes/validate.h"

namespace anticipate::scenes {

SceneSpec EmptySceneSpec(const std::string& name) {
  SceneSpec spec;
  spec.name = name;
  spec.automaton.name = name;
  spec.configs["paper"] = learning::PaperConfig();
  spec.configs["default"] = learning::DefaultConfig();
  return spec;
}

std::shared_ptr<const Scene> Compile(SceneSpec spec, const std::string& origin) {
  const std::vector<ValidationIssue> issues = Validate(spec);
  if (!issues.empty())
    throw SceneError(origin + ": " + (issues.front().path.empty() ? "(top level)" : issues.front().path) + ": " +
                     issues.front().message);
  auto scene = std::make_shared<Scene>();
  scene->path = origin;
  scene->name = spec.name;
  scene->description = spec.description;
  scene->automaton = spec.automaton;
  scene->world = spec.world;
  scene->configs = spec.configs;
  scene->sga = learning::BuildSubgoalAutomaton(scene->automaton);
  scene->spec = std::move(spec);
  return scene;
}

const learning::LearnerConfig& Scene::Config(const std::string& name) const {
  const auto it = configs.find(name);
  if (it != configs.end()) return it->second;
  std::string known;
  for (const auto& n : ConfigNames()) known += std::string(known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown configuration '" + name + "' (expected one of: " + known + ")");
}

std::vector<std::string> Scene::ConfigNames() const {
  std::vector<std::string> names;
  for (const auto& [name, config] : configs) names.push_back(name);
  return names;
}

}  // namespace anticipate::scenes
