#include "learning/run.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "tests/paper_scenes.h"
#include "tests/learning/small_automata.h"
#include "sim/analytic_plant.h"

namespace anticipate::learning {
namespace {

// A run on the analytic plant of `automaton` (copied), with the SGA built from it.
Run MakeRun(const sim::HybridAutomaton& automaton, const LearnerConfig& config, std::uint64_t seed) {
  auto ha = std::make_shared<const sim::HybridAutomaton>(automaton);
  auto sga = std::make_shared<const SubgoalAutomaton>(BuildSubgoalAutomaton(*ha));
  auto plant = std::make_unique<sim::AnalyticPlant>(*ha);
  return Run(std::move(ha), std::move(sga), config, seed, std::move(plant));
}

class Arm2dof : public ::testing::TestWithParam<int> {};

// The default without the whole-sequence switches: the course the paper's Table 1
// starts with (first s0 s14 sF, which fails), then the four-subtask route.
LearnerConfig WithoutAnticipation(LearnerConfig c) {
  c.upper.routes = "all";
  c.subgoals.policy = "reachable";  // the sequence policy's own fallback rule
  c.upper.repeated_failures = false;
  return c;
}

TEST_P(Arm2dof, DefaultConfigurationSolvesWithThePapersSequenceAndSubgoals) {
  const auto scene = testing::PaperArm2dof();
  const auto sga = BuildSubgoalAutomaton(scene.automaton);
  learning::Run run = MakeRun(scene.automaton, scene.Config("default"), GetParam());
  const SolveResult r = run.Solve();
  ASSERT_TRUE(r.solved) << ToString(r.status);
  // The model rules out s0 s14 sF (z4 cannot move the ball): the first plan is the paper's final one.
  EXPECT_EQ(sga.SequenceNames(r.first_sequence), "s0 s12 s23 s34 sF");
  EXPECT_EQ(r.iterations, 1);
  EXPECT_EQ(sga.SequenceNames(r.sequence), "s0 s12 s23 s34 sF");
  const double third = std::numbers::pi / 3;
  // x_s12 at l = 1.1 (the ball); x_s23 about (0.8, 0, 0.8, 0); x_s34 about (0.8, pi/3, 0.8, pi/3).
  const Vector s12 = r.subgoals.at(sga.FindState("s12"));
  const Vector s23 = r.subgoals.at(sga.FindState("s23"));
  const Vector s34 = r.subgoals.at(sga.FindState("s34"));
  EXPECT_NEAR(s12[0], 1.1, 0.01);
  EXPECT_NEAR((s23 - (Vector(4) << 0.8, 0, 0.8, 0).finished()).lpNorm<Eigen::Infinity>(), 0, 0.01);
  EXPECT_NEAR((s34 - (Vector(4) << 0.8, third, 0.8, third).finished()).lpNorm<Eigen::Infinity>(), 0, 0.01);
  EXPECT_TRUE(scene.automaton.task.final_set.Contains(r.final_state));
  EXPECT_EQ(r.final_location, 3);
  EXPECT_LE(r.iterations, scene.Config("default").budget.max_iterations);
}

TEST_P(Arm2dof, WithoutAnticipationTheFirstPlanIsTable1s) {
  const auto scene = testing::PaperArm2dof();
  const auto sga = BuildSubgoalAutomaton(scene.automaton);
  const SolveResult r = MakeRun(scene.automaton, WithoutAnticipation(scene.Config("default")), GetParam()).Solve();
  ASSERT_TRUE(r.solved) << ToString(r.status);
  EXPECT_EQ(sga.SequenceNames(r.first_sequence), "s0 s14 sF");
  EXPECT_EQ(sga.SequenceNames(r.sequence), "s0 s12 s23 s34 sF");
  EXPECT_GE(r.iterations, 2);
}

INSTANTIATE_TEST_SUITE_P(Seeds, Arm2dof, ::testing::Values(1, 2));

// A double integrator x'' = u, |u| <= 1, on x in [0, 1], |v| <= 1, from rest at 0.1:
// z1 -> z2 asks x in [0.59, 0.61] and v in [0.6, 0.7] (a hand-over at speed); in z2
// anything goes. The only subgoal is a moving target.
sim::HybridAutomaton HandoverAtSpeed() {
  return testing::DoubleIntegratorHandover("handover_at_speed", 0.59, 0.61, 0.6, 0.7, /*z2_moves=*/false, 0.1);
}

TEST(Run, AGuardThatDemandsASpeedIsMetByTrackingTheMovingTarget) {
  const auto ha = HandoverAtSpeed();
  LearnerConfig config = DefaultConfig();
  config.budget.max_iterations = 2;
  config.trainer.max_trials = 20;
  const SolveResult tracked = MakeRun(ha, config, 1).Solve();
  EXPECT_TRUE(tracked.solved) << ToString(tracked.status);
  EXPECT_EQ(tracked.iterations, 1);
  // As a resting point the same subgoal is swept through at the wrong speed, and the
  // little training allowed does not make up for it.
  config.value.model_prior.moving_targets = false;
  const SolveResult resting = MakeRun(ha, config, 1).Solve();
  EXPECT_FALSE(resting.solved);
}

// The paper preset (its readings: the grid over each subtask, Eq. 9 over the reachable
// part of a guard, reached within 0.005) solves the paper's task with TD alone: no
// model prior, every subtask of the realised sequence trained by its 10 trials.
class PaperPreset : public ::testing::TestWithParam<int> {};

TEST_P(PaperPreset, SolvesThePapersTaskByTdAloneOnTable1sCourse) {
  const auto scene = testing::PaperArm2dof();
  const auto sga = BuildSubgoalAutomaton(scene.automaton);
  LearnerConfig config = scene.Config("paper");
  ASSERT_FALSE(config.value.model_prior.enabled);
  config.budget.max_iterations = 10;
  const SolveResult r = MakeRun(scene.automaton, config, GetParam()).Solve();
  ASSERT_TRUE(r.solved) << ToString(r.status);
  EXPECT_EQ(sga.SequenceNames(r.first_sequence), "s0 s14 sF");  // all rewards equal: the shortest path
  EXPECT_EQ(sga.SequenceNames(r.sequence), "s0 s12 s23 s34 sF");
  EXPECT_GT(r.iterations, 1);
  ASSERT_FALSE(r.trace.empty());
  for (const SubtaskRecord& sub : r.trace.back().subtasks) {
    EXPECT_EQ(sub.trials, config.trainer.trials) << sga.states[sga.edges[sub.edge].to].name;
    EXPECT_GT(sub.samples, 0) << sga.states[sga.edges[sub.edge].to].name;
  }
  EXPECT_TRUE(scene.automaton.task.final_set.Contains(r.final_state));
  // The failed first plan's values fall (Table 1): W(s0) of iteration 2 below that of 1.
  ASSERT_GE(r.trace.size(), 2u);
  EXPECT_LT(r.trace[1].values[sga.FindState("s0")], r.trace[0].values[sga.FindState("s0")]);
}

INSTANTIATE_TEST_SUITE_P(Seeds, PaperPreset, ::testing::Values(1, 2));

TEST(Run, PaperLiteralPresetKeepsTheFirstPlanAndEndsHonestly) {
  const auto scene = testing::PaperArm2dof();
  const auto sga = BuildSubgoalAutomaton(scene.automaton);
  LearnerConfig config = scene.Config("paper_literal");
  EXPECT_EQ(config.value.rbf.layout, "invariant");
  EXPECT_FALSE((config.subgoals.policy == "reachable"));
  config.budget.max_iterations = 3;
  const SolveResult r = MakeRun(scene.automaton, config, 1).Solve();
  EXPECT_FALSE(r.solved);
  EXPECT_EQ(r.status, SolveStatus::kIterationBudget);
  EXPECT_EQ(sga.SequenceNames(r.first_sequence), "s0 s14 sF");
}

TEST(Run, PaperConfigurationEndsWithAnHonestStatusWithinBudget) {
  const auto scene = testing::PaperArm2dof();
  const auto sga = BuildSubgoalAutomaton(scene.automaton);
  LearnerConfig config = scene.Config("paper");
  config.budget.max_iterations = 3;
  learning::Run run = MakeRun(scene.automaton, config, 1);
  const SolveResult r = run.Solve();
  EXPECT_EQ(sga.SequenceNames(r.first_sequence), "s0 s14 sF");
  if (!r.solved) {
    EXPECT_EQ(r.status, SolveStatus::kIterationBudget);
    EXPECT_EQ(r.iterations, 3);
  }
  EXPECT_EQ(r.trace.size(), static_cast<std::size_t>(r.iterations));
}

TEST(Run, UnreachableGoalIsReportedNotSolved) {
  // The ball cannot be rotated if no transition grabs it: remove 12 and 43.
  auto scene = testing::PaperArm2dof();
  auto& ts = scene.automaton.transitions;
  ts.erase(ts.begin() + 7);  // 43
  ts.erase(ts.begin());      // 12
  LearnerConfig config = WithoutAnticipation(scene.Config("default"));
  config.budget.max_iterations = 4;
  learning::Run run = MakeRun(scene.automaton, config, 1);
  const SolveResult r = run.Solve();
  EXPECT_FALSE(r.solved);
  EXPECT_NE(r.status, SolveStatus::kSolved);
  EXPECT_GT(r.final_error, 0.5);
}

TEST(Run, InfeasibleTaskEndsAtOnceNamingWhatBlocksIt) {
  // As above, with the default: the model check finds no route and the run ends
  // before any trial, saying which guard the farthest route cannot reach.
  auto scene = testing::PaperArm2dof();
  auto& ts = scene.automaton.transitions;
  ts.erase(ts.begin() + 7);  // 43
  ts.erase(ts.begin());      // 12
  learning::Run run = MakeRun(scene.automaton, scene.Config("default"), 1);
  EXPECT_TRUE(run.Done());
  const SolveResult r = run.Solve();
  EXPECT_EQ(r.status, SolveStatus::kInfeasible);
  EXPECT_STREQ(ToString(r.status), "not solved: infeasible in the model");
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(r.sim_steps, 0);
  EXPECT_NE(r.infeasible_reason.find("no plan of the model reaches"), std::string::npos) << r.infeasible_reason;
  EXPECT_EQ(r.final_state, scene.automaton.task.initial_state);
}

TEST(Run, OnlyTheLongestRouteSolvesAndIsFoundFirst) {
  // The ball off the start axis and to another radius: only rotate, grab while
  // rotating, rotate back, carry, rotate, release (six subtasks) can do it.
  auto scene = testing::PaperArm2dof();
  auto& task = scene.automaton.task;
  task.initial_state << 0.5, 0, 0.9, 1.0;
  task.final_set.lo << 0.69, -0.02, 0.69, -0.52;
  task.final_set.hi << 0.71, 0.02, 0.71, -0.48;
  const auto sga = BuildSubgoalAutomaton(scene.automaton);
  const SolveResult r = MakeRun(scene.automaton, scene.Config("default"), 1).Solve();
  ASSERT_TRUE(r.solved) << ToString(r.status);
  EXPECT_EQ(sga.SequenceNames(r.sequence), "s0 s14 s43 s32 s23 s34 sF");
  EXPECT_EQ(r.iterations, 1);
  // Without anticipation that route is never planned within the budget.
  LearnerConfig old = WithoutAnticipation(scene.Config("default"));
  const SolveResult before = MakeRun(scene.automaton, old, 1).Solve();
  EXPECT_FALSE(before.solved);
}

TEST(Run, SameSeedSameTraceDifferentSeedDifferentTrace) {
  const auto scene = testing::PaperArm2dof();
  // Training forced, so that random starts and Eq. 9 draws decide the course.
  LearnerConfig config = scene.Config("default");
  config.trainer.early_stopping = false;
  auto run = [&](std::uint64_t seed) { return MakeRun(scene.automaton, config, seed).Solve(); };
  const SolveResult a = run(3), b = run(3), c = run(4);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (std::size_t i = 0; i < a.trajectory.size(); ++i) {
    EXPECT_EQ(a.trajectory[i].x, b.trajectory[i].x);  // bit for bit
    EXPECT_EQ(a.trajectory[i].u, b.trajectory[i].u);
  }
  EXPECT_EQ(a.sim_steps, b.sim_steps);
  EXPECT_TRUE(a.sim_steps != c.sim_steps || a.final_state != c.final_state);
}

TEST(Run, IterateStepsOneIterationAndSolveFinishesTheSameRun) {
  const auto scene = testing::PaperArm2dof();
  const LearnerConfig config = WithoutAnticipation(scene.Config("default"));
  learning::Run stepped = MakeRun(scene.automaton, config, 2);
  const IterationRecord& first = stepped.Iterate();
  EXPECT_EQ(first.iteration, 1);
  EXPECT_EQ(stepped.sga().SequenceNames(first.sequence), "s0 s14 sF");
  ASSERT_FALSE(first.subtasks.empty());
  EXPECT_NE(first.subtasks.back().outcome, SubtaskOutcome::kReached);  // s14 cannot grab the ball
  EXPECT_EQ(stepped.Result().iterations, 1);
  EXPECT_FALSE(stepped.Done());
  int seen = 0;
  const SolveResult rest = stepped.Solve([&](const IterationRecord& it) { EXPECT_EQ(it.iteration, 2 + seen++); });
  EXPECT_TRUE(stepped.Done());
  EXPECT_THROW(stepped.Iterate(), std::logic_error);
  const SolveResult whole = MakeRun(scene.automaton, config, 2).Solve();
  EXPECT_EQ(rest.iterations, whole.iterations);
  EXPECT_EQ(rest.iterations, seen + 1);
  EXPECT_EQ(rest.sim_steps, whole.sim_steps);
  EXPECT_EQ(rest.final_state, whole.final_state);
  EXPECT_EQ(stepped.plant().Steps(), rest.sim_steps);  // the run owns the plant it stepped
  EXPECT_NE(stepped.ValueOf(stepped.sga().FindEdge(0, stepped.sga().FindState("s14"))), nullptr);
}

TEST(Run, RejectsAMissingPlantOrAnUnknownPlanner) {
  const auto scene = testing::PaperArm2dof();
  auto ha = std::make_shared<const sim::HybridAutomaton>(scene.automaton);
  auto sga = std::make_shared<const SubgoalAutomaton>(BuildSubgoalAutomaton(*ha));
  EXPECT_THROW(learning::Run(ha, sga, scene.Config("default"), 1, nullptr), std::invalid_argument);
  LearnerConfig config = scene.Config("default");
  config.upper.planner = "nonsense";
  EXPECT_THROW(learning::Run(ha, sga, config, 1, std::make_unique<sim::AnalyticPlant>(*ha)), std::invalid_argument);
}

TEST(SubtaskOutcome, NamesAreTheTraceStrings) {
  EXPECT_STREQ(ToString(SubtaskOutcome::kReached), "reached");
  EXPECT_STREQ(ToString(SubtaskOutcome::kTimeOut), "not reached: time out");
  EXPECT_STREQ(ToString(SubtaskOutcome::kLeftInvariant), "not reached: left invariant");
  EXPECT_STREQ(ToString(SubtaskOutcome::kNoCandidate), "not reached: no reachable point in the guard");
  EXPECT_STREQ(ToString(SubtaskOutcome::kModelUnreachable), "not reached: the model puts the subgoal out of reach");
  EXPECT_STREQ(ToString(SubtaskOutcome::kPlantRefused), "not reached: the plant refused the transition");
  EXPECT_EQ(OutcomeOf(sim::RolloutEnd::kReached), SubtaskOutcome::kReached);
  EXPECT_EQ(OutcomeOf(sim::RolloutEnd::kTimeOut), SubtaskOutcome::kTimeOut);
  EXPECT_EQ(OutcomeOf(sim::RolloutEnd::kLeftInvariant), SubtaskOutcome::kLeftInvariant);
}

TEST(RandomStreams, DifferPerPurposeAndRepeatPerSeed) {
  sim::Rng a = MakeStream(7, RngPurpose::kPlanner), b = MakeStream(7, RngPurpose::kPlanner);
  sim::Rng c = MakeStream(7, RngPurpose::kSubgoals), d = MakeStream(8, RngPurpose::kPlanner);
  const auto first = a();
  EXPECT_EQ(first, b());
  EXPECT_NE(first, c());
  EXPECT_NE(first, d());
}

}  // namespace
}  // namespace anticipate::learning

