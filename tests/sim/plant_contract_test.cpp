// The Plant contract (sim/plant.h), checked on every plant of the registry
// (sim/plants.h) and every paper scene with a world: a new backend registered there is
// checked here without a line of this file changing.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "sim/analytic_plant.h"
#include "sim/plants.h"
#include "tests/paper_scenes.h"

namespace anticipate::sim {
namespace {

const scenes::Scene& Arm2dof() { return testing::CachedArm2dof(); }
const scenes::Scene& Arm1dof() { return testing::CachedArm1dof(); }
const scenes::Scene& SceneNamed(const std::string& file) { return file == "paper_arm2dof" ? Arm2dof() : Arm1dof(); }

using testing::V;

void Drive(Plant& plant, const Vector& u, double seconds, double dt = 1.0 / 120) {
  for (int k = 0; k < std::lround(seconds / dt); ++k) plant.Step(u, dt);
}

// A transition by its paper label ("12" for z1 -> z2); fails the test where there is none.
int TransitionNamed(const HybridAutomaton& ha, const std::string& label) {
  for (int t = 0; t < static_cast<int>(ha.transitions.size()); ++t)
    if (ha.TransitionLabel(t) == label) return t;
  ADD_FAILURE() << "no transition " << label << " in " << ha.name;
  return -1;
}

// A location's invariant shrunk to 60% about its centre: well inside, so that a short
// drive does not reach a face (where joint limits act).
Polytope Inner(const Location& z) {
  Polytope inner = z.InvariantSet();
  const Vector centre = inner.box.Center();
  inner.box.lo = centre + 0.6 * (inner.box.lo - centre);
  inner.box.hi = centre + 0.6 * (inner.box.hi - centre);
  return inner;
}

struct ContractCase {
  std::string plant;  // a PlantNames() entry
  std::string scene;  // a paper scene file, without .yaml
};
// How gtest (and ctest's test list) prints a case: "bullet on paper_arm2dof".
void PrintTo(const ContractCase& c, std::ostream* os) { *os << c.plant << " on " << c.scene; }

std::vector<ContractCase> AllCases() {
  std::vector<ContractCase> cases;
  for (const std::string& plant : PlantNames())
    for (const char* scene : {"paper_arm2dof", "paper_arm1dof"}) cases.push_back({plant, scene});
  return cases;
}

class PlantContract : public ::testing::TestWithParam<ContractCase> {
 protected:
  const scenes::Scene& scene() const { return SceneNamed(GetParam().scene); }
  const HybridAutomaton& ha() const { return scene().automaton; }
  std::unique_ptr<Plant> Make() const { return MakePlant(GetParam().plant, ha(), scene().world); }
};

TEST_P(PlantContract, StartsInTheTasksInitialState) {
  const auto plant = Make();
  EXPECT_EQ(plant->Location(), ha().task.initial_location);
  EXPECT_LT((plant->State() - ha().task.initial_state).lpNorm<Eigen::Infinity>(), 1e-9);
  EXPECT_EQ(plant->Steps(), 0);
}

TEST_P(PlantContract, SetStateReadsBackInEveryLocation) {
  const auto plant = Make();
  Rng rng(11);
  for (int z = 0; z < static_cast<int>(ha().locations.size()); ++z)
    for (const Vector& x : SampleUniform(ha().locations[z].InvariantSet(), 10, rng)) {
      plant->SetState(z, x);
      EXPECT_EQ(plant->Location(), z);
      EXPECT_LT((plant->State() - x).lpNorm<Eigen::Infinity>(), 1e-9) << "z" << z;
    }
}

// A small constant input for a quarter second: the state follows the location's
// flow (integrated finely here) within 3 mm or 3 mrad, and Steps counts every Step.
TEST_P(PlantContract, StepFollowsTheLocationsFlow) {
  const auto plant = Make();
  Rng rng(12);
  const Vector limits = ha().InputLimits();
  const double dt = 1.0 / 120, seconds = 0.25;
  for (int z = 0; z < static_cast<int>(ha().locations.size()); ++z) {
    const auto start = SampleUniform(Inner(ha().locations[z]), 1, rng);
    ASSERT_EQ(start.size(), 1u);
    Vector u = 0.25 * limits;
    for (int i = 1; i < u.size(); i += 2) u[i] = -u[i];
    plant->SetState(z, start[0]);
    const long before = plant->Steps();
    Drive(*plant, u, seconds, dt);
    EXPECT_EQ(plant->Steps() - before, std::lround(seconds / dt));
    Vector expected = start[0];
    for (int k = 0; k < 100; ++k) expected = Rk4Step(ha().locations[z], expected, u, seconds / 100);
    EXPECT_LT((plant->State() - expected).lpNorm<Eigen::Infinity>(), 3e-3)
        << "z" << z << ": " << plant->State().transpose() << " expected " << expected.transpose();
    EXPECT_EQ(plant->Location(), z);
  }
}

TEST_P(PlantContract, TakeRefusesOutsideTheGuardAndChangesNothing) {
  const auto plant = Make();
  Rng rng(13);
  int refused = 0, elsewhere = 0;
  for (int t = 0; t < static_cast<int>(ha().transitions.size()); ++t) {
    const Transition& tr = ha().transitions[t];
    const Polytope guard = ha().Guard(t);
    for (const Vector& x : SampleUniform(ha().locations[tr.from].InvariantSet(), 20, rng)) {
      if (guard.Contains(x, 1e-6)) continue;
      plant->SetState(tr.from, x);
      const Vector before = plant->State();
      EXPECT_FALSE(plant->Take(t)) << ha().TransitionLabel(t);
      EXPECT_EQ(plant->Location(), tr.from);
      EXPECT_EQ(plant->State(), before) << ha().TransitionLabel(t);
      ++refused;
      break;
    }
    // Nor from another location, even inside the guard.
    const int other = (tr.from + 1) % static_cast<int>(ha().locations.size());
    for (const Vector& x : SampleUniform(guard, 5, rng)) {
      plant->SetState(other, x);
      EXPECT_FALSE(plant->Take(t)) << ha().TransitionLabel(t) << " from z" << other + 1;
      EXPECT_EQ(plant->Location(), other);
      ++elsewhere;
      break;
    }
  }
  EXPECT_GT(refused, 0);
  EXPECT_GT(elsewhere, 0);
}

TEST_P(PlantContract, TakeInTheGuardSwitchesAndAppliesTheReset) {
  const auto plant = Make();
  Rng rng(14);
  for (int t = 0; t < static_cast<int>(ha().transitions.size()); ++t) {
    const Transition& tr = ha().transitions[t];
    for (const Vector& x : SampleUniform(ha().Guard(t), 3, rng)) {
      plant->SetState(tr.from, x);
      const Vector read = plant->State();
      ASSERT_TRUE(plant->Take(t)) << ha().TransitionLabel(t) << " at " << x.transpose();
      EXPECT_EQ(plant->Location(), tr.to);
      EXPECT_LT((plant->State() - tr.reset.Apply(read)).lpNorm<Eigen::Infinity>(), 1e-9) << ha().TransitionLabel(t);
    }
  }
}

TEST_P(PlantContract, SameInputsGiveBitIdenticalStatesOnTwoFreshPlants) {
  auto run = [this] {
    const auto plant = Make();
    Rng rng(9);
    std::vector<Vector> states;
    const Vector limits = ha().InputLimits();
    for (int z = 0; z < static_cast<int>(ha().locations.size()); ++z) {
      plant->SetState(z, SampleUniform(Inner(ha().locations[z]), 1, rng).at(0));
      for (int k = 0; k < 60; ++k) {
        Vector u(limits.size());
        for (int i = 0; i < u.size(); ++i) u[i] = std::uniform_real_distribution<double>(-0.5, 0.5)(rng) * limits[i];
        plant->Step(u, 0.01);
        states.push_back(plant->State());
      }
    }
    return states;
  };
  EXPECT_EQ(run(), run());
}

std::string CaseName(const ::testing::TestParamInfo<ContractCase>& info) {
  return info.param.plant + "_" + info.param.scene;
}

INSTANTIATE_TEST_SUITE_P(Registry, PlantContract, ::testing::ValuesIn(AllCases()), CaseName);

// The same contract at the paper's own points of the 2-DOF arm (Sec. 4), per plant.
class PaperArmContract : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<Plant> Make() const { return MakePlant(GetParam(), Arm2dof().automaton, Arm2dof().world); }
};

TEST_P(PaperArmContract, SetStateReadsBack) {
  auto plant = Make();
  for (const Vector& x : {V({0.7, 0.3, 1.0, -0.2}), V({1.1, -1.0, 0.6, 2.0})}) {
    plant->SetState(3, x);
    EXPECT_EQ(plant->Location(), 3);
    EXPECT_LT((plant->State() - x).lpNorm<Eigen::Infinity>(), 1e-9);
  }
}

TEST_P(PaperArmContract, StepFollowsTheLocationsFlow) {
  auto plant = Make();
  plant->SetState(1, V({1.0, 0, 1.005, 0}));  // z2: l and l_B move together
  const long before = plant->Steps();
  Drive(*plant, V({-0.5, 0.7}), 0.4);
  EXPECT_EQ(plant->Steps() - before, 48);
  const Vector x = plant->State();
  EXPECT_NEAR(x[0], 0.8, 3e-3);
  EXPECT_NEAR(x[2], 0.805, 3e-3);
  EXPECT_NEAR(x[1], 0.0, 1e-6);
}

TEST_P(PaperArmContract, InputsAreClampedToTheirLimits) {
  auto plant = Make();
  plant->SetState(0, V({0.6, 0, 1.1, 0}));
  Drive(*plant, V({5.0, 0}), 0.25);  // |u1| <= 1
  EXPECT_NEAR(plant->State()[0], 0.85, 3e-3);
}

TEST_P(PaperArmContract, TakeChecksTheGuardAndSwitchesLocation) {
  const auto& ha = Arm2dof().automaton;
  auto plant = Make();
  plant->SetState(3, V({0.8, 0.3, 0.8, 0.3}));
  EXPECT_FALSE(plant->Take(TransitionNamed(ha, "41")));  // needs phi = 0
  EXPECT_EQ(plant->Location(), 3);
  EXPECT_TRUE(plant->Take(TransitionNamed(ha, "43")));   // the gripper is at the ball
  EXPECT_EQ(plant->Location(), 2);
  EXPECT_FALSE(plant->Take(TransitionNamed(ha, "12")));  // does not leave z3
}

INSTANTIATE_TEST_SUITE_P(Registry, PaperArmContract, ::testing::ValuesIn(PlantNames()),
                         [](const auto& info) { return info.param; });

TEST(PlantRegistry, NamesBothBackendsBulletFirst) {
  EXPECT_EQ(PlantNames(), (std::vector<std::string>{"bullet", "analytic"}));
  EXPECT_TRUE(PlantNeedsWorld("bullet"));
  EXPECT_FALSE(PlantNeedsWorld("analytic"));
  EXPECT_EQ(PlantNameList(), "bullet, analytic");
}

TEST(PlantRegistry, UnknownNameListsTheAvailableOnes) {
  try {
    MakePlant("warp", Arm2dof().automaton, Arm2dof().world);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "unknown backend 'warp' (available: bullet, analytic)");
  }
  EXPECT_THROW(PlantNeedsWorld("warp"), std::invalid_argument);
}

TEST(PlantRegistry, ABackendThatNeedsAWorldSaysSo) {
  const WorldSpec none;
  for (const std::string& name : PlantNames()) {
    if (!PlantNeedsWorld(name)) {
      EXPECT_NE(MakePlant(name, Arm2dof().automaton, none), nullptr) << name;
      continue;
    }
    try {
      MakePlant(name, Arm2dof().automaton, none);
      ADD_FAILURE() << name;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("has no world: section"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }
}

TEST(PlantRegistry, PhysicsCapabilityExactlyWhereThereIsAWorld) {
  for (const std::string& name : PlantNames()) {
    const auto plant = MakePlant(name, Arm2dof().automaton, Arm2dof().world);
    EXPECT_EQ(plant->Physics() != nullptr, PlantNeedsWorld(name)) << name;
  }
}

}  // namespace
}  // namespace anticipate::sim
