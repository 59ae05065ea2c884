#include "scenes/scene_loader.h"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>

#include "scenes/scene_yaml.h"

namespace anticipate::scenes {

SceneSpec LoadSceneSpecFromString(const std::string& text, const std::string& origin) {
  YAML::Node node;
  try {
    node = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    std::ostringstream out;
    out << origin << ":" << e.mark.line + 1 << ": not valid YAML: " << e.msg;
    throw SceneError(out.str());
  }
  YamlContext context(origin);
  const Field root(node, "", &context, 1);
  if (!node || node.IsNull()) root.Fail("the file is empty");
  root.Keys({"name", "description", "parameters", "variables", "inputs", "invariant", "locations", "transitions",
             "task", "learning", "world"});
  SceneSpec spec = EmptySceneSpec(root.Required("name").String());
  if (root.Child("description").Present()) spec.description = root.Child("description").String();
  if (root.Child("parameters").Present())
    for (const auto& [key, value] : root.Child("parameters").Entries()) {
      if (key == "pi") value.Fail("'pi' is built in and cannot be redefined");
      context.parameters[key] = value.Number();
    }
  ReadAutomaton(root, spec);
  if (root.Child("learning").Present()) ReadLearning(root.Child("learning"), spec);
  if (root.Child("world").Present()) ReadWorld(root.Child("world"), spec);
  // Each part was checked as it was read, so errors come in file order; the whole
  // spec once more for what no part read checks (the two configurations exist),
  // still with file:line messages.
  context.Check(Validate(spec));
  return spec;
}

std::shared_ptr<const Scene> LoadSceneFromString(const std::string& text, const std::string& origin) {
  return Compile(LoadSceneSpecFromString(text, origin), origin);
}

std::shared_ptr<const Scene> LoadScene(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw SceneError(path + ": cannot open the scene file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return LoadSceneFromString(buffer.str(), path);
}

}  // namespace anticipate::scenes
