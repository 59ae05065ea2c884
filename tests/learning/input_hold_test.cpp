// td.input_hold (learning/linear_model.h HeldInputMap, read by ValueFunction's Eq. 7):
// what an input held for a while does to the state, in place of B.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "learning/linear_model.h"
#include "learning/setting.h"
#include "learning/subtask_trainer.h"
#include "learning/td_learner.h"
#include "learning/value_function.h"
#include "sim/analytic_plant.h"
#include "tests/learning/small_automata.h"

namespace anticipate::learning {
namespace {

LearnerConfig Holding(double hold) {
  LearnerConfig c = LearningConfig();
  c.td.input_hold = hold;
  c.Validate();
  return c;
}

TEST(InputHold, IsBItselfWhereTheInputsMoveTheStateDirectly) {
  const sim::HybridAutomaton ha = testing::Chain(2);  // x' = u, y held
  const sim::Location& z = ha.locations[0];
  EXPECT_EQ(RateTime(z, ha.InputLimits()), 0.0);
  const Matrix map = HeldInputMap(z, ha.InputLimits(), 0.25);
  EXPECT_EQ(map, z.B);  // exactly: a first-order location's Eq. 7 and traces do not change
  // Where what the input moves drives another coordinate (an object y trailing the
  // hand x with a lag L, y' = (x - y) / L), the held input moves that one too: over h,
  // y(h) = h - L + L e^{-h/L} from rest. Not nilpotent: the exponential's integral,
  // also where the series would cancel (L = 0.05 s against h = 2 s).
  for (const auto& [lag, hold] : {std::pair{0.5, 0.25}, std::pair{0.05, 1.0}}) {
    const sim::HybridAutomaton carry = testing::Carry(1.0, lag);
    const double h = hold * RateTime(carry.locations[0], carry.InputLimits());
    EXPECT_DOUBLE_EQ(h, hold * 2.0);  // the hand's range 2 m at 1 m/s
    const Matrix lagging = HeldInputMap(carry.locations[0], carry.InputLimits(), hold);
    EXPECT_NEAR(lagging(0, 0), 1.0, 1e-12) << lag;
    EXPECT_NEAR(lagging(1, 0), 1.0 - lag / h * (1.0 - std::exp(-h / lag)), 1e-12) << lag;
  }
}

TEST(InputHold, UnderAForceAddsWhatTheHeldInputDoesToThePosition) {
  sim::HybridAutomaton ha = testing::DoubleIntegrator("held");  // x'' = u, |u| <= 1, |v| <= 1
  const Vector limits = ha.InputLimits();
  EXPECT_DOUBLE_EQ(RateTime(ha.locations[0], limits), 2.0);  // v's range 2 m/s at 1 m/s^2
  // h = 0.25 x 2 s: (1/h) int_0^h (s, 1) ds = (h/2, 1), exact for the nilpotent A.
  Matrix map = HeldInputMap(ha.locations[0], limits, 0.25);
  EXPECT_NEAR(map(0, 0), 0.25, 1e-15);
  EXPECT_NEAR(map(1, 0), 1.0, 1e-15);
  EXPECT_EQ(HeldInputMap(ha.locations[0], limits, 0.0), ha.locations[0].B);
  // With viscous friction, v' = u - c v: (1/h) int_0^h e^{As} B ds in closed form.
  const double c = 0.7, h = 0.5;
  ha.locations[0].A(1, 1) = -c;
  map = HeldInputMap(ha.locations[0], limits, 0.25);
  const double decay = (1 - std::exp(-c * h)) / c;
  EXPECT_NEAR(map(1, 0), decay / h, 1e-12);
  EXPECT_NEAR(map(0, 0), (h - decay) / (c * h), 1e-12);
  // The time scale follows the input's authority: twice the gain, half the time.
  ha.locations[0].B(1, 0) = 2.0;
  EXPECT_DOUBLE_EQ(RateTime(ha.locations[0], limits), 1.0);
}

TEST(InputHold, DrivesAForceFromTheSlopeAlongThePosition) {
  const sim::HybridAutomaton ha = testing::DoubleIntegrator("held");
  const Vector along_x = (Vector(2) << 1.0, 0.0).finished();  // V rises with x, flat in v
  ValueFunction eq7(ha, 0, Holding(0.0));
  EXPECT_EQ(eq7.ControlFromGradient(along_x)[0], 0.0);  // B' dV/dx = 0: Eq. 7 does not push
  ValueFunction held(ha, 0, Holding(0.25));
  EXPECT_GT(held.ControlFromGradient(along_x)[0], 0.5);  // towards the higher V, nearly saturated
  EXPECT_LT(held.ControlFromGradient(-along_x)[0], -0.5);
  // The velocity's slope still counts as in Eq. 7: braking where V falls with speed.
  const Vector braking = (Vector(2) << 1.0, -1.0).finished();
  EXPECT_LT(held.ControlFromGradient(braking)[0], 0.0);
}

TEST(InputHold, IsRefusedWithTheModelPriorAndOutOfRange) {
  LearnerConfig c = DefaultConfig();
  ASSERT_TRUE(c.value.model_prior.enabled);
  c.td.input_hold = 0.25;
  try {
    c.Validate();
    FAIL() << "input_hold with the model prior was accepted";
  } catch (const SettingError& e) {
    EXPECT_EQ(e.setting(), "td.input_hold");
    EXPECT_NE(std::string(e.what()).find("value.model_prior.enabled"), std::string::npos) << e.what();
  }
  for (const double bad : {-0.1, 101.0, std::nan("")}) {
    LearnerConfig l = LearningConfig();
    l.td.input_hold = bad;
    EXPECT_THROW(l.Validate(), SettingError) << bad;
  }
}

// The behaviour it is for: rest-to-rest moves of a double integrator learned from
// zero (the `learning` preset's TD, no model), 25 of them across the invariant. Eq. 7
// with B waits for V's slope along v; the held input follows V's slope along x from
// the first trials. Measured at this commit: Eq. 7 reaches 24, with a median over the
// 25 of 48k TD samples; the held input (the preset's 0.1) all 25, with 10k.
TEST(InputHold, LearnsRestToRestMovesOfADoubleIntegratorOnFewerSamples) {
  std::vector<long> samples[2];
  int reached[2] = {0, 0};
  for (int with = 0; with < 2; ++with) {
    const LearnerConfig config = Holding(with ? 0.1 : 0.0);
    for (const double from : {0.05, 0.25, 0.45, 0.65, 0.85})
      for (const double to : {0.15, 0.35, 0.55, 0.75, 0.95}) {
        const sim::HybridAutomaton ha = testing::DoubleIntegrator("move");
        sim::AnalyticPlant plant(ha);
        ValueFunction v(ha, 0, config);
        const Vector target = (Vector(2) << to, 0.0).finished();
        v.SetTarget(target);
        const SubtaskGoal goal{target, ha.locations[0].InvariantSet(), (Vector(2) << 0.005, 0.05).finished()};
        sim::Rng rng(5);
        SimBudget budget(1e6);
        const TrainingResult r = TrainSubtask(plant, v, goal, (Vector(2) << from, 0.0).finished(), config, rng, budget);
        reached[with] += r.reached;
        samples[with].push_back(r.samples);
      }
    std::sort(samples[with].begin(), samples[with].end());
  }
  EXPECT_EQ(reached[0], 24);
  EXPECT_EQ(reached[1], 25);
  const long eq7 = samples[0][12], held = samples[1][12];  // medians over the 25
  EXPECT_LT(2 * held, eq7) << "held " << held << " against Eq. 7's " << eq7;
}

}  // namespace
}  // namespace anticipate::learning
