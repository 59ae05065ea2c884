// Where a sweep runs must not change what it records: one process, threads, MPI
// ranks (mpirun --oversubscribe -np 3), shards; and a shard killed mid-sweep
// (SIGKILL) resumes to the full record set without redoing its finished runs.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "experiment/record.h"
#include "tests/app/command_line.h"

namespace {

using anticipate::experiment::LayoutFreeText;
using anticipate::experiment::ReadRecords;
using anticipate::experiment::RunRecord;
using anticipate::testing::Anticipate;
using anticipate::testing::CommandRun;
using anticipate::testing::FreshFolder;
using anticipate::testing::ReadFile;

// A small family sweep on the analytic plant: 2 instances x 2 seeds, a few
// one iteration with TD training forced (each run takes a few tenths of a second, so
// that a kill lands mid-sweep).
const std::string kSweep =
    "bench --family relocate2dof --split test --instances 2 --seeds 2 --backends analytic --configs default "
    "--planners value_iteration --set max_iterations=1 --set early_stopping=false";


// The records of the files, without layout fields, in index order.
std::vector<std::string> LayoutFree(const std::vector<std::string>& paths) {
  std::vector<RunRecord> all;
  for (const auto& p : paths) {
    auto part = ReadRecords(p);
    all.insert(all.end(), part.begin(), part.end());
  }
  std::ranges::stable_sort(all, {}, &RunRecord::index);
  std::vector<std::string> out;
  for (const auto& r : all) out.push_back(LayoutFreeText(r));
  return out;
}

#ifdef ANTICIPATE_MPIRUN
CommandRun Shell(const std::string& command) {
  CommandRun run{-1, ""};
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return run;
  char buffer[4096];
  while (fgets(buffer, sizeof buffer, pipe)) run.output += buffer;
  const int status = pclose(pipe);
  run.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}
#endif

TEST(SweepLayout, RankAndHostAreLayoutAndTheSpecKeySurvivesTheFile) {
  RunRecord r;
  r.spec.scene = "relocate2dof:test:1";
  r.spec.overrides = {{"planner", "random"}};
  r.spec.seed = 7;
  r.status = "solved";
  RunRecord moved = r;
  moved.rank = 3;
  moved.host = "node17";
  moved.worker = 2;
  EXPECT_EQ(LayoutFreeText(moved), LayoutFreeText(r));
  const RunRecord back = anticipate::experiment::RunRecordFromJson(anticipate::experiment::ToJson(moved));
  EXPECT_EQ(back.rank, 3);
  EXPECT_EQ(back.host, "node17");
  EXPECT_EQ(anticipate::experiment::SpecKey(back.spec), anticipate::experiment::SpecKey(r.spec));
  RunRecord other = r;
  other.spec.seed = 8;
  EXPECT_NE(anticipate::experiment::SpecKey(other.spec), anticipate::experiment::SpecKey(r.spec));
  // Where an append continues: after the last whole line, before a torn one.
  const std::string path = anticipate::testing::RemovedAtExit(::testing::TempDir() + "/anticipate_valid_bytes.jsonl");
  const std::string line = anticipate::experiment::ToJson(r).dump() + "\n";
  std::ofstream(path, std::ios::binary) << line << line << "{\"index\": 2, \"sp";
  int torn = 0;
  std::size_t valid = 0;
  EXPECT_EQ(ReadRecords(path, &torn, &valid).size(), 2u);
  EXPECT_EQ(torn, 1);
  EXPECT_EQ(valid, 2 * line.size());
}

TEST(SweepLayout, RecordsAreTheSameForOneProcessThreadsAndMpiRanks) {
  const std::string serial = FreshFolder("layout_serial"), threads = FreshFolder("layout_threads");
  const CommandRun a = Anticipate(kSweep + " --out " + serial);
  ASSERT_EQ(a.code, 0) << a.output;
  const CommandRun b = Anticipate(kSweep + " --threads 2 --out " + threads);
  ASSERT_EQ(b.code, 0) << b.output;
  const auto expected = LayoutFree({serial + "/runs.jsonl"});
  ASSERT_EQ(expected.size(), 4u);
  EXPECT_EQ(LayoutFree({threads + "/runs.jsonl"}), expected);
#ifdef ANTICIPATE_MPIRUN
  const std::string mpi = FreshFolder("layout_mpi");
  const std::string root = geteuid() == 0 ? " --allow-run-as-root" : "";
  // Leak checking is off for the ranks (sanitizer build only; a no-op otherwise):
  // Open MPI unloads its plugins at MPI_Finalize, so LeakSanitizer reports their
  // process-lifetime allocations with unknown frames that no suppression can match.
  // Address and UB checks stay on; the serial and thread runs above check leaks.
  const CommandRun c = Shell("ASAN_OPTIONS=detect_leaks=0 " + std::string(ANTICIPATE_MPIRUN) + " --oversubscribe" +
                             root + " -np 3 " + ANTICIPATE_BINARY + " " + kSweep + " --out " + mpi);
  ASSERT_EQ(c.code, 0) << c.output;
  // stdout and stderr reach us as two streams merged by mpirun, so look for the
  // announcement's words, not for where it lands among the table's lines.
  EXPECT_NE(c.output.find("3 ranks x 1 thread(s)"), std::string::npos) << c.output;
  // Rank 0 writes the one file, in spec order.
  const auto records = ReadRecords(mpi + "/runs.jsonl");
  ASSERT_EQ(records.size(), 4u);
  for (std::size_t i = 0; i < records.size(); ++i) {
    EXPECT_EQ(records[i].index, static_cast<int>(i));
    EXPECT_EQ(LayoutFreeText(records[i]), expected[i]) << i;
    EXPECT_FALSE(records[i].host.empty());
  }
  EXPECT_TRUE(std::ranges::any_of(records, [](const RunRecord& r) { return r.rank > 0; }))
      << "no run went to another rank";
  EXPECT_TRUE(std::filesystem::exists(mpi + "/families.md"));
#else
  GTEST_SKIP() << "built without MPI (ANTICIPATE_MPI=OFF): threads and serial only";
#endif
}

TEST(SweepLayout, BadShardOrResumeExitsTwoNamingTheOption) {
  for (const char* bad : {"2/2", "1", "a/b", "-1/2", "0/0", "0/2x"}) {
    const CommandRun run = Anticipate(kSweep + " --shard " + bad);
    EXPECT_EQ(run.code, 2) << bad << ": " << run.output;
    EXPECT_NE(run.output.find(std::string("--shard '") + bad + "'"), std::string::npos) << run.output;
  }
  const CommandRun resume = Anticipate(kSweep + " --resume");
  EXPECT_EQ(resume.code, 2) << resume.output;
  EXPECT_NE(resume.output.find("--resume needs --out"), std::string::npos) << resume.output;
}

TEST(SweepLayout, AKilledShardResumesAndTheShardsAggregateToTheWholeSweep) {
  const std::string whole = FreshFolder("shard_whole"), a = FreshFolder("shard_a"), b = FreshFolder("shard_b");
  ASSERT_EQ(Anticipate(kSweep + " --out " + whole).code, 0);
  const auto expected = LayoutFree({whole + "/runs.jsonl"});

  // Shard 0/2 in the background, killed once its first record is on disk.
  const std::string command = std::string(ANTICIPATE_BINARY) + " " + kSweep + " --shard 0/2 --out " + a + " >/dev/null 2>&1";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", ("exec " + command).c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const std::string runs = a + "/runs.jsonl";
  for (int i = 0; i < 6000 && ReadFile(runs).find('\n') == std::string::npos; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  std::string before = ReadFile(runs);
  before.resize(before.rfind('\n') + 1);  // the whole lines at the kill
  ASSERT_FALSE(before.empty()) << "shard 0/2 wrote no record within 30 s";
  EXPECT_LT(std::ranges::count(before, '\n'), 2) << "the kill came after the shard had finished";
  {  // and a write cut off mid-line, as a kill during Append would leave
    std::ofstream torn(runs, std::ios::app | std::ios::binary);
    torn << R"({"index": 2, "spec": {"sce)";
  }
  const CommandRun resumed = Anticipate(kSweep + " --shard 0/2 --resume --out " + a);
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("cut off a torn last line"), std::string::npos) << resumed.output;
  EXPECT_NE(resumed.output.find("resume: "), std::string::npos) << resumed.output;
  const std::string after = ReadFile(runs);
  EXPECT_EQ(after.substr(0, before.size()), before) << "finished records were rewritten";

