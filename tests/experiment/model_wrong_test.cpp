// Families whose model is structurally wrong (issue 22): the model, even refit, does
// not solve them on Bullet, and TD starting from the model prior does.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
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
// (Whole Bullet solves: left out of the sanitizer run, as the golden traces are.)
TEST(ModelWrong, Friction1dofStallsOnTheModelAndTdFromItsPriorSolves) {
  const std::string ref = "friction1dof:test:0";
  EXPECT_FALSE(Solve(ref, "bullet", kModelOnly).solved);
  EXPECT_FALSE(Solve(ref, "bullet", kModelRefit).solved);
  const Outcome td = Solve(ref, "bullet", kModelTd);
  EXPECT_TRUE(td.solved);
  EXPECT_GT(td.td_samples, 0);
  EXPECT_TRUE(Solve(ref, "bullet", {}).solved);  // the default
  // On the analytic plant the physics is the model: the model alone solves it.
  EXPECT_TRUE(Solve(ref, "analytic", kModelOnly).solved);
}

// The same with the dead band of a velocity drive, on the 2-DOF relocation.
TEST(ModelWrong, Deadband2dofStallsOnTheModelAndTdFromItsPriorSolves) {
  const std::string ref = "deadband2dof:test:0";
  EXPECT_FALSE(Solve(ref, "bullet", kModelOnly).solved);
  EXPECT_FALSE(Solve(ref, "bullet", kModelRefit).solved);
  const Outcome td = Solve(ref, "bullet", kModelTd);
  EXPECT_TRUE(td.solved);
  EXPECT_GT(td.td_samples, 0);
  EXPECT_TRUE(Solve(ref, "analytic", kModelOnly).solved);
}

// The tilt's torque: the model's feedback leaves a steady error at the guards (TD
// from the prior solves some instances, not yet most: docs/families.md).
TEST(ModelWrong, Tilted1dofIsNotSolvedByTheModelOnBulletAndIsOnTheModel) {
  const std::string ref = "tilted1dof:test:0";
  EXPECT_FALSE(Solve(ref, "bullet", kModelOnly).solved);
  EXPECT_FALSE(Solve(ref, "bullet", kModelRefit).solved);
  EXPECT_TRUE(Solve(ref, "analytic", kModelOnly).solved);
}

TEST(ModelWrongFamilies, Friction1dofDrawsTheFrictionAndKeepsTheCarriagesModel) {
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

namespace anticipate::experiment {
namespace {

TEST(ModelWrongFamilies, Tilted1dofTiltsGravityAndKeepsTheInertiasExact) {
  for (int k = 0; k < 20; ++k) {
    const scenes::FamilyInstance f = scenes::FindFamily("tilted1dof").Generate(k, scenes::Split::kTest, {});
    const auto& g = f.spec.world.gravity;
    EXPECT_NEAR(g.norm(), 9.81, 1e-12);
    const double tilt = std::acos(-g.z() / g.norm()) * 180 / 3.141592653589793;
    EXPECT_GE(tilt, 2.0 - 1e-9);
    EXPECT_LE(tilt, 5.0 + 1e-9);
    std::map<std::string, double> drawn(f.drawn.begin(), f.drawn.end());
    const auto& block = f.spec.world.bodies.at(f.spec.world.FindBody("block"));
    EXPECT_EQ(block.mass, drawn["m_b"]);
    EXPECT_NEAR(std::atan2(block.position.y(), block.position.x()), drawn["p0"], 1e-12);
    // The model: w' = u / I, the block's inertia about the axis added in z2, no gravity term.
    const auto& z1 = f.spec.automaton.locations[0];
    const auto& z2 = f.spec.automaton.locations[1];
    const double r = std::hypot(block.position.x(), block.position.y()), s = block.size.x();
    EXPECT_NEAR(1.0 / z2.B(1, 0) - 1.0 / z1.B(1, 0), drawn["m_b"] * (r * r + s * s / 6), 1e-12);
    EXPECT_TRUE(z1.c.isZero());
    EXPECT_TRUE(z2.c.isZero());
    // The tilt survives a scene file.
    const auto back = scenes::LoadSceneSpecFromString(scenes::WriteSceneYaml(f.spec), "tilted.yaml");
    EXPECT_NEAR((back.world.gravity - g).norm(), 0, 1e-12);
  }
}

TEST(ModelWrongFamilies, Deadband2dofDrawsBothBandsAndKeepsRelocate2dofsModel) {
  const scenes::FamilyInstance plain = scenes::FindFamily("relocate2dof").Generate(0, scenes::Split::kTest, {});
  for (int k = 0; k < 20; ++k) {
    const scenes::FamilyInstance f = scenes::FindFamily("deadband2dof").Generate(k, scenes::Split::kTest, {});
    for (const char* joint : {"reach", "base_yaw"}) {
      const double d = f.spec.world.joints.at(f.spec.world.FindJoint(joint)).motor.deadband;
      EXPECT_GE(d, 0.05) << joint;
      EXPECT_LE(d, 0.2) << joint;
    }
    for (std::size_t z = 0; z < plain.spec.automaton.locations.size(); ++z)
      EXPECT_EQ(f.spec.automaton.locations[z].B, plain.spec.automaton.locations[z].B);
    EXPECT_EQ(f.route_class, scenes::FindFamily("relocate2dof").Generate(k, scenes::Split::kTest, {}).route_class);
  }
}

}  // namespace
}  // namespace anticipate::experiment
