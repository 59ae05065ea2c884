// value.model_prior.deviation_td: TD learns only where the plant does what the model
// does not. On a plant that is the model the learned part stays 0; where the plant's
// drive is weaker than the model's, it learns that the states on the way are worth
// less than V_model says.
#include <gtest/gtest.h>

#include "learning/td_learner.h"
#include "learning/value_function.h"
#include "sim/analytic_plant.h"
#include "tests/learning/small_automata.h"
#include "tests/paper_scenes.h"

namespace anticipate::learning {
namespace {

using testing::V;

struct Trained {
  TrialResult result;
  Vector weights;
  double learned_at_entry = 0;  // the learned part W = LearnedValue - ModelValue at the entry
};

// Three learning trials of x'' = u from rest at x = 0.2 to rest at x = 0.6, V over the
// model `model`, run on an analytic plant of `plant_automaton` (the model itself, or one
// whose drive differs).
Trained Learn(const sim::HybridAutomaton& model, const sim::HybridAutomaton& plant_automaton, bool deviation_td) {
  LearnerConfig config = DefaultConfig();
  config.value.model_prior.deviation_td = deviation_td;
  config.Validate();
  sim::AnalyticPlant plant(plant_automaton);
  ValueFunction value(model, 0, config);
  const Vector target = V({0.6, 0.0});
  value.SetTarget(target);
  const SubtaskGoal goal{target, model.locations[0].InvariantSet(), Vector::Constant(2, 0.002)};
  TrialOptions options;
  options.learn = true;
  options.max_seconds = 4.0;
  const Vector entry = V({0.2, 0.0});
  Trained out;
  for (int k = 0; k < 3; ++k) out.result = RunTrial(plant, value, goal, entry, config, options);
  out.weights = value.weights();
  out.learned_at_entry = value.LearnedValue(entry) - value.ModelValue(entry);
  return out;
}

TEST(DeviationTd, OnAPlantThatIsTheModelNothingIsLearned) {
  const sim::HybridAutomaton model = testing::DoubleIntegrator("double_integrator");
  const Trained deviation = Learn(model, model, true);
  EXPECT_GT(deviation.result.steps, 10);
  EXPECT_EQ(deviation.weights.cwiseAbs().maxCoeff(), 0.0);
  // Plain TD does move V away from V_model there: the LQR value of the unsaturated
  // model is not Eq. 5's fixed point for the saturated policy and the paper's reward.
  const Trained plain = Learn(model, model, false);
  EXPECT_GT(plain.weights.cwiseAbs().maxCoeff(), 0.0);
}

TEST(DeviationTd, AWeakerDriveThanTheModelsMakesTheWayThereWorthLess) {
  const sim::HybridAutomaton model = testing::DoubleIntegrator("double_integrator");
  sim::HybridAutomaton weak = model;
  weak.locations[0].B *= 0.5;  // the plant accelerates half as fast as the model says
  const Trained learned = Learn(model, weak, true);
  EXPECT_GT(learned.weights.cwiseAbs().maxCoeff(), 0.0);
  // V_model counts on getting nearer faster than the plant does: W < 0 at the entry.
  EXPECT_LT(learned.learned_at_entry, 0.0);
}

TEST(DeviationTd, ActsOnlyWithTheModelPrior) {
  LearnerConfig config = DefaultConfig();
  config.value.model_prior.deviation_td = true;
  config.value.model_prior.enabled = false;
  // The nesting: without the prior the switch is off (it would learn nothing).
  ApplyDependencies(config, {});
  EXPECT_FALSE(config.value.model_prior.deviation_td);
  config.value.model_prior.deviation_td = true;
  EXPECT_THROW(ApplyDependencies(config, {"deviation_td"}), SettingError);
}

}  // namespace
}  // namespace anticipate::learning
