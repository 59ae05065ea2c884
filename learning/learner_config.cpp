#include "learning/learner_config.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <type_traits>
#include <sstream>
#include <stdexcept>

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
  throw std::invalid_argument(out.str());
}
}  // namespace

void LearnerConfig::Validate() const {
  auto finite = [](double v) { return std::isfinite(v); };
  Require(finite(initial_reward) && initial_reward < 0, "initial_reward", initial_reward, "< 0");
  Require(max_iterations >= 1 && max_iterations <= 100000, "max_iterations", max_iterations, "1..100000");
  Require(finite(max_sim_seconds) && max_sim_seconds > 0, "max_sim_seconds", max_sim_seconds, "> 0");
  Require(finite(failure_penalty) && failure_penalty >= 0, "failure_penalty", failure_penalty, ">= 0");
  Require(subgoal_samples >= 1 && subgoal_samples <= 10000000, "subgoal_samples", subgoal_samples, "1..1e7");
  Require(subgoal_refine_steps >= 0 && subgoal_refine_steps <= 60, "subgoal_refine_steps", subgoal_refine_steps, "0..60");
  Require(trials >= 1 && trials <= 1000000, "trials", trials, "1..1e6");
  Require(finite(trial_seconds) && trial_seconds > 0, "trial_seconds", trial_seconds, "> 0");
  Require(finite(time_step) && time_step > 0 && time_step <= trial_seconds, "time_step", time_step, "0 < dt <= trial_seconds");
  Require(finite(tau) && tau > time_step, "tau", tau, "> time_step");
  Require(finite(eta) && eta > 0 && eta <= 10, "eta", eta, "0 < eta <= 10");
  Require(finite(nu) && nu > 0, "nu", nu, "> 0");
  Require(rbf_centres >= 2 && rbf_centres <= 64, "rbf_centres", rbf_centres, "2..64");
  Require(finite(rbf_width) && rbf_width > 0, "rbf_width", rbf_width, "> 0");
  Require(finite(rbf_cutoff) && rbf_cutoff >= 1, "rbf_cutoff", rbf_cutoff, ">= 1");
  Require(finite(reach_tolerance) && reach_tolerance > 0, "reach_tolerance", reach_tolerance, "> 0");
  Require(finite(unremovable_weight) && unremovable_weight > 0, "unremovable_weight", unremovable_weight, "> 0");
  Require(max_trials >= trials, "max_trials", max_trials, ">= trials");
  Require(subgoal_candidates >= 0 && subgoal_candidates <= 100000, "subgoal_candidates", subgoal_candidates, "0..1e5");
  const auto& planners = PlannerNames();
  if (std::find(planners.begin(), planners.end(), planner) == planners.end())
    throw std::invalid_argument("learner setting 'planner' = '" + planner + "' is unknown (" + Join(planners) + ")");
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
    throw std::invalid_argument("unknown learner setting '" + name + "' (in '" + name + "=" + value +
                                "'; known: " + Join(names) + ")");
  }
  // As in a scene file: raising `trials` alone keeps max_trials >= trials.
  if (name == "trials" && changed.max_trials < changed.trials) changed.max_trials = changed.trials;
  changed.Validate();  // its message names the setting and the value
  config = std::move(changed);
}

std::string SettingsMarkdownTable(const LearnerConfig& paper, const LearnerConfig& deflt) {
  const std::vector<Setting> p = Settings(paper), d = Settings(deflt);
  std::ostringstream out;
  out << "| setting | paper | default | what |\n| --- | --- | --- | --- |\n";
  for (std::size_t i = 0; i < p.size(); ++i)
    out << "| `" << p[i].name << "` | " << p[i].value << " | " << d[i].value << " | " << p[i].doc << " |\n";
  return out.str();
}

LearnerConfig PaperConfig() {
  LearnerConfig c;
  c.name = "paper";
  return c;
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
  // (README "Deviations"), and samples to solve is what the tables report.
  c.skip_unreachable = true;
  c.reach_tolerance = 0.002;
  return c;
}

}  // namespace anticipate::learning
