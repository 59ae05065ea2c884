// Stop signals as `timeout`, a terminal's Ctrl-C or a batch system send them (issue 25):
// to the whole process group, often twice, at any moment. Each run must stop within
// a control step or so, exit 128 + signal, and leave no lock, no staging folder and
// no child, with the folder's earlier run intact (docs/outputs.md).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "experiment/execute.h"
#include "tests/app/command_line.h"

namespace {

namespace fs = std::filesystem;
using anticipate::testing::Leftovers;
using anticipate::testing::ProcessesWith;
using anticipate::testing::ReadFile;
using anticipate::testing::Shell;
using Clock = std::chrono::steady_clock;

const std::string kSource = ANTICIPATE_SOURCE_DIR;
const std::string kScene = kSource + "/scenes/paper_arm2dof.yaml";
const std::string kBinary = ANTICIPATE_BINARY;

double Since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

std::string Fresh(const std::string& name) { return anticipate::testing::FreshRunFolder("signals", name); }

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// `anticipate args...` as the leader of a process group of its own (as a shell job or
// `timeout`'s child is), output to `log`.
pid_t StartInGroup(const std::vector<std::string>& args, const std::string& log) {
  std::vector<std::string> argv = {kBinary};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> raw;
  for (auto& a : argv) raw.push_back(a.data());
  raw.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
    }
    execv(raw[0], raw.data());
    _exit(127);
  }
  setpgid(pid, pid);  // also here: the group exists before the test signals it
  return pid;
}