namespace anticipate::learning {
namespace {

// The analytic plant whose state turns NaN at its `bad`-th Step and stays so: as a
// diverged physics world (issue 26: a ball at y = -1e308 wrote 1,200 rows of -nan).
class DivergingPlant : public sim::Plant {
 public:
  DivergingPlant(const sim::HybridAutomaton& ha, long bad) : inner_(ha), bad_(bad) {}
  void SetState(int location, const Vector& x) override { inner_.SetState(location, x); }
  void Step(const Vector& u, double dt) override {
    inner_.Step(u, dt);
    if (inner_.Steps() >= bad_) broken_ = true;
  }
  Vector State() const override {
    Vector x = inner_.State();
    if (broken_) x[0] = std::nan("");
    return x;
  }
  int Location() const override { return inner_.Location(); }
  bool Take(int transition) override { return inner_.Take(transition); }
  long Steps() const override { return inner_.Steps(); }

 private:
  sim::AnalyticPlant inner_;
  long bad_;
  bool broken_ = false;
};

SolveResult SolveDiverging(long bad) {
  const auto scene = testing::PaperArm2dof();
  auto ha = std::make_shared<const sim::HybridAutomaton>(scene.automaton);
  auto sga = std::make_shared<const SubgoalAutomaton>(BuildSubgoalAutomaton(*ha));
  Run run(ha, sga, scene.Config("default"), 1, std::make_unique<DivergingPlant>(*ha, bad));
  return run.Solve();
}

void ExpectFinite(const SolveResult& r) {
  EXPECT_TRUE(r.final_state.allFinite());
  EXPECT_TRUE(std::isfinite(r.final_error));
  for (const auto& p : r.trajectory) {
    EXPECT_TRUE(p.x.allFinite()) << "t = " << p.t;
    EXPECT_TRUE(p.u.allFinite()) << "t = " << p.t;
  }
  for (const auto& it : r.trace)
    for (const auto& sub : it.subtasks) EXPECT_TRUE(sub.end.allFinite());
}

TEST(Run, ANonFiniteStateEndsTheRunNamingStepAndLocation) {
  // In the first learning trial (the early-stopping rollout is the first thing to step).
  SolveResult r = SolveDiverging(5);
  EXPECT_EQ(r.status, SolveStatus::kNonFinite);
  EXPECT_STREQ(ToString(r.status), "not solved: the state became non-finite");
  EXPECT_FALSE(r.solved);
  EXPECT_EQ(r.iterations, 1);
  EXPECT_NE(r.infeasible_reason.find("of a trial or rollout of training in location z1, iteration 1"), std::string::npos)
      << r.infeasible_reason;
  ASSERT_FALSE(r.trace.empty());
  ASSERT_FALSE(r.trace.back().subtasks.empty());
  EXPECT_EQ(r.trace.back().subtasks.back().outcome, SubtaskOutcome::kNonFinite);
  ExpectFinite(r);
  // In the last execution, when the trajectory already has rows: none of them is NaN.
  const SolveResult whole = SolveDiverging(std::numeric_limits<long>::max());
  ASSERT_TRUE(whole.solved);
  r = SolveDiverging(whole.sim_steps - 3);
  EXPECT_EQ(r.status, SolveStatus::kNonFinite) << ToString(r.status);
  EXPECT_NE(r.infeasible_reason.find("of the execution in location "), std::string::npos) << r.infeasible_reason;
  EXPECT_FALSE(r.trajectory.empty());
  ExpectFinite(r);
  EXPECT_STREQ(ToString(SubtaskOutcome::kNonFinite), "not reached: the state became non-finite");
  EXPECT_EQ(OutcomeOf(sim::RolloutEnd::kNonFinite), SubtaskOutcome::kNonFinite);
}

}  // namespace
}  // namespace anticipate::learning
