#include "scenes/scene_loader.h"

#include <yaml-cpp/yaml.h>

#include <yaml-cpp/depthguard.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "scenes/scene_yaml.h"

namespace anticipate::scenes {

namespace {

SceneSpec ReadSpec(const YAML::Node& node, YamlContext& context);

int LineOf(const YAML::Mark& mark, int fallback) { return mark.line >= 0 ? mark.line + 1 : fallback; }

}  // namespace

SceneSpec LoadSceneSpecFromString(const std::string& text, const std::string& origin) {
  if (text.size() > SceneLimits::kFileBytes)
    throw SceneError(origin + ": " + std::to_string(text.size()) + " bytes, larger than the limit of " +
                     std::to_string(SceneLimits::kFileBytes) + " bytes for a scene file");
  YAML::Node node;
  try {
    node = YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    throw SceneError(Printable(origin + ":" + std::to_string(LineOf(e.mark, 1)) + ": not valid YAML: nested deeper than " +
                               std::to_string(e.depth() - 1) + " levels, the YAML reader's limit"));
  } catch (const YAML::Exception& e) {
    throw SceneError(Printable(origin + ":" + std::to_string(LineOf(e.mark, 1)) + ": not valid YAML: " + e.msg));
  }
  YamlContext context(origin);
  try {
    return ReadSpec(node, context);
  } catch (const YAML::Exception& e) {
    // The reader checks node types before converting, so this is a backstop: the
    // library's own message, still with the file, line and the field being read.
    context.Fail(LineOf(e.mark, context.last_line()), context.last_path(), "YAML error: " + e.msg);
  }
}

namespace {

SceneSpec ReadSpec(const YAML::Node& node, YamlContext& context) {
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
  // Each part was checked as it was read, so errors come in file order; the parts
  // after the automaton once more for what no part read checks (the two
  // configurations exist), still with file:line messages. (Not the automaton again:
  // its guard checks are one LP each, and Compile checks the whole spec anyway.)
  for (const ScenePart part : {ScenePart::kWorld, ScenePart::kLearning}) context.Check(Validate(spec, part));
  return spec;
}

}  // namespace

std::shared_ptr<const Scene> LoadSceneFromString(const std::string& text, const std::string& origin) {
  return Compile(LoadSceneSpecFromString(text, origin), origin);
}

std::string ReadSceneFile(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (!fs::exists(status))
    throw SceneError(Printable(path + ": cannot open the scene file: " +
                               (error ? error.message() : std::string("no such file"))));
  // Only regular files: a directory reads as nothing, /dev/zero never ends.
  if (fs::is_directory(status)) throw SceneError(Printable(path + ": is a directory, not a scene file"));
  if (!fs::is_regular_file(status)) throw SceneError(Printable(path + ": not a regular file"));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(Printable(path + ": cannot open the scene file"));
  // Read at most one byte past the limit, whatever the size the file claims.
  std::string text(SceneLimits::kFileBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > SceneLimits::kFileBytes)
    throw SceneError(Printable(path + ": larger than the limit of " + std::to_string(SceneLimits::kFileBytes) +
                               " bytes for a scene file"));
  return text;
}

std::shared_ptr<const Scene> LoadScene(const std::string& path) { return LoadSceneFromString(ReadSceneFile(path), path); }

}  // namespace anticipate::scenes
