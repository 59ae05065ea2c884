// value.approximator = random_features: random Fourier features behind the value
// function's interface, deterministic per seed, learning with the paper's TD rule.
#include "learning/random_features.h"

#include <gtest/gtest.h>

#include <cmath>

#include "learning/subgoal_automaton.h"
#include "learning/subtask_trainer.h"
#include "learning/td_learner.h"
#include "learning/value_function.h"
#include "learning/value_store.h"
#include "sim/analytic_plant.h"
#include "tests/learning/approximator_checks.h"
#include "tests/paper_scenes.h"
#include "tests/learning/z1_reach.h"

namespace anticipate::learning {
namespace {

using testing::CachedArm2dof;
using testing::V;

const sim::Box kBox{V({0, -1, 2}), V({1, 1, 4})};

TEST(RandomFeatures, GradientAndFeaturesMatchTheValue) {
  const RandomFeatures f(kBox, {0, 2}, 64, 0.3, 7);
  EXPECT_EQ(f.Size(), 65);  // and the bias
  const Vector w = Vector::LinSpaced(f.Size(), -1.0, 0.5);
  const Vector x = V({0.37, 0.9, 3.2});
  Vector g;
  RbfFeatures phi;
  const double v = f.Evaluate(w, x, &g, &phi);
  testing::ExpectGradientMatchesFiniteDifferences(f, w, x);
  EXPECT_EQ(g[1], 0.0);  // coordinate 1 is not among the features' coordinates
  EXPECT_NE(g[0], 0.0);
  ASSERT_EQ(phi.index.size(), 65u);
  EXPECT_NEAR(testing::ValueFromFeatures(w, phi), v, 1e-12);
  EXPECT_EQ(phi.value.back(), 1.0);  // the bias
}

TEST(RandomFeatures, TheSameSeedGivesTheSameFeaturesAndAnotherSeedOthers) {
  const Vector w = Vector::LinSpaced(257, -1.0, 1.0);
  const Vector x = V({0.2, 0, 2.5});
  const RandomFeatures a(kBox, {0, 2}, 256, 0.1, 42), b(kBox, {0, 2}, 256, 0.1, 42), c(kBox, {0, 2}, 256, 0.1, 43);
  EXPECT_EQ(a.Evaluate(w, x, nullptr, nullptr), b.Evaluate(w, x, nullptr, nullptr));
  EXPECT_NE(a.Evaluate(w, x, nullptr, nullptr), c.Evaluate(w, x, nullptr, nullptr));
}

TEST(RandomFeatures, RefusesADegenerateBoxCountOrLengthScale) {
  const sim::Box flat{V({0, 0}), V({1, 0})};
  EXPECT_THROW(RandomFeatures(flat, {1}, 8, 0.1, 1), std::invalid_argument);
  EXPECT_THROW(RandomFeatures(kBox, {0}, 0, 0.1, 1), std::invalid_argument);
  EXPECT_THROW(RandomFeatures(kBox, {0}, 8, 0.0, 1), std::invalid_argument);
  EXPECT_THROW(RandomFeatures(kBox, {0}, 8, NAN, 1), std::invalid_argument);
  EXPECT_THROW(RandomFeatures(kBox, {5}, 8, 0.1, 1), std::invalid_argument);
}

LearnerConfig FeaturesConfig() {
  LearnerConfig config = CachedArm2dof().Config("paper");
  config.value.rbf.layout = "invariant";
  config.value.approximator = "random_features";
  config.value.random_features.count = 256;
  config.value.random_features.length_scale = 0.3;
  return config;
}

TEST(RandomFeatures, ASubtaskGridNeedsTheGridOfGaussians) {
  LearnerConfig config = FeaturesConfig();
  EXPECT_NO_THROW(config.Validate());
  config.value.rbf.layout = "subtask";
  try {
    config.Validate();
    FAIL() << "random features with a subtask grid were accepted";
  } catch (const SettingError& e) {
    EXPECT_EQ(e.setting(), "value.rbf.layout");
  }
  config = FeaturesConfig();
  config.value.random_features.count = 0;
  EXPECT_THROW(config.Validate(), SettingError);
  config = FeaturesConfig();
  config.value.approximator = "tiles";
  EXPECT_THROW(config.Validate(), SettingError);
}

// A store's features depend on (its seed, the key) only: not on the order the keys
// are first used in. Another seed draws other features.
TEST(RandomFeatures, AStoresFeaturesFollowItsSeedAndTheKeyNotTheOrderOfUse) {
  const auto& scene = CachedArm2dof();
  const auto sga = BuildSubgoalAutomaton(scene.automaton);
  const LearnerConfig config = FeaturesConfig();
  ValueStore forward(scene.automaton, sga, config, 99), backward(scene.automaton, sga, config, 99),
      other(scene.automaton, sga, config, 100);
  const int edges = static_cast<int>(sga.edges.size());
  ASSERT_GE(edges, 2);
  for (int e = 0; e < edges; ++e) forward.ValueFor(e);
  for (int e = edges - 1; e >= 0; --e) backward.ValueFor(e);
  const Vector x = V({0.7, 0.3, 0.9, -0.2});
  for (int e = 0; e < edges; ++e) {
    ValueFunction& a = forward.ValueFor(e);
    ValueFunction& b = backward.ValueFor(e);
    ValueFunction& c = other.ValueFor(e);
    a.weights().setLinSpaced(-1.0, 1.0);
    b.weights().setLinSpaced(-1.0, 1.0);
    c.weights().setLinSpaced(-1.0, 1.0);
    EXPECT_EQ(a.Value(x), b.Value(x)) << "edge " << e;
    EXPECT_NE(a.Value(x), c.Value(x)) << "edge " << e;
  }
}

// approximator = auto is, per location, the grid where it has at most grid_limit
// Gaussians and the random features beyond: the same weights count and the same values
// as naming either (the 2-DOF arm's grid over its 4 coordinates: 8^4 = 4096).
TEST(RandomFeatures, AutoIsTheGridWhereItFitsAndTheFeaturesBeyond) {
  const auto& scene = CachedArm2dof();
  const auto sga = BuildSubgoalAutomaton(scene.automaton);
  LearnerConfig grid = FeaturesConfig(), features = FeaturesConfig();
  grid.value.approximator = "rbf_grid";
  grid.value.rbf.centres = 8;
  features.value.rbf.centres = 8;
  LearnerConfig fits = grid, beyond = grid;
  fits.value.approximator = beyond.value.approximator = "auto";
  fits.value.auto_choice.grid_limit = 4096;
  beyond.value.auto_choice.grid_limit = 4095;
  for (const LearnerConfig* c : {&grid, &features, &fits, &beyond}) EXPECT_NO_THROW(c->Validate());
  ValueStore g(scene.automaton, sga, grid, 5), f(scene.automaton, sga, features, 5), a(scene.automaton, sga, fits, 5),
      b(scene.automaton, sga, beyond, 5);
  const Vector x = V({0.7, 0.3, 0.9, -0.2});
  for (int e = 0; e < static_cast<int>(sga.edges.size()); ++e) {
    ValueFunction* vs[] = {&g.ValueFor(e), &f.ValueFor(e), &a.ValueFor(e), &b.ValueFor(e)};
    for (ValueFunction* v : vs) v->weights().setLinSpaced(-1.0, 1.0);
    EXPECT_EQ(vs[0]->RbfSize(), 4096) << "edge " << e;
    EXPECT_EQ(vs[2]->RbfSize(), vs[0]->RbfSize()) << "edge " << e;
    EXPECT_EQ(vs[2]->Value(x), vs[0]->Value(x)) << "edge " << e;
    EXPECT_EQ(vs[3]->RbfSize(), features.value.random_features.count + 1) << "edge " << e;
    EXPECT_EQ(vs[3]->Value(x), vs[1]->Value(x)) << "edge " << e;
  }
  LearnerConfig bad = fits;
  bad.value.auto_choice.grid_limit = 0;
  try {
    bad.Validate();
    FAIL() << "grid_limit 0 was accepted";
  } catch (const SettingError& e) {
    EXPECT_EQ(e.setting(), "value.auto.grid_limit");
  }
}

// TD from zero learns with random features as with the grid: z1's reach from l = 0.6
// to 1.0 under learning only (the default trainer: random starts, trials until the
// greedy rollout reaches; no model prior, no refit). V = 0 commands nothing, so the
// untrained greedy rollout stands still.
TEST(RandomFeatures, TdFromZeroLearnsAReach) {
  const auto& scene = CachedArm2dof();
  LearnerConfig config = scene.Config("default");
  config.value.model_prior.enabled = false;
  config.trainer.model_refit = false;
  config.value.approximator = "random_features";
  config.value.random_features.count = 256;
  config.value.random_features.length_scale = 0.3;
  config.Validate();
  testing::ExpectTdFromZeroReachesZ1(config, 5, "random features");
}

}  // namespace
}  // namespace anticipate::learning
