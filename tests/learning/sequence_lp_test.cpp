#include "learning/sequence_lp.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <numbers>

#include "learning/route_feasibility.h"
#include "tests/paper_scenes.h"
#include "tests/learning/small_automata.h"

namespace anticipate::learning {
namespace {

int Transition(const sim::HybridAutomaton& ha, const std::string& from, const std::string& to) {
  for (std::size_t t = 0; t < ha.transitions.size(); ++t)
    if (ha.locations[ha.transitions[t].from].name == from && ha.locations[ha.transitions[t].to].name == to)
      return static_cast<int>(t);
  return -1;
}

std::vector<SequenceStep> Steps(const sim::HybridAutomaton& ha, const std::vector<std::string>& locations) {
  std::vector<SequenceStep> steps;
  for (std::size_t i = 0; i + 1 < locations.size(); ++i)
    steps.push_back({ha.FindLocation(locations[i]), Transition(ha, locations[i], locations[i + 1])});
  steps.push_back({ha.FindLocation(locations.back()), -1});
  return steps;
}

// Simple SGA paths from s0 to sF of up to `max_edges` edges, depth first in edge
// order, at most `max_routes` of them (unlike CheckRoutes' shortest-first order).
std::vector<std::vector<int>> SimplePaths(const SubgoalAutomaton& sga, std::size_t max_edges, std::size_t max_routes) {
  std::vector<std::vector<int>> routes;
  std::vector<int> path = {sga.start()};
  std::function<void()> walk = [&] {
    if (routes.size() >= max_routes) return;
    if (path.back() == sga.final()) return routes.push_back(path);
    if (path.size() > max_edges) return;
    for (int e : sga.out_edges[path.back()]) {
      if (std::find(path.begin(), path.end(), sga.edges[e].to) != path.end()) continue;
      path.push_back(sga.edges[e].to);
      walk();
      path.pop_back();
    }
  };
  walk();
  return routes;
}

TEST(SequenceLp, ThePapersRouteGivesThePapersSubgoalsCentred) {
  const auto scene = testing::PaperArm2dof();
  const auto& ha = scene.automaton;
  const SequenceLpResult plan = PlanSequenceLp(ha, Steps(ha, {"z1", "z2", "z3", "z4"}), ha.task.initial_state, {});
  ASSERT_TRUE(plan.feasible);
  ASSERT_EQ(plan.subgoals.size(), 4u);
  const double third = std::numbers::pi / 3;
  EXPECT_NEAR((plan.subgoals[0] - (Vector(4) << 1.1, 0, 1.1, 0).finished()).norm(), 0, 1e-6);  // x_s12: at the ball
  EXPECT_NEAR((plan.subgoals[1] - (Vector(4) << 0.8, 0, 0.8, 0).finished()).norm(), 0, 1e-6);  // x_s23
  EXPECT_NEAR((plan.subgoals[2] - (Vector(4) << 0.8, third, 0.8, third).finished()).norm(), 0, 1e-6);  // x_s34
  EXPECT_NEAR(plan.margin, 1.0, 1e-9);  // every guard and next invariant met in its middle
}

TEST(SequenceLp, CoordinatesALocationCannotChangeKeepWhatTheEntryGivesThem) {
  // Ball off the start axis at radius 0.9, goal at radius 0.7: z1 must put the arm at
  // the ball's *current* radius, since z4 (next) cannot move l before the grab.
  auto scene = testing::PaperArm2dof();
  auto& ha = scene.automaton;
  ha.task.initial_state << 0.5, 0, 0.9, 1.0;
  ha.task.final_set.lo << 0.69, -0.02, 0.69, -0.52;
  ha.task.final_set.hi << 0.71, 0.02, 0.71, -0.48;
  const auto steps = Steps(ha, {"z1", "z4", "z3", "z2", "z3", "z4"});
  const SequenceLpResult plan = PlanSequenceLp(ha, steps, ha.task.initial_state, {});
  ASSERT_TRUE(plan.feasible) << plan.reason;
  EXPECT_NEAR(plan.subgoals[0][0], 0.9, 1e-6);   // l at the ball, not at the goal's 0.7
  EXPECT_NEAR(plan.subgoals[0][1], 0.0, 1e-9);   // z1 does not rotate
  EXPECT_NEAR(plan.subgoals[1][1], 1.0, 1e-6);   // z4 rotates to the ball
  EXPECT_NEAR(plan.subgoals[2][1], 0.0, 1e-6);   // back to phi = 0 with it (guard 32)
  EXPECT_NEAR(plan.subgoals[3][2], 0.7, 1e-6);   // carried in to the goal radius
  EXPECT_NEAR(plan.subgoals[4][3], -0.5, 1e-6);  // rotated to the goal angle
  // Fixing z1's end at the goal radius (what a backward pass over whole guards picks)
  // leaves no plan for the rest.
  Vector wrong = plan.subgoals[0];
  wrong[0] = 0.7;
  EXPECT_FALSE(PlanSequenceLp(ha, steps, ha.task.initial_state, {}, wrong).feasible);
  EXPECT_TRUE(PlanSequenceLp(ha, steps, ha.task.initial_state, {}, plan.subgoals[0]).feasible);
  // The five-subtask route cannot change the ball's radius: infeasible, and it says where.
  const SequenceLpResult dead = PlanSequenceLp(ha, Steps(ha, {"z1", "z4", "z3", "z4"}), ha.task.initial_state, {});
  EXPECT_FALSE(dead.feasible);
  EXPECT_EQ(dead.blocking_step, 3);
  EXPECT_NE(dead.reason.find("final set"), std::string::npos) << dead.reason;
}

// A double integrator x'' = u, |u| <= 1, on x in [0, 1], |v| <= 1, from rest at 0; the
// guard into z2 asks x in [d - 0.01, d + 0.01] and v >= 0.9.
sim::HybridAutomaton Sprint(double d) {
  return testing::DoubleIntegratorHandover("sprint", d - 0.01, d + 0.01, 0.9, 1.0, /*z2_moves=*/true, 0.0);
}

TEST(SequenceLp, VelocitiesTheInputBoundCannotReachAreExcluded) {
  // v^2 <= 2 a d: from rest, 0.9 m/s needs 0.405 m at 1 m/s^2.
  const auto near = Sprint(0.1), far = Sprint(0.6);
  const std::vector<SequenceStep> steps = {{0, 0}, {1, -1}};
  EXPECT_FALSE(PlanSequenceLp(near, steps, Vector::Zero(2), {}).feasible);
  const SequenceLpResult plan = PlanSequenceLp(far, steps, Vector::Zero(2), {});
  ASSERT_TRUE(plan.feasible) << plan.reason;
  EXPECT_GE(plan.subgoals[0][1], 0.9 - 1e-9);
  EXPECT_LE(plan.subgoals[0][1], std::sqrt(2 * 0.61) + 1e-6);
}

TEST(SequenceLp, DoubleIntegratorsArriveNearRestWhereTheGuardAllows) {
  // The paper's 1-DOF carriage: grab and release need no speed; the plan asks none.
  const auto scene = *scenes::LoadScene(testing::ScenePath("paper_arm1dof.yaml"));
  const auto& ha = scene.automaton;
  const SequenceLpResult plan = PlanSequenceLp(ha, Steps(ha, {"z1", "z2", "z1"}), ha.task.initial_state, {});
  ASSERT_TRUE(plan.feasible) << plan.reason;
  EXPECT_NEAR(plan.subgoals[0][0], 0.3, 1e-6);  // at the ball
  EXPECT_LT(std::abs(plan.subgoals[0][1]), 0.02);
  EXPECT_NEAR(plan.subgoals[1][0], 0.8, 1e-6);  // released at p1
  EXPECT_LT(std::abs(plan.subgoals[1][1]), 0.02);
}

// z1 moves x (x' = u) and enters z2 at x in [0.4, 0.6]; z2 moves only y, and holds
// x in [0.45, 1] (in the model x stays put there; a plant may let it slip).
sim::HybridAutomaton Handover() {
  using sim::Matrix;
  sim::HybridAutomaton ha;
  ha.variables = {{"x", "m"}, {"y", "m"}};
  ha.inputs = {{"u", "m/s", 1.0}, {"w", "m/s", 1.0}};
  const sim::Box box{Vector::Zero(2), Vector::Ones(2)};
  const Matrix moves_x = (Matrix(2, 2) << 1, 0, 0, 0).finished();
  const Matrix moves_y = (Matrix(2, 2) << 0, 0, 0, 1).finished();
  ha.locations.push_back({"z1", Matrix::Zero(2, 2), moves_x, Vector::Zero(2), box, {}});
  ha.locations.push_back({"z2", Matrix::Zero(2, 2), moves_y, Vector::Zero(2), box,
                          {{(Vector(2) << 1, 0).finished(), 0.45, 1.0}}});
  sim::Transition t;
  t.from = 0;
  t.to = 1;
  t.guard_constraints = {{(Vector(2) << 1, 0).finished(), 0.4, 0.6}};
  t.reset = {Matrix::Identity(2, 2), Vector::Zero(2), {}};
  ha.transitions.push_back(t);
  ha.task = {0, Vector::Zero(2), 1, {Vector::Zero(2), Vector::Ones(2)}};
  return ha;
}

TEST(SequenceLp, MarginsKeepTwiceTheMeasuredDeviationInsideTheNextInvariant) {
  const auto ha = Handover();
  const std::vector<SequenceStep> steps = {{0, 0}, {1, -1}};
  // Unmeasured: the guard's middle (its margin weighs per unit of x more than the
  // invariant's wider slab).
  SequenceLpOptions options;
  const SequenceLpResult plain = PlanSequenceLp(ha, steps, Vector::Zero(2), options);
  ASSERT_TRUE(plain.feasible) << plain.reason;
  EXPECT_NEAR(plain.subgoals[0][0], 0.5, 1e-6);
  // x measured to slip 0.04 in z2: the subgoal keeps 0.08 inside x >= 0.45.
  options.invariant_deviation = {{}, {0.04}};
  const SequenceLpResult kept = PlanSequenceLp(ha, steps, Vector::Zero(2), options);
  ASSERT_TRUE(kept.feasible) << kept.reason;
  EXPECT_NEAR(kept.subgoals[0][0], 0.53, 1e-6);
  // An Eq. 9 candidate (a fixed first end) keeps the measured margin too: x = 0.46 is
  // in the guard and the invariant, but not 0.08 inside x >= 0.45.
  const Vector near_face = (Vector(2) << 0.46, 0.0).finished();
  EXPECT_FALSE(PlanSequenceLp(ha, steps, Vector::Zero(2), options, near_face).feasible);
  EXPECT_TRUE(PlanSequenceLp(ha, steps, Vector::Zero(2), SequenceLpOptions{}, near_face).feasible);
  EXPECT_TRUE(PlanSequenceLp(ha, steps, Vector::Zero(2), options, (Vector(2) << 0.55, 0.0).finished()).feasible);
  // A deviation the guard cannot absorb leaves the LP no plan (the sequence policy
  // then plans without the measured margins: a preference, not a reason to give up).
  options.invariant_deviation = {{}, {5.0}};
  EXPECT_FALSE(PlanSequenceLp(ha, steps, Vector::Zero(2), options).feasible);
}

TEST(SequenceLp, MalformedStepsAreRejected) {
  const auto scene = testing::PaperArm2dof();
  const auto& ha = scene.automaton;
  EXPECT_THROW(PlanSequenceLp(ha, {{7, -1}}, ha.task.initial_state, {}), std::invalid_argument);
  EXPECT_THROW(PlanSequenceLp(ha, {{1, Transition(ha, "z1", "z2")}}, ha.task.initial_state, {}), std::invalid_argument);
  EXPECT_THROW(PlanSequenceLp(ha, {{0, -1}, {0, -1}}, ha.task.initial_state, {}), std::invalid_argument);
  EXPECT_THROW(PlanSequenceLp(ha, {{0, -1}}, Vector::Zero(2), {}), std::invalid_argument);
}

TEST(RouteFeasibility, ThePaperTaskHasItsRoutesShortestFirst) {
  const auto scene = testing::PaperArm2dof();
  const auto sga = BuildSubgoalAutomaton(scene.automaton);
  const FeasibilityReport report = CheckRoutes(scene.automaton, sga, {});
  ASSERT_TRUE(report.feasible);
  EXPECT_EQ(sga.SequenceNames(report.feasible_routes.front().sequence), "s0 s12 s23 s34 sF");
  for (const auto& r : report.feasible_routes) EXPECT_NE(sga.SequenceNames(r.sequence), "s0 s14 sF");
  EXPECT_GT(report.routes_checked, static_cast<int>(report.feasible_routes.size()));
  EXPECT_FALSE(report.truncated);
}

TEST(RouteFeasibility, SharedPrefixVerdictsGiveEveryRouteItsOwnPlanOrBlock) {
  // Every simple SGA path of up to 6 edges (in depth-first order, at most 300),
  // planned with one PrefixVerdicts for all and each on its own: the same verdicts,
  // blocking steps, reasons and subgoals (bit for bit).
  for (const char* file : {"paper_arm2dof.yaml", "arm3dof.yaml"}) {
    const auto scene = scenes::LoadScene(testing::ScenePath(file));
    const auto& ha = scene->automaton;
    const auto sga = BuildSubgoalAutomaton(ha);
    SequenceLpOptions options;
    options.horizon = scene->Config("default").trainer.trial_seconds;
    const std::vector<std::vector<int>> routes = SimplePaths(sga, 6, 300);
    PrefixVerdicts prefixes;
    int blocked = 0;
    for (const auto& route : routes) {
      const auto steps = StepsOf(sga, route);
      const SequenceLpResult shared =
          PlanSequenceLp(ha, steps, ha.task.initial_state, options, std::nullopt, std::nullopt, &prefixes);
      const SequenceLpResult own = PlanSequenceLp(ha, steps, ha.task.initial_state, options);
      ASSERT_EQ(shared.feasible, own.feasible) << sga.SequenceNames(route);
      EXPECT_EQ(shared.blocking_step, own.blocking_step) << sga.SequenceNames(route);
      EXPECT_EQ(shared.reason, own.reason);
      ASSERT_EQ(shared.subgoals.size(), own.subgoals.size());
      for (std::size_t k = 0; k < own.subgoals.size(); ++k) EXPECT_EQ(shared.subgoals[k], own.subgoals[k]);
      blocked += !own.feasible;
    }
    EXPECT_GT(blocked, 1) << file;  // prefixes were shared by blocked routes
  }
}

TEST(RouteFeasibility, TheBlockingStepIsTheShortestPrefixWithoutAPlan) {
  // The search for the blocking step (the prefix short of the last step, then
  // bisection, the whole's verdict reused) against every prefix planned on its own,
  // shortest first, with verdicts shared and without; with a margin demanded, a route
  // whose every prefix has a plan is blocked by the margin at its last step. (The
  // paper's feasible routes all centre every subgoal, margin 1: only more is refused.)
  int at_last = 0, before_last = 0, by_margin = 0;
  for (const char* file : {"paper_arm2dof.yaml", "arm3dof.yaml"}) {
    const auto scene = scenes::LoadScene(testing::ScenePath(file));
    const auto& ha = scene->automaton;
    const auto sga = BuildSubgoalAutomaton(ha);
    const std::vector<std::vector<int>> routes = SimplePaths(sga, 6, 200);
    for (const double min_margin : {0.0, 1.5}) {
      SequenceLpOptions options;
      options.horizon = scene->Config("default").trainer.trial_seconds;
      options.min_margin = min_margin;
      SequenceLpOptions relaxed = options;
      relaxed.min_margin = 0;
      PrefixVerdicts prefixes;
      for (const auto& route : routes) {
        const auto steps = StepsOf(sga, route);
        int first_without = -1;  // the length of the shortest prefix with no plan
        for (std::size_t k = 1; k <= steps.size() && first_without < 0; ++k)
          if (!PlanSequenceLp(ha, {steps.begin(), steps.begin() + k}, ha.task.initial_state, relaxed).feasible)
            first_without = static_cast<int>(k);
        for (PrefixVerdicts* known : {static_cast<PrefixVerdicts*>(nullptr), &prefixes}) {
          const SequenceLpResult plan =
              PlanSequenceLp(ha, steps, ha.task.initial_state, options, std::nullopt, std::nullopt, known);
          EXPECT_FALSE(plan.solver_failed);
          if (plan.feasible) {
            EXPECT_LT(first_without, 0) << sga.SequenceNames(route);
            continue;
          }
          if (first_without > 0) {
            EXPECT_EQ(plan.blocking_step, first_without - 1) << file << " " << sga.SequenceNames(route);
            EXPECT_EQ(plan.reason.rfind("no plan of the model reaches ", 0), 0u) << plan.reason;
            if (!known) (first_without == static_cast<int>(steps.size()) ? at_last : before_last) += 1;
          } else {
            EXPECT_EQ(plan.blocking_step, static_cast<int>(steps.size()) - 1) << sga.SequenceNames(route);
            EXPECT_EQ(plan.reason.rfind("no plan keeps the margin", 0), 0u) << plan.reason;
            by_margin += known == nullptr;
          }
        }
      }
    }
  }
  // Each branch of the search was taken.
  EXPECT_GT(at_last, 0);
  EXPECT_GT(before_last, 0);
  EXPECT_GT(by_margin, 0);
}

}  // namespace
}  // namespace anticipate::learning

namespace anticipate::learning {
namespace {

// Issue 26: an input bound of 1e-30 (which validation now refuses) put costs of 1e30
// into the LP and CLP aborted the process (`Assertion 'fabs(obj[i]) < 1.0e25'`). Built
// in code past validation, the LP is scaled and answers: a plan or an honest reason.
TEST(SequenceLp, TinyInputBoundsGiveAnAnswerNotAnAbort) {
  for (double umax : {1e-30, 1e-300}) {
    auto scene = testing::PaperArm2dof();
    auto& ha = scene.automaton;
    for (auto& input : ha.inputs) input.max = umax;
    const SequenceLpResult plan = PlanSequenceLp(ha, Steps(ha, {"z1", "z2", "z3", "z4"}), ha.task.initial_state, {});
    if (!plan.feasible) EXPECT_FALSE(plan.reason.empty()) << umax;
    const FeasibilityReport report = CheckRoutes(ha, BuildSubgoalAutomaton(ha), SequenceLpOptions{});
    if (!report.feasible) EXPECT_FALSE(report.blocked_by.empty()) << umax;
  }
}

}  // namespace
}  // namespace anticipate::learning
