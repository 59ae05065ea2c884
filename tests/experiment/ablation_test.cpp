// The ablation table from records: modes read from the resolved settings, runs paired
// by instance and seed, the --ablation label taken out of the grouping.
#include "experiment/ablation.h"

#include <gtest/gtest.h>

#include <sstream>

namespace {

using anticipate::experiment::AblationMarkdown;
using anticipate::experiment::AblationRows;
using anticipate::experiment::LearningMode;
using anticipate::experiment::RunRecord;
using nlohmann::json;

RunRecord Record(const std::string& mode, int instance, bool solved, const std::string& variant_base = "") {
  RunRecord r;
  r.family = "fam";
  r.split = "test";
  r.instance = instance;
  r.scene_name = "fam_test_" + std::to_string(instance);
  r.spec.scene = "fam:test:" + std::to_string(instance);
  r.spec.backend = "analytic";
  r.spec.config = "default";
  r.spec.seed = 1;
  r.planner = "value_iteration";
  const std::string label = mode == "model only"      ? "model-only"
                            : mode == "learning only" ? "learning-only"
                            : mode == "model + refit" ? "model+refit"
                            : mode == "model + TD"    ? "model+td"
                                                      : "both";
  r.spec.variant = variant_base + (variant_base.empty() ? "" : ",") + "learning=" + label;
  r.config = {{"model_prior", mode != "learning only"},
              {"td_learning", mode != "model only" && mode != "model + refit"},
              {"model_refit", mode == "both" || mode == "model + refit"}};
  r.solved = solved;
  r.td_samples = mode == "model only" ? 0 : 1000 * (instance + 1);
  r.wall_seconds = 0.5;
  return r;
}

TEST(Ablation, ModeComesFromTheResolvedSettings) {
  EXPECT_EQ(LearningMode({{"model_prior", true}, {"td_learning", true}, {"model_refit", true}}), "both");
  EXPECT_EQ(LearningMode({{"model_prior", true}, {"td_learning", true}, {"model_refit", false}}), "model + TD");
  EXPECT_EQ(LearningMode({{"model_prior", true}, {"td_learning", false}, {"model_refit", true}}), "model + refit");
  EXPECT_EQ(LearningMode({{"model_prior", true}, {"td_learning", false}}), "model only");
  EXPECT_EQ(LearningMode({{"model_prior", false}, {"td_learning", true}}), "learning only");
  EXPECT_EQ(LearningMode({{"model_prior", false}, {"td_learning", true}, {"model_refit", true}}), "learning + refit");
  EXPECT_EQ(LearningMode({{"model_prior", false}, {"td_learning", false}}), "neither");
  // Records since the settings nested hold the tree; the flat keys above are older records'.
  const nlohmann::json tree = {{"value", {{"model_prior", {{"enabled", true}}}}},
                               {"trainer", {{"td_learning", false}, {"model_refit", true}}}};
  EXPECT_EQ(LearningMode(tree), "model + refit");
  EXPECT_EQ(LearningMode({{"value", {{"model_prior", {{"enabled", false}}}}}, {"trainer", {{"td_learning", true}}}}),
            "learning only");
  // A record from before td_learning existed learned whenever it trained, and one
  // from before model_refit never refit.
  EXPECT_EQ(LearningMode({{"model_prior", true}}), "model + TD");
  EXPECT_EQ(LearningMode({{"model_prior", "false"}, {"td_learning", "true"}}), "learning only");
}

TEST(Ablation, PairsRunsByInstanceAndSeedAndCountsGainsAndLosses) {
  std::vector<RunRecord> records;
  // Instance 0: the model alone solves it; 1: only learning does; 2: only both do;
  // 3: the model alone solves it and both lose it.
  const bool model[] = {true, false, false, true}, learning[] = {false, true, false, false},
             both[] = {true, true, true, false};
  for (int k = 0; k < 4; ++k) {
    records.push_back(Record("model only", k, model[k], "x=1"));
    records.push_back(Record("learning only", k, learning[k], "x=1"));
    records.push_back(Record("both", k, both[k], "x=1"));
  }
  RunRecord infeasible = Record("both", 9, false, "x=1");
  infeasible.feasible = false;
  records.push_back(infeasible);
  records.push_back(Record("both", 0, true, "x=2"));  // a group with one mode has no ablation row
  // A crashed run and a second record of a counted run: left out, counted apart.
  RunRecord crashed = Record("learning only", 5, false, "x=1");
  crashed.status = "error";
  crashed.error = "boom";
  records.push_back(crashed);
  records.push_back(Record("model only", 1, true, "x=1"));  // instance 1 again, solved this time
  const auto rows = AblationRows(records);
  ASSERT_EQ(rows.size(), 1u);
  const json& row = rows[0];
  EXPECT_EQ(row["name"], "fam");
  EXPECT_EQ(row["variant"], "x=1");
  EXPECT_EQ(row["modes"]["model only"]["solved"], 2);
  EXPECT_EQ(row["modes"]["learning only"]["solved"], 1);
  EXPECT_EQ(row["modes"]["both"]["solved"], 3);
  EXPECT_EQ(row["modes"]["both"]["runs"], 4);  // the infeasible instance is left out
  EXPECT_EQ(row["modes"]["learning only"]["runs"], 4);
  EXPECT_EQ(row["modes"]["learning only"]["errors"], 1);
  EXPECT_EQ(row["modes"]["model only"]["runs"], 4);
  EXPECT_EQ(row["modes"]["model only"]["duplicates"], 1);
  EXPECT_EQ(row["paired"]["model only"]["pairs"], 4);
  EXPECT_EQ(row["paired"]["model only"]["gained"], 2);
  EXPECT_EQ(row["paired"]["model only"]["lost"], 1);
  EXPECT_EQ(row["paired"]["learning only"]["gained"], 2);
  EXPECT_EQ(row["paired"]["learning only"]["lost"], 0);
  EXPECT_DOUBLE_EQ(row["modes"]["both"]["samples_median"].get<double>(), 2000);
  const std::string md = AblationMarkdown(rows);
  EXPECT_NE(md.find("| fam | test | analytic | default | value_iteration x=1 | 2/4 = 50% | - | - | 1/4 = 25% | "
                    "3/4 = 75% | +2 -1 of 4 | - | - | +2 -0 of 4 |"),
            std::string::npos)
      << md;
}

TEST(Ablation, EachKindOfLearningHasAColumnAndAPairingWithBoth) {
  // The model alone solves instance 0; its refit also 1; TD instead 2; both all three.
  std::vector<RunRecord> records;
  const bool model[] = {true, false, false}, refit[] = {true, true, false}, td[] = {true, false, true};
  for (int k = 0; k < 3; ++k) {
    records.push_back(Record("model only", k, model[k]));
    records.push_back(Record("model + refit", k, refit[k]));
    records.push_back(Record("model + TD", k, td[k]));
    records.push_back(Record("both", k, true));
  }
  const auto rows = AblationRows(records);
  ASSERT_EQ(rows.size(), 1u);
  const json& row = rows[0];
  EXPECT_EQ(row["modes"]["model + refit"]["solved"], 2);
  EXPECT_EQ(row["modes"]["model + TD"]["solved"], 2);
  EXPECT_TRUE(row["modes"]["learning only"].is_null());
  EXPECT_EQ(row["paired"]["model + refit"]["gained"], 1);
  EXPECT_EQ(row["paired"]["model + TD"]["gained"], 1);
  EXPECT_EQ(row["paired"]["model only"]["gained"], 2);
  EXPECT_EQ(row["paired"]["learning only"]["pairs"], 0);
  const std::string md = AblationMarkdown(rows);
  EXPECT_NE(md.find("| 1/3 = 33% | 2/3 = 67% | 2/3 = 67% | - | 3/3 = 100% | +2 -0 of 3 | +1 -0 of 3 | +1 -0 of 3 | - |"),
            std::string::npos)
      << md;
  std::ostringstream text;
  anticipate::experiment::PrintAblation(text, rows);
  EXPECT_NE(text.str().find("model only 1/3 = 33%, model + refit 2/3 = 67%, model + TD 2/3 = 67%, both 3/3 = 100%; "
                            "both vs model only +2 -0 of 3, model + refit +1 -0 of 3, model + TD +1 -0 of 3 runs"),
            std::string::npos)
      << text.str();
}

}  // namespace
