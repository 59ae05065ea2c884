#pragma once
// value.model_prior.deviation_td as a component of a trial's TD step: the error V_model
// makes on the model's own step, which RunTrial (learning/td_learner.cpp) takes from
// Eq. 5's error so that TD learns only what the plant does differently from the model
// (docs/deviations.md#deviation_td).
#include <optional>

#include "learning/td_learner.h"

namespace anticipate::learning {

class ModelDeviation {
 public:
  // The component where config.value.model_prior.deviation_td acts (it needs the
  // model prior), none otherwise. Keeps a reference to `value`, which must outlive it.
  static std::optional<ModelDeviation> For(const ValueFunction& value, const LearnerConfig& config);

  // V_model's TD error (V units / s) on the model's RK4 step from x under u (within
  // the input bounds), for the step's reward r. Where the plant reached the subgoal,
  // the model's step ends as its own would; where the plant goes on, V_model goes on
  // past the invariant's face (a wall the plant stops at is no deviation to learn
  // from). 0 for a step that left the invariant: V_model knows nothing of the
  // invariant, so what leaving costs is learned as plain TD learns it.
  double Error(const Vector& x, const Vector& u, double r, bool at_goal, bool left, const SubtaskGoal& goal) const;

 private:
  ModelDeviation(const ValueFunction& value, const LearnerConfig& config);
  const ValueFunction& value_;
  const sim::Location& location_;
  Vector limits_;
  double dt_, keep_;
};

}  // namespace anticipate::learning
