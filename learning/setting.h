#pragma once
// How a component declares its settings. Each component owns a settings struct (the
// upper layer UpperLayerSettings, the subgoal policy SubgoalSettings, the value
// function ValueSettings, the subtask trainer TrainerSettings, the TD rule TdSettings,
// the Run BudgetSettings) with
//
//   template <class V> void Serialize(V& v) {
//     v.Visit("trials", trials, "what it is, unit", "trials");   // leaf, flat alias
//     v.Group("sequence", sequence, "policy", {"sequence"});      // acts only where
//   }                                                              // policy = sequence
//   void Validate() const;  // throws SettingError naming the setting's path
//
// LearnerConfig nests them; SettingsVisitor turns the nesting into dotted paths
// ("subgoals.sequence.candidates") so that every archive (the YAML reader, --set, the
// JSON of summary.json, the settings table) sees one flat stream of leaves, each with
// its path, doc, old flat name (an alias that keeps working) and the condition it acts
// under. A leaf of a conditional group is a dependent setting: it lives inside what it
// depends on, and ApplyDependencies refuses one written where its condition is false.
#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace anticipate::learning {

// A setting out of range or in a combination that means nothing, naming it (its path)
// so that a scene file's message is at the setting's own line and field.
class SettingError : public std::invalid_argument {
 public:
  SettingError(std::string setting, const std::string& what)
      : std::invalid_argument(what), setting_(std::move(setting)) {}
  const std::string& setting() const { return setting_; }

 private:
  std::string setting_;
};

// Throws SettingError for `path` unless `ok`: "learner setting 'path' = value is out of
// range (rule)".
inline void RequireSetting(bool ok, const char* path, double value, const char* rule) {
  if (ok) return;
  std::ostringstream out;
  out << "learner setting '" << path << "' = " << value << " is out of range (" << rule << ")";
  throw SettingError(path, out.str());
}

// Throws SettingError unless `value` is one of `names` (a named choice).
void RequireChoice(const char* path, const std::string& value, const std::vector<std::string>& names);

// A group acts only where the setting at `path` has one of `values` (bools as
// "true"/"false").
struct SettingCondition {
  std::string path;
  std::vector<std::string> values;
};

// What an archive learns of one leaf besides its value.
struct SettingInfo {
  std::string path;                // "trainer.max_trials"
  const char* doc;                 // meaning and unit
  const char* alias;               // the flat name it had before the settings nested, or nullptr
  const SettingCondition* when;    // the innermost condition it acts under, or nullptr;
                                   // valid only during the Visit call (copy it to keep it)
};

// Walks a component's Serialize for an archive with `Visit(const SettingInfo&, T&)`.
template <class Archive>
class SettingsVisitor {
 public:
  explicit SettingsVisitor(Archive& archive) : archive_(archive) {}

  template <class T>
  void Visit(const char* name, T& field, const char* doc, const char* alias = nullptr) {
    SettingInfo info{prefix_ + name, doc, alias, nullptr};
    // The innermost condition not on this very leaf (a group's own switch is not
    // conditional on itself).
    for (auto it = conditions_.rbegin(); it != conditions_.rend(); ++it)
      if (it->path != info.path) {
        info.when = &*it;
        break;
      }
    archive_.Visit(info, field);
  }

  template <class Settings>
  void Group(const char* name, Settings& group) {
    const std::string outer = prefix_;
    prefix_ += std::string(name) + ".";
    group.Serialize(*this);
    prefix_ = outer;
  }

  // `when` is relative to this scope ("policy", or "model_prior.enabled").
  template <class Settings>
  void Group(const char* name, Settings& group, const char* when, std::vector<std::string> values) {
    conditions_.push_back({prefix_ + when, std::move(values)});
    Group(name, group);
    conditions_.pop_back();
  }

 private:
  Archive& archive_;
  std::string prefix_;
  std::vector<SettingCondition> conditions_;  // the open conditional groups, outermost first
};

}  // namespace anticipate::learning
