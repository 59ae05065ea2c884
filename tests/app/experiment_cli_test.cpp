// Sweeps, settings and families from the command line, as a user runs them.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/app/command_line.h"

namespace {

using anticipate::testing::Anticipate;
using anticipate::testing::CommandRun;
using anticipate::testing::ReadFile;

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

const std::string kScene = std::string(ANTICIPATE_SOURCE_DIR) + "/scenes/paper_arm2dof.yaml";

TEST(SetOption, UnknownNameOrBadValueExitsTwoNamingIt) {
  const CommandRun unknown = Anticipate("solve " + kScene + " --backend analytic --set warp_drive=1");
  EXPECT_EQ(unknown.code, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("warp_drive"), std::string::npos) << unknown.output;
  const CommandRun range = Anticipate("solve " + kScene + " --backend analytic --set eta=50");
  EXPECT_EQ(range.code, 2) << range.output;
  EXPECT_NE(range.output.find("'td.eta' = 50"), std::string::npos) << range.output;
  EXPECT_NE(range.output.find("(written as 'eta')"), std::string::npos) << range.output;
  const CommandRun noise = Anticipate("solve " + kScene + " --backend analytic --set exploration_sigma=-1");
  EXPECT_EQ(noise.code, 2) << noise.output;
  EXPECT_NE(noise.output.find("'td.exploration.sigma' = -1"), std::string::npos) << noise.output;
  // Exit 2 and a message naming each of `names`.
  const auto refused = [](const std::string& args, std::initializer_list<const char*> names) {
    const CommandRun run = Anticipate("solve " + kScene + " --backend analytic " + args);
    EXPECT_EQ(run.code, 2) << args << "\n" << run.output;
    for (const char* name : names) EXPECT_NE(run.output.find(name), std::string::npos) << name << "\n" << run.output;
  };
  refused("--set approximator=tiles", {"value.approximator", "tiles"});
  // Random features lie over the invariant: the paper preset's subtask grid is refused, naming it.
  refused("--config paper --set approximator=random_features", {"value.rbf.layout"});
  refused("--set approximator=random_features --set random_features=0", {"'value.random_features.count' = 0"});
  const CommandRun nan = Anticipate("solve " + kScene + " --backend analytic --set tau=nan");
  EXPECT_EQ(nan.code, 2) << nan.output;
  EXPECT_NE(nan.output.find("tau"), std::string::npos) << nan.output;
  EXPECT_EQ(Anticipate("solve " + kScene + " --set eta").code, 2);
  const CommandRun config = Anticipate("solve " + kScene + " --config fancy");
  EXPECT_EQ(config.code, 2) << config.output;
  EXPECT_NE(config.output.find("fancy"), std::string::npos) << config.output;
  EXPECT_EQ(Anticipate("bench --quick --no-scaling --scenes " + kScene + " --set eta=-1").code, 2);
  EXPECT_EQ(Anticipate("bench --quick --no-scaling --scenes " + kScene + " --grid eta=0.1,oops").code, 2);
}

TEST(SetOption, TheResolvedConfigurationIsRecordedAndChangesTheRun) {
  const std::string dir = anticipate::testing::RemovedAtExit(::testing::TempDir() + "/anticipate_set");
  // deviation_td off: on the analytic plant (the model itself) its TD errors are all 0,
  // and the curves below must show TD at work.
  const CommandRun run = Anticipate("solve " + kScene + " --backend analytic -q --set max_iterations=7 --set "
                                    "early_stopping=false --set deviation_td=false --out " + dir);
  ASSERT_EQ(run.code, 0) << run.output;
  const auto summary = nlohmann::json::parse(ReadFile(dir + "/summary.json"));
  // summary.json records the settings' tree.
  EXPECT_EQ(summary["settings"]["budget"]["max_iterations"], 7);
  EXPECT_EQ(summary["settings"]["trainer"]["early_stopping"], false);
  EXPECT_EQ(summary["settings"]["upper"]["planner"], "value_iteration");
  EXPECT_EQ(summary["settings"]["subgoals"]["sequence"]["candidates"], 16);
  EXPECT_EQ(summary["settings"]["value"]["model_prior"]["enabled"], true);
  EXPECT_EQ(summary["settings"]["value"]["model_prior"]["deviation_td"], false);
  EXPECT_EQ(summary["settings"]["value"]["rbf"]["budget"], 32768);
  const auto header = nlohmann::json::parse(Lines(ReadFile(dir + "/trace.jsonl")).at(0));
  EXPECT_EQ(header["run"]["settings"]["budget"]["max_iterations"], 7);
  // Training was forced: the run took TD trials, unlike the default.
  const auto first = nlohmann::json::parse(Lines(ReadFile(dir + "/trace.jsonl")).at(1));
  EXPECT_GT(first["subtasks"][0]["trials"].get<int>(), 0);
  // Each subtask's learning curve: a greedy rollout before training (keep_best) and
  // after every batch, trials and samples growing, the last at the subtask's totals.
  for (const auto& sub : first["subtasks"]) {
    const auto& curve = sub["curve"];
    ASSERT_GE(curve.size(), 2u) << sub.dump();
    EXPECT_EQ(curve.front()["trials"], 0);
    EXPECT_EQ(curve.front()["samples"], 0);
    EXPECT_EQ(curve.back()["trials"], sub["trials"]);
    EXPECT_EQ(curve.back()["samples"], sub["samples"]);
    EXPECT_GT(sub["samples"].get<long>(), 0);
    for (std::size_t k = 1; k < curve.size(); ++k) {
      EXPECT_GT(curve[k]["trials"].get<int>(), curve[k - 1]["trials"].get<int>());
      EXPECT_GT(curve[k]["mean_abs_td"].get<double>(), 0.0);
    }
  }
}

TEST(Sweep, GridGroupsAndAggregateRecomputesTheTablesFromRecords) {
  const std::string dir = anticipate::testing::RemovedAtExit(::testing::TempDir() + "/anticipate_grid");
  const CommandRun bench = Anticipate("bench --scenes " + kScene + " --backends analytic --configs default "
                                      "--planners value_iteration --seeds 3 --threads 2 --no-scaling "
                                      "--grid rbf_centres=5,8 --out " + dir);
  ASSERT_EQ(bench.code, 0) << bench.output;
  EXPECT_NE(bench.output.find("rbf_centres=5"), std::string::npos) << bench.output;
  EXPECT_NE(bench.output.find("rbf_centres=8"), std::string::npos) << bench.output;
  const auto records = Lines(ReadFile(dir + "/runs.jsonl"));
  // 2 grid values x 3 seeds, then the thread-scaling groups (1 and 2 threads, 4 seeds each).
  ASSERT_EQ(records.size(), 14u);
  for (std::size_t i = 0; i < 6; ++i) {
    const auto r = nlohmann::json::parse(records[i]);
    EXPECT_EQ(r["index"], static_cast<int>(i));
    EXPECT_EQ(r["spec"]["seed"], static_cast<int>(i % 3) + 1);
    EXPECT_EQ(r["config"]["value"]["rbf"]["centres"], i < 3 ? 5 : 8);
    EXPECT_EQ(r["trace_hash"].get<std::string>().size(), 16u);
    EXPECT_EQ(r["td_samples"], 0);  // the default solves the paper task on the model alone
  }
  const CommandRun again = Anticipate("aggregate " + dir + "/runs.jsonl --out " + dir + "/again");
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_EQ(ReadFile(dir + "/bench.csv"), ReadFile(dir + "/again/bench.csv"));
}

TEST(Sweep, AFailedRunIsReportedByNameAndTheExitCodeSaysSo) {
  // A records file whose second run threw: aggregation still reports the others.
  const std::string dir = anticipate::testing::RemovedAtExit(::testing::TempDir() + "/anticipate_failed");
  ASSERT_EQ(Anticipate("bench --scenes " + kScene + " --backends analytic --configs default --planners "
                       "value_iteration --seeds 3 --no-scaling --out " + dir).code, 0);
  auto lines = Lines(ReadFile(dir + "/runs.jsonl"));
  auto second = nlohmann::json::parse(lines.at(1));
  second["status"] = "error";
  second["solved"] = false;
  second["error"] = "plant exploded";
  lines[1] = second.dump();
  std::ofstream out(dir + "/broken.jsonl");
  for (const auto& l : lines) out << l << "\n";
  out.close();
  const CommandRun run = Anticipate("aggregate " + dir + "/broken.jsonl");
  EXPECT_EQ(run.code, 4) << run.output;
  EXPECT_NE(run.output.find("2/3"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("run 1 (" + kScene + ", analytic, default, seed 2): plant exploded"), std::string::npos)
      << run.output;
}

TEST(Family, ListShowGenerateAndSolveAnInstance) {
  const CommandRun list = Anticipate("family list");
  ASSERT_EQ(list.code, 0) << list.output;
  for (const char* name : {"relocate2dof", "carriage1dof", "physics2dof", "two_balls2dof", "chain"})
    EXPECT_NE(list.output.find(name), std::string::npos) << list.output;
  const CommandRun show = Anticipate("family show relocate2dof");
  ASSERT_EQ(show.code, 0);
  EXPECT_NE(show.output.find("rotate_grab_carry"), std::string::npos) << show.output;
  EXPECT_NE(show.output.find("uniform in [0.6, 1.1] m"), std::string::npos) << show.output;
  const std::string file = anticipate::testing::RemovedAtExit(::testing::TempDir() + "/anticipate_instance.yaml");
  const CommandRun gen = Anticipate("family generate relocate2dof --instance 2 --split test --out " + file);
  ASSERT_EQ(gen.code, 0) << gen.output;
  EXPECT_NE(ReadFile(file).find("# feasible in the model"), std::string::npos);
  // The file and the reference are the same task: same trace.
  const CommandRun a = Anticipate("solve " + file + " --backend analytic -q");
  const CommandRun b = Anticipate("solve relocate2dof:test:2 --backend analytic -q");
  ASSERT_EQ(a.code, 0) << a.output;
  ASSERT_EQ(b.code, 0) << b.output;
  EXPECT_EQ(a.output.substr(a.output.find("trace ")), b.output.substr(b.output.find("trace ")));
  EXPECT_EQ(Anticipate("check relocate2dof:test:2").code, 0);
  EXPECT_EQ(Anticipate("family show nosuch").code, 2);
  EXPECT_EQ(Anticipate("family generate relocate2dof --instance -1").code, 2);
  EXPECT_EQ(Anticipate("solve relocate2dof:test:x --backend analytic").code, 1);
}

TEST(Family, BenchReportsPerSplitAndClass) {
  const CommandRun run = Anticipate("bench --family relocate2dof --split test --instances 3 --seeds 1 --backends "
                                    "analytic --configs default --planners value_iteration");
  ASSERT_EQ(run.code, 0) << run.output;
  EXPECT_NE(run.output.find("relocate2dof test, analytic, default, value_iteration: 3 of 3 instances feasible"),
            std::string::npos)
      << run.output;
  for (const char* cls : {"grab_on_axis", "rotate_only", "rotate_grab_carry"})
    EXPECT_NE(run.output.find(cls), std::string::npos) << run.output;
}

TEST(Family, AblationRunsTheSameRunsThreeWaysAndTabulatesThem) {
  const std::string dir = anticipate::testing::RemovedAtExit(::testing::TempDir() + "/anticipate_ablation");
  // The paper configuration has no model prior of its own: --ablation sets both
  // switches in every mode, so "both" still has the model.
  const CommandRun run = Anticipate("bench --family carriage1dof --split test --instances 2 --seeds 1 --backends "
                                    "analytic --configs paper --planners value_iteration --ablation --out " + dir);
  ASSERT_EQ(run.code == 0 || run.code == 4, true) << run.output;
  const auto records = Lines(ReadFile(dir + "/runs.jsonl"));
  ASSERT_EQ(records.size(), 6u);
  int model_only = 0, learning_only = 0, both = 0;
  for (const auto& line : records) {
    const auto r = nlohmann::json::parse(line);
    const bool prior = r["config"]["value"]["model_prior"]["enabled"], td = r["config"]["trainer"]["td_learning"];
    const std::string variant = r["spec"]["variant"];
    if (prior && !td) {
      ++model_only;
      EXPECT_EQ(variant, "learning=model-only");
      EXPECT_EQ(r["td_samples"], 0);
    } else if (!prior && td) {
      ++learning_only;
      EXPECT_EQ(variant, "learning=learning-only");
    } else if (prior && td) {
      ++both;
      EXPECT_EQ(variant, "learning=both");
    }
  }
  EXPECT_EQ(model_only, 2);
  EXPECT_EQ(learning_only, 2);
  EXPECT_EQ(both, 2);
  EXPECT_NE(run.output.find("ablation carriage1dof test, analytic, paper, value_iteration: model only "),
            std::string::npos)
      << run.output;
  const std::string md = ReadFile(dir + "/ablation.md");
  EXPECT_NE(md.find("| carriage1dof | test | analytic | paper | value_iteration | "), std::string::npos) << md;
  const auto bench = nlohmann::json::parse(ReadFile(dir + "/bench.json"));
  ASSERT_EQ(bench["ablation"].size(), 1u);
  EXPECT_EQ(bench["ablation"][0]["paired"]["model only"]["pairs"], 2);
  // The table comes from the records alone.
  const CommandRun again = Anticipate("aggregate " + dir + "/runs.jsonl --out " + dir + "/again");
  EXPECT_EQ(ReadFile(dir + "/again/ablation.md"), md);
}

TEST(Family, AblationModesAreCheckedBeforeAnyRun) {
  const std::string base = "bench --family carriage1dof --instances 1 --seeds 1 --backends analytic --configs default "
                           "--planners value_iteration --ablation ";
  // Exit 2, naming what is wrong.
  const auto refused = [&](const std::string& args, const std::string& message) {
    const CommandRun run = Anticipate(base + args);
    EXPECT_EQ(run.code, 2) << args << "\n" << run.output;
    EXPECT_NE(run.output.find(message), std::string::npos) << args << "\n" << run.output;
  };
  refused("model-only,bogus", "unknown mode 'bogus'");
  refused("both", "at least two modes");
  refused("--grid td_learning=true,false", "drop --grid td_learning=true,false");
  refused("model-only,both --set model_refit=false", "drop --set model_refit=false");
  // Two modes: a row of their own, the others left out.
  const CommandRun two = Anticipate(base + "model-only,both");
  ASSERT_EQ(two.code, 0) << two.output;
  EXPECT_NE(two.output.find("model only 1/1 = 100%, both 1/1 = 100%; both vs model only +0 -0 of 1 runs"),
            std::string::npos)
      << two.output;
}

}  // namespace

namespace {

// physics2dof with drives twice as strong as the model says (instance 1: a 1.25 kg
// ball on strong motors): at the model's bound the carried ball trails the turning arm
// out of its 10 mrad invariant within a control step. The model alone fails every
// iteration; refit from that one failed rollout, it carries the ball at a cut bound.
TEST(ModelRefit, ThePhysicsFamilyWithAMiscalibratedDriveIsSolvedOnlyWithTheRefit) {
  const std::string base = "solve \"physics2dof(motor_gain=2):test:1\" --set td_learning=false -q";
  const CommandRun alone = Anticipate(base + " --set model_refit=false");
  EXPECT_EQ(alone.code, 3) << alone.output;
  EXPECT_NE(alone.output.find("NOT SOLVED"), std::string::npos) << alone.output;
  const std::string dir = anticipate::testing::FreshFolder("refit");
  const CommandRun refit = Anticipate(base + " --set model_refit=true --out " + dir);
  ASSERT_EQ(refit.code, 0) << refit.output;
  EXPECT_NE(refit.output.find("SOLVED: solved"), std::string::npos) << refit.output;
  std::istringstream trace(ReadFile(dir + "/trace.jsonl"));
  std::string line;
  double smallest = 1;
  int refits = 0;
  while (std::getline(trace, line)) {
    const auto j = nlohmann::json::parse(line);
    if (!j.contains("subtasks")) continue;
    for (const auto& sub : j["subtasks"]) {
      smallest = std::min(smallest, sub["input_scale"].get<double>());
      refits += sub["refits"].get<int>();
    }
  }
  EXPECT_LT(smallest, 0.8);
  EXPECT_GT(smallest, 0.05);
  EXPECT_GE(refits, 1);
}

}  // namespace
