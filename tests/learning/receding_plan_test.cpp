#include "learning/receding_plan.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "learning/linear_model.h"
#include "learning/route_feasibility.h"
#include "learning/subgoal_automaton.h"
#include "scenes/chain.h"
#include "scenes/scene.h"
#include "tests/learning/small_automata.h"
#include "tests/paper_scenes.h"

namespace anticipate::learning {
namespace {

// Subgoals of a windowed plan against the cold whole LP: the same vertex up to the
// solver's tolerances (CLP's primal tolerance is 1e-7; states here are O(1)).
constexpr double kSameSubgoal = 1e-6;

RecedingPlan::Solver SolverFor(const sim::HybridAutomaton& ha, const SequenceLpOptions& options) {
  return [&ha, options](const std::vector<SequenceStep>& steps, const Vector& entry, const std::optional<Vector>& first_end,
                        const std::optional<Vector>& last_end) {
    return PlanSequenceLp(ha, steps, entry, options, first_end, last_end);
  };
}

// The longest of the first routes of the SGA that the model can realise, as LP steps.
std::vector<SequenceStep> LongestRoute(const sim::HybridAutomaton& ha, const SequenceLpOptions& options) {
  const SubgoalAutomaton sga = BuildSubgoalAutomaton(ha);
  const FeasibilityReport report = CheckRoutes(ha, sga, options, 50);
  EXPECT_TRUE(report.feasible) << ha.name;
  std::vector<SequenceStep> longest;
  for (const auto& route : report.feasible_routes)
    if (route.sequence.size() > longest.size() + 1) longest = StepsOf(sga, route.sequence);
  return longest;
}

// Walks `steps` as a lower layer would, missing each subgoal by `miss` (alternating in
// sign, within a reach tolerance) in what the step's location moves (in every
// coordinate with `everywhere`: an entry the reference cannot follow), and compares at every entry the
// receding plan's first subgoal and its verdicts on two candidate first ends with the
// cold whole LP's (with `candidates`). Returns how many steps were compared.
int CompareAlong(const sim::HybridAutomaton& ha, const std::vector<SequenceStep>& steps, const SequenceLpOptions& options,
                 int window, int whole_up_to, double miss, bool candidates = true, RecedingPlan* out = nullptr,
                 bool everywhere = false) {
  RecedingPlan receding(SolverFor(ha, options), window, whole_up_to);
  Vector entry = ha.task.initial_state;
  const SequenceLpResult begun = receding.Begin(steps, entry);
  const SequenceLpResult whole = PlanSequenceLp(ha, steps, entry, options);
  EXPECT_EQ(begun.feasible, whole.feasible);
  int compared = 0;
  for (int i = 0; i < static_cast<int>(steps.size()); ++i) {
    const std::vector<SequenceStep> rest(steps.begin() + i, steps.end());
    const SequenceLpResult cold = PlanSequenceLp(ha, rest, entry, options);
    const SequenceLpResult warm = receding.Rest(i, entry);
    EXPECT_EQ(warm.feasible, cold.feasible) << ha.name << " step " << i;
    if (!cold.feasible || !warm.feasible) break;
    EXPECT_LE((warm.subgoals[0] - cold.subgoals[0]).lpNorm<Eigen::Infinity>(), kSameSubgoal) << ha.name << " step " << i;
    EXPECT_NEAR(warm.margin, cold.margin, kSameSubgoal) << ha.name << " step " << i;
    // A candidate near the plan's end (the rest follows) and one far outside the guard.
    const Vector near = cold.subgoals[0] + Vector::Constant(entry.size(), 0.25 * miss);
    const Vector far = cold.subgoals[0] + Vector::Constant(entry.size(), 1e3);
    if (candidates && i + 1 < static_cast<int>(steps.size())) {
      EXPECT_EQ(receding.Rest(i, entry, near).feasible, PlanSequenceLp(ha, rest, entry, options, near).feasible)
          << ha.name << " step " << i;
      EXPECT_EQ(receding.Rest(i, entry, far).feasible, PlanSequenceLp(ha, rest, entry, options, far).feasible)
          << ha.name << " step " << i;
    }
    ++compared;
    const int t = steps[i].transition;
    if (t < 0) break;
    Vector end = cold.subgoals[0];
    for (int d = 0; d < end.size(); ++d) {
      const std::vector<int> moved = MovableCoordinates(ha.locations[steps[i].location]);
      if (everywhere || std::find(moved.begin(), moved.end(), d) != moved.end()) end[d] += i % 2 ? miss : -miss;
    }
    entry = ha.transitions[t].reset.Apply(end);
  }
  if (out) *out = receding;
  return compared;
}

TEST(RecedingPlan, RestsNoLongerThanTheWindowAreTheWholeLpExactly) {
  for (const scenes::Scene* scene : {&testing::CachedArm2dof(), &testing::CachedArm1dof()}) {
    const auto& ha = scene->automaton;
    SequenceLpOptions options;
    options.horizon = scene->Config("default").trainer.trial_seconds;
    const std::vector<SequenceStep> steps = LongestRoute(ha, options);
    ASSERT_LE(static_cast<int>(steps.size()), RecedingPlan::kWholeUpTo);
    RecedingPlan receding(SolverFor(ha, options));
    Vector entry = ha.task.initial_state;
    receding.Begin(steps, entry);
    long rests = 0;
    for (int i = 0; i < static_cast<int>(steps.size()); ++i) {
      const SequenceLpResult cold = PlanSequenceLp(ha, {steps.begin() + i, steps.end()}, entry, options);
      const SequenceLpResult warm = receding.Rest(i, entry);
      ++rests;
      ASSERT_EQ(warm.feasible, cold.feasible);
      if (!cold.feasible) break;
      ASSERT_EQ(warm.subgoals.size(), cold.subgoals.size());
      for (std::size_t k = 0; k < cold.subgoals.size(); ++k) EXPECT_EQ(warm.subgoals[k], cold.subgoals[k]) << ha.name;
      EXPECT_EQ(warm.margin, cold.margin);
      if (steps[i].transition < 0) break;
      entry = ha.transitions[steps[i].transition].reset.Apply(cold.subgoals[0] + Vector::Constant(entry.size(), 0.001));
    }
    // The first rest is the plan Begin solved: not solved again.
    EXPECT_GE(rests, 2);
    EXPECT_EQ(receding.whole_solves(), rests);
  }
}

TEST(RecedingPlan, WindowsOnThePaperScenesGiveTheWholeLpsSubgoals) {
  // A window of 2 steps, shorter than their routes, from entries that miss each
  // subgoal by 0.002 (the default reach tolerance).
  for (const scenes::Scene* scene : {&testing::CachedArm2dof(), &testing::CachedArm1dof()}) {
    SequenceLpOptions options;
    options.horizon = scene->Config("default").trainer.trial_seconds;
    const std::vector<SequenceStep> steps = LongestRoute(scene->automaton, options);
    RecedingPlan used(SolverFor(scene->automaton, options));
    EXPECT_EQ(CompareAlong(scene->automaton, steps, options, 2, 2, 0.002, true, &used), static_cast<int>(steps.size()));
    EXPECT_GT(used.window_solves(), 0) << scene->automaton.name;  // windows did plan some rests
  }
}

TEST(RecedingPlan, ChainsArePlannedByWindowsWithTheWholeLpsSubgoals) {
  const sim::HybridAutomaton wide = testing::Chain(40);  // guards 0.2 wide, y never moved
  SequenceLpOptions options;
  const std::vector<SequenceStep> steps = LongestRoute(wide, options);
  EXPECT_EQ(CompareAlong(wide, steps, options, RecedingPlan::kWindow, RecedingPlan::kWholeUpTo, 0.002), 40);
  // Sized to the work: Begin's whole plan, windows while the rest is longer than the
  // window, then the last rests whole (each at most a window long).
  RecedingPlan used(SolverFor(wide, options));
  EXPECT_EQ(CompareAlong(wide, steps, options, RecedingPlan::kWindow, RecedingPlan::kWholeUpTo, 0.002, false, &used), 40);
  EXPECT_EQ(used.whole_solves(), 1 + RecedingPlan::kWholeUpTo);
  EXPECT_EQ(used.window_solves(), 40 - RecedingPlan::kWholeUpTo - 1);
  // An entry off the reference in y, which no location moves: no window has a plan, and
  // every rest is solved whole, as before.
  RecedingPlan off(SolverFor(wide, options));
  EXPECT_EQ(CompareAlong(wide, steps, options, RecedingPlan::kWindow, RecedingPlan::kWholeUpTo, 0.002, false, &off, true), 40);
  EXPECT_EQ(off.whole_solves(), 40);

  // The generated benchmark chain (guards 0.02 wide) that `anticipate chain N` writes.
  const auto chain = scenes::Compile(scenes::ChainSceneSpec(60), "chain60");
  EXPECT_EQ(CompareAlong(chain->automaton, LongestRoute(chain->automaton, options), options, RecedingPlan::kWindow,
                         RecedingPlan::kWholeUpTo, 0.002),
            60);
}

}  // namespace
}  // namespace anticipate::learning
