#include "learning/subtask_trainer.h"
#include "learning/td_learner.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>

#include "learning/value_function.h"
#include "sim/analytic_plant.h"
#include "tests/learning/small_automata.h"

namespace anticipate::learning {
namespace {

// One location: x' = u on [0, 1], |u| <= 0.5.
sim::HybridAutomaton Line() {
  sim::HybridAutomaton ha;
  ha.name = "line";
  ha.variables = {{"x", "m"}};
  ha.inputs = {{"u", "m/s", 0.5}};
  ha.locations = {{"a", Matrix::Zero(1, 1), Matrix::Ones(1, 1), Vector::Zero(1), {Vector::Zero(1), Vector::Ones(1)}, {}}};
  ha.task = {0, Vector::Constant(1, 0.1), 0, {Vector::Constant(1, 0.79), Vector::Constant(1, 0.81)}};
  sim::Validate(ha);
  return ha;
}

SubtaskGoal GoalAt(double x, double tol) {
  return {Vector::Constant(1, x), {{Vector::Zero(1), Vector::Ones(1)}, {}}, Vector::Constant(1, tol)};
}

TEST(ControlLaw, MatchesEq7AndSaturates) {
  const auto ha = Line();
  LearnerConfig config = PaperConfig();
  ValueFunction v(ha, 0, config);
  // With a given gradient g: u = (2/pi) umax atan(B' g / nu).
  for (double g : {-3.0, -0.004, 0.0, 0.001, 0.02, 50.0}) {
    const double u = v.ControlFromGradient(Vector::Constant(1, g))[0];
    EXPECT_NEAR(u, (2 / std::numbers::pi) * 0.5 * std::atan(g / config.td.nu), 1e-15);
    EXPECT_LT(std::abs(u), 0.5);
  }
  EXPECT_NEAR(v.ControlFromGradient(Vector::Constant(1, 1e9))[0], 0.5, 1e-9);
  EXPECT_NEAR(v.ControlFromGradient(Vector::Constant(1, -1e9))[0], -0.5, 1e-9);
}

TEST(Reward, IsTheQuadraticErrorPlusTheTanIntegral) {
  const auto ha = Line();
  ValueFunction v(ha, 0, PaperConfig());
  v.SetTarget(Vector::Constant(1, 0.8));
  // int_0^u nu tan(pi v / (2 umax)) dv by the midpoint rule.
  const double u = 0.3, nu = 0.01, umax = 0.5;
  double integral = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) integral += nu * std::tan(std::numbers::pi * ((i + 0.5) * u / n) / (2 * umax)) * u / n;
  EXPECT_NEAR(v.Reward(Vector::Constant(1, 0.5), Vector::Constant(1, u)), -0.09 - integral, 1e-9);
}

// td.reward = distance: -|x - x_s| (Euclidean) beside the same control cost, and only
// where V has no split of the quadratic error (no model prior, the invariant layout).
TEST(Reward, DistanceIsTheEuclideanErrorPlusTheSameControlCost) {
  const auto ha = Line();
  LearnerConfig config = PaperLiteralConfig();
  ValueFunction quadratic(ha, 0, config);
  SetSetting(config, "reward", "distance");
  config.Validate();
  ValueFunction distance(ha, 0, config);
  for (ValueFunction* v : {&quadratic, &distance}) v->SetTarget(Vector::Constant(1, 0.8));
  const Vector x = Vector::Constant(1, 0.5), u = Vector::Constant(1, 0.3);
  const double control = -quadratic.Reward(x, u) - 0.09;
  EXPECT_GT(control, 0);
  EXPECT_NEAR(distance.Reward(x, u), -0.3 - control, 1e-12);
  // Near the subgoal the distance's slope stays 1 where the square's vanishes.
  const Vector rest = Vector::Zero(1);
  const double h = 1e-6;
  const auto slope = [&](const ValueFunction& v, double at) {
    return (v.Reward(Vector::Constant(1, at + h), rest) - v.Reward(Vector::Constant(1, at - h), rest)) / (2 * h);
  };
  EXPECT_NEAR(slope(distance, 0.79), 1.0, 1e-6);
  EXPECT_NEAR(slope(quadratic, 0.79), 0.02, 1e-6);

  LearnerConfig prior = DefaultConfig();
  EXPECT_THROW(SetSetting(prior, "reward", "distance"), SettingError);
  LearnerConfig subtask = PaperConfig();
  EXPECT_THROW(SetSetting(subtask, "reward", "distance"), SettingError);
  EXPECT_THROW(SetSetting(config, "reward", "cubic"), SettingError);
}

TEST(TdLearner, UpdateLowersTheTdErrorOnAFixedTrajectory) {
  // x' = 0: whatever the weights, the trajectory stays at x = 0.1, so the TD error
  // before and after learning is measured on the same states.
  auto ha = Line();
  ha.locations[0].B.setZero();
  // The grid over the invariant: with rbf_layout=subtask a location that moves nothing
  // has all of V exact (its error is constant) and TD has nothing to learn.
  LearnerConfig config = PaperLiteralConfig();
  ValueFunction v(ha, 0, config);
  v.SetTarget(Vector::Constant(1, 0.8));
  sim::AnalyticPlant plant(ha);
  const SubtaskGoal goal = GoalAt(0.8, 0.01);
  TrialOptions evaluate;
  evaluate.learn = false;
  evaluate.max_seconds = 1.0;
  const double before = RunTrial(plant, v, goal, Vector::Constant(1, 0.1), config, evaluate).mean_abs_td;
  TrialOptions learn = evaluate;
  learn.learn = true;
  RunTrial(plant, v, goal, Vector::Constant(1, 0.1), config, learn);
  const double after = RunTrial(plant, v, goal, Vector::Constant(1, 0.1), config, evaluate).mean_abs_td;
  EXPECT_GT(before, 0.0);
  EXPECT_LT(after, 0.5 * before);
  EXPECT_GT(v.weights().norm(), 0.0);
}

// trainer.stall_seconds: a learning trial that has not come a tolerance closer to its
// subgoal for that long ends there (kStalled); one that approaches runs on; a greedy
// rollout is never cut.
// td.exit: a trial that leaves the invariant ends with V after it the discounted cost
// of staying at the exit (stay), or at the invariant's corner farthest from x_s (worst).
TEST(ExitValue, WorstChargesLeavingAsStayingAtTheFarthestCorner) {
  auto ha = Line();
  ha.locations[0].c = Vector::Constant(1, 1.0);  // a drift of 1 m/s carries the state out at x = 1
  const SubtaskGoal goal = GoalAt(0.8, 0.01);
  std::vector<double> learned;
  for (const char* exit : {"stay", "worst"}) {
    LearnerConfig config = PaperLiteralConfig();
    SetSetting(config, "exit_value", exit);
    ValueFunction v(ha, 0, config);
    v.SetTarget(goal.target);
    sim::AnalyticPlant plant(ha);
    TrialOptions options;
    const TrialResult r = RunTrial(plant, v, goal, Vector::Constant(1, 0.9), config, options);
    ASSERT_EQ(r.end, sim::RolloutEnd::kLeftInvariant);
    learned.push_back(v.LearnedValue(Vector::Constant(1, 0.99)));
  }
  // The corner farthest from 0.8 in [0, 1] is 0: staying there costs 0.64 a second
  // against the exit's 0.04, so the state before the exit learns a lower value.
  EXPECT_LT(learned[1], learned[0] - 1e-3);
  EXPECT_LT(learned[0], 0.0);
  LearnerConfig bad = PaperLiteralConfig();
  EXPECT_THROW(SetSetting(bad, "exit_value", "penalty"), SettingError);
}

TEST(TdLearner, ALearningTrialThatStopsApproachingEndsStalled) {
  const auto ha = Line();
  LearnerConfig config = DefaultConfig();
  config.value.model_prior.enabled = false;
  config.trainer.model_refit = false;
  config.Validate();
  sim::AnalyticPlant plant(ha);
  const SubtaskGoal goal = GoalAt(0.8, 0.01);
  const Vector start = Vector::Constant(1, 0.1);
  TrialOptions learn;
  learn.max_seconds = 10;
  learn.stall_seconds = 0.5;
  {
    auto still = ha;  // nothing moves: the state rests however V learns
    still.locations[0].B.setZero();
    sim::AnalyticPlant resting(still);
    ValueFunction v(still, 0, config);
    v.SetTarget(goal.target);
    const TrialResult stalled = RunTrial(resting, v, goal, start, config, learn);
    EXPECT_EQ(stalled.end, sim::RolloutEnd::kStalled);
    EXPECT_EQ(stalled.steps, std::lround(0.5 / config.td.time_step));
    TrialOptions full = learn;
    full.stall_seconds = 0;
    ValueFunction w(still, 0, config);
    w.SetTarget(goal.target);
    const TrialResult whole = RunTrial(resting, w, goal, start, config, full);
    EXPECT_EQ(whole.end, sim::RolloutEnd::kTimeOut);
    EXPECT_EQ(whole.steps, std::lround(10 / config.td.time_step));
    // TrainSubtask cuts its learning trials so, never its greedy rollouts.
    LearnerConfig stalling = config;
    stalling.trainer.stall_seconds = 0.5;
    ValueFunction u(still, 0, stalling);
    u.SetTarget(goal.target);
    sim::Rng rng(3);
    SimBudget budget(1e6);
    const TrainingResult trained = TrainSubtask(resting, u, goal, start, stalling, rng, budget);
    EXPECT_FALSE(trained.reached);
    EXPECT_EQ(trained.rollout.end, sim::RolloutEnd::kTimeOut);
    EXPECT_EQ(trained.rollout.steps, std::lround(stalling.trainer.trial_seconds / stalling.td.time_step));
    EXPECT_EQ(trained.samples, trained.trials * std::lround(0.5 / stalling.td.time_step));
  }
  // The model prior's V drives towards 0.8 at up to 0.5 m/s: the trial moves on and
  // reaches (the slow final approach moves more than the tolerance in 0.5 s).
  LearnerConfig with_prior = DefaultConfig();
  ValueFunction v(ha, 0, with_prior);
  v.SetTarget(goal.target);
  const TrialResult moving = RunTrial(plant, v, goal, start, with_prior, learn);
  EXPECT_EQ(moving.end, sim::RolloutEnd::kReached) << ToString(moving.end) << " at " << moving.state[0];
}

class SingleLocation : public ::testing::TestWithParam<bool> {};

TEST_P(SingleLocation, ReachingTaskIsLearned) {
  const auto ha = Line();
  LearnerConfig config = GetParam() ? DefaultConfig() : PaperConfig();
  config.trainer.trials = 30;
  config.trainer.max_trials = std::max(config.trainer.max_trials, config.trainer.trials);
  ValueFunction v(ha, 0, config);
  v.SetTarget(Vector::Constant(1, 0.8));
  sim::AnalyticPlant plant(ha);
  sim::Rng rng(3);
  SimBudget budget(1e6);
  const SubtaskGoal goal = GoalAt(0.8, 0.01);
  // Before learning (paper: w = 0) the arm does not move.
  TrialOptions greedy;
  greedy.learn = false;
  if (!GetParam()) {
    EXPECT_NE(RunTrial(plant, v, goal, Vector::Constant(1, 0.1), config, greedy).end, sim::RolloutEnd::kReached);
  }
  const auto result = TrainSubtask(plant, v, goal, Vector::Constant(1, 0.1), config, rng, budget);
  EXPECT_TRUE(result.reached) << ToString(result.rollout.end) << " at " << result.rollout.state[0];
  EXPECT_NEAR(result.rollout.state[0], 0.8, 0.01);
  EXPECT_LT(result.rollout.seconds, 3.0);  // 0.7 m at 0.5 m/s is 1.4 s
}

INSTANTIATE_TEST_SUITE_P(PaperAndDefault, SingleLocation, ::testing::Bool(),
                         [](const auto& info) { return info.param ? "default" : "paper"; });


// A double integrator x'' = u, |u| <= 1, on x in [0, 1], |v| <= 1: a target with a
// velocity is a point the state can only pass through.
sim::HybridAutomaton Sprinter() {
  sim::HybridAutomaton ha = testing::DoubleIntegrator("sprinter");
  ha.task.final_set = {(Vector(2) << 0.59, 0.49).finished(), (Vector(2) << 0.61, 0.51).finished()};
  sim::Validate(ha);
  return ha;
}

TEST(TrialResult, MeasuresHowFarThePlantMovesWhatTheModelHoldsConstant) {
  // The model: x' = u, y constant, with y in [0, 1] as an invariant constraint. The
  // plant: y drifts at 0.05 m/s (a carried object slipping).
  sim::HybridAutomaton model;
  model.name = "slip";
  model.variables = {{"x", "m"}, {"y", "m"}};
  model.inputs = {{"u", "m/s", 0.5}};
  const Matrix B = (Matrix(2, 1) << 1, 0).finished();
  const sim::Box box{Vector::Zero(2), Vector::Ones(2)};
  model.locations = {{"a", Matrix::Zero(2, 2), B, Vector::Zero(2), box,
                      {{(Vector(2) << 0, 1).finished(), 0.0, 1.0}, {(Vector(2) << 1, 0).finished(), 0.0, 1.0}}}};
  model.task = {0, (Vector(2) << 0.1, 0.5).finished(), 0, {(Vector(2) << 0.79, 0).finished(), (Vector(2) << 0.81, 1).finished()}};
  sim::Validate(model);
  auto truth = model;
  truth.locations[0].c = (Vector(2) << 0, 0.05).finished();
  sim::AnalyticPlant plant(truth);
  const LearnerConfig config = DefaultConfig();
  ValueFunction v(model, 0, config);
  v.SetTarget((Vector(2) << 0.8, 0.5).finished());
  const SubtaskGoal goal{(Vector(2) << 0.8, 0.5).finished(), model.locations[0].InvariantSet(),
                         (Vector(2) << 0.01, 1.0).finished()};
  TrialOptions greedy;
  greedy.learn = false;
  const TrialResult r = RunTrial(plant, v, goal, model.task.initial_state, config, greedy);
  ASSERT_EQ(r.end, sim::RolloutEnd::kReached) << ToString(r.end);
  ASSERT_EQ(r.constant_drift.size(), 2u);
  EXPECT_NEAR(r.constant_drift[0], 0.05 * r.seconds, 1e-6);  // y: the model holds it, the plant does not
  EXPECT_EQ(r.constant_drift[1], 0.0);                        // x: the input moves it, not a model error
}

// rbf_layout=subtask (the paper preset's reading): the grid follows the subtask, what
// was learned carries over, and a coordinate the location cannot move costs its
// constant error exactly, -tau e^2, outside what TD learns.
TEST(SubtaskLayout, GridFollowsTheSubtaskKeepsWhatWasLearnedAndCostsWhatCannotMove) {
  sim::HybridAutomaton ha;
  ha.name = "slide";
  ha.variables = {{"x", "m"}, {"y", "m"}};
  ha.inputs = {{"u", "m/s", 0.5}};
  const sim::Box box{Vector::Zero(2), Vector::Ones(2)};
  ha.locations = {{"a", Matrix::Zero(2, 2), (Matrix(2, 1) << 1, 0).finished(), Vector::Zero(2), box, {}}};
  ha.task = {0, (Vector(2) << 0.2, 0.5).finished(), 0, {(Vector(2) << 0.79, 0).finished(), (Vector(2) << 0.81, 1).finished()}};
  sim::Validate(ha);
  LearnerConfig config = PaperConfig();
  ASSERT_EQ(config.value.rbf.layout, "subtask");
  config.value.rbf.centres = 8;  // the figures below are for 8 per dimension
  ValueFunction v(ha, 0, config);
  EXPECT_EQ(v.RbfSize(), 64);  // 8 x 8 over the invariant until a subtask lays it
  // A smooth learned V: each weight the value at its centre of V(x, y) = -(x - 0.8)^2.
  for (int k = 0; k < v.RbfSize(); ++k) {
    const double x = (k / 8) / 7.0;
    v.weights()[k] = -(x - 0.8) * (x - 0.8);
  }
  const Vector target = (Vector(2) << 0.8, 0.5).finished();
  v.SetTarget(target);
  std::vector<double> before;
  for (double x = 0.3; x <= 0.71; x += 0.1) before.push_back(v.LearnedValue((Vector(2) << x, 0.5).finished()));
  const Vector entry = (Vector(2) << 0.2, 0.5).finished();
  v.LayOver(entry);
  EXPECT_EQ(v.RbfSize(), 8);  // x only: y is not moved by the location
  // Each new weight is the old V at its centre: a normalised grid smooths that once
  // more (here by a tenth of V's range), keeping the shape: still rising to x_s.
  int i = 0;
  double last = -INFINITY;
  for (double x = 0.3; x <= 0.71; x += 0.1, ++i) {
    const double now = v.LearnedValue((Vector(2) << x, 0.5).finished());
    EXPECT_NEAR(now, before[i], 0.02) << x;
    EXPECT_GT(now, last) << x;
    last = now;
  }
  const Vector laid = v.weights();
  v.LayOver(entry);  // the same box: nothing changes
  EXPECT_EQ(v.weights(), laid);
  // y = 0.7 where the target has 0.5: V adds -tau 0.2^2, its gradient -2 tau 0.2; TD's part does not.
  const Vector off = (Vector(2) << 0.5, 0.7).finished();
  const Vector on = (Vector(2) << 0.5, 0.5).finished();
  Vector g_off, g_on;
  EXPECT_NEAR(v.Value(off, &g_off) - v.Value(on, &g_on), -config.td.tau * 0.04, 1e-12);
  EXPECT_NEAR(g_off[1], -2 * config.td.tau * 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(v.LearnedValue(off), v.LearnedValue(on));
  const Vector u = Vector::Zero(1);
  EXPECT_DOUBLE_EQ(v.LearnedReward(off, u), v.LearnedReward(on, u));
  // The literal reading keeps its one grid over the invariant.
  ValueFunction literal(ha, 0, PaperLiteralConfig());
  literal.SetTarget(target);
  literal.LayOver(entry);
  EXPECT_EQ(literal.RbfSize(), 64);
}

TEST(KeepBest, TrainingNeverTurnsAReachingValueIntoAMissingOne) {
  // The model says x' = u; the plant pushes back (x' = u - k x). With k = 0.2 V_model's
  // law settles short of x_s and TD on the plant's trials closes the gap; with
  // k = 0.05 it reaches before any training. Over learning rates and seeds, one
  // forced batch (no early stopping): whatever it does, training ends with the best
  // rollout's weights, and a V that reached still reaches. Online (the paper's rule,
  // where eta = 1 breaks a reaching V) and with parallel_batches.
  const auto model = Line();
  const SubtaskGoal goal = GoalAt(0.8, 0.01);
  int restored = 0, runs = 0, reached_before = 0, learned = 0, rescued = 0;
  for (double pushback : {0.05, 0.2}) {
    auto truth = model;
    truth.locations[0].A = Matrix::Constant(1, 1, -pushback);
    for (double eta : {0.02, 1.0}) {
      for (std::uint64_t seed = 1; seed <= 8; ++seed) {
        LearnerConfig config = DefaultConfig();
        // Plain TD: it is what breaks a reaching V here (learning only the plant's
        // deviation from the model breaks none, and the guarantee would go unexercised).
        config.value.model_prior.deviation_td = false;
        config.trainer.batches = (seed > 4) ? "parallel" : "sequential";
        config.trainer.early_stopping = false;
        config.trainer.until_reached = false;
        config.td.eta = eta;
        config.trainer.trials = 8;
        config.trainer.trial_seconds = 3.0;
        ValueFunction v(model, 0, config);
        v.SetTarget(Vector::Constant(1, 0.8));
        sim::AnalyticPlant plant(truth);
        sim::Rng rng((seed - 1) % 4 + 1);
        SimBudget budget(1e6);
        const TrainingResult r = TrainSubtask(plant, v, goal, Vector::Constant(1, 0.1), config, rng, budget);
        ++runs;
        ASSERT_EQ(r.curve.size(), 2u);  // before training and after the batch
        EXPECT_EQ(r.curve.front().trials, 0);
        EXPECT_EQ(r.curve.back().trials, 8);
        EXPECT_GT(r.curve.back().samples, 0);
        if (r.curve.front().reached) {
          ++reached_before;
          rescued += !r.curve.back().reached;  // the batch broke it; the kept weights did not
          EXPECT_TRUE(r.reached) << "k " << pushback << " eta " << eta << " seed " << seed;
        }
        learned += !r.curve.front().reached && r.reached;
        // The kept weights are the best rollout's: rerunning it ends the same way.
        const LearningPoint& best = r.restored ? r.curve.front() : r.curve.back();
        TrialOptions greedy;
        greedy.learn = false;
        greedy.max_seconds = config.trainer.trial_seconds;
        sim::AnalyticPlant fresh(truth);
        const TrialResult again = RunTrial(fresh, v, goal, Vector::Constant(1, 0.1), config, greedy);
        EXPECT_EQ(again.end == sim::RolloutEnd::kReached, best.reached);
        restored += r.restored;
      }
    }
  }
  EXPECT_GT(reached_before, 0);  // the guarantee was exercised ...
  EXPECT_GT(rescued, 0);         // ... where a batch did break a reaching V
  EXPECT_GT(learned, 0);         // and TD closed the model's gap somewhere
  std::printf("keep_best: %d of %d trainings restored earlier weights; %d reached before training, "
              "%d of them broken by the batch; %d reached only after it\n", restored, runs, reached_before, rescued, learned);
}

TEST(TdLearning, OffRunsTheGreedyLawAloneAndOnClosesTheModelsGap) {
  // As above: the plant pushes back (x' = u - 0.2 x), so V_model alone settles short.
  const auto model = Line();
  auto truth = model;
  truth.locations[0].A = Matrix::Constant(1, 1, -0.2);
  const SubtaskGoal goal = GoalAt(0.8, 0.01);
  for (bool learning : {false, true}) {
    LearnerConfig config = DefaultConfig();
    config.trainer.td_learning = learning;
    config.trainer.trial_seconds = 3.0;
    ValueFunction v(model, 0, config);
    v.SetTarget(Vector::Constant(1, 0.8));
    sim::AnalyticPlant plant(truth);
    sim::Rng rng(1);
    SimBudget budget(1e6);
    const TrainingResult r = TrainSubtask(plant, v, goal, Vector::Constant(1, 0.1), config, rng, budget);
    if (!learning) {
      EXPECT_EQ(r.trials, 0);
      EXPECT_EQ(r.samples, 0);
      EXPECT_EQ(r.curve.size(), 1u);
      EXPECT_FALSE(r.reached);
      EXPECT_EQ(v.weights().norm(), 0.0);
    } else {
      EXPECT_GT(r.trials, 0);
      EXPECT_TRUE(r.reached);
    }
  }
}

TEST(MovingTarget, IsReachedAtSpeedWhereARestingPointLawStopsShort) {
  const auto ha = Sprinter();
  const Vector target = (Vector(2) << 0.6, 0.5).finished();
  const SubtaskGoal goal{target, ha.locations[0].InvariantSet(), Vector::Constant(2, 0.01)};
  sim::AnalyticPlant plant(ha);
  TrialOptions greedy;
  greedy.learn = false;
  greedy.max_seconds = 10.0;
  for (bool moving : {true, false}) {
    LearnerConfig config = DefaultConfig();
    config.value.model_prior.moving_targets = moving;
    ValueFunction v(ha, 0, config);
    v.SetTarget(target);
    EXPECT_EQ(v.MovingTarget(), moving);
    const TrialResult r = RunTrial(plant, v, goal, (Vector(2) << 0.1, 0.0).finished(), config, greedy);
    if (moving) {
      EXPECT_EQ(r.end, sim::RolloutEnd::kReached) << ToString(r.end) << " at " << r.state.transpose();
      EXPECT_NEAR(r.state[1], 0.5, 0.01);
    } else {
      // -e'Pe treats (0.6, 0.5) as a resting point: the loop's equilibrium is at rest
      // past it (x_s + K_v v_s / K_p, here beyond the invariant), and it sweeps
      // through x = 0.6 at the wrong speed.
      EXPECT_NE(r.end, sim::RolloutEnd::kReached);
      EXPECT_GT(r.state[0], 0.6);
      EXPECT_GT(std::abs(r.state[1] - 0.5), 0.01);
    }
  }
}

TEST(MovingTarget, AimsAtTheNearestUpstreamPointAndHoldsWhatCanBeHeld) {
  const auto ha = Sprinter();
  ValueFunction v(ha, 0, DefaultConfig());
  v.SetTarget((Vector(2) << 0.6, 0.5).finished());
  // On the target's own trajectory upstream (x < 0.6 at v = 0.5) the aim is the state itself.
  const Vector on = (Vector(2) << 0.3, 0.5).finished();
  EXPECT_LT((v.AimPoint(on) - on).norm(), 1e-6);
  double gradient_norm = 0;
  {
    Vector g;
    v.Value(on, &g);
    gradient_norm = g.norm();
  }
  EXPECT_LT(gradient_norm, 1e-6);
  // Downstream of it the aim is x_s itself: that point has been passed.
  const Vector past = (Vector(2) << 0.9, 0.5).finished();
  EXPECT_LT((v.AimPoint(past) - (Vector(2) << 0.6, 0.5).finished()).norm(), 1e-9);
  // A target at rest is aimed at as a point, with no feedforward.
  v.SetTarget((Vector(2) << 0.6, 0.0).finished());
  EXPECT_FALSE(v.MovingTarget());
  EXPECT_EQ(v.feedforward().norm(), 0.0);
  // A drift the input can cancel (x'' = u - 0.5) is held: u_ff = 0.5 and no motion.
  auto pushed = ha;
  pushed.locations[0].c = (Vector(2) << 0, -0.5).finished();
  ValueFunction w(pushed, 0, DefaultConfig());
  w.SetTarget((Vector(2) << 0.6, 0.0).finished());
  EXPECT_FALSE(w.MovingTarget());
  EXPECT_NEAR(w.feedforward()[0], 0.5, 1e-12);
  EXPECT_NEAR(w.ControlFromGradient(Vector::Zero(2))[0], 0.5, 1e-12);
}

}  // namespace
}  // namespace anticipate::learning
