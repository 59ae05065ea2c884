// Plant::Fresh (sim/plant.h): every registered backend makes one, and a fresh plant of
// a plant with a history runs exactly as a newly made plant does.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "sim/plants.h"
#include "tests/paper_scenes.h"

namespace anticipate::sim {
namespace {

using testing::V;

bool Same(const Vector& a, const Vector& b) { return a.size() == b.size() && (a.array() == b.array()).all(); }

const scenes::Scene& SceneNamed(const std::string& file) {
  return file == "paper_arm2dof" ? testing::CachedArm2dof() : testing::CachedArm1dof();
}

// A history touching everything a world keeps: motion in every location, grasps made
// and released by the transitions, contacts of a released object with the table.
void Exercise(Plant& plant, const HybridAutomaton& ha) {
  const Vector u = Vector::Constant(ha.InputDimension(), 0.05);
  for (int z = 0; z < static_cast<int>(ha.locations.size()); ++z) {
    plant.SetState(z, ha.locations[z].InvariantSet().box.Center());
    for (int k = 0; k < 90; ++k) plant.Step(k % 40 < 20 ? u : Vector(-u), 0.01);
    for (int t = 0; t < static_cast<int>(ha.transitions.size()); ++t) plant.Take(t);
    for (int k = 0; k < 30; ++k) plant.Step(u, 0.01);
  }
}

// The same script on two plants; the states after every step, bit for bit.
std::vector<Vector> Script(Plant& plant, const HybridAutomaton& ha) {
  std::vector<Vector> states;
  const int z = ha.task.initial_location;
  plant.SetState(z, ha.task.initial_state);
  Vector u = Vector::Constant(ha.InputDimension(), 0.08);
  for (int k = 0; k < 200; ++k) {
    plant.Step(k < 100 ? u : Vector(-0.5 * u), 0.01);
    states.push_back(plant.State());
  }
  return states;
}

class PlantFresh : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {};

TEST_P(PlantFresh, RunsAsANewPlantWhateverTheOriginalRan) {
  const auto& [backend, file] = GetParam();
  const scenes::Scene& scene = SceneNamed(file);
  const HybridAutomaton& ha = scene.automaton;
  auto used = MakePlant(backend, ha, scene.world);
  Exercise(*used, ha);
  const std::unique_ptr<Plant> fresh = used->Fresh();
  ASSERT_NE(fresh, nullptr);
  EXPECT_EQ(fresh->Steps(), 0);
  EXPECT_EQ(fresh->Location(), ha.task.initial_location);
  EXPECT_TRUE(Same(fresh->State(), MakePlant(backend, ha, scene.world)->State()));
  auto brand_new = MakePlant(backend, ha, scene.world);
  const std::vector<Vector> a = Script(*fresh, ha), b = Script(*brand_new, ha);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) ASSERT_TRUE(Same(a[k], b[k])) << "step " << k;
  // And the original's history did not pass into a fresh plant made before it moved on.
  const std::unique_ptr<Plant> second = used->Fresh();
  Exercise(*used, ha);
  const std::vector<Vector> c = Script(*second, ha);
  for (std::size_t k = 0; k < a.size(); ++k) ASSERT_TRUE(Same(a[k], c[k])) << "step " << k;
}

INSTANTIATE_TEST_SUITE_P(Backends, PlantFresh,
                         ::testing::Combine(::testing::ValuesIn(PlantNames()),
                                            ::testing::Values("paper_arm2dof", "paper_arm1dof")),
                         [](const auto& info) { return std::get<0>(info.param) + "_" + std::get<1>(info.param); });

}  // namespace
}  // namespace anticipate::sim