// The exit code (128 + signal when killed), or -1 after `seconds` (then it is killed).
int WaitAtMost(pid_t pid, double seconds) {
  const auto until = Clock::now() + std::chrono::duration<double>(seconds);
  int status = 0;
  for (;;) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (Clock::now() > until) {
      kill(-pid, SIGKILL);
      waitpid(pid, &status, 0);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : WIFSIGNALED(status) ? 128 + WTERMSIG(status) : -1;
}

// The seed of the complete run in `dir` (summary, trace and trajectory of one run,
// frames, video and plots present), or -1 after a failed expectation.
int CompleteRunSeed(const std::string& dir) {
  const std::string summary_text = ReadFile(dir + "/summary.json");
  if (summary_text.empty()) {
    ADD_FAILURE() << dir << ": no summary.json";
    return -1;
  }
  const auto summary = nlohmann::json::parse(summary_text);
  const auto trace = Lines(ReadFile(dir + "/trace.jsonl"));
  if (trace.size() < 2) {
    ADD_FAILURE() << dir << ": trace.jsonl has no iterations";
    return -1;
  }
  std::string iterations;
  for (std::size_t i = 1; i < trace.size(); ++i) iterations += trace[i] + "\n";
  EXPECT_EQ(anticipate::experiment::Hash(iterations + ReadFile(dir + "/trajectory.csv")),
            summary["trace_hash"].get<std::string>())
      << dir << ": summary.json is not the run of trace.jsonl and trajectory.csv";
  EXPECT_TRUE(fs::exists(dir + "/frames/000000.png")) << dir;
  EXPECT_FALSE(ReadFile(dir + "/video.mp4").empty()) << dir;
  EXPECT_TRUE(fs::exists(dir + "/plots/plots.gp")) << dir;
  return summary["seed"].get<int>();
}

std::vector<std::string> SolveArgs(const std::string& dir, int seed) {
  // Training forced: learning takes most of the run, frames, video and plots the rest.
  return {"solve", kScene, "--backend", "analytic", "-q", "--seed", std::to_string(seed), "--set",
          "early_stopping=false", "--frames", "--video", "--plots", "--fps", "20", "--size", "48x36", "--out", dir};
}

// One injection: `signal` to the group at `delay` s, again `gap` s later (as `timeout`
// does: the child, then the group). Returns the exit code; `latency`: seconds from
// the first signal to the exit.
int Inject(const std::vector<std::string>& args, const std::string& log, int signal, double delay, double gap,
           double& latency) {
  const pid_t pid = StartInGroup(args, log);
  std::this_thread::sleep_for(std::chrono::duration<double>(delay));
  const auto sent = Clock::now();
  kill(-pid, signal);
  std::this_thread::sleep_for(std::chrono::duration<double>(gap));
  kill(-pid, signal);
  const int code = WaitAtMost(pid, 30);
  latency = Since(sent);
  return code;
}

TEST(Signals, SolveSignalledTwiceAtRandomMomentsCleansUpAndKeepsAWholeRun) {
  const std::string dir = Fresh("solve"), log = dir + "-log";
  // The moments are drawn over the length of the run that is interrupted (seed 2),
  // timed whole first, and of seed 1's (the run kept in `dir`): the shorter of the two,
  // so that a moment of load on a shared machine does not stretch the range past the
  // runs that follow.
  const std::string timed = Fresh("solve-timed");
  auto start = Clock::now();
  ASSERT_EQ(WaitAtMost(StartInGroup(SolveArgs(timed, 2), log), 60), 0) << ReadFile(log);
  double seconds = Since(start);
  fs::remove_all(timed);
  start = Clock::now();
  ASSERT_EQ(WaitAtMost(StartInGroup(SolveArgs(dir, 1), log), 60), 0) << ReadFile(log);
  seconds = std::min(seconds, Since(start));
  ASSERT_EQ(CompleteRunSeed(dir), 1);
  std::mt19937 rng(25);
  std::uniform_real_distribution<double> moment(0.0, 1.1 * seconds), gap(0.0, 0.03);
  int held = 1, injections = 0, stopped = 0;
  double worst = 0;
  start = Clock::now();
  // 20 injections, fewer if the machine is slow: the suite must stay bounded.
  for (; injections < 20 && (injections < 8 || Since(start) < 25); ++injections) {
    const int signal = injections % 2 ? SIGTERM : SIGINT;
    const double delay = moment(rng);
    double latency = 0;
    const int code = Inject(SolveArgs(dir, 2), log, signal, delay, gap(rng), latency);
    const std::string text = ReadFile(log);
    ASSERT_TRUE(code == 128 + signal || code == 0) << "at " << delay << " s: exit " << code << "\n" << text;
    if (code == 0) held = 2;  // the signals came after the swap
    else ++stopped, worst = std::max(worst, latency);
    EXPECT_EQ(CompleteRunSeed(dir), held) << "at " << delay << " s, exit " << code << "\n" << text;
    EXPECT_EQ(Leftovers(dir), std::vector<std::string>{}) << "at " << delay << " s\n" << text;
    EXPECT_EQ(ProcessesWith(dir), std::vector<int>{}) << "at " << delay << " s: a child outlived the run";
    EXPECT_EQ(text.find("Killed"), std::string::npos) << text;
  }
  EXPECT_GE(stopped, injections / 2) << "most injections should land before the run ends";
  // Learning stops within a control step; a child (ffmpeg, gnuplot) within its 2 s grace.
  EXPECT_LT(worst, 5.0) << "slowest stop";
  fs::remove_all(dir);
  fs::remove(log);
}

TEST(Signals, BenchSignalledTwiceAtRandomMomentsKeepsWholeRecordsAndNoLock) {
  const std::string dir = Fresh("bench"), log = dir + "-log";
  const std::vector<std::string> args = {"bench", "--scenes", kScene, "--backends", "analytic", "--configs", "default",
                                         "--planners", "value_iteration", "--seeds", "3", "--no-scaling", "--set",
                                         "early_stopping=false", "--out", dir};
  auto start = Clock::now();
  ASSERT_EQ(WaitAtMost(StartInGroup(args, log), 60), 0) << ReadFile(log);
  const double seconds = Since(start);
  std::mt19937 rng(2025);
  std::uniform_real_distribution<double> moment(0.0, 1.1 * seconds), gap(0.0, 0.03);
  int injections = 0;
  double worst = 0;
  start = Clock::now();
  for (; injections < 20 && (injections < 8 || Since(start) < 20); ++injections) {
    fs::remove_all(dir);
    const int signal = injections % 2 ? SIGINT : SIGTERM;
    const double delay = moment(rng);
    double latency = 0;
    const int code = Inject(args, log, signal, delay, gap(rng), latency);
    const std::string text = ReadFile(log);
    ASSERT_TRUE(code == 128 + signal || code == 0) << "at " << delay << " s: exit " << code << "\n" << text;
    if (code != 0) worst = std::max(worst, latency);
    EXPECT_FALSE(fs::exists(dir + ".lock")) << "at " << delay << " s\n" << text;
    // Every record written is whole and a real result: a stop is never an error record.
    int records = 0;
    for (const auto& line : Lines(ReadFile(dir + "/runs.jsonl"))) {
      const auto record = nlohmann::json::parse(line, nullptr, false);
      ASSERT_FALSE(record.is_discarded()) << "a torn record: " << line;
      EXPECT_NE(record.value("status", ""), "error") << line;
      ++records;
    }
    EXPECT_LE(records, 3);
    if (code == 0) {
      EXPECT_EQ(records, 3) << text;
    }
  }
  EXPECT_LT(worst, 4.0) << "slowest stop";  // generous: the suite runs two tests at once
  // What a stopped sweep recorded, --resume completes.
  fs::remove_all(dir);
  const pid_t pid = StartInGroup(args, log);
  std::this_thread::sleep_for(std::chrono::duration<double>(0.6 * seconds));
  kill(-pid, SIGINT);
  const int code = WaitAtMost(pid, 30);
  if (code == 130) {
    std::vector<std::string> resume = args;
    resume.push_back("--resume");
    ASSERT_EQ(WaitAtMost(StartInGroup(resume, log), 60), 0) << ReadFile(log);
    EXPECT_EQ(Lines(ReadFile(dir + "/runs.jsonl")).size(), 3u);
  }
  fs::remove_all(dir);
  fs::remove(log);
}

TEST(Signals, TimeoutInterruptsAVideoRunWithExit130AndNothingLeftBehind) {
  const std::string dir = Fresh("timeout"), log = dir + "-log";
  ASSERT_EQ(WaitAtMost(StartInGroup(SolveArgs(dir, 1), log), 60), 0) << ReadFile(log);
  ASSERT_EQ(CompleteRunSeed(dir), 1);
  // On Bullet with training forced the run takes several seconds: `timeout` stops it
  // in learning, signalling the program and then its whole group.
  // Plain TD (deviation_td off): with it, this training ends in well under a second.
  std::string args;
  for (const auto& a : SolveArgs(dir, 2)) args += " " + (a == "analytic" ? std::string("bullet") : a);
  args += " --set deviation_td=false";
  for (int k = 0; k < 5; ++k) {  // the check: five times
    const auto start = Clock::now();
    // --preserve-status: timeout exits with the program's own code, not 124.
    const auto run = Shell("timeout --preserve-status -s INT 2 " + kBinary + args);
    EXPECT_EQ(run.code, 130) << run.output;
    EXPECT_LT(Since(start), 6.0) << run.output;
    EXPECT_NE(run.output.find("anticipate: SIGINT: stopping"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("stopped by SIGINT"), std::string::npos) << run.output;
    EXPECT_EQ(Leftovers(dir), std::vector<std::string>{}) << run.output;
    EXPECT_EQ(CompleteRunSeed(dir), 1);
  }
  fs::remove_all(dir);
  fs::remove(log);
}

TEST(Signals, ALongLearningOnlySolveStopsPromptlyOnSigterm) {
  // The worst case: a 6-D learning-only solve that ran minutes past SIGTERM.
  const std::string log = Fresh("long") + "-log";
  const pid_t pid = StartInGroup({"solve", "two_balls2dof:test:77", "--backend", "analytic", "--set",
                                  "model_prior=false", "--set", "model_refit=false", "-q"},
                                 log);
  // Past the route check (about 4 s of LPs, which stop between LPs) into learning,
  // where the issue saw it run on for minutes.
  std::this_thread::sleep_for(std::chrono::seconds(8));
  const auto sent = Clock::now();
  kill(pid, SIGTERM);
  const int code = WaitAtMost(pid, 30);
  EXPECT_EQ(code, 143) << ReadFile(log);
  EXPECT_LT(Since(sent), 2.0) << ReadFile(log);
  EXPECT_NE(ReadFile(log).find("anticipate: SIGTERM: stopping"), std::string::npos) << ReadFile(log);
  fs::remove(log);
}

}  // namespace
