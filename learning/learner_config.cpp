#include "learning/learner_config.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <type_traits>
#include <sstream>
#include <stdexcept>

#include "sim/names.h"

namespace anticipate::learning {

namespace {
std::string Join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += std::string(out.empty() ? "" : ", ") + n;
  return out;
}

void Require(bool ok, const char* field, double value, const char* rule) {
  if (ok) return;
  std::ostringstream out;
  out << "learner setting '" << field << "' = " << value << " is out of range (" << rule << ")";
  throw SettingError(field, out.str());
}
}  // namespace

void LearnerConfig::Validate() const {
  // Every number has both ends, in physical terms: a value past them is no learner
  // setting but a way to overflow a budget or a cost (trial_seconds 1e17 overflowed the
  // step count to 0 steps, rbf_width 1e-300 made value iteration see NaN). The ends
  // are listed in docs/limits.md.
  auto in = [](double v, double lo, double hi) { return v >= lo && v <= hi; };  // false for NaN
  Require(in(initial_reward, -1e6, 0) && initial_reward < 0, "initial_reward", initial_reward, "-1e6 <= r < 0");
  Require(max_iterations >= 1 && max_iterations <= 100000, "max_iterations", max_iterations, "1..100000");
  Require(in(max_sim_seconds, 0, 1e9) && max_sim_seconds > 0, "max_sim_seconds", max_sim_seconds, "0 < s <= 1e9");
  Require(in(failure_penalty, 0, 1e6), "failure_penalty", failure_penalty, "0..1e6");
  Require(subgoal_samples >= 1 && subgoal_samples <= 10000000, "subgoal_samples", subgoal_samples, "1..1e7");
  Require(subgoal_refine_steps >= 0 && subgoal_refine_steps <= 60, "subgoal_refine_steps", subgoal_refine_steps, "0..60");
  Require(trials >= 1 && trials <= 1000000, "trials", trials, "1..1e6");
  Require(in(trial_seconds, 1e-3, 1e5), "trial_seconds", trial_seconds, "1e-3..1e5 s");
  Require(in(time_step, 1e-4, 1) && time_step <= trial_seconds, "time_step", time_step, "1e-4..1 s and <= trial_seconds");
  // Control steps per trial: the rollout counts them in a long; past this a trial is
  // hours of wall time, not a trial.
  Require(trial_seconds / time_step <= kMaxStepsPerTrial, "trial_seconds", trial_seconds,
          "at most 1e6 control steps of time_step per trial");
  Require(in(tau, 0, 1e6) && tau > time_step, "tau", tau, "time_step < tau <= 1e6 s");
  Require(in(eta, 0, 10) && eta > 0, "eta", eta, "0 < eta <= 10");
  Require(in(nu, 0, 1e6) && nu > 0, "nu", nu, "0 < nu <= 1e6");
  Require(rbf_centres >= 2 && rbf_centres <= 64, "rbf_centres", rbf_centres, "2..64");
  Require(in(rbf_width, 1e-3, 1e3), "rbf_width", rbf_width, "1e-3..1e3 centre spacings");
  Require(in(rbf_cutoff, 1, 1e3), "rbf_cutoff", rbf_cutoff, "1..1e3 sigma");
  Require(in(reach_tolerance, 1e-9, 1e6), "reach_tolerance", reach_tolerance, "1e-9..1e6 state units");
  Require(in(unremovable_weight, 0, 1e6) && unremovable_weight > 0, "unremovable_weight", unremovable_weight,
          "0 < w <= 1e6");
  Require(max_trials >= trials && max_trials <= 1000000, "max_trials", max_trials, "trials..1e6");
  Require(subgoal_candidates >= 0 && subgoal_candidates <= 100000, "subgoal_candidates", subgoal_candidates, "0..1e5");
  Require(in(rbf_margin, 0, 10), "rbf_margin", rbf_margin, "0..10 spans");
  const auto& layouts = RbfLayoutNames();
  if (std::find(layouts.begin(), layouts.end(), rbf_layout) == layouts.end())
    throw SettingError("rbf_layout", "learner setting 'rbf_layout' = '" + rbf_layout + "' is unknown (" + Join(layouts) + ")");
  const auto& planners = PlannerNames();
  if (std::find(planners.begin(), planners.end(), planner) == planners.end())
    throw SettingError("planner", "learner setting 'planner' = '" + planner + "' is unknown (" + Join(planners) + ")");
}

const std::vector<std::string>& RbfLayoutNames() {
  static const std::vector<std::string> names = {"invariant", "subtask"};
  return names;
}

