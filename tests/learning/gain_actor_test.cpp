#include "learning/gain_actor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "learning/subtask_trainer.h"
#include "learning/td_learner.h"
#include "learning/value_function.h"
#include "sim/analytic_plant.h"
#include "tests/learning/small_automata.h"

namespace anticipate::learning {
namespace {

using testing::Carry;

LearnerConfig ActorConfig() {
  LearnerConfig c = LearningConfig();
  SetSettings(c, {{"td_policy", "gain_actor"}, {"exit_value", "worst"}});
  return c;
}

RbfFeatures Feature(int index, double value) { return {{index}, {value}}; }

TEST(GainActor, StartsAsEq7AndKeepsTheInputWithinItsBound) {
  LearnerConfig c = ActorConfig();
  const Vector bounds = Vector::Constant(2, 1.0);
  Vector w = Vector::Zero(2 * 4);  // two inputs, four features each
  GainActor greedy(c.td, 2, 4, 0, /*explore=*/false, 7);
  Vector u = (Vector(2) << 0.3, -0.9).finished();
  greedy.Apply(w, Feature(1, 1.0), bounds, u);
  EXPECT_EQ(u, (Vector(2) << 0.3, -0.9).finished());  // a = 0: the gain is 1
  w[1] = std::log(2.0);   // input 0's log-gain at feature 1
  w[4 + 1] = 5.0;         // input 1's: e^5 times -0.9 is far past the bound
  u << 0.3, -0.9;
  greedy.Apply(w, Feature(1, 1.0), bounds, u);
  EXPECT_NEAR(u[0], 0.6, 1e-12);
  EXPECT_EQ(u[1], -1.0);
  EXPECT_NEAR(greedy.LogGain(w, Feature(1, 0.5), 0), 0.5 * std::log(2.0), 1e-12);
  // A feature past the actor's block (the target feature's) is not the actor's.
  EXPECT_EQ(greedy.LogGain(w, Feature(4, 1.0), 0), 0.0);
}

TEST(GainActor, LearnsTowardTheExplorationThatDidBetterAndOnlyFromWhatTheBoundLeft) {
  LearnerConfig c = ActorConfig();
  const Vector bounds = Vector::Constant(1, 1.0);
  const RbfFeatures phi = Feature(2, 0.8);
  for (const double delta : {2.0, -2.0}) {
    Vector w = Vector::Zero(3);
    GainActor actor(c.td, 1, 3, 0, /*explore=*/true, 11);
    Vector u = Vector::Constant(1, 0.2);  // well inside the bound: the noise is realised
    actor.Apply(w, phi, bounds, u);
    const double realised = std::log(u[0] / 0.2);
    ASSERT_NE(realised, 0.0);
    EXPECT_LE(std::abs(realised), 10 * c.td.actor.sigma);
    actor.Learn(w, delta, phi);
    // Doya's rule: eta delta dt m phi, only on the features the state had.
    EXPECT_NEAR(w[2], c.td.actor.eta * delta * c.td.time_step * realised * 0.8, 1e-12);
    EXPECT_EQ(w[0], 0.0);
    EXPECT_EQ(w[1], 0.0);
  }
  // At the bound, noise that would push past it is not realised, and teaches nothing.
  int unrealised = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Vector w = Vector::Zero(3);
    GainActor actor(c.td, 1, 3, 0, true, seed);
    Vector u = Vector::Constant(1, 1.0);
    actor.Apply(w, phi, bounds, u);
    actor.Learn(w, 5.0, phi);
    if (u[0] == 1.0) {
      ++unrealised;
      EXPECT_EQ(w[2], 0.0) << "seed " << seed;
    } else {
      EXPECT_LT(u[0], 1.0);
      EXPECT_LT(w[2], 0.0) << "seed " << seed;  // slower did better: the gain falls
    }
  }
  EXPECT_GT(unrealised, 0);
  EXPECT_LT(unrealised, 20);
  // A trial that does not explore leaves the actor as it is.
  Vector w = Vector::Zero(3);
  GainActor greedy(c.td, 1, 3, 0, false, 3);
  Vector u = Vector::Constant(1, 0.2);
  greedy.Apply(w, phi, bounds, u);
  greedy.Learn(w, 5.0, phi);
  EXPECT_EQ(w, Vector::Zero(3));
}

TEST(GainActor, HasWeightsOfItsOwnBesideVsAndIsRefusedUnderAnotherName) {
  const auto model = Carry();
  LearnerConfig c = ActorConfig();
  ValueFunction v(model, 0, c);
  EXPECT_EQ(v.ActorSize(), model.InputDimension() * v.FeatureCount());
  EXPECT_EQ(v.weights().size(), v.RbfSize() + v.ActorSize());
  ValueFunction plain(model, 0, LearningConfig());
  EXPECT_EQ(plain.ActorSize(), 0);
  EXPECT_EQ(plain.weights().size(), plain.RbfSize());
  LearnerConfig bad = LearningConfig();
  EXPECT_THROW(SetSetting(bad, "td_policy", "actor"), SettingError);
  EXPECT_THROW(SetSetting(bad, "exit_value", "penalty"), SettingError);
  LearnerConfig on = LearningConfig();
  SetSetting(on, "td_policy", "gain_actor");
  EXPECT_THROW(SetSetting(on, "actor_sigma", "-1"), SettingError);
  // It learns on local features: refused on random features, off where auto picks them.
  EXPECT_THROW(SetSetting(on, "approximator", "random_features"), SettingError);
  LearnerConfig features = LearningConfig();
  SetSettings(features, {{"td_policy", "gain_actor"}, {"approximator", "auto"}, {"grid_limit", "1"}});
  ValueFunction global(model, 0, features);
  EXPECT_EQ(global.ActorSize(), 0);
  EXPECT_EQ(global.weights().size(), global.RbfSize());
  EXPECT_THROW(SetSetting(on, "actor_eta", "nan"), SettingError);
}

// A grid laid anew over a subtask (value.rbf.layout = subtask) carries the actor's
// log-gain as it carries V: each new weight is the old A at its centre, and the actor's
// block follows V's at the new size.
TEST(GainActor, ItsLogGainCarriesToAGridLaidAnew) {
  const auto model = Carry();
  LearnerConfig config = PaperConfig();
  ASSERT_EQ(config.value.rbf.layout, "subtask");
  SetSetting(config, "td_policy", "gain_actor");
  ValueFunction v(model, 0, config);
  const int n = v.FeatureCount();
  ASSERT_EQ(v.ActorSize(), n);
  // A smooth log-gain over the invariant: each weight -0.5 x at its centre (x in [0, 2]).
  const int per = config.value.rbf.centres;
  for (int k = 0; k < n; ++k) v.weights()[v.ActorOffset() + k] = -0.5 * 2.0 * (k / per) / (per - 1);
  const auto gain_at = [&](double x) {
    RbfFeatures phi;
    v.Value((Vector(2) << x, x).finished(), nullptr, &phi);
    GainActor greedy(config.td, 1, v.FeatureCount(), v.ActorOffset(), false, 0);
    return greedy.LogGain(v.weights(), phi, 0);
  };
  v.SetTarget((Vector(2) << 1.5, 1.5).finished());
  std::vector<double> before;
  for (double x = 0.6; x <= 1.41; x += 0.2) before.push_back(gain_at(x));
  v.LayOver(model.task.initial_state);
  EXPECT_EQ(v.ActorSize(), v.FeatureCount());
  EXPECT_EQ(v.weights().size(), v.RbfSize() + v.ActorSize());
  int i = 0;
  double last = INFINITY, moved = 0;
  for (double x = 0.6; x <= 1.41; x += 0.2, ++i) {
    const double after = gain_at(x);
    EXPECT_NEAR(after, before[i], 0.1) << x;  // smoothed once more, the same shape
    EXPECT_LT(after, last) << x;              // still falling with x
    last = after;
    moved = std::max(moved, std::abs(after - before[i]));
  }
  EXPECT_GT(moved, 1e-6);  // the grid was laid anew over the subtask's box (not kept)
}

// The refit's own case (model_refit_test.cpp), for learning alone: a drive 1.6 times
// as strong as the model says and an object that trails by 8 ms of motion, so that at
// the model's bound it trails by 13 mm, out of its 1 cm band. Eq. 7 drives at the bound
// whatever V has learned; the learned gain slows the drive until the carry arrives.
TEST(GainActor, LearnsToDriveSlowerWhereTheModelsBoundLosesTheObject) {
  const auto model = Carry();
  const auto truth = Carry(1.6, 0.008);
  const SubtaskGoal goal{(Vector(2) << 1.5, 1.5).finished(), model.locations[0].InvariantSet(),
                         (Vector(2) << 0.01, 0.02).finished()};
  for (const std::uint64_t seed : {1, 2, 3}) {
    for (const bool actor : {false, true}) {
      LearnerConfig config = LearningConfig();
      SetSetting(config, "exit_value", "worst");
      if (actor) SetSetting(config, "td_policy", "gain_actor");
      ValueFunction v(model, 0, config);
      v.SetTarget(goal.target);
      sim::AnalyticPlant plant(truth);
      sim::Rng rng(seed);
      SimBudget budget(1e6);
      const TrainingResult r = TrainSubtask(plant, v, goal, model.task.initial_state, config, rng, budget);
      ASSERT_EQ(r.rollout.constant_drift.size(), 1u);
      if (!actor) {
        EXPECT_FALSE(r.reached) << "seed " << seed;
        EXPECT_EQ(r.rollout.end, sim::RolloutEnd::kLeftInvariant) << ToString(r.rollout.end);
        EXPECT_GT(r.rollout.constant_drift[0], 0.01);
        continue;
      }
      EXPECT_TRUE(r.reached) << "seed " << seed << ": " << ToString(r.rollout.end) << " after " << r.trials << " trials";
      EXPECT_LT(r.rollout.constant_drift[0], 0.01);
      // Slower than the bound: the learned gain is below 1 where the carry runs.
      RbfFeatures phi;
      v.Value(model.task.initial_state, nullptr, &phi);
      GainActor greedy(config.td, 1, v.FeatureCount(), v.ActorOffset(), false, 0);
      EXPECT_LT(greedy.LogGain(v.weights(), phi, 0), 0.0) << "seed " << seed;
    }
  }
}

}  // namespace
}  // namespace anticipate::learning
