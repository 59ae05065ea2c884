// learning/value_function.h: the size of V's grid of Gaussians under value.rbf.budget
// (per dimension as many centres as fit in the budget over the coordinates the grid
// covers, within rbf.centres..rbf.budget_centres).
#include "learning/value_function.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "learning/setting.h"
#include "tests/paper_scenes.h"

namespace anticipate::learning {
namespace {

using testing::CachedArm2dof;

int GridSize(const LearnerConfig& config, int location) {
  return ValueFunction(CachedArm2dof().automaton, location, config).RbfSize();
}

TEST(RbfBudget, AGridOverFewerCoordinatesGetsMoreCentresPerDimension) {
  LearnerConfig config = CachedArm2dof().Config("default");
  ASSERT_TRUE(config.value.model_prior.enabled);
  ASSERT_EQ(config.value.approximator, "rbf_grid");
  config.value.rbf.budget = 0;
  const int centres = config.value.rbf.centres;
  // With the prior, z1's grid covers l alone and z2's l and l_B (the ball moves with
  // the arm); without it every location's covers all four coordinates.
  EXPECT_EQ(GridSize(config, 0), centres);
  EXPECT_EQ(GridSize(config, 1), centres * centres);
  config.value.rbf.budget = 1024;
  config.value.rbf.budget_centres = 40;
  config.Validate();
  EXPECT_EQ(GridSize(config, 0), 40);       // 1024 over one coordinate, at most budget_centres
  EXPECT_EQ(GridSize(config, 1), 32 * 32);  // sqrt(1024)
  config.value.model_prior.enabled = false;
  // 1024^(1/4) = 5.7 centres is fewer than rbf.centres: the budget never coarsens.
  EXPECT_EQ(GridSize(config, 0), centres * centres * centres * centres);
  config.value.rbf.budget = 20 * 20 * 20 * 20;
  EXPECT_EQ(GridSize(config, 0), 20 * 20 * 20 * 20);
  config.value.rbf.budget_centres = 16;
  EXPECT_EQ(GridSize(config, 0), 16 * 16 * 16 * 16);
}

TEST(RbfBudget, TheSubtaskLayoutLaysAsManyCentresAsTheBudgetAllows) {
  LearnerConfig config = CachedArm2dof().Config("paper");
  ASSERT_EQ(config.value.rbf.layout, "subtask");
  config.value.rbf.budget = 400;  // two coordinates: 20 each
  config.Validate();
  ValueFunction value(CachedArm2dof().automaton, 1, config);  // z2 moves l and l_B
  value.SetTarget(testing::V({0.8, 0.0, 0.8, 0.0}));
  value.LayOver(testing::V({1.1, 0.0, 1.1, 0.0}));
  EXPECT_EQ(value.RbfSize(), 20 * 20);
}

TEST(RbfBudget, WithTheCoarseGridBesideItTheWeightsAreBoth) {
  LearnerConfig config = CachedArm2dof().Config("default");
  config.value.rbf.budget = 1024;
  config.value.rbf.budget_coarse = true;
  config.Validate();
  const int centres = config.value.rbf.centres;
  EXPECT_EQ(GridSize(config, 0), centres + 32);                      // l: 8 and 32 centres
  EXPECT_EQ(GridSize(config, 1), centres * centres + 32 * 32);       // l and l_B
  config.value.model_prior.enabled = false;                          // four coordinates: the budget gives
  EXPECT_EQ(GridSize(config, 0), centres * centres * centres * centres);  // no finer grid, so one grid
  // Two grids over the invariant: not with the subtask layout, which lays one anew.
  config.value.rbf.layout = "subtask";
  EXPECT_THROW(config.Validate(), SettingError);
}

TEST(RbfBudget, ANegativeOrHugeBudgetIsRefusedByName) {
  for (const auto& [name, bad] : std::vector<std::pair<std::string, std::string>>{
           {"rbf_budget", "-1"}, {"rbf_budget", "100000000"}, {"rbf_budget_centres", "1"}, {"rbf_budget_centres", "65"}}) {
    LearnerConfig config = DefaultConfig();
    try {
      SetSetting(config, name, bad);
      config.Validate();
      ADD_FAILURE() << name << "=" << bad << " was accepted";
    } catch (const SettingError& e) {
      EXPECT_NE(std::string(e.what()).find("value.rbf." + std::string(name == "rbf_budget" ? "budget" : "budget_centres")), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace anticipate::learning
