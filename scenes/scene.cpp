#include "scenes/scene.h"

#include <stdexcept>

#include "scenes/validate.h"

namespace anticipate::scenes {
namespace {

// An input that no flow and no joint motor uses changes nothing a run does, but every
// step, control law and LQR prior pays for it (cubic in the inputs: 5,000 unused
// inputs made one solve take 107 s). The compiled automaton drops such inputs; the
// spec keeps them, so WriteSceneYaml still writes the file as it was.
void DropUnusedInputs(sim::HybridAutomaton& ha, sim::WorldSpec& world) {
  const int m = ha.InputDimension();
  std::vector<bool> used(m, false);
  for (const sim::Location& z : ha.locations)
    for (int j = 0; j < m; ++j) used[j] = used[j] || !z.B.col(j).isZero(0.0);
  if (world.present)
    for (const sim::JointSpec& joint : world.joints) used[joint.motor.input] = true;
  std::vector<int> kept;
  for (int j = 0; j < m; ++j)
    if (used[j]) kept.push_back(j);
  if (kept.empty()) kept.push_back(0);  // an automaton has at least one input
  if (static_cast<int>(kept.size()) == m) return;
  std::vector<int> index(m, -1);
  std::vector<sim::Input> inputs;
  for (std::size_t k = 0; k < kept.size(); ++k) {
    index[kept[k]] = static_cast<int>(k);
    inputs.push_back(ha.inputs[kept[k]]);
  }
  ha.inputs = std::move(inputs);
  for (sim::Location& z : ha.locations) {
    sim::Matrix b(z.B.rows(), static_cast<long>(kept.size()));
    for (std::size_t k = 0; k < kept.size(); ++k) b.col(static_cast<long>(k)) = z.B.col(kept[k]);
    z.B = std::move(b);
  }
  if (world.present)
    for (sim::JointSpec& joint : world.joints) joint.motor.input = index[joint.motor.input];
}

}  // namespace

SceneSpec EmptySceneSpec(const std::string& name) {
  SceneSpec spec;
  spec.name = name;
  spec.automaton.name = name;
  for (const std::string& preset : learning::PresetNames()) spec.configs[preset] = learning::PresetConfig(preset);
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
  DropUnusedInputs(scene->automaton, scene->world);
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
