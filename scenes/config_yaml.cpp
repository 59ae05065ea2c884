// The `learning:` section of a scene file, read through LearnerConfig::Serialize so
// that the keys are the settings' one declared list.
#include "scenes/scene_yaml.h"

namespace anticipate::scenes {
namespace {

struct KeyArchive {
  std::vector<std::string>* keys;
  template <class T>
  void Visit(const char* name, const T&, const char*) { keys->push_back(name); }
};

struct YamlArchive {
  const Field& section;
  template <class T>
  void Visit(const char* name, T& value, const char*) {
    const Field f = section.Child(name);
    if (f.Present()) Read(f, value);
  }
  static void Read(const Field& f, double& v) { v = f.Number(); }
  static void Read(const Field& f, int& v) { v = f.Integer(0, 10000000); }
  static void Read(const Field& f, bool& v) { v = f.Bool(); }
  static void Read(const Field& f, std::string& v) { v = f.String(); }
};

void ReadConfig(const Field& f, learning::LearnerConfig& c) {
  std::vector<std::string> keys = learning::PresetNames();
  KeyArchive names{&keys};
  c.Serialize(names);
  f.Keys(keys);
  if (f.path() != "learning")
    for (const std::string& preset : learning::PresetNames())
      if (f.Child(preset).Present()) f.Fail("configurations do not nest");
  YamlArchive archive{f};
  c.Serialize(archive);
  // A file that raises `trials` alone keeps max_trials >= trials.
  if (c.max_trials < c.trials) c.max_trials = c.trials;
  // Each section is checked as it is read, so the message names the section.
  try {
    c.Validate();
  } catch (const learning::SettingError& e) {
    // At the setting's own line where this section gives it.
    const Field setting = f.Child(e.setting());
    (setting.Present() ? setting : f).Fail(e.what());
  } catch (const std::invalid_argument& e) {
    f.Fail(e.what());
  }
}

// After every section of a preset is read: the switches that act only under another
// follow it, and one the file sets on under a switch it leaves off is refused at its
// line (the preset's own section first).
void ApplyDependencies(const Field& f, const char* preset, learning::LearnerConfig& c) {
  const Field own = f.Child(preset);
  std::vector<std::string> named;
  for (const auto& d : learning::SettingDependencies())
    if (f.Child(d.setting).Present() || (own.Present() && own.Child(d.setting).Present())) named.push_back(d.setting);
  try {
    learning::ApplyDependencies(c, named);
  } catch (const learning::SettingError& e) {
    const Field at = own.Present() && own.Child(e.setting()).Present() ? own.Child(e.setting()) : f.Child(e.setting());
    at.Fail(std::string(preset) + " configuration: " + e.what());
  }
}

}  // namespace

void ReadLearning(const Field& f, SceneSpec& spec) {
  // The top-level keys go to every preset, then each preset's own section.
  for (const std::string& preset : learning::PresetNames()) ReadConfig(f, spec.configs.at(preset));
  for (const std::string& preset : learning::PresetNames())
    if (f.Child(preset).Present()) ReadConfig(f.Child(preset), spec.configs.at(preset));
  for (const std::string& preset : learning::PresetNames())
    ApplyDependencies(f, preset.c_str(), spec.configs.at(preset));
}

}  // namespace anticipate::scenes
