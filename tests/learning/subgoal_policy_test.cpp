#include "learning/subgoal_policy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "learning/linear_model.h"
#include "learning/location_models.h"
#include "learning/subgoal_selection.h"
#include "tests/learning/small_automata.h"
#include "tests/paper_scenes.h"

namespace anticipate::learning {
namespace {

// The contract every registered subgoal policy keeps, over a whole sequence of the
// paper's 2-DOF scene and of a chain whose y no location can move.
struct Case {
  std::string policy;
  std::string automaton;  // "arm2dof" or "chain"
};

struct Problem {
  sim::HybridAutomaton ha;
  SubgoalAutomaton sga;
  LearnerConfig config;
  std::vector<int> edges;  // of the sequence exercised
};

Problem MakeProblem(const std::string& automaton) {
  Problem s;
  std::string sequence;
  if (automaton == "chain") {
    s.ha = testing::Chain(3);
    s.config = DefaultConfig();
    sequence = "s0 s12 s23 sF";
  } else {
    const auto scene = testing::PaperArm2dof();
    s.ha = scene.automaton;
    s.config = scene.Config("default");
    sequence = "s0 s12 s23 s34 sF";
  }
  s.config.subgoals.samples = 300;  // enough for the contract, quick
  s.config.subgoals.eq9.skip_unreachable = true;
  s.sga = BuildSubgoalAutomaton(s.ha);
  std::vector<int> states;
  for (std::size_t at = 0, next; at < sequence.size(); at = next + 1) {
    next = sequence.find(' ', at);
    if (next == std::string::npos) next = sequence.size();
    states.push_back(s.sga.FindState(sequence.substr(at, next - at)));
  }
  for (std::size_t i = 0; i + 1 < states.size(); ++i) s.edges.push_back(s.sga.FindEdge(states[i], states[i + 1]));
  return s;
}

// The part of target - entry the location cannot move, per coordinate.
Vector Stuck(const sim::HybridAutomaton& ha, int location, const Vector& target, const Vector& entry) {
  const Matrix basis = ReachableBasis(ha.locations[location]);
  const Vector offset = target - entry;
  return (offset - basis * (basis.transpose() * offset)).cwiseAbs();
}

// Chooses every subgoal of the sequence, entering each subtask at the previous target
// (after its transition's reset), as an ideal lower layer would.
std::vector<SubgoalDecision> ChooseAll(const Problem& s, const std::string& policy, std::uint64_t seed) {
  auto p = MakeSubgoalPolicy(policy, s.ha, s.sga, s.config);
  ValueStore values(s.ha, s.sga, s.config);
  sim::Rng rng(seed);
  Vector entry = s.ha.task.initial_state;
  p->BeginSequence(s.edges, entry, values, rng);
  std::vector<SubgoalDecision> out;
  for (int i = 0; i < static_cast<int>(s.edges.size()); ++i) {
    out.push_back(p->Choose(s.edges, i, entry, values, rng));
    const SubgoalDecision& d = out.back();
    if (!d.found) break;
    values.ValueFor(s.edges[i]).SetTarget(d.target);
    const int t = s.sga.edges[s.edges[i]].transition;
    if (t >= 0) entry = s.ha.transitions[t].reset.Apply(d.target);
  }
  return out;
}

class SubgoalPolicyContract : public ::testing::TestWithParam<Case> {};

TEST_P(SubgoalPolicyContract, SubgoalsLieInTheirGuardsAndVetoesMatchTheModel) {
  const Problem s = MakeProblem(GetParam().automaton);
  const auto decisions = ChooseAll(s, GetParam().policy, 3);
  ASSERT_EQ(decisions.size(), s.edges.size());
  Vector entry = s.ha.task.initial_state;
  for (std::size_t i = 0; i < decisions.size(); ++i) {
    const SubgoalDecision& d = decisions[i];
    const SgaEdge& e = s.sga.edges[s.edges[i]];
    ASSERT_TRUE(d.found) << "subtask " << i;
    if (e.transition >= 0) {
      EXPECT_TRUE(s.ha.Guard(e.transition).Contains(d.target, 1e-9)) << "subtask " << i;
    } else {
      EXPECT_TRUE(s.ha.task.final_set.Contains(d.target, 1e-9)) << "into sF";
    }
    EXPECT_TRUE(d.goal.Reached(d.target)) << "the goal holds at its own target, subtask " << i;
    // Not vetoed means the model can reach it from the entry; vetoed means it cannot.
    const bool reachable = (Stuck(s.ha, e.location, d.target, entry).array() <= d.goal.tolerance.array()).all();
    EXPECT_EQ(d.vetoed, !reachable) << "subtask " << i;
    if (e.transition >= 0) entry = s.ha.transitions[e.transition].reset.Apply(d.target);
  }
}

TEST_P(SubgoalPolicyContract, IsDeterministicPerSeed) {
  const Problem s = MakeProblem(GetParam().automaton);
  const auto a = ChooseAll(s, GetParam().policy, 9), b = ChooseAll(s, GetParam().policy, 9);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].found, b[i].found);
    EXPECT_EQ(a[i].target, b[i].target);  // bit for bit
    EXPECT_EQ(a[i].vetoed, b[i].vetoed);
  }
}

