#include "learning/learner_config.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <type_traits>
#include <sstream>
#include <stdexcept>

#include "learning/gain_actor.h"
#include "learning/td_learner.h"
#include "learning/td_update.h"
#include "learning/value_function.h"
#include "sim/names.h"

namespace anticipate::learning {

namespace {
std::string Join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += std::string(out.empty() ? "" : ", ") + n;
  return out;
}
bool In(double v, double lo, double hi) { return v >= lo && v <= hi; }  // false for NaN
}  // namespace

void RequireChoice(const char* path, const std::string& value, const std::vector<std::string>& names) {
  if (std::find(names.begin(), names.end(), value) == names.end())
    throw SettingError(path, std::string("learner setting '") + path + "' = '" + value + "' is unknown (" + Join(names) + ")");
}

// Every number has both ends, in physical terms: a value past them is no learner
// setting but a way to overflow a budget or a cost (trial_seconds 1e17 overflowed the
// step count to 0 steps, rbf_width 1e-300 made value iteration see NaN). The ends
// are listed in docs/limits.md. Each component checks its own; these are the rules
// that join two components' settings.
void LearnerConfig::Validate() const {
  budget.Validate();
  upper.Validate();
  subgoals.Validate();
  value.Validate();
  trainer.Validate();
  td.Validate();
  RequireSetting(td.time_step <= trainer.trial_seconds, "td.time_step", td.time_step, "1e-4..1 s and <= trainer.trial_seconds");
  // Control steps per trial: the rollout counts them in a long; past this a trial is
  // hours of wall time, not a trial.
  RequireSetting(trainer.trial_seconds / td.time_step <= kMaxStepsPerTrial, "trainer.trial_seconds", trainer.trial_seconds,
                 "at most 1e6 control steps of td.time_step per trial");
  RequireSetting(td.tau > td.time_step, "td.tau", td.tau, "td.time_step < tau <= 1e6 s");
  // The gain actor needs local features (ValueFunction::ActorSize); under auto it acts
  // where the location's approximator is the grid.
  if (GainActorOn(td) && value.approximator == "random_features")
    throw SettingError("td.policy", "learner setting 'td.policy' = gain_actor learns on local features: it needs "
                                    "'value.approximator' = rbf_grid or auto, not random_features");
  // The prior's V is the model's own LQR value: Eq. 7 on it is already the model's
  // optimal law, which a held input's map would bend.
  if (td.input_hold > 0 && value.model_prior.enabled)
  {
    std::ostringstream text;
    text << "learner setting 'td.input_hold' = " << td.input_hold
         << " reads Eq. 7 for a V learned from zero: it needs 'value.model_prior.enabled' = false";
    throw SettingError("td.input_hold", text.str());
  }
  // The model prior and the subtask layout split the quadratic reward's part that the
  // location cannot move off exactly; a distance has no such split.
  if (td.reward != "quadratic" && (value.model_prior.enabled || value.rbf.layout != "invariant"))
    throw SettingError("td.reward", "learner setting 'td.reward' = " + td.reward +
                                        " needs 'value.model_prior.enabled' = false and 'value.rbf.layout' = invariant");
}

void BudgetSettings::Validate() const {
  RequireSetting(max_iterations >= 1 && max_iterations <= 100000, "budget.max_iterations", max_iterations, "1..100000");
  RequireSetting(In(max_sim_seconds, 0, 1e9) && max_sim_seconds > 0, "budget.max_sim_seconds", max_sim_seconds, "0 < s <= 1e9");
}

