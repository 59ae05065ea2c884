#include "learning/td_deviation.h"

#include "sim/analytic_plant.h"

namespace anticipate::learning {

std::optional<ModelDeviation> ModelDeviation::For(const ValueFunction& value, const LearnerConfig& config) {
  if (!config.value.model_prior.enabled || !config.value.model_prior.deviation_td) return std::nullopt;
  return ModelDeviation(value, config);
}

ModelDeviation::ModelDeviation(const ValueFunction& value, const LearnerConfig& config)
    : value_(value),
      location_(value.automaton().locations[value.location()]),
      limits_(value.automaton().InputLimits()),
      dt_(config.td.time_step),
      keep_(1.0 - config.td.time_step / config.td.tau) {}

double ModelDeviation::Error(const Vector& x, const Vector& u, double r, bool at_goal, bool left,
                             const SubtaskGoal& goal) const {
  if (left) return 0.0;
  const Vector model_next = sim::Rk4Step(location_, x, u.cwiseMax(-limits_).cwiseMin(limits_), dt_);
  const double model_after = at_goal && goal.Reached(model_next) ? 0.0 : value_.ModelValue(model_next);
  return r + (keep_ * model_after - value_.ModelValue(x)) / dt_;
}

}  // namespace anticipate::learning