std::vector<Case> Cases() {
  std::vector<Case> cases;
  for (const auto& name : SubgoalPolicyNames())
    for (const char* automaton : {"arm2dof", "chain"}) cases.push_back({name, automaton});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Registry, SubgoalPolicyContract, ::testing::ValuesIn(Cases()),
                         [](const auto& info) { return info.param.policy + "_" + info.param.automaton; });

TEST(SubgoalPolicy, ReachableCandidatesStayWithinWhatTheLocationMoves) {
  // On the chain, y never moves: the reachable policy keeps y at the entry's, never
  // vetoes; the whole guard samples y over [-1, 1] and the model vetoes that.
  const Problem s = MakeProblem("chain");
  for (const auto& d : ChooseAll(s, "reachable", 4)) {
    ASSERT_TRUE(d.found);
    EXPECT_NEAR(d.target[1], 0.0, 1e-12);
    EXPECT_FALSE(d.vetoed);
  }
  const auto whole = ChooseAll(s, "whole_guard", 4);
  EXPECT_TRUE(whole.front().vetoed);
}

TEST(SubgoalPolicy, ReachableBackwardPassSetsEveryTargetBeforeExecution) {
  const Problem s = MakeProblem("arm2dof");
  ValueStore values(s.ha, s.sga, s.config);
  sim::Rng rng(1);
  MakeSubgoalPolicy("reachable", s.ha, s.sga, s.config)->BeginSequence(s.edges, s.ha.task.initial_state, values, rng);
  for (int edge : s.edges) {
    ASSERT_NE(values.ValueOf(edge), nullptr);
    EXPECT_TRUE(values.ValueOf(edge)->HasTarget());
  }
  ValueStore untouched(s.ha, s.sga, s.config);
  MakeSubgoalPolicy("whole_guard", s.ha, s.sga, s.config)->BeginSequence(s.edges, s.ha.task.initial_state, untouched, rng);
  EXPECT_EQ(untouched.Size(), 0);  // the paper's rule has no backward pass
}

// The sequence policy's Eq. 9 among plans: V_next of the carry (toward l = 0.8) ranks
// grasps off the ball's centre, on the near side, above the plan's own point. Once the
// carried ball was measured to lag in z2, a candidate that leaves less room in z2's
// band |l - l_B| <= 0.01 than twice the lag is not taken, where the plan's point keeps
// that room (the LP's fallback without the measured margins is for a route that cannot
// keep them, not for a candidate that gives them up).
TEST(SubgoalPolicy, SequenceCandidatesKeepTheMeasuredMarginsThePlansPointKeeps) {
  Problem s = MakeProblem("arm2dof");
  // A learned V_next with no model prior (the learning preset's): the target feature
  // alone, -|x - x_s|^2, so that it ranks by distance to the carry's subgoal and does
  // not know that z2 cannot remove an offset of l - l_B.
  s.config.value.model_prior = ValueSettings::ModelPrior{};
  s.config.value.target_feature = true;
  const int carry = s.sga.edges[s.edges[1]].location;
  const sim::Location& z2 = s.ha.locations[carry];
  int band = -1;
  for (std::size_t k = 0; k < z2.invariant_constraints.size(); ++k)
    if (z2.invariant_constraints[k].a[0] != 0 && z2.invariant_constraints[k].a[2] != 0) band = static_cast<int>(k);
  ASSERT_GE(band, 0);
  const double lag = 0.0046;
  LocationModels measured(s.ha);
  std::vector<double> drift(z2.invariant_constraints.size(), 0.0);
  drift[band] = lag;
  ASSERT_TRUE(measured.ObserveDrift(carry, drift));
  LocationModels none(s.ha);
  for (std::uint64_t seed : {1, 2, 3}) {
    const auto grasp_offset = [&](const LocationModels& models) {
      auto policy = MakeSubgoalPolicy("sequence", s.ha, s.sga, s.config);
      policy->UseLocationModels(&models);
      ValueStore values(s.ha, s.sga, s.config);
      sim::Rng rng(seed);
      const Vector& entry = s.ha.task.initial_state;
      policy->BeginSequence(s.edges, entry, values, rng);
      ValueFunction& carry_value = values.ValueFor(s.edges[1]);
      carry_value.weights()[carry_value.weights().size() - 1] = 1.0;
      const SubgoalDecision d = policy->Choose(s.edges, 0, entry, values, rng);
      EXPECT_TRUE(d.found);
      return std::abs(d.target[0] - d.target[2]);
    };
    const double free = grasp_offset(none), kept = grasp_offset(measured);
    EXPECT_GT(free, 0.01 - 2 * lag) << "seed " << seed << ": V_next does not prefer an off-centre grasp here";
    EXPECT_LE(kept, 0.01 - 2 * lag + 1e-6) << "seed " << seed;
  }
}

