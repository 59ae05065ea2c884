// Families whose model is structurally wrong (issue 22): the model, even refit, does
// not solve them on Bullet, and TD starting from the model prior does.
#include <gtest/gtest.h>

#include <string>

#include "experiment/execute.h"
#include "scenes/families.h"
#include "scenes/scene_loader.h"
#include "scenes/scene_ref.h"

namespace anticipate::experiment {
namespace {

struct Outcome {
  bool solved = false;
  long td_samples = 0;
};

Outcome Solve(const std::string& ref, const std::string& backend,
              const std::vector<std::pair<std::string, std::string>>& overrides) {
  RunSpec spec;
  spec.scene = ref;
  spec.backend = backend;
  spec.overrides = overrides;
  const RunOutput out = Execute(scenes::LoadSceneRef(ref), spec);
  long samples = 0;
  for (const auto& it : out.result().trace)
    for (const auto& sub : it.subtasks) samples += sub.samples;
  return {out.result().solved, samples};
}

const std::vector<std::pair<std::string, std::string>> kModelOnly = {{"td_learning", "false"}, {"model_refit", "false"}};
const std::vector<std::pair<std::string, std::string>> kModelRefit = {{"td_learning", "false"}};
const std::vector<std::pair<std::string, std::string>> kModelTd = {{"model_refit", "false"}};

// Stiction stops the model's feedback short of the grab; the refit's gain cannot
// express an offset; TD trials from the model prior learn the push that gets there.
TEST(Friction1dof, TheModelStallsOnBulletAndTdFromItsPriorSolves) {
  for (const std::string ref : {"friction1dof:test:0", "friction1dof:test:1"}) {
    EXPECT_FALSE(Solve(ref, "bullet", kModelOnly).solved) << ref;
    EXPECT_FALSE(Solve(ref, "bullet", kModelRefit).solved) << ref;
    const Outcome td = Solve(ref, "bullet", kModelTd);
    EXPECT_TRUE(td.solved) << ref;
    EXPECT_GT(td.td_samples, 0) << ref;
    const Outcome both = Solve(ref, "bullet", {});
    EXPECT_TRUE(both.solved) << ref;
    // On the analytic plant the physics is the model: the model alone solves it.
    EXPECT_TRUE(Solve(ref, "analytic", kModelOnly).solved) << ref;
  }
}

TEST(Friction1dof, DrawsTheFrictionAndKeepsTheCarriagesModel) {
  for (int k = 0; k < 20; ++k) {
    const scenes::FamilyInstance f = scenes::FindFamily("friction1dof").Generate(k, scenes::Split::kTest, {});
    const auto& slide = f.spec.world.joints.at(f.spec.world.FindJoint("slide"));
    EXPECT_GE(slide.friction, 0.1);
    EXPECT_LE(slide.friction, 0.4);
    ASSERT_EQ(f.drawn.back().first, "F_c");
    EXPECT_EQ(f.drawn.back().second, slide.friction);
    // The model is carriage1dof's: x'' = u / m, no friction term.
    double m_a = 0;
    for (const auto& [name, value] : f.drawn)
      if (name == "m_a") m_a = value;
    EXPECT_DOUBLE_EQ(f.spec.automaton.locations[0].B(1, 0), 1.0 / m_a);
    EXPECT_TRUE(f.spec.automaton.locations[0].c.isZero());
    // And the friction survives a scene file.
    const std::string text = scenes::WriteSceneYaml(f.spec);
    EXPECT_NE(text.find("friction: "), std::string::npos);
  }
}

}  // namespace
}  // namespace anticipate::experiment