void TdSettings::Validate() const {
  RequireSetting(In(time_step, 1e-4, 1), "td.time_step", time_step, "1e-4..1 s and <= trainer.trial_seconds");
  RequireSetting(In(tau, 0, 1e6) && tau > 0, "td.tau", tau, "td.time_step < tau <= 1e6 s");
  RequireSetting(In(eta, 0, 10) && eta > 0, "td.eta", eta, "0 < eta <= 10");
  RequireSetting(In(nu, 0, 1e6) && nu > 0, "td.nu", nu, "0 < nu <= 1e6");
  RequireChoice("td.update", update, TdUpdateNames());
  RequireChoice("td.reward", reward, RewardNames());
  RequireSetting(In(trace.time_constant, 1e-4, 1e3), "td.trace.time_constant", trace.time_constant, "1e-4..1e3 s");
  RequireSetting(In(trace.eta, 0, 1) && trace.eta > 0, "td.trace.eta", trace.eta, "0 < eta <= 1");
  RequireSetting(In(exploration.sigma, 0, 100), "td.exploration.sigma", exploration.sigma, "0 <= sigma <= 100");
  RequireSetting(In(exploration.time_constant, 0, 1e3) && exploration.time_constant > 0, "td.exploration.time_constant",
                 exploration.time_constant, "0 < time_constant <= 1e3 s");
  RequireChoice("td.policy", policy, PolicyNames());
  RequireChoice("td.exit", exit, ExitValueNames());
  RequireSetting(In(input_hold, 0, 100), "td.input_hold", input_hold, "0..100 rate times");
  RequireSetting(In(actor.eta, 0, 1e3), "td.actor.eta", actor.eta, "0 <= eta <= 1e3");
  RequireSetting(In(actor.sigma, 0, 10), "td.actor.sigma", actor.sigma, "0 <= sigma <= 10");
}

namespace {

std::string Text(bool v) { return v ? "true" : "false"; }
std::string Text(int v) { return std::to_string(v); }
// The shortest text that reads back to the same double (to_chars' guarantee).
std::string Text(double v) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}
std::string Text(const std::string& v) { return v; }

const char* TypeName(bool) { return "bool"; }
const char* TypeName(int) { return "int"; }
const char* TypeName(double) { return "double"; }
const char* TypeName(const std::string&) { return "string"; }

// Parses the whole of `text`; false when any of it is left over or it is no value.
bool Parse(const std::string& text, bool& out) {
  if (text == "true" || text == "1") out = true;
  else if (text == "false" || text == "0") out = false;
  else return false;
  return true;
}
bool Parse(const std::string& text, int& out) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, out);
  return ec == std::errc() && ptr == end && !text.empty();
}
bool Parse(const std::string& text, double& out) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, out);
  return ec == std::errc() && ptr == end && !text.empty();
}
bool Parse(const std::string& text, std::string& out) {
  out = text;
  return true;
}

// "a", "a or b", "a, b or c": a condition's values in a message or the table.
std::string OrList(const std::vector<std::string>& values) {
  std::string out;
  for (std::size_t k = 0; k < values.size(); ++k) out += (k == 0 ? "" : k + 1 == values.size() ? " or " : ", ") + values[k];
  return out;
}

struct ListArchive {
  std::vector<Setting>* out;
  template <class T>
  void Visit(const SettingInfo& info, const T& value) {
    const std::string when = info.when ? info.when->path + " = " + OrList(info.when->values) : "";
    out->push_back({info.path, TypeName(value), Text(value), info.doc, info.alias ? info.alias : "", when});
  }
};

struct DependencyArchive {
  std::vector<SettingDependency>* out;
  template <class T>
  void Visit(const SettingInfo& info, const T&) {
    if (info.when) out->push_back({info.path, info.when->path, info.when->values});
  }
};

// Sets the leaf at `path` (exactly) from text.
struct SetArchive {
  const std::string& path;
  const std::string& written;  // as the user wrote the name, for the message
  const std::string& value;
  bool found = false;
  template <class T>
  void Visit(const SettingInfo& info, T& field) {
    if (info.path != path) return;
    found = true;
    if (!Parse(value, field))
      throw SettingError(path, "learner setting '" + written + "': cannot read '" + value + "' as " + TypeName(field) +
                                   (std::is_same_v<T, bool> ? " (true, false, 1 or 0)" : ""));
  }
};

// The old pairs of booleans that chose what is now one named value: each maps its
// bool and the choice as it stands to the choice. sequence_subgoals = false leaves the
// reachable rule (the sequence policy's own fallback); reachable_candidates never
// changes the sequence policy (it was ignored under sequence_subgoals).
struct ChoiceAlias {
  const char* alias;
  const char* path;
  std::string (*choose)(bool on, const std::string& current);
};
const ChoiceAlias kChoiceAliases[] = {
    {"sequence_subgoals", "subgoals.policy",
     [](bool on, const std::string& c) { return on ? std::string("sequence") : c == "sequence" ? std::string("reachable") : c; }},
    {"reachable_candidates", "subgoals.policy",
     [](bool on, const std::string& c) { return c == "sequence" ? c : std::string(on ? "reachable" : "whole_guard"); }},
    {"model_routes", "upper.routes", [](bool on, const std::string&) { return std::string(on ? "model_feasible" : "all"); }},
    {"parallel_batches", "trainer.batches", [](bool on, const std::string&) { return std::string(on ? "parallel" : "sequential"); }},
};

