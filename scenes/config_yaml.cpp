// The `learning:` section of a scene file, read through the settings' one declared
// list (LearnerConfig::Serialize): each setting by its place in the tree
// (`trainer: {trials: 20}`) or by its flat name (`trials: 20`), set through
// learning::SetSettings so that a file and `--set` follow the same rules.
#include <charconv>
#include <map>
#include <optional>
#include <set>

#include "scenes/scene_yaml.h"

namespace anticipate::scenes {
namespace {

std::string Text(double v) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

// The field at a dotted path below `section` (absent where any part is). Recursive:
// assigning one YAML::Node to another would rewrite the document (yaml-cpp's
// operator= assigns through the reference).
Field At(const Field& section, const std::string& path) {
  const std::size_t dot = path.find('.');
  if (dot == std::string::npos) return section.Child(path);
  const Field head = section.Child(path.substr(0, dot));
  return head.Present() ? At(head, path.substr(dot + 1)) : head;
}

// The keys each level of the tree allows: "" for the section itself.
std::map<std::string, std::set<std::string>> TreeKeys() {
  std::map<std::string, std::set<std::string>> keys;
  for (const auto& s : learning::Settings(learning::LearnerConfig{})) {
    std::string prefix;
    std::size_t start = 0;
    for (std::size_t dot = s.name.find('.'); ; dot = s.name.find('.', start)) {
      const std::string part = s.name.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
      keys[prefix].insert(part);
      if (dot == std::string::npos) break;
      prefix += (prefix.empty() ? "" : ".") + part;
      start = dot + 1;
    }
  }
  return keys;
}

// Checks every key of `section` (a preset's or the whole section) against the tree.
void CheckKeys(const Field& section, bool top) {
  const auto tree = TreeKeys();
  for (const auto& [prefix, names] : tree) {
    const Field f = prefix.empty() ? section : At(section, prefix);
    if (!f.Present()) continue;
    std::vector<std::string> allowed(names.begin(), names.end());
    if (prefix.empty()) {
      for (const std::string& a : learning::SettingAliases()) allowed.push_back(a);
      if (top) for (const std::string& p : learning::PresetNames()) allowed.push_back(p);
    }
    f.Keys(allowed);
  }
  if (!top)
    for (const std::string& preset : learning::PresetNames())
      if (section.Child(preset).Present()) section.Fail("configurations do not nest");
}

struct Written {
  std::string name;  // as written: a path or a flat name
  std::string text;
  Field field;
};

// What `section` writes, each setting once (its path or its flat name, not both).
std::vector<Written> WrittenSettings(const Field& section) {
  std::vector<Written> out;
  std::map<std::string, std::string> by_path;  // path -> the name it was written as
  auto add = [&](const std::string& name, const std::string& path, const std::string& type, const Field& f) {
    if (const auto it = by_path.find(path); it != by_path.end())
      f.Fail("sets learner setting '" + path + "' a second time (also as '" + it->second + "')");
    by_path[path] = name;
    std::string text;
    if (type == "double") text = Text(f.Number());
    else if (type == "int") text = std::to_string(f.Integer(0, 10000000));
    else if (type == "bool") text = f.Bool() ? "true" : "false";
    else text = f.String();
    out.push_back({name, text, f});
  };
  for (const auto& s : learning::Settings(learning::LearnerConfig{})) {
    if (const Field nested = At(section, s.name); nested.Present()) add(s.name, s.name, s.type, nested);
    if (!s.alias.empty())
      if (const Field flat = section.Child(s.alias); flat.Present()) add(s.alias, s.name, s.type, flat);
  }
  for (const std::string& alias : learning::ChoiceAliases()) {
    const std::string path = learning::SettingPath(alias);
    // A flat boolean that chose what is now one named value; the pair that spelt the
    // subgoal policy may both be written.
    if (const Field flat = section.Child(alias); flat.Present()) {
      const bool policy_pair = path == "subgoals.policy" && by_path.count(path) && by_path[path] != "subgoals.policy";
      if (!policy_pair && by_path.count(path))
        flat.Fail("sets learner setting '" + path + "' a second time (also as '" + by_path[path] + "')");
      by_path[path] = alias;
      out.push_back({alias, flat.Bool() ? "true" : "false", flat});
    }
  }
  return out;
}

void ReadConfig(const Field& section, bool top, learning::LearnerConfig& c) {
  CheckKeys(section, top);
  const std::vector<Written> written = WrittenSettings(section);
  std::vector<std::pair<std::string, std::string>> settings;
  for (const Written& w : written) settings.emplace_back(w.name, w.text);
  // Each section is checked as it is read, so the message names the section, at the
  // setting's own line where this section gives it.
  try {
    learning::SetSettings(c, settings);
  } catch (const learning::SettingError& e) {
    for (const Written& w : written)
      if (learning::SettingPath(w.name) == e.setting()) w.field.Fail(e.what());
    section.Fail(e.what());
  } catch (const std::invalid_argument& e) {
    section.Fail(e.what());
  }
}

// Where and by which name `section` writes the setting at `path` (nothing if it does not).
std::optional<Written> WrittenAt(const Field& section, const std::string& path) {
  if (!section.Present()) return std::nullopt;
  for (Written& w : WrittenSettings(section))
    if (learning::SettingPath(w.name) == path) return std::move(w);
  return std::nullopt;
}

}  // namespace

void ReadLearning(const Field& f, SceneSpec& spec) {
  // The top-level keys go to every preset, then each preset's own section.
  for (const std::string& preset : learning::PresetNames()) ReadConfig(f, true, spec.configs.at(preset));
  for (const std::string& preset : learning::PresetNames())
    if (f.Child(preset).Present()) ReadConfig(f.Child(preset), false, spec.configs.at(preset));
  // A dependent setting (one nested in a group that acts only under another's value)
  // written where its condition does not hold is refused at its line: in a preset's
  // own section for that preset, at the top level where it acts under no preset.
  std::map<std::string, int> unmet_presets;  // path -> presets where its condition fails
  for (const std::string& preset : learning::PresetNames())
    for (const auto& d : learning::UnmetDependencies(spec.configs.at(preset))) {
      ++unmet_presets[d.setting];
      if (const auto own = WrittenAt(f.Child(preset), d.setting))
        own->field.Fail(preset + " configuration: " + learning::DependencyMessage(d, own->name));
    }
  for (const std::string& preset : learning::PresetNames())
    for (const auto& d : learning::UnmetDependencies(spec.configs.at(preset))) {
      const auto top = WrittenAt(f, d.setting);
      if (top && unmet_presets[d.setting] == static_cast<int>(learning::PresetNames().size()))
        top->field.Fail(learning::DependencyMessage(d, top->name) + " in every configuration");
    }
  for (const std::string& preset : learning::PresetNames()) learning::ApplyDependencies(spec.configs.at(preset), {});
}

}  // namespace anticipate::scenes
