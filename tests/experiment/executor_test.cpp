#include "experiment/executor.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

#include "experiment/aggregate.h"
#include "experiment/atomic_file.h"

namespace anticipate::experiment {
namespace {

std::vector<RunSpec> Specs(int n) {
  std::vector<RunSpec> specs;
  for (int i = 0; i < n; ++i) {
    RunSpec s;
    s.scene = "scene.yaml";
    s.backend = i % 2 ? "analytic" : "bullet";
    s.seed = static_cast<std::uint64_t>(i + 1);
    specs.push_back(s);
  }
  return specs;
}

// A deterministic stand-in for a solve: its outcome depends only on the spec.
RunRecord Fake(const RunSpec& s) {
  if (s.seed == 2) throw std::runtime_error("plant exploded");
  RunRecord r;
  r.scene_name = "fake";
  r.planner = "value_iteration";
  r.solved = s.seed % 3 != 0;
  r.status = r.solved ? "solved" : "not solved: iteration budget spent";
  r.iterations = static_cast<int>(s.seed);
  r.steps = static_cast<long>(100 * s.seed);
  r.physics_steps = 2 * r.steps;
  r.trace_hash = std::to_string(s.seed * 7919);
  return r;
}

TEST(Executor, AFailingRunIsARecordAndTheSweepGoesOn) {
  std::vector<int> order;
  ThreadExecutor executor(1);
  const SweepResult result = executor.Run(Specs(5), Fake, [&](const RunRecord& r) { order.push_back(r.index); });
  ASSERT_EQ(result.records.size(), 5u);
  EXPECT_EQ(result.failed, 1);
  EXPECT_TRUE(result.records[1].failed());
  EXPECT_EQ(result.records[1].error, "plant exploded");
  EXPECT_EQ(result.records[1].spec.seed, 2u);
  EXPECT_EQ(result.records[4].iterations, 5);
  EXPECT_EQ(order, (std::vector<int>{0, 1, 2, 3, 4}));
  const auto failures = FailureLines(result.records);
  ASSERT_EQ(failures.size(), 1u);
  EXPECT_EQ(failures[0], "run 1 (scene.yaml, analytic, default, seed 2): plant exploded");
}

TEST(Executor, RecordsDoNotDependOnTheThreadCount) {
  const auto specs = Specs(23);
  ThreadExecutor one(1), three(3);
  std::vector<int> order;
  const SweepResult a = one.Run(specs, Fake);
  const SweepResult b = three.Run(specs, Fake, [&](const RunRecord& r) { order.push_back(r.index); });
  ASSERT_EQ(a.records.size(), b.records.size());
  for (std::size_t i = 0; i < a.records.size(); ++i)
    EXPECT_EQ(LayoutFreeText(a.records[i]), LayoutFreeText(b.records[i])) << i;
  for (int i = 0; i < 23; ++i) EXPECT_EQ(order[i], i);  // the sink sees spec order
}

TEST(Executor, RejectsBadThreadCounts) {
  EXPECT_THROW(ThreadExecutor(0), std::invalid_argument);
  EXPECT_THROW(ThreadExecutor(257), std::invalid_argument);
}

TEST(Records, RoundTripThroughJsonLinesAndSkipATornLastLine) {
  const auto dir = std::filesystem::temp_directory_path() / ("anticipate_records_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / "runs.jsonl";
  ThreadExecutor executor(2);
  LineWriter writer(path, false);
  const SweepResult result = executor.Run(Specs(4), Fake, [&](const RunRecord& r) { writer.Append(ToJson(r).dump()); });
  std::ofstream(path, std::ios::app) << "{\"index\": 4, \"spe";  // a writer killed mid-line
  int torn = 0;
  const auto back = ReadRecords(path.string(), &torn);
  EXPECT_EQ(torn, 1);
  ASSERT_EQ(back.size(), 4u);
  for (std::size_t i = 0; i < back.size(); ++i) EXPECT_EQ(ToJson(back[i]).dump(), ToJson(result.records[i]).dump());
  std::ofstream(path, std::ios::app) << "\n{not json}\n";
  try {
    ReadRecords(path.string());
    FAIL() << "a bad line in the middle must throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("runs.jsonl:5: not a run record"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(Aggregate, GroupsMediansAndFailures) {
  ThreadExecutor executor(1);
  const SweepResult result = executor.Run(Specs(6), Fake);
  const auto rows = AggregateRows(result.records);
  ASSERT_EQ(rows.size(), 2u);  // bullet (seeds 1, 3, 5) and analytic (2, 4, 6)
  EXPECT_EQ(rows[0]["backend"], "bullet");
  EXPECT_EQ(rows[0]["seeds"], 3);
  EXPECT_EQ(rows[0]["solved"], 2);               // seeds 1 and 5; 3 is not solved
  EXPECT_DOUBLE_EQ(rows[0]["iterations_median"].get<double>(), 3.0);  // of 1 and 5
  EXPECT_EQ(rows[1]["failed"], 1);                // seed 2 threw
  EXPECT_EQ(rows[1]["solved"], 1);                // seed 4 (6 is not solved)
  const std::string csv = CsvText(rows);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "scene,backend,config,planner,variant,seeds,solved,iterations_median,sim_seconds_median,steps_median,"
            "physics_steps_median,steps_per_second,wall_median,wall_min,wall_max,wall_total,peak_rss_mb,failed");
}

TEST(Aggregate, ThreadScalingReadsOnlyAWholeThreadCountFromTheVariant) {
  auto record = [](const std::string& variant) {
    RunRecord r;
    r.spec.scene = "s";
    r.spec.variant = variant;
    r.scene_name = "s";
    r.solved = true;
    r.wall_seconds = variant == "threads=1" ? 4.0 : 2.0;
    r.finished = r.wall_seconds;  // the groups' wall is from first start to last finish
    return r;
  };
  EXPECT_DOUBLE_EQ(AggregateJson({record("threads=1"), record("threads=2")})["scaling"]["threads"]["speedup"].get<double>(),
                   2.0);
  // A record file is input: a variant that only looks like a thread count is no scaling row (and no crash).
  for (const char* bad : {"threads=", "threads=two", "threads=2x", "threads=99999999999999999999", "threads=0"})
    EXPECT_FALSE(AggregateJson({record("threads=1"), record(bad)})["scaling"].contains("threads")) << bad;
}

TEST(AtomicFile, ReplacesWholeAndLeavesNoTemporary) {
  const auto dir = std::filesystem::temp_directory_path() / ("anticipate_atomic_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  WriteFileAtomically(dir / "a.txt", "one");
  WriteFileAtomically(dir / "a.txt", "two");
  std::ifstream in(dir / "a.txt");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(text, "two");
  EXPECT_FALSE(std::filesystem::exists(dir / "a.txt.tmp"));
  EXPECT_THROW(WriteFileAtomically(dir / "no" / "such" / "dir.txt", "x"), std::runtime_error);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace anticipate::experiment