  const CommandRun other = Anticipate(kSweep + " --shard 1/2 --out " + b);
  ASSERT_EQ(other.code, 0) << other.output;
  for (const auto& r : ReadRecords(runs)) EXPECT_EQ(r.index % 2, 0) << r.index;
  for (const auto& r : ReadRecords(b + "/runs.jsonl")) EXPECT_EQ(r.index % 2, 1) << r.index;
  EXPECT_EQ(ReadRecords(runs).size(), 2u);
  EXPECT_EQ(LayoutFree({runs, b + "/runs.jsonl"}), expected);

  // A second resume finds everything done.
  const CommandRun again = Anticipate(kSweep + " --shard 0/2 --resume --out " + a);
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_NE(again.output.find("resume: 2 of 2 runs already"), std::string::npos) << again.output;
  EXPECT_EQ(ReadFile(runs), after);

  // aggregate merges the shards: a file given twice counts once; a record that
  // disagrees with another for the same run is an error naming both files.
  const CommandRun merged = Anticipate("aggregate " + runs + " " + b + "/runs.jsonl " + runs + " --out " + a + "/all");
  ASSERT_EQ(merged.code, 0) << merged.output;
  EXPECT_NE(merged.output.find("left out 2 duplicate records"), std::string::npos) << merged.output;
  EXPECT_NE(merged.output.find("2 of 2 instances feasible"), std::string::npos) << merged.output;
  std::string changed = ReadFile(b + "/runs.jsonl");
  const std::size_t hash = changed.find("\"trace_hash\":\"") + 14;
  changed[hash] = changed[hash] == '0' ? '1' : '0';
  std::ofstream(a + "/changed.jsonl") << changed;
  const CommandRun conflict = Anticipate("aggregate " + b + "/runs.jsonl " + a + "/changed.jsonl");
  EXPECT_EQ(conflict.code, 2) << conflict.output;
  EXPECT_NE(conflict.output.find("differs from its record in " + b + "/runs.jsonl"), std::string::npos)
      << conflict.output;

  // The same run at another index (a mode two sweeps both ran) is the same run: it
  // counts once, and a different result for it is still a conflict.
  std::string first = ReadFile(runs);
  first.resize(first.find('\n') + 1);
  const std::size_t index = first.find("\"index\":") + 8;
  std::string moved = first;
  moved.replace(index, first.find(',', index) - index, "7");
  ASSERT_NE(moved, first);
  std::ofstream(a + "/moved.jsonl") << moved;
  const CommandRun elsewhere = Anticipate("aggregate " + runs + " " + a + "/moved.jsonl --out " + a + "/moved");
  ASSERT_EQ(elsewhere.code, 0) << elsewhere.output;
  EXPECT_NE(elsewhere.output.find("left out 1 duplicate records"), std::string::npos) << elsewhere.output;
  std::string moved_changed = moved;
  const std::size_t moved_hash = moved_changed.find("\"trace_hash\":\"") + 14;
  moved_changed[moved_hash] = moved_changed[moved_hash] == '0' ? '1' : '0';
  std::ofstream(a + "/moved_changed.jsonl") << moved_changed;
  EXPECT_EQ(Anticipate("aggregate " + runs + " " + a + "/moved_changed.jsonl").code, 2);
}

}  // namespace
