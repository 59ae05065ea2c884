#include "learning/model_refit.h"

#include <gtest/gtest.h>

#include <cmath>

#include "learning/subtask_trainer.h"
#include "learning/td_learner.h"
#include "learning/value_function.h"
#include "sim/analytic_plant.h"
#include "tests/learning/small_automata.h"

namespace anticipate::learning {
namespace {

using testing::Carry;

SubtaskGoal CarryGoal() {
  const auto model = Carry();
  return {(Vector(2) << 1.5, 1.5).finished(), model.locations[0].InvariantSet(), (Vector(2) << 0.01, 0.02).finished()};
}

TEST(ModelRefit, FitsTheRealisedGainAndHowFarTheCarriedObjectTrails) {
  // Transitions of the truth with gain 2 and a 6 ms lag, at inputs ramping up: the
  // realised input is twice the command, and x - y grows 6 mm per m/s of it, to 12 mm.
  const auto model = Carry();
  HeldRowMeter meter(WatchRows(model.locations[0]));
  InputResponseFit fit(model.locations[0], model.InputLimits(), 1.0, meter.rows());
  const double dt = 0.01, gain = 2, lag = 0.006;
  Vector x = (Vector(2) << 0.2, 0.2).finished();
  meter.See(x);
  for (int k = 1; k <= 20; ++k) {
    const Vector u = Vector::Constant(1, 0.05 * k);
    const double w = gain * u[0];
    Vector next(2);
    next << x[0] + w * dt, x[0] + w * dt - lag * w;  // the object at its steady trail
    fit.Add(x, u, next, dt);
    meter.See(next);
    x = next;
  }
  const InputResponse r = fit.Result(meter);
  EXPECT_EQ(meter.ConstraintDrift(), r.moved);  // the margins' measure is the refit's: one rule
  ASSERT_EQ(r.gain.size(), 1);
  // v = pinv(B) x' averages x' and y': the first step's y' includes the trail building up.
  EXPECT_GT(r.gain[0], 1.9);
  EXPECT_LT(r.gain[0], 2.6);
  ASSERT_EQ(r.sensitivity.size(), 1u);
  ASSERT_EQ(r.sensitivity[0].size(), 1);
  EXPECT_NEAR(r.sensitivity[0][0], lag, 0.001);
  EXPECT_DOUBLE_EQ(r.room[0], 0.01);
  EXPECT_NEAR(r.moved[0], lag * gain * 1.0, 1e-12);  // the trail at the last, fastest step
  // At full bound the fit predicts a trail of lag * gain * 1 m/s; half the room is 5 mm.
  const double scale = RefitInputScale(r, model.InputLimits(), 1.0);
  EXPECT_NEAR(scale, 0.005 / (r.sensitivity[0][0] * r.gain[0]), 1e-12);
  EXPECT_LT(scale, 0.6);
}

TEST(ModelRefit, ACoordinateTheLocationCannotMoveHasTheGoalsToleranceAsItsRoom) {
  // A turning arm (phi' = u) whose reach l the model holds; the plant flings l outward
  // by 2 cm per rad/s of turning. With a goal, l is a row of its own: its room is the
  // way to the goal window's face it moved toward, target + tolerance - start =
  // 0.801 + 0.005 - 0.8 = 6 mm (the other face is 4 mm away).
  sim::HybridAutomaton ha;
  ha.name = "turn";
  ha.variables = {{"phi", "rad"}, {"l", "m"}};
  ha.inputs = {{"u", "rad/s", 1.0}};
  ha.locations = {{"turn", Matrix::Zero(2, 2), (Matrix(2, 1) << 1, 0).finished(), Vector::Zero(2),
                   {(Vector(2) << -4, 0.5).finished(), (Vector(2) << 4, 1.2).finished()}, {}}};
  ha.task = {0, (Vector(2) << 0, 0.8).finished(), 0, {(Vector(2) << 0.9, 0.7).finished(), (Vector(2) << 1.1, 0.9).finished()}};
  sim::Validate(ha);
  const Vector target = (Vector(2) << 1.0, 0.801).finished(), tolerance = Vector::Constant(2, 0.005);
  HeldRowMeter meter(WatchRows(ha.locations[0], target, tolerance)), plain(WatchRows(ha.locations[0]));
  InputResponseFit fit(ha.locations[0], ha.InputLimits(), 1.0, meter.rows());
  InputResponseFit without(ha.locations[0], ha.InputLimits(), 1.0, plain.rows());
  Vector x = ha.task.initial_state;
  meter.See(x);
  plain.See(x);
  for (int k = 1; k <= 10; ++k) {
    const double w = 0.1 * k;
    Vector next(2);
    next << x[0] + w * 0.01, 0.8 + 0.02 * w;
    fit.Add(x, Vector::Constant(1, w), next, 0.01);
    without.Add(x, Vector::Constant(1, w), next, 0.01);
    meter.See(next);
    plain.See(next);
    x = next;
  }
  const InputResponse r = fit.Result(meter);
  ASSERT_EQ(r.sensitivity.size(), 2u);  // no invariant constraints: phi's row, then l's
  EXPECT_EQ(r.sensitivity[0].size(), 0);  // phi moves: not held
  ASSERT_EQ(r.sensitivity[1].size(), 1);
  EXPECT_NEAR(r.sensitivity[1][0], 0.02, 1e-9);
  EXPECT_NEAR(r.room[1], 0.006, 1e-12);
  EXPECT_NEAR(r.moved[1], 0.02, 1e-12);  // past its room: refit from
  EXPECT_NEAR(RefitInputScale(r, ha.InputLimits(), 1.0), 0.5 * 0.006 / (0.02 * r.gain[0]), 1e-9);
  EXPECT_TRUE(without.Result(plain).sensitivity.empty());  // no goal, no coordinate rows
}

TEST(ModelRefit, AnAngleWrappingRoundIsNoDataAndLeavesNoOffset) {
  // The carried object's angle wraps from +pi to -pi mid-trial: that step is left out,
  // and the row goes on from where it was, so the fit is that of the steady motion.
  sim::HybridAutomaton ha;
  ha.name = "wrap";
  ha.variables = {{"phi", "rad"}, {"phi_B", "rad"}};
  ha.inputs = {{"u", "rad/s", 1.0}};
  const double pi = 3.141592653589793;
  ha.locations = {{"turn", Matrix::Zero(2, 2), (Matrix(2, 1) << 1, 1).finished(), Vector::Zero(2),
                   {Vector::Constant(2, -pi), Vector::Constant(2, pi)}, {{(Vector(2) << 1, -1).finished(), -0.01, 0.01}}}};
  ha.task = {0, (Vector(2) << 3.0, 3.0).finished(), 0, {Vector::Constant(2, -pi), Vector::Constant(2, pi)}};
  sim::Validate(ha);
  HeldRowMeter meter(WatchRows(ha.locations[0]));
  InputResponseFit fit(ha.locations[0], ha.InputLimits(), 1.0, meter.rows());
  const double dt = 0.01, lag = 0.004;
  Vector x = (Vector(2) << 3.0, 3.0).finished();
  meter.See(x);
  for (int k = 1; k <= 30; ++k) {
    const double w = 0.05 * k;
    Vector next(2);
    next << x[0] + w * dt, x[0] + w * dt - lag * w;
    if (next[0] > pi) next[0] -= 2 * pi;  // the hand's angle wraps (observed in [-pi, pi])
    if (next[1] > pi) next[1] -= 2 * pi;
    fit.Add(x, Vector::Constant(1, w), next, dt);
    meter.See(next);
    x = next;
  }
  const InputResponse r = fit.Result(meter);
  EXPECT_EQ(meter.ConstraintDrift(), r.moved);  // the margins see the trail, not the wrap, too
  ASSERT_EQ(r.sensitivity.size(), 1u);
  ASSERT_EQ(r.sensitivity[0].size(), 1);
  EXPECT_NEAR(r.sensitivity[0][0], lag, 0.001);
  EXPECT_LT(r.moved[0], 0.01);  // the trail, not 2 pi
  EXPECT_LT(r.gain[0], 2.0);
}

TEST(ModelRefit, NeverRaisesTheBoundNorCutsItWithoutAMeasurement) {
  const auto model = Carry();
  const Vector limits = model.InputLimits();
  InputResponse nothing;  // a trial that moved nothing held
  EXPECT_EQ(RefitInputScale(nothing, limits, 0.7), 0.7);
  InputResponse tiny;
  tiny.gain = Vector::Constant(1, 1.0);
  tiny.sensitivity = {Vector::Constant(1, 1e-6)};  // a trail far inside the room
  tiny.room = {0.01};
  tiny.moved = {0.02};
  EXPECT_EQ(RefitInputScale(tiny, limits, 0.4), 0.4);
  InputResponse huge = tiny;
  huge.sensitivity = {Vector::Constant(1, 10.0)};  // no speed keeps it inside
  EXPECT_EQ(RefitInputScale(huge, limits, 1.0), kMinInputScale);
  InputResponse unmeasured = tiny;
  unmeasured.gain = Vector::Zero(1);  // never commanded hard enough: the model's gain 1
  unmeasured.sensitivity = {Vector::Constant(1, 0.01)};
  EXPECT_DOUBLE_EQ(RefitInputScale(unmeasured, limits, 1.0), 0.5);
  InputResponse inside = unmeasured;  // the same fit, but the row stayed inside its room
  inside.moved = {0.009};
  EXPECT_EQ(RefitInputScale(inside, limits, 1.0), 1.0);
}

TEST(ModelRefit, TheRefitBoundCarriesWhereTheModelsBoundLosesTheObject) {
  // Truth: a drive twice as strong as the model says, and an object that trails by
  // 10 ms of motion. At the model's bound the object trails by 2 cm and the carry
  // leaves its 1 cm invariant; the refit bound keeps it within 5 mm and arrives.
  const auto model = Carry();
  const auto truth = Carry(2.0, 0.01);
  for (const bool refit : {false, true}) {
    LearnerConfig config = DefaultConfig();
    config.trainer.td_learning = false;
    config.trainer.model_refit = refit;
    ValueFunction v(model, 0, config);
    v.SetTarget((Vector(2) << 1.5, 1.5).finished());
    sim::AnalyticPlant plant(truth);
    sim::Rng rng(1);
    SimBudget budget(1e6);
    const TrainingResult r = TrainSubtask(plant, v, CarryGoal(), model.task.initial_state, config, rng, budget);
    if (!refit) {
      EXPECT_FALSE(r.reached);
      EXPECT_EQ(r.rollout.end, sim::RolloutEnd::kLeftInvariant) << ToString(r.rollout.end);
      EXPECT_EQ(r.input_scale, 1.0);
      EXPECT_EQ(r.refits, 0);
      continue;
    }
    EXPECT_TRUE(r.reached) << ToString(r.rollout.end) << " at scale " << r.input_scale;
    EXPECT_GE(r.refits, 1);
    EXPECT_LT(r.input_scale, 0.5);
    EXPECT_EQ(v.InputScale(), r.input_scale);
    ASSERT_EQ(r.rollout.constant_drift.size(), 1u);
    // Inside the room, above the half the refit aims at: the trial it refit from lost
    // the object while the trail was still building up, so the fit under-reads it.
    EXPECT_LT(r.rollout.constant_drift[0], 0.01);
    EXPECT_GT(r.rollout.constant_drift[0], 0.004);
    ASSERT_GE(r.curve.size(), 2u);                    // the rollout that lost the object, then the one that carried it
    EXPECT_FALSE(r.curve.front().reached);
    EXPECT_TRUE(r.curve.back().reached);
  }
}

TEST(ModelRefit, ACutThatDoesNotHelpIsUndone) {
  // What the model holds (y) drifts at 5 cm/s whatever the input does (a released
  // ball rolling on): the rollout times out with y out of its window, the refit cuts
  // the bound, the rerun times out the same way, and the cut is undone.
  sim::HybridAutomaton model;
  model.name = "roll";
  model.variables = {{"x", "m"}, {"y", "m"}};
  model.inputs = {{"u", "m/s", 0.5}};
  model.locations = {{"a", Matrix::Zero(2, 2), (Matrix(2, 1) << 1, 0).finished(), Vector::Zero(2),
                      {Vector::Zero(2), Vector::Ones(2)}, {}}};
  model.task = {0, (Vector(2) << 0.1, 0.5).finished(), 0, {(Vector(2) << 0.79, 0).finished(), (Vector(2) << 0.81, 1).finished()}};
  sim::Validate(model);
  auto truth = model;
  truth.locations[0].c = (Vector(2) << 0, 0.05).finished();
  LearnerConfig config = DefaultConfig();
  config.trainer.td_learning = false;
  config.trainer.trial_seconds = 3.0;
  ValueFunction v(model, 0, config);
  v.SetTarget((Vector(2) << 0.8, 0.5).finished());
  const SubtaskGoal goal{(Vector(2) << 0.8, 0.5).finished(), model.locations[0].InvariantSet(), Vector::Constant(2, 0.01)};
  sim::AnalyticPlant plant(truth);
  sim::Rng rng(1);
  SimBudget budget(1e6);
  const TrainingResult r = TrainSubtask(plant, v, goal, model.task.initial_state, config, rng, budget);
  EXPECT_FALSE(r.reached);
  ASSERT_EQ(r.curve.size(), 2u);  // the rollout, and the rerun at the cut bound
  EXPECT_EQ(r.refits, 0);
  EXPECT_EQ(r.input_scale, 1.0);
  EXPECT_EQ(v.InputScale(), 1.0);
}

TEST(ModelRefit, ScalesEq7AndRefusesAScaleOutsideZeroToOne) {
  const auto model = Carry();
  ValueFunction v(model, 0, DefaultConfig());
  const Vector g = (Vector(2) << 3.0, 1.0).finished();
  const Vector full = v.ControlFromGradient(g);
  v.SetInputScale(0.25);
  EXPECT_NEAR(v.ControlFromGradient(g)[0], 0.25 * full[0], 1e-15);
  for (double bad : {0.0, -0.5, 1.5, std::nan("")}) EXPECT_THROW(v.SetInputScale(bad), std::invalid_argument) << bad;
  EXPECT_EQ(v.InputScale(), 0.25);
}

}  // namespace
}  // namespace anticipate::learning
