// experiment/sweep.h: the sweep model that `bench` and Python's anticipate.sweep expand.
#include "experiment/sweep.h"

#include <gtest/gtest.h>

#include <set>

namespace anticipate::experiment {
namespace {

const std::string kScene = std::string(ANTICIPATE_SOURCE_DIR) + "/scenes/paper_arm1dof.yaml";

std::string Value(const RunSpec& s, const std::string& name) {
  std::string v;
  for (const auto& [n, value] : s.overrides)
    if (n == name) v = value;  // the last wins, as SetSettings applies them
  return v;
}

TEST(SweepModel, GroupsAreSceneBackendConfigPlannerGridModeWithSeedsInOrder) {
  SweepSpec spec;
  spec.scenes = {kScene};
  spec.backends = {"analytic"};
  spec.configs = {"default", "paper"};
  spec.planners = {"value_iteration"};
  spec.grid = {{"rbf_centres", "5,8"}};
  spec.ablation = {"model-only", "both"};
  spec.seeds = 3;
  spec.scaling = false;
  SceneCache scenes;
  const auto groups = ExpandSweep(spec, scenes);
  ASSERT_EQ(groups.size(), 2u * 2u * 2u);  // configs x grid x modes
  EXPECT_EQ(groups[0].label, "paper_arm1dof analytic default value_iteration");
  EXPECT_EQ(groups[0].specs.size(), 3u);
  EXPECT_EQ(groups[0].specs[2].seed, 3u);
  EXPECT_EQ(groups[0].specs[0].variant, "rbf_centres=5,learning=model-only");
  EXPECT_EQ(groups[1].specs[0].variant, "rbf_centres=5,learning=both");
  EXPECT_EQ(groups[2].specs[0].variant, "rbf_centres=8,learning=model-only");
  EXPECT_EQ(groups[4].specs[0].config, "paper");
  // Each mode sets its three switches (by path), whatever the configuration holds.
  EXPECT_EQ(Value(groups[0].specs[0], "trainer.td_learning"), "false");
  EXPECT_EQ(Value(groups[1].specs[0], "trainer.td_learning"), "true");
  EXPECT_EQ(Value(groups[4].specs[0], "value.model_prior.enabled"), "true");  // paper has no prior of its own
  EXPECT_EQ(Value(groups[0].specs[0], "planner"), "value_iteration");
  // The same spec, the same expansion.
  SceneCache again;
  const auto twice = ExpandSweep(spec, again);
  ASSERT_EQ(twice.size(), groups.size());
  for (std::size_t g = 0; g < groups.size(); ++g)
    for (std::size_t k = 0; k < groups[g].specs.size(); ++k)
      EXPECT_EQ(SpecKey(twice[g].specs[k]), SpecKey(groups[g].specs[k]));
}

TEST(SweepModel, QuickAndScalingGroups) {
  SweepSpec spec;
  spec.scenes = {kScene};
  spec.backends = {"analytic"};
  spec.planners = {"value_iteration"};
  spec.quick = true;
  spec.threads = 2;
  SceneCache scenes;
  const auto groups = ExpandSweep(spec, scenes);
  // quick: default only, 2 seeds, 4 iterations; then threads=1/2 (alone), centres 5, 8,
  // dt 1/120 and chains 2, 4.
  std::vector<std::string> labels;
  for (const auto& g : groups) labels.push_back(g.label);
  EXPECT_EQ(labels, (std::vector<std::string>{"paper_arm1dof analytic default value_iteration", "threads=1", "threads=2",
                                              "centres=5", "centres=8", "dt=1/120", "locations=2", "locations=4"}));
  EXPECT_EQ(groups[0].specs.size(), 2u);
  EXPECT_EQ(Value(groups[0].specs[0], "max_iterations"), "4");
  EXPECT_TRUE(groups[1].alone && groups[2].alone && !groups[3].alone);
  EXPECT_EQ(groups[2].threads, 2);
  EXPECT_EQ(groups[2].specs.size(), 4u);  // max(seeds, 2 x threads)
  spec.family = true;  // a family sweep has no scaling groups
  SceneCache again;
  EXPECT_EQ(ExpandSweep(spec, again).size(), 1u);
}

TEST(SweepModel, BadOptionsAreSweepErrorsNamingThem) {
  SweepSpec spec;
  spec.scenes = {kScene};
  spec.backends = {"analytic"};
  SceneCache scenes;
  auto refused = [&](SweepSpec s, const std::string& words) {
    try {
      ExpandSweep(s, scenes);
      ADD_FAILURE() << "accepted: " << words;
    } catch (const SweepError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  SweepSpec s = spec;
  s.ablation = {"model-only"};
  refused(s, "at least two modes");
  s.ablation = {"model-only", "bothh"};
  refused(s, "did you mean 'both'");
  s = spec;
  s.ablation = {"model-only", "both"};
  s.set = {{"td_learning", "true"}};
  refused(s, "--ablation sets");
  s = spec;
  s.grid = {{"eta", ""}};
  refused(s, "no values");
  s = spec;
  s.set = {{"eta", "-1"}};
  refused(s, "'td.eta' = -1");
  s = spec;
  s.seeds = 0;
  refused(s, "--seeds");
  s = spec;
  s.backends = {"mujoco"};
  refused(s, "unknown backend 'mujoco'");
  EXPECT_THROW(FamilyInstances("nonesuch", "test", 2), SweepError);
  EXPECT_THROW(FamilyInstances("relocate2dof", "test", 0), SweepError);
  EXPECT_EQ(FamilyInstances("relocate2dof", "train", 2), (std::vector<std::string>{"relocate2dof:train:0", "relocate2dof:train:1"}));
  EXPECT_EQ(ParseShard("1/4"), (std::pair{1, 4}));
  for (const char* bad : {"4/4", "-1/2", "1/", "a/b", "1/2x", " 1/2"}) EXPECT_THROW(ParseShard(bad), SweepError) << bad;
}

TEST(SweepModel, FromJsonAsPythonWritesIt) {
  const auto s = SweepSpecFromJson(nlohmann::json::parse(
      R"({"scenes": ["a.yaml"], "set": {"trials": 5, "model_routes": false, "eta": 0.5}, "grid": [["rbf_centres", [5, 8]]],
          "ablation": true, "seeds": 3})"));
  EXPECT_EQ(s.scenes, (std::vector<std::string>{"a.yaml"}));
  EXPECT_EQ(s.set, (Overrides{{"eta", "0.5"}, {"model_routes", "false"}, {"trials", "5"}}));  // an object's keys in order
  EXPECT_EQ(s.grid, (Overrides{{"rbf_centres", "5,8"}}));
  EXPECT_EQ(s.ablation, DefaultAblationModes());
  EXPECT_EQ(s.seeds, 3);
  EXPECT_THROW(SweepSpecFromJson(nlohmann::json::parse(R"({"scenes": ["a"], "seed": 3})")), SweepError);  // did you mean seeds
  EXPECT_THROW(SweepSpecFromJson(nlohmann::json::parse(R"({"scenes": "a"})")), SweepError);
  EXPECT_THROW(SweepSpecFromJson(nlohmann::json::parse(R"({"backends": ["analytic"]})")), SweepError);
}

TEST(SweepModel, EachModeIsSpeltOnceAndReadBackFromItsSettings) {
  std::set<std::string> ids, titles;
  for (const AblationMode& m : AblationModes()) {
    EXPECT_TRUE(ids.insert(m.id).second);
    EXPECT_TRUE(titles.insert(m.title).second);
    const nlohmann::json config = {{"value", {{"model_prior", {{"enabled", std::string(m.model_prior) == "true"}}}}},
                                   {"trainer",
                                    {{"td_learning", std::string(m.td_learning) == "true"},
                                     {"model_refit", std::string(m.model_refit) == "true"}}}};
    EXPECT_EQ(LearningMode(config), m.title);  // the table reads back the mode the sweep ran
  }
  EXPECT_EQ(AblationModes().size(), 5u);
}

}  // namespace
}  // namespace anticipate::experiment
