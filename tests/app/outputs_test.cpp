// A run's outputs as a set, the folder lock, stop signals, checked numbers and run
// files (issue 15, defects 6-11), as a user meets them from the command line.
#include <dirent.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "experiment/execute.h"
#include "tests/app/command_line.h"

namespace {

namespace fs = std::filesystem;
using anticipate::testing::Anticipate;
using anticipate::testing::CommandRun;
using anticipate::testing::Leftovers;
using anticipate::testing::ProcessesWith;
using anticipate::testing::ReadFile;
using anticipate::testing::Shell;
using anticipate::testing::StartAnticipate;
using anticipate::testing::WaitExit;

const std::string kSource = ANTICIPATE_SOURCE_DIR;
const std::string kScene = kSource + "/scenes/paper_arm2dof.yaml";
const std::string kBinary = ANTICIPATE_BINARY;

std::string Fresh(const std::string& name) { return anticipate::testing::FreshRunFolder("outputs", name); }

// A short run with small frames and a video (0.4 s here, 1.4 s in the sanitizer
// build); `slow`: without early stopping the learning takes most of a second (6 s
// in the sanitizer build), so that a signal can also land there.
std::vector<std::string> RunArgs(const std::string& dir, int seed, bool slow = false) {
  std::vector<std::string> args = {"solve", kScene, "--backend", "analytic", "-q", "--seed", std::to_string(seed),
                                   "--frames", "--video", "--fps", seed == 1 ? "20" : "30", "--size",
                                   seed == 1 ? "48x36" : "64x48", "--out", dir};
  if (slow) args.insert(args.end(), {"--set", "early_stopping=false"});
  return args;
}
std::string Joined(const std::vector<std::string>& args) {
  std::string out;
  for (const auto& a : args) out += (out.empty() ? "" : " ") + a;
  return out;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// What the folder holds, checked for consistency: the summary's trace hash is that
// of trace.jsonl and trajectory.csv; the frames are those of the trajectory at the
// run's rate and size (seed 1: 20 fps, 48 px wide; seed 2: 30 fps, 64 px); the
// video is there. Returns the run's seed, or -1 after a failed expectation.
int CompleteRunSeed(const std::string& dir) {
  const std::string summary_text = ReadFile(dir + "/summary.json");
  if (summary_text.empty()) {
    ADD_FAILURE() << dir << ": no summary.json";
    return -1;
  }
  const auto summary = nlohmann::json::parse(summary_text);
  const int seed = summary["seed"].get<int>();
  const auto trace = Lines(ReadFile(dir + "/trace.jsonl"));
  if (trace.size() < 2) {
    ADD_FAILURE() << dir << ": trace.jsonl has no iterations";
    return -1;
  }
  EXPECT_EQ(nlohmann::json::parse(trace[0])["run"]["seed"].get<int>(), seed) << dir;
  std::string iterations;
  for (std::size_t i = 1; i < trace.size(); ++i) iterations += trace[i] + "\n";
  const std::string trajectory = ReadFile(dir + "/trajectory.csv");
  EXPECT_EQ(anticipate::experiment::Hash(iterations + trajectory), summary["trace_hash"].get<std::string>())
      << dir << ": summary.json is not the run of trace.jsonl and trajectory.csv";
  const auto rows = Lines(trajectory);
  const double end = std::stod(rows.back().substr(0, rows.back().find(',')));
  const double fps = seed == 1 ? 20 : 30;
  const int frames = static_cast<int>(std::floor(end * fps + 1e-9)) + 1;
  int found = 0;
  for (const auto& entry : fs::directory_iterator(dir + "/frames")) {
    (void)entry;
    ++found;
  }
  EXPECT_EQ(found, frames) << dir << ": frames of another run";
  char last[32];
  std::snprintf(last, sizeof last, "/frames/%06d.png", frames - 1);
  const std::string png = ReadFile(dir + last);
  EXPECT_GE(png.size(), 24u) << dir << last;
  if (png.size() >= 24) {
    const int width = (static_cast<unsigned char>(png[18]) << 8) | static_cast<unsigned char>(png[19]);
    EXPECT_EQ(width, seed == 1 ? 48 : 64) << dir << ": frames of another run";
  }
  EXPECT_FALSE(ReadFile(dir + "/video.mp4").empty()) << dir;
  return seed;
}

// Polls `ready` every 10 ms for up to `seconds`.
template <class F>
bool WaitUntil(F ready, double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    if (ready()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return ready();
}

// An executable script named `ffmpeg` in a folder of its own, to put first on PATH.
std::string FakeFfmpeg(const std::string& name, const std::string& body) {
  const std::string dir =
      anticipate::testing::RemovedAtExit(fs::path(::testing::TempDir() + "/anticipate_fake_" + name + "_" + std::to_string(getpid())).lexically_normal());
  fs::create_directories(dir);
  std::ofstream(dir + "/ffmpeg") << "#!/bin/sh\n" << body << "\n";
  fs::permissions(dir + "/ffmpeg", fs::perms::owner_all);
  return dir;
}

TEST(Outputs, KilledAtAnyMomentTheFolderHoldsOneCompleteRunAndNoChild) {
  const std::string dir = Fresh("killed");
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(WaitExit(StartAnticipate(RunArgs(dir, 1, true), dir + "-log")), 0) << ReadFile(dir + "-log");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(CompleteRunSeed(dir), 1);
  // Reruns (seed 2) stopped at moments across learning, frames and the video, as a
  // share of the first run's wall time; one by Ctrl-C (SIGINT), the others SIGTERM.
  int held = 1;
  for (const double share : {0.1, 0.4, 0.75, 0.9, 1.0}) {
    const int signal = share == 0.4 ? SIGINT : SIGTERM;
    const pid_t pid = StartAnticipate(RunArgs(dir, 2, true), dir + "-log");
    std::this_thread::sleep_for(std::chrono::duration<double>(share * seconds));
    kill(pid, signal);
    const int code = WaitExit(pid);
    const std::string log = ReadFile(dir + "-log");
    // Stopped (128 + signal, also when the signal came before the handlers were
    // installed) or, when the signal came after the swap, finished.
    ASSERT_TRUE(code == 128 + signal || code == 0) << "share " << share << ": exit " << code << "\n" << log;
    if (code == 0) held = 2;
    EXPECT_EQ(CompleteRunSeed(dir), held) << "share " << share << ", exit " << code << "\n" << log;
    EXPECT_EQ(Leftovers(dir), std::vector<std::string>{}) << "share " << share;
    EXPECT_EQ(ProcessesWith(dir), std::vector<int>{}) << "share " << share << ": a child outlived the run";
  }
  fs::remove_all(dir);
  fs::remove(dir + "-log");
}

TEST(Outputs, ASecondRunIntoTheSameFolderIsRefused) {
  const std::string dir = Fresh("two");
  ASSERT_EQ(WaitExit(StartAnticipate(RunArgs(dir, 1), dir + "-log")), 0) << ReadFile(dir + "-log");
  const pid_t first = StartAnticipate(RunArgs(dir, 2, true), dir + "-log");
  // Held still once it holds the lock, so that the second run surely overlaps it.
  if (!WaitUntil([&] { return ReadFile(dir + ".lock").rfind(std::to_string(first) + "\n", 0) == 0; }, 30)) {
    kill(first, SIGKILL);
    WaitExit(first);
    FAIL() << "the run never took the lock\n" << ReadFile(dir + "-log");
  }
  kill(first, SIGSTOP);
  const CommandRun second = Anticipate(Joined(RunArgs(dir, 1)));
  EXPECT_EQ(second.code, 5) << second.output;
  EXPECT_NE(second.output.find("is in use by another run (pid " + std::to_string(first)), std::string::npos)
      << second.output;
  const CommandRun render = Anticipate("render " + dir);
  EXPECT_EQ(render.code, 5) << render.output;
  const CommandRun bench = Anticipate("bench --scenes " + kScene + " --backends analytic --configs default "
                                      "--planners value_iteration --seeds 1 --no-scaling --out " + dir);
  EXPECT_EQ(bench.code, 5) << bench.output;
  const std::string records = dir + "-records.jsonl";
  std::ofstream(records) << "";
  const CommandRun aggregate = Anticipate("aggregate " + records + " --out " + dir);
  EXPECT_EQ(aggregate.code, 5) << aggregate.output;
  fs::remove(records);
  kill(first, SIGCONT);
  EXPECT_EQ(WaitExit(first), 0) << ReadFile(dir + "-log");
  EXPECT_EQ(CompleteRunSeed(dir), 2);  // the refused runs changed nothing
  EXPECT_EQ(Leftovers(dir), std::vector<std::string>{});
  fs::remove_all(dir);
  fs::remove(dir + "-log");
}

TEST(Outputs, WhatADeadRunLeftIsClearedAndOtherFilesAreKept) {
  const std::string dir = Fresh("stale");
  ASSERT_EQ(WaitExit(StartAnticipate(RunArgs(dir, 1), dir + "-log")), 0) << ReadFile(dir + "-log");
  std::ofstream(dir + "/notes.txt") << "mine\n";
  // A run killed inside the fallback swap (DIR moved aside) with a staging folder
  // holding a temporary, as it records them: its lock file names both (the staging
  // folder with the token inside it, the aside by its inode). All from pids that are gone.
  const std::string base = fs::path(dir).filename().string();
  const std::string aside = dir + ".old-999999998-00000000000000ab", staging = dir + ".staging-999999999-00000000000000cd";
  fs::rename(dir, aside);
  struct stat st;
  ASSERT_EQ(::stat(aside.c_str(), &st), 0);
  std::ofstream(dir + ".lock") << "999999999\nstaging " << base << ".staging-999999999-00000000000000cd 00000000000000cd\n"
                               << "aside " << base << ".old-999999998-00000000000000ab " << st.st_dev << " " << st.st_ino
                               << "\n";
  fs::create_directories(staging + "/frames");
  std::ofstream(staging + "/.anticipate-staging") << "00000000000000cd\n";
  std::ofstream(staging + "/frames/000000.png.tmp") << "torn";
  const CommandRun run = Anticipate(Joined(RunArgs(dir, 2)));
  ASSERT_EQ(run.code, 0) << run.output;
  EXPECT_EQ(CompleteRunSeed(dir), 2);
  EXPECT_EQ(ReadFile(dir + "/notes.txt"), "mine\n");  // carried over from the restored folder
  EXPECT_EQ(Leftovers(dir), std::vector<std::string>{});
  fs::remove_all(dir);
  fs::remove(dir + "-log");
}

// Issue 26: a run into `--out out` deleted the user's `out.old-1` and `out.staging-2024`
// beside it (every name of the pattern was taken for a dead run's leftover), and with
// `out` absent renamed `out.old-1` to `out` and replaced its files.
TEST(Outputs, FoldersOfSimilarNamesBesideTheRunAreTheUsersAndStay) {
  const std::string dir = Fresh("similar");
  const std::vector<std::string> users = {dir + ".old-1", dir + ".staging-2024", dir + ".staging-" + std::to_string(getpid())};
  const auto make_users = [&] {
    for (const auto& u : users) {
      fs::create_directories(u);
      std::ofstream(u + "/keep.txt") << u << "\n";
    }
  };
  const auto users_intact = [&] {
    for (const auto& u : users) EXPECT_EQ(ReadFile(u + "/keep.txt"), u + "\n") << u << " was touched";
  };
  // `out` absent: a new run, not out.old-1 restored and overwritten.
  make_users();
  std::ofstream(dir + ".lock") << "999999999\n";  // a stale lock of a run that recorded nothing
  CommandRun run = Anticipate(Joined(RunArgs(dir, 1)));
  ASSERT_EQ(run.code, 0) << run.output;
  EXPECT_EQ(CompleteRunSeed(dir), 1);
  EXPECT_FALSE(fs::exists(dir + "/keep.txt")) << "a user's folder became the run";
  users_intact();
  // `out` present: replaced, the user's folders beside it untouched.
  run = Anticipate(Joined(RunArgs(dir, 2)));
  ASSERT_EQ(run.code, 0) << run.output;
  EXPECT_EQ(CompleteRunSeed(dir), 2);
  users_intact();
  // Nothing of the runs' own is left beside it.
  std::vector<std::string> beside;
  for (const auto& entry : fs::directory_iterator(fs::path(dir).parent_path()))
    if (entry.path().filename().string().rfind(fs::path(dir).filename().string() + ".", 0) == 0)
      beside.push_back(entry.path().string());
  std::sort(beside.begin(), beside.end());
  std::vector<std::string> expected = users;
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(beside, expected);
  for (const auto& u : users) fs::remove_all(u);
  fs::remove_all(dir);
}

TEST(Outputs, AFileThatCannotBeWrittenWhollyKeepsTheEarlierRun) {
  const std::string dir = Fresh("full");
  ASSERT_EQ(WaitExit(StartAnticipate(RunArgs(dir, 1), dir + "-log")), 0) << ReadFile(dir + "-log");
  // A file-size limit of 16 KB: trace.jsonl is written, trajectory.csv (larger) is
  // not: as a disk that fills part-way.
  const CommandRun run = Shell("ulimit -f 32; exec " + kBinary + " " + Joined(RunArgs(dir, 2)));
  EXPECT_EQ(run.code, 1) << run.output;
  EXPECT_NE(run.output.find("trajectory.csv"), std::string::npos) << run.output;
  EXPECT_EQ(CompleteRunSeed(dir), 1);
  EXPECT_EQ(Leftovers(dir), std::vector<std::string>{});
  fs::remove_all(dir);
  fs::remove(dir + "-log");
}

TEST(Outputs, AFailedOrStoppedVideoIsANonZeroExitAndLeavesNoChild) {
  const std::string dir = Fresh("video");
  ASSERT_EQ(WaitExit(StartAnticipate(RunArgs(dir, 1), dir + "-log")), 0) << ReadFile(dir + "-log");
  // ffmpeg fails: exit 1 with its message; the earlier run stays.
  const std::string failing = FakeFfmpeg("fail", "echo 'no encoder here' >&2; exit 1");
  ASSERT_EQ(WaitExit(StartAnticipate(RunArgs(dir, 2), dir + "-log", failing)), 1);
  EXPECT_NE(ReadFile(dir + "-log").find("ffmpeg failed (exit 1): no encoder here"), std::string::npos)
      << ReadFile(dir + "-log");
  EXPECT_EQ(CompleteRunSeed(dir), 1);
  EXPECT_EQ(Leftovers(dir), std::vector<std::string>{});
  // ffmpeg fails without a word (as when a full disk takes its log too): the message
  // says so and gives the disk's free space.
  const std::string silent = FakeFfmpeg("silent", "exit 1");
  ASSERT_EQ(WaitExit(StartAnticipate(RunArgs(dir, 2), dir + "-log", silent)), 1);
  const std::string said = ReadFile(dir + "-log");
  EXPECT_NE(said.find("ffmpeg failed (exit 1): it printed nothing; "), std::string::npos) << said;
  EXPECT_TRUE(said.find("free on the disk") != std::string::npos || said.find("the disk is full") != std::string::npos)
      << said;
  EXPECT_EQ(said.find(".staging"), std::string::npos) << said;
  EXPECT_EQ(CompleteRunSeed(dir), 1);
  EXPECT_EQ(Leftovers(dir), std::vector<std::string>{});
  // ffmpeg hangs: Ctrl-C stops it and the run (130), and no ffmpeg is left.
  const std::string hanging = FakeFfmpeg("hang", "while :; do sleep 0.05; done");
  pid_t pid = StartAnticipate(RunArgs(dir, 2), dir + "-log", hanging);
  if (!WaitUntil([&] { return !ProcessesWith(dir + ".staging").empty(); }, 30)) {
    kill(pid, SIGKILL);
    WaitExit(pid);
    FAIL() << "no ffmpeg started\n" << ReadFile(dir + "-log");
  }
  kill(pid, SIGINT);
  EXPECT_EQ(WaitExit(pid), 130) << ReadFile(dir + "-log");
  EXPECT_EQ(ProcessesWith(dir), std::vector<int>{});
  EXPECT_EQ(CompleteRunSeed(dir), 1);
  EXPECT_EQ(Leftovers(dir), std::vector<std::string>{});
  // SIGKILL cannot be handled: ffmpeg still dies with its parent (PR_SET_PDEATHSIG),
  // the folder is intact, and the next run clears the staging folder left beside it.
  pid = StartAnticipate(RunArgs(dir, 2), dir + "-log", hanging);
  if (!WaitUntil([&] { return !ProcessesWith(dir + ".staging").empty(); }, 30)) {
    kill(pid, SIGKILL);
    WaitExit(pid);
    FAIL() << "no ffmpeg started\n" << ReadFile(dir + "-log");
  }
  kill(pid, SIGKILL);
  EXPECT_EQ(WaitExit(pid), 128 + SIGKILL);
  EXPECT_TRUE(WaitUntil([&] { return ProcessesWith(dir).empty(); }, 5)) << "ffmpeg outlived a killed run";
  EXPECT_EQ(CompleteRunSeed(dir), 1);
  ASSERT_EQ(WaitExit(StartAnticipate(RunArgs(dir, 2), dir + "-log")), 0) << ReadFile(dir + "-log");
  EXPECT_EQ(CompleteRunSeed(dir), 2);
  EXPECT_EQ(Leftovers(dir), std::vector<std::string>{});
  fs::remove_all(dir);
  fs::remove(dir + "-log");
  fs::remove_all(failing);
  fs::remove_all(hanging);
}

TEST(Outputs, RenderRejectsBadTrajectoryValuesAndKeepsTheFrames) {
  const std::string dir = Fresh("render");
  const std::string frame_options = " --fps 10 --size 32x24";
  ASSERT_EQ(Anticipate("solve " + kScene + " --backend analytic -q --frames --out " + dir + frame_options).code, 0);
  const std::string good = ReadFile(dir + "/trajectory.csv");
  const std::string first = ReadFile(dir + "/frames/000000.png");
  const auto count = [&] { return std::distance(fs::directory_iterator(dir + "/frames"), fs::directory_iterator()); };
  const auto frames = count();
  auto rows = Lines(good);
  const std::string last_line = std::to_string(rows.size());
  const std::string last = rows.back();
  const std::string rest = last.substr(last.find(','));
  struct Case {
    std::string row, where;
  };
  // The first state variable of the last row made NaN: the message gives its column.
  std::vector<std::string> cells;
  {
    std::stringstream in(last);
    for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  }
  const std::string state_column = std::to_string(cells[0].size() + cells[1].size() + 3);
  cells[2] = "nan";
  std::string state_row;
  for (const auto& cell : cells) state_row += (state_row.empty() ? "" : ",") + cell;
  const std::vector<Case> cases = {
      {"nan" + rest, ":" + last_line + ":1: t: not a finite number: 'nan'"},
      {"inf" + rest, ":" + last_line + ":1: t: not a finite number: 'inf'"},
      {"1e308" + rest, ":" + last_line + ":1: t: time 1e308 s is outside [0, 1000000]"},
      {"1e999" + rest, ":" + last_line + ":1: t: not a finite number"},
      {"-1" + rest, ":" + last_line + ":1: t: time -1 s is outside"},
      {"0.5abc" + rest, ":" + last_line + ":1: t: not a finite number: '0.5abc'"},
      {" 0.5" + rest, ":" + last_line + ":1: t: not a finite number"},
      {state_row, ":" + last_line + ":" + state_column + ": "},
  };
  for (const Case& c : cases) {
    rows.back() = c.row;
    std::ofstream out(dir + "/trajectory.csv");
    for (const auto& r : rows) out << r << "\n";
    out.close();
    const CommandRun run = Anticipate("render " + dir + frame_options);
    EXPECT_EQ(run.code, 1) << c.row << "\n" << run.output;
    EXPECT_NE(run.output.find("trajectory.csv" + c.where), std::string::npos) << c.where << "\n" << run.output;
    EXPECT_EQ(count(), frames) << c.row;
    EXPECT_EQ(ReadFile(dir + "/frames/000000.png"), first) << c.row;
  }
  rows = Lines(good);
  rows[0] = "t,location,q";
  {
    std::ofstream out(dir + "/trajectory.csv");
    for (const auto& r : rows) out << r << "\n";
  }
  CommandRun run = Anticipate("render " + dir + frame_options);
  EXPECT_EQ(run.code, 1);
  EXPECT_NE(run.output.find("trajectory.csv:1:1: header: expected 't,location,"), std::string::npos) << run.output;
  EXPECT_EQ(count(), frames);
  std::ofstream(dir + "/trajectory.csv") << good;
  run = Anticipate("render " + dir + frame_options);
  ASSERT_EQ(run.code, 0) << run.output;
  EXPECT_EQ(count(), frames);
  EXPECT_EQ(ReadFile(dir + "/frames/000000.png"), first);
  EXPECT_EQ(Leftovers(dir), std::vector<std::string>{});
  fs::remove_all(dir);
}

TEST(Outputs, NumbersAndFoldersFromTheCommandLineAreChecked) {
  const std::string dir = Fresh("options");
  const std::string solve = "solve " + kScene + " --backend analytic -q --out " + dir + " --frames ";
  for (const char* size : {"4294967312x16", "16x4294967312", "' 640x480'", "'640x480 '", "-16x16", "+640x480",
                           "640x", "0x0", "8193x16"}) {
    const CommandRun run = Anticipate(solve + "--size=" + size);
    EXPECT_EQ(run.code, 2) << size << "\n" << run.output;
    EXPECT_NE(run.output.find("--size must be WIDTHxHEIGHT with 16..8192"), std::string::npos) << run.output;
  }
  for (const char* fps : {"1e-9", "0", "-30", "nan", "1001", "1e400"}) {
    const CommandRun run = Anticipate(solve + "--fps=" + fps);
    EXPECT_EQ(run.code, 2) << fps << "\n" << run.output;
  }
  EXPECT_NE(Anticipate(solve + "--fps 1e-9").output.find("--fps must be in [0.1, 1000]"), std::string::npos);
  EXPECT_EQ(Anticipate("solve " + kScene + " --out ''").code, 2);
  EXPECT_EQ(Anticipate("solve " + kScene + " --config foo").code, 2);
  // --out is checked before any work: a file, the current folder, a folder with
  // other files and no run.
  const std::string file = dir + "-file";
  std::ofstream(file) << "x";
  CommandRun run = Anticipate("bench --scenes " + kScene + " --backends analytic --seeds 1 --no-scaling --out " + file);
  EXPECT_EQ(run.code, 2) << run.output;
  EXPECT_EQ(run.output.find("value_iteration"), std::string::npos) << "ran before checking --out\n" << run.output;
  EXPECT_EQ(Anticipate("solve " + kScene + " --out " + file).code, 2);
  EXPECT_EQ(Shell("cd " + kSource + " && " + kBinary + " solve " + kScene + " --out .").code, 2);
  EXPECT_EQ(Shell("cd " + kSource + "/scenes && " + kBinary + " solve " + kScene + " --out ..").code, 2);
  fs::create_directories(dir + "-other");
  std::ofstream(dir + "-other/keep.txt") << "x";
  run = Anticipate("solve " + kScene + " --backend analytic -q --out " + dir + "-other");
  EXPECT_EQ(run.code, 2) << run.output;
  EXPECT_NE(run.output.find("holds files but no run"), std::string::npos) << run.output;
  EXPECT_EQ(ReadFile(dir + "-other/keep.txt"), "x");
  // The scene given relative to one folder; render works from another.
  run = Shell("cd " + kSource + " && " + kBinary + " solve scenes/paper_arm1dof.yaml --backend analytic -q --frames "
              "--fps 5 --size 32x24 --out " + dir);
  ASSERT_EQ(run.code, 0) << run.output;
  const auto summary = nlohmann::json::parse(ReadFile(dir + "/summary.json"));
  EXPECT_EQ(summary["scene"], "scenes/paper_arm1dof.yaml");
  EXPECT_EQ(summary["scene_file"], kSource + "/scenes/paper_arm1dof.yaml");
  run = Shell("cd / && " + kBinary + " render " + dir + " --fps 5 --size 32x24");
  EXPECT_EQ(run.code, 0) << run.output;
  fs::remove_all(dir);
  fs::remove_all(dir + "-other");
  fs::remove(file);
}

}  // namespace
