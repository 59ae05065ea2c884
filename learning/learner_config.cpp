#include "learning/learner_config.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace anticipate::learning {

namespace {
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
  if (planner != "value_iteration" && planner != "random" && planner != "dirl")
    throw std::invalid_argument("learner setting 'planner' = '" + planner + "' is unknown (value_iteration, random, dirl)");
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
  c.skip_unreachable = true;
  c.reach_tolerance = 0.002;
  return c;
}

}  // namespace anticipate::learning