const std::vector<std::string>& PlannerNames() {
  static const std::vector<std::string> names = {"value_iteration", "random", "dirl"};
  return names;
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

struct ListArchive {
  std::vector<Setting>* out;
  template <class T>
  void Visit(const char* name, const T& value, const char* doc) {
    out->push_back({name, TypeName(value), Text(value), doc});
  }
};

struct SetArchive {
  const std::string& name;
  const std::string& value;
  bool found = false;
  template <class T>
  void Visit(const char* key, T& field, const char* /*doc*/) {
    if (name != key) return;
    found = true;
    if (!Parse(value, field))
      throw std::invalid_argument("learner setting '" + name + "': cannot read '" + value + "' as " + TypeName(field) +
                                  (std::is_same_v<T, bool> ? " (true, false, 1 or 0)" : ""));
  }
};

}  // namespace

std::vector<Setting> Settings(const LearnerConfig& config) {
  std::vector<Setting> out;
  ListArchive archive{&out};
  config.Serialize(archive);
  return out;
}

void SetSetting(LearnerConfig& config, const std::string& name, const std::string& value) {
  LearnerConfig changed = config;
  SetArchive archive{name, value};
  changed.Serialize(archive);
  if (!archive.found) {
    std::vector<std::string> names;
    for (const Setting& s : Settings(changed)) names.push_back(s.name);
    throw std::invalid_argument("unknown learner setting '" + name + "' (in '" + name + "=" + value + "'" +
                                sim::DidYouMean(name, names) + "; known: " + Join(names) + ")");
  }
  // As in a scene file: raising `trials` alone keeps max_trials >= trials.
  if (name == "trials" && changed.max_trials < changed.trials) changed.max_trials = changed.trials;
  changed.Validate();  // its message names the setting and the value
  config = std::move(changed);
}

const std::vector<SettingDependency>& SettingDependencies() {
  static const std::vector<SettingDependency> dependencies = {
      {"moving_targets", "model_prior"},
      {"measured_margins", "sequence_subgoals"},
  };
  return dependencies;
}

namespace {
bool IsOn(const LearnerConfig& config, const std::string& name) {
  for (const Setting& s : Settings(config))
    if (s.name == name) return s.value == "true";
  throw std::logic_error("no boolean setting '" + name + "'");
}
}  // namespace

void ApplyDependencies(LearnerConfig& config, const std::vector<std::string>& explicitly_set) {
  for (const SettingDependency& d : SettingDependencies()) {
    if (!IsOn(config, d.setting) || IsOn(config, d.needs)) continue;
    if (std::find(explicitly_set.begin(), explicitly_set.end(), d.setting) != explicitly_set.end())
      throw SettingError(d.setting, std::string("learner setting '") + d.setting + "' = true needs '" + d.needs +
                                        "' = true (it acts only under it); set " + d.needs + "=true, or leave " +
                                        d.setting + " out");
    SetSetting(config, d.setting, "false");
  }
}

std::string SettingsMarkdownTable(const std::vector<LearnerConfig>& presets) {
  std::vector<std::vector<Setting>> columns;
  for (const LearnerConfig& c : presets) columns.push_back(Settings(c));
  std::ostringstream out;
  out << "| setting |";
  for (const LearnerConfig& c : presets) out << " " << c.name << " |";
  out << " what |\n| --- |";
  for (std::size_t k = 0; k < presets.size(); ++k) out << " --- |";
  out << " --- |\n";
  const std::vector<Setting> names = Settings(LearnerConfig{});
  for (std::size_t i = 0; i < names.size(); ++i) {
    out << "| `" << names[i].name << "` |";
    for (const auto& column : columns) out << " " << column[i].value << " |";
    out << " " << names[i].doc << " |\n";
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
  c.reachable_candidates = true;
  c.rbf_layout = "subtask";
  c.reach_tolerance = 0.005;
  return c;
}

const std::vector<std::string>& PresetNames() {
  static const std::vector<std::string> names = {"paper", "paper_literal", "default"};
  return names;
}

LearnerConfig PresetConfig(const std::string& name) {
  if (name == "paper") return PaperConfig();
  if (name == "paper_literal") return PaperLiteralConfig();
  if (name == "default") return DefaultConfig();
  throw std::invalid_argument("unknown configuration '" + name + "' (expected one of: " + Join(PresetNames()) + ")");
}

LearnerConfig DefaultConfig() {
  LearnerConfig c;
  c.name = "default";
  c.max_iterations = 10;
  c.trials = 20;
  c.max_trials = 200;
  c.trial_seconds = 10.0;
  c.model_prior = true;
  c.unremovable_weight = 100.0;
  c.random_starts = true;
  c.train_until_reached = true;
  c.early_stopping = true;
  c.reachable_candidates = true;
  c.per_edge = true;
  c.model_routes = true;
  c.sequence_subgoals = true;
  c.repeated_failures = true;
  c.moving_targets = true;
  c.measured_margins = true;
  c.keep_best = true;
  c.model_refit = true;
  // parallel_batches stays off: it loses no success but needs 20-40% more TD samples
  // (docs/deviations.md), and samples to solve is what the tables report.
  c.skip_unreachable = true;
  c.reach_tolerance = 0.002;
  return c;
}

}  // namespace anticipate::learning