const ChoiceAlias* FindChoiceAlias(const std::string& name) {
  for (const ChoiceAlias& a : kChoiceAliases)
    if (name == a.alias) return &a;
  return nullptr;
}

std::string ValueOf(const LearnerConfig& config, const std::string& path) {
  for (const Setting& s : Settings(config))
    if (s.name == path) return s.value;
  throw std::logic_error("no learner setting '" + path + "'");
}

}  // namespace

std::vector<Setting> Settings(const LearnerConfig& config) {
  std::vector<Setting> out;
  ListArchive archive{&out};
  config.Serialize(archive);
  return out;
}

namespace {
// The leaves with their paths and flat names (values of a default config), listed once.
const std::vector<Setting>& Leaves() {
  static const std::vector<Setting> leaves = Settings(LearnerConfig{});
  return leaves;
}
}  // namespace

std::vector<std::string> ChoiceAliases() {
  std::vector<std::string> out;
  for (const ChoiceAlias& a : kChoiceAliases) out.push_back(a.alias);
  return out;
}

std::vector<std::string> SettingAliases() {
  std::vector<std::string> out;
  for (const Setting& s : Leaves())
    if (!s.alias.empty()) out.push_back(s.alias);
  for (const std::string& a : ChoiceAliases()) out.push_back(a);
  return out;
}

std::string SettingPath(const std::string& name) {
  if (const ChoiceAlias* a = FindChoiceAlias(name)) return a->path;
  for (const Setting& s : Leaves())
    if (s.name == name || s.alias == name) return s.name;
  return "";
}

namespace {

// One setting without Validate: SetSetting and SetSettings validate the result once.
void Assign(LearnerConfig& changed, const std::string& name, const std::string& value) {
  const std::string path = SettingPath(name);
  std::string text = value;
  if (path.empty()) {
    std::vector<std::string> names, known;
    for (const Setting& s : Settings(changed)) {
      names.push_back(s.name);
      known.push_back(s.name);
    }
    for (const std::string& a : SettingAliases()) names.push_back(a);
    throw std::invalid_argument("unknown learner setting '" + name + "' (in '" + name + "=" + value + "'" +
                                sim::DidYouMean(name, names) + "; known: " + Join(known) +
                                "; the flat names of docs/deviations.md work too)");
  }
  if (const ChoiceAlias* a = FindChoiceAlias(name)) {
    bool on = false;
    if (!Parse(value, on))
      throw SettingError(path, "learner setting '" + name + "': cannot read '" + value + "' as bool (true, false, 1 or 0)");
    text = a->choose(on, ValueOf(changed, path));
  }
  SetArchive archive{path, name, text};
  changed.Serialize(archive);
  // As in a scene file: raising `trials` alone keeps max_trials >= trials.
  if (path == "trainer.trials" && changed.trainer.max_trials < changed.trainer.trials)
    changed.trainer.max_trials = changed.trainer.trials;
}

// Validate, its message naming the setting as it was written where that was a flat name.
void ValidateAsWritten(const LearnerConfig& changed, const std::vector<std::pair<std::string, std::string>>& written) {
  try {
    changed.Validate();
  } catch (const SettingError& e) {
    for (const auto& [name, value] : written)
      if (name != e.setting() && SettingPath(name) == e.setting())
        throw SettingError(e.setting(), std::string(e.what()) + " (written as '" + name + "')");
    throw;
  }
}

}  // namespace

void SetSetting(LearnerConfig& config, const std::string& name, const std::string& value) {
  SetSettings(config, {{name, value}});
}

void SetSettings(LearnerConfig& config, const std::vector<std::pair<std::string, std::string>>& settings) {
  auto ordered = settings;
  std::stable_sort(ordered.begin(), ordered.end(), [](const auto& x, const auto& y) {
    return (x.first == "reachable_candidates") < (y.first == "reachable_candidates");
  });
  LearnerConfig changed = config;
  for (const auto& [name, value] : ordered) Assign(changed, name, value);
  ValidateAsWritten(changed, ordered);
  config = std::move(changed);
}

