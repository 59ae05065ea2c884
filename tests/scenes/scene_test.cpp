// Compile: a validated spec becomes an immutable, shared Scene with its SGA built once.
#include "scenes/scene.h"

#include <gtest/gtest.h>

#include "scenes/chain.h"
#include "scenes/scene_loader.h"

namespace anticipate::scenes {
namespace {

TEST(Scene, CompileKeepsTheSpecAndBuildsTheSgaOnce) {
  const SceneSpec spec = ChainSceneSpec(4);
  const std::shared_ptr<const Scene> scene = Compile(spec, "chain4");
  EXPECT_EQ(scene->path, "chain4");
  EXPECT_EQ(scene->name, "chain4");
  EXPECT_EQ(scene->spec.automaton.locations.size(), 4u);
  const auto sga = learning::BuildSubgoalAutomaton(scene->automaton);
  ASSERT_EQ(scene->sga.states.size(), sga.states.size());
  EXPECT_EQ(scene->sga.edges.size(), sga.edges.size());
  EXPECT_EQ(scene->sga.SequenceNames({0, 1, 2, 3, 4}), sga.SequenceNames({0, 1, 2, 3, 4}));
  EXPECT_EQ(WriteSceneYaml(scene->spec), WriteSceneYaml(spec));
}

TEST(Scene, ConfigByNameAndUnknownNames) {
  const auto scene = Compile(ChainSceneSpec(2), "chain2");
  EXPECT_EQ(scene->Config("paper").name, "paper");
  EXPECT_EQ(scene->Config("default").trainer.trials, learning::DefaultConfig().trainer.trials);
  EXPECT_EQ(scene->ConfigNames(), (std::vector<std::string>{"default", "learning", "paper", "paper_literal"}));
  try {
    scene->Config("fancy");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "unknown configuration 'fancy' (expected one of: default, learning, paper, paper_literal)");
  }
}

TEST(Scene, CompileNamesTheOriginAndTheField) {
  SceneSpec spec = ChainSceneSpec(3);
  spec.automaton.inputs[0].max = 0;
  try {
    Compile(spec, "<generated>");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()), "<generated>: inputs[0].max: input bound must be > 0, got 0");
  }
}

}  // namespace
}  // namespace anticipate::scenes
