// td.update: how one TD step changes the weights. The paper's residual gradient
// (Eq. 6) and Doya's (2000) eligibility trace, each checked on its own arithmetic,
// then both learning a reach from zero; value.target_feature's part of V.
#include "learning/td_update.h"

#include <gtest/gtest.h>

#include <cmath>

#include "learning/subtask_trainer.h"
#include "learning/td_learner.h"
#include "learning/value_function.h"
#include "sim/analytic_plant.h"
#include "tests/learning/approximator_checks.h"
#include "tests/paper_scenes.h"
#include "tests/learning/z1_reach.h"

namespace anticipate::learning {
namespace {

using testing::CachedArm2dof;
using testing::V;

RbfFeatures Features(std::vector<int> index, std::vector<double> value) { return {std::move(index), std::move(value)}; }

LearnerConfig WithUpdate(const std::string& update) {
  LearnerConfig c = DefaultConfig();
  SetSetting(c, "td_update", update);
  c.Validate();
  return c;
}

TEST(TdUpdate, ResidualGradientRemovesEtaOfTheTdError) {
  const LearnerConfig c = WithUpdate("residual_gradient");
  const auto update = MakeTdUpdate(c, 5);
  const RbfFeatures prev = Features({0, 1, 2}, {0.5, 0.3, 0.2});
  const RbfFeatures now = Features({1, 2, 3}, {0.4, 0.4, 0.2});
  Vector w = Vector::LinSpaced(5, -1.0, 1.0);
  const double dt = c.td.time_step, keep = 1 - dt / c.td.tau, r = -0.7;
  const auto delta = [&](const Vector& weights) { return r + (keep * testing::ValueFromFeatures(weights, now) - testing::ValueFromFeatures(weights, prev)) / dt; };
  const double before = delta(w);
  update->Step(w, before, prev, &now);
  EXPECT_NEAR(delta(w), (1 - c.td.eta) * before, 1e-9 * std::abs(before));
  // A terminal step: only V before it is differentiated; it moves V there by eta delta dt.
  const double v0 = testing::ValueFromFeatures(w, prev);
  update->Step(w, 2.0, prev, nullptr);
  EXPECT_NEAR(testing::ValueFromFeatures(w, prev) - v0, c.td.eta * 2.0 * dt, 1e-12);
}

TEST(TdUpdate, TraceMovesARestingStateByEtaOfDeltaDtAndReachesBack) {
  LearnerConfig c = WithUpdate("trace");
  c.td.trace.time_constant = 0.1;
  c.td.trace.eta = 0.4;
  const double dt = c.td.time_step, decay = std::exp(-dt / 0.1);
  const RbfFeatures a = Features({0, 1}, {0.6, 0.4});
  const RbfFeatures b = Features({2, 3}, {0.5, 0.5});
  {
    // The trace's first step: e = (1 - d) phi, so V moves by eta (1 - d) delta dt.
    auto update = MakeTdUpdate(c, 4);
    Vector w = Vector::Zero(4);
    update->Step(w, 3.0, a, &a);
    EXPECT_NEAR(testing::ValueFromFeatures(w, a), 0.4 * (1 - decay) * 3.0 * dt, 1e-12);
    // At rest the trace fills to phi: V there moves by eta delta dt per step.
    for (int k = 0; k < 2000; ++k) update->Step(w, 0.0, a, &a);
    const double v = testing::ValueFromFeatures(w, a);
    update->Step(w, 3.0, a, &a);
    EXPECT_NEAR(testing::ValueFromFeatures(w, a) - v, 0.4 * 3.0 * dt, 1e-9);
  }
  {
    // Ten steps at a, then an error at b: a's weights get it decayed by d per step
    // since (the residual gradient would leave them alone).
    auto update = MakeTdUpdate(c, 4);
    Vector w = Vector::Zero(4);
    for (int k = 0; k < 10; ++k) update->Step(w, 0.0, a, &a);
    update->Step(w, 0.0, b, &b);
    EXPECT_EQ(w, Vector::Zero(4));
    update->Step(w, -5.0, b, nullptr);
    const double e_a = (1 - std::pow(decay, 10)) * std::pow(decay, 2);  // filled 10 steps, faded 2
    EXPECT_LT(testing::ValueFromFeatures(w, a), 0);
    EXPECT_NEAR(w[0] / w[2], e_a * 0.6 / ((1 - decay) * (1 + decay) * 0.5), 1e-9);
  }
  // The same trace with a shorter time constant reaches back less far.
  LearnerConfig shorter = c;
  shorter.td.trace.time_constant = 0.02;
  Vector w_long = Vector::Zero(4), w_short = Vector::Zero(4);
  for (auto [config, w] : {std::pair{&c, &w_long}, std::pair{&shorter, &w_short}}) {
    auto update = MakeTdUpdate(*config, 4);
    for (int k = 0; k < 10; ++k) update->Step(*w, 0.0, a, &a);
    update->Step(*w, -5.0, b, nullptr);
  }
  EXPECT_LT(std::abs(w_short[0] / w_short[2]), std::abs(w_long[0] / w_long[2]));
}

TEST(TdUpdate, UnknownRuleOrBadTraceIsRefused) {
  LearnerConfig c = DefaultConfig();
  EXPECT_THROW(SetSetting(c, "td_update", "q_learning"), SettingError);
  EXPECT_THROW(SetSetting(c, "trace_time_constant", "0"), SettingError);
  EXPECT_THROW(SetSetting(c, "trace_eta", "1.5"), SettingError);
  EXPECT_THROW(SetSetting(c, "trace_eta", "nan"), SettingError);
  // The trace's numbers act only with the trace: switching the rule on is what they need.
  LearnerConfig d = DefaultConfig();
  SetSetting(d, "trace_eta", "0.5");
  EXPECT_EQ(d.td.update, "residual_gradient");
}

// TD from zero with the trace learns z1's reach from l = 0.6 to 1.0 as the residual
// gradient does (learning only, the default trainer). V = 0 commands nothing, so the
// untrained greedy rollout stands still.
TEST(TdUpdate, TraceLearnsAReachFromZero) {
  const auto& scene = CachedArm2dof();
  for (const std::string update : {"residual_gradient", "trace"}) {
    LearnerConfig config = scene.Config("default");
    config.value.model_prior.enabled = false;
    config.trainer.model_refit = false;
    config.td.update = update;
    // The rule alone: default's exploration (every other trial) costs TD from zero
    // samples (docs/deviations.md#exploration) and is not what this checks.
    config.td.exploration.sigma = 0.0;
    config.Validate();
    testing::ExpectTdFromZeroReachesZ1(config, 0, update);
  }
}

TEST(TargetFeature, IsOneMoreWeightWithTheSquaredDistanceAndItsGradient) {
  const auto& scene = CachedArm2dof();
  LearnerConfig config = scene.Config("default");
  config.value.model_prior.enabled = false;
  ValueFunction plain(scene.automaton, 0, config);
  config.value.target_feature = true;
  ValueFunction value(scene.automaton, 0, config);
  ASSERT_EQ(value.RbfSize(), plain.RbfSize() + 1);
  const Vector target = V({1.0, 0.2, 1.1, -0.3});
  value.SetTarget(target);
  value.weights().setLinSpaced(value.RbfSize(), -0.5, 0.5);
  const double w0 = value.weights()[value.RbfSize() - 1];
  plain.SetTarget(target);
  plain.weights() = value.weights().head(plain.RbfSize());
  const Vector x = V({0.7, 0.5, 0.9, 0.4});
  RbfFeatures features;
  EXPECT_NEAR(value.LearnedValue(x, &features), plain.LearnedValue(x) - w0 * (x - target).squaredNorm(), 1e-12);
  ASSERT_FALSE(features.index.empty());
  EXPECT_EQ(features.index.back(), value.RbfSize() - 1);
  EXPECT_NEAR(features.value.back(), -(x - target).squaredNorm(), 1e-15);
  EXPECT_NEAR(testing::ValueFromFeatures(value.weights(), features), value.LearnedValue(x), 1e-12);
  // dV/dx: the approximator's, plus the feature's -2 w0 (x - x_s) on every coordinate
  // it covers (without the prior, all of them).
  Vector with, without;
  value.Value(x, &with);
  plain.Value(x, &without);
  for (int k = 0; k < x.size(); ++k) EXPECT_NEAR(with[k] - without[k], -2 * w0 * (x[k] - target[k]), 1e-12) << k;
  // With the subtask layout's constant cost (no prior), V has the error of what z1
  // cannot move (everything but l) exactly: the feature covers l alone.
  config.value.rbf.layout = "subtask";
  ValueFunction constant(scene.automaton, 0, config);
  ASSERT_TRUE(constant.ConstantCost());
  constant.SetTarget(target);
  constant.weights().setZero();
  constant.weights()[constant.RbfSize() - 1] = 2.0;
  EXPECT_NEAR(constant.LearnedValue(x), -2.0 * (x[0] - target[0]) * (x[0] - target[0]), 1e-12);
}

}  // namespace
}  // namespace anticipate::learning