std::vector<SettingDependency> SettingDependencies() {
  std::vector<SettingDependency> out;
  DependencyArchive archive{&out};
  LearnerConfig{}.Serialize(archive);
  return out;
}

std::vector<SettingDependency> UnmetDependencies(const LearnerConfig& config) {
  std::vector<SettingDependency> out;
  const std::vector<Setting> settings = Settings(config);
  auto find = [&](const std::string& path) -> const Setting& {
    for (const Setting& s : settings)
      if (s.name == path) return s;
    throw std::logic_error("no learner setting '" + path + "'");
  };
  for (SettingDependency& d : SettingDependencies()) {
    const Setting& dependent = find(d.setting);
    // A number of a group that does not act acts nowhere: only a switch turned on
    // there means something it cannot do.
    if (dependent.type != "bool" || dependent.value != "true") continue;
    const std::string v = find(d.needs).value;
    if (std::find(d.values.begin(), d.values.end(), v) == d.values.end()) out.push_back(std::move(d));
  }
  return out;
}

std::string DependencyMessage(const SettingDependency& d, const std::string& written) {
  return "learner setting '" + written + "'" + (written == d.setting ? "" : " (" + d.setting + ")") +
         " acts only where '" + d.needs + "' = " + OrList(d.values) +
         " (it is nested inside it); set " + d.needs + "=" + d.values.front() + ", or leave " + written + " out";
}

void ApplyDependencies(LearnerConfig& config, const std::vector<std::string>& explicitly_set) {
  for (const SettingDependency& d : UnmetDependencies(config)) {
    for (const std::string& name : explicitly_set)
      if (SettingPath(name) == d.setting) throw SettingError(d.setting, DependencyMessage(d, name));
    // The nesting's meaning: a dependent switch is off where what it needs is not there
    // (UnmetDependencies lists only switches that are on).
    SetSetting(config, d.setting, "false");
  }
}

std::string SettingsMarkdownTable(const std::vector<LearnerConfig>& presets) {
  std::vector<std::vector<Setting>> columns;
  for (const LearnerConfig& c : presets) columns.push_back(Settings(c));
  std::ostringstream out;
  out << "| setting | flat name |";
  for (const LearnerConfig& c : presets) out << " " << c.name << " |";
  out << " what |\n| --- | --- |";
  for (std::size_t k = 0; k < presets.size(); ++k) out << " --- |";
  out << " --- |\n";
  const std::vector<Setting>& names = Leaves();
  for (std::size_t i = 0; i < names.size(); ++i) {
    const Setting& s = names[i];
    std::string alias = s.alias.empty() ? "" : "`" + s.alias + "`";
    for (const ChoiceAlias& a : kChoiceAliases)
      if (s.name == a.path) alias += std::string(alias.empty() ? "" : ", ") + "`" + a.alias + "`";
    out << "| `" << s.name << "` | " << alias << " |";
    for (const auto& column : columns) out << " " << column[i].value << " |";
    out << " " << s.doc << (s.when.empty() ? "" : " (only where " + s.when + ")") << " |\n";
  }
  return out.str();
}

LearnerConfig PaperLiteralConfig() {
  LearnerConfig c;
  c.name = "paper_literal";
  return c;
}

LearnerConfig PaperConfig() {
  LearnerConfig c = PaperLiteralConfig();
  c.name = "paper";
  // Readings of what the text leaves open (docs/deviations.md): which part of a guard
  // Eq. 9 searches, where the Gaussians lie, and when x(t) = x_s holds.
  c.subgoals.policy = "reachable";
  c.value.rbf.layout = "subtask";
  c.value.rbf.centres = 12;
  c.trainer.reach_tolerance = 0.005;
  return c;
}

const std::vector<std::string>& PresetNames() {
  static const std::vector<std::string> names = {"paper", "paper_literal", "default", "learning"};
  return names;
}

