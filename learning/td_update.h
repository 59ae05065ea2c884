#pragma once
// How one TD step changes V's learned weights (paper Eq. 6, or Doya's (2000)
// eligibility traces): chosen by config.td.update, one object per trial, so trials
// that run at once (trainer.batches = parallel) share nothing.
//
// Every update receives the step's TD error delta (Eq. 5, per second, V units / s),
// the features of V at the state before the step (phi(x(t - dt))) and, where the step
// did not end the subtask, those at the state after it (phi(x(t))).
#include <memory>
#include <string>
#include <vector>

#include "learning/approximator.h"
#include "learning/learner_config.h"

namespace anticipate::learning {

// What td.update may name: residual_gradient, trace.
const std::vector<std::string>& TdUpdateNames();

class TdUpdate {
 public:
  virtual ~TdUpdate() = default;
  // `now` is null at a terminal step (the subgoal reached or the invariant left: the
  // value after it is not V's). `weights` has the approximator's size.
  virtual void Step(Vector& weights, double delta, const RbfFeatures& prev, const RbfFeatures* now) = 0;
};

// config.td.update's rule for weights of `size` entries.
std::unique_ptr<TdUpdate> MakeTdUpdate(const LearnerConfig& config, int size);

}  // namespace anticipate::learning