TEST(SubgoalPolicy, RegistryAndConfigSelection) {
  EXPECT_EQ(SubgoalPolicyNames(), (std::vector<std::string>{"whole_guard", "reachable", "sequence"}));
  LearnerConfig c = PaperLiteralConfig();
  EXPECT_EQ(c.subgoals.policy, "whole_guard");
  EXPECT_EQ(PaperConfig().subgoals.policy, "reachable");  // the paper preset's reading of Eq. 9
  EXPECT_EQ(DefaultConfig().subgoals.policy, "sequence");
  // The old pair of booleans still spells the choice.
  SetSetting(c, "reachable_candidates", "true");
  EXPECT_EQ(c.subgoals.policy, "reachable");
  SetSetting(c, "sequence_subgoals", "true");
  EXPECT_EQ(c.subgoals.policy, "sequence");
  SetSetting(c, "reachable_candidates", "false");  // ignored under the sequence policy, as before
  EXPECT_EQ(c.subgoals.policy, "sequence");
  SetSetting(c, "sequence_subgoals", "false");  // the sequence policy's own fallback rule
  EXPECT_EQ(c.subgoals.policy, "reachable");
  EXPECT_THROW(SetSetting(c, "subgoals.policy", "nonsense"), SettingError);
  const auto ha = testing::Chain(2);
  const auto sga = BuildSubgoalAutomaton(ha);
  EXPECT_THROW(MakeSubgoalPolicy("nonsense", ha, sga, c), std::invalid_argument);
}

// Eq. 9 over a value that is NaN or +inf at some candidates: NaN ranks last, +inf
// wins, and there is always a pick (a NaN everywhere once read past an empty tie list).
TEST(SelectSubgoal, NonFiniteValuesRankAndNeverLeaveNoPick) {
  const sim::Polytope unit{{Vector::Zero(2), Vector::Ones(2)}, {}};
  const Vector origin = Vector::Zero(2);
  const Matrix basis = Matrix::Identity(2, 2);
  sim::Rng rng(3);
  const auto nan_everywhere = [](const Vector&) { return std::numeric_limits<double>::quiet_NaN(); };
  const SubgoalChoice all_nan = SelectSubgoal(unit, origin, basis, nan_everywhere, 50, 4, rng);
  ASSERT_TRUE(all_nan.found);
  EXPECT_TRUE(unit.Contains(all_nan.state));
  const auto nan_left = [](const Vector& x) {
    return x[0] < 0.5 ? std::numeric_limits<double>::quiet_NaN() : -(x[1] - 0.5) * (x[1] - 0.5);
  };
  const SubgoalChoice right = SelectSubgoal(unit, origin, basis, nan_left, 200, 0, rng);
  ASSERT_TRUE(right.found);
  EXPECT_GE(right.state[0], 0.5);
  const auto inf_top = [](const Vector& x) { return x[1] > 0.9 ? INFINITY : 0.0; };
  const SubgoalChoice top = SelectSubgoal(unit, origin, basis, inf_top, 200, 0, rng);
  ASSERT_TRUE(top.found);
  EXPECT_GT(top.state[1], 0.9);
}

}  // namespace
}  // namespace anticipate::learning