LearnerConfig PresetConfig(const std::string& name) {
  if (name == "paper") return PaperConfig();
  if (name == "paper_literal") return PaperLiteralConfig();
  if (name == "default") return DefaultConfig();
  if (name == "learning") return LearningConfig();
  throw std::invalid_argument("unknown configuration '" + name + "' (expected one of: " + Join(PresetNames()) + ")");
}

LearnerConfig DefaultConfig() {
  LearnerConfig c;
  c.name = "default";
  c.budget.max_iterations = 10;
  c.upper.repeated_failures = true;
  c.upper.routes = "model_feasible";
  c.subgoals.policy = "sequence";
  c.subgoals.sequence.measured_margins = true;
  c.value.per_edge = true;
  c.value.model_prior.enabled = true;
  c.value.model_prior.unremovable_weight = 100.0;
  c.value.model_prior.moving_targets = true;
  // TD learns only what the plant does differently from the model, on a grid as fine
  // as 32768 Gaussians allow over the coordinates a location moves (32 per dimension
  // up to three): docs/deviations.md#deviation_td.
  c.value.model_prior.deviation_td = true;
  c.value.rbf.budget = 32768;
  // Every other learning trial explores (Doya's noise inside Eq. 7's saturation): from
  // the model's near miss a trial without noise revisits one path, and TD learns
  // nothing of the inputs that would hold the subgoal against a force the model does
  // not know; the trials between keep the greedy law's own path in TD's data
  // (docs/deviations.md#exploration).
  c.td.exploration.sigma = 1.0;
  c.td.exploration.alternate = true;
  c.trainer.trials = 20;
  c.trainer.max_trials = 200;
  c.trainer.trial_seconds = 10.0;
  c.trainer.reach_tolerance = 0.002;
  c.trainer.random_starts = true;
  c.trainer.until_reached = true;
  c.trainer.early_stopping = true;
  c.trainer.keep_best = true;
  c.trainer.model_refit = true;
  // trainer.batches stays sequential: parallel loses no success but needs 20-40% more
  // TD samples (docs/deviations.md), and samples to solve is what the tables report.
  // subgoals.eq9.skip_unreachable is off: it acts only under the Eq. 9 policies, and
  // under the sequence policy with upper.routes = model_feasible no path reached it.
  return c;
}

LearnerConfig LearningConfig() {
  LearnerConfig c = DefaultConfig();
  c.name = "learning";
  // No model: V is the paper's grid of Gaussians from zero over the whole state, and
  // no refit identifies the plant; the hierarchy around TD stays the default's.
  c.value.model_prior = ValueSettings::ModelPrior{};
  c.trainer.model_refit = false;
  // The default's finer grid serves the few coordinates the model leaves to TD; over
  // the whole state it learns slower (docs/deviations.md#the-learning-preset).
  c.value.rbf.budget = 0;
  // A trial that has gone 2 s without approaching its subgoal ends (long enough for a
  // double integrator to brake), and a subtask may take many of these cheap trials
  // (docs/deviations.md#the-learning-preset).
  c.trainer.stall_seconds = 2.0;
  c.trainer.max_trials = 3000;
  // A greedy rollout after every 10 trials rather than 20: a subtask stops training
  // sooner once it reaches (the train split: the same successes in every family, half
  // the TD samples; docs/deviations.md#the-learning-preset).
  c.trainer.trials = 10;
  // A control cost ten times the paper's: Eq. 7 leaves its saturation nearer the
  // subgoal, so an arm slows before it and a carried ball lagging it arrives too (the
  // train split: the same successes, relocate2dof's TD samples on Bullet 495k ->
  // 201k; docs/deviations.md#the-learning-preset).
  c.td.nu = 0.1;
  // Eq. 7 reads df/du as an input held for a tenth of the location's rate time: under
  // a force, V's slope along the position drives from the first trials, before TD has
  // learned its slope along the velocity (the train split: the double integrators'
  // median TD samples cut 1.4-6.7x, tilted1dof on Bullet 7/10 -> 10/10;
  // docs/deviations.md#input_hold). B itself in the first-order families.
  c.td.input_hold = 0.1;
  // The grid over the whole state has 8^d Gaussians: over the 6-D families' state,
  // 262,144, and a run does not finish in minutes; there random features take its place
  // (docs/deviations.md#the-learning-preset).
  c.value.approximator = "auto";
  return c;
}

}  // namespace anticipate::learning
