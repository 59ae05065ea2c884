#pragma once
// The learner's settings, one tree of the components' own settings, and the presets:
// PaperConfig() follows the paper's text and numbers wherever it gives them;
// DefaultConfig() is the configuration that solves reliably. Each deviation from
// the paper is one named setting, documented in docs/deviations.md.
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "learning/budget.h"
#include "learning/setting.h"
#include "learning/subgoal_settings.h"
#include "learning/td_settings.h"
#include "learning/trainer_settings.h"
#include "learning/upper_layer_settings.h"
#include "learning/value_settings.h"

namespace anticipate::learning {

// Every tunable of the hierarchical learner is a leaf of one component's settings
// (learning/setting.h says how they nest and are visited):
//   budget.    BudgetSettings      learning/budget.h            the Run (Alg. 3)
//   upper.     UpperLayerSettings  learning/upper_layer_settings.h  the upper layer (Alg. 1)
//   subgoals.  SubgoalSettings     learning/subgoal_settings.h  the subgoal policy (Eq. 9)
//   value.     ValueSettings       learning/value_settings.h    the value function
//   trainer.   TrainerSettings     learning/trainer_settings.h  the subtask trainer (Alg. 2)
//   td.        TdSettings          learning/td_settings.h       the TD rule (Doya 2000)
struct LearnerConfig {
  std::string name = "default";  // which preset this is (PresetNames()); not a setting

  BudgetSettings budget;
  UpperLayerSettings upper;
  SubgoalSettings subgoals;
  ValueSettings value;
  TrainerSettings trainer;
  TdSettings td;

  // Every leaf, in this order, through `a.Visit(const SettingInfo&, T& field)`: the YAML
  // reader, Settings(), SetSetting(), summary.json and docs/deviations.md's table all
  // walk this one list. The const overload hands the archive `const T&`.
  template <class Archive>
  void Serialize(Archive& a) {
    SettingsVisitor<Archive> v(a);
    Groups(v);
  }
  template <class Archive>
  void Serialize(Archive& a) const {
    ReadOnly<Archive> read_only{a};
    SettingsVisitor<ReadOnly<Archive>> v(read_only);
    const_cast<LearnerConfig&>(*this).Groups(v);  // ReadOnly never writes
  }

  // Each component's Validate, then the rules across components. Throws SettingError
  // naming the setting's path and value.
  void Validate() const;
  // Control steps of one trial (trial_seconds / time_step) at most.
  static constexpr double kMaxStepsPerTrial = 1e6;

 private:
  template <class Archive>
  struct ReadOnly {
    Archive& a;
    template <class T>
    void Visit(const SettingInfo& info, T& field) { a.Visit(info, static_cast<const T&>(field)); }
  };
  template <class V>
  void Groups(V& v) {
    v.Group("budget", budget);
    v.Group("upper", upper);
    v.Group("subgoals", subgoals);
    v.Group("value", value);
    v.Group("trainer", trainer);
    v.Group("td", td);
  }
};

// One setting as plain text, for JSON, tables and `--set` (learning/ stays free of
// any serialisation library).
struct Setting {
  std::string name;   // its path in the tree, "trainer.max_trials"
  std::string type;   // "bool", "int", "double" or "string"
  std::string value;  // bools true/false, doubles in the shortest form that reads back exactly
  std::string doc;
  std::string alias;  // the flat name it had before the settings nested ("max_trials"), or ""
  std::string when;   // "subgoals.policy = sequence" where it acts only under that, or ""
};

// Every setting of `config`, in Serialize order.
std::vector<Setting> Settings(const LearnerConfig& config);

// The flat names that keep working beside the paths (scene files, `--set`, Python's
// overrides): each leaf's own alias, and the old pairs of booleans that chose what is
// now one named value (reachable_candidates and sequence_subgoals -> subgoals.policy,
// model_routes -> upper.routes, parallel_batches -> trainer.batches).
std::vector<std::string> SettingAliases();
// Of those, the flat booleans that spell a named choice (each sets the choice's path).
std::vector<std::string> ChoiceAliases();
// The path `name` (a path or an alias) sets; "" for no setting.
std::string SettingPath(const std::string& name);

// Sets one setting from text (`--set name=value`; `name` a path or an alias), then
// Validate()s. Throws std::invalid_argument naming the name and the value when the
// name is unknown (the message lists the known paths), the whole text does not parse
// as the setting's type (bools: true/false/1/0), or the result is out of range
// (Validate's message). `config` is unchanged when it throws. Setting
// `trainer.trials` above max_trials raises max_trials with it, as a scene file's
// `trials:` does.
void SetSetting(LearnerConfig& config, const std::string& name, const std::string& value);

// Sets several, then Validate()s once (so that, as in a scene file, their order does
// not matter to the ranges that join two settings), with the same errors as SetSetting.
// Where two flat names spell one choice, reachable_candidates is applied after
// sequence_subgoals, so that either order means what the pair of booleans meant.
void SetSettings(LearnerConfig& config, const std::vector<std::pair<std::string, std::string>>& settings);

// The settings that act only under another's value (the leaves of a conditional
// group), with the condition: `setting` acts only where `needs` is one of `values`.
struct SettingDependency {
  std::string setting;
  std::string needs;
  std::vector<std::string> values;
};
std::vector<SettingDependency> SettingDependencies();
// The dependent switches of `config` that are on where their condition does not hold
// (a number in a group that does not act acts nowhere, and is let be).
std::vector<SettingDependency> UnmetDependencies(const LearnerConfig& config);
// "learner setting 'measured_margins' (subgoals.sequence.measured_margins) acts only
// where 'subgoals.policy' = sequence ...", `written` as the user wrote the name.
std::string DependencyMessage(const SettingDependency& d, const std::string& written);

// Turns off every dependent switch whose condition does not hold, as the nesting
// means; throws SettingError (naming both settings) where such a switch is on and in
// `explicitly_set` (paths or aliases: a --set, or a key of a scene's learning:
// section), so that an invalid combination written down is refused, not silently
// changed.
void ApplyDependencies(LearnerConfig& config, const std::vector<std::string>& explicitly_set);

// `| setting | <preset>... | what |`, one row per setting and a column per preset in
// the given order, for docs/deviations.md.
std::string SettingsMarkdownTable(const std::vector<LearnerConfig>& presets);

// The paper's text, with each choice it leaves open fixed by a named reading
// (docs/deviations.md, "Readings of what the paper leaves open").
LearnerConfig PaperConfig();
// The paper read literally where it leaves choices open: Eq. 9 over whole guards, one
// grid of Gaussians over each location's invariant, reached within 0.01. It does not
// solve the paper's task (docs/deviations.md says why, measured).
LearnerConfig PaperLiteralConfig();
LearnerConfig DefaultConfig();
// Learning only: the default's hierarchy with TD from zero and no model of the plant
// (no model prior, no refit), with the TD settings chosen for that on the families'
// train splits (docs/deviations.md, "The learning preset").
LearnerConfig LearningConfig();

// Every scene has these presets, by name ("paper", "paper_literal", "default", "learning").
const std::vector<std::string>& PresetNames();
// Throws std::invalid_argument naming the known presets for an unknown name.
LearnerConfig PresetConfig(const std::string& name);

}  // namespace anticipate::learning
